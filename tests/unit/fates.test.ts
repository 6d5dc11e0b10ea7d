// The page's one fate vocabulary (web/lib/fates.ts) against the kernel: the words are the
// kernel's fate names in its order, each exclusion reason maps to the fate the kernel gives it,
// and the six markers are six different shapes.
import { describe, expect, it } from 'vitest';
import { Metric } from '../../web/evolve/worker/kernel';
import { EXCLUDED_FATES, FATE_COLORS, FATE_KEYS, FATE_SHAPES, REASON_FATE, shapePath } from '../../web/lib/fates';
import { en } from '../../web/lib/i18n/en';
import { loadKernel } from '../support/kernel-node';

const k = loadKernel();

describe('the fates', () => {
  it("are the kernel's, in its order, in the page's English words", () => {
    expect(FATE_KEYS.map((key) => en[key])).toEqual(Array.from({ length: 6 }, (_, c) => k.fateName(c)));
  });

  it('map each exclusion reason to the fate the kernel gives it', () => {
    const population = k.initialPopulation(3, 300);
    const metrics = k.evaluate(population, k.trial(0.5, 10));
    const fates = k.populationFates(metrics, 0.5);
    const stride = k.metricsLen();
    const seen = new Set<number>();
    for (let i = 0; i < 300; i++) {
      const excluded = metrics[i * stride + Metric.excluded]!;
      if (excluded === 0) continue;
      const fate = REASON_FATE[k.excludedReasonName(excluded)];
      expect(fate).toBe(fates[i]);
      seen.add(fate!);
    }
    expect(seen.size).toBeGreaterThan(1);
    for (const f of seen) expect(EXCLUDED_FATES).toContain(f);
  });

  it('have six colours and six marker shapes', () => {
    expect(new Set(FATE_COLORS).size).toBe(6);
    expect(new Set(FATE_SHAPES).size).toBe(6);
    expect(new Set(FATE_SHAPES.map((s) => shapePath(s, 6, 6, 5))).size).toBe(6);
  });
});
