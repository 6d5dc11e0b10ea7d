// One run of the GA a generation at a time (wasm/bindings/src/run.rs, kernel::run::Evolution):
// the loop of `sanwalk evolve` and `sanwalk paper`, archive, picks and breeding all inside. The
// run makes its trial once (`Evolution.trial()`) from the asked settings.
import * as raw from '../../../../wasm/pkg/sanwalk_wasm.js';
import type { PicksReach, Trial } from '../../../lib/kernel-facts';
import type { Settings } from '../../shared/settings';
import { said } from './ready';
import { holdTrial, trialOf } from './trial';

/** The settings a run is made of besides its trial: seed, population and generations. */
export type RunSize = Pick<Settings, 'seed' | 'population' | 'generations'>;

/** What `Evolution.advance` said of one evaluated generation. */
export interface Generation {
  generation: number;
  /** The generation's best (in the last generation, the kernel's pick: the run's result). */
  bestIndex: number;
  best: number;
  mean: number;
  /** Distinct walks in the run's archive so far. */
  archived: number;
}

/** How the generation a run evaluates next was bred (kernel::run::Breeding), child by child:
 *  the kernel's own record of its selection, crossover and mutation. */
export interface Breeding {
  /** The parents' generation (the one `advance` last took). */
  parentsGeneration: number;
  /** Bred from the person's picks: `parents` index the picks, not the parents' generation. */
  fromPicks: boolean;
  /** Entrants per tournament. */
  tournament: number;
  /** Genes per genome, in genome order (reals, weights, the ankle's). */
  geneCount: number;
  /** Of them the real genes first, then the network's weights (then the ankle's genes). */
  realCount: number;
  weightCount: number;
  /** Per child: 0 elite (passed unchanged), 1 bred, 2 from the archive, 3 a pick. */
  origin: Uint8Array;
  /** Two per child: the first parent (the genome it starts as) and the second (crossover), -1
   *  for none. */
  parents: Int32Array;
  /** `tournament` entrants per parent per child, in the order drawn (-1: none). */
  contests: Int32Array;
  /** `geneCount` per child: bit 0 the gene came from the second parent, bit 1 mutation changed it. */
  genes: Uint8Array;
}

/** A run's config as the kernel makes and checks it (kernel::run::Config), with its trial made
 *  and checked there, once, from `at`'s numbers. */
function runConfig(size: RunSize, at: Trial, generations = size.generations): raw.RunConfig {
  return said(() => new raw.RunConfig(size.seed, size.population, generations, at.target, at.seconds, at.cadence, at.kneeLift));
}

/** One run of the GA (the kernel's `Evolution`), its trial's numbers and its summaries typed. */
export class Evolution {
  private constructor(private readonly inner: raw.Evolution) {}

  /** Generation 0 of a run of `size` at `trial`; `from` (a genome, or empty) replaces individual 0. */
  static start(size: RunSize, at: Trial, from: Uint8Array = new Uint8Array(0)): Evolution {
    const config = runConfig(size, at);
    try {
      return new Evolution(said(() => new raw.Evolution(config, from)));
    } finally {
      config.free();
    }
  }

  /** A run saved before evaluating `generation`: its population and its archive's parts.
   *  `size.generations` is the run's generations then, `asked` what it was asked for (fewer
   *  when picks at an end went on past it). */
  static resume(size: RunSize, at: Trial, asked: number, generation: number, population: Uint8Array, archiveGenomes: Uint8Array, archiveMetrics: Float64Array): Evolution {
    const config = runConfig(size, at);
    try {
      return new Evolution(said(() => raw.Evolution.resume(config, asked, generation, population, archiveGenomes, archiveMetrics)));
    } finally {
      config.free();
    }
  }

  /** The run's trial: what its generations are evaluated at and handed back with to `advance`. */
  trial(): Trial {
    const held = this.inner.trial();
    try {
      return trialOf(held);
    } finally {
      held.free();
    }
  }

  generation(): number {
    return this.inner.generation();
  }

  generations(): number {
    return this.inner.generations();
  }

  population(): Uint8Array {
    return this.inner.population();
  }

  isDone(): boolean {
    return this.inner.isDone();
  }

