// What the run's charts and the population view share where they are drawn (their worker, or
// the page without OffscreenCanvas): the canvases' size in CSS pixels and device pixels, and a
// drawing at most a few times a second however fast their data arrives.

/** However much data arrives, a chart redraws at most this often (ms). */
const MIN_REDRAW_MS = 250;

/** A chart's size: CSS pixels and the device's pixels per CSS pixel. */
export interface ChartSize {
  width: number;
  height: number;
  pixelRatio: number;
}

/** A chart drawn where it lives: `applySize` sizes its canvases, `paint` draws them. */
export abstract class ChartDrawing {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private lastDraw = -Infinity;
  /** How many times it was drawn (what the tests read). */
  protected draws = 0;

  constructor(protected size: ChartSize) {}

  resize(size: ChartSize): void {
    this.size = size;
    this.applySize();
    this.draw();
  }

  /** Sets the canvases' pixels for `size`. */
  protected abstract applySize(): void;

  /** Draws everything, now. */
  protected abstract paint(): void;

  /** Draws soon: at once if the last draw was long enough ago, else when it will be. */
  protected schedule(): void {
    if (this.timer !== null) return;
    const wait = Math.max(0, this.lastDraw + MIN_REDRAW_MS - performance.now());
    this.timer = setTimeout(() => {
      this.timer = null;
      this.draw();
    }, wait);
  }

  protected draw(): void {
    this.lastDraw = performance.now();
    this.paint();
    this.draws++;
  }
}
