// The run's two panels drawn on any 2D canvas (no DOM): the chart worker's and, without
// OffscreenCanvas, the page's renderer (renderer.ts, loaded only then), and the PNG export. Apart
// from draw.ts (scales, layout, the gait-cycle drawing), which the page itself needs.
import {
  COLORS,
  FONT,
  PANELS,
  drawAxes,
  generationTicks,
  niceTicks,
  panelHeight,
  plotArea,
  stripArea,
  valueRange,
  type Area,
  type ChartColumns,
  type ChartLabels,
  type Context2D,
  type PanelName,
  type SeriesLook,
} from './draw';

/**
 * Draws one panel into `ctx` (already scaled to CSS pixels, and cleared) over a `width` x `height` plot
 * (and, on the fitness panel, the archive's strip under it: `panelHeight` in all):
 * grid, axes with their numbers, the series, and a cursor line at generation `cursor` (from 1)
 * if it is one of the points. Long runs are drawn as each pixel column's range, so the cost
 * stays that of the canvas width, not of the run's length.
 */
export function drawPanel(ctx: Context2D, panel: PanelName, width: number, height: number, data: ChartColumns, labels: ChartLabels, cursor: number): void {
  const sc = panelScales(panel, width, height, data);
  ctx.font = FONT;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  drawGrid(ctx, sc, labels);
  // The strip: different walks found, whole numbers on its own left axis, its title above it.
  const series = PANELS[panel].series;
  const strip = series.find((s) => s.strip);
  if (strip) drawStripAxis(ctx, sc, labels[strip.label]);
  // The series, clipped to the plot.
  const { a, sa } = sc;
  ctx.save();
  ctx.beginPath();
  ctx.rect(a.left - 4, a.top - 4, a.right - a.left + 8, a.bottom - a.top + 8);
  if (strip) ctx.rect(sa.left - 4, sa.top - 4, sa.right - sa.left + 8, sa.bottom - sa.top + 8);
  ctx.clip();
  for (const s of series) drawSeries(ctx, sc, s, data);
  ctx.restore();
  ctx.setLineDash([]);
  if (cursor >= 1 && cursor <= sc.n) drawCursor(ctx, sc, series, data, cursor, strip !== undefined);
}

/** Where a panel's values go: the plot and the strip, the generation and value scales, ticks. */
interface PanelScales {
  a: Area;
  sa: Area;
  n: number;
  hiGen: number;
  x(g: number): number;
  y(v: number): number;
  yStrip(v: number): number;
  yt: { ticks: number[]; decimals: number };
  walksTicks: number[];
}

type PanelSeries = SeriesLook;

