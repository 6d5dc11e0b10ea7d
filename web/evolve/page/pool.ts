// A pool of kernel workers. A generation's population is cut into contiguous chunks, one per
// worker; each chunk's metrics are written back by index into one Float64Array. The kernel
// guarantees a slice evaluates exactly as it would whole, so the split cannot change results.
// Buffers are transferred (Comlink.transfer), never shared: no shared memory, so the site
// needs no cross-origin-isolation headers.
import * as Comlink from 'comlink';
import { errorMessage, isWorkerFault } from '../../lib/errors';
import { WorkerError, startKernelWorker } from './kernel-worker';
import type { Evaluator } from './evolution-run';
import type { KernelApi, KernelSizes } from '../worker/facade';
import { setKernelFacts, setMetricNames, type Evaluated, type Trial } from '../../lib/kernel-facts';
import { Lifeline } from './lifeline';

export type { KernelSizes } from '../worker/facade';
export { WorkerError } from './kernel-worker';

interface PoolWorker {
  worker: Worker;
  api: Comlink.Remote<KernelApi>;
  /** Fails the worker's calls in flight, and every later one, once it is dead (script error,
   *  wasm trap outside a call, crash, killed). */
  lifeline: Lifeline;
  /** Marks the worker dead and fails its calls: what a crash looks like to the pool
   *  (terminate() fires no event). */
  kill(reason: string): void;
  /** Calls in flight. */
  busy: number;
  /** Test hook: a kill to do once the next call is under way. */
  killOnNextCall: (() => void) | null;
  /** The trials this worker holds (the pool's numbers for them): each run's is sent once. */
  trials: Set<number>;
}

/** A worker that stopped and whose work was given to a fresh one. */
export interface WorkerFault {
  worker: number;
  reason: string;
}

/** Attempts per piece of work before the run fails: a fault that repeats on a fresh worker is
 *  not the browser killing a worker but something the kernel does with this input. Only faults
 *  are retried (death, timeout, trap); a kernel error says no to the input, once. */
const MAX_ATTEMPTS = 4;
/** Deadline floor (ms): start-up, a busy machine, a tab in the background. */
const DEADLINE_FLOOR_MS = 60_000;
/** A chunk may take this many times the slowest per-genome time seen so far before it counts
 *  as hung, so slow phones and a loaded machine do not trip it. */
const DEADLINE_FACTOR = 20;
/** Assumed per-genome time before any has been measured (ms); generous on purpose. */
const FIRST_GUESS_MS_PER_GENOME = 200;

/** How long a call may take before its worker is treated as hung (ms). */
export function deadlineMs(genomes: number, msPerGenome: number | null): number {
  const per = msPerGenome ?? FIRST_GUESS_MS_PER_GENOME;
  return Math.max(DEADLINE_FLOOR_MS, per * Math.max(1, genomes) * DEADLINE_FACTOR + DEADLINE_FLOOR_MS);
}

/** Each chunk handed out takes this share of what is left per worker (guided self-scheduling):
 *  big chunks first, then smaller and smaller ones, so the workers finish close together however
 *  long each walk lasts (a walker lives the whole 10 s trial, a faller 0.2 s of it). */
const CHUNK_SHARE = 0.5;
/** The fewest genomes worth a message. */
const MIN_CHUNK = 8;

/** Contiguous chunks of `count` individuals for `parts` workers, sizes differing by at most one. */
export function chunkRanges(count: number, parts: number): { start: number; size: number }[] {
  const chunks = Math.max(1, Math.min(parts, count));
  const ranges: { start: number; size: number }[] = [];
  for (let c = 0, start = 0; c < chunks; c++) {
    const size = Math.floor(count / chunks) + (c < count % chunks ? 1 : 0);
    ranges.push({ start, size });
    start += size;
  }
  return ranges;
}

/** The chunks `evaluate` hands out in turn to `workers` workers as they come free: contiguous,
 *  covering every index once, each `CHUNK_SHARE` of what is left per worker (at least
 *  `MIN_CHUNK`), so the last chunks are small. */
export function guidedRanges(count: number, workers: number): { start: number; size: number }[] {
  const ranges: { start: number; size: number }[] = [];
  for (let start = 0; start < count; ) {
    const size = Math.min(count - start, Math.max(MIN_CHUNK, Math.ceil(((count - start) * CHUNK_SHARE) / workers)));
    ranges.push({ start, size });
    start += size;
  }
  return ranges;
}

/** How the workers were used by one `evaluate`: its wall time and each worker's busy time (ms). */
export interface PoolUsage {
  wallMs: number;
  busyMs: number[];
}

/** Default pool size: one worker per logical core. */
export function defaultWorkerCount(): number {
  const cores = typeof navigator !== 'undefined' ? navigator.hardwareConcurrency : 0;
  return Math.max(1, Math.min(16, cores || 2));
}

