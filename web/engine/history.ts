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
  private readonly best: Float64Array;
  private readonly mean: Float64Array;
  private readonly stepLength: Float64Array;
  private readonly distance: Float64Array;
  private readonly archived: Float64Array;
  /** `EXCLUSION_CODES` counts per row. */
  private readonly excluded: Uint32Array;

  /** Room for `capacity` generations (generation g is row g): a run's whole length. */
  constructor(readonly capacity: number) {
    if (!Number.isInteger(capacity) || capacity < 0) throw new RangeError(`history capacity must be a whole number ≥ 0, got ${capacity}`);
    this.best = new Float64Array(capacity);
    this.mean = new Float64Array(capacity);
    this.stepLength = new Float64Array(capacity);
    this.distance = new Float64Array(capacity);
    this.archived = new Float64Array(capacity);
    this.excluded = new Uint32Array(capacity * EXCLUSION_CODES);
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
