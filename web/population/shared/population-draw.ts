// The population view's drawing, the same in its worker and on the page: one generation's
// individuals as dots, step length (x) against fitness (y), coloured and shaped by what became of
// them in their trial (the kernel's fate, lib/fates.ts), elites ringed, the person's picks drawn as diamonds, the target
// step length as a dashed line. Pure canvas calls; the words come from the page.
import type { Context2D } from '../../chart/shared/draw';
import { FATE_COLORS, FATE_COUNT, FATE_SHAPES, shapeCorners } from '../../lib/fates';

export { FATE_COLORS, FATE_COUNT } from '../../lib/fates';

/** A dot's radius (px). */
const MARKER_R = 3;

/** One generation as the view holds it. */
export interface PopulationGeneration {
  /** From 1, as people count generations. */
  generation: number;
  /** Step length, fitness per individual. */
  xy: Float32Array;
  fates: Uint8Array;
  /** The first `elites` individuals are the previous generation's elites, carried over. */
  elites: number;
  /** The first `picks` individuals are the person's picks (a generation bred from them). */
  picks: number;
}

/** A lesson's marks on one generation: a child's tournaments' entrants and the parents they
 *  chose (indices into the generation), as the kernel's breeding record says. */
export interface PopulationMarks {
  /** From 1, the generation the marks are on (the parents'). */
  generation: number;
  entrants: number[];
  /** The first parent, and the second (crossover), -1 for none. */
  a: number;
  b: number;
}

/** The parents' rings: the first parent blue, the second orange (the gene strip's colours). */
export const PARENT_COLORS = ['#0b63c5', '#d55e00'] as const;

export interface PopulationLabels {
  x: string;
  y: string;
  target: string;
  empty: string;
}

export interface Bounds {
  xMax: number;
  yMin: number;
  yMax: number;
}

const PAD = { left: 40, right: 10, top: 10, bottom: 30 };

export function plotOf(width: number, height: number): { left: number; right: number; top: number; bottom: number } {
  return { left: PAD.left, right: width - PAD.right, top: PAD.top, bottom: height - PAD.bottom };
}

/** Axis ticks at round steps over [lo, hi]. */
function ticks(lo: number, hi: number, count: number): number[] {
  const raw = (hi - lo) / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? raw;
  const out: number[] = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9; v += step) out.push(Math.abs(v) < 1e-9 ? 0 : v);
  return out;
}

export function drawPopulation(
  ctx: Context2D,
  width: number,
  height: number,
  g: PopulationGeneration | null,
  target: number,
  bounds: Bounds,
  labels: PopulationLabels,
  marks: PopulationMarks | null = null,
): void {
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  const a = plotOf(width, height);
  ctx.font = '11px system-ui, sans-serif';
  const sx = (x: number): number => a.left + (Math.min(bounds.xMax, Math.max(0, x)) / bounds.xMax) * (a.right - a.left);
  const sy = (y: number): number => a.bottom - ((Math.min(bounds.yMax, Math.max(bounds.yMin, y)) - bounds.yMin) / (bounds.yMax - bounds.yMin)) * (a.bottom - a.top);
  // Grid and axes.
  ctx.strokeStyle = '#e3e7ee';
  ctx.lineWidth = 1;
  ctx.fillStyle = '#5b6472';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const x of ticks(0, bounds.xMax, 5)) {
    ctx.beginPath();
    ctx.moveTo(sx(x), a.top);
    ctx.lineTo(sx(x), a.bottom);
    ctx.stroke();
    ctx.fillText(x.toFixed(1), sx(x), a.bottom + 3);
  }
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  const yTicks = ticks(bounds.yMin, bounds.yMax, 4);
  const yDigits = yTicks.length > 1 && yTicks[1]! - yTicks[0]! < 1 ? 1 : 0;
  for (const y of yTicks) {
    ctx.beginPath();
    ctx.moveTo(a.left, sy(y));
    ctx.lineTo(a.right, sy(y));
    ctx.stroke();
    ctx.fillText(y.toFixed(yDigits), a.left - 4, sy(y));
  }
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  ctx.fillText(labels.x, (a.left + a.right) / 2, height - 1);
  ctx.save();
  ctx.translate(10, (a.top + a.bottom) / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.textBaseline = 'middle';
  ctx.fillText(labels.y, 0, 0);
  ctx.restore();
  // The target step length.
  ctx.strokeStyle = '#1d2430';
  ctx.setLineDash([4, 3]);
  ctx.beginPath();
  ctx.moveTo(sx(target), a.top);
  ctx.lineTo(sx(target), a.bottom);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillStyle = '#1d2430';
  ctx.fillText(labels.target, Math.min(sx(target) + 3, a.right - 40), a.top + 2);
  if (!g) {
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#5b6472';
    ctx.fillText(labels.empty, (a.left + a.right) / 2, (a.top + a.bottom) / 2);
    return;
  }
  const n = g.fates.length;
  // The fallen first, the walks last, so the few that walk are never hidden under the many. One
  // path per fate: a thousand dots are a few fills.
  ctx.globalAlpha = 0.75;
  ctx.lineWidth = 1.3;
  for (let fate = FATE_COUNT - 1; fate >= 0; fate--) {
    const shape = FATE_SHAPES[fate]!;
    const corners = shapeCorners(shape);
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      if (g.fates[i] !== fate) continue;
      const x = sx(g.xy[2 * i]!);
      const y = sy(g.xy[2 * i + 1]!);
      if (corners) {
        const [first, ...rest] = corners;
        ctx.moveTo(x + MARKER_R * first![0], y + MARKER_R * first![1]);
        for (const [cx, cy] of rest) ctx.lineTo(x + MARKER_R * cx, y + MARKER_R * cy);
        ctx.closePath();
      } else {
        const r = shape === 'ring' ? MARKER_R * 0.8 : MARKER_R;
        ctx.moveTo(x + r, y);
        ctx.arc(x, y, r, 0, 2 * Math.PI);
      }
    }
    if (shape === 'ring') {
      ctx.strokeStyle = FATE_COLORS[fate]!;
      ctx.stroke();
    } else {
      ctx.fillStyle = FATE_COLORS[fate]!;
      ctx.fill();
    }
  }
  ctx.globalAlpha = 1;
  drawCarriedOver(ctx, g, sx, sy);
  if (marks && marks.generation === g.generation) drawMarks(ctx, g, marks, sx, sy);
}

