// The user's work in IndexedDB: saved gaits (those saved by hand and the best of every finished
// run) and the checkpoints of unfinished runs, one per run (each tab runs its own). IndexedDB may be missing or refuse to open
// (private mode, a blocked profile) or be full (the `idb` library wraps its requests in promises): every failure becomes a StoreError saying which,
// so the page can say so and keep running without storage.
import { type DBSchema, type IDBPDatabase, wrap } from 'idb';
import type { RunCheckpoint } from '../evolve/page/run-controller';
import { lang, loadLanguage, tIn, type Lang } from '../lib/i18n';

const DB_NAME = 'sanwalk';
const DB_VERSION = 1;
const GAITS = 'gaits' as const;
const RUN = 'run' as const;
/** The key the RUN store's one checkpoint had before each run kept its own: such a
 *  record is read as one more unfinished run, whose id is this key. */
export const LEGACY_RUN = 'current';

export type StoreErrorKind = 'unavailable' | 'full' | 'failed';

export class StoreError extends Error {
  override name = 'StoreError';
  constructor(
    readonly kind: StoreErrorKind,
    message: string,
  ) {
    super(message);
  }
}

/** A gait kept in the "Saved gaits" list. */
export interface SavedGait {
  id: number;
  name: string;
  /** Genome code (base64url of the codec bytes). */
  code: string;
  /** Target step length (m) it was evolved and evaluated at. */
  target: number;
  /** The style targets of the run it came from (null or absent: not asked; records saved
   *  before the style targets have none). */
  cadence?: number | null;
  kneeLift?: number | null;
  /** The run it came from (0 when not from a run, e.g. a shared link). */
  seed: number;
  pop: number;
  gens: number;
  /** Generation it was best in (from 0), -1 if not from a run. */
  generation: number;
  /** The kernel's metrics of the genome (`metricsLen()` f64s, docs/interface.md order). */
  metrics: number[];
  /** The exclusion reason's name ('' when not excluded). */
  excludedReason: string;
  kind: 'saved' | 'run';
  savedAt: number;
  /** Which default title it has, drawn from its fields in the page's language (`gaitTitle`), or
   *  null: `name` is a title the person typed. Absent in records saved before titles followed
   *  the language; `list()` tells them apart by their name (`upgradeGait`). */
  defaultTitle?: DefaultTitle | null;
}

/** The default titles: a run's generation, a gait from a link, the best of a finished run. */
export type DefaultTitle = 'generation' | 'link' | 'run';
const DEFAULT_TITLES: readonly DefaultTitle[] = ['generation', 'link', 'run'];
const LANGS: readonly Lang[] = ['en', 'ja'];

type TitleParts = Pick<SavedGait, 'target' | 'seed' | 'pop' | 'gens' | 'generation'>;

/** A gait's default title `which` in `language` (the page's by default), from its fields. */
export function defaultTitle(gait: TitleParts, which: DefaultTitle, language: Lang = lang()): string {
  if (which === 'generation') return tIn(language, 'savedNameGeneration', { g: gait.generation + 1, seed: gait.seed });
  if (which === 'link') return tIn(language, 'savedNameLink');
  // The generations the run ran: more than the asked `gens` (which its links keep) once the
  // person bred from favourites at an end and it went on past it.
  return tIn(language, 'savedNameRun', { target: gait.target.toFixed(2), seed: gait.seed, pop: gait.pop, gens: Math.max(gait.gens, gait.generation + 1) });
}

/** The title a saved gait shows: its default one in the page's language, or the one typed. */
export function gaitTitle(gait: TitleParts & Pick<SavedGait, 'name' | 'defaultTitle'>): string {
  return gait.defaultTitle ? defaultTitle(gait, gait.defaultTitle) : gait.name;
}

/** A saved gait in today's shape: a record from before titles followed the language has only
 *  its title as then shown; if that is a default title in either language it is one again, else
 *  it was typed. Migrated on read (the record is rewritten only by a rename). */
export function upgradeGait(gait: SavedGait): SavedGait {
  if (gait.defaultTitle !== undefined) return gait;
  for (const which of DEFAULT_TITLES) for (const language of LANGS) if (gait.name === defaultTitle(gait, which, language)) return { ...gait, defaultTitle: which };
  return { ...gait, defaultTitle: null };
}

export type NewGait = Omit<SavedGait, 'id'>;

/** A checkpoint as stored: the population as plain bytes (structured clone keeps Uint8Array). */
export interface StoredCheckpoint extends RunCheckpoint {
  savedAt: number;
}

/** An unfinished run as stored: its id (the RUN store's key, the name of its Web Lock) and its
 *  latest checkpoint. */
export interface UnfinishedRun {
  id: string;
  checkpoint: StoredCheckpoint;
}

