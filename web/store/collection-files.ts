// A collection to a file and back, for the saved-gaits card's row (collection-panel.ts): "Export
// all" writes every saved gait to one file, "Import…" reads one back (collection.ts says what is
// refused and why), each outcome said in the card's words.
import { t } from '../lib/i18n';
import { saveBlob } from '../lib/dom';
import { service } from '../evolve/page/service';
import { errorMessage } from '../lib/errors';
import type { GaitStore, SavedGait } from './db';
import { COLLECTION_VERSION, MAX_COLLECTION_BYTES, collectionText, importCollection, type EntryProblem, type FileProblem, type ImportResult } from './collection';

/** Where an import's outcome goes (collection-panel.ts's hooks). */
export interface CollectionOutcome {
  /** Says an outcome in the card's message line (`error`: a file refused or unread). */
  notify(text: string, error?: boolean): void;
  /** The collection changed here: read it again and tell the other tabs. */
  changed(): Promise<void>;
}

/** At most this many entries left out are named one by one. */
const NAMED = 5;

/** Saves every gait to one file, and says so. */
export function saveCollection(gaits: readonly SavedGait[], notify: (text: string) => void): void {
  const now = new Date();
  const name = `sanwalk-gaits-${now.toISOString().slice(0, 10)}.json`;
  saveBlob(new Blob([collectionText(gaits, now)], { type: 'application/json' }), name);
  notify(t('collectionExported', { n: gaits.length, file: name }));
}

/** Reads a collection file into `store`, each code checked by the kernel, and says what came of it. */
export async function readCollection(store: GaitStore, file: File, hooks: CollectionOutcome): Promise<void> {
  try {
    const kernel = await service();
    const checkCode = (code: string): Promise<string | null> =>
      kernel.decodeCode(code).then(
        () => null,
        (e: unknown) => errorMessage(e),
      );
    const result = await importCollection(store, file, checkCode);
    if ('problem' in result) hooks.notify(problemText(file.name, result.problem), true);
    else {
      if (result.added > 0) await hooks.changed();
      hooks.notify(importedText(file.name, result));
    }
  } catch (error) {
    hooks.notify(t('importFailed', { file: file.name, message: errorMessage(error) }), true);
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
