// What the tour's steps say of one generation, from the run's own data: the kernel's breeding
// record of a child (its tournaments, its parents, which genes came from which parent, which
// mutation changed) and the parents' generation's metrics. Pure: no DOM.
import { Metric } from '../lib/kernel-facts';
import type { Breeding } from '../evolve/worker/kernel/run';

/** One generation as the run reported it, with how the next was bred from it. */
export interface BredGeneration {
  /** The parents' generation, from 0. */
  generation: number;
  /** The parents' metrics, `metricsLen()` each, in population order. */
  metrics: Float64Array;
  breeding: Breeding;
}

/** An individual of the parents' generation, as its 10 s trial measured it. */
export interface Individual {
  index: number;
  fitness: number;
  stepLength: number;
}

/** The child the tour follows through selection, crossover and mutation. */
export interface ChildLesson {
  /** The parents' generation (from 0) and the child's index in the next. */
  generation: number;
  child: number;
  size: number;
  elites: number;
  /** The tournaments' entrants for each parent, and the winners. */
  contestA: Individual[];
  contestB: Individual[];
  a: Individual;
  b: Individual;
  fromA: number;
  fromB: number;
  /** Genes mutation changed: real genes, weights, the ankle's. */
  mutatedReal: number;
  mutatedWeights: number;
  mutatedAnkle: number;
  genes: Uint8Array;
  realCount: number;
  weightCount: number;
}

function individual(g: BredGeneration, index: number): Individual {
  const len = g.metrics.length / g.breeding.origin.length;
  return { index, fitness: g.metrics[index * len + Metric.fitness]!, stepLength: g.metrics[index * len + Metric.stepLength]! };
}

/** The first child bred by selection, crossover and mutation all three (the lowest index), or
 *  one with crossover only, or none (a generation bred from picks has no tournaments). */
export function childLesson(g: BredGeneration): ChildLesson | null {
  const b = g.breeding;
  if (b.fromPicks) return null;
  const n = b.origin.length;
  const genesOf = (c: number): Uint8Array => b.genes.subarray(c * b.geneCount, (c + 1) * b.geneCount);
  const crossed = (c: number): boolean => b.origin[c] === 1 && b.parents[2 * c + 1]! >= 0;
  const mutated = (c: number): boolean => genesOf(c).some((x) => (x & 2) !== 0);
  let child = -1;
  for (let c = 0; c < n && child < 0; c++) if (crossed(c) && mutated(c)) child = c;
  for (let c = 0; c < n && child < 0; c++) if (crossed(c)) child = c;
  if (child < 0) return null;
  const genes = genesOf(child).slice();
  const contest = (k: number): Individual[] =>
    Array.from(b.contests.subarray((2 * child + k) * b.tournament, (2 * child + k + 1) * b.tournament))
      .filter((i) => i >= 0)
      .map((i) => individual(g, i));
  let fromB = 0;
  const mutatedIn = [0, 0, 0];
  genes.forEach((x, i) => {
    fromB += x & 1;
    if (x & 2) mutatedIn[i < b.realCount ? 0 : i < b.realCount + b.weightCount ? 1 : 2]!++;
  });
  return {
    generation: g.generation,
    child,
    size: n,
    elites: b.origin.filter((o) => o === 0).length,
    contestA: contest(0),
    contestB: contest(1),
    a: individual(g, b.parents[2 * child]!),
    b: individual(g, b.parents[2 * child + 1]!),
    fromA: genes.length - fromB,
    fromB,
    mutatedReal: mutatedIn[0]!,
    mutatedWeights: mutatedIn[1]!,
    mutatedAnkle: mutatedIn[2]!,
    genes,
    realCount: b.realCount,
    weightCount: b.weightCount,
  };
}