function describe(error: unknown): string {
  if (error instanceof DOMException) return `${error.name}: ${error.message}`;
  if (error instanceof Error) return error.message;
  return String(error);
}

/** A failure of a read or write, classified: a full disk is not the same message as a bug. */
function classify(error: unknown): StoreError {
  if (error instanceof StoreError) return error;
  const name = error instanceof DOMException || error instanceof Error ? error.name : '';
  if (name === 'QuotaExceededError') return new StoreError('full', describe(error));
  if (name === 'InvalidStateError' || name === 'SecurityError' || name === 'UnknownError') return new StoreError('unavailable', describe(error));
  return new StoreError('failed', describe(error));
}

/** The database's schema, for idb's typed transactions. */
interface SanwalkDb extends DBSchema {
  gaits: { key: number; value: SavedGait };
  run: { key: string; value: unknown };
}

type Db = IDBPDatabase<SanwalkDb>;

export class GaitStore {
  private constructor(private readonly db: Db) {}

  /** Opens (creating if needed) the database; a StoreError of kind 'unavailable' if it cannot. */
  static async open(factory: IDBFactory | null | undefined = globalThis.indexedDB): Promise<GaitStore> {
    if (!factory) throw new StoreError('unavailable', 'this browser offers no IndexedDB');
    let req: IDBOpenDBRequest;
    try {
      req = factory.open(DB_NAME, DB_VERSION);
    } catch (error) {
      throw new StoreError('unavailable', describe(error));
    }
    // idb's openDB() always opens the global indexedDB; wrapping the request keeps the factory
    // a parameter (tests pass one that fails) with idb's promises for everything after.
    const blocked = new Promise<never>((_, reject) => {
      req.addEventListener('blocked', () => reject(new StoreError('unavailable', 'another tab holds an older version of the database open')));
    });
    req.addEventListener('upgradeneeded', () => {
      const db = req.result;
      if (!db.objectStoreNames.contains(GAITS)) db.createObjectStore(GAITS, { keyPath: 'id', autoIncrement: true });
      if (!db.objectStoreNames.contains(RUN)) db.createObjectStore(RUN);
    });
    let db: Db;
    try {
      db = (await Promise.race([wrap(req), blocked])) as unknown as Db;
    } catch (error) {
      const e = classify(error);
      throw e.kind === 'full' ? e : new StoreError('unavailable', e.message);
    }
    // Another tab upgrading the schema: let it, this tab's store stops working (writes fail
    // with a message) rather than blocking that tab.
    db.addEventListener('versionchange', () => db.close());
    return new GaitStore(db);
  }

  /** Runs `body`, turning any failure into a StoreError. */
  private async guard<T>(body: () => Promise<T>): Promise<T> {
    try {
      return await body();
    } catch (error) {
      throw classify(error);
    }
  }

  /** Saved gaits, newest first. */
  async list(): Promise<SavedGait[]> {
    const stored = await this.guard(() => this.db.getAll(GAITS));
    // A record from before titles followed the language is told apart by its name in each.
    if (stored.some((g) => g.defaultTitle === undefined)) await Promise.all(LANGS.map(loadLanguage));
    const all = stored.map(upgradeGait);
    return all.sort((a, b) => b.savedAt - a.savedAt || b.id - a.id);
  }

  async add(gait: NewGait): Promise<number> {
    // `id` is left out so the store assigns it.
    return this.guard(async () => {
      const tx = this.db.transaction(GAITS, 'readwrite');
      const key = await tx.store.add({ ...gait, metrics: [...gait.metrics] } as SavedGait);
      await tx.done;
      return Number(key);
    });
  }

  /** Adds the gaits whose genome code is not in the collection yet, all in one transaction (a
   *  failure adds none; another tab's import cannot come between the look and the adds). */
  async merge(gaits: readonly NewGait[]): Promise<{ added: number; duplicates: number }> {
    return this.guard(async () => {
      const tx = this.db.transaction(GAITS, 'readwrite');
      const have = new Set((await tx.store.getAll()).map((g) => g.code));
      let added = 0;
      for (const gait of gaits) {
        if (have.has(gait.code)) continue;
        // Two entries of one file with one code are both kept: the collection they came from
        // held both (the same gait saved twice, under two names).
        await tx.store.add({ ...gait, metrics: [...gait.metrics] } as SavedGait);
        added++;
      }
      await tx.done;
      return { added, duplicates: gaits.length - added };
    });
  }

  /** Renames a saved gait: the read and the write in one transaction, so nothing can come
   *  between them (another tab deleting or renaming it). */
  async rename(id: number, name: string): Promise<void> {
    await this.guard(async () => {
      const tx = this.db.transaction(GAITS, 'readwrite');
      const gait = await tx.store.get(id);
      if (!gait) {
        tx.abort();
        await tx.done.catch(() => undefined);
        throw new StoreError('failed', `no saved gait ${id}`);
      }
      // A title typed is kept as typed, in every language.
      await tx.store.put({ ...gait, name, defaultTitle: null });
      await tx.done;
    });
  }

