// A run of the GA as the page drives it: the GA itself is the kernel's `Evolution` (the loop of
// `sanwalk evolve` and `sanwalk paper`: archive, best, the last generation's pick, breeding),
// held in the service instance. This file only spreads each generation's evaluation over an
// `Evaluator` (the worker pool in the browser, the kernel in Node for the tests) and hands the
// metrics back, so the page ends on the command's genome.
import type { ArchiveParts, GalleryParts, KernelApi, RunStart } from './facade';
import type { Settings } from './settings';

/** What evaluates a generation: the worker pool, or the kernel itself in the unit tests. */
export interface Evaluator {
  /** Bytes per genome and f64s per individual's metrics (from genomeBytes()/metricsLen()). */
  readonly genomeBytes: number;
  readonly metricsLen: number;
  /** Metrics of every genome, in population order (the pool splits this across workers). */
  evaluate(genomes: Uint8Array, target: number, seconds: number): Promise<Float64Array>;
}

/** The service calls a run needs (facade.ts). */
export type RunService = Pick<KernelApi, 'runStart' | 'runAdvance' | 'runGallery' | 'runArchive' | 'runFree'>;

/** What the GA needs of a run's settings (the asked step length `target`, the sizes, the seed),
 *  and the simulated seconds per evaluation. */
export type GaSettings = Pick<Settings, 'target' | 'population' | 'generations' | 'seed'> & { seconds: number };

/** What one evaluated generation reports. */
export interface GenerationResult {
  generation: number;
  /** Index of the generation's best individual (in the last generation, the kernel's pick). */
  bestIndex: number;
  best: number;
  mean: number;
  /** The best genome's bytes and its metrics. */
  bestGenome: Uint8Array;
  bestMetrics: Float64Array;
  /** All metrics of the generation, `metricsLen` each. */
  metrics: Float64Array;
  /** Distinct walks in the run's archive so far. */
  archived: number;
  /** The bred population of generation + 1 (null after the last generation): what a saved
   *  run resumes from, so resuming re-evaluates exactly what an uninterrupted run would. */
  next: Uint8Array | null;
}

export type { RunStart as GaStart } from './facade';

/** One run in the service instance, by its handle. */
export class EvolutionRun {
  private freed = false;

  private constructor(
    readonly service: RunService,
    private readonly id: number,
    readonly settings: GaSettings,
    private population: Uint8Array | null,
    private archived_: number,
  ) {}

  /** A new run, or a saved one from its `start` (population and archive parts). */
  static async start(service: RunService, settings: GaSettings, start?: RunStart): Promise<EvolutionRun> {
    const { seed, population, generations, target, seconds } = settings;
    const first = await service.runStart({ seed, population, generations, target, seconds, archiveShare: 0 }, start);
    return new EvolutionRun(service, first.id, { ...settings }, first.population, first.archived);
  }

  /** Distinct walks in the run's archive after the last generation evaluated. */
  get archived(): number {
    return this.archived_;
  }

  /**
   * Evaluates the run's generations on `evaluator`, yielding after each. The caller pauses by
   * not pulling the next value and stops with `return()`; the last yielded `bestGenome` is the
   * run's result.
   */
  async *generations(evaluator: Evaluator): AsyncGenerator<GenerationResult, void, void> {
    const { genomeBytes, metricsLen } = evaluator;
    const { target, seconds } = this.settings;
    while (this.population) {
      if (this.population.length !== this.settings.population * genomeBytes)
        throw new RangeError(`a population of ${this.settings.population} needs ${this.settings.population * genomeBytes} bytes, got ${this.population.length}`);
      const metrics = await evaluator.evaluate(this.population, target, seconds);
      const g = await this.service.runAdvance(this.id, metrics);
      this.archived_ = g.archived;
      this.population = g.next?.population ?? null;
      yield {
        generation: g.generation,
        bestIndex: g.bestIndex,
        best: g.best,
        mean: g.mean,
        bestGenome: g.bestGenome,
        bestMetrics: metrics.slice(g.bestIndex * metricsLen, (g.bestIndex + 1) * metricsLen),
        metrics,
        archived: g.archived,
        next: this.population ? this.population.slice() : null,
      };
    }
  }

  /** The gallery of the run's archive: up to `max` distinct walks, fittest first. */
  gallery(max: number): Promise<GalleryParts> {
    return this.service.runGallery(this.id, max);
  }

  /** The archive's parts, for a saved run. */
  archive(): Promise<ArchiveParts> {
    return this.service.runArchive(this.id);
  }

  free(): void {
    if (this.freed) return;
    this.freed = true;
    void this.service.runFree(this.id).catch(() => undefined);
  }
}
