// The network seen working and selection seen working, through the bindings the page
// uses: `networkTrace` equals `sanwalk replay CODE --network` frame for frame for three genomes,
// its weights are the mirror-expanded genome, and `populationFates` names each individual's fate
// by the kernel's exclusions.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { Metric } from '../../web/evolve/worker/kernel';
import { cliNetwork } from '../support/cli-replay';
import { ROOT, loadKernel } from '../support/kernel-node';

const k = loadKernel();
const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const GENOMES = [0.3, 0.5, 0.7].map((target) => runs.find((r) => r.target === target)!.code);

describe('networkTrace', () => {
  for (const [i, code] of GENOMES.entries()) {
    it(`equals sanwalk replay --network frame for frame (genome ${i + 1} of 3)`, () => {
      const cli = cliNetwork(code);
      const frames = k.networkTrace(k.decodeCode(code), 20, 60);
      const len = k.networkFrameLen();
      expect(len).toBe(7);
      expect(k.networkNodeNames()).toEqual(cli.header.slice(2, 22));
      expect(frames.length / len).toBe(cli.rows.length);
      for (const [f, row] of cli.rows.entries()) {
        const at = f * len;
        expect(frames[at]!.toFixed(6)).toBe(row.t.toFixed(6));
        expect(frames[at + 1] === 0 ? 'L' : 'R').toBe(row.stance);
        const word = frames[at + 2]!;
        const lit = Array.from({ length: 20 }, (_, s) => ((word >>> s) & 1 ? '1' : '0')).join('');
        expect(lit, `frame ${f}`).toBe(row.lit);
        for (let a = 0; a < 4; a++) expect(frames[at + 3 + a]!.toFixed(6), `frame ${f} target ${a}`).toBe(row.targets[a]!.toFixed(6));
      }
    });
  }

  it('gives the mirror-expanded weights: each leg a mirror image of the other', () => {
    const w = k.networkWeights(k.decodeCode(GENOMES[1]!));
    expect(w.length).toBe(20 * 12);
    for (let s = 0; s < 20; s++) {
      for (let t = 0; t < 12; t++) {
        const v = w[s * 12 + t]!;
        expect(v >= -2 && v <= 2).toBe(true);
        expect(w[((s + 10) % 20) * 12 + ((t + 6) % 12)]).toBe(v);
      }
    }
  });
});

describe('populationFates', () => {
  it("names each individual's fate by its trial: exclusions by the kernel's reason, the rest walks or not yet", () => {
    const population = k.initialPopulation(1, 200);
    const metrics = k.evaluate(population, k.trial(0.5, 10));
    const fates = k.populationFates(metrics, 0.5);
    const stride = k.metricsLen();
    expect(fates.length).toBe(200);
    const names = Array.from({ length: 6 }, (_, c) => k.fateName(c));
    expect(names).toEqual(['walks', 'not yet a walk', 'fell', 'knee buckled', 'foot in the ground', 'broke the simulation']);
    const byReason: Record<string, string> = {
      'hip too low': 'fell',
      'knee too low': 'knee buckled',
      'foot sank into the ground': 'foot in the ground',
      'unstable simulation': 'broke the simulation',
    };
    for (let i = 0; i < 200; i++) {
      const excluded = metrics[i * stride + Metric.excluded]!;
      const fate = names[fates[i]!]!;
      if (excluded === 0) expect(['walks', 'not yet a walk']).toContain(fate);
      else expect(fate).toBe(byReason[k.excludedReasonName(excluded)]);
    }
    // A walk of the paper run walks in its trial; the same at a step length it was not evolved for does not.
    const walk = k.decodeCode(GENOMES[1]!);
    expect(k.fateName(k.populationFates(k.evaluate(walk, k.trial(0.5, 10)), 0.5)[0]!)).toBe('walks');
    expect(k.fateName(k.populationFates(k.evaluate(walk, k.trial(0.8, 10)), 0.8)[0]!)).toBe('not yet a walk');
    expect(k.eliteCount(1000)).toBe(20);
    expect(() => k.populationFates(metrics.subarray(0, 5), 0.5)).toThrow();
  });
});
