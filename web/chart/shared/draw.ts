// Drawing the run's two charts on 2D canvases: best and mean fitness per generation (with the
// run's diversity, the distinct walks in its gait archive, on its own small strip below, with
// its own axis), and the best
// individual's step length against the target step length. Free of the DOM, so the chart worker
// (chart-worker.ts) and the page's fallback (no OffscreenCanvas) draw with the same code.
//
// Written for this one job rather than with a charting library: it runs once per generation
// for the whole run, and a general library's code, compiled by the JIT as the run goes on, was
// most of the page's heap growth over a long run (scripts/heap-check.mjs).

export type Context2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;
export type PanelName = 'fitness' | 'step';

/** One generation as the chart takes it (generations shown from 1, as people count them). */
export interface ChartPoint {
  generation: number;
  best: number;
  mean: number;
  stepLength: number;
  /** Distinct walks in the run's gait archive (the diversity curve); missing counts as 0. */
  archived?: number;
}

/** The words on the chart, in the page's language. */
export interface ChartLabels {
  generation: string;
  fitnessTitle: string;
  stepTitle: string;
  best: string;
  mean: string;
  diversity: string;
  bestStepLength: string;
  target: string;
}

export const COLORS = {
  best: '#1f6feb',
  mean: '#8b98aa',
  step: '#0f9d76',
  target: '#d4a20b',
  diversity: '#8e44ad',
  axis: '#5b6b80',
  grid: '#e3e9f0',
  text: '#1d2633',
  cursor: '#9aa7b8',
} as const;

export const FONT = '11px system-ui, -apple-system, "Segoe UI", sans-serif';

/** A series of a panel and how it is drawn. */
export interface SeriesLook {
  key: 'best' | 'mean' | 'archived' | 'stepLength' | 'target';
  label: keyof ChartLabels;
  color: string;
  width: number;
  dash?: number[];
  /** Dots at each generation while there is room for them. */
  dots?: boolean;
  /** In the panel's own small strip below the plot, on its own axis (the diversity count). */
  strip?: boolean;
}

export const PANELS: Record<PanelName, { title: keyof ChartLabels; series: SeriesLook[] }> = {
  fitness: {
    title: 'fitnessTitle',
    series: [
      { key: 'best', label: 'best', color: COLORS.best, width: 2, dots: true },
      { key: 'mean', label: 'mean', color: COLORS.mean, width: 1.5, dash: [5, 4] },
      { key: 'archived', label: 'diversity', color: COLORS.diversity, width: 1.5, strip: true },
    ],
  },
  step: {
    title: 'stepTitle',
    series: [
      { key: 'stepLength', label: 'bestStepLength', color: COLORS.step, width: 2, dots: true },
      { key: 'target', label: 'target', color: COLORS.target, width: 1.5, dash: [6, 4] },
    ],
  },
};

/** A run's points in columns that grow by doubling: one typed array per series. */
export class ChartColumns {
  length = 0;
  private cap = 0;
  best = new Float64Array(0);
  mean = new Float64Array(0);
  stepLength = new Float64Array(0);
  archived = new Float64Array(0);
  target = 0.5;

  /** Forgets all points, keeping room for `capacity` (a run's generations). */
  reset(target: number, capacity = 0): void {
    this.length = 0;
    this.target = target;
    if (capacity > this.cap) this.grow(capacity);
  }

  push(p: ChartPoint): void {
    if (this.length >= this.cap) this.grow(Math.max(64, this.cap * 2));
    const i = this.length++;
    this.best[i] = p.best;
    this.mean[i] = p.mean;
    this.stepLength[i] = p.stepLength;
    this.archived[i] = p.archived ?? 0;
  }

  /** Value `i` of a series (the target is the same at every generation). */
  value(key: SeriesLook['key'], i: number): number {
    return key === 'target' ? this.target : this[key][i]!;
  }

  private grow(cap: number): void {
    const grown = (a: Float64Array<ArrayBuffer>): Float64Array<ArrayBuffer> => {
      const b = new Float64Array(cap);
      b.set(a.subarray(0, this.length));
      return b;
    };
    this.best = grown(this.best);
    this.mean = grown(this.mean);
    this.stepLength = grown(this.stepLength);
    this.archived = grown(this.archived);
    this.cap = cap;
  }
}

