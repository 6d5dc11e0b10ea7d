// The gallery card: the run's distinct walks at the target step length walking side by side
// in one view, each with its features, to pick from [paper 5: in the end a person looks and
// picks]. A walk can be viewed large (it becomes the main view's gait, so Save and Export act
// on it), shared by link, or copied as a genome code. Filled when a run pauses or ends.
import type { RunController, RunState } from '../engine/run';
import { onLangChange, reasonText, t, type MessageKey } from '../lib/i18n';
import { service } from '../engine/service';
import { GALLERY_MAX, galleryOf, type GalleryEntry } from './archive';
import type { LineupView } from '../view/lineup-view';
import { doneGallery, walkLink, type DoneGalleryItem, type RunOfGallery } from './links';
import { openLineup, showWalks } from '../view/lineup-show';
import { el } from '../lib/dom';
import { renderMeasures } from '../view/measures';
import { errorMessage } from '../lib/errors';
import { copyText } from '../lib/clipboard';

/** The lineup replays each walk for this long, at this frame rate (loops on its own length). */

export interface GalleryHooks {
  controller: RunController;
  /** Settings of the run the gallery belongs to (for links), or null. */
  run(): RunOfGallery | null;
  /** Shows a genome (with its code) in the main view, titled. */
  showLarge(genome: Uint8Array, title: string, code: string): Promise<void>;
  message(text: string): void;
}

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
    this.list = el('ol', 'gallery-list', root);
    this.list.id = 'gallery-list';
    hooks.controller.listen({ state: (s) => this.onState(s) });
    onLangChange(() => this.render());
    this.render();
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
    });
  }

  /** The gallery as `sanwalk:done` carries it, once the gallery being loaded is in. */
  async doneGallery(): Promise<DoneGalleryItem[]> {
    // Called from another 'done' listener, this panel's own listener may not have run yet:
    // the listeners run in one synchronous loop, so after one await it has.
    await null;
    await this.pending;
    return doneGallery(this.entries, this.entriesRun);
  }

  private onState(state: RunState): void {
    const history = this.hooks.controller.historyLength;
    if (state === 'ready' || (state === 'running' && history === 0)) this.clear();
    else if (state === 'paused' || state === 'done') this.pending = this.load();
  }

  private clear(): void {
    this.request++;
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
    this.list.replaceChildren();
    if (this.state !== 'shown') return;
    this.entries.forEach((entry, i) => {
      this.list.append(this.card(entry, i));
    });
  }

  private card(entry: GalleryEntry, i: number): HTMLElement {
    // The card's numbers are the walk's 20 s replay (what its link and `sanwalk replay` show);
    // only fitness is the GA's 10 s trial, the archive's ranking.
    const m = entry.replay;
    const item = el('li', 'gallery-walk');
    item.classList.toggle('picked', i === this.picked);
    item.dataset.code = entry.code;
    el('h3', '', item).textContent = t('galleryWalk', { n: i + 1 });
    el('p', 'gallery-basis', item).textContent = t('galleryReplay');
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
    const link = walkLink(entry.code, this.entriesRun);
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
