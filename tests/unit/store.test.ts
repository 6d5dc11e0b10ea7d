// Issue 6 in Node: storage that cannot open (private mode) is a clear StoreError, not a crash;
// stored checkpoints are checked before a resume trusts them; exports carry `sanwalk evolve
// --out`'s fields; a worker's deadline grows with its chunk; URL values are clamped.
import { describe, expect, it } from 'vitest';
import { GaitStore, StoreError, isCheckpoint } from '../../web/store/db';
import { exportJson, shareLink } from '../../web/store/saved-gaits';
import { deadlineMs } from '../../web/engine/pool';
import { SPECS, clampSetting, isSettingError, parseSetting } from '../../web/ui/settings';
import type { SavedGait } from '../../web/store/db';
import { loadKernel } from '../support/kernel-node';

const k = loadKernel();
/** A metrics array in the kernel's layout, filled by name (the rest 0). */
function byName(values: Record<string, number>): number[] {
  return k.metricNames().map((n) => values[n] ?? 0);
}

/** An IDBFactory whose open() fails the way private mode or a blocked profile does. */
function failingFactory(how: 'throw' | 'error'): IDBFactory {
  return {
    open() {
      if (how === 'throw') throw new Error('The operation is insecure.');
      const req = { result: undefined, error: Object.assign(new Error('denied'), { name: 'UnknownError' }) } as unknown as IDBOpenDBRequest;
      setTimeout(() => req.onerror?.(new Event('error')), 0);
      return req;
    },
  } as unknown as IDBFactory;
}

describe('storage unavailable', () => {
  it.each(['throw', 'error'] as const)('open() that fails by %s gives a StoreError "unavailable"', async (how) => {
    const error = await GaitStore.open(failingFactory(how)).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(StoreError);
    expect((error as StoreError).kind).toBe('unavailable');
    expect((error as StoreError).message.length).toBeGreaterThan(0);
  });

  it('no IndexedDB at all is "unavailable" too', async () => {
    const error = await GaitStore.open(undefined).catch((e: unknown) => e);
    expect((error as StoreError).kind).toBe('unavailable');
  });
});

describe('stored checkpoints', () => {
  const good = {
    settings: { stepLength: 0.5, population: 2, generations: 5, seed: 1, workers: 2 },
    start: { generation: 2, population: new Uint8Array(8) },
    history: [
      { generation: 0, best: 1, mean: 0.5, stepLength: 0.3, distance: 1, excluded: [2] },
      { generation: 1, best: 1, mean: 0.5, stepLength: 0.3, distance: 1, excluded: [1, 1] },
    ],
    bestCode: 'AQ',
    savedAt: 0,
  };

  it('accepts a well-formed one', () => {
    expect(isCheckpoint(good)).toBe(true);
  });

  it.each([
    ['null', null],
    ['a population that is not bytes', { ...good, start: { generation: 2, population: [0, 1] } }],
    ['a history shorter than its generation', { ...good, history: good.history.slice(0, 1) }],
    ['a finished run', { ...good, start: { generation: 5, population: new Uint8Array(8) } }],
    ['a missing best code', { ...good, bestCode: undefined }],
    ['a non-finite setting', { ...good, settings: { ...good.settings, seed: Number.NaN } }],
  ])('rejects %s', (_, value) => {
    expect(isCheckpoint(value)).toBe(false);
  });
});

