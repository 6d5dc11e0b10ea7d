// Live charts of a run with uPlot: best and mean fitness per generation (with the run's
// diversity, the distinct walks in its gait archive, on a right-hand axis), and below it the best
// individual's step length against the target step length. Both grow as generations arrive.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { onLangChange, t } from '../ui/i18n';

export interface ChartPoint {
  generation: number;
  best: number;
  mean: number;
  stepLength: number;
  /** Distinct walks in the run's gait archive (the diversity curve); missing counts as 0. */
  archived?: number;
}

const BEST = '#1f6feb';
const MEAN = '#8b98aa';
const STEP = '#0f9d76';
const TARGET = '#d4a20b';
const DIVERSITY = '#8e44ad';
const MIN_REDRAW_MS = 400;

export class FitnessChart {
  private readonly fitnessEl: HTMLElement;
  private readonly stepEl: HTMLElement;
  private fitness: uPlot | null = null;
  private step: uPlot | null = null;
  private readonly generations: number[] = [];
  private readonly best: number[] = [];
  private readonly mean: number[] = [];
  private readonly stepLength: number[] = [];
  private readonly target: number[] = [];
  private readonly archived: number[] = [];
  private targetStep = 0.5;
  private readonly resizeObserver: ResizeObserver;
  /** A pending timer or animation frame of the next redraw (nonzero while one is queued). */
  private redrawFrame = 0;
  private lastRedraw = 0;
  private heightFrame = 0;
  /** Counts data changes, so a change during a two-frame redraw is not lost. */
  private version = 0;
  private width = 0;

  constructor(private readonly container: HTMLElement) {
    this.fitnessEl = document.createElement('div');
    this.fitnessEl.className = 'chart-panel chart-fitness';
    this.stepEl = document.createElement('div');
    this.stepEl.className = 'chart-panel chart-step';
    container.append(this.fitnessEl, this.stepEl);
    this.build();
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    onLangChange(() => this.build());
  }

  /** Forgets all points; the target line is drawn at this step length. */
  reset(targetStep: number): void {
    this.targetStep = targetStep;
    for (const a of [this.generations, this.best, this.mean, this.stepLength, this.target, this.archived]) a.length = 0;
    this.update();
  }

  push(point: ChartPoint): void {
    this.generations.push(point.generation);
    this.best.push(point.best);
    this.mean.push(point.mean);
    this.stepLength.push(point.stepLength);
    this.target.push(this.targetStep);
    this.archived.push(point.archived ?? 0);
    this.update();
  }

  private size(): { width: number; height: number } {
    const width = Math.max(200, Math.floor(this.container.clientWidth));
    return { width, height: width < 500 ? 150 : 170 };
  }

