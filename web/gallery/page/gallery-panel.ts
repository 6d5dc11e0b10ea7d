// The gallery card: the run's distinct walks at the target step length walking side by side
// in one view, each with its features, to pick from [paper 5: in the end a person looks and
// picks]. A walk can be viewed large (it becomes the main view's gait, so Save and Export act
// on it), shared by link, or copied as a genome code. Filled when a run pauses or ends.
import type { RunController, RunState } from '../../evolve/page/run-controller';
import { onLangChange, reasonText, t, type MessageKey } from '../../lib/i18n';
import { service } from '../../evolve/page/service';
import { GALLERY_MAX, galleryOf, type GalleryEntry } from './archive';
import type { LineupView } from './lineup-view';
import { doneGallery, type DoneGalleryItem, type RunOfGallery } from './links';
import { openLineup, showWalks } from './lineup-show';
import { el } from '../../lib/dom';
import { renderMeasures } from '../../walker/page/measures';
import { errorMessage } from '../../lib/errors';
import { copyText } from '../../lib/clipboard';
import { MAX_FAVOURITES } from '../../evolve/page/picks';
import { kernelFacts, kernelFactsKnown } from '../../lib/kernel-facts';
import './gallery.css';

/** The lineup replays each walk for this long, at this frame rate (loops on its own length). */

export interface GalleryHooks {
  controller: RunController;
  /** Settings of the run the gallery belongs to (for links), or null. */
  run(): RunOfGallery | null;
  /** The share URL of one walk of the run `run` (web/share's link, handed in by the app). */
  walkLink(code: string, run: RunOfGallery | null): string;
  /** Shows a genome (with its code) in the main view, titled. */
  showLarge(genome: Uint8Array, title: string, code: string): Promise<void>;
  message(text: string): void;
  /** Draws a walk's `gaitCycle()` on a canvas (the chart's drawing, handed in by the app). */
  drawCycle?(canvas: HTMLCanvasElement, cycle: Float64Array, label: string): void;
}

/** The lineup's orders: by the GA's fitness (the gallery's own), human-likeness (RMS from the
 *  normal curves, lowest first), cadence and swing knee peak (highest first). */
export type GallerySort = 'fitness' | 'human' | 'cadence' | 'kneePeak';
const SORTS: Record<GallerySort, { label: MessageKey; key: (e: GalleryEntry) => number }> = {
  fitness: { label: 'sortFitness', key: (e) => -e.metrics.fitness },
  human: { label: 'sortHuman', key: (e) => e.replay.humanRms },
  cadence: { label: 'sortCadence', key: (e) => -e.replay.cadence },
  kneePeak: { label: 'sortKneePeak', key: (e) => -e.replay.swingKneePeak },
};

type GalleryState = 'empty' | 'loading' | 'shown' | 'none' | 'error';

/** What tests read on `window.__sanwalkGallery`. */
export interface GalleryStatus {
  readonly state: GalleryState;
  readonly archived: number;
  readonly codes: readonly string[];
  readonly walks: readonly { cadence: number; kneeRange: number; stepLength: number }[];
  readonly picked: number;
  readonly error: string;
  /** A load (the archive's gallery and its lineup view) is under way: tests wait for it. */
  readonly busy: boolean;
  /** The cards' order (gallery ranks, 0-based) under the sort chosen. */
  readonly sort: GallerySort;
  readonly order: readonly number[];
  /** Ranks marked as favourites, and whether "Breed from these" can be pressed. */
  readonly favourites: readonly number[];
  readonly canBreed: boolean;
}

