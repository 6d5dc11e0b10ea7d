// A collection file: every saved gait in one JSON file ("Export all"), read back by
// "Import" into any browser's collection. Reading it trusts nothing: a file too large, cut short,
// from another program or a newer version is refused whole, with nothing changed; entries that
// are not gaits are left out one by one and named, the good ones kept; a gait whose genome code is
// already in the collection is not added twice. The merge is one IndexedDB transaction, so a
// failure half-way (storage full) adds nothing.
import type { DefaultTitle, GaitStore, NewGait, SavedGait } from './db';

/** What the file says it is. */
export const COLLECTION_FORMAT = 'sanwalk-gaits';
/** The version this page writes and reads. */
export const COLLECTION_VERSION = 1;
/** The largest file read (a saved gait is about 1 KB: room for some ten thousand). */
export const MAX_COLLECTION_BYTES = 10 * 1024 * 1024;

/** A collection file's fields: the gaits as stored, without their ids (each browser numbers its own). */
export interface CollectionFile {
  format: typeof COLLECTION_FORMAT;
  version: number;
  exportedAt: string;
  count: number;
  gaits: NewGait[];
}

/** The file's text for `gaits` (the list's order, newest first). */
export function collectionText(gaits: readonly SavedGait[], now = new Date()): string {
  const file: CollectionFile = {
    format: COLLECTION_FORMAT,
    version: COLLECTION_VERSION,
    exportedAt: now.toISOString(),
    count: gaits.length,
    gaits: gaits.map(({ id: _id, ...gait }) => ({ ...gait, metrics: [...gait.metrics] })),
  };
  return `${JSON.stringify(file, null, 1)}\n`;
}

/** Why a whole file is refused (nothing is changed): the page says it in words (`importProblemKey`). */
export type FileProblem =
  | { kind: 'tooLarge'; bytes: number }
  | { kind: 'empty' }
  | { kind: 'damaged'; what: 'notJson' | 'noList' }
  | { kind: 'oneGait' }
  | { kind: 'foreign' }
  | { kind: 'badVersion'; version: string }
  | { kind: 'newer'; version: number }
  | { kind: 'count'; said: number; held: number }
  | { kind: 'noGaits'; bad: EntryProblem[]; entries: number };

/** Why one entry was left out: its place in the file (from 1) and which field is wrong. */
export interface EntryProblem {
  entry: number;
  /** 'notObject', 'code' (none, or not one the kernel reads: `message`), or a field's name. */
  field: string;
  message?: string;
}

/** What a file holds once read: gaits to merge and the entries left out, or why it is refused. */
export type ReadCollection = { ok: true; gaits: NewGait[]; bad: EntryProblem[]; entries: number } | { ok: false; problem: FileProblem };

/** Whether a genome code is one the kernel reads: null if so, else what is wrong with it. */
export type CodeCheck = (code: string) => Promise<string | null>;

/** Reads a collection file's text (`bytes` long), checking everything before anything is kept. */
export async function readCollection(text: string, bytes: number, checkCode: CodeCheck): Promise<ReadCollection> {
  if (bytes > MAX_COLLECTION_BYTES) return { ok: false, problem: { kind: 'tooLarge', bytes } };
  if (text.trim() === '') return { ok: false, problem: { kind: 'empty' } };
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    // The parser's own words ("Bad control character … position 33") mean nothing to a person:
    // the message says in plain words what is wrong.
    return { ok: false, problem: { kind: 'damaged', what: 'notJson' } };
  }
  const problem = fileProblem(value);
  if (problem) return { ok: false, problem };
  const entries = (value as { gaits: unknown[] }).gaits;
  const gaits: NewGait[] = [];
  const bad: EntryProblem[] = [];
  for (const [i, entry] of entries.entries()) {
    const read = await readEntry(entry, i + 1, checkCode);
    if ('gait' in read) gaits.push(read.gait);
    else bad.push(read.problem);
  }
  if (gaits.length === 0 && bad.length > 0) return { ok: false, problem: { kind: 'noGaits', bad, entries: entries.length } };
  return { ok: true, gaits, bad, entries: entries.length };
}

