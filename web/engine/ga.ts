// A run of the GA as the page drives it: the GA itself is the kernel's `Evolution` (the loop of
// `sanwalk evolve` and `sanwalk paper`: archive, best, the last generation's pick, breeding),
// held in the service instance. This file only spreads each generation's evaluation over an
// `Evaluator` (the worker pool in the browser, the kernel in Node for the tests) and hands the
// metrics back, so the page ends on the command's genome.
import type { ArchiveParts, GalleryParts, KernelApi, RunStart } from './facade';
import type { Style } from './kernel';
import { MAX_FAVOURITES, type RunPick } from './picks';
import type { Settings } from './settings';

/** What evaluates a generation: the worker pool, or the kernel itself in the unit tests. */
export interface Evaluator {
  /** Bytes per genome and f64s per individual's metrics (from genomeBytes()/metricsLen()). */
  readonly genomeBytes: number;
  readonly metricsLen: number;
  /** Metrics of every genome, in population order (the pool splits this across workers), the
   *  fitness with the style targets (none when absent). */
  evaluate(genomes: Uint8Array, target: number, seconds: number, style?: Style): Promise<Float64Array>;
}

/** The service calls a run needs (facade.ts). */
export type RunService = Pick<KernelApi, 'runStart' | 'runAdvance' | 'runGallery' | 'runArchive' | 'runFree' | 'runPick' | 'runFigure' | 'decodeCode'>;

/** What the GA needs of a run's settings (the asked step length `target`, the sizes, the seed),
 *  and the simulated seconds per evaluation; the style targets (cadence, knee lift) absent or
 *  null when not asked. */
export type GaSettings = Pick<Settings, 'target' | 'population' | 'generations' | 'seed'> & Partial<Pick<Settings, 'cadence' | 'kneeLift'>> & { seconds: number };

/** The style targets of a run's settings, as the kernel takes them. */
export function styleOf(s: Partial<Pick<Settings, 'cadence' | 'kneeLift'>>): Style {
  return { cadence: s.cadence ?? null, kneeLift: s.kneeLift ?? null };
}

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
  /** The generation `population` is (the kernel's `generation()`). */
  private nextGeneration: number;
  /** A generation is being evaluated and advanced: a pick now is for the one after it. */
  private evaluating = false;
  /** The run's picks ("Breed from these"), by generation: those made and those still to come
   *  (a link's or a checkpoint's), as `sanwalk evolve --picks` takes them. */
  private picks_: RunPick[];

  private constructor(
    readonly service: RunService,
    private readonly id: number,
    readonly settings: GaSettings,
    private population: Uint8Array | null,
    private archived_: number,
    generation: number,
    picks: readonly RunPick[],
  ) {
    this.nextGeneration = generation;
    this.picks_ = picks.map((p) => ({ generation: p.generation, codes: [...p.codes] }));
  }

  /** A new run, or a saved one from its `start` (population and archive parts); `picks` are the
   *  favourites to breed from at their generations (a link's, or a saved run's). */
  static async start(service: RunService, settings: GaSettings, start?: RunStart, picks: readonly RunPick[] = []): Promise<EvolutionRun> {
    const { seed, population, generations, target, seconds } = settings;
    const first = await service.runStart({ seed, population, generations, target, seconds, archiveShare: 0, style: styleOf(settings) }, start);
    return new EvolutionRun(service, first.id, { ...settings }, first.population, first.archived, first.generation, picks);
  }

  /** The run's picks so far and to come, by generation (a copy). */
  get picks(): RunPick[] {
    return this.picks_.map((p) => ({ generation: p.generation, codes: [...p.codes] }));
  }

  /** The generation a pick made now breeds from: the one about to be evaluated, or, while one
   *  is being evaluated, the next (null once there is none left to breed). */
  get pickGeneration(): number | null {
    const k = this.evaluating ? this.nextGeneration + 1 : this.nextGeneration;
    // Favourites at generation K breed generation K + 1, so the last generation takes none.
    return this.population && k < this.settings.generations - 1 ? k : null;
  }

  /**
   * "Breed from these": 1-4 favourites (genome codes) become the parents of the generation after
   * `pickGeneration` (and are kept as elites). Recorded with that generation, as `--picks`
   * replays it; picks after it (a link's) no longer apply: the run has left that path.
   */
  pick(codes: readonly string[]): RunPick {
    const generation = this.pickGeneration;
    if (generation === null) throw new Error('the run has no generation left to breed');
    if (codes.length < 1 || codes.length > MAX_FAVOURITES) throw new RangeError(`breed from 1 to ${MAX_FAVOURITES} favourites, not ${codes.length}`);
    const pick = { generation, codes: [...codes] };
    this.picks_ = [...this.picks_.filter((p) => p.generation < generation), pick];
    return { generation, codes: [...codes] };
  }

  /** Hands the kernel the favourites picked for the generation about to be evaluated. */
  private async applyPick(): Promise<void> {
    const pick = this.picks_.find((p) => p.generation === this.nextGeneration);
    if (!pick) return;
    const genomes = await Promise.all(pick.codes.map((c) => this.service.decodeCode(c)));
    const favourites = new Uint8Array(genomes.reduce((n, g) => n + g.length, 0));
    let at = 0;
    for (const g of genomes) {
      favourites.set(g, at);
      at += g.length;
    }
    await this.service.runPick(this.id, favourites);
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
    const style = styleOf(this.settings);
    while (this.population) {
      if (this.population.length !== this.settings.population * genomeBytes)
        throw new RangeError(`a population of ${this.settings.population} needs ${this.settings.population * genomeBytes} bytes, got ${this.population.length}`);
      await this.applyPick();
      this.evaluating = true;
      let g: Awaited<ReturnType<RunService['runAdvance']>>;
      let metrics: Float64Array;
      try {
        metrics = await evaluator.evaluate(this.population, target, seconds, style);
        g = await this.service.runAdvance(this.id, metrics);
      } finally {
        this.evaluating = false;
      }
      this.archived_ = g.archived;
      this.population = g.next?.population ?? null;
      this.nextGeneration = g.next?.generation ?? this.settings.generations;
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

  /** The paper's figure 4 from the run's gallery of `max` walks: the two walks that move most
   *  differently (indices into the gallery's order) and the kernel's SVG of them. */
  figure(max: number): Promise<{ pair: number[]; svg: string }> {
    return this.service.runFigure(this.id, max);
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
