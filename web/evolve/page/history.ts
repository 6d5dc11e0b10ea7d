// A run's history, one row per generation, kept in columns of typed arrays sized for the whole
// run when it starts. A long run then holds its history in memory it asked for at the start,
// a few dozen bytes a generation, instead of growing one object (and its boxed numbers and
// count array) per generation for as long as it runs: scripts/heap-check.mjs measured those
// objects as the largest part of the page's heap growth over 500 generations.

/** One generation of a run, as the page's status, the checkpoint and the exports give it. */
export interface HistoryPoint {
  generation: number;
  best: number;
  mean: number;
  /** The generation's best individual's mean step length and distance walked (m). */
  stepLength: number;
  distance: number;
  /** How many individuals of the generation were excluded, by exclusion code (index 0: none);
   *  as long as the highest code that occurred, plus one. */
  excluded: number[];
  /** Distinct walks in the run's gait archive after this generation (the diversity curve). */
  archived: number;
}

/** Exclusion codes a row has room for: the kernel's are 0-4 (docs/interface.md). */
export const EXCLUSION_CODES = 8;

export class RunHistory {
  private rows = 0;
  private capacity_: number;
  private best: Float64Array;
  private mean: Float64Array;
  private stepLength: Float64Array;
  private distance: Float64Array;
  private archived: Float64Array;
  /** `EXCLUSION_CODES` counts per row. */
  private excluded: Uint32Array;

  /** Room for `capacity` generations (generation g is row g): a run's whole length. */
  constructor(capacity: number) {
    if (!Number.isInteger(capacity) || capacity < 0) throw new RangeError(`history capacity must be a whole number ≥ 0, got ${capacity}`);
    this.capacity_ = capacity;
    this.best = new Float64Array(capacity);
    this.mean = new Float64Array(capacity);
    this.stepLength = new Float64Array(capacity);
    this.distance = new Float64Array(capacity);
    this.archived = new Float64Array(capacity);
    this.excluded = new Uint32Array(capacity * EXCLUSION_CODES);
  }

  /** Generations the history has room for. */
  get capacity(): number {
    return this.capacity_;
  }

  /** Makes room for `capacity` generations, keeping the rows: a run that went on past its end
   *  (a pick there) asks for its new length once. */
  reserve(capacity: number): void {
    if (!Number.isInteger(capacity) || capacity <= this.capacity_) return;
    const more = <T extends Float64Array | Uint32Array>(a: T, n: number): T => {
      const b = new (a.constructor as new (n: number) => T)(n);
      b.set(a);
      return b;
    };
    this.best = more(this.best, capacity);
    this.mean = more(this.mean, capacity);
    this.stepLength = more(this.stepLength, capacity);
    this.distance = more(this.distance, capacity);
    this.archived = more(this.archived, capacity);
    this.excluded = more(this.excluded, capacity * EXCLUSION_CODES);
    this.capacity_ = capacity;
  }

  /** A history of `capacity` rows holding these points (a saved run's, in generation order). */
  static from(points: readonly HistoryPoint[], capacity: number): RunHistory {
    const history = new RunHistory(Math.max(capacity, points.length));
    for (const p of points) history.push(p);
    return history;
  }

  /** Generations recorded: they are generations 0 .. length-1. */
  get length(): number {
    return this.rows;
  }

  /** Records the next generation (`point.generation` must be `length`). Exclusion codes past
   *  the row's room are kernel bugs, not counts to keep: they count as not excluded. */
  push(point: Omit<HistoryPoint, 'excluded'> & { excluded: ArrayLike<number> }): void {
    const i = this.rows;
    if (i >= this.capacity) throw new RangeError(`history is full (${this.capacity} generations)`);
    if (point.generation !== i) throw new RangeError(`expected generation ${i}, got ${point.generation}`);
    this.best[i] = point.best;
    this.mean[i] = point.mean;
    this.stepLength[i] = point.stepLength;
    this.distance[i] = point.distance;
    this.archived[i] = point.archived;
    const row = i * EXCLUSION_CODES;
    for (let c = 0; c < point.excluded.length; c++) {
      const n = point.excluded[c]!;
      this.excluded[row + (c < EXCLUSION_CODES ? c : 0)] += n;
    }
    this.rows++;
  }

  /** Generation `g` as a point (a new object: the history keeps no objects). */
  at(g: number): HistoryPoint {
    if (!Number.isInteger(g) || g < 0 || g >= this.rows) throw new RangeError(`no generation ${g} in a history of ${this.rows}`);
    const row = this.excluded.subarray(g * EXCLUSION_CODES, (g + 1) * EXCLUSION_CODES);
    let codes = EXCLUSION_CODES;
    while (codes > 1 && row[codes - 1] === 0) codes--;
    return {
      generation: g,
      best: this.best[g]!,
      mean: this.mean[g]!,
      stepLength: this.stepLength[g]!,
      distance: this.distance[g]!,
      excluded: Array.from(row.subarray(0, codes)),
      archived: this.archived[g]!,
    };
  }

  /** The first `count` generations (all by default) as points. */
  points(count = this.rows): HistoryPoint[] {
    const n = Math.min(count, this.rows);
    const out = new Array<HistoryPoint>(n);
    for (let g = 0; g < n; g++) out[g] = this.at(g);
    return out;
  }
}
