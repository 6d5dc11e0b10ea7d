// Checking of settings typed or given in the URL, and finding heel strikes in trajectories.
import { describe, expect, it } from 'vitest';
import { SPECS, defaultSettings, isSettingError, parseSetting, readQuery, toQuery } from '../../web/ui/settings';
import { heelStrikes, TRACE_COLUMNS } from '../../web/view/footprints';
import { Trace } from '../../web/engine/kernel';
import { loadKernel } from '../support/kernel-node';

describe('settings', () => {
  it('defaults to the paper-sized run at step 0.5 m', () => {
    expect(defaultSettings(2)).toEqual({ stepLength: 0.5, population: 1000, generations: 100, seed: 1, workers: 2 });
    expect(defaultSettings(0).workers).toBeGreaterThanOrEqual(1);
  });

  it('accepts values in range', () => {
    expect(parseSetting(SPECS.stepLength, '0.45', 'step')).toBe(0.45);
    expect(parseSetting(SPECS.population, ' 60 ', 'pop')).toBe(60);
    expect(parseSetting(SPECS.seed, '4294967295', 'seed')).toBe(4294967295);
  });

  it.each([
    ['stepLength', '0.1', 'errorRange'],
    ['stepLength', '0.95', 'errorRange'],
    ['stepLength', 'abc', 'errorMustBeNumber'],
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

  it('reads the URL query keys step, pop, gens, seed, workers and autostart', () => {
    const q = readQuery(new URLSearchParams('?pop=60&gens=5&seed=3&autostart=1&workers=2&step=0.4'));
    expect(q.text).toEqual({ population: '60', generations: '5', seed: '3', workers: '2', stepLength: '0.4' });
    expect(q.autostart).toBe(true);
    expect(readQuery(new URLSearchParams('')).autostart).toBe(false);
    expect(toQuery({ stepLength: 0.5, population: 60, generations: 5, seed: 3, workers: 2 })).toBe('step=0.5&pop=60&gens=5&seed=3&workers=2');
  });
});

describe('heel strikes', () => {
  it('finds each change of stance foot and the step length between the feet', () => {
    const frames = new Float64Array(4 * TRACE_COLUMNS);
    const set = (i: number, stance: number, footL: number, footR: number): void => {
      frames[i * TRACE_COLUMNS + Trace.t] = i / 10;
      frames[i * TRACE_COLUMNS + Trace.stance] = stance;
      frames[i * TRACE_COLUMNS + Trace.footLX] = footL;
      frames[i * TRACE_COLUMNS + Trace.footRX] = footR;
    };
    set(0, 0, 0, -0.1);
    set(1, 0, 0, 0.2);
    set(2, 1, 0, 0.5);
    set(3, 1, 0.3, 0.5);
    const strikes = heelStrikes(frames);
    expect(strikes.length).toBe(2);
    expect(strikes[0]).toEqual({ t: 0, side: 0, x: 0, stepLength: null });
    expect(strikes[1]!.side).toBe(1);
    expect(strikes[1]!.x).toBe(0.5);
    expect(strikes[1]!.stepLength).toBeCloseTo(0.5, 12);
  });

  it('on a kernel trajectory, frames have traceColumns() columns and time runs at the frame rate', () => {
    const k = loadKernel();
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
    for (const s of heelStrikes(frames)) expect(Number.isFinite(s.x)).toBe(true);
  });
});

describe('strings', () => {
  it('formats time left for people', async () => {
    const { formatDuration } = await import('../../web/ui/i18n');
    expect(formatDuration(42.4)).toBe('42 s');
    expect(formatDuration(65)).toBe('1 min 05 s');
    expect(formatDuration(3700)).toBe('1 h 01 min');
    expect(formatDuration(Number.NaN)).toBe('–');
  });

  it('fills placeholders in both languages and picks the language from the URL or the browser', async () => {
    const { detectLang, setLang, t } = await import('../../web/ui/i18n');
    expect(detectLang(new URLSearchParams('lang=ja'), 'en-US')).toBe('ja');
    expect(detectLang(new URLSearchParams(''), 'ja-JP')).toBe('ja');
    expect(detectLang(new URLSearchParams('lang=xx'), 'de')).toBe('en');
    setLang('en');
    expect(t('generationOf', { i: 3, n: 5 })).toBe('Generation 3 of 5');
    setLang('ja');
    expect(t('generationOf', { i: 3, n: 5 })).toBe('第 3 世代 / 5');
    setLang('en');
  });
});
