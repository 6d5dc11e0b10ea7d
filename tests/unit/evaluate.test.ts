// Splitting a generation across workers cannot change its metrics: evaluating the population in
// chunks gives bit-identical numbers to evaluating it whole.
import { describe, expect, it } from 'vitest';
import { chunkRanges } from '../../web/engine/pool';
import { fitnessOf, Metric } from '../../web/engine/kernel';
import { evaluateInChunks, loadKernel } from '../support/kernel-node';

const k = loadKernel();

function bits(a: Float64Array): number[] {
  return Array.from(new Uint32Array(a.buffer.slice(a.byteOffset, a.byteOffset + a.byteLength)));
}

describe('evaluate', () => {
  const pop = 30;
  const population = k.initialPopulation(3, pop);

  it('returns metricsLen() finite numbers per genome', () => {
    const metrics = k.evaluate(population, 0.5, 10);
    // The contract's 8 metrics come first; the kernel may append more.
    expect(k.metricsLen()).toBeGreaterThanOrEqual(8);
    expect(metrics.length).toBe(pop * k.metricsLen());
    for (const m of metrics) expect(Number.isFinite(m)).toBe(true);
  });

  it('gives bit-identical metrics whole and split in 2 chunks (and in 7)', () => {
    const whole = k.evaluate(population, 0.5, 10);
    expect(bits(evaluateInChunks(population, 0.5, 10, 2))).toEqual(bits(whole));
    expect(bits(evaluateInChunks(population, 0.5, 10, 7))).toEqual(bits(whole));
  });

  it('depends on the target step length (fitness changes, travel does not)', () => {
    const a = k.evaluate(population, 0.3, 10);
    const b = k.evaluate(population, 0.7, 10);
    const stride = k.metricsLen();
    for (let i = 0; i < pop; i++) expect(a[i * stride + Metric.distance]).toBe(b[i * stride + Metric.distance]);
    // Only gaits that took steps have a step length to compare with the target.
    const stepped = Array.from({ length: pop }, (_, i) => a[i * stride + Metric.steps]!).some((s) => s >= 2);
    if (stepped) expect(bits(fitnessOf(a, stride))).not.toEqual(bits(fitnessOf(b, stride)));
  });

  it('replay of one genome gives the numbers evaluate gave it', () => {
    const metrics = k.evaluate(population, 0.5, 10);
    const stride = k.metricsLen();
    const gb = k.genomeBytes();
    const i = k.bestIndex(fitnessOf(metrics, stride));
    const one = k.replay(population.slice(i * gb, (i + 1) * gb), 0.5, 10);
    expect(bits(one)).toEqual(bits(metrics.slice(i * stride, (i + 1) * stride)));
  });

  it('bestIndex is the argmax with the lowest index on ties', () => {
    expect(k.bestIndex(new Float64Array([1, 5, 3, 5]))).toBe(1);
    expect(k.bestIndex(new Float64Array([-2, -1, -3]))).toBe(1);
  });
});

describe('chunkRanges (the pool split)', () => {
  it('covers every index once, contiguously, with sizes differing by at most one', () => {
    for (const [count, parts] of [
      [1000, 2],
      [60, 2],
      [61, 4],
      [3, 8],
      [1, 1],
    ] as const) {
      const ranges = chunkRanges(count, parts);
      expect(ranges.length).toBe(Math.min(count, parts));
      let next = 0;
      for (const r of ranges) {
        expect(r.start).toBe(next);
        next += r.size;
      }
      expect(next).toBe(count);
      const sizes = ranges.map((r) => r.size);
      expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
    }
  });
});
