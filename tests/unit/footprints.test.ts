// The footprints the view draws: the rows of the kernel's steps() (steps labelled, faults apart,
// replants never), on kernel walks and trajectories.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { footprintCounts, footprintsOf } from '../../web/walker/shared/footprints';
import { Landing, STEP_COLUMNS, metricsAt } from '../../web/lib/kernel-facts';
import { ROOT, loadKernel } from '../support/kernel-node';

/** Genome codes of the committed runs (docs/runs): gaits that walk, whatever they measure now.
 *  The body with feet's runs (`feet-*`) are measurements of walks that do not yet all walk. */
function committedCodes(): string[] {
  const dir = path.join(ROOT, 'docs', 'runs');
  const text = fs
    .readdirSync(dir)
    .filter((f) => f.endsWith('.json') && !f.startsWith('feet-'))
    .map((f) => fs.readFileSync(path.join(dir, f), 'utf8'))
    .join('\n');
  return [...new Set([...text.matchAll(/"code":\s*"([A-Za-z0-9_-]{40,})"/g)].map((m) => m[1]!))];
}

describe('footprints', () => {
  it('are the rows of steps(): steps labelled, faults apart, replants never', () => {
    const rows = [
      [0.5, 1, 0.5, 0.5, Landing.step],
      [0.9, 0, 0.1, -0.4, Landing.stumble],
      [1.1, 0, 0.9, 0.4, Landing.step],
      [1.5, 1, 0.95, 0.05, Landing.scuff],
      [1.8, 1, 1.3, 0.4, Landing.stutter],
      [2.0, 1, 1.3, 0, Landing.replant],
    ];
    const prints = footprintsOf(new Float64Array(rows.flat()));
    expect(STEP_COLUMNS).toBe(5);
    expect(prints.map((p) => p.step)).toEqual([true, false, true, false, false]);
    expect(prints[0]).toMatchObject({ t: 0.5, side: 1, x: 0.5, length: 0.5, kind: Landing.step });
    expect(prints[2]!.length).toBe(0.4);
    expect(footprintCounts(prints)).toEqual({ steps: 2, faults: 3 });
  });

  it('on kernel walks: as many step footprints as the replay counts steps, and a mark for every fault', () => {
    const k = loadKernel();
    const settle = k.kernelFacts().settleSeconds;
    const codes = committedCodes().slice(0, 12);
    expect(codes.length).toBeGreaterThan(3);
    let stepped = 0;
    for (const code of codes) {
      const genome = k.decodeCode(code);
      const steps = k.steps(genome, 0.5, 20);
      expect(steps.length % STEP_COLUMNS).toBe(0);
      const m = metricsAt(k.replay(genome, 0.5, 20), 0, k.metricsLen(), (c) => k.excludedReasonName(c));
      const prints = footprintsOf(steps);
      expect(footprintCounts(prints), code).toEqual({ steps: m.steps, faults: m.stumbles + m.scuffs + m.stutters });
      // The replay's step length and cadence are what a viewer measures on the footprints of
      // the walk after the start (docs/interface.md): the mean step, and the steps from the
      // first to the last over the time between them.
      const steady = prints.filter((p) => p.step && p.t >= settle);
      if (steady.length >= 3) {
        stepped++;
        expect(steady.reduce((a, p) => a + p.length, 0) / steady.length, code).toBeCloseTo(m.stepLength, 9);
        expect(m.cadence, code).toBeCloseTo((60 * (steady.length - 1)) / (steady.at(-1)!.t - steady[0]!.t), 6);
      }
      for (let i = 1; i < prints.length; i++) expect(prints[i]!.t).toBeGreaterThanOrEqual(prints[i - 1]!.t);
      expect(prints.every((p) => k.landingName(p.kind) !== 'replant')).toBe(true);
    }
    expect(stepped).toBeGreaterThan(3);
  });

  it('on a kernel trajectory, frames have traceColumns() columns and time runs at the frame rate', () => {
    const k = loadKernel();
    const { columns: TRACE_COLUMNS, at: Trace } = k.kernelFacts().layout;
    expect(k.traceColumns()).toBe(TRACE_COLUMNS);
    const genome = k.initialPopulation(4, 1);
    const frames = k.trajectory(genome, 2, 60);
    const n = frames.length / TRACE_COLUMNS;
    expect(Number.isInteger(n)).toBe(true);
    expect(n).toBeGreaterThan(1);
    expect(n).toBeLessThanOrEqual(2 * 60 + 1);
    expect(frames[TRACE_COLUMNS + Trace.t]! - frames[Trace.t]!).toBeCloseTo(1 / 60, 6);
    // Heights are above the ground, and the stance column is 0 or 1.
    for (let i = 0; i < n; i++) {
      expect([0, 1]).toContain(frames[i * TRACE_COLUMNS + Trace.stance]);
      expect(frames[i * TRACE_COLUMNS + Trace.hipY]!).toBeGreaterThan(0);
    }
  });
});