  private build(): void {
    this.fitness?.destroy();
    this.step?.destroy();
    const { width, height } = this.size();
    this.width = width;
    const axis = { stroke: '#5b6b80', grid: { stroke: '#e3e9f0', width: 1 }, ticks: { stroke: '#e3e9f0', width: 1 } };
    const generationScale = { x: { time: false } };
    this.fitness = new uPlot(
      {
        width,
        height,
        title: t('fitness'),
        scales: { ...generationScale, walks: { range: (_u, _min, max) => [0, Math.max(4, max)] } },
        legend: { live: false },
        cursor: { drag: { x: false, y: false } },
        axes: [
          { ...axis, label: t('generation'), labelSize: 18, size: 36 },
          { ...axis, size: 56 },
          { ...axis, scale: 'walks', side: 1, grid: { show: false }, size: 40, stroke: DIVERSITY },
        ],
        series: [
          { label: t('generation') },
          { label: t('best'), stroke: BEST, width: 2, points: { show: true, size: 4 } },
          { label: t('mean'), stroke: MEAN, width: 1.5, dash: [5, 4] },
          { label: t('diversity'), scale: 'walks', stroke: DIVERSITY, width: 1.5, points: { show: false } },
        ],
      },
      [this.generations, this.best, this.mean, this.archived],
      this.fitnessEl,
    );
    this.step = new uPlot(
      {
        width,
        height,
        title: `${t('bestStepLength')} (${t('metres')})`,
        scales: { ...generationScale, y: { range: (_u, min, max) => [Math.min(0, min), Math.max(1, max)] } },
        legend: { live: false },
        cursor: { drag: { x: false, y: false } },
        axes: [
          { ...axis, label: t('generation'), labelSize: 18, size: 36 },
          { ...axis, size: 56 },
        ],
        series: [
          { label: t('generation') },
          { label: t('bestStepLength'), stroke: STEP, width: 2, points: { show: true, size: 4 } },
          { label: t('target'), stroke: TARGET, width: 1.5, dash: [6, 4] },
        ],
      },
      [this.generations, this.stepLength, this.target],
      this.stepEl,
    );
    // The first draw with data (paths, tick text) is by far the slowest: do it now, at load,
    // with a placeholder point, and show the real (possibly empty) data a moment later.
    const warm = [[1, 2], [0, 1], [0, 1]] as uPlot.AlignedData;
    this.fitness.setData([[1, 2], [0, 1], [0, 1], [0, 1]]);
    this.step.setData(warm);
    window.setTimeout(() => {
      this.fitness?.setData([this.generations, this.best, this.mean, this.archived]);
      this.step?.setData([this.generations, this.stepLength, this.target]);
    }, 30);
    this.fixHeights();
  }

  /**
   * Pins each panel's height to what it has now and lets CSS contain it, so redrawing a chart
   * every generation never relayouts the rest of the page.
   */
  private fixHeights(): void {
    for (const el of [this.fitnessEl, this.stepEl]) {
      el.classList.remove('sized');
      el.style.height = '';
    }
    // uPlot applies a new size in a microtask; measure once it has, before the next paint.
    cancelAnimationFrame(this.heightFrame);
    this.heightFrame = requestAnimationFrame(() => {
      for (const el of [this.fitnessEl, this.stepEl]) {
        el.style.height = `${Math.ceil(el.getBoundingClientRect().height)}px`;
        el.classList.add('sized');
      }
    });
  }

  /**
   * Redraws soon, once however many points arrived meanwhile. The two panels draw in separate
   * frames, at most a few times a second: under software rendering a uPlot draw plus handing
   * its canvas to the compositor takes tens of milliseconds, and no main-thread task may be long.
   */
  private update(): void {
    this.version++;
    this.queueRedraw();
  }

  private queueRedraw(): void {
    if (this.redrawFrame) return;
    const wait = Math.max(0, this.lastRedraw + MIN_REDRAW_MS - performance.now());
    let drawn = 0;
    const drawStep = (): void => {
      this.step?.setData([this.generations, this.stepLength, this.target]);
      this.redrawFrame = 0;
      // Points that arrived after the fitness panel drew: go round once more.
      if (this.version !== drawn) this.queueRedraw();
    };
    const drawFitness = (): void => {
      drawn = this.version;
      this.lastRedraw = performance.now();
      this.fitness?.setData([this.generations, this.best, this.mean, this.archived]);
      this.redrawFrame = requestAnimationFrame(drawStep);
    };
    this.redrawFrame = window.setTimeout(() => {
      this.redrawFrame = requestAnimationFrame(drawFitness);
    }, wait);
  }

  private resize(): void {
    const size = this.size();
    // Only a change of width matters: resizing a uPlot reallocates its canvases, which is slow,
    // and the container's height changes with the charts themselves.
    if (size.width === this.width) return;
    this.width = size.width;
    this.fitness?.setSize(size);
    this.step?.setSize(size);
    this.fixHeights();
  }

  dispose(): void {
    cancelAnimationFrame(this.redrawFrame);
    clearTimeout(this.redrawFrame);
    this.resizeObserver.disconnect();
    this.fitness?.destroy();
    this.step?.destroy();
  }
}
