// The run's chart, in Node (the history it draws: history.test.ts): the chart's axes cover the data with round numbers; a
// series is drawn through its points (and, for a run longer than the panel is wide, through
// each pixel column's range, at a cost of the width, not the run); the cursor reads the values
// of the generation under it. The drawing is checked on a context that records its calls.
import { describe, expect, it } from 'vitest';
import { ChartColumns, generationAt, generationTicks, niceTicks, panelHeight, plotArea, stripArea, type ChartLabels, type Context2D } from '../../web/chart/shared/draw';
import { drawPanel, drawPicture, pictureSize } from '../../web/chart/shared/panel-draw';
import { ChartRenderer, type PictureCanvas } from '../../web/chart/shared/renderer';

const LABELS: ChartLabels = {
  generation: 'Generation',
  fitnessTitle: 'Fitness',
  stepTitle: 'Best step length (m)',
  best: 'Best',
  mean: 'Mean',
  diversity: 'Different walks found',
  bestStepLength: 'Best step length',
  target: 'Target',
};

interface Call {
  name: string;
  args: unknown[];
  strokeStyle: unknown;
  fillStyle: unknown;
}

/** A 2D context that records each call with the stroke and fill styles at the time. */
function recorder(): { ctx: Context2D; calls: Call[] } {
  const calls: Call[] = [];
  const state: Record<string | symbol, unknown> = { strokeStyle: '#000', fillStyle: '#000' };
  const ctx = new Proxy(state, {
    get(target, key) {
      if (key === 'measureText') return (text: string) => ({ width: text.length * 6 });
      if (key in target) return target[key];
      return (...args: unknown[]) => calls.push({ name: String(key), args, strokeStyle: target.strokeStyle, fillStyle: target.fillStyle });
    },
    set(target, key, value) {
      target[key] = value;
      return true;
    },
  }) as unknown as Context2D;
  return { ctx, calls };
}

/** The points a series' path goes through: the moveTo/lineTo calls stroked in `color`. */
function path(calls: Call[], color: string): [number, number][] {
  const points: [number, number][] = [];
  let current: [number, number][] = [];
  for (const c of calls) {
    if (c.name === 'beginPath') current = [];
    else if (c.name === 'moveTo' || c.name === 'lineTo') current.push([c.args[0] as number, c.args[1] as number]);
    else if (c.name === 'stroke' && c.strokeStyle === color) points.push(...current);
  }
  return points;
}

describe('chart axes', () => {
  it.each([
    [0, 1, 5],
    [-0.78, 1, 5],
    [0, 4.56, 4],
    [1234, 98765, 6],
    [0.0012, 0.0049, 3],
  ])('ticks over [%s, %s] are round and cover it', (lo, hi, count) => {
    const { ticks, decimals } = niceTicks(lo, hi, count);
    expect(ticks.length).toBeGreaterThanOrEqual(2);
    expect(ticks.length).toBeLessThanOrEqual(2 * count + 2);
    const step = ticks[1]! - ticks[0]!;
    const mantissa = step / 10 ** Math.floor(Math.log10(step));
    expect([1, 2, 5, 10].some((m) => Math.abs(m - mantissa) < 1e-6)).toBe(true);
    for (const v of ticks) {
      expect(v).toBeGreaterThanOrEqual(lo - 1e-9);
      expect(v).toBeLessThanOrEqual(hi + 1e-9);
      expect(Number(v.toFixed(decimals))).toBeCloseTo(v, 9);
    }
    expect(ticks[0]! - lo).toBeLessThan(step + 1e-9);
    expect(hi - ticks[ticks.length - 1]!).toBeLessThan(step + 1e-9);
  });

  it('generation ticks are whole numbers from 1', () => {
    expect(generationTicks(1, 30, 10)).toEqual([1, 5, 10, 15, 20, 25, 30]);
    const long = generationTicks(1, 10_000, 8);
    expect(long[0]).toBe(1);
    for (const g of long) expect(Number.isInteger(g)).toBe(true);
    expect(long.length).toBeLessThanOrEqual(10);
  });
});

