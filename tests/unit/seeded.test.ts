// "Evolve from here" in the browser (generation 0 with individual 0 replaced by the shared
// genome) is the same run as `sanwalk evolve --from CODE`.
import { describe, expect, it } from 'vitest';
import { decodeCode, encodeCode, evaluate, genomeBytes, initialPopulation, trial } from '../../web/evolve/worker/kernel';
import { kernelFacts } from '../../web/lib/kernel-facts';
import { seededPopulation } from '../../web/evolve/worker/seeded';
import { cliEvolveCode } from '../support/cli';
import { loadKernel, evolveInNode } from '../support/kernel-node';

describe('evolve from here', () => {
  it('matches the native evolve --from for the same settings', async () => {
    loadKernel();
    const from = cliEvolveCode({ step: 0.5, pop: 30, gens: 3, seed: 2 });
    const settings = { target: 0.5, population: 30, generations: 3, seed: 7 };
    const population = seededPopulation(initialPopulation(settings.seed, settings.population), decodeCode(from), genomeBytes());
    let last = '';
    let first = -Infinity;
    for await (const r of evolveInNode(2, settings, { generation: 0, population })) {
      if (r.generation === 0) first = r.best;
      last = encodeCode(r.bestGenome);
    }
    expect(last).toBe(cliEvolveCode({ step: 0.5, pop: 30, gens: 3, seed: 7, from }));
    // And it really started from the shared gait: generation 0's best is at least as fit.
    const shared = evaluate(decodeCode(from), trial(0.5, kernelFacts().evaluationSeconds))[0]!;
    expect(first).toBeGreaterThanOrEqual(shared);
  });
});
