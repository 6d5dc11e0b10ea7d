// The chart's state and drawing loop: the points, the words, the size and the cursor, drawn
// into two canvases (one per panel) at most a few times a second. The chart worker runs one
// over OffscreenCanvases; without OffscreenCanvas the page runs one itself.
import { drawPanel, drawPicture, pictureSize } from './panel-draw';
import { ChartColumns, generationAt, panelHeight, panelLayout, readoutAt, type Area, type ChartLabels, type ChartPoint, type Context2D, type PanelName, type Readout } from './draw';
import { ChartDrawing, type ChartSize } from './drawing';

export type { ChartSize } from './drawing';

/** Where the cursor goes: under a pointer at CSS x, some generations on, or to an end. */
export type CursorMove = { x: number } | { by: number } | { to: 'first' | 'last' };

/** What the chart's tests read: draws, points, and where each panel's plot and strip are. */
export interface ChartStatus {
  count: number;
  points: number;
  layout: Record<PanelName, { height: number; plot: Area; strip: Area | null }>;
  /** The step length the target line is drawn at. */
  target: number;
}

/** A canvas for the exported picture: OffscreenCanvas in a worker, either kind on the page. */
export type PictureCanvas = { width: number; height: number; getContext(kind: '2d'): Context2D | null };

export class ChartRenderer extends ChartDrawing {
  private readonly data = new ChartColumns();
  /** The generation the cursor is at (from 1), or 0 for none. */
  private at = 0;
  /** Points in the last drawing, for tests. */
  private drawnPoints = 0;

  constructor(
    private readonly panels: Record<PanelName, { canvas: PictureCanvas; ctx: Context2D }>,
    size: ChartSize,
    private labels: ChartLabels,
  ) {
    super(size);
    this.applySize();
    this.draw();
  }

  /** Forgets all points; `capacity` is the run's length, to make room once. */
  reset(target: number, capacity: number): void {
    this.data.reset(target, capacity);
    this.at = 0;
    this.schedule();
  }

  push(points: readonly ChartPoint[]): void {
    for (const p of points) this.data.push(p);
    this.schedule();
  }

  setLabels(labels: ChartLabels): void {
    this.labels = labels;
    this.draw();
  }

  /** Moves the cursor (drawn on both panels) and returns the values there: to the generation
   *  under CSS x `x` of `panel` (a pointer), by a number of generations or to the first or
   *  last (keys), or away (null). */
  cursor(panel: PanelName, move: CursorMove | null): Readout | null {
    const n = this.data.length;
    let g = 0;
    if (move && n > 0) {
      if ('x' in move) g = generationAt(this.size.width, this.size.height, n, move.x);
      else if ('by' in move) g = Math.min(n, Math.max(1, (this.at || (move.by < 0 ? n + 1 : 0)) + move.by));
      else g = move.to === 'first' ? 1 : n;
    }
    if (g !== this.at) {
      this.at = g;
      this.draw();
    }
    return readoutAt(panel, this.data, g);
  }

  /** How often the panels were drawn and with how many points (what the page's tests read). */
  status(): ChartStatus {
    const { width, height } = this.size;
    const layout = (panel: PanelName) => panelLayout(panel, width, height);
    return { count: this.draws, points: this.drawnPoints, layout: { fitness: layout('fitness'), step: layout('step') }, target: this.data.target };
  }

  /** Both panels with titles and legends in one picture, in device pixels. */
  picture(make: (width: number, height: number) => PictureCanvas): PictureCanvas {
    const { width, height, pixelRatio } = this.size;
    const css = pictureSize(width, height);
    const canvas = make(Math.round(css.width * pixelRatio), Math.round(css.height * pixelRatio));
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('no 2D canvas for the picture');
    ctx.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
    drawPicture(ctx, width, height, this.data, this.labels);
    return canvas;
  }

  protected applySize(): void {
    const { width, height, pixelRatio } = this.size;
    for (const [panel, { canvas }] of Object.entries(this.panels) as [PanelName, { canvas: PictureCanvas }][]) {
      canvas.width = Math.round(width * pixelRatio);
      canvas.height = Math.round(panelHeight(panel, height) * pixelRatio);
    }
  }

  protected paint(): void {
    const { width, height, pixelRatio } = this.size;
    for (const [panel, { ctx }] of Object.entries(this.panels) as [PanelName, { ctx: Context2D }][]) {
      ctx.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
      ctx.clearRect(0, 0, width, panelHeight(panel, height));
      drawPanel(ctx, panel, width, height, this.data, this.labels, this.at);
    }
    this.drawnPoints = this.data.length;
  }
}
