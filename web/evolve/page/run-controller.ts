// The run controller: drives the GA loop over the worker pool with Evolve / Pause / Resume /
// Reset and reports each generation (best, mean, the best gait's metrics, evaluations per
// second, time left). Pausing happens between generations: a generation in flight finishes.
import { asError, isWorkerFault } from '../../lib/errors';
import type { EvolutionRun, GenerationResult } from './evolution-run';
import { Metric, kernelFacts, metricsAt, type GaitMetrics, type Trial } from '../../lib/kernel-facts';
import type { WorkerPool } from './pool';
import { service } from './service';
import { ETA_WINDOW, generationWork, remainingSeconds, type GenerationCost } from './eta';
import { EXCLUSION_CODES, RunHistory, type HistoryPoint } from './history';
import { picksText, type RunPick } from './picks';
import type { Settings } from '../shared/settings';
import { checkpointOf, type GenerationEvent, type RunCheckpoint, type RunListener, type RunState, type RunStatus } from './run-events';

export type { HistoryPoint } from './history';
export type { GenerationEvent, RunCheckpoint, RunListener, RunState, RunStatus } from './run-events';

/** A run as the controller drives it: its kernel run, the pool evaluating it, its settings and
 *  its id (a newer run or Reset makes it stale). */
interface DrivenRun {
  evolution: EvolutionRun;
  pool: WorkerPool;
  settings: Settings;
  id: number;
}

export class RunController {
  private pool: WorkerPool | null = null;
  private poolPromise: Promise<WorkerPool> | null = null;
  private poolSize = 0;
  private runId = 0;
  private resumeWaiter: (() => void) | null = null;
  private pauseRequested = false;
  private _state: RunState = 'ready';
  private history = new RunHistory(0);
  private bestCode = '';
  private bestMetrics: GaitMetrics | null = null;
  private generation = -1;
  private generations = 0;
  private errorMessage = '';
  /** The run in the kernel service (its archive is the gallery's), or null before a run. */
  evolution: EvolutionRun | null = null;
  private readonly listeners = new Set<RunListener>();
  /** Time spent running (not paused), for evaluations per second and the time left. */
  private activeMs = 0;
  private activeSince = 0;
  private evaluationsDone = 0;
  /** What each generation of this run cost, for the time left (eta.ts). */
  private costs: GenerationCost[] = [];
  private lastElapsedMs = 0;
  /** Each generation's predicted time left and running time (s), and its work and simulated
   *  seconds, TIMING_FIELDS a generation in that order: room for the whole run at once, so a long
   *  run allocates nothing per generation for them. */
  private timing = new Float64Array(0);
  private timingFrom = 0;
  private timingCount = 0;
  private workerFaults = 0;
  private resumedFrom = -1;
  private evaluationsSaved = 0;
  private settings: Settings | null = null;
  /** The last generation's checkpoint (what a pick while paused saves again, with the pick). */
  private lastCheckpoint: RunCheckpoint | null = null;
  /** The latest checkpoint there is: at a run's end (which has none of its own) the one before
   *  its last generation, so a run Reset at its end can be had again (the same, bit for bit). */
  private lastResumable: RunCheckpoint | null = null;
  /** The run that has ended, while "Breed from these" can take it on past its end. */
  private ended: DrivenRun | null = null;

  get state(): RunState {
    return this._state;
  }

  /** Settings of the run in progress or last run (null before any). */
  get runSettings(): Settings | null {
    return this.settings ? { ...this.settings } : null;
  }

  /** Generations in the run's history (a resumed run's include those before it resumed). */
  get historyLength(): number {
    return this.history.length;
  }

  /** The run's history as points, generation 0 first. */
  historyPoints(): HistoryPoint[] {
    return this.history.points();
  }

