// The page's run (the kernel's Evolution, each generation evaluated in chunks as the worker pool
// splits it) ends with the same genome as the native `sanwalk evolve`.
import { describe, expect, it } from 'vitest';
import type { GenerationResult } from '../../web/engine/ga';
import { kernelFacts, encodeCode } from '../../web/engine/kernel';
import { cliEvolveCode } from '../support/cli';
import { evolveInNode, loadKernel } from '../support/kernel-node';

async function runTs(parts: number, step: number, pop: number, gens: number, seed: number): Promise<GenerationResult[]> {
  loadKernel();
  const results: GenerationResult[] = [];
  for await (const r of evolveInNode(parts, { target: step, population: pop, generations: gens, seed, seconds: kernelFacts().evaluationSeconds })) {
    results.push(r);
  }
  return results;
}

describe('GA loop', () => {
  it('reports every generation in order, with best ≥ mean', async () => {
    const results = await runTs(1, 0.5, 20, 3, 5);
    expect(results.map((r) => r.generation)).toEqual([0, 1, 2]);
    for (const r of results) {
      expect(r.best).toBeGreaterThanOrEqual(r.mean);
      expect(r.bestMetrics[0]).toBe(r.best);
    }
  });

  it('gives the same best genome split over 1 or 2 workers', async () => {
    const a = await runTs(1, 0.5, 24, 2, 9);
    const b = await runTs(2, 0.5, 24, 2, 9);
    expect(encodeCode(b.at(-1)!.bestGenome)).toBe(encodeCode(a.at(-1)!.bestGenome));
  });

  it('matches the native CLI: evolve --step 0.5 --pop 40 --gens 3 --seed 3', async () => {
    const results = await runTs(2, 0.5, 40, 3, 3);
    expect(results.length).toBe(3);
    const code = encodeCode(results.at(-1)!.bestGenome);
    expect(code).toBe(cliEvolveCode({ step: 0.5, pop: 40, gens: 3, seed: 3 }));
  });
});