  /** Puts a deleted gait back as it was, under its own id (Undo after Delete). */
  async restore(gait: SavedGait): Promise<void> {
    await this.guard(async () => {
      const tx = this.db.transaction(GAITS, 'readwrite');
      await tx.store.put({ ...gait, metrics: [...gait.metrics] });
      await tx.done;
    });
  }

  async remove(id: number): Promise<void> {
    await this.guard(async () => {
      const tx = this.db.transaction(GAITS, 'readwrite');
      await tx.store.delete(id);
      await tx.done;
    });
  }

  /** Stores the latest checkpoint of run `id` (replacing its earlier one; other runs' stay). */
  async saveCheckpoint(checkpoint: RunCheckpoint, id: string): Promise<void> {
    const stored: StoredCheckpoint = {
      settings: { ...checkpoint.settings },
      start: { generation: checkpoint.start.generation, population: checkpoint.start.population.slice() },
      history: checkpoint.history.map((h) => ({ ...h, excluded: [...h.excluded] })),
      bestCode: checkpoint.bestCode,
      picks: (checkpoint.picks ?? []).map((p) => ({ generation: p.generation, codes: [...p.codes] })),
      savedAt: Date.now(),
    };
    // A run that went on past its end (a pick there) resumes with its generations then.
    if (checkpoint.generations !== undefined) stored.generations = checkpoint.generations;
    if (checkpoint.archive) stored.archive = { genomes: checkpoint.archive.genomes.slice(), metrics: checkpoint.archive.metrics.slice() };
    // Resolves when the transaction commits (so the checkpoint is really stored).
    await this.guard(async () => {
      const tx = this.db.transaction(RUN, 'readwrite');
      await tx.store.put(stored, id);
      await tx.done;
    });
  }

  /** Run `id`'s checkpoint, or null; a stored record that does not look like one counts as none.
   *  One stored by an older page is read in today's shape (`upgradeCheckpoint`). */
  async loadCheckpoint(id: string): Promise<StoredCheckpoint | null> {
    const c = upgradeCheckpoint(await this.guard(() => this.db.get(RUN, id)));
    return isCheckpoint(c) ? c : null;
  }

  /** Every unfinished run, newest checkpoint first (records that are no checkpoint left out). */
  async unfinishedRuns(): Promise<UnfinishedRun[]> {
    const { keys, values } = await this.guard(async () => {
      const tx = this.db.transaction(RUN, 'readonly');
      const [k, v] = await Promise.all([tx.store.getAllKeys(), tx.store.getAll()]);
      await tx.done;
      return { keys: k, values: v };
    });
    const runs: UnfinishedRun[] = [];
    keys.forEach((key, i) => {
      const c = upgradeCheckpoint(values[i]);
      if (isCheckpoint(c)) runs.push({ id: String(key), checkpoint: c });
    });
    return runs.sort((a, b) => (b.checkpoint.savedAt ?? 0) - (a.checkpoint.savedAt ?? 0));
  }

  async clearCheckpoint(id: string): Promise<void> {
    await this.guard(async () => {
      const tx = this.db.transaction(RUN, 'readwrite');
      await tx.store.delete(id);
      await tx.done;
    });
  }
}

/**
 * A stored checkpoint in today's shape. Pages before the settings were one type stored the asked
 * step length as `settings.stepLength`; it is `settings.target` now (`stepLength` is only ever an
 * achieved value), so an unfinished run saved by such a page still resumes. Migrated on read, not
 * in a schema upgrade: the record is rewritten by the run's next checkpoint anyway. Anything else
 * is returned as it is, for `isCheckpoint` to judge.
 */
export function upgradeCheckpoint(value: unknown): unknown {
  if (typeof value !== 'object' || value === null) return value;
  let settings = (value as { settings?: unknown }).settings;
  if (typeof settings !== 'object' || settings === null) return value;
  let upgraded = value as Record<string, unknown>;
  if (!('target' in settings) && 'stepLength' in settings) {
    const { stepLength, ...rest } = settings as Record<string, unknown>;
    settings = { ...rest, target: stepLength };
    upgraded = { ...upgraded, settings };
  }
  // Runs saved before the style targets and picks asked for neither.
  if (!('cadence' in (settings as object)) || !('kneeLift' in (settings as object))) {
    upgraded = { ...upgraded, settings: { cadence: null, kneeLift: null, ...(settings as object) } };
  }
  if (!('picks' in upgraded)) upgraded = { ...upgraded, picks: [] };
  return upgraded;
}

