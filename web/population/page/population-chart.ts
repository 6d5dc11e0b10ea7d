// The population view on the page (selection seen working): each generation's
// individuals as dots, step length against fitness, coloured by what became of them in their
// trial, elites and the person's picks marked. The kernel says each one's fate (`population` on
// the service instance); the dots are drawn by the population worker through OffscreenCanvas (on
// the page where there is none), so the main thread only copies a generation's two numbers per
// individual and posts them. The fitness chart's cursor steps it through generations.
import * as Comlink from 'comlink';
import { Metric } from '../../lib/kernel-facts';
import { service } from '../../evolve/page/service';
import { el } from '../../lib/dom';
import { errorMessage } from '../../lib/errors';
import { onLangChange, t } from '../../lib/i18n';
import { startCanvasView } from '../../lib/canvas-worker';
import { whenNear } from '../../lib/when-near';
import { followWidth } from '../../chart/page/follow-width';
import { FATE_COLORS, FATE_COUNT, FATE_KEYS, FATE_SHAPES, shapePath } from '../../lib/fates';
import type { PopulationGeneration, PopulationLabels, PopulationMarks } from '../shared/population-draw';
import type { ChartSize } from '../../chart/shared/drawing';
import type { PopulationStatus } from '../shared/population-renderer';
import type { PopulationWorkerApi } from '../worker/population-worker';
import './population.css';

interface Backend {
  reset(target: number): unknown;
  push(g: PopulationGeneration): Promise<PopulationStatus> | PopulationStatus;
  show(generation: number): Promise<PopulationStatus> | PopulationStatus;
  mark(marks: PopulationMarks | null): Promise<PopulationStatus> | PopulationStatus;
  resize(size: ChartSize): unknown;
  setLabels(labels: PopulationLabels): unknown;
}

function labels(): PopulationLabels {
  return { x: t('populationAxisX'), y: t('populationAxisY'), target: t('target'), empty: t('populationEmpty') };
}

function workerBackend(api: Comlink.Remote<PopulationWorkerApi>): Backend {
  return {
    reset: (target) => api.reset(target),
    push: (g) => api.push(Comlink.transfer(g, [g.xy.buffer as ArrayBuffer, g.fates.buffer as ArrayBuffer])),
    show: (generation) => api.show(generation),
    mark: (marks) => api.mark(marks),
    resize: (s) => api.resize(s),
    setLabels: (l) => api.setLabels(l),
  };
}

async function pageBackend(canvas: HTMLCanvasElement, size: ChartSize): Promise<Backend> {
  const { PopulationRenderer } = await import('../shared/population-renderer');
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('this browser gives no 2D canvas for the population view');
  const view = new PopulationRenderer(canvas, ctx, size, labels());
  return view;
}

export class PopulationChart {
  readonly root: HTMLElement;
  private canvas: HTMLCanvasElement;
  private readonly title: HTMLElement;
  private readonly hint: HTMLElement;
  private readonly legend: HTMLElement;
  private readonly ready: Promise<Backend | null>;
  /** Starts the view's worker: once the card nears the viewport or is given a generation. */
  private readonly needed: { near: Promise<void>; now: () => void };
  private current: PopulationStatus = { generation: 0, generations: 0, individuals: 0, counts: new Array<number>(FATE_COUNT).fill(0), elites: 0, picks: 0, draws: 0 };
  private failure = '';
  /** Generations pushed and not yet in the view: they go in order, one request at a time. */
  private queue: Promise<unknown> = Promise.resolve();
  private runId = 0;

  constructor(parent: HTMLElement) {
    this.root = el('section', 'population-card', parent);
    this.root.id = 'population';
    this.title = el('h3', 'population-title', this.root);
    this.canvas = el('canvas', 'population-canvas', this.root);
    this.canvas.setAttribute('role', 'img');
    this.legend = el('ul', 'population-legend', this.root);
    this.hint = el('p', 'population-hint', this.root);
    this.place(this.size());
    this.needed = whenNear(this.root);
    this.ready = this.needed.near.then(() => this.start(this.size()));
    this.relabel();
    onLangChange(() => {
      this.relabel();
      void this.ready.then((b) => b?.setLabels(labels()));
    });
    followWidth(
      this.root,
      () => this.size(),
      (s) => {
        this.place(s);
        void this.ready.then((b) => b?.resize(s));
      },
    );
  }

  /** A new run at `target`: no generations yet. */
  reset(target: number): void {
    this.runId++;
    this.current = { ...this.current, generation: 0, generations: 0, individuals: 0, counts: new Array<number>(FATE_COUNT).fill(0), elites: 0, picks: 0 };
    this.queue = this.queue.then(() => this.ready.then((b) => b?.reset(target)));
    this.relabel();
  }

