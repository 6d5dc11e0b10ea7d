// The saved-gaits panel's collection row: "Export all" writes every saved gait to one
// file, "Import…" reads one back (collection.ts says what is refused and why), and a line says
// whether the browser promised to keep the site's data (persist.ts).
import { t, onLangChange, type MessageKey } from '../lib/i18n';
import { el, saveBlob } from '../lib/dom';
import { service } from '../evolve/page/service';
import { errorMessage } from '../lib/errors';
import type { GaitStore, SavedGait } from './db';
import { COLLECTION_VERSION, MAX_COLLECTION_BYTES, collectionText, importCollection, type EntryProblem, type FileProblem, type ImportResult } from './collection';
import type { PersistState } from './persist';

export interface CollectionHooks {
  store(): GaitStore | null;
  gaits(): readonly SavedGait[];
  /** Says an outcome in the card's message line (`error`: a file refused or unread). */
  notify(text: string, error?: boolean): void;
  /** The collection changed here: read it again and tell the other tabs. */
  changed(): Promise<void>;
}

/** At most this many entries left out are named one by one. */
const NAMED = 5;

export class CollectionRow {
  readonly row = el('div', 'saved-collection');
  private readonly exportAll = el('button', 'saved-export-all');
  private readonly importButton = el('button', 'saved-import');
  private readonly file = el('input');
  readonly persistNote = el('p', 'saved-persist');
  private persist: PersistState = 'unknown';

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
    const gaits = this.hooks.gaits();
    const now = new Date();
    const name = `sanwalk-gaits-${now.toISOString().slice(0, 10)}.json`;
    saveBlob(new Blob([collectionText(gaits, now)], { type: 'application/json' }), name);
    this.hooks.notify(t('collectionExported', { n: gaits.length, file: name }));
  }

  private async read(file: File): Promise<void> {
    const store = this.hooks.store();
    if (!store) return;
    this.importButton.disabled = true;
    try {
      const kernel = await service();
      const checkCode = (code: string): Promise<string | null> =>
        kernel.decodeCode(code).then(
          () => null,
          (e: unknown) => errorMessage(e),
        );
      const result = await importCollection(store, file, checkCode);
      if ('problem' in result) this.hooks.notify(problemText(file.name, result.problem), true);
      else {
        if (result.added > 0) await this.hooks.changed();
        this.hooks.notify(importedText(file.name, result));
      }
    } catch (error) {
      this.hooks.notify(t('importFailed', { file: file.name, message: errorMessage(error) }), true);
    } finally {
      this.update();
    }
  }
}

/** Entries left out, in words: the first few by place and reason, then how many more. */
function entriesText(bad: readonly EntryProblem[]): string {
  const why = (p: EntryProblem): string => {
    if (p.field === 'notObject') return t('entryNotObject');
    if (p.field === 'code') return p.message ? t('entryCodeWhy', { message: p.message }) : t('entryCode');
    return t('entryField', { field: p.field });
  };
  const named = bad.slice(0, NAMED).map((p) => t('importEntry', { i: p.entry, why: why(p) }));
  if (bad.length > NAMED) named.push(t('importMore', { n: bad.length - NAMED }));
  return named.join(', ');
}

/** Why a whole file was refused (nothing was changed). */
export function problemText(file: string, p: FileProblem): string {
  switch (p.kind) {
    case 'tooLarge':
      return t('importTooLarge', { file, size: (p.bytes / 1024 / 1024).toFixed(1), max: MAX_COLLECTION_BYTES / 1024 / 1024 });
    case 'empty':
      return t('importEmpty', { file });
    case 'damaged':
      return t(p.what === 'noList' ? 'importNoList' : 'importDamaged', { file });
    case 'oneGait':
      return t('importOneGait', { file });
    case 'foreign':
      return t('importForeign', { file });
    case 'badVersion':
      return t('importBadVersion', { file, version: p.version });
    case 'newer':
      return t('importNewer', { file, version: p.version, known: COLLECTION_VERSION });
    case 'count':
      return t('importCount', { file, said: Number.isNaN(p.said) ? '?' : p.said, held: p.held });
    case 'noGaits':
      return t('importNoGaits', { file, n: p.entries, list: entriesText(p.bad) });
  }
}

/** What an import kept and what it did not. */
export function importedText(file: string, r: ImportResult): string {
  const parts = [t('importDone', { file, added: r.added })];
  if (r.duplicates > 0) parts.push(t('importDuplicates', { n: r.duplicates }));
  if (r.bad.length > 0) parts.push(t('importLeftOut', { n: r.bad.length, list: entriesText(r.bad) }));
  return parts.join(' ');
}
