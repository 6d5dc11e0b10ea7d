// The page's metric table is the kernel's (built from metricNames() at init, nothing hard-coded),
// and what the page writes for a gait is what the native CLI writes for it.
import { describe, expect, it } from 'vitest';
import { METRIC_KERNEL_NAMES, METRIC_KEYS, Metric, metricsAt, parseGaitCycle, type GaitMetrics } from '../../web/lib/kernel-facts';
import { exportJson } from '../../web/store/saved-gaits';
import { measureRows } from '../../web/walker/page/measures';
import type { SavedGait } from '../../web/store/db';
import { loadKernel } from '../support/kernel-node';
import { cliEvolveJson } from '../support/cli';
import { cliCycleCsv, cliReplayJson } from '../support/cli-replay';

const k = loadKernel();

describe('metric table', () => {
  it('has every metric at the place metricNames() gives it, and knows every kernel metric', () => {
    const names = k.metricNames();
    expect(names.length).toBe(k.metricsLen());
    for (const key of METRIC_KEYS) expect(Metric[key], key).toBe(names.indexOf(METRIC_KERNEL_NAMES[key]));
    // The page has a name for each of the kernel's metrics (none is dropped on the way).
    expect([...Object.values(METRIC_KERNEL_NAMES)].sort()).toEqual([...names].sort());
    expect(new Set(METRIC_KEYS.map((key) => Metric[key])).size).toBe(names.length);
  });

  it("names a replay by the kernel's order: each named metric is the number at its name", () => {
    const genome = k.initialPopulation(7, 1);
    const raw = k.replay(genome, 0.5, 20);
    const m = metricsAt(raw, 0, k.metricsLen(), (c) => k.excludedReasonName(c));
    const names = k.metricNames();
    for (const key of METRIC_KEYS) expect(m[key], key).toBe(raw[names.indexOf(METRIC_KERNEL_NAMES[key])]);
    expect(m.excludedReason).toBe(m.excluded === 0 ? '' : k.excludedReasonName(m.excluded));
  });

  it('shows the gait measures in plain words with units', () => {
    const m = { excludedReason: '' } as GaitMetrics;
    for (const key of METRIC_KEYS) m[key] = 0;
    Object.assign(m, { speed: 1.234, swingKneePeak: 55.4, kneeAtStrike: 4.6, midSwingClearance: 0.0234, scuffShare: 0.12, stumbles: 1, scuffs: 2, stutters: 0, humanRms: 9.6 });
    const rows = Object.fromEntries(measureRows(m).map((r) => [r.id, r.value]));
    expect(rows).toMatchObject({ speed: '1.23 m/s', 'swing-knee-peak': '55°', 'knee-at-strike': '5°', 'mid-swing-clearance': '2.3 cm', 'scuff-share': '12%', faults: '1 · 2 · 0', 'human-rms': '10°' });
  });
});

describe('the page and the CLI write the same numbers', () => {
  // A small native run: its best genome, its 10 s metrics and its 20 s replay as JSON.
  const target = 0.5;
  const native = cliEvolveJson({ step: target, pop: 40, gens: 3, seed: 2, threads: 1 }) as { code: string; metrics: Record<string, unknown>; replay: Record<string, unknown> };
  const genome = k.decodeCode(native.code);
  const named = (raw: Float64Array): { metrics: Float64Array; reason: string } => ({ metrics: raw, reason: raw[Metric.excluded] === 0 ? '' : k.excludedReasonName(raw[Metric.excluded]!) });

  it('saved-gait export = `sanwalk evolve --out`: same keys, same values, metrics and replay', async () => {
    const trial = named(k.replay(genome, target, 10));
    const replay = named(k.replay(genome, target, 20));
    const gait: SavedGait = {
      id: 1,
      name: 'x',
      code: native.code,
      target,
      seed: 2,
      pop: 40,
      gens: 3,
      generation: 2,
      metrics: [...trial.metrics],
      excludedReason: trial.reason,
      kind: 'run',
      savedAt: 0,
    };
    const page = JSON.parse(await exportJson(gait, k.metricsJson, replay)) as { code: string; metrics: Record<string, unknown>; replay: Record<string, unknown> };
    expect(page.code).toBe(native.code);
    // Same keys and values (JSON has no key order to compare: the CLI's serde_json sorts them).
    expect(Object.keys(page.metrics).sort()).toEqual(Object.keys(native.metrics).sort());
    expect(page.metrics).toEqual(native.metrics);
    expect(page.replay).toEqual(native.replay);
  });

  it("the page's replay JSON = `sanwalk replay CODE`", () => {
    const replay = named(k.replay(genome, target, 20));
    const cli = cliReplayJson(native.code, target);
    delete cli.code;
    delete cli.seconds;
    expect(JSON.parse(k.metricsJson(replay.metrics))).toEqual(cli);
  });

  it('gaitCycleCsv = `sanwalk replay CODE --cycle`, byte for byte, and gaitCycle() parses to its columns', () => {
    const csv = k.gaitCycleCsv(genome, target, 20);
    expect(csv).toBe(cliCycleCsv(native.code, target));
    const cycle = parseGaitCycle(k.gaitCycle(genome, target, 20));
    expect(cycle.points).toBeGreaterThan(0);
    const lines = csv.trim().split('\n');
    expect(lines.length).toBe(cycle.points + 1);
    const header = lines[0]!.split(',');
    const col = (name: string, i: number): number => Number(lines[i + 1]!.split(',')[header.indexOf(name)]);
    for (let i = 0; i < cycle.points; i++) {
      expect(col('normal_hip', i)).toBeCloseTo(cycle.normalHip[i]!, 3);
      expect(col('normal_knee', i)).toBeCloseTo(cycle.normalKnee[i]!, 3);
    }
  });
});
