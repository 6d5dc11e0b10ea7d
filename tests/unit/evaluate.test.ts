// The kernel's evaluate in Node: its layout (metricNames()), its dependence on the target, and
// that a replay repeats it (the argmax and breeding are the kernel's `Evolution`, tested by cargo
// and in ga.test.ts). The pool's chunk ranges: pool.test.ts; the split itself, on real workers
// through WorkerPool.evaluate, is tested in the browser (tests/e2e/pool.test.ts).
import { describe, expect, it } from 'vitest';
import { fitnessOf, Metric } from '../../web/lib/kernel-facts';
import { loadKernel } from '../support/kernel-node';

const k = loadKernel();

function bits(a: Float64Array): number[] {
  return Array.from(new Uint32Array(a.buffer.slice(a.byteOffset, a.byteOffset + a.byteLength)));
}

describe('evaluate', () => {
  const pop = 30;
  const population = k.initialPopulation(3, pop);

  it('returns metricsLen() finite numbers per genome', () => {
    const metrics = k.evaluate(population, k.trial(0.5, 10));
    // One number per named metric, each name once.
    expect(k.metricsLen()).toBe(k.metricNames().length);
    expect(new Set(k.metricNames()).size).toBe(k.metricNames().length);
    expect(metrics.length).toBe(pop * k.metricsLen());
    for (const m of metrics) expect(Number.isFinite(m)).toBe(true);
  });

  it('gives each genome the metrics it gets alone: evaluating one slice equals that slice of the whole', () => {
    const whole = k.evaluate(population, k.trial(0.5, 10));
    const gb = k.genomeBytes();
    const stride = k.metricsLen();
    const part = k.evaluate(population.slice(11 * gb, 19 * gb), k.trial(0.5, 10));
    expect(bits(part)).toEqual(bits(whole.slice(11 * stride, 19 * stride)));
  });

  it('depends on the target step length (fitness changes, travel does not)', () => {
    const a = k.evaluate(population, k.trial(0.3, 10));
    const b = k.evaluate(population, k.trial(0.7, 10));
    const stride = k.metricsLen();
    for (let i = 0; i < pop; i++) expect(a[i * stride + Metric.distance]).toBe(b[i * stride + Metric.distance]);
    // The target is an argument of the fitness: the same population scores differently.
    expect(bits(fitnessOf(a, stride))).not.toEqual(bits(fitnessOf(b, stride)));
  });

  it('replay of one genome gives the numbers evaluate gave it', () => {
    const metrics = k.evaluate(population, k.trial(0.5, 10));
    const stride = k.metricsLen();
    const gb = k.genomeBytes();
    // The fittest, the genome whose replay matters most (any index would do).
    const fitness = fitnessOf(metrics, stride);
    const i = fitness.reduce((b, f, j) => (f > fitness[b]! ? j : b), 0);
    const one = k.replay(population.slice(i * gb, (i + 1) * gb), 0.5, 10);
    expect(bits(one)).toEqual(bits(metrics.slice(i * stride, (i + 1) * stride)));
  });
});
