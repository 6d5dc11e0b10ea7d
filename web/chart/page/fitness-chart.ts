// The run's live charts on the page: best and mean fitness per generation (with the run's
// diversity, the different walks in its gait archive, on a small strip of its own), and the best
// individual's step length against the target. Titles, legends and the cursor's readout are
// page text; the panels are canvases drawn by the chart worker (chart-worker.ts) through
// OffscreenCanvas, or on the page where the browser has no OffscreenCanvas. The page only
// passes each generation's five numbers on.
import type * as Comlink from 'comlink';
import { el } from '../../lib/dom';
import { onLangChange, t } from '../../lib/i18n';
import { startCanvasView } from '../../lib/canvas-worker';
import { PANELS, panelHeight, type ChartLabels, type ChartPoint, type PanelName, type Readout } from '../shared/draw';
import type { ChartWorkerApi } from '../worker/chart-worker';
import type { ChartSize, ChartStatus, CursorMove } from '../shared/renderer';
import { errorMessage } from '../../lib/errors';
import { followWidth } from './follow-width';
import './chart.css';

export type { ChartPoint } from '../shared/draw';

/** The same calls whether the panels are drawn in the worker or on the page. */
interface ChartBackend {
  reset(target: number, capacity: number): unknown;
  push(points: ChartPoint[]): unknown;
  resize(size: ChartSize): unknown;
  setLabels(labels: ChartLabels): unknown;
  cursor(panel: PanelName, move: CursorMove | null): Promise<Readout | null> | Readout | null;
  status(): Promise<ChartStatus> | ChartStatus;
  png(): Promise<Blob>;
  dispose(): void;
}

function labels(): ChartLabels {
  return {
    generation: t('generation'),
    fitnessTitle: t('fitnessTrial'),
    stepTitle: `${t('bestStepLength')} (${t('metres')}, ${t('trial10')})`,
    best: t('best'),
    mean: t('mean'),
    diversity: t('diversity'),
    bestStepLength: t('bestStepLength'),
    target: t('target'),
  };
}

function workerBackend(api: Comlink.Remote<ChartWorkerApi>, stop: () => void): ChartBackend {
  return {
    reset: (target, capacity) => api.reset(target, capacity),
    push: (points) => api.push(points),
    resize: (s) => api.resize(s),
    setLabels: (l) => api.setLabels(l),
    cursor: (panel, move) => api.cursor(panel, move),
    status: () => api.status(),
    png: () => api.png(),
    dispose: stop,
  };
}

async function pageBackend(canvases: HTMLCanvasElement[], size: ChartSize): Promise<ChartBackend> {
  const { ChartRenderer } = await import('../shared/renderer');
  const [fitness, step] = canvases as [HTMLCanvasElement, HTMLCanvasElement];
  const fctx = fitness.getContext('2d');
  const sctx = step.getContext('2d');
  if (!fctx || !sctx) throw new Error('this browser gives no 2D canvas for the chart');
  const chart = new ChartRenderer({ fitness: { canvas: fitness, ctx: fctx }, step: { canvas: step, ctx: sctx } }, size, labels());
  return {
    reset: (target, capacity) => chart.reset(target, capacity),
    push: (points) => chart.push(points),
    resize: (s) => chart.resize(s),
    setLabels: (l) => chart.setLabels(l),
    cursor: (panel, move) => chart.cursor(panel, move),
    status: () => chart.status(),
    png: () => {
      const canvas = chart.picture((w, h) => Object.assign(document.createElement('canvas'), { width: w, height: h })) as HTMLCanvasElement;
      return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the chart could not be encoded'))), 'image/png'));
    },
    dispose: () => undefined,
  };
}

interface Panel {
  name: PanelName;
  root: HTMLElement;
  title: HTMLElement;
  readout: HTMLElement;
  canvas: HTMLCanvasElement;
  legend: HTMLElement;
}

