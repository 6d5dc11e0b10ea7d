// A run of the GA as the page drives it: the GA itself is the kernel's `Evolution` (the loop of
// `sanwalk evolve` and `sanwalk paper`: archive, best, the last generation's pick, breeding),
// held in the service instance. This file only spreads each generation's evaluation over an
// `Evaluator` (the worker pool in the browser, the kernel in Node for the tests) and hands the
// metrics back, so the page ends on the command's genome.
import type { ArchiveParts, GalleryParts, KernelApi, RunSettings, RunStart } from '../worker/facade';
import type { Evaluated, Trial } from '../../lib/kernel-facts';
import { MAX_FAVOURITES, type RunPick } from './picks';

/** What evaluates a generation: the worker pool, or the kernel itself in the unit tests. */
export interface Evaluator {
  /** Bytes per genome and f64s per individual's metrics (from genomeBytes()/metricsLen()). */
  readonly genomeBytes: number;
  readonly metricsLen: number;
  /** Metrics of every genome, in population order (the pool splits this across workers), in the
   *  run's trial, with the trial they were evaluated at. */
  evaluate(genomes: Uint8Array, trial: Trial): Promise<Evaluated>;
}

/** The service calls a run needs (facade.ts). */
export type RunService = Pick<KernelApi, 'runStart' | 'runAdvancePending' | 'runGallery' | 'runArchive' | 'runFree' | 'runPick' | 'runFigure' | 'decodeCode'>;

export type { RunSettings } from '../worker/facade';
import type { Breeding } from '../worker/kernel/run';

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
  /** Evaluations the run has not made so far because it knew their outcome (elites carried
   *  over, copies of a parent, repeats within a generation). */
  saved: number;
  /** The bred population of generation + 1 (null after the last generation): what a saved
   *  run resumes from, so resuming re-evaluates exactly what an uninterrupted run would. */
  next: Uint8Array | null;
  /** How `next` was bred from this generation (the kernel's record), or null. */
  breeding: Breeding | null;
}

export type { RunStart as GaStart } from '../worker/facade';

/** One run in the service instance, by its handle. */
export class EvolutionRun {
  private freed = false;
  /** The generation `population` is (the kernel's `generation()`). */
  private nextGeneration: number;
  /** A generation is being evaluated and advanced: a pick now is for the one after it. */
  private evaluating = false;
  /** A pick is being handed to the kernel: no other pick until it has taken it. */
  private handing = false;
  /** The run's picks ("Breed from these"), by generation: those made and those still to come
   *  (a link's or a checkpoint's), as `sanwalk evolve --picks` takes them. */
  private picks_: RunPick[];
  /** The run's generations now (the kernel's `generations()`): the asked number, plus
   *  `moreGenerations()` for each pick at an end. */
  private generations_: number;

  private constructor(
    readonly service: RunService,
    private readonly id: number,
    readonly settings: RunSettings,
    /** The run's trial as the kernel made it: each generation is evaluated at it, untouched. */
    private readonly trial_: Trial,
    private population: Uint8Array | null,
    /** The individuals of `population` the run does not know the outcome of: what is evaluated. */
    private pending: Uint32Array,
    private archived_: number,
    generation: number,
    generations: number,
    picks: readonly RunPick[],
  ) {
    this.nextGeneration = generation;
    this.generations_ = generations;
    this.picks_ = picks.map((p) => ({ generation: p.generation, codes: [...p.codes] }));
  }

  /** A new run, or a saved one from its `start` (population and archive parts); `picks` are the
   *  favourites to breed from at their generations (a link's, or a saved run's).
   *  `settings.generations` is the run's total: the asked number for a new run, the total when
   *  it was saved for a saved one that went on past an end. */
  static async start(service: RunService, settings: RunSettings, start?: RunStart, picks: readonly RunPick[] = []): Promise<EvolutionRun> {
    const first = await service.runStart(settings, start);
    return new EvolutionRun(service, first.id, { ...settings }, first.trial, first.population, first.pending, first.archived, first.generation, first.generations, picks);
  }

  /** The run's trial as the kernel made it (a copy): what its generations are evaluated at. */
  get trial(): Trial {
    return { ...this.trial_ };
  }

  /** The run's generations now: the asked number, plus `moreGenerations()` for each pick at an
   *  end (the kernel's `generations()`, as the last call into the run left it). */
  get totalGenerations(): number {
    return this.generations_;
  }

  /** The run's picks so far and to come, by generation (a copy). */
  get picks(): RunPick[] {
    return this.picks_.map((p) => ({ generation: p.generation, codes: [...p.codes] }));
  }

  /** Whether the run has evaluated its last generation (and no pick at it has bred past it). */
  get ended(): boolean {
    return this.population === null;
  }

  /** The generation a pick made now breeds from: the one about to be evaluated, or, while one
   *  is being evaluated, the next; at the last generation (about to be evaluated, in flight, or
   *  the run ended) the last one, and the run goes on past its end (null once freed, and while
   *  a pick is being handed to the kernel). */
  get pickGeneration(): number | null {
    if (this.freed || this.handing) return null;
    const last = this.generations_ - 1;
    if (!this.population) return last;
    return this.evaluating ? Math.min(this.nextGeneration + 1, last) : this.nextGeneration;
  }