export class GalleryPanel {
  private readonly intro: HTMLElement;
  private readonly statusLine: HTMLElement;
  private readonly lineupBox: HTMLElement;
  private readonly list: HTMLElement;
  private lineup: Promise<LineupView | null> | null = null;
  private entries: GalleryEntry[] = [];
  private state: GalleryState = 'empty';
  /** Loads under way (status().busy). */
  private loading = 0;
  private error = '';
  private picked = -1;
  private request = 0;
  private entriesRun: RunOfGallery | null = null;
  /** The load in flight (or done). */
  private pending: Promise<void> = Promise.resolve();
  private sort: GallerySort = 'fitness';
  /** Favourites by gallery rank (at most MAX_FAVOURITES). */
  private readonly favourites = new Set<number>();
  private readonly breedButton: HTMLButtonElement;
  private readonly breedNote: HTMLElement;
  private readonly sortSelect: HTMLSelectElement;
  private readonly sortLabel: HTMLLabelElement;

  constructor(
    readonly root: HTMLElement,
    private readonly hooks: GalleryHooks,
  ) {
    const head = el('div', 'card-head', root);
    el('h2', '', head).dataset.key = 'galleryTitle';
    this.intro = el('p', 'gallery-intro', root);
    this.statusLine = el('p', 'gallery-status', root);
    this.statusLine.id = 'gallery-status';
    this.lineupBox = el('div', 'lineup', root);
    this.lineupBox.id = 'gallery-lineup';
    this.lineupBox.hidden = true;
    // The lineup to choose from: sort it, mark favourites, breed the next generation from them.
    const tools = el('div', 'gallery-tools', root);
    this.sortLabel = el('label', '', tools);
    this.sortLabel.htmlFor = 'gallery-sort';
    this.sortSelect = el('select', '', tools);
    this.sortSelect.id = 'gallery-sort';
    this.sortSelect.addEventListener('change', () => {
      this.sort = this.sortSelect.value as GallerySort;
      this.render();
    });
    this.breedButton = el('button', 'primary', tools);
    this.breedButton.type = 'button';
    this.breedButton.id = 'gallery-breed';
    this.breedButton.addEventListener('click', () => this.breed());
    this.breedNote = el('p', 'gallery-breed-note', root);
    this.breedNote.id = 'gallery-breed-note';
    this.breedNote.setAttribute('aria-live', 'polite');
    this.breedButton.setAttribute('aria-describedby', this.breedNote.id);
    this.list = el('ol', 'gallery-list', root);
    this.list.id = 'gallery-list';
    hooks.controller.listen({ state: (s) => this.onState(s), generation: () => this.renderTools() });
    onLangChange(() => this.render());
    this.render();
    // Its code may come after the run paused or ended: the gallery of that run, as it would have been.
    const state = hooks.controller.state;
    if (state === 'paused' || state === 'done') this.onState(state);
  }

  status(): GalleryStatus {
    return Object.freeze({
      state: this.state,
      archived: this.hooks.controller.evolution?.archived ?? 0,
      codes: Object.freeze(this.entries.map((e) => e.code)),
      walks: Object.freeze(this.entries.map((e) => Object.freeze({ cadence: e.metrics.cadence, kneeRange: e.metrics.kneeRange, stepLength: e.metrics.stepLength }))),
      picked: this.picked,
      error: this.error,
      busy: this.loading > 0,
      sort: this.sort,
      order: Object.freeze(this.order()),
      favourites: Object.freeze([...this.favourites].sort((a, b) => a - b)),
      canBreed: this.canBreed(),
    });
  }

  /** The gallery's ranks in the order the cards show them (ties keep the gallery's order). */
  private order(): number[] {
    const key = SORTS[this.sort].key;
    return this.entries
      .map((e, i) => ({ i, k: key(e) }))
      .sort((a, b) => (Number.isFinite(a.k) ? a.k : Infinity) - (Number.isFinite(b.k) ? b.k : Infinity) || a.i - b.i)
      .map((x) => x.i);
  }

  /** Favourites can breed while a run goes on (running or paused) and once it has ended: at its
   *  last generation the run goes on past the end. */
  private canBreed(): boolean {
    return this.favourites.size > 0 && this.state === 'shown' && this.hooks.controller.pickGeneration !== null;
  }