/** About `count` round tick values (1, 2 or 5 times a power of ten) covering [lo, hi]. */
export function niceTicks(lo: number, hi: number, count: number): { ticks: number[]; decimals: number } {
  if (!(hi > lo) || !Number.isFinite(lo) || !Number.isFinite(hi)) return { ticks: [lo], decimals: 0 };
  const step = niceStep(hi - lo, count);
  const ticks: number[] = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return { ticks, decimals: Math.max(0, -Math.floor(Math.log10(step) + 1e-9)) };
}

/** Whole-number generation ticks (1, 2, 5, 10, ... apart) over [lo, hi]. */
export function generationTicks(lo: number, hi: number, count: number): number[] {
  const step = hi > lo ? Math.max(1, Math.round(niceStep(hi - lo, count))) : 1;
  const ticks: number[] = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi; v += step) ticks.push(v);
  if (ticks.length === 0 || ticks[0]! > lo) ticks.unshift(lo);
  return ticks;
}

/** The round step (1, 2 or 5 times a power of ten) that cuts `span` (> 0) into about `count`. */
function niceStep(span: number, count: number): number {
  const raw = span / Math.max(1, count);
  const power = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw) ?? 10 * power;
}

/** The range a panel's left axis shows for its data. */
export function valueRange(panel: PanelName, lo: number, hi: number): [number, number] {
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [0, 1];
  if (panel === 'step') return [Math.min(0, lo), Math.max(1, hi)];
  const bottom = Math.min(0, lo);
  const top = hi > bottom ? hi + (hi - bottom) * 0.05 : bottom + 1;
  return [bottom, top];
}

export interface Area {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** The left and bottom axis lines of a plot area. */
export function drawAxes(ctx: Context2D, a: Area): void {
  ctx.strokeStyle = COLORS.axis;
  ctx.beginPath();
  ctx.moveTo(a.left + 0.5, a.top);
  ctx.lineTo(a.left + 0.5, a.bottom + 0.5);
  ctx.lineTo(a.right, a.bottom + 0.5);
  ctx.stroke();
}

/** Where a panel's plot sits in its canvas (CSS pixels): the same on both panels, so a
 *  generation sits at the same x in each. */
export function plotArea(width: number, height: number): Area {
  return { left: 52, top: 10, right: width - 20, bottom: height - 36 };
}

/** Height (CSS px) of the strip under the fitness plot that counts the archive's walks. */
export const STRIP_HEIGHT = 62;

/** Whether a panel has the archive's strip under its plot. */
export function hasStrip(panel: PanelName): boolean {
  return PANELS[panel].series.some((s) => s.strip);
}

/** A panel's canvas height (CSS px) for a plot of `height`: the plot, and the strip if it has one. */
export function panelHeight(panel: PanelName, height: number): number {
  return height + (hasStrip(panel) ? STRIP_HEIGHT : 0);
}

/** Where the archive's strip sits under a plot of `width` x `height`: the plot's x range (a
 *  generation at the same x), its title above it, its own axis on the left. */
export function stripArea(width: number, height: number): Area {
  const a = plotArea(width, height);
  return { left: a.left, top: height + 18, right: a.right, bottom: height + STRIP_HEIGHT - 6 };
}

/** A panel's layout, for tests: the plot and the strip (if any), in CSS pixels of its canvas. */
export function panelLayout(panel: PanelName, width: number, height: number): { height: number; plot: Area; strip: Area | null } {
  return { height: panelHeight(panel, height), plot: plotArea(width, height), strip: hasStrip(panel) ? stripArea(width, height) : null };
}

/** What the cursor reads at one generation: the values of each series there. */
export interface Readout {
  generation: number;
  values: { label: keyof ChartLabels; value: number; color: string }[];
}

/** The generation (from 1) under CSS x `x` on a panel of `width`, or -1 if there are no points. */
export function generationAt(width: number, height: number, count: number, x: number): number {
  if (count === 0) return -1;
  const a = plotArea(width, height);
  const hi = Math.max(2, count);
  const g = Math.round(1 + ((x - a.left) / Math.max(1, a.right - a.left)) * (hi - 1));
  return Math.min(count, Math.max(1, g));
}

/** The readout at generation `g` (from 1). */
export function readoutAt(panel: PanelName, data: ChartColumns, g: number): Readout | null {
  if (g < 1 || g > data.length) return null;
  return { generation: g, values: PANELS[panel].series.map((s) => ({ label: s.label, value: data.value(s.key, g - 1), color: s.color })) };
}

// ---------------------------------------------------------------------------------------------
// The gait-cycle chart: one walk's hip or knee angle over one stride (0-100% from heel strike),
// left and right, over the normal adult band (reference ± half-width), from the kernel's
// `gaitCycle()` (degrees). Same axes, fonts and tick rules as the run's charts.

export type CycleJoint = 'hip' | 'knee';

/** One joint of a gait cycle: `points` samples at 0, 100/points, … % of the stride. */
export interface CycleData {
  points: number;
  bandHalfWidth: number;
  left: ArrayLike<number>;
  right: ArrayLike<number>;
  normal: ArrayLike<number>;
}

/** The words on the gait-cycle chart, in the page's language. */
export interface CycleLabels {
  hip: string;
  knee: string;
  left: string;
  right: string;
  normal: string;
  axisX: string;
  axisY: string;
  title: string;
  caption: string;
}

export const CYCLE_COLORS = {
  left: '#1f6feb',
  right: '#e8590c',
  normal: '#6b7a90',
  band: '#d9e1ea',
} as const;

/** The plot area of a gait-cycle panel (CSS px). */
export function cyclePlotArea(width: number, height: number): { left: number; top: number; right: number; bottom: number } {
  return { left: 44, top: 8, right: width - 10, bottom: height - 34 };
}

/** The angle range a panel shows: the walk's curves and the band, rounded out to ticks. */
export function cycleRange(d: CycleData): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < d.points; i++) {
    for (const v of [d.left[i]!, d.right[i]!]) {
      if (!Number.isFinite(v)) continue;
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
    const n = d.normal[i]!;
    if (Number.isFinite(n)) {
      lo = Math.min(lo, n - d.bandHalfWidth);
      hi = Math.max(hi, n + d.bandHalfWidth);
    }
  }
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [-10, 60];
  if (hi - lo < 10) {
    const mid = (hi + lo) / 2;
    lo = mid - 5;
    hi = mid + 5;
  }
  return [lo, hi];
}