  /** Takes the metrics of `population()` with the trial they were evaluated at (any other than
   *  the run's is refused): the generation's summary; the kernel breeds the next. */
  advance(at: Trial, metrics: Float64Array): Generation {
    const held = holdTrial(at);
    try {
      const g = said(() => this.inner.advance(held, metrics));
      const summary = { generation: g.generation, bestIndex: g.bestIndex, best: g.best, mean: g.mean, archived: g.archived };
      g.free();
      return summary;
    } finally {
      held.free();
    }
  }

  /** The individuals of `population()` whose outcome the run does not know yet, in order: only
   *  these need evaluating (elites carried over, copies of a parent and repeats within the
   *  generation take the outcome the run knows). */
  pending(): Uint32Array {
    return this.inner.pending();
  }

  /** `advance` with the metrics of the `pending()` individuals only, in its order: the same
   *  summary, and the same run, as `advance` with every individual evaluated. */
  advancePending(at: Trial, metrics: Float64Array): Generation {
    const held = holdTrial(at);
    try {
      const g = said(() => this.inner.advancePending(held, metrics));
      const summary = { generation: g.generation, bestIndex: g.bestIndex, best: g.best, mean: g.mean, archived: g.archived };
      g.free();
      return summary;
    } finally {
      held.free();
    }
  }

  /** The metrics of the whole generation `advance` last took (`metricsLen()` each, in order). */
  evaluatedMetrics(): Float64Array {
    return this.inner.evaluatedMetrics();
  }

  /** How the generation to evaluate next was bred, or null (generation 0, a resumed run's first). */
  breeding(): Breeding | null {
    const b = this.inner.breeding();
    if (!b) return null;
    try {
      return {
        parentsGeneration: b.parentsGeneration,
        fromPicks: b.fromPicks,
        tournament: b.tournament,
        geneCount: b.geneCount,
        realCount: b.realCount,
        weightCount: b.weightCount,
        origin: b.origin,
        parents: b.parents,
        contests: b.contests,
        genes: b.genes,
      };
    } finally {
      b.free();
    }
  }

  /** Evaluations the run has not made because it knew their outcome, in all. */
  saved(): number {
    return this.inner.saved();
  }

  /** "Breed from these": 1-4 favourite genomes (bytes, one after another). */
  pick(favourites: Uint8Array): void {
    said(() => this.inner.pick(favourites));
  }

  evaluatedGenome(index: number): Uint8Array {
    return said(() => this.inner.evaluatedGenome(index));
  }

  archiveGenomes(): Uint8Array {
    return this.inner.archiveGenomes();
  }

  archiveMetrics(): Float64Array {
    return this.inner.archiveMetrics();
  }

  archiveSize(): number {
    return this.inner.archiveSize();
  }

  galleryGenomes(max: number): Uint8Array {
    return this.inner.galleryGenomes(max);
  }

  galleryMetrics(max: number): Float64Array {
    return this.inner.galleryMetrics(max);
  }

  figurePair(max: number): Uint32Array {
    return this.inner.figurePair(max);
  }

  figureSvg(max: number): string {
    return said(() => this.inner.figureSvg(max));
  }

  free(): void {
    this.inner.free();
  }
}

/** How far a run of `asked` generations goes with picks at `generations` (0-based, rising, as
 *  `parsePicks` gives them), and which of them it gets to: the kernel's rule
 *  (kernel::run::picks_reach, the one `Evolution.pick` extends a run by, and `sanwalk evolve
 *  --picks` refuses a pick past the end with). A pick at the last generation so far goes on past
 *  the end for `moreGenerations()`, so a later pick may lie in generations only it made. */
export function picksReach(asked: number, generations: readonly number[]): PicksReach {
  // The kernel counts generations in u32s: a number that is not one would wrap silently.
  for (const n of [asked, ...generations]) if (!Number.isInteger(n) || n < 0 || n > 0xffffffff) throw new Error(`${n} is not a generation`);
  const reach = said(() => raw.picksReach(asked, Uint32Array.from(generations)));
  try {
    return { generations: reach.generations, kept: Array.from(reach.kept, (k) => k === 1) };
  } finally {
    reach.free();
  }
}