export class WorkerPool implements Evaluator {
  private readonly workers: PoolWorker[];
  /** Individuals evaluated by each worker (index = worker). */
  readonly evaluationsPerWorker: number[];
  private sizes: KernelSizes | null = null;
  private terminated = false;
  /** Slowest measured evaluation time per genome (ms), for the deadline. */
  private msPerGenome: number | null = null;
  /** Workers replaced after a fault, in all. */
  faults = 0;
  /** Told about each replaced worker (the page shows a notice). */
  onFault: ((fault: WorkerFault) => void) | null = null;
  /** How the last `evaluate` used the workers (the bench's idle time). */
  lastUsage: PoolUsage | null = null;

  private constructor(size: number) {
    this.workers = Array.from({ length: size }, (_, i) => startPoolWorker(i));
    this.evaluationsPerWorker = new Array<number>(size).fill(0);
  }

  /** Starts `size` workers and waits until each has instantiated the kernel. */
  static async create(size: number = defaultWorkerCount()): Promise<WorkerPool> {
    if (!Number.isInteger(size) || size < 1) throw new RangeError(`worker count must be a whole number ≥ 1, got ${size}`);
    const pool = new WorkerPool(size);
    try {
      const sizes = await Promise.all(pool.workers.map((w) => pool.call(w, () => w.api.init())));
      pool.sizes = sizes[0]!;
      // The main thread has no kernel of its own: its metric table comes from the workers'.
      setMetricNames(pool.sizes.metricNames);
      setKernelFacts(pool.sizes.facts);
    } catch (error) {
      pool.terminate();
      throw error;
    }
    return pool;
  }

  get size(): number {
    return this.workers.length;
  }

  get genomeBytes(): number {
    return this.kernelSizes().genomeBytes;
  }

  /** The kernel's `targetRange()`, `[min, max]` m. */
  get targetRange(): [number, number] {
    return this.kernelSizes().targetRange;
  }

  /** The kernel's `styleRanges()`: [cadence min, max, knee lift min, max]. */
  get styleRanges(): [number, number, number, number] {
    return this.kernelSizes().styleRanges;
  }

  get metricsLen(): number {
    return this.kernelSizes().metricsLen;
  }

  get traceColumns(): number {
    return this.kernelSizes().traceColumns;
  }

  private kernelSizes(): KernelSizes {
    if (!this.sizes) throw new WorkerError('worker pool is not initialised');
    return this.sizes;
  }

  /** A call into one worker that also fails if the worker itself dies meanwhile or does not
   *  answer within `timeoutMs`. */
  private call<T>(worker: PoolWorker, fn: () => Promise<T>, timeoutMs = 0): Promise<T> {
    if (this.terminated) return Promise.reject(new WorkerError('worker pool was terminated'));
    if (worker.lifeline.died) return Promise.reject(worker.lifeline.died);
    worker.busy++;
    let timer: ReturnType<typeof setTimeout> | undefined;
    const answer = new Promise<T>((resolve, reject) => {
      if (timeoutMs > 0) timer = setTimeout(() => reject(new WorkerError(`no answer within ${Math.round(timeoutMs / 1000)} s`)), timeoutMs);
      fn().then(resolve, reject);
    });
    const kill = worker.killOnNextCall;
    worker.killOnNextCall = null;
    kill?.();
    return worker.lifeline.guard(answer).finally(() => {
      worker.busy--;
      clearTimeout(timer);
    });
  }

  /**
   * Work for worker `index`, done again on a fresh worker if that one dies, hangs past the
   * deadline or traps; a kernel error (the input's fault) is thrown at once. `work` is called once per attempt, so it must build its own (transferred)
   * inputs. The kernel is deterministic, so a redone piece gives the same numbers.
   */
  private async robust<T>(index: number, genomes: number, work: (worker: PoolWorker) => Promise<T>): Promise<T> {
    for (let attempt = 1; ; attempt++) {
      const worker = this.workers[index]!;
      try {
        return await this.call(worker, () => work(worker), deadlineMs(genomes, this.msPerGenome));
      } catch (error) {
        if (this.terminated || attempt >= MAX_ATTEMPTS || !isWorkerFault(error)) throw error;
        await this.replace(index, worker, errorMessage(error));
      }
    }
  }

  /** Swaps a faulty worker for a fresh one (once, however many calls noticed the fault). */
  private async replace(index: number, faulty: PoolWorker, reason: string): Promise<void> {
    let fresh = this.replacing.get(faulty);
    if (!fresh) {
      faulty.kill(reason);
      faulty.api[Comlink.releaseProxy]();
      faulty.worker.terminate();
      const next = startPoolWorker(index);
      this.workers[index] = next;
      this.faults++;
      this.onFault?.({ worker: index, reason });
      fresh = this.call(next, () => next.api.init(), DEADLINE_FLOOR_MS).then(() => undefined);
      this.replacing.set(faulty, fresh);
    }
    await fresh;
  }

  private readonly replacing = new WeakMap<PoolWorker, Promise<void>>();

