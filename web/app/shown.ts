// The gait on show and where it came from: a run's best, a gallery or paper walk, a saved gait
// or a link. One place shows a gait (one 20 s replay gives the view's frames, its footprints,
// the gait cycle, the strip and every measure; the 10 s trial its fitness) and remembers its
// origin, which "Save gait" saves and Export exports.
import { CycleChart, type CycleStatus } from '../chart/page/cycle-chart';
import { kernelFacts, metricsAt, type GaitMetrics } from '../lib/kernel-facts';
import type { GenerationEvent } from '../evolve/page/run-controller';
import { service } from '../evolve/page/service';
import type { Settings } from '../evolve/shared/settings';
import { errorMessage } from '../lib/errors';
import { t } from '../lib/i18n';
import { footprintCounts, footprintsOf } from '../walker/shared/footprints';
import { StripCard, type StripStatus } from '../walker/page/strip';
import { WalkerView } from '../walker/page/walker-view';
import { SHOWN_GAIT_EVENT, type ShownGait } from '../store/saved-gaits';
import type { Messages } from './messages';

/** The view replays the shown gait at this frame rate, for the kernel's replay seconds (the
 *  replay its measures, footprints and gait cycle come from: `sanwalk replay`'s default). */
export const VIEW_FPS = 60;

/** What tests read on `window.__sanwalkShown`: the gait the view and the metrics show, its 20 s
 *  replay's metrics (what `sanwalk replay CODE --step TARGET` prints), its 10 s trial's, the
 *  kernel's landings of that replay, and the gait cycle on show. */
export interface ShownStatus {
  readonly code: string;
  readonly target: number;
  readonly replay: Readonly<GaitMetrics> | null;
  readonly trial: Readonly<GaitMetrics> | null;
  /** The kernel's landings of the replay: steps and faults (what the footprints are made of). */
  readonly landings: { readonly steps: number; readonly faults: number };
  readonly cycle: CycleStatus;
  /** The stick-figure strip of one stride (the kernel's SVG) on show. */
  readonly strip: StripStatus;
  /** The 3D view: starting, shown, or unavailable (no WebGL: a note says so in its place). */
  readonly view: 'starting' | 'shown' | 'unavailable';
}

/** The shown gait's numbers: its 20 s replay (every measure) and its 10 s trial (fitness). */
export interface ShownWalk {
  code: string;
  target: number;
  replay: GaitMetrics;
  trial: GaitMetrics;
  landings: { steps: number; faults: number };
  walks: boolean;
}

export class GaitOnShow {
  view: WalkerView | null = null;
  /** A shared link failed to load: no walk is on its way from it (the view says so once made). */
  private linkFailed = false;
  viewState: ShownStatus['view'] = 'starting';
  /** Resolves once the view started or could not. */
  readonly viewSettled: Promise<void>;
  readonly cycleChart: CycleChart;
  readonly strip: StripCard;
  /** The walk on show, once simulated. */
  walk: ShownWalk | null = null;
  /** The gait on show with where it came from: what "Save gait" saves. */
  origin: ShownGait | null = null;
  /** The genome on show and the step length it is measured at: what Export exports. */
  exported: { genome: Uint8Array; target: number } | null = null;
  /** A link's gait before its walk is simulated: its replay metrics come with the link. */
  shared: { code: string; metrics: GaitMetrics } | null = null;
  /** The fitness of the run's best on show; Infinity while a gait from elsewhere is pinned. */
  private best = -Infinity;
  private request = 0;
  /** Told the genome of each walk that goes on show, and null when none is (the network view). */
  private readonly showListeners = new Set<(genome: Uint8Array | null) => void>();
  private pending: { frames: Float64Array; steps: Float64Array; title: string } | null = null;

  constructor(
    viewHost: HTMLElement,
    cycleHost: HTMLElement,
    private readonly messages: Messages,
    /** The walk on show changed (the metrics redraw). */
    private readonly changed: () => void,
  ) {
    this.cycleChart = new CycleChart(cycleHost);
    this.strip = new StripCard(cycleHost);
    this.viewSettled = WalkerView.create(viewHost).then(
      (v) => {
        this.view = v;
        this.viewState = 'shown';
        if (this.linkFailed) v.linkPending = false;
        v.onPlayback((p) => this.cycleChart.cursor(p.phase));
        const p = this.pending;
        if (p) v.show(p.frames, VIEW_FPS, p.steps, p.title);
      },
      (error: unknown) => {
        this.viewState = 'unavailable';
        messages.show(t('errorWebgl', { message: errorMessage(error) }));
        noViewNote(viewHost);
      },
    );
  }

  /** The page's shared link could not be opened: the view no longer says its walk is loading. */
  linkFailedToLoad(): void {
    this.linkFailed = true;
    if (this.view) this.view.linkPending = false;
  }