  /** Where the run could be taken up again as it is now (Undo of a Reset): its latest checkpoint
   *  (at its end, the one before its last generation, which is evaluated again), with whether it
   *  was paused; null before its first generation. */
  resumePoint(): { checkpoint: RunCheckpoint; paused: boolean } | null {
    const c = this.lastResumable;
    if (!c || !this.settings) return null;
    return { checkpoint: c, paused: this._state === 'paused' || this.pauseRequested };
  }

  /** The last completed generation (from 0; -1 before the first). */
  get currentGeneration(): number {
    return this.generation;
  }

  /** The run's generations now: the asked number, plus `moreGenerations()` for each time the
   *  person bred from favourites at an end (what "Generation n of N" and the time left count). */
  get totalGenerations(): number {
    return this.generations;
  }

  listen(listener: RunListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** The worker pool, started on first use and restarted when its size changes. `quiet` starts
   *  it ahead of a run (a run reached for) without the page saying it is loading: Evolve stays
   *  pressable, and a run asked for before the pool is up says so then. */
  ensurePool(workers: number, quiet = false): Promise<WorkerPool> {
    if (this.poolPromise && this.poolSize === workers) {
      if (!quiet && !this.pool && this._state === 'ready') this.setState('loading');
      return this.poolPromise;
    }
    this.pool?.terminate();
    this.pool = null;
    this.poolSize = workers;
    if (!quiet) this.setState('loading');
    // The pool's code loads with it: the first screen, which runs nothing, does not load it.
    const pending = import('./pool')
      .then(({ WorkerPool }) => WorkerPool.create(workers))
      .then(
        (pool) => {
          if (this.poolPromise !== pending) {
            pool.terminate();
            throw new Error('superseded by a pool of another size');
          }
          this.pool = pool;
          pool.onFault = (fault) => {
            this.workerFaults++;
            for (const l of this.listeners) l.fault?.(fault);
          };
          if (this._state === 'loading') this.setState('ready');
          return pool;
        },
        (error: unknown) => {
          if (this.poolPromise === pending) {
            this.poolPromise = null;
            this.fail(error);
          }
          throw error;
        },
      );
    this.poolPromise = pending;
    return pending;
  }

  status(): RunStatus {
    return Object.freeze({
      state: this._state,
      generation: this.generation,
      generations: this.generations,
      history: Object.freeze(this.history.points().map((h) => Object.freeze(h))),
      bestCode: this.bestCode,
      workerEvaluations: Object.freeze(this.pool ? [...this.pool.evaluationsPerWorker] : []),
      evaluationsSaved: this.evaluationsSaved,
      bestMetrics: this.bestMetrics ? Object.freeze({ ...this.bestMetrics }) : null,
      error: this.errorMessage,
      workerFaults: this.workerFaults,
      resumedFrom: this.resumedFrom,
      picks: picksText(this.runPicks),
      timing: Object.freeze(
        Array.from({ length: this.timingCount }, (_, i) => {
          const [eta, elapsed, work, simulated] = this.timing.subarray(i * TIMING_FIELDS, (i + 1) * TIMING_FIELDS);
          return Object.freeze({ generation: this.timingFrom + i, eta: eta!, elapsed: elapsed!, work: work!, simulated: simulated! });
        }),
      ),
    });
  }

  /** Test hook (`__sanwalkTest.killWorker`): stops one worker as the browser would. */
  killWorker(index: number): 'now' | 'armed' {
    if (!this.pool) throw new Error('no worker pool yet');
    return this.pool.killWorker(index);
  }

  /**
   * Starts a new run with these settings (stopping any run in progress), or continues a saved
   * one from its checkpoint (a reloaded page): same generations, same result.
   */
  async evolve(settings: Settings, from?: RunCheckpoint, picks: readonly RunPick[] = [], paused = false): Promise<void> {
    const id = ++this.runId;
    this.releasePause();
    this.clear();
    // `paused`: a run taken up again as it was (Undo of a Reset while paused) waits at once.
    this.pauseRequested = paused;
    // A saved run that went on past an end resumes with its generations then (the kernel's
    // `resume` refuses a generation past the asked number).
    const generations = Math.max(settings.generations, from?.generations ?? settings.generations);
    this.generations = generations;
    this.settings = { ...settings };
    // Room for the whole run at once (a resumed run's earlier generations included); a pick at
    // an end makes more (RunHistory.reserve).
    this.history = from ? RunHistory.from(from.history, generations) : new RunHistory(generations);
    if (from) {
      this.generation = from.start.generation - 1;
      this.resumedFrom = from.start.generation;
      this.bestCode = from.bestCode;
      this.evaluationsDone = 0;
    }
    let pool: WorkerPool;
    try {
      pool = await this.ensurePool(settings.workers);
    } catch {
      return;
    }
    if (id !== this.runId) return;
    pool.evaluationsPerWorker.fill(0);
    this.evolution?.free();
    this.evolution = null;
    let evolution: EvolutionRun;
    try {
      const start = from ? { ...from.start, archive: from.archive, asked: settings.generations } : undefined;
      const { EvolutionRun } = await import('./evolution-run');
      evolution = await EvolutionRun.start(await service(), { ...settings, generations }, start, from?.picks ?? picks);
    } catch (error) {
      if (id === this.runId) this.fail(error);
      return;
    }
    if (id !== this.runId) {
      evolution.free();
      return;
    }
    this.evolution = evolution;
    this.generations = evolution.totalGenerations;
    this.activeSince = performance.now();
    this.setState('running');
    await this.drive({ evolution, pool, settings, id });
  }

  /** Evaluates the run's generations on the pool to its end, pausing when asked, and says
   *  'done' there (where "Breed from these" goes on past the end: `goOn`). */
  private async drive(run: DrivenRun): Promise<void> {
    const { evolution, pool, settings, id } = run;
    const generations = evolution.generations(pool);
    try {
      for (;;) {
        // A pause asked for during the generation in flight (or before the first) waits here.
        if (this.pauseRequested) {
          this.pauseRequested = false;
          this.activeMs += performance.now() - this.activeSince;
          this.setState('paused');
          await new Promise<void>((resolve) => (this.resumeWaiter = resolve));
          if (id !== this.runId) return;
          this.activeSince = performance.now();
          this.setState('running');
        }
        const next = await generations.next();
        if (id !== this.runId) {
          await generations.return();
          return;
        }
        if (next.done) break;
        this.evaluationsSaved = next.value.saved;
        await this.report(pool, next.value, settings, id, evolution.trial);
        if (id !== this.runId) return;
      }
      this.activeMs += performance.now() - this.activeSince;
      this.ended = run;
      this.setState('done');
    } catch (error) {
      if (id !== this.runId) return;
      // A worker that failed may be dead: the next run starts a fresh pool. A kernel error (the
      // input's fault) leaves the pool as it is.
      if (isWorkerFault(error)) {
        this.pool?.terminate();
        this.pool = null;
        this.poolPromise = null;
      }
      this.fail(error);
    }
  }

  /** The ended run goes on past its end from the pick made there, on the same workers, to a new
   *  end (running again: progress, charts, time left as before). */
  private async goOn(run: DrivenRun): Promise<void> {
    const { evolution, settings, id } = run;
    this.activeSince = performance.now();
    this.setState('running');
    try {
      const bred = await evolution.breedPastEnd();
      if (id !== this.runId) return;
      this.generations = evolution.totalGenerations;
      this.history.reserve(this.generations);
      // What a reload resumes from now: the generation bred from the favourites.
      const checkpoint = checkpointOf(settings, { generation: bred.generation, population: bred.population }, this.history, this.bestCode, evolution);
      this.lastCheckpoint = checkpoint;
      for (const l of this.listeners) l.picked?.(bred.pick, checkpoint);
    } catch (error) {
      if (id === this.runId) this.fail(error);
      return;
    }
    await this.drive(run);
  }

  /** The run's picks so far and to come (none before a run, or after Reset). */
  get runPicks(): RunPick[] {
    if (this._state === 'ready' || this._state === 'loading') return [];
    return this.evolution?.picks ?? [];
  }

  /** The generation favourites picked now would breed from (null: none, no run is going or
   *  has ended). At the run's last generation (`totalGenerations - 1`, also once it has ended)
   *  the pick goes on past the end for `moreGenerations()` more. */
  get pickGeneration(): number | null {
    if (this._state !== 'running' && this._state !== 'paused' && this._state !== 'done') return null;
    return this.evolution?.pickGeneration ?? null;
  }

  /**
   * "Breed from these": the favourites (1-4 genome codes) breed the next generation bred; pause-
   * safe, as a generation in flight finishes first. The pick is part of the run (status, share
   * links, the checkpoint, which is saved again with it). At an ended run it breeds the next
   * generation from them and the run goes on, with the same workers, to a new end.
   */
  pick(codes: readonly string[]): RunPick {
    const run = this.evolution;
    if (!run || this.pickGeneration === null) throw new Error('no run is going that can breed from favourites');
    const pick = run.pick(codes);
    const ended = this._state === 'done' ? this.ended : null;
    if (ended) {
      // Breeds past the end and tells the listeners then, with the checkpoint of the bred.
      this.ended = null;
      void this.goOn(ended);
      return pick;
    }
    for (const l of this.listeners) l.picked?.(pick, this.lastCheckpoint);
    return pick;
  }

  /** Pauses after the generation in flight. */
  pause(): void {
    if (this._state === 'running') this.pauseRequested = true;
  }

  resume(): void {
    this.pauseRequested = false;
    this.releasePause();
  }

  /** Stops the run and forgets its history. */
  reset(): void {
    this.runId++;
    this.releasePause();
    this.clear();
    // While the kernel is still loading, or failed to, that stays the state to show.
    if (this._state !== 'loading' && this._state !== 'error') this.setState('ready');
    else this.setState(this._state);
  }

  private releasePause(): void {
    const waiter = this.resumeWaiter;
    this.resumeWaiter = null;
    waiter?.();
  }

  private clear(): void {
    this.pauseRequested = false;
    this.ended = null;
    this.lastCheckpoint = null;
    this.lastResumable = null;
    this.history = new RunHistory(0);
    this.bestCode = '';
    this.bestMetrics = null;
    this.generation = -1;
    this.errorMessage = '';
    this.activeMs = 0;
    this.evaluationsDone = 0;
    this.costs = [];
    this.lastElapsedMs = 0;
    this.timingCount = 0;
    this.resumedFrom = -1;
    this.evaluationsSaved = 0;
    this.pool?.evaluationsPerWorker.fill(0);
  }

  private async report(pool: WorkerPool, result: GenerationResult, settings: Settings, id: number, trial: Trial): Promise<void> {
    const stride = pool.metricsLen;
    const excluded = result.bestMetrics[Metric.excluded]!;
    const reason = excluded === 0 ? '' : (kernelFacts().exclusionReasons[excluded] ?? '');
    const bestMetrics = metricsAt(result.bestMetrics, 0, stride, () => reason);
    const bestCode = await (await service()).encodeCode(result.bestGenome.slice());
    const excludedCounts = new Array<number>(EXCLUSION_CODES).fill(0);
    let codes = 1;
    for (let i = Metric.excluded; i < result.metrics.length; i += stride) {
      const code = result.metrics[i]!;
      // Codes are small whole numbers; anything else would be a kernel bug, not a count to grow.
      const c = Number.isInteger(code) && code >= 0 && code < EXCLUSION_CODES ? code : 0;
      excludedCounts[c]!++;
      codes = Math.max(codes, c + 1);
    }
    excludedCounts.length = codes;
    // Reset or a new run while the worker answered: this generation belongs to no run now.
    if (id !== this.runId) return;
    this.evaluationsDone += settings.population;
    const elapsedMs = this.activeMs + performance.now() - this.activeSince;
    const elapsed = elapsedMs / 1000;
    // The time left from what the recent generations cost (a resumed run's, since it resumed).
    const { work, simulated } = generationWork(result.metrics, stride, kernelFacts().rateHz);
    this.costs.push({ ms: elapsedMs - this.lastElapsedMs, work, simulated });
    // The start-up generation and the window the estimate reads: no more (eta.ts).
    if (this.costs.length > ETA_WINDOW + 1) this.costs.splice(1, 1);
    this.lastElapsedMs = elapsedMs;
    // The run's generations now: more than asked once a pick at an end went on past it.
    const generations = this.evolution?.totalGenerations ?? settings.generations;
    this.generations = generations;
    this.history.reserve(generations);
    const eta = remainingSeconds(this.costs, generations - result.generation - 1, settings.population, kernelFacts().evaluationSeconds);
    if (this.timingCount === 0) {
      this.timingFrom = result.generation;
      if (this.timing.length < generations * TIMING_FIELDS) this.timing = new Float64Array(generations * TIMING_FIELDS);
    } else if (this.timing.length < (generations - this.timingFrom) * TIMING_FIELDS) {
      this.timing = grown(this.timing, (generations - this.timingFrom) * TIMING_FIELDS);
    }
    if ((this.timingCount + 1) * TIMING_FIELDS <= this.timing.length) {
      const at = this.timingCount * TIMING_FIELDS;
      this.timing[at] = eta;
      this.timing[at + 1] = elapsed;
      this.timing[at + 2] = work;
      this.timing[at + 3] = simulated;
      this.timingCount++;
    }
    this.generation = result.generation;
    this.bestCode = bestCode;
    this.bestMetrics = bestMetrics;
    this.history.push({
      generation: result.generation,
      best: result.best,
      mean: result.mean,
      stepLength: bestMetrics.stepLength,
      distance: bestMetrics.distance,
      excluded: excludedCounts,
      archived: result.archived,
    });
    const event: GenerationEvent = {
      generation: result.generation,
      generations,
      best: result.best,
      mean: result.mean,
      bestMetrics,
      bestMetricsRaw: result.bestMetrics,
      bestGenome: result.bestGenome,
      bestCode,
      evaluationsPerSecond: elapsed > 0 ? this.evaluationsDone / elapsed : 0,
      eta,
      excluded: excludedCounts,
      archived: result.archived,
      metrics: result.metrics,
      // Generation K + 1 is bred from a pick at K, which leads it unchanged (kernel::ga).
      picked: this.evolution?.picks.find((p) => p.generation === result.generation - 1)?.codes.length ?? 0,
      trial,
      breeding: result.breeding,
      checkpoint: result.next ? checkpointOf(settings, { generation: result.generation + 1, population: result.next }, this.history, bestCode, this.evolution, generations) : null,
    };
    this.lastCheckpoint = event.checkpoint;
    if (event.checkpoint) this.lastResumable = event.checkpoint;
    for (const l of this.listeners) l.generation?.(event);
  }

  /** The kernel could not start (its wasm did not load): the page says why and runs nothing. */
  kernelFailed(error: unknown): void {
    this.fail(error);
  }

  private fail(error: unknown): void {
    const err = asError(error);
    this.errorMessage = err.message;
    this._state = 'error';
    for (const l of this.listeners) l.state?.('error', err);
  }

  private setState(state: RunState): void {
    this._state = state;
    for (const l of this.listeners) l.state?.(state);
  }
}

/** f64s a generation in the time left's record (`RunController.timing`). */
const TIMING_FIELDS = 4;

/** `a` in a longer array (the time left's record, when a pick at an end made the run longer). */
function grown(a: Float64Array, length: number): Float64Array<ArrayBuffer> {
  const b = new Float64Array(length);
  b.set(a);
  return b;
}
