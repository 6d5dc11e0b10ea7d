// Checking of settings typed or given in the URL: bounds (the step length's from the kernel's
// targetRange()), parsing, clamping, and the URL query.
import { beforeAll, describe, expect, it } from 'vitest';
import { SPECS, boundsKnown, clampSetting, defaultSettings, isSettingError, parseSetting, autostartAsked, setStyleBounds, setTargetBounds, toQuery } from '../../web/evolve/shared/settings';
import { loadKernel } from '../support/kernel-node';

const k = loadKernel();

describe("the step length bound is the kernel's", () => {
  it('is unknown (not checked) until a kernel gives it, then is targetRange() exactly', () => {
    const [min, max] = k.targetRange();
    expect(min).toBeLessThan(max);
    setTargetBounds(k.targetRange());
    expect(boundsKnown(SPECS.target)).toBe(true);
    expect([SPECS.target.min, SPECS.target.max]).toEqual([min, max]);
  });

  it('refuses a range that is not one', () => {
    expect(() => setTargetBounds([0.9, 0.2])).toThrow(/not a range/);
    expect(() => setTargetBounds([Number.NaN, 1])).toThrow(/not a range/);
    expect(() => setTargetBounds([0.1])).toThrow(/not a range/);
  });
});

describe('settings', () => {
  beforeAll(() => setTargetBounds(k.targetRange()));

  it('defaults to the paper-sized run at step 0.5 m', () => {
    expect(defaultSettings(2)).toEqual({ target: 0.5, cadence: null, kneeLift: null, population: 1000, generations: 100, seed: 1, workers: 2 });
    expect(defaultSettings(0).workers).toBeGreaterThanOrEqual(1);
  });

  it('accepts values in range', () => {
    expect(parseSetting(SPECS.target, '0.45', 'step')).toBe(0.45);
    expect(parseSetting(SPECS.population, ' 60 ', 'pop')).toBe(60);
    expect(parseSetting(SPECS.seed, '4294967295', 'seed')).toBe(4294967295);
  });

  it("rejects a step length just outside the kernel's range, accepts its ends", () => {
    const [min, max] = k.targetRange();
    for (const [text, ok] of [
      [String(min), true],
      [String(max), true],
      [(min - 0.01).toFixed(4), false],
      [(max + 0.01).toFixed(4), false],
    ] as const) {
      const r = parseSetting(SPECS.target, text, 'step');
      expect(isSettingError(r), text).toBe(!ok);
      if (isSettingError(r)) expect(r.key).toBe('errorRange');
    }
  });

  it.each([
    ['target', 'abc', 'errorMustBeNumber'],
    ['population', '', 'errorMustBeNumber'],
    ['population', '12.5', 'errorInteger'],
    ['population', '0x10', 'errorMustBeNumber'],
    ['generations', '0', 'errorRange'],
    ['workers', '99', 'errorRange'],
    ['seed', '-1', 'errorRange'],
  ] as const)('rejects %s = %j with %s', (name, text, key) => {
    const r = parseSetting(SPECS[name], text, name);
    expect(isSettingError(r)).toBe(true);
    if (isSettingError(r)) expect(r.key).toBe(key);
  });

  it('reads and writes the URL query keys step, cadence, knee, pop, gens, seed, workers and autostart', () => {
    expect(Object.fromEntries(Object.values(SPECS).map((s) => [s.name, s.query]))).toEqual({
      target: 'step',
      cadence: 'cadence',
      kneeLift: 'knee',
      population: 'pop',
      generations: 'gens',
      seed: 'seed',
      workers: 'workers',
    });
    expect(autostartAsked(new URLSearchParams('?pop=60&gens=5&seed=3&autostart=1&workers=2&step=0.4'))).toBe(true);
    expect(autostartAsked(new URLSearchParams('?autostart=true'))).toBe(true);
    expect(autostartAsked(new URLSearchParams(''))).toBe(false);
    expect(toQuery({ target: 0.5, cadence: null, kneeLift: null, population: 60, generations: 5, seed: 3, workers: 2 })).toBe('step=0.5&pop=60&gens=5&seed=3&workers=2');
    expect(toQuery({ target: 0.5, cadence: 110, kneeLift: 60, population: 60, generations: 5, seed: 3, workers: 2 })).toBe('step=0.5&cadence=110&knee=60&pop=60&gens=5&seed=3&workers=2');
  });

  it('takes the style targets as optional, within the kernel ranges (styleRanges())', () => {
    const [c0, c1, k0, k1] = k.styleRanges();
    setStyleBounds([c0, c1, k0, k1]);
    expect([SPECS.cadence.min, SPECS.cadence.max, SPECS.kneeLift.min, SPECS.kneeLift.max]).toEqual([c0, c1, k0, k1]);
    // Empty is "not asked": the walk's natural cadence.
    expect(parseSetting(SPECS.cadence, '  ', 'cadence')).toBeNull();
    expect(parseSetting(SPECS.cadence, String(c0), 'cadence')).toBe(c0);
    expect(parseSetting(SPECS.kneeLift, String(k1), 'knee')).toBe(k1);
    for (const [spec, text] of [
      [SPECS.cadence, String(c1 + 1)],
      [SPECS.cadence, String(c0 - 1)],
      [SPECS.kneeLift, String(k1 + 0.5)],
    ] as const) {
      const r = parseSetting(spec, text, 'x');
      expect(isSettingError(r) && r.key).toBe('errorRange');
    }
    expect(isSettingError(parseSetting(SPECS.cadence, 'fast', 'x'))).toBe(true);
    // The step length is not optional.
    expect(isSettingError(parseSetting(SPECS.target, '', 'step'))).toBe(true);
    expect(() => setStyleBounds([1, 2])).toThrow(/two ranges/);
  });
});

describe('settings bounds', () => {
  beforeAll(() => setTargetBounds(k.targetRange()));

  it.each([
    ['population', '9', false],
    ['population', '10', true],
    ['population', '10000', true],
    ['generations', '10001', false],
    ['workers', '64', true],
    ['workers', '65', false],
    ['seed', '4294967296', false],
  ] as const)('%s = %s is %s', (name, text, ok) => {
    expect(isSettingError(parseSetting(SPECS[name], text, name))).toBe(!ok);
  });

  it('clamps numbers from the URL and says so, leaves good values and non-numbers alone', () => {
    const [, max] = k.targetRange();
    expect(clampSetting(SPECS.target, String(max + 0.6))).toEqual({ value: max, text: max.toFixed(2), clamped: true });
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