describe('chart drawing', () => {
  const W = 600;
  const H = 170;

  function columns(n: number, best: (i: number) => number): ChartColumns {
    const c = new ChartColumns();
    c.reset(0.5, n);
    for (let i = 0; i < n; i++) c.push({ generation: i + 1, best: best(i), mean: best(i) / 2, stepLength: 0.4, archived: 2 });
    return c;
  }

  it('draws the best fitness through each generation, higher fitness higher up', () => {
    const data = columns(30, (i) => i * 0.1);
    const { ctx, calls } = recorder();
    drawPanel(ctx, 'fitness', W, H, data, LABELS, 0);
    const best = path(calls, '#1f6feb');
    expect(best.length).toBe(30);
    const a = plotArea(W, H);
    expect(best[0]![0]).toBeCloseTo(a.left, 6);
    expect(best[29]![0]).toBeCloseTo(a.right, 6);
    for (let i = 1; i < 30; i++) {
      expect(best[i]![0]).toBeGreaterThan(best[i - 1]![0]);
      expect(best[i]![1]).toBeLessThan(best[i - 1]![1]); // canvas y grows downwards
    }
    for (const [, y] of best) {
      expect(y).toBeGreaterThanOrEqual(a.top - 1e-9);
      expect(y).toBeLessThanOrEqual(a.bottom + 1e-9);
    }
    // The axis's numbers: a label for the generation axis and round fitness values.
    const text = calls.filter((c) => c.name === 'fillText').map((c) => String(c.args[0]));
    expect(text).toContain('Generation');
    expect(text).toContain('30');
  });

  it('a run longer than the panel is wide costs the width, and keeps its highest point', () => {
    const n = 10_000;
    const data = columns(n, (i) => (i === 6_543 ? 50 : Math.sin(i / 300)));
    const { ctx, calls } = recorder();
    drawPanel(ctx, 'fitness', W, H, data, LABELS, 0);
    const best = path(calls, '#1f6feb');
    const a = plotArea(W, H);
    expect(best.length).toBeLessThanOrEqual(2 * (a.right - a.left + 2));
    // The spike of one generation in ten thousand is still drawn, high above all the rest
    // (values 50 against at most 1, on an axis from 0 to a round number above 50).
    const middle = (a.top + a.bottom) / 2;
    const high = best.filter(([, y]) => y < middle);
    expect(high.length).toBeGreaterThanOrEqual(1);
    expect(high.length).toBeLessThanOrEqual(2);
    expect(high[0]![1]).toBeLessThan(a.top + (a.bottom - a.top) * 0.25);
  });

  it('the archive count is drawn on its own strip under the fitness plot, with its own axis', () => {
    const c = new ChartColumns();
    c.reset(0.5, 30);
    for (let i = 0; i < 30; i++) c.push({ generation: i + 1, best: 100 + i, mean: 50, stepLength: 0.4, archived: Math.floor(i / 3) });
    const { ctx, calls } = recorder();
    drawPanel(ctx, 'fitness', W, H, c, LABELS, 0);
    const a = plotArea(W, H);
    const s = stripArea(W, H);
    expect(panelHeight('fitness', H)).toBeGreaterThan(H);
    expect(panelHeight('step', H)).toBe(H);
    expect(s.top).toBeGreaterThan(H);
    expect(s.bottom).toBeLessThanOrEqual(panelHeight('fitness', H));
    expect([s.left, s.right]).toEqual([a.left, a.right]);
    // The count's line: every point in the strip, 0 walks at its bottom, the most (9) highest.
    const walks = path(calls, '#8e44ad');
    expect(walks.length).toBe(30);
    for (const [, y] of walks) {
      expect(y).toBeGreaterThanOrEqual(s.top - 1e-9);
      expect(y).toBeLessThanOrEqual(s.bottom + 1e-9);
    }
    expect(walks[0]![1]).toBeCloseTo(s.bottom, 6);
    expect(walks[29]![1]).toBeLessThan(walks[0]![1]);
    // Its own axis: whole numbers left of the strip, from 0 to at least 9, beside the strip;
    // its title above it; and no number right of the plots (no second y-axis).
    const text = calls.filter((call) => call.name === 'fillText').map((call) => ({ t: String(call.args[0]), x: call.args[1] as number, y: call.args[2] as number }));
    const stripNumbers = text.filter((tx) => tx.x === s.left - 6 && tx.y >= s.top - 1e-9 && tx.y <= s.bottom + 1e-9).map((tx) => Number(tx.t));
    expect(stripNumbers).toContain(0);
    expect(Math.max(...stripNumbers)).toBeGreaterThanOrEqual(9);
    for (const v of stripNumbers) expect(Number.isInteger(v)).toBe(true);
    expect(text.find((tx) => tx.t === 'Different walks found')?.y).toBeLessThan(s.top);
    expect(text.filter((tx) => tx.x > a.right + 1)).toEqual([]);
    // The axis lines of both: one along the strip's left edge down to its bottom.
    expect(calls.some((call) => call.name === 'lineTo' && call.args[0] === s.left + 0.5 && call.args[1] === s.bottom + 0.5)).toBe(true);
  });

  it('the exported picture holds both panels and the strip', () => {
    const c = new ChartColumns();
    c.reset(0.5, 5);
    for (let i = 0; i < 5; i++) c.push({ generation: i + 1, best: i, mean: 0, stepLength: 0.4, archived: i });
    const { ctx, calls } = recorder();
    drawPicture(ctx, W, H, c, LABELS);
    const size = pictureSize(W, H);
    expect(size.height).toBeGreaterThanOrEqual(panelHeight('fitness', H) + panelHeight('step', H));
    const walks = path(calls, '#8e44ad');
    expect(walks.length).toBe(5);
    // The step panel's line (and its legend swatch), under the fitness panel and its strip.
    const step = path(calls, '#0f9d76');
    expect(step.length).toBeGreaterThanOrEqual(5);
    // Each panel drawn at its own offset: the step panel below the fitness panel and its strip.
    const offsets = calls.filter((call) => call.name === 'translate').map((call) => call.args[1] as number);
    expect(offsets.length).toBe(2);
    expect(offsets[1]! - offsets[0]!).toBeGreaterThanOrEqual(panelHeight('fitness', H));
    expect(offsets[1]! + H).toBeLessThanOrEqual(size.height);
  });

  it('the target step length is one dashed line across the step-length panel', () => {
    const data = columns(10, () => 1);
    const { ctx, calls } = recorder();
    drawPanel(ctx, 'step', W, H, data, LABELS, 0);
    const target = path(calls, '#d4a20b');
    expect(target.length).toBe(2);
    expect(target[0]![1]).toBeCloseTo(target[1]![1], 9);
    expect(calls.some((c) => c.name === 'setLineDash' && (c.args[0] as number[]).length > 0)).toBe(true);
  });

  it('the cursor reads the generation under it, and rings it on both panels', () => {
    const canvas = (): { canvas: PictureCanvas; ctx: Context2D; calls: Call[] } => {
      const { ctx, calls } = recorder();
      return { canvas: { width: 0, height: 0, getContext: () => ctx }, ctx, calls };
    };
    const fitness = canvas();
    const step = canvas();
    const chart = new ChartRenderer({ fitness, step }, { width: W, height: H, pixelRatio: 2 }, LABELS);
    expect(fitness.canvas.width).toBe(2 * W);
    chart.reset(0.5, 20);
    const points = Array.from({ length: 20 }, (_, i) => ({ generation: i + 1, best: 3 + i, mean: 1 + i, stepLength: 0.45, archived: i }));
    chart.push(points);
    const a = plotArea(W, H);
    const x = a.left + ((12 - 1) / 19) * (a.right - a.left); // generation 12
    expect(generationAt(W, H, 20, x)).toBe(12);
    fitness.calls.length = 0;
    step.calls.length = 0;
    const r = chart.cursor('fitness', { x: x + 3 });
    expect(r?.generation).toBe(12);
    expect(r?.values.map((v) => [v.label, v.value])).toEqual([
      ['best', 14],
      ['mean', 12],
      ['diversity', 11],
    ]);
    for (const panel of [fitness, step]) expect(panel.calls.filter((c) => c.name === 'arc' && (c.args[2] as number) === 4).length).toBeGreaterThan(0);
    expect(chart.cursor('step', null)).toBeNull();
    // The keys: from no cursor, right starts at the first generation and left at the last;
    // moves stop at the ends.
    const at = (move: Parameters<typeof chart.cursor>[1]): number | undefined => chart.cursor('fitness', move)?.generation;
    expect(at({ by: 1 })).toBe(1);
    expect(at({ by: -1 })).toBe(1);
    expect(at({ by: 10 })).toBe(11);
    expect(at({ by: 10 })).toBe(20);
    expect(at({ to: 'first' })).toBe(1);
    expect(at({ to: 'last' })).toBe(20);
    expect(at(null)).toBeUndefined();
    expect(at({ by: -1 })).toBe(20);
    expect(chart.cursor('step', { x })?.values.map((v) => [v.label, v.value])).toEqual([
      ['bestStepLength', 0.45],
      ['target', 0.5],
    ]);
  });
});