  /** Forgets the shown walk's numbers (a new run, Reset, another gait coming); a run's next best
   *  shows again. */
  clear(): void {
    this.request++;
    this.walk = null;
    this.best = -Infinity;
    this.cycleChart.show(null);
    void this.strip.show(null);
    for (const l of this.showListeners) l(null);
  }

  /** Calls `listener` with the genome of each walk put on show, and null when one is cleared. */
  onShow(listener: (genome: Uint8Array | null) => void): void {
    this.showListeners.add(listener);
  }

  /** A run (restored or new) is on show again: its next best shows. */
  followRun(): void {
    this.best = -Infinity;
  }

  /** Whether a generation's best replaces the gait on show: only a better one, and at the end the
   *  run's result (the kernel's pick: a walk that stays up, maybe not the fittest), unless a gait
   *  from elsewhere was chosen meanwhile. */
  takesBest(event: GenerationEvent): boolean {
    const result = event.checkpoint === null && this.best !== Infinity && event.bestCode !== this.origin?.code;
    if (!(event.best > this.best || result)) return false;
    this.best = event.best;
    return true;
  }

  /** Shows a run's best of generation `event.generation`. */
  showBest(event: GenerationEvent, settings: Settings | null, fallbackTarget: number): void {
    const title = t('fromGeneration', { g: event.generation + 1 });
    const s = settings;
    this.setOrigin(s && { code: event.bestCode, metrics: event.bestMetricsRaw, target: s.target, seed: s.seed, pop: s.population, gens: s.generations, generation: event.generation });
    this.show(event.bestGenome, title, s?.target ?? fallbackTarget).catch((e: unknown) => this.messages.error(e));
  }

  /** Shows a gait from elsewhere (the gallery, paper mode, a saved gait, a link): it stays until a
   *  new run starts. */
  async showPinned(genome: Uint8Array, code: string, title: string, target: number): Promise<void> {
    this.best = Infinity;
    this.setOrigin({ code, metrics: null, target, seed: 0, pop: 0, gens: 0, generation: -1 });
    await this.show(genome, title, target);
  }

  /** Shows a restored run's best (generation `generation` - 1 of the run `settings`). */
  async showRestored(genome: Uint8Array, code: string, settings: Settings, generation: number): Promise<void> {
    this.setOrigin({ code, metrics: null, target: settings.target, seed: settings.seed, pop: settings.population, gens: settings.generations, generation: generation - 1 });
    await this.show(genome, t('fromGeneration', { g: generation }), settings.target);
  }

  status(): ShownStatus {
    const w = this.walk;
    return Object.freeze({
      code: w?.code ?? '',
      target: w?.target ?? 0,
      replay: w ? Object.freeze({ ...w.replay }) : null,
      trial: w ? Object.freeze({ ...w.trial }) : null,
      landings: Object.freeze({ ...(w?.landings ?? { steps: 0, faults: 0 }) }),
      cycle: this.cycleChart.status(),
      strip: this.strip.status(),
      view: this.viewState,
    });
  }

  /** The gait on show changed: the Save button follows (a gait from a link or the gallery too). */
  private setOrigin(g: ShownGait | null): void {
    this.origin = g;
    window.dispatchEvent(new Event(SHOWN_GAIT_EVENT));
  }

  private async show(genome: Uint8Array, title: string, target: number): Promise<void> {
    const request = ++this.request;
    // The kernel's service instance, not a pool worker: the view never queues behind a generation.
    const kernel = await service();
    const facts = kernelFacts();
    const walk = await kernel.walk(genome.slice(), target, facts.replaySeconds, VIEW_FPS, facts.evaluationSeconds);
    const named = (raw: Float64Array): GaitMetrics => metricsAt(raw, 0, raw.length, (c) => facts.exclusionReasons[c] ?? '');
    const [replay, trial, code, walks] = [named(walk.replay), named(walk.trial), await kernel.encodeCode(genome.slice()), await kernel.walks(genome.slice(), target)];
    // A newer best may have arrived while this one was simulated: show only the latest.
    if (request !== this.request) return;
    this.exported = { genome: genome.slice(), target };
    this.walk = { code, target, replay, trial, landings: footprintCounts(footprintsOf(walk.steps)), walks };
    this.cycleChart.show(walk.cycle);
    void this.strip.show({ genome, target, title, code });
    this.changed();
    for (const l of this.showListeners) l(genome);
    if (this.view) this.view.show(walk.frames, VIEW_FPS, walk.steps, title);
    else this.pending = { frames: walk.frames, steps: walk.steps, title };
  }
}

/** In place of the view without WebGL (the message goes when a run starts; this stays). */
function noViewNote(viewHost: HTMLElement): void {
  const note = document.createElement('p');
  note.id = 'view-note';
  note.className = 'view-note';
  note.setAttribute('role', 'status');
  note.dataset.i18n = 'viewNoWebgl';
  note.textContent = t('viewNoWebgl');
  viewHost.append(note);
  viewHost.classList.add('view-unavailable');
}