  /** How many generations breeding now adds: the kernel's `moreGenerations()` when the pick is
   *  at the run's last generation (it goes on past the end), else 0. */
  private moreIfBred(): number {
    const c = this.hooks.controller;
    const k = c.pickGeneration;
    return k !== null && k === c.totalGenerations - 1 && kernelFactsKnown() ? kernelFacts().moreGenerations : 0;
  }

  /** Marks or unmarks a favourite (at most MAX_FAVOURITES). */
  private toggleFavourite(rank: number, on: boolean): void {
    if (on && !this.favourites.has(rank) && this.favourites.size >= MAX_FAVOURITES) {
      this.note(t('breedTooMany', { max: MAX_FAVOURITES }));
      this.render();
      return;
    }
    if (on) this.favourites.add(rank);
    else this.favourites.delete(rank);
    this.render();
  }

  /** Says something about breeding in the note under the tools (read out to screen readers). */
  private note(text: string): void {
    this.breedNote.textContent = text;
    this.breedNote.dataset.auto = '0';
  }

  /** "Breed from these": the favourites breed the run's next generation bred; a paused run goes on. */
  private breed(): void {
    if (!this.canBreed()) return;
    const ranks = [...this.favourites].sort((a, b) => a - b);
    const codes = ranks.map((r) => this.entries[r]!.code);
    const more = this.moreIfBred();
    try {
      const pick = this.hooks.controller.pick(codes);
      this.favourites.clear();
      // Shown from 1, as the page counts generations: favourites at K breed K + 1 (0-based).
      const bred = { generation: pick.generation + 2, n: codes.length };
      this.note(more > 0 ? t('breedDonePastEnd', { ...bred, more, total: pick.generation + 1 + more }) : t('breedDone', bred));
      this.render();
      if (this.hooks.controller.state === 'paused') this.hooks.controller.resume();
    } catch (error) {
      this.note(t('breedFailed', { message: errorMessage(error) }));
    }
  }

  private renderTools(): void {
    this.sortLabel.textContent = t('gallerySort');
    if (this.sortSelect.options.length === 0) for (const key of Object.keys(SORTS) as GallerySort[]) el('option', '', this.sortSelect).value = key;
    for (const o of this.sortSelect.options) o.textContent = t(SORTS[o.value as GallerySort].label);
    this.sortSelect.value = this.sort;
    this.sortSelect.disabled = this.state !== 'shown';
    // At the run's last generation (and once it has ended) breeding goes on past the end.
    const more = this.moreIfBred();
    this.breedButton.textContent = more > 0 ? t('breedFromTheseMore', { more }) : t('breedFromThese');
    this.breedButton.disabled = !this.canBreed();
    if (this.breedNote.dataset.auto !== '0') {
      const run = this.hooks.controller.state;
      this.breedNote.textContent =
        this.state !== 'shown'
          ? ''
          : run === 'done'
            ? t('breedHintDone', { max: MAX_FAVOURITES, more })
            : more > 0
              ? t('breedHintLast', { max: MAX_FAVOURITES, more })
              : t('breedHint', { max: MAX_FAVOURITES });
      this.breedNote.dataset.auto = '1';
    }
  }

  /** The gallery as `sanwalk:done` carries it, once the gallery being loaded is in. */
  async doneGallery(): Promise<DoneGalleryItem[]> {
    // Called from another 'done' listener, this panel's own listener may not have run yet:
    // the listeners run in one synchronous loop, so after one await it has.
    await null;
    await this.pending;
    return doneGallery(this.entries, (code) => this.hooks.walkLink(code, this.entriesRun));
  }

  private onState(state: RunState): void {
    const history = this.hooks.controller.historyLength;
    if (state === 'ready' || (state === 'running' && history === 0)) this.clear();
    else if (state === 'paused' || state === 'done') this.pending = this.load();
    this.renderTools();
  }