  /** Generation `generation` (from 0) of `size` individuals evaluated: their `metrics` (the
   *  kernel's, in population order); its first `picks` individuals are the person's picks. */
  push(generation: number, metrics: Float64Array, size: number, target: number, picks: number): void {
    const run = this.runId;
    const stride = size > 0 ? metrics.length / size : 0;
    const xy = new Float32Array(2 * size);
    for (let i = 0; i < size; i++) {
      xy[2 * i] = metrics[i * stride + Metric.stepLength]!;
      xy[2 * i + 1] = metrics[i * stride + Metric.fitness]!;
    }
    const copy = metrics.slice();
    this.needed.now();
    this.queue = this.queue
      .then(async () => {
        const [{ fates, elites }, backend] = await Promise.all([(await service()).population(copy, target, size), this.ready]);
        if (!backend || run !== this.runId) return;
        // Generation 0 is random: no elites yet; a generation bred from picks leads with them.
        const g: PopulationGeneration = { generation: generation + 1, xy, fates, elites: generation === 0 ? 0 : Math.max(elites, picks), picks };
        this.show(await backend.push(g));
      })
      .catch((error: unknown) => {
        this.failure = errorMessage(error);
        this.relabel();
      });
  }

  /** Shows generation `generation` (from 1; the fitness chart's cursor), or the latest (null). */
  follow(generation: number | null): void {
    this.needed.now();
    this.queue = this.queue.then(async () => {
      const b = await this.ready;
      if (b) this.show(await b.show(generation ?? 0));
    });
  }

  /** Marks a child's tournaments' entrants and parents on their generation, which goes on show
   *  (a lesson's look at one breeding); null takes the marks away. */
  mark(marks: PopulationMarks | null): void {
    this.queue = this.queue.then(async () => {
      const b = await this.ready;
      if (b) this.show(await b.mark(marks));
    });
  }

  /** What tests read: the generation on show and its counts by fate. */
  status(): PopulationStatus {
    return this.current;
  }

  private show(s: PopulationStatus): void {
    this.current = s;
    this.relabel();
  }

  private relabel(): void {
    const s = this.current;
    this.title.textContent = s.generation > 0 ? `${t('populationTitle')} · ${t('populationOf', { g: s.generation, n: s.individuals })}` : t('populationTitle');
    const c = s.counts;
    this.canvas.setAttribute(
      'aria-label',
      s.generation > 0 ? t('populationLabel', { g: s.generation, walks: c[0] ?? 0, notYet: c[1] ?? 0, fell: c[2] ?? 0, knee: c[3] ?? 0, sank: c[4] ?? 0, broke: c[5] ?? 0 }) : t('populationEmpty'),
    );
    const items = FATE_KEYS.map((key, fate) => {
      const li = el('li', '');
      li.dataset.fate = String(fate);
      li.append(fateMarker(fate));
      li.append(s.generation > 0 ? t('fateCount', { fate: t(key), n: c[fate] ?? 0 }) : t(key));
      return li;
    });
    const elites = el('li', '');
    el('span', 'population-swatch population-elite', elites);
    elites.append(t('populationElites'));
    const picks = el('li', '');
    el('span', 'population-swatch population-pick', picks);
    picks.append(t('populationPicks'));
    this.legend.replaceChildren(...items, elites, picks);
    this.hint.textContent = this.failure ? t('errorGeneric', { message: this.failure }) : t('populationHint');
  }

  private size(): ChartSize {
    const width = Math.max(200, Math.floor(this.root.clientWidth || 320));
    return { width, height: width < 500 ? 190 : 230, pixelRatio: devicePixelRatio || 1 };
  }

  private place(size: ChartSize): void {
    this.canvas.style.width = `${size.width}px`;
    this.canvas.style.height = `${size.height}px`;
  }

  private async start(size: ChartSize): Promise<Backend | null> {
    try {
      return await startCanvasView<PopulationWorkerApi, Backend>({
        what: 'population',
        canvases: [this.canvas],
        width: size.width,
        height: size.height,
        worker: () => new Worker(new URL('../worker/population-worker.ts', import.meta.url), { type: 'module', name: 'sanwalk-population' }),
        rest: [labels()],
        inWorker: (api) => workerBackend(api),
        onPage: ([canvas]) => pageBackend(canvas!, size),
        fallBack: ([fresh]) => (this.canvas = fresh!),
      });
    } catch (error) {
      this.failure = errorMessage(error);
      this.relabel();
      return null;
    }
  }
}

const SVG = 'http://www.w3.org/2000/svg';

/** A fate's marker in the legend: its shape in its colour, as the dots are drawn. */
function fateMarker(fate: number): SVGSVGElement {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('class', 'population-marker');
  svg.setAttribute('viewBox', '0 0 12 12');
  svg.setAttribute('width', '12');
  svg.setAttribute('height', '12');
  svg.setAttribute('aria-hidden', 'true');
  const shape = FATE_SHAPES[fate]!;
  svg.dataset.shape = shape;
  const path = document.createElementNS(SVG, 'path');
  path.setAttribute('d', shapePath(shape, 6, 6, 5));
  const color = FATE_COLORS[fate]!;
  if (shape === 'ring') {
    path.setAttribute('fill', 'none');
    path.setAttribute('stroke', color);
    path.setAttribute('stroke-width', '1.8');
  } else path.setAttribute('fill', color);
  svg.append(path);
  return svg;
}