function panelScales(panel: PanelName, width: number, height: number, data: ChartColumns): PanelScales {
  const a = plotArea(width, height);
  const n = data.length;
  const hiGen = Math.max(2, n);
  const x = (g: number): number => a.left + ((g - 1) / (hiGen - 1)) * (a.right - a.left);
  const series = PANELS[panel].series;
  let lo = Infinity;
  let hi = -Infinity;
  let walks = 0;
  for (const s of series) {
    for (let i = 0; i < n; i++) {
      const v = data.value(s.key, i);
      if (!Number.isFinite(v)) continue;
      if (s.strip) walks = Math.max(walks, v);
      else {
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
    }
  }
  if (panel === 'step') {
    lo = Math.min(lo, data.target);
    hi = Math.max(hi, data.target);
  }
  const [r0, r1] = n === 0 ? valueRange(panel, 0, panel === 'step' ? data.target : 1) : valueRange(panel, lo, hi);
  // The axis runs from tick to tick, so the lowest and highest values have numbers beside them.
  const rows = Math.max(2, Math.round((a.bottom - a.top) / 30));
  const yt = niceTicks(r0, r1, rows);
  const step = yt.ticks.length > 1 ? yt.ticks[1]! - yt.ticks[0]! : 0;
  const y0 = step > 0 && yt.ticks[0]! > r0 ? yt.ticks[0]! - step : r0;
  const y1 = step > 0 && yt.ticks[yt.ticks.length - 1]! < r1 ? yt.ticks[yt.ticks.length - 1]! + step : r1;
  if (step > 0) {
    if (y0 < yt.ticks[0]!) yt.ticks.unshift(y0);
    if (y1 > yt.ticks[yt.ticks.length - 1]!) yt.ticks.push(y1);
  }
  const y = (v: number): number => a.bottom - ((v - y0) / (y1 - y0)) * (a.bottom - a.top);
  const sa = stripArea(width, height);
  const walksTicks = generationTicks(0, Math.max(2, walks), 2);
  // The strip's axis runs from 0 to its top tick, a whole number at or above the most walks.
  const wStep = walksTicks.length > 1 ? walksTicks[1]! - walksTicks[0]! : 1;
  if (walksTicks[walksTicks.length - 1]! < walks) walksTicks.push(walksTicks[walksTicks.length - 1]! + wStep);
  const walksTop = Math.max(1, walksTicks[walksTicks.length - 1]!);
  const yStrip = (v: number): number => sa.bottom - (v / walksTop) * (sa.bottom - sa.top);
  return { a, sa, n, hiGen, x, y, yStrip, yt, walksTicks };
}

/** Grid, the left axis's numbers, the generations under the plot and the axes. */
function drawGrid(ctx: Context2D, sc: PanelScales, labels: ChartLabels): void {
  const { a, x, y, yt, hiGen } = sc;
  ctx.strokeStyle = COLORS.grid;
  ctx.fillStyle = COLORS.axis;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  ctx.beginPath();
  for (const v of yt.ticks) {
    const py = Math.round(y(v)) + 0.5;
    ctx.moveTo(a.left, py);
    ctx.lineTo(a.right, py);
  }
  const xt = generationTicks(1, hiGen, Math.max(2, Math.round((a.right - a.left) / 70)));
  for (const g of xt) {
    const px = Math.round(x(g)) + 0.5;
    ctx.moveTo(px, a.top);
    ctx.lineTo(px, a.bottom + 4);
  }
  ctx.stroke();
  for (const v of yt.ticks) ctx.fillText(v.toFixed(yt.decimals), a.left - 6, y(v));
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const g of xt) ctx.fillText(String(g), x(g), a.bottom + 6);
  ctx.fillText(labels.generation, (a.left + a.right) / 2, a.bottom + 21);
  drawAxes(ctx, a);
}

/** The strip's grid, whole numbers on its left axis and its title above it. */
function drawStripAxis(ctx: Context2D, sc: PanelScales, title: string): void {
  const { sa, walksTicks, yStrip } = sc;
  ctx.strokeStyle = COLORS.grid;
  ctx.beginPath();
  for (const v of walksTicks) {
    const py = Math.round(yStrip(v)) + 0.5;
    ctx.moveTo(sa.left, py);
    ctx.lineTo(sa.right, py);
  }
  ctx.stroke();
  ctx.fillStyle = COLORS.axis;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const v of walksTicks) ctx.fillText(String(v), sa.left - 6, yStrip(v));
  ctx.fillStyle = COLORS.diversity;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  ctx.fillText(title, sa.left, sa.top - 3);
  drawAxes(ctx, sa);
}

/** One series: a line through its points, or with more generations than pixels each pixel
 *  column's range; dots where the points are far enough apart. */