/** Draws one joint's panel (ctx scaled to CSS pixels and cleared): the band, the reference,
 *  the left and right curves (a leg with no stride, NaN, is left out), axes in degrees and % of
 *  the stride. */
export function drawCyclePanel(ctx: Context2D, width: number, height: number, d: CycleData, labels: CycleLabels): void {
  const a = cyclePlotArea(width, height);
  const [r0, r1] = cycleRange(d);
  const yt = niceTicks(r0, r1, Math.max(2, Math.round((a.bottom - a.top) / 28)));
  const step = yt.ticks.length > 1 ? yt.ticks[1]! - yt.ticks[0]! : 10;
  const y0 = yt.ticks[0]! > r0 ? yt.ticks[0]! - step : yt.ticks[0]!;
  const y1 = yt.ticks[yt.ticks.length - 1]! < r1 ? yt.ticks[yt.ticks.length - 1]! + step : yt.ticks[yt.ticks.length - 1]!;
  if (y0 < yt.ticks[0]!) yt.ticks.unshift(y0);
  if (y1 > yt.ticks[yt.ticks.length - 1]!) yt.ticks.push(y1);
  // Sample i sits at i * 100 / points % of the stride.
  const x = (i: number): number => a.left + (i / Math.max(1, d.points)) * (a.right - a.left);
  const y = (v: number): number => a.bottom - ((v - y0) / Math.max(1e-9, y1 - y0)) * (a.bottom - a.top);

  ctx.font = FONT;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  // Grid and numbers.
  ctx.strokeStyle = COLORS.grid;
  ctx.beginPath();
  for (const v of yt.ticks) {
    const py = Math.round(y(v)) + 0.5;
    ctx.moveTo(a.left, py);
    ctx.lineTo(a.right, py);
  }
  for (let p = 0; p <= 100; p += 20) {
    const px = Math.round(a.left + (p / 100) * (a.right - a.left)) + 0.5;
    ctx.moveTo(px, a.top);
    ctx.lineTo(px, a.bottom + 4);
  }
  ctx.stroke();
  ctx.fillStyle = COLORS.axis;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const v of yt.ticks) ctx.fillText(`${v.toFixed(yt.decimals)}°`, a.left - 5, y(v));
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (let p = 0; p <= 100; p += 20) ctx.fillText(String(p), a.left + (p / 100) * (a.right - a.left), a.bottom + 6);
  ctx.fillText(labels.axisX, (a.left + a.right) / 2, a.bottom + 20);
  drawAxes(ctx, a);

  ctx.save();
  ctx.beginPath();
  ctx.rect(a.left, a.top - 2, a.right - a.left, a.bottom - a.top + 4);
  ctx.clip();
  // The normal band, then its centre line.
  ctx.fillStyle = CYCLE_COLORS.band;
  ctx.beginPath();
  let open = false;
  for (let i = 0; i < d.points; i++) {
    const n = d.normal[i]!;
    if (!Number.isFinite(n)) continue;
    if (!open) ctx.moveTo(x(i), y(n + d.bandHalfWidth));
    else ctx.lineTo(x(i), y(n + d.bandHalfWidth));
    open = true;
  }
  for (let i = d.points - 1; i >= 0; i--) {
    const n = d.normal[i]!;
    if (Number.isFinite(n)) ctx.lineTo(x(i), y(n - d.bandHalfWidth));
  }
  ctx.closePath();
  if (open) ctx.fill();
  const curve = (values: ArrayLike<number>, color: string, width: number, dash: number[]): void => {
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.setLineDash(dash);
    ctx.beginPath();
    let down = false;
    for (let i = 0; i < d.points; i++) {
      const v = values[i]!;
      if (!Number.isFinite(v)) {
        down = false;
        continue;
      }
      if (down) ctx.lineTo(x(i), y(v));
      else ctx.moveTo(x(i), y(v));
      down = true;
    }
    ctx.stroke();
  };
  curve(d.normal, CYCLE_COLORS.normal, 1.5, [5, 4]);
  // The model's legs are mirror images, so the curves often coincide: the left is drawn wide
  // and solid, the right narrower and dashed on top, so both show where they overlap.
  curve(d.left, CYCLE_COLORS.left, 4, []);
  curve(d.right, CYCLE_COLORS.right, 2, [7, 4]);
  ctx.restore();
  ctx.setLineDash([]);
}