/** What is wrong with the file as a whole, or null. */
function fileProblem(value: unknown): FileProblem | null {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return { kind: 'foreign' };
  const file = value as Partial<Record<keyof CollectionFile, unknown>> & { code?: unknown; metrics?: unknown };
  if (file.format !== COLLECTION_FORMAT) {
    // One gait's JSON (a saved gait's Export, `sanwalk evolve --out`): ours, but not a collection.
    return typeof file.code === 'string' && typeof file.metrics === 'object' ? { kind: 'oneGait' } : { kind: 'foreign' };
  }
  const version = file.version;
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) return { kind: 'badVersion', version: JSON.stringify(version) ?? 'none' };
  if (version > COLLECTION_VERSION) return { kind: 'newer', version };
  if (!Array.isArray(file.gaits)) return { kind: 'damaged', what: 'noList' };
  if (typeof file.count !== 'number' || file.count !== file.gaits.length) return { kind: 'count', said: typeof file.count === 'number' ? file.count : Number.NaN, held: file.gaits.length };
  return null;
}

const TITLES: readonly (DefaultTitle | null)[] = ['generation', 'link', 'run', null];
const CODE = /^[A-Za-z0-9_-]{1,4000}$/;

/** One entry as a gait, or the first field that is wrong with it. */
async function readEntry(entry: unknown, index: number, checkCode: CodeCheck): Promise<{ gait: NewGait } | { problem: EntryProblem }> {
  const bad = (field: string, message?: string): { problem: EntryProblem } => ({ problem: { entry: index, field, ...(message ? { message } : {}) } });
  if (typeof entry !== 'object' || entry === null || Array.isArray(entry)) return bad('notObject');
  const g = entry as Record<string, unknown>;
  if (typeof g.code !== 'string' || !CODE.test(g.code)) return bad('code');
  const num = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
  const whole = (v: unknown, min: number): v is number => num(v) && Number.isInteger(v) && v >= min;
  const asked = (v: unknown): boolean => v === undefined || v === null || num(v);
  const checks: [string, boolean][] = [
    ['name', typeof g.name === 'string' && g.name.length <= 200],
    ['target', num(g.target) && g.target > 0 && g.target <= 5],
    ['cadence', asked(g.cadence)],
    ['kneeLift', asked(g.kneeLift)],
    ['seed', whole(g.seed, 0)],
    ['pop', whole(g.pop, 0)],
    ['gens', whole(g.gens, 0)],
    ['generation', whole(g.generation, -1)],
    // JSON has no NaN: a metric that was not a number is written as null.
    ['metrics', Array.isArray(g.metrics) && g.metrics.length <= 1000 && g.metrics.every((m) => m === null || num(m))],
    ['excludedReason', typeof g.excludedReason === 'string'],
    ['kind', g.kind === 'saved' || g.kind === 'run'],
    ['savedAt', num(g.savedAt)],
    ['defaultTitle', g.defaultTitle === undefined || TITLES.includes(g.defaultTitle as DefaultTitle | null)],
  ];
  const wrong = checks.find(([, ok]) => !ok);
  if (wrong) return bad(wrong[0]);
  const codeProblem = await checkCode(g.code);
  if (codeProblem !== null) return bad('code', codeProblem);
  const gait: NewGait = {
    name: g.name as string,
    code: g.code,
    target: g.target as number,
    seed: g.seed as number,
    pop: g.pop as number,
    gens: g.gens as number,
    generation: g.generation as number,
    metrics: (g.metrics as (number | null)[]).map((m) => (m === null ? Number.NaN : m)),
    excludedReason: g.excludedReason as string,
    kind: g.kind as 'saved' | 'run',
    savedAt: g.savedAt as number,
  };
  if (g.cadence !== undefined) gait.cadence = g.cadence as number | null;
  if (g.kneeLift !== undefined) gait.kneeLift = g.kneeLift as number | null;
  if (g.defaultTitle !== undefined) gait.defaultTitle = g.defaultTitle as DefaultTitle | null;
  return { gait };
}

/** What an import did: gaits added, those already there (same genome code), entries left out. */
export interface ImportResult {
  added: number;
  duplicates: number;
  bad: EntryProblem[];
}

/** Reads the file (not at all when it is too large) and merges its gaits into `store`: nothing
 *  at all if the file is refused. */
export async function importCollection(store: GaitStore, file: Pick<Blob, 'size' | 'text'>, checkCode: CodeCheck): Promise<ImportResult | { problem: FileProblem }> {
  if (file.size > MAX_COLLECTION_BYTES) return { problem: { kind: 'tooLarge', bytes: file.size } };
  const read = await readCollection(await file.text(), file.size, checkCode);
  if (!read.ok) return { problem: read.problem };
  const { added, duplicates } = await store.merge(read.gaits);
  return { added, duplicates, bad: read.bad };
}