function drawSeries(ctx: Context2D, sc: PanelScales, s: PanelSeries, data: ChartColumns): void {
  const { a, n, x } = sc;
  const columnsPerPoint = (a.right - a.left) / Math.max(1, n - 1);
  const py = s.strip ? sc.yStrip : sc.y;
  ctx.strokeStyle = s.color;
  ctx.lineWidth = s.width;
  ctx.setLineDash(s.dash ?? []);
  ctx.beginPath();
  if (s.key === 'target') {
    ctx.moveTo(a.left, py(data.target));
    ctx.lineTo(a.right, py(data.target));
  } else if (columnsPerPoint >= 1) {
    for (let i = 0; i < n; i++) {
      const v = data.value(s.key, i);
      if (i === 0) ctx.moveTo(x(i + 1), py(v));
      else ctx.lineTo(x(i + 1), py(v));
    }
  } else drawColumnRanges(ctx, sc, s, data, py);
  ctx.stroke();
  if (s.dots && columnsPerPoint >= 6) {
    ctx.fillStyle = s.color;
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const px = x(i + 1);
      const pv = py(data.value(s.key, i));
      ctx.moveTo(px + 2, pv);
      ctx.arc(px, pv, 2, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
}

/** More generations than pixels: each pixel column's lowest and highest value. */
function drawColumnRanges(ctx: Context2D, sc: PanelScales, s: PanelSeries, data: ChartColumns, py: (v: number) => number): void {
  let column = -1;
  let cLo = 0;
  let cHi = 0;
  const flush = (): void => {
    if (column < 0) return;
    ctx.lineTo(column, py(cLo));
    ctx.lineTo(column, py(cHi));
  };
  for (let i = 0; i < sc.n; i++) {
    const v = data.value(s.key, i);
    const c = Math.round(sc.x(i + 1));
    if (c !== column) {
      flush();
      if (column < 0) ctx.moveTo(c, py(v));
      column = c;
      cLo = v;
      cHi = v;
    } else {
      cLo = Math.min(cLo, v);
      cHi = Math.max(cHi, v);
    }
  }
  flush();
}

/** The cursor: a line at the generation read out, and a ring on each series there. */
function drawCursor(ctx: Context2D, sc: PanelScales, series: readonly PanelSeries[], data: ChartColumns, cursor: number, strip: boolean): void {
  const { a, sa } = sc;
  const px = Math.round(sc.x(cursor)) + 0.5;
  ctx.strokeStyle = COLORS.cursor;
  ctx.lineWidth = 1;
  ctx.setLineDash([3, 3]);
  ctx.beginPath();
  ctx.moveTo(px, a.top);
  ctx.lineTo(px, a.bottom);
  if (strip) {
    ctx.moveTo(px, sa.top);
    ctx.lineTo(px, sa.bottom);
  }
  ctx.stroke();
  ctx.setLineDash([]);
  for (const s of series) {
    if (s.key === 'target') continue;
    ctx.strokeStyle = s.color;
    ctx.fillStyle = '#ffffff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(px, (s.strip ? sc.yStrip : sc.y)(data.value(s.key, cursor - 1)), 4, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}

/** Height of the title band and the legend band of a panel in the exported picture (CSS px). */
const PICTURE_HEAD = 26;
const PICTURE_FOOT = 22;

/** Size in CSS pixels of the exported picture of both panels of `width` x `height`. */
export function pictureSize(width: number, height: number): { width: number; height: number } {
  return { width, height: 2 * (PICTURE_HEAD + PICTURE_FOOT) + panelHeight('fitness', height) + panelHeight('step', height) };
}

/** Both panels one under the other with their titles and legends, on white: the PNG export. */
export function drawPicture(ctx: Context2D, width: number, height: number, data: ChartColumns, labels: ChartLabels): void {
  const size = pictureSize(width, height);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, size.width, size.height);
  let top = 0;
  for (const panel of ['fitness', 'step'] as const) {
    ctx.fillStyle = COLORS.text;
    ctx.font = `600 14px system-ui, -apple-system, "Segoe UI", sans-serif`;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.fillText(labels[PANELS[panel].title], 12, top + PICTURE_HEAD / 2);
    top += PICTURE_HEAD;
    ctx.save();
    ctx.translate(0, top);
    drawPanel(ctx, panel, width, height, data, labels, 0);
    ctx.restore();
    top += panelHeight(panel, height);
    ctx.font = '12px system-ui, -apple-system, "Segoe UI", sans-serif';
    let x = 52;
    // The strip says what it counts itself.
    for (const s of PANELS[panel].series.filter((look) => !look.strip)) {
      ctx.strokeStyle = s.color;
      ctx.lineWidth = 2;
      ctx.setLineDash(s.dash ?? []);
      ctx.beginPath();
      ctx.moveTo(x, top + PICTURE_FOOT / 2);
      ctx.lineTo(x + 18, top + PICTURE_FOOT / 2);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = COLORS.text;
      ctx.fillText(labels[s.label], x + 24, top + PICTURE_FOOT / 2);
      x += 24 + ctx.measureText(labels[s.label]).width + 20;
    }
    top += PICTURE_FOOT;
  }
}