  private clear(): void {
    this.request++;
    this.favourites.clear();
    this.breedNote.dataset.auto = '1';
    this.entries = [];
    this.picked = -1;
    this.error = '';
    this.state = 'empty';
    this.lineupBox.hidden = true;
    this.render();
  }

  /** Asks the run's archive for its gallery and shows it. */
  async load(): Promise<void> {
    this.loading++;
    try {
      await this.loadOnce();
    } finally {
      this.loading--;
    }
  }

  private async loadOnce(): Promise<void> {
    const request = ++this.request;
    const run = this.hooks.controller.evolution;
    if (!run) {
      this.setState('empty');
      return;
    }
    this.setState('loading');
    try {
      const entries = await galleryOf(run, await service(), GALLERY_MAX);
      if (request !== this.request) return;
      // Favourites are of the walks shown: a new gallery's ranks are other walks.
      if (entries.map((e) => e.code).join() !== this.entries.map((e) => e.code).join()) this.favourites.clear();
      this.breedNote.dataset.auto = '1';
      this.entries = entries;
      this.entriesRun = this.hooks.run();
      this.picked = -1;
      if (entries.length === 0) {
        this.lineupBox.hidden = true;
        this.setState('none');
        return;
      }
      this.setState('shown');
      await this.showLineup(entries, request);
    } catch (error) {
      if (request === this.request) this.setState('error', errorMessage(error));
    }
  }

  private async showLineup(entries: GalleryEntry[], request: number): Promise<void> {
    this.lineupBox.hidden = false;
    this.lineup ??= openLineup(this.lineupBox, (m) => this.hooks.message(m));
    const labels = entries.map((_, i) => String(i + 1));
    await showWalks(
      this.lineup,
      entries.map((e) => e.genome),
      labels,
      () => request === this.request,
    );
  }

  private setState(state: GalleryState, error = ''): void {
    this.state = state;
    this.error = error;
    this.render();
  }

  private async viewLarge(i: number): Promise<void> {
    const entry = this.entries[i];
    if (!entry) return;
    await this.hooks.showLarge(entry.genome, t('galleryGait', { n: i + 1 }), entry.code);
    this.picked = i;
    void this.lineup?.then((v) => v?.pick(i));
    this.render();
    document.getElementById('view')?.scrollIntoView({ behavior: 'smooth', block: 'center' });
  }

  private async copy(text: string, button: HTMLButtonElement): Promise<void> {
    const ok = await copyText(text);
    if (!ok) {
      this.hooks.message(t('copyFailed', { text }));
      return;
    }
    const label = button.textContent;
    button.textContent = t('copied');
    setTimeout(() => (button.textContent = label), 1500);
  }

  private render(): void {
    for (const h of this.root.querySelectorAll<HTMLElement>('[data-key]')) h.textContent = t(h.dataset.key as MessageKey);
    this.intro.textContent = t('galleryIntro');
    const archived = this.hooks.controller.evolution?.archived ?? 0;
    const line: Record<GalleryState, string> = {
      empty: t('galleryEmpty'),
      loading: t('galleryLoading'),
      shown: t('galleryCount', { n: archived, shown: this.entries.length }),
      none: t('galleryNone'),
      error: t('galleryUnavailable', { message: this.error }),
    };
    this.statusLine.textContent = line[this.state];
    this.statusLine.classList.toggle('field-error', this.state === 'error');
    this.renderTools();
    this.list.replaceChildren();
    if (this.state !== 'shown') return;
    for (const i of this.order()) this.list.append(this.card(this.entries[i]!, i));
  }