export class FitnessChart {
  private readonly panels: Panel[];
  private backend: ChartBackend | null = null;
  /** Why the chart could not start, once that is known ('' while it starts or once it has). */
  private failure = '';
  private readonly ready: Promise<ChartBackend | null>;
  /** Points not yet passed on: sent together once per task, however many arrived. */
  private pending: ChartPoint[] = [];
  private flushQueued = false;
  private readonly stopFollowing: () => void;
  private cursorFrame = 0;
  private cursorAt: { panel: Panel; move: CursorMove | null } | null = null;
  private readonly cursorListeners = new Set<(generation: number | null) => void>();

  constructor(private readonly container: HTMLElement) {
    this.panels = (['fitness', 'step'] as const).map((name) => this.makePanel(name));
    container.append(...this.panels.map((p) => p.root));
    this.relabel();
    const size = this.size();
    this.ready = this.start(size);
    this.stopFollowing = followWidth(
      container,
      () => this.size(),
      (s) => {
        this.place(s);
        void this.ready.then((b) => b?.resize(s));
      },
    );
    onLangChange(() => {
      this.relabel();
      void this.ready.then((b) => b?.setLabels(labels()));
    });
  }

  /** Forgets all points; the target line is drawn at this step length. `capacity`: the run's
   *  generations, so the chart makes room for them once. */
  reset(targetStep: number, capacity = 0): void {
    this.pending = [];
    // A chart that could not start keeps saying why.
    if (!this.failure) for (const p of this.panels) p.readout.textContent = '';
    void this.ready.then((b) => b?.reset(targetStep, capacity));
  }

  push(point: ChartPoint): void {
    this.pending.push({ generation: point.generation, best: point.best, mean: point.mean, stepLength: point.stepLength, archived: point.archived ?? 0 });
    if (this.flushQueued) return;
    this.flushQueued = true;
    // Points that arrive together (a restored run's history) go over in one message.
    setTimeout(() => {
      this.flushQueued = false;
      const points = this.pending;
      this.pending = [];
      if (points.length > 0) void this.ready.then((b) => b?.push(points));
    }, 0);
  }

  /** How often the panels were drawn, with how many points, and their layout; null if the chart failed. */
  async drawn(): Promise<ChartStatus | null> {
    const b = await this.ready;
    return b ? b.status() : null;
  }

  /** Both panels with their titles and legends as one PNG. */
  async png(): Promise<Blob> {
    const b = await this.ready;
    if (!b) throw new Error(this.failure || t('exportNoChart'));
    return b.png();
  }

  dispose(): void {
    this.stopFollowing();
    cancelAnimationFrame(this.cursorFrame);
    void this.ready.then((b) => b?.dispose());
  }

  private makePanel(name: PanelName): Panel {
    const root = el('div', `chart-panel chart-${name}`);
    const head = el('div', 'chart-head', root);
    const title = el('h3', 'chart-title', head);
    const readout = el('p', 'chart-readout', head);
    // Read out as the arrow keys move the cursor.
    readout.setAttribute('aria-live', 'polite');
    const canvas = el('canvas', 'chart-canvas', root);
    canvas.setAttribute('role', 'img');
    const legend = el('ul', 'chart-legend', root);
    const panel: Panel = { name, root, title, readout, canvas, legend };
    this.listen(panel);
    return panel;
  }

