// The gait-cycle card: the shown walk's hip and knee angles over one stride (0-100% from heel
// strike), left and right, over the normal adult band, in two small panels drawn with the
// chart code (draw.ts). The data is the kernel's `gaitCycle()` of the same replay the view and
// the metrics show; it changes only when the shown walk does, so the page draws it itself (two
// small canvases, once per walk: a fraction of a millisecond, no worker needed).
import { parseGaitCycle, type GaitCycle } from '../../lib/kernel-facts';
import { el } from '../../lib/dom';
import { onLangChange, t } from '../../lib/i18n';
import { CYCLE_COLORS, cyclePictureSize, cyclePlotArea, drawCyclePanel, drawCyclePicture, type CycleData, type CycleJoint, type CycleLabels } from '../shared/draw';
import './cycle.css';

function labels(): CycleLabels {
  return {
    hip: t('cycleHip'),
    knee: t('cycleKnee'),
    left: t('cycleLeft'),
    right: t('cycleRight'),
    normal: t('cycleNormal'),
    axisX: t('cycleAxisX'),
    axisY: t('cycleAxisY'),
    title: t('cycleTitle'),
    caption: t('cycleCaption'),
  };
}

/** One joint of a parsed cycle, as draw.ts takes it. */
export function cycleJoint(c: GaitCycle, joint: CycleJoint): CycleData {
  return joint === 'hip'
    ? { points: c.points, bandHalfWidth: c.bandHalfWidth, left: c.hipL, right: c.hipR, normal: c.normalHip }
    : { points: c.points, bandHalfWidth: c.bandHalfWidth, left: c.kneeL, right: c.kneeR, normal: c.normalKnee };
}

/** What tests read: whether a cycle is drawn, how many points, and whether each leg has a stride. */
export interface CycleStatus {
  readonly drawn: number;
  readonly points: number;
  readonly legs: { left: boolean; right: boolean };
  /** Where the cursor stands (0..1 of the stride: the view's scrubber), null when none. */
  readonly cursor: number | null;
}

const PANEL_HEIGHT = 150;
/** The stride cursor (the view's scrubber): dark, apart from both legs' colours. */
const CURSOR_COLOR = '#1b2330';

export class CycleChart {
  private cycle: GaitCycle | null = null;
  private readonly title: HTMLElement;
  private readonly note: HTMLElement;
  private readonly caption: HTMLElement;
  private readonly legend: HTMLElement;
  private readonly panels: { joint: CycleJoint; name: HTMLElement; canvas: HTMLCanvasElement }[];
  private readonly resizeObserver: ResizeObserver;
  private width = 0;
  private drawnCount = 0;
  private cursorAt: number | null = null;

  constructor(readonly root: HTMLElement) {
    const head = el('div', 'card-head', root);
    this.title = el('h2', '', head);
    this.note = el('p', 'cycle-note', root);
    const row = el('div', 'cycle-panels', root);
    this.panels = (['hip', 'knee'] as const).map((joint) => {
      const box = el('div', `cycle-panel cycle-${joint}`, row);
      const name = el('h3', 'chart-title', box);
      const canvas = el('canvas', 'cycle-canvas', box);
      canvas.id = `cycle-${joint}`;
      canvas.setAttribute('role', 'img');
      return { joint, name, canvas };
    });
    this.legend = el('ul', 'chart-legend cycle-legend', root);
    this.caption = el('p', 'cycle-caption', root);
    this.relabel();
    onLangChange(() => {
      this.relabel();
      this.draw();
    });
    this.resizeObserver = new ResizeObserver(() => {
      const w = this.panelWidth();
      if (w !== this.width) this.draw();
    });
    this.resizeObserver.observe(root);
    this.draw();
  }

  /** Shows a walk's `gaitCycle()` array (null: no walk). */
  show(cycle: Float64Array | null): void {
    this.cycle = cycle ? parseGaitCycle(cycle) : null;
    this.draw();
  }

  status(): CycleStatus {
    const c = this.cycle;
    const has = (a: Float64Array | undefined): boolean => !!a && a.some((v) => Number.isFinite(v));
    return Object.freeze({ drawn: this.drawnCount, points: c?.points ?? 0, legs: Object.freeze({ left: has(c?.hipL), right: has(c?.hipR) }), cursor: this.cursorAt });
  }

  /** Marks `phase` (0..1 of the left leg's stride, the view's playback or scrubber) on both
   *  panels; null removes the mark. Redrawn only when it moved a visible amount. */
  cursor(phase: number | null): void {
    const was = this.cursorAt;
    if (phase === was || (phase !== null && was !== null && Math.abs(phase - was) < 0.004)) return;
    this.cursorAt = phase;
    this.draw();
  }

