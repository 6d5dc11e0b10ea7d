// The run controller: drives the GA loop over the worker pool with Evolve / Pause / Resume /
// Reset and reports each generation (best, mean, the best gait's metrics, evaluations per
// second, time left). Pausing happens between generations: a generation in flight finishes.
import { evolve, type GaSettings, type GenerationResult } from './ga';
import { EVALUATION_SECONDS, Metric, metricsAt, type GaitMetrics } from './kernel';
import { WorkerPool } from './pool';

export type RunState = 'loading' | 'ready' | 'running' | 'paused' | 'done' | 'error';

export interface RunSettings {
  stepLength: number;
  population: number;
  generations: number;
  seed: number;
  workers: number;
}

export interface HistoryPoint {
  generation: number;
  best: number;
  mean: number;
  /** The generation's best individual's mean step length and distance walked (m). */
  stepLength: number;
  distance: number;
}

export interface GenerationEvent {
  generation: number;
  generations: number;
  best: number;
  mean: number;
  bestMetrics: GaitMetrics;
  bestGenome: Uint8Array;
  bestCode: string;
  evaluationsPerSecond: number;
  /** Estimated seconds until the run ends. */
  eta: number;
}

export interface RunListener {
  state?(state: RunState, error?: Error): void;
  generation?(event: GenerationEvent): void;
}

/** What tests read on `window.__sanwalk`: a frozen snapshot, replaced on every change. */
export interface RunStatus {
  readonly state: RunState;
  readonly generation: number;
  readonly generations: number;
  readonly history: readonly Readonly<HistoryPoint>[];
  readonly bestCode: string;
  readonly workerEvaluations: readonly number[];
  readonly bestMetrics: Readonly<GaitMetrics> | null;
  readonly error: string;
}

export class RunController {
  private pool: WorkerPool | null = null;
  private poolPromise: Promise<WorkerPool> | null = null;
  private poolSize = 0;
  private runId = 0;
  private resumeWaiter: (() => void) | null = null;
  private pauseRequested = false;
  private _state: RunState = 'ready';
  private history: HistoryPoint[] = [];
  private bestCode = '';
  private bestMetrics: GaitMetrics | null = null;
  private generation = -1;
  private generations = 0;
  private errorMessage = '';
  private readonly listeners = new Set<RunListener>();
  /** Time spent running (not paused), for evaluations per second and the time left. */
  private activeMs = 0;
  private activeSince = 0;
  private evaluationsDone = 0;

  get state(): RunState {
    return this._state;
  }

  listen(listener: RunListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** The worker pool, started on first use and restarted when its size changes. */
  ensurePool(workers: number): Promise<WorkerPool> {
    if (this.poolPromise && this.poolSize === workers) return this.poolPromise;
    this.pool?.terminate();
    this.pool = null;
    this.poolSize = workers;
    this.setState('loading');
    const pending = WorkerPool.create(workers).then(
      (pool) => {
        if (this.poolPromise !== pending) {
          pool.terminate();
          throw new Error('superseded by a pool of another size');
        }
        this.pool = pool;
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
      history: Object.freeze(this.history.map((h) => Object.freeze({ ...h }))),
      bestCode: this.bestCode,
      workerEvaluations: Object.freeze(this.pool ? [...this.pool.evaluationsPerWorker] : []),
      bestMetrics: this.bestMetrics ? Object.freeze({ ...this.bestMetrics }) : null,
      error: this.errorMessage,
    });
  }

  /** Starts a new run with these settings (stopping any run in progress). */
  async evolve(settings: RunSettings): Promise<void> {
    const id = ++this.runId;
    this.releasePause();
    this.clear();
    this.generations = settings.generations;
    let pool: WorkerPool;
    try {
      pool = await this.ensurePool(settings.workers);
    } catch {
      return;
    }
    if (id !== this.runId) return;
    pool.evaluationsPerWorker.fill(0);
    const ga: GaSettings = {
      stepLength: settings.stepLength,
      population: settings.population,
      generations: settings.generations,
      seed: settings.seed,
      seconds: EVALUATION_SECONDS,
    };
    this.activeSince = performance.now();
    this.setState('running');
    const run = evolve(pool, ga);
    try {
      for (;;) {
        const next = await run.next();
        if (id !== this.runId) {
          await run.return();
          return;
        }
        if (next.done) break;
        await this.report(pool, next.value, settings, id);
        if (id !== this.runId) return;
        if (this.pauseRequested) {
          this.pauseRequested = false;
          this.activeMs += performance.now() - this.activeSince;
          this.setState('paused');
          await new Promise<void>((resolve) => (this.resumeWaiter = resolve));
          if (id !== this.runId) return;
          this.activeSince = performance.now();
          this.setState('running');
        }
      }
      this.activeMs += performance.now() - this.activeSince;
      this.setState('done');
    } catch (error) {
      if (id !== this.runId) return;
      // A worker that failed may be dead: the next run starts a fresh pool.
      this.pool?.terminate();
      this.pool = null;
      this.poolPromise = null;
      this.fail(error);
    }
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
    this.history = [];
    this.bestCode = '';
    this.bestMetrics = null;
    this.generation = -1;
    this.errorMessage = '';
    this.activeMs = 0;
    this.evaluationsDone = 0;
    this.pool?.evaluationsPerWorker.fill(0);
  }

  private async report(pool: WorkerPool, result: GenerationResult, settings: RunSettings, id: number): Promise<void> {
    const stride = pool.metricsLen;
    const excluded = result.bestMetrics[Metric.excluded]!;
    const reason = excluded === 0 ? '' : await pool.excludedReasonName(excluded);
    const bestMetrics = metricsAt(result.bestMetrics, 0, stride, () => reason);
    const bestCode = await pool.encodeCode(result.bestGenome.slice());
    // Reset or a new run while the worker answered: this generation belongs to no run now.
    if (id !== this.runId) return;
    this.evaluationsDone += settings.population;
    const elapsed = (this.activeMs + performance.now() - this.activeSince) / 1000;
    const done = result.generation + 1;
    const eta = done > 0 ? (elapsed / done) * (settings.generations - done) : 0;
    this.generation = result.generation;
    this.bestCode = bestCode;
    this.bestMetrics = bestMetrics;
    this.history.push({
      generation: result.generation,
      best: result.best,
      mean: result.mean,
      stepLength: bestMetrics.stepLength,
      distance: bestMetrics.distance,
    });
    const event: GenerationEvent = {
      generation: result.generation,
      generations: settings.generations,
      best: result.best,
      mean: result.mean,
      bestMetrics,
      bestGenome: result.bestGenome,
      bestCode,
      evaluationsPerSecond: elapsed > 0 ? this.evaluationsDone / elapsed : 0,
      eta,
    };
    for (const l of this.listeners) l.generation?.(event);
  }

  private fail(error: unknown): void {
    const err = error instanceof Error ? error : new Error(String(error));
    this.errorMessage = err.message;
    this._state = 'error';
    for (const l of this.listeners) l.state?.('error', err);
  }

  private setState(state: RunState): void {
    this._state = state;
    for (const l of this.listeners) l.state?.(state);
  }
}