describe('export and share', () => {
  const gait: SavedGait = {
    id: 1,
    name: 'x',
    code: 'AbC_-d',
    target: 0.5,
    seed: 3,
    pop: 60,
    gens: 5,
    generation: 4,
    metrics: byName({ fitness: 3.5, distance: 15.5, steps: 27, step_length: 0.49, time: 10, cadence: 110, knee_range: 0.9, clearance: 0.05, speed: 1.2, swing_knee_peak: 52, human_rms: 11.5 }),
    excludedReason: '',
    kind: 'run',
    savedAt: 0,
  };

  it("writes the fields `sanwalk evolve --out` writes, metrics by the kernel's names in its order", () => {
    const json = JSON.parse(exportJson(gait)) as { metrics: Record<string, unknown> } & Record<string, unknown>;
    expect(Object.keys(json)).toEqual(['code', 'target', 'seed', 'pop', 'gens', 'metrics']);
    expect(json).toMatchObject({ code: 'AbC_-d', target: 0.5, seed: 3, pop: 60, gens: 5 });
    // Every kernel metric, `excluded` replaced at its place by `walked` and `excluded_reason`.
    const keys = k.metricNames().flatMap((n) => (n === 'excluded' ? ['walked', 'excluded_reason'] : [n]));
    expect(Object.keys(json.metrics)).toEqual(keys);
    expect(json.metrics).toMatchObject({
      fitness: 3.5,
      distance: 15.5,
      steps: 27,
      step_length: 0.49,
      walked: true,
      excluded_reason: null,
      time: 10,
      knee_range: 0.9,
      swing_knee_peak: 52,
      human_rms: 11.5,
      stumbles: 0,
    });
    const excluded = JSON.parse(exportJson({ ...gait, metrics: byName({ excluded: 3, time: 1 }), excludedReason: 'unstable simulation' })) as { metrics: Record<string, unknown> };
    expect(excluded.metrics.walked).toBe(false);
    expect(excluded.metrics.excluded_reason).toBe('unstable simulation');
    // With the replay, as `evolve --out` writes it.
    const withReplay = JSON.parse(exportJson(gait, { metrics: byName({ steps: 40 }), reason: '' })) as { replay: Record<string, unknown> };
    expect(Object.keys(withReplay.replay)).toEqual(keys);
    expect(withReplay.replay.steps).toBe(40);
  });

  it('refuses metrics of another layout (a gait saved by an older version) instead of mislabelling them', () => {
    expect(() => exportJson({ ...gait, metrics: [3.5, 15.5, 27, 0.49, 0, 10, 110, 0.9, 0.05, 1.2] })).toThrow(/10 numbers/);
  });

  it('links to the page itself with the code in the fragment and the run in the query', () => {
    expect(shareLink(gait, 'https://example.org/sub/dir/index.html?pop=1#x')).toBe('https://example.org/sub/dir/index.html?step=0.5&pop=60&gens=5&seed=3#g=AbC_-d');
    expect(shareLink({ ...gait, pop: 0 }, 'https://example.org/sub/dir/')).toBe('https://example.org/sub/dir/?step=0.5#g=AbC_-d');
  });
});

describe('worker deadline', () => {
  it('is at least the floor and grows with the chunk and the measured time per genome', () => {
    expect(deadlineMs(1, 1)).toBeGreaterThanOrEqual(60_000);
    expect(deadlineMs(1000, 10)).toBeGreaterThan(deadlineMs(100, 10));
    expect(deadlineMs(1000, 10)).toBeGreaterThanOrEqual(1000 * 10 * 20);
    // Before anything was measured the guess is generous: 5000 genomes get over half an hour.
    expect(deadlineMs(5000, null)).toBeGreaterThan(30 * 60_000);
  });
});

describe('settings bounds of issue 6', () => {
  it.each([
    ['population', '9', false],
    ['population', '10', true],
    ['population', '10000', true],
    ['generations', '10001', false],
    ['workers', '64', true],
    ['workers', '65', false],
    ['seed', '4294967296', false],
    ['stepLength', '0.20', true],
    ['stepLength', '0.91', false],
  ] as const)('%s = %s is %s', (name, text, ok) => {
    expect(isSettingError(parseSetting(SPECS[name], text, name))).toBe(!ok);
  });

  it('clamps numbers from the URL and says so, leaves good values and non-numbers alone', () => {
    expect(clampSetting(SPECS.stepLength, '1.5')).toEqual({ value: 0.9, text: '0.90', clamped: true });
    expect(clampSetting(SPECS.population, '5')).toEqual({ value: 10, text: '10', clamped: true });
    expect(clampSetting(SPECS.workers, '999')).toEqual({ value: 64, text: '64', clamped: true });
    expect(clampSetting(SPECS.seed, '-3')).toEqual({ value: 0, text: '0', clamped: true });
    expect(clampSetting(SPECS.generations, '12.6')).toEqual({ value: 13, text: '13', clamped: true });
    expect(clampSetting(SPECS.population, '1e9')).toEqual({ value: 10000, text: '10000', clamped: true });
    expect(clampSetting(SPECS.population, '60')).toEqual({ value: 60, text: '60', clamped: false });
    expect(clampSetting(SPECS.population, 'abc')).toBeNull();
    expect(clampSetting(SPECS.population, '0x10')).toBeNull();
  });
});
