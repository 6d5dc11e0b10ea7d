// The population view's state, kept where it is drawn (its worker, or the page without
// OffscreenCanvas): every generation of the run so far, which one is on show, the bounds that
// stay put over the run so dots can be compared between generations, and a drawing at most a
// few times a second however fast generations arrive.
import type { Context2D } from '../../chart/shared/draw';
import { ChartDrawing, type ChartSize } from '../../chart/shared/drawing';
import { drawPopulation, fateCounts, type Bounds, type PopulationGeneration, type PopulationLabels, type PopulationMarks } from './population-draw';

/** What the page shows beside the plot and tests read: the generation on show and its counts. */
export interface PopulationStatus {
  generation: number;
  generations: number;
  individuals: number;
  counts: number[];
  elites: number;
  picks: number;
  draws: number;
}

type Canvas = { width: number; height: number };

export class PopulationRenderer extends ChartDrawing {
  private readonly gens: PopulationGeneration[] = [];
  private target = 0.5;
  /** The generation on show (from 1), or 0 to follow the latest. */
  private at = 0;
  private bounds: Bounds = { xMax: 1, yMin: -1, yMax: 1 };
  private marks: PopulationMarks | null = null;

  constructor(
    private readonly canvas: Canvas,
    private readonly ctx: Context2D,
    size: ChartSize,
    private labels: PopulationLabels,
  ) {
    super(size);
    this.applySize();
    this.draw();
  }

  reset(target: number): void {
    this.gens.length = 0;
    this.target = target;
    this.at = 0;
    this.marks = null;
    this.bounds = { xMax: Math.max(1, Math.ceil(target * 2 * 10) / 10), yMin: -1, yMax: 1 };
    this.schedule();
  }

  push(g: PopulationGeneration): PopulationStatus {
    this.gens[g.generation - 1] = g;
    for (let i = 0; i < g.fates.length; i++) {
      const x = g.xy[2 * i]!;
      const y = g.xy[2 * i + 1]!;
      if (Number.isFinite(x) && x > this.bounds.xMax) this.bounds.xMax = Math.min(3, Math.ceil(x * 5) / 5);
      if (Number.isFinite(y)) {
        if (y < this.bounds.yMin) this.bounds.yMin = Math.floor(y);
        if (y > this.bounds.yMax) this.bounds.yMax = Math.ceil(y);
      }
    }
    if (this.at === 0) this.schedule();
    return this.status();
  }

  /** Shows generation `generation` (from 1), or follows the latest (0). */
  show(generation: number): PopulationStatus {
    const g = Math.max(0, Math.min(this.gens.length, Math.round(generation)));
    if (g !== this.at) {
      this.at = g;
      this.draw();
    }
    return this.status();
  }

  /** Marks a child's parents and tournaments on their generation (shown), or none (null). */
  mark(marks: PopulationMarks | null): PopulationStatus {
    this.marks = marks;
    if (marks) this.at = Math.max(0, Math.min(this.gens.length, marks.generation));
    this.draw();
    return this.status();
  }

  setLabels(labels: PopulationLabels): void {
    this.labels = labels;
    this.draw();
  }

  status(): PopulationStatus {
    const g = this.shown();
    return { generation: g?.generation ?? 0, generations: this.gens.length, individuals: g?.fates.length ?? 0, counts: fateCounts(g), elites: g?.elites ?? 0, picks: g?.picks ?? 0, draws: this.draws };
  }

  private shown(): PopulationGeneration | null {
    return (this.at === 0 ? this.gens[this.gens.length - 1] : this.gens[this.at - 1]) ?? null;
  }

  protected applySize(): void {
    this.canvas.width = Math.round(this.size.width * this.size.pixelRatio);
    this.canvas.height = Math.round(this.size.height * this.size.pixelRatio);
  }

  protected paint(): void {
    const { width, height, pixelRatio } = this.size;
    this.ctx.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
    drawPopulation(this.ctx, width, height, this.shown(), this.target, this.bounds, this.labels, this.marks);
  }
}