  /** Both panels with the title, legend and caption as one PNG. */
  png(): Promise<Blob> {
    const c = this.cycle;
    if (!c) return Promise.reject(new Error(t('cycleNone')));
    const width = Math.max(260, this.width || 320);
    const ratio = Math.max(1, devicePixelRatio || 1);
    const size = cyclePictureSize(width, PANEL_HEIGHT);
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(size.width * ratio);
    canvas.height = Math.round(size.height * ratio);
    const ctx = canvas.getContext('2d');
    if (!ctx) return Promise.reject(new Error('no 2D canvas for the picture'));
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    drawCyclePicture(ctx, width, PANEL_HEIGHT, cycleJoint(c, 'hip'), cycleJoint(c, 'knee'), labels());
    return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the gait cycle could not be encoded'))), 'image/png'));
  }

  get hasCycle(): boolean {
    return this.cycle !== null;
  }

  private panelWidth(): number {
    const row = this.panels[0]!.canvas.parentElement?.parentElement;
    const total = Math.floor(row?.clientWidth ?? 0);
    // Side by side when there is room, one under the other on a phone.
    return Math.max(200, total >= 560 ? Math.floor((total - 12) / 2) : total);
  }

  private relabel(): void {
    const w = labels();
    this.title.textContent = w.title;
    this.caption.textContent = w.caption;
    for (const p of this.panels) {
      p.name.textContent = `${w[p.joint]} (${w.axisY})`;
      p.canvas.setAttribute('aria-label', `${w[p.joint]}: ${w.left}, ${w.right}, ${w.normal} / ${w.axisX}`);
    }
    this.legend.replaceChildren(
      ...(
        [
          [w.left, CYCLE_COLORS.left],
          [w.right, CYCLE_COLORS.right],
          [w.normal, CYCLE_COLORS.band],
        ] as const
      ).map(([text, color]) => {
        const li = el('li', '');
        const swatch = el('span', 'chart-swatch', li);
        // A line for each leg; a thick bar for the shaded band.
        swatch.style.borderTop = `${color === CYCLE_COLORS.band ? 8 : 3}px ${color === CYCLE_COLORS.right ? 'dashed' : 'solid'} ${color}`;
        li.append(text);
        return li;
      }),
    );
  }

  private draw(): void {
    const c = this.cycle;
    const legs = c ? this.status().legs : { left: false, right: false };
    this.note.textContent = !c ? t('cycleNone') : !legs.left && !legs.right ? t('cycleNoStride') : '';
    this.note.hidden = this.note.textContent === '';
    const width = this.panelWidth();
    this.width = width;
    const ratio = Math.max(1, devicePixelRatio || 1);
    for (const p of this.panels) {
      p.canvas.style.width = `${width}px`;
      p.canvas.style.height = `${PANEL_HEIGHT}px`;
      p.canvas.width = Math.round(width * ratio);
      p.canvas.height = Math.round(PANEL_HEIGHT * ratio);
      const ctx = p.canvas.getContext('2d');
      if (!ctx) continue;
      ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
      ctx.clearRect(0, 0, width, PANEL_HEIGHT);
      if (c) drawCyclePanel(ctx, width, PANEL_HEIGHT, cycleJoint(c, p.joint), labels());
      if (c && this.cursorAt !== null) this.drawCursor(ctx, width, this.cursorAt);
    }
    if (c) this.drawnCount++;
  }

  private drawCursor(ctx: CanvasRenderingContext2D, width: number, phase: number): void {
    const a = cyclePlotArea(width, PANEL_HEIGHT);
    const x = Math.round(a.left + Math.min(1, Math.max(0, phase)) * (a.right - a.left)) + 0.5;
    ctx.save();
    ctx.strokeStyle = CURSOR_COLOR;
    ctx.lineWidth = 2;
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.moveTo(x, a.top);
    ctx.lineTo(x, a.bottom);
    ctx.stroke();
    ctx.restore();
  }

  dispose(): void {
    this.resizeObserver.disconnect();
  }
}

/** A small gait-cycle picture of one walk (hip above knee over the normal band, each panel
 *  named): the gallery's lineup and paper mode's figure draw every walk with it, through the
 *  app (capabilities do not import each other). `label` is the canvas's accessible name. */
export function drawCycleThumb(canvas: HTMLCanvasElement, cycle: Float64Array, label: string, width = 280, panel = 140): void {
  const c = parseGaitCycle(cycle);
  const ratio = Math.max(1, devicePixelRatio || 1);
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(2 * panel * ratio);
  canvas.style.aspectRatio = `${width} / ${2 * panel}`;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', label);
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  const w = labels();
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, 2 * panel);
  for (const [i, joint] of (['hip', 'knee'] as const).entries()) {
    ctx.setTransform(ratio, 0, 0, ratio, 0, i * panel * ratio);
    drawCyclePanel(ctx, width, panel, cycleJoint(c, joint), w);
    ctx.fillStyle = '#333';
    ctx.textAlign = 'right';
    ctx.textBaseline = 'top';
    ctx.fillText(w[joint], width - 12, 10);
  }
}