const CYCLE_HEAD = 24;
const CYCLE_FOOT = 22;

/** Size (CSS px) of the exported gait-cycle picture of two panels of `width` x `height`. */
export function cyclePictureSize(width: number, height: number): { width: number; height: number } {
  return { width: 2 * width, height: CYCLE_HEAD * 2 + height + CYCLE_FOOT * 2 };
}

/** The PNG export: title, the hip and knee panels side by side with their names, the legend and
 *  the caption, on white. */
export function drawCyclePicture(ctx: Context2D, width: number, height: number, hip: CycleData, knee: CycleData, labels: CycleLabels): void {
  const size = cyclePictureSize(width, height);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, size.width, size.height);
  ctx.fillStyle = COLORS.text;
  ctx.font = '600 14px system-ui, -apple-system, "Segoe UI", sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  ctx.fillText(labels.title, 12, CYCLE_HEAD / 2);
  (
    [
      ['hip', hip],
      ['knee', knee],
    ] as const
  ).forEach(([joint, data], i) => {
    ctx.fillStyle = COLORS.text;
    ctx.font = '600 12px system-ui, -apple-system, "Segoe UI", sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.fillText(`${labels[joint]} (${labels.axisY})`, i * width + 44, CYCLE_HEAD + CYCLE_HEAD / 2);
    ctx.save();
    ctx.translate(i * width, CYCLE_HEAD * 2);
    drawCyclePanel(ctx, width, height, data, labels);
    ctx.restore();
  });
  let x = 44;
  const ly = CYCLE_HEAD * 2 + height + CYCLE_FOOT / 2;
  ctx.font = '12px system-ui, -apple-system, "Segoe UI", sans-serif';
  ctx.textBaseline = 'middle';
  for (const [label, color, dash] of [
    [labels.left, CYCLE_COLORS.left, []],
    [labels.right, CYCLE_COLORS.right, [7, 4]],
    [labels.normal, CYCLE_COLORS.normal, [5, 4]],
  ] as const) {
    ctx.strokeStyle = color;
    ctx.lineWidth = 2.5;
    ctx.setLineDash([...dash]);
    ctx.beginPath();
    ctx.moveTo(x, ly);
    ctx.lineTo(x + 18, ly);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = COLORS.text;
    ctx.fillText(label, x + 24, ly);
    x += 24 + ctx.measureText(label).width + 20;
  }
  ctx.fillStyle = COLORS.axis;
  ctx.font = '11px system-ui, -apple-system, "Segoe UI", sans-serif';
  ctx.fillText(labels.caption, 12, ly + CYCLE_FOOT);
}