  private card(entry: GalleryEntry, i: number): HTMLElement {
    // The card's numbers are the walk's 20 s replay (what its link and `sanwalk replay` show);
    // only fitness is the GA's 10 s trial, the archive's ranking.
    const m = entry.replay;
    const item = el('li', 'gallery-walk');
    item.classList.toggle('picked', i === this.picked);
    item.dataset.code = entry.code;
    item.dataset.rank = String(i);
    item.classList.toggle('favourite', this.favourites.has(i));
    el('h3', '', item).textContent = t('galleryWalk', { n: i + 1 });
    const fav = el('label', 'gallery-favourite', item);
    const box = el('input', '', fav) as HTMLInputElement;
    box.type = 'checkbox';
    box.checked = this.favourites.has(i);
    box.setAttribute('aria-label', t('favouriteLabel', { n: i + 1 }));
    box.addEventListener('change', () => this.toggleFavourite(i, box.checked));
    fav.append(t('favourite'));
    el('p', 'gallery-basis', item).textContent = t('galleryReplay');
    if (this.hooks.drawCycle) {
      const canvas = el('canvas', 'gallery-cycle', item) as HTMLCanvasElement;
      this.hooks.drawCycle(canvas, entry.cycle, t('galleryCycleLabel', { n: i + 1 }));
    }
    const dl = el('dl', 'gallery-features', item);
    const feature = (key: MessageKey, value: string, id: string): void => {
      const row = el('div', '', dl);
      row.dataset.measure = id;
      el('dt', '', row).textContent = t(key);
      el('dd', '', row).textContent = value;
    };
    feature('stepLengthShown', `${m.stepLength.toFixed(3)} m`, 'step-length');
    feature('steps', String(m.steps), 'steps');
    feature('cadence', `${m.cadence.toFixed(0)} ${t('perMinute')}`, 'cadence');
    feature('kneeRange', `${((m.kneeRange * 180) / Math.PI).toFixed(0)}°`, 'knee-range');
    const measures = el('dl', 'gallery-features gallery-measures', item);
    renderMeasures(measures, m);
    if (m.excluded) feature('outcome', `${t('excluded')}: ${reasonText(m.excludedReason)}`, 'outcome');
    const trial = el('dl', 'gallery-features', item);
    const row = el('div', '', trial);
    row.dataset.measure = 'fitness';
    el('dt', '', row).textContent = t('fitnessTrial');
    el('dd', '', row).textContent = entry.metrics.fitness.toFixed(3);
    const buttons = el('div', 'gallery-buttons', item);
    const large = el('button', 'gallery-large', buttons);
    large.type = 'button';
    large.textContent = i === this.picked ? t('viewingLarge') : t('viewLarge');
    large.addEventListener('click', () => void this.viewLarge(i).catch((e: unknown) => this.hooks.message(t('errorGeneric', { message: String(e) }))));
    const link = this.hooks.walkLink(entry.code, this.entriesRun);
    const share = el('button', 'gallery-link', buttons);
    share.type = 'button';
    share.textContent = t('copyLink');
    share.title = link;
    share.addEventListener('click', () => void this.copy(link, share));
    const code = el('button', 'gallery-code', buttons);
    code.type = 'button';
    code.textContent = t('copyCode');
    code.addEventListener('click', () => void this.copy(entry.code, code));
    // The Export menu exports the main view's gait: show this walk there, then open the menu.
    if (document.getElementById('export-menu')) {
      const exp = el('button', 'gallery-export', buttons);
      exp.type = 'button';
      exp.textContent = t('exportWalk');
      exp.addEventListener(
        'click',
        () =>
          void this.viewLarge(i).then(() => {
            const menu = document.getElementById('export-menu') as HTMLDetailsElement | null;
            if (menu) menu.open = true;
          }),
      );
    }
    return item;
  }
}

/** Builds the gallery card into `host` and publishes `window.__sanwalkGallery`. The app hands
 *  its `doneGallery()` to share for `sanwalk:done`. */
export function mountGallery(host: HTMLElement, hooks: GalleryHooks): GalleryPanel {
  host.classList.add('card', 'gallery-card');
  host.id ||= 'gallery';
  const panel = new GalleryPanel(host, hooks);
  Object.defineProperty(window, '__sanwalkGallery', { get: () => panel.status(), configurable: true, enumerable: true });
  return panel;
}