  /**
   * Test hook: stops worker `index` as the browser would, while it works: at once if it has a
   * call in flight ('now'), else just after its next call is sent ('armed').
   */
  killWorker(index: number): 'now' | 'armed' {
    const w = this.workers[index];
    if (!w) throw new RangeError(`no worker ${index} in a pool of ${this.workers.length}`);
    const kill = (): void => {
      w.worker.terminate();
      w.kill(`kernel worker ${index} was terminated`);
    };
    if (w.busy > 0) {
      kill();
      return 'now';
    }
    w.killOnNextCall = kill;
    return 'armed';
  }

  initialPopulation(seed: number, pop: number): Promise<Uint8Array> {
    return this.robust(0, 1, (w) => w.api.initialPopulation(seed, pop));
  }

  /** A generation's metrics, evaluated by the workers at the run's `trial` (carried untouched),
   *  with the trial they say they evaluated at: what the run's `advance` checks. */
  async evaluate(genomes: Uint8Array, trial: Trial): Promise<Evaluated> {
    const { genomeBytes, metricsLen } = this.kernelSizes();
    const count = genomes.length / genomeBytes;
    if (!Number.isInteger(count)) throw new RangeError(`population of ${genomes.length} bytes is not whole genomes of ${genomeBytes}`);
    const metrics = new Float64Array(count * metricsLen);
    const trialId = this.trialId(trial);
    let evaluatedAt: Trial | null = null;
    // Chunks handed out as workers come free, smaller and smaller: walks end early at very
    // different times, so equal-sized halves would leave one worker idle while the other
    // finishes (BENCHMARKS.md). Results still land by index.
    const ranges = guidedRanges(count, this.workers.length);
    let next = 0;
    const busyMs = this.workers.map(() => 0);
    const began = performance.now();
    const runChunk = async (c: number, { start: first, size }: { start: number; size: number }): Promise<void> => {
      const started = performance.now();
      const part = await this.robust(c, size, async (w) => {
        // The run's trial goes to each worker once (a fresh one after a fault gets it again);
        // the chunk only names it.
        if (!w.trials.has(trialId)) {
          await w.api.holdTrial(trialId, trial);
          w.trials.add(trialId);
        }
        // A fresh copy per attempt: the transfer empties it.
        const chunk = genomes.slice(first * genomeBytes, (first + size) * genomeBytes);
        return w.api.evaluate(Comlink.transfer(chunk, [chunk.buffer]), trialId);
      });
      if (part.metrics.length !== size * metricsLen) throw new WorkerError(`worker ${c} returned ${part.metrics.length} metrics for ${size} genomes`);
      // Every chunk of a generation at one trial: the run refuses any other, so a mixed one too.
      if (evaluatedAt && !sameTrial(evaluatedAt, part.trial)) throw new Error(`worker ${c} evaluated at another trial than the other chunks of the generation`);
      evaluatedAt ??= part.trial;
      metrics.set(part.metrics, first * metricsLen);
      this.evaluationsPerWorker[c]! += size;
      busyMs[c]! += performance.now() - started;
      const perGenome = (performance.now() - started) / size;
      this.msPerGenome = Math.max(this.msPerGenome ?? 0, perGenome);
    };
    const jobs = this.workers.map(async (_, c) => {
      while (next < ranges.length) await runChunk(c, ranges[next++]!);
    });
    await Promise.all(jobs);
    this.lastUsage = { wallMs: performance.now() - began, busyMs };
    return { metrics, trial: evaluatedAt ?? trial };
  }

  /** The pool's number for a trial: the same numbers, the same number, so the workers make each
   *  run's trial once. */
  private trialId(trial: Trial): number {
    const key = trialKey(trial);
    let id = this.trialIds.get(key);
    if (id === undefined) {
      id = this.trialIds.size + 1;
      this.trialIds.set(key, id);
    }
    return id;
  }

  private readonly trialIds = new Map<string, number>();

  terminate(): void {
    this.terminated = true;
    for (const w of this.workers) {
      w.api[Comlink.releaseProxy]();
      w.worker.terminate();
    }
  }
}

/** A trial's numbers as one text: two trials are the same when every number is. */
function trialKey(t: Trial): string {
  return JSON.stringify([t.target, t.seconds, t.cadence, t.kneeLift]);
}

function sameTrial(a: Trial, b: Trial): boolean {
  return trialKey(a) === trialKey(b);
}

function startPoolWorker(index: number): PoolWorker {
  const worker = startKernelWorker(`sanwalk-kernel-${index}`);
  const w: PoolWorker = {
    worker,
    api: Comlink.wrap<KernelApi>(worker),
    lifeline: new Lifeline(),
    kill(reason) {
      w.lifeline.fail(new WorkerError(reason));
    },
    busy: 0,
    killOnNextCall: null,
    trials: new Set(),
  };
  worker.addEventListener('error', (event) => {
    event.preventDefault();
    w.kill(`kernel worker ${index} failed: ${event.message || 'script error (could not load the worker or its wasm)'}`);
  });
  worker.addEventListener('messageerror', () => w.kill(`kernel worker ${index}: a message could not be decoded`));
  return w;
}
