// The kernel's record of a breeding, as the page gets it (the bindings' `Evolution.breeding`,
// through the run in the service): each bred child of the next generation is, gene by gene, the
// parent the record names, changed exactly where it says mutation changed it; elites are their
// parent unchanged. And the tour's lesson of one child (web/tour/lesson.ts) is that record.
import { describe, expect, it } from 'vitest';
import { childLesson } from '../../web/tour/lesson';
import * as kernel from '../../web/evolve/worker/kernel';
import { evolveInNode, loadKernel } from '../support/kernel-node';

const RUN = { target: 0.5, population: 60, generations: 2, seed: 3 };

/** A genome's genes in genome order (reals, weights, ankle), from its bytes (the codec's version
 *  4: body byte, 21 u16 reals, 120 3-bit weights, 5 u16 ankle genes). */
function genes(bytes: Uint8Array, realCount: number, weightCount: number, ankle: boolean): number[] {
  const out: number[] = [];
  for (let i = 0; i < realCount; i++) out.push(bytes[2 + 2 * i]! | (bytes[3 + 2 * i]! << 8));
  const from = 2 + 2 * realCount;
  for (let i = 0; i < weightCount; i++) {
    let w = 0;
    for (let b = 0; b < 3; b++) {
      const bit = 3 * i + b;
      w |= ((bytes[from + (bit >> 3)]! >> (bit & 7)) & 1) << b;
    }
    out.push(w - 2);
  }
  const ankleFrom = from + Math.ceil((3 * weightCount) / 8);
  if (ankle) for (let i = 0; i < 5; i++) out.push(bytes[ankleFrom + 2 * i]! | (bytes[ankleFrom + 1 + 2 * i]! << 8));
  return out;
}

describe('the breeding record', () => {
  it('is what the GA did to the next generation, and the lesson follows it', async () => {
    loadKernel();
    const size = kernel.genomeBytes();
    const parents = kernel.initialPopulation(RUN.seed, RUN.population);
    const run = evolveInNode(1, RUN);
    const first = (await run.next()).value!;
    await run.return(undefined);
    const b = first.breeding!;
    const children = first.next!;
    expect(b.parentsGeneration).toBe(0);
    expect(b.origin.length).toBe(RUN.population);
    const at = (pop: Uint8Array, i: number): Uint8Array => pop.subarray(i * size, (i + 1) * size);
    const ankle = b.geneCount > b.realCount + b.weightCount;
    let bred = 0;
    let mutated = 0;
    for (let c = 0; c < RUN.population; c++) {
      const child = genes(at(children, c), b.realCount, b.weightCount, ankle);
      const a = b.parents[2 * c]!;
      if (b.origin[c] === 0) expect(at(children, c)).toEqual(at(parents, a));
      if (b.origin[c] !== 1) continue;
      bred++;
      const pa = genes(at(parents, a), b.realCount, b.weightCount, ankle);
      const pb = b.parents[2 * c + 1]! >= 0 ? genes(at(parents, b.parents[2 * c + 1]!), b.realCount, b.weightCount, ankle) : pa;
      for (let k = 0; k < b.geneCount; k++) {
        const code = b.genes[c * b.geneCount + k]!;
        const from = code & 1 ? pb : pa;
        if (code & 2) {
          mutated++;
          expect(child[k], `child ${c} gene ${k}`).not.toBe(from[k]);
        } else expect(child[k], `child ${c} gene ${k}`).toBe(from[k]);
      }
    }
    expect(bred).toBeGreaterThan(RUN.population / 2);
    expect(mutated).toBeGreaterThan(0);

    const lesson = childLesson({ generation: first.generation, metrics: first.metrics, breeding: b })!;
    const c = lesson.child;
    expect(b.origin[c]).toBe(1);
    expect([lesson.a.index, lesson.b.index]).toEqual([b.parents[2 * c], b.parents[2 * c + 1]]);
    expect(lesson.genes).toEqual(b.genes.slice(c * b.geneCount, (c + 1) * b.geneCount));
    expect(lesson.fromA + lesson.fromB).toBe(b.geneCount);
    const metricsLen = first.metrics.length / RUN.population;
    expect(lesson.a.fitness).toBe(first.metrics[lesson.a.index * metricsLen + kernel.Metric.fitness]);
    // Each parent is the fittest entrant of its tournament.
    for (const [contest, winner] of [
      [lesson.contestA, lesson.a],
      [lesson.contestB, lesson.b],
    ] as const) {
      expect(contest.length).toBe(b.tournament);
      expect(Math.max(...contest.map((e) => e.fitness))).toBe(winner.fitness);
    }
  });
});