  /**
   * "Breed from these": 1-4 favourites (genome codes) become the parents of the generation after
   * `pickGeneration` (and are kept as elites). Recorded with that generation, as `--picks`
   * replays it; picks after it (a link's) no longer apply: the run has left that path. A pick at
   * the last generation goes on past the end: before that generation is evaluated the kernel
   * takes it then; once the run has ended (or while its last generation is in flight) it waits
   * for `breedPastEnd` (the next `generations()` calls it), which gives the same next
   * generation.
   */
  pick(codes: readonly string[]): RunPick {
    const generation = this.pickGeneration;
    if (generation === null) throw new Error('the run was freed: it cannot breed from favourites');
    if (codes.length < 1 || codes.length > MAX_FAVOURITES) throw new RangeError(`breed from 1 to ${MAX_FAVOURITES} favourites, not ${codes.length}`);
    const pick = { generation, codes: [...codes] };
    this.picks_ = [...this.picks_.filter((p) => p.generation < generation), pick];
    return { generation, codes: [...codes] };
  }

  /** The pick at the end of an ended run, waiting to breed past it (null: none, or the run has
   *  not ended). */
  get endPick(): RunPick | null {
    if (this.population) return null;
    const last = this.generations_ - 1;
    const pick = this.picks_.find((p) => p.generation === last);
    return pick ? { generation: pick.generation, codes: [...pick.codes] } : null;
  }

  /** The ended run goes on past its end from the pick at its last generation (`endPick`): the
   *  kernel breeds the next generation from the favourites at once and the run has
   *  `moreGenerations()` more. Returns the generation to evaluate next (a copy) and the pick. */
  async breedPastEnd(): Promise<{ generation: number; population: Uint8Array; pick: RunPick }> {
    const pick = this.endPick;
    if (!pick) throw new Error('the run has not ended with favourites picked at its last generation');
    const bred = await this.hand(pick);
    if (!bred.next) throw new Error('the kernel did not breed past the end of the run');
    this.population = bred.next.population;
    this.pending = bred.next.pending;
    this.nextGeneration = bred.next.generation;
    return { generation: bred.next.generation, population: bred.next.population.slice(), pick };
  }

  /** A pick's genomes, one after another, as the kernel's `pick` takes them. */
  private async favourites(pick: RunPick): Promise<Uint8Array> {
    const genomes = await Promise.all(pick.codes.map((c) => this.service.decodeCode(c)));
    const favourites = new Uint8Array(genomes.reduce((n, g) => n + g.length, 0));
    let at = 0;
    for (const g of genomes) {
      favourites.set(g, at);
      at += g.length;
    }
    return favourites;
  }

  /** Hands the kernel the favourites picked for the generation about to be evaluated (at the
   *  last generation the kernel extends the run). */
  private async applyPick(): Promise<void> {
    const pick = this.picks_.find((p) => p.generation === this.nextGeneration);
    if (!pick) return;
    await this.hand(pick);
  }

  /** Gives the kernel a pick (`Evolution.pick`); the run's generations are what it says then. */
  private async hand(pick: RunPick): Promise<Awaited<ReturnType<RunService['runPick']>>> {
    this.handing = true;
    try {
      const picked = await this.service.runPick(this.id, await this.favourites(pick));
      this.generations_ = picked.generations;
      return picked;
    } finally {
      this.handing = false;
    }
  }

  /** Distinct walks in the run's archive after the last generation evaluated. */
  get archived(): number {
    return this.archived_;
  }

  /**
   * Evaluates the run's generations on `evaluator`, yielding after each. The caller pauses by
   * not pulling the next value and stops with `return()`; the last yielded `bestGenome` is the
   * run's result. An ended run with a pick at its end (`endPick`) goes on past it; called again
   * after such a pick, it evaluates the generations past the end.
   */
  async *generations(evaluator: Evaluator): AsyncGenerator<GenerationResult, void, void> {
    const { genomeBytes, metricsLen } = evaluator;
    for (;;) {
      if (!this.population) {
        if (!this.endPick) return;
        await this.breedPastEnd();
      }
      if (!this.population) return;
      if (this.population.length !== this.settings.population * genomeBytes)
        throw new RangeError(`a population of ${this.settings.population} needs ${this.settings.population * genomeBytes} bytes, got ${this.population.length}`);
      await this.applyPick();
      this.evaluating = true;
      let g: Awaited<ReturnType<RunService['runAdvancePending']>>;
      let metrics: Float64Array;
      try {
        // The run's trial goes out with the genomes whose outcome the run does not know and
        // comes back with their metrics; the kernel fills in the rest.
        const genomes = pendingGenomes(this.population, this.pending, genomeBytes);
        const evaluated = this.pending.length > 0 ? await evaluator.evaluate(genomes, this.trial_) : { metrics: new Float64Array(0), trial: this.trial_ };
        g = await this.service.runAdvancePending(this.id, evaluated);
        metrics = g.metrics;
      } finally {
        this.evaluating = false;
      }
      this.archived_ = g.archived;
      this.generations_ = g.generations;
      this.population = g.next?.population ?? null;
      this.pending = g.next?.pending ?? new Uint32Array(0);
      this.nextGeneration = g.next?.generation ?? g.generations;
      yield {
        generation: g.generation,
        bestIndex: g.bestIndex,
        best: g.best,
        mean: g.mean,
        bestGenome: g.bestGenome,
        bestMetrics: metrics.slice(g.bestIndex * metricsLen, (g.bestIndex + 1) * metricsLen),
        metrics,
        archived: g.archived,
        saved: g.saved,
        next: this.population ? this.population.slice() : null,
        breeding: g.breeding,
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

/** The genomes at `pending` of a population, one after another. */
function pendingGenomes(population: Uint8Array, pending: Uint32Array, genomeBytes: number): Uint8Array {
  const genomes = new Uint8Array(pending.length * genomeBytes);
  for (const [k, i] of pending.entries()) genomes.set(population.subarray(i * genomeBytes, (i + 1) * genomeBytes), k * genomeBytes);
  return genomes;
}
