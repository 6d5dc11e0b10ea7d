// The GA loop of docs/interface.md, the same as `sanwalk evolve`: generation 0 from the seed,
// then evaluate / pick the best / breed, once per generation. All arithmetic that decides the
// result is the kernel's; this loop only orders the calls, so it can run over a worker pool in
// the browser or over the kernel directly in Node (tests) and give the same genome.
import { fitnessOf } from './kernel';

/** The kernel calls the loop needs; async so a worker pool can stand behind them. */
export interface GaKernel {
  /** Bytes per genome and f64s per individual's metrics (from genomeBytes()/metricsLen()). */
  readonly genomeBytes: number;
  readonly metricsLen: number;
  initialPopulation(seed: number, pop: number): Promise<Uint8Array>;
  /** Metrics of every genome, in population order (the pool splits this across workers). */
  evaluate(genomes: Uint8Array, target: number, seconds: number): Promise<Float64Array>;
  nextPopulation(seed: number, generation: number, genomes: Uint8Array, fitness: Float64Array): Promise<Uint8Array>;
  bestIndex(fitness: Float64Array): Promise<number>;
  /** The run's result after its last generation: among the `candidates` fittest, the fittest
   *  that walks honestly in its 20 s replay and keeps walking 120 s (kernel `run::pick`). */
  pickWalker(genomes: Uint8Array, fitness: Float64Array, target: number, candidates: number): Promise<number>;
}

/** How many of the last generation's fittest the run's result is picked from (as the CLI). */
export const PICK_CANDIDATES = 20;

export interface GaSettings {
  /** Target step length (m). */
  stepLength: number;
  population: number;
  generations: number;
  seed: number;
  /** Simulated seconds per evaluation. */
  seconds: number;
}

/** What one evaluated generation reports. */
export interface GenerationResult {
  generation: number;
  /** Index of the generation's best individual (lowest index on ties). */
  bestIndex: number;
  best: number;
  mean: number;
  /** The best genome's bytes (a copy) and its metrics. */
  bestGenome: Uint8Array;
  bestMetrics: Float64Array;
  /** All metrics of the generation, `metricsLen` each. */
  metrics: Float64Array;
  /** The evaluated generation's genomes (what `metrics` are of): the gait archive files them. */
  population: Uint8Array;
  /** The bred population of generation + 1 (null after the last generation): what a saved
   *  run resumes from, so resuming re-evaluates exactly what an uninterrupted run would. */
  next: Uint8Array | null;
}

/** Where a resumed run starts: the generation to evaluate next and its population bytes. */
export interface GaStart {
  generation: number;
  population: Uint8Array;
}

/**
 * Runs the GA, yielding after each generation is evaluated. The caller pauses by not pulling
 * the next value and stops with `return()`; the last yielded `bestGenome` is the run's result.
 */
export async function* evolve(kernel: GaKernel, settings: GaSettings, start?: GaStart): AsyncGenerator<GenerationResult, void, void> {
  const { genomeBytes, metricsLen } = kernel;
  let population = start ? start.population.slice() : await kernel.initialPopulation(settings.seed, settings.population);
  if (population.length !== settings.population * genomeBytes)
    throw new RangeError(`a population of ${settings.population} needs ${settings.population * genomeBytes} bytes, got ${population.length}`);
  for (let generation = start?.generation ?? 0; generation < settings.generations; generation++) {
    const metrics = await kernel.evaluate(population, settings.stepLength, settings.seconds);
    const fitness = fitnessOf(metrics, metricsLen);
    const last = generation + 1 === settings.generations;
    // The last generation's result is the kernel's pick (a walk that stays up), as `sanwalk evolve`.
    const best = last ? await kernel.pickWalker(population.slice(), fitness.slice(), settings.stepLength, PICK_CANDIDATES) : await kernel.bestIndex(fitness.slice());
    let sum = 0;
    for (const f of fitness) sum += f;
    const result: GenerationResult = {
      generation,
      bestIndex: best,
      best: fitness[best]!,
      mean: sum / fitness.length,
      bestGenome: population.slice(best * genomeBytes, (best + 1) * genomeBytes),
      bestMetrics: metrics.slice(best * metricsLen, (best + 1) * metricsLen),
      metrics,
      population,
      next: null,
    };
    // Breed before yielding so the next generation is ready when the caller asks for it;
    // the last generation is not bred (its best is the result).
    const next = last ? null : kernel.nextPopulation(settings.seed, generation, population, fitness);
    if (next) {
      population = await next;
      result.next = population.slice();
    }
    yield result;
  }
}