  /** The cursor follows the pointer over the panel's canvas (a tap, on a touch screen), or the
   *  arrow keys once the canvas has focus: left and right by a generation, with Shift by ten,
   *  Home and End to the ends, Escape away. */
  private listen(panel: Panel): void {
    const c = panel.canvas;
    c.tabIndex = 0;
    c.addEventListener('pointermove', (e) => this.moveCursor(panel, { x: e.offsetX }));
    c.addEventListener('pointerdown', (e) => this.moveCursor(panel, { x: e.offsetX }));
    c.addEventListener('pointerleave', () => this.moveCursor(panel, null));
    c.addEventListener('blur', () => this.moveCursor(panel, null));
    c.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 10 : 1;
      const moves: Record<string, CursorMove | null> = {
        ArrowLeft: { by: -step },
        ArrowRight: { by: step },
        Home: { to: 'first' },
        End: { to: 'last' },
        Escape: null,
      };
      if (!(e.key in moves)) return;
      e.preventDefault();
      this.moveCursor(panel, moves[e.key]!);
    });
  }

  /** The canvases' size on the page (their pixels are the renderer's to set). */
  private place(size: ChartSize): void {
    for (const p of this.panels) {
      p.canvas.style.width = `${size.width}px`;
      p.canvas.style.height = `${panelHeight(p.name, size.height)}px`;
    }
  }

  private relabel(): void {
    const words = labels();
    for (const p of this.panels) {
      const spec = PANELS[p.name];
      p.title.textContent = words[spec.title];
      p.canvas.setAttribute('aria-label', `${words[spec.title]}: ${spec.series.map((s) => words[s.label]).join(', ')} / ${words.generation}`);
      p.legend.replaceChildren(
        ...spec.series
          .filter((s) => !s.strip)
          .map((s) => {
            const li = el('li', '');
            el('span', `chart-swatch chart-swatch-${s.key}`, li);
            li.append(words[s.label]);
            return li;
          }),
      );
    }
  }

  private size(): ChartSize {
    const width = Math.max(200, Math.floor(this.container.clientWidth));
    return { width, height: width < 500 ? 150 : 170, pixelRatio: devicePixelRatio || 1 };
  }

  private async start(size: ChartSize): Promise<ChartBackend | null> {
    this.place(size);
    try {
      this.backend = await startCanvasView<ChartWorkerApi, ChartBackend>({
        what: 'chart',
        canvases: this.panels.map((p) => p.canvas),
        width: size.width,
        height: size.height,
        worker: () => new Worker(new URL('../worker/chart-worker.ts', import.meta.url), { type: 'module', name: 'sanwalk-chart' }),
        rest: [labels()],
        inWorker: workerBackend,
        onPage: (canvases) => pageBackend(canvases, size),
        // The worker could not start: draw on the page, on fresh canvases (these were handed over).
        fallBack: (fresh) =>
          this.panels.forEach((p, i) => {
            p.canvas = fresh[i]!;
            this.listen(p);
          }),
      });
      return this.backend;
    } catch (error) {
      this.failure = errorMessage(error);
      for (const p of this.panels) p.readout.textContent = this.failure;
      return null;
    }
  }

  /** Moves the cursor and reads the values there, once a frame however often it is asked. */
  private moveCursor(panel: Panel, move: CursorMove | null): void {
    this.cursorAt = { panel, move };
    if (this.cursorFrame) return;
    this.cursorFrame = requestAnimationFrame(() => {
      this.cursorFrame = 0;
      const at = this.cursorAt;
      const b = this.backend;
      if (!at || !b) return;
      void Promise.resolve(b.cursor(at.panel.name, at.move)).then((r) => this.showReadout(at.panel, r));
    });
  }

  /** Tells `listener` the generation under the cursor (from 1) as it moves, null when it leaves:
   *  the population view follows it. */
  onCursor(listener: (generation: number | null) => void): void {
    this.cursorListeners.add(listener);
  }

  private showReadout(panel: Panel, r: Readout | null): void {
    for (const l of this.cursorListeners) l(r ? r.generation : null);
    for (const p of this.panels) if (p !== panel) p.readout.textContent = '';
    if (!r) {
      panel.readout.textContent = '';
      return;
    }
    const words = labels();
    const digits = (label: keyof ChartLabels): number => (label === 'diversity' ? 0 : 3);
    panel.readout.textContent = [`${words.generation} ${r.generation}`, ...r.values.map((v) => `${words[v.label]} ${v.value.toFixed(digits(v.label))}`)].join(' · ');
  }
}