/** Elites ringed; the person's picks as diamonds. */
function drawCarriedOver(ctx: Context2D, g: PopulationGeneration, sx: (x: number) => number, sy: (y: number) => number): void {
  const n = g.fates.length;
  // Elites ringed; picks as diamonds.
  ctx.strokeStyle = '#1d2430';
  ctx.lineWidth = 1.4;
  for (let i = g.picks; i < Math.min(n, g.elites); i++) {
    ctx.beginPath();
    ctx.arc(sx(g.xy[2 * i]!), sy(g.xy[2 * i + 1]!), 5.5, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.lineWidth = 2;
  ctx.strokeStyle = '#7a4b00';
  for (let i = 0; i < Math.min(n, g.picks); i++) {
    const x = sx(g.xy[2 * i]!);
    const y = sy(g.xy[2 * i + 1]!);
    ctx.beginPath();
    ctx.moveTo(x, y - 7);
    ctx.lineTo(x + 7, y);
    ctx.lineTo(x, y + 7);
    ctx.lineTo(x - 7, y);
    ctx.closePath();
    ctx.stroke();
  }
}

/** The tournaments' entrants dashed, the parents they chose in thick rings lettered A and B. */
function drawMarks(ctx: Context2D, g: PopulationGeneration, marks: PopulationMarks, sx: (x: number) => number, sy: (y: number) => number): void {
  const n = g.fates.length;
  const at = (i: number): [number, number] => [sx(g.xy[2 * i]!), sy(g.xy[2 * i + 1]!)];
  ctx.strokeStyle = '#1d2430';
  ctx.lineWidth = 1.2;
  ctx.setLineDash([2, 2]);
  for (const i of marks.entrants) {
    if (i < 0 || i >= n) continue;
    const [x, y] = at(i);
    ctx.beginPath();
    ctx.arc(x, y, 8, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.setLineDash([]);
  ctx.lineWidth = 3;
  ctx.font = 'bold 12px system-ui, sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  [marks.a, marks.b].forEach((i, k) => {
    if (i < 0 || i >= n) return;
    const [x, y] = at(i);
    ctx.strokeStyle = PARENT_COLORS[k]!;
    ctx.fillStyle = PARENT_COLORS[k]!;
    ctx.beginPath();
    ctx.arc(x, y, 10, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.fillText(k === 0 ? 'A' : 'B', x + 10, y - 8 + k * 22);
  });
}

/** How many individuals of each fate a generation has. */
export function fateCounts(g: PopulationGeneration | null): number[] {
  const counts = new Array<number>(FATE_COUNT).fill(0);
  if (g) for (const f of g.fates) counts[f] = (counts[f] ?? 0) + 1;
  return counts;
}
