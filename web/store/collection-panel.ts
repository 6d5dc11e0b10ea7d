// The saved-gaits panel's collection row: "Export all" writes every saved gait to one
// file, "Import…" reads one back (collection.ts says what is refused and why), and a line says
// whether the browser promised to keep the site's data (persist.ts). Writing and reading the file
// (collection-files.ts, collection.ts) loads when first needed: as a pointer or the focus comes
// to the row, or on a press.
import { t, onLangChange, type MessageKey } from '../lib/i18n';
import { el } from '../lib/dom';
import { lazyPart } from '../lib/lazy-part';
import type { GaitStore, SavedGait } from './db';
import type { PersistState } from './persist';
import type { CollectionOutcome } from './collection-files';

export interface CollectionHooks extends CollectionOutcome {
  store(): GaitStore | null;
  gaits(): readonly SavedGait[];
}

export class CollectionRow {
  readonly row = el('div', 'saved-collection');
  private readonly exportAll = el('button', 'saved-export-all');
  private readonly importButton = el('button', 'saved-import');
  private readonly file = el('input');
  readonly persistNote = el('p', 'saved-persist');
  private persist: PersistState = 'unknown';
  private readonly files = lazyPart(() => import('./collection-files'), { hint: this.row, failed: (text) => this.hooks.notify(text, true) });

  constructor(private readonly hooks: CollectionHooks) {
    this.exportAll.type = 'button';
    this.exportAll.id = 'b-export-all';
    this.importButton.type = 'button';
    this.importButton.id = 'b-import';
    this.file.type = 'file';
    this.file.id = 'f-import';
    this.file.accept = '.json,application/json';
    this.file.hidden = true;
    this.persistNote.id = 'saved-persist';
    this.persistNote.setAttribute('role', 'status');
    this.persistNote.hidden = true;
    this.row.append(this.exportAll, this.importButton, this.file);
    this.exportAll.addEventListener('click', () => this.download());
    this.importButton.addEventListener('click', () => this.file.click());
    this.file.addEventListener('change', () => {
      const chosen = this.file.files?.[0];
      this.file.value = '';
      if (chosen) void this.read(chosen);
    });
    onLangChange(() => this.translate());
    this.translate();
  }

  /** Buttons follow the store and the list (nothing to export from an empty one). */
  update(): void {
    const store = this.hooks.store();
    this.exportAll.disabled = !store || this.hooks.gaits().length === 0;
    this.importButton.disabled = !store;
  }

  showPersist(state: PersistState): void {
    this.persist = state;
    this.translate();
  }

  private translate(): void {
    this.exportAll.textContent = t('savedExportAll');
    this.importButton.textContent = t('savedImport');
    const keys: Record<PersistState, MessageKey | null> = { unknown: null, asking: 'persistAsking', granted: 'persistGranted', denied: 'persistDenied', unsupported: 'persistUnsupported' };
    const key = keys[this.persist];
    this.persistNote.hidden = key === null;
    this.persistNote.dataset.state = this.persist;
    this.persistNote.textContent = key ? t(key) : '';
  }

  private download(): void {
    void this.files.get().then(
      (f) => f.saveCollection(this.hooks.gaits(), (text) => this.hooks.notify(text)),
      () => undefined,
    );
  }

  private async read(file: File): Promise<void> {
    const store = this.hooks.store();
    if (!store) return;
    this.importButton.disabled = true;
    try {
      await (await this.files.get()).readCollection(store, file, this.hooks);
    } catch {
      // The card has said that the file's code could not load.
    } finally {
      this.update();
    }
  }
}
