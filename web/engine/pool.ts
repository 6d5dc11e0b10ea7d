// A pool of kernel workers. A generation's population is cut into contiguous chunks, one per
// worker; each chunk's metrics are written back by index into one Float64Array. The kernel
// guarantees a slice evaluates exactly as it would whole, so the split cannot change results.
// Buffers are transferred (Comlink.transfer), never shared: no SharedArrayBuffer, so the site
// needs no cross-origin-isolation headers.
import * as Comlink from 'comlink';
import type { GaKernel } from './ga';
import type { WorkerApi } from './worker';

interface PoolWorker {
  worker: Worker;
  api: Comlink.Remote<WorkerApi>;
  /** Rejects when the worker fails (script error, wasm trap outside a call, crash). */
  failed: Promise<never>;
}

export interface KernelSizes {
  genomeBytes: number;
  metricsLen: number;
  traceColumns: number;
}

export class WorkerError extends Error {
  override name = 'WorkerError';
}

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

/** Default pool size: one worker per logical core. */
export function defaultWorkerCount(): number {
  const cores = typeof navigator !== 'undefined' ? navigator.hardwareConcurrency : 0;
  return Math.max(1, Math.min(16, cores || 2));
}

export class WorkerPool implements GaKernel {
  private readonly workers: PoolWorker[];
  /** Individuals evaluated by each worker (index = worker). */
  readonly evaluationsPerWorker: number[];
  private sizes: KernelSizes | null = null;
  private terminated = false;

  private constructor(size: number) {
    this.workers = Array.from({ length: size }, (_, i) => PoolWorker(i));
    this.evaluationsPerWorker = new Array<number>(size).fill(0);
  }

  /** Starts `size` workers and waits until each has instantiated the kernel. */
  static async create(size: number = defaultWorkerCount()): Promise<WorkerPool> {
    if (!Number.isInteger(size) || size < 1) throw new RangeError(`worker count must be a whole number ≥ 1, got ${size}`);
    const pool = new WorkerPool(size);
    try {
      const sizes = await Promise.all(pool.workers.map((w) => pool.call(w, () => w.api.init())));
      pool.sizes = sizes[0]!;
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

  /** A call into one worker that also fails if the worker itself dies meanwhile. */
  private call<T>(worker: PoolWorker, fn: () => Promise<T>): Promise<T> {
    if (this.terminated) return Promise.reject(new WorkerError('worker pool was terminated'));
    return Promise.race([fn(), worker.failed]);
  }

  /** Work that is not split (breeding, codec, trajectory) goes to the first worker. */
  private get first(): PoolWorker {
    return this.workers[0]!;
  }

  initialPopulation(seed: number, pop: number): Promise<Uint8Array> {
    return this.call(this.first, () => this.first.api.initialPopulation(seed, pop));
  }

  async evaluate(genomes: Uint8Array, target: number, seconds: number): Promise<Float64Array> {
    const { genomeBytes, metricsLen } = this.kernelSizes();
    const count = genomes.length / genomeBytes;
    if (!Number.isInteger(count)) throw new RangeError(`population of ${genomes.length} bytes is not whole genomes of ${genomeBytes}`);
    const metrics = new Float64Array(count * metricsLen);
    const jobs = chunkRanges(count, this.workers.length).map(({ start: first, size }, c) => {
      const worker = this.workers[c]!;
      const chunk = genomes.slice(first * genomeBytes, (first + size) * genomeBytes);
      return this.call(worker, () => worker.api.evaluate(Comlink.transfer(chunk, [chunk.buffer]), target, seconds)).then((part) => {
        if (part.length !== size * metricsLen) throw new WorkerError(`worker ${c} returned ${part.length} metrics for ${size} genomes`);
        metrics.set(part, first * metricsLen);
        this.evaluationsPerWorker[c]! += size;
      });
    });
    await Promise.all(jobs);
    return metrics;
  }

  nextPopulation(seed: number, generation: number, genomes: Uint8Array, fitness: Float64Array): Promise<Uint8Array> {
    const g = genomes.slice();
    const f = fitness.slice();
    return this.call(this.first, () => this.first.api.nextPopulation(seed, generation, Comlink.transfer(g, [g.buffer]), Comlink.transfer(f, [f.buffer])));
  }

  bestIndex(fitness: Float64Array): Promise<number> {
    return this.call(this.first, () => this.first.api.bestIndex(fitness));
  }

  trajectory(genome: Uint8Array, seconds: number, fps: number): Promise<Float64Array> {
    return this.call(this.first, () => this.first.api.trajectory(genome, seconds, fps));
  }

  encodeCode(genome: Uint8Array): Promise<string> {
    return this.call(this.first, () => this.first.api.encodeCode(genome));
  }

  decodeCode(code: string): Promise<Uint8Array> {
    return this.call(this.first, () => this.first.api.decodeCode(code));
  }

  excludedReasonName(code: number): Promise<string> {
    return this.call(this.first, () => this.first.api.excludedReasonName(code));
  }

  terminate(): void {
    this.terminated = true;
    for (const w of this.workers) {
      w.api[Comlink.releaseProxy]();
      w.worker.terminate();
    }
  }
}

function PoolWorker(index: number): PoolWorker {
  const worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module', name: `sanwalk-kernel-${index}` });
  const failed = new Promise<never>((_, reject) => {
    worker.addEventListener('error', (event) => {
      event.preventDefault();
      reject(new WorkerError(`kernel worker ${index} failed: ${event.message || 'script error (could not load the worker or its wasm)'}`));
    });
    worker.addEventListener('messageerror', () => reject(new WorkerError(`kernel worker ${index}: a message could not be decoded`)));
  });
  // Without a handler, an unused rejection would be reported as unhandled.
  failed.catch(() => undefined);
  return { worker, api: Comlink.wrap<WorkerApi>(worker), failed };
}