/** Checks a stored checkpoint's shape: it may come from an older version of the app. */
export function isCheckpoint(value: unknown): value is StoredCheckpoint {
  if (typeof value !== 'object' || value === null) return false;
  const c = value as Partial<StoredCheckpoint>;
  const s = c.settings;
  const num = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
  const asked = (v: unknown): boolean => v === null || num(v);
  const picks = (v: unknown): boolean =>
    v === undefined || (Array.isArray(v) && v.every((p) => typeof p === 'object' && p !== null && num(p.generation) && Array.isArray(p.codes) && p.codes.every((c: unknown) => typeof c === 'string')));
  return (
    !!s &&
    num(s.target) &&
    asked(s.cadence) &&
    asked(s.kneeLift) &&
    picks(c.picks) &&
    num(s.population) &&
    num(s.generations) &&
    num(s.seed) &&
    num(s.workers) &&
    !!c.start &&
    num(c.start.generation) &&
    c.start.population instanceof Uint8Array &&
    typeof c.bestCode === 'string' &&
    (c.generations === undefined || (num(c.generations) && c.generations >= s.generations)) &&
    c.start.generation > 0 &&
    c.start.generation < (c.generations ?? s.generations) &&
    Array.isArray(c.history) &&
    c.history.length === c.start.generation &&
    c.history.every((h) => typeof h === 'object' && h !== null && num(h.generation) && Array.isArray(h.excluded))
  );
}

/**
 * Writes the latest checkpoint of this tab's run without queueing every generation's: while one
 * write is in flight, newer checkpoints replace each other and only the last is written after
 * it. Each run has its own record (`begin` names it), so runs in other tabs are never touched.
 */
export class CheckpointWriter {
  private writing: Promise<void> | null = null;
  private pending: RunCheckpoint | null = null;
  /** Bumped by begin() and clear(): a write that started before must not bring a run back. */
  private epoch = 0;
  /** The run written to, and what is awaited before its first write (this tab holding its lock). */
  private run: { id: string; held: Promise<unknown> } | null = null;
  /** The generation the stored checkpoint resumes at (its `start.generation`), -1 if none:
   *  what a reload would offer (the e2e tests wait on it, `window.__sanwalkStore`). */
  stored = -1;

  constructor(
    private readonly store: GaitStore,
    private readonly onError: (error: StoreError) => void,
  ) {}

  /** The run this tab writes, or null. */
  get runId(): string | null {
    return this.run?.id ?? null;
  }

  /** From now on checkpoints are run `id`'s, written once `held` settles; the run written so far
   *  (this tab's previous one, replaced) is forgotten. Resolves once it is. */
  begin(id: string, held: Promise<unknown> = Promise.resolve()): Promise<void> {
    const previous = this.run;
    this.epoch++;
    this.pending = null;
    this.stored = -1;
    this.run = { id, held };
    return previous && previous.id !== id ? this.forget(previous.id) : Promise.resolve();
  }

  /** Stops writing this tab's run and keeps its checkpoint, for another tab or a reload to resume
   *  (the tab could not take it up after all). */
  leave(): void {
    this.run = null;
    this.epoch++;
    this.pending = null;
    this.stored = -1;
  }

  /** Taken when a checkpoint is made; a write with a ticket from before clear() is dropped. */
  ticket(): number {
    return this.epoch;
  }

  write(checkpoint: RunCheckpoint, ticket = this.epoch): void {
    // Made before the run finished or was reset: writing it would bring the run back.
    if (ticket !== this.epoch || !this.run) return;
    this.pending = checkpoint;
    if (!this.writing) this.writing = this.drain();
  }

  private async drain(): Promise<void> {
    while (this.pending && this.run) {
      const next = this.pending;
      this.pending = null;
      const epoch = this.epoch;
      const run = this.run;
      try {
        await run.held;
        if (epoch !== this.epoch) continue;
        await this.store.saveCheckpoint(next, run.id);
        // A run forgotten meanwhile is deleted by forget(), which waits for this write.
        if (epoch === this.epoch) this.stored = next.start.generation;
      } catch (error) {
        this.onError(classify(error));
      }
    }
    this.writing = null;
  }

  /** Forgets this tab's run (finished, reset): its checkpoint is deleted once any write under
   *  way is done, so nothing brings it back. */
  async clear(): Promise<void> {
    const run = this.run;
    this.run = null;
    this.epoch++;
    this.pending = null;
    this.stored = -1;
    if (run) await this.forget(run.id);
  }

  private async forget(id: string): Promise<void> {
    await this.flush();
    try {
      await this.store.clearCheckpoint(id);
    } catch (error) {
      this.onError(classify(error));
    }
  }

  /** Resolves once everything written so far is stored. */
  async flush(): Promise<void> {
    while (this.writing) await this.writing;
  }
}
