// The unfinished runs this tab may resume: every stored run no open tab is running,
// newest first, each said with its settings and the generation it stopped after, with Resume and
// Discard. The list follows the other tabs: a run they start, end, resume or discard ('runs' on
// TabSync), and a tab closed or crashed (its run's lock let go: run-locks.ts `whenRunFree`). It
// sits above the message area, so a new run's clearing of the messages leaves it: those runs are
// still stored until resumed or discarded.
import { lang, t, onLangChange } from '../lib/i18n';
import { el } from '../lib/dom';
import type { GaitStore, StoredCheckpoint, UnfinishedRun } from './db';
import { liveRuns, whenRunFree } from './run-locks';
import type { TabRun } from './tab-run';
import './store.css';

export interface OfferHooks {
  store: GaitStore;
  run: TabRun;
  /** Whether this tab could take up a run now (it has none going). */
  canResume(): boolean;
  /** Continues a run from its checkpoint here; false if the page could not (the run is given back). */
  restore(checkpoint: StoredCheckpoint): boolean;
  notify(text: string): void;
  onError(error: unknown): void;
}

export class ResumeOffers {
  /** Above the message area: `#resume-offer` inside it while there is something to offer. */
  private readonly area = el('div', 'messages resume-offers');
  private runs: UnfinishedRun[] = [];
  private cannotTell = false;
  private shown = false;
  /** Whether the store has been read since they were shown. */
  private read = false;
  private request = 0;
  /** What the list on show was built from. */
  private rendered = '';

  constructor(
    messageArea: HTMLElement,
    private readonly hooks: OfferHooks,
  ) {
    this.area.setAttribute('role', 'status');
    messageArea.before(this.area);
    onLangChange(() => this.render());
  }

  /** The ids of the runs offered now, newest first; null until they are shown (tests read it as
   *  `window.__sanwalkStore.offered`). */
  get offered(): string[] | null {
    return this.shown && this.read ? this.runs.map((r) => r.id) : null;
  }

  /** Starts showing the offers (once the kernel can run them), and reads them. */
  show(): Promise<void> {
    this.shown = true;
    return this.refresh();
  }

  /** Reads the stored runs and which are alive again; only the latest reading is shown. */
  async refresh(): Promise<void> {
    if (!this.shown) return;
    const request = ++this.request;
    try {
      const [stored, live] = await Promise.all([this.hooks.store.unfinishedRuns(), liveRuns()]);
      if (request !== this.request) return;
      // A run alive in a tab is offered once that tab lets go of it, if it is still stored then.
      for (const id of live ?? []) whenRunFree(id, () => void this.refresh());
      this.runs = stored.filter((r) => !live?.has(r.id));
      this.cannotTell = live === null;
      this.read = true;
      this.render();
    } catch (error) {
      this.hooks.onError(error);
    }
  }

  /** Rebuilds the list when what it says changed (not at every state change of the run: a button
   *  must not be replaced under the pointer about to press it). */
  render(): void {
    const busy = !this.hooks.canResume();
    const key = JSON.stringify([this.shown, lang(), busy, this.cannotTell, this.runs.map((r) => [r.id, r.checkpoint.savedAt])]);
    if (key === this.rendered) return;
    this.rendered = key;
    if (!this.shown || this.runs.length === 0) {
      this.area.replaceChildren();
      return;
    }
    const box = el('div', 'message resume-offer');
    box.id = 'resume-offer';
    const title = el('p', 'resume-title', t('runsOfferTitle', { n: this.runs.length }));
    const list = el('ul', 'resume-list');
    list.append(...this.runs.map((run, i) => this.item(run, i === 0, busy)));
    box.append(title, list);
    if (busy) box.append(el('p', 'resume-note', t('runBusyHint')));
    if (this.cannotTell) box.append(el('p', 'resume-note', t('runsCannotTell')));
    this.area.replaceChildren(box);
  }

  private item(run: UnfinishedRun, newest: boolean, busy: boolean): HTMLLIElement {
    const c = run.checkpoint;
    const s = c.settings;
    const style = (s.cadence === null ? '' : t('runOfferCadence', { v: s.cadence })) + (s.kneeLift === null ? '' : t('runOfferKnee', { v: s.kneeLift }));
    const li = el('li', 'resume-item');
    li.dataset.run = run.id;
    const text = t('runOffer', {
      target: s.target.toFixed(2),
      pop: s.population,
      seed: s.seed,
      style,
      g: c.start.generation,
      n: c.generations ?? s.generations,
      date: new Date(c.savedAt).toLocaleString(),
    });
    const resume = el('button', 'primary', t('resumeRun'));
    resume.type = 'button';
    resume.dataset.action = 'resume';
    resume.disabled = busy;
    const discard = el('button', '', t('discardRun'));
    discard.type = 'button';
    discard.dataset.action = 'discard';
    // The newest run's buttons keep the ids the one offer had before runs were kept apart.
    if (newest) {
      resume.id = 'b-resume-saved';
      discard.id = 'b-discard-saved';
    }
    const buttons = el('span', 'resume-buttons');
    buttons.append(resume, discard);
    li.append(el('span', 'resume-text', text), buttons);
    resume.addEventListener('click', () => void this.resume(run).catch((e: unknown) => this.hooks.onError(e)));
    discard.addEventListener('click', () => void this.discard(run).catch((e: unknown) => this.hooks.onError(e)));
    return li;
  }

  private async resume(run: UnfinishedRun): Promise<void> {
    if (!this.hooks.canResume()) return;
    const taken = await this.hooks.run.takeOver(run);
    if (taken.outcome === 'elsewhere') this.hooks.notify(t('runTaken'));
    else if (taken.outcome === 'gone') this.hooks.notify(t('runGone'));
    else if (taken.checkpoint && !this.hooks.restore(taken.checkpoint)) await this.hooks.run.giveBack();
    await this.refresh();
  }

  private async discard(run: UnfinishedRun): Promise<void> {
    if ((await this.hooks.run.discard(run)) === 'elsewhere') this.hooks.notify(t('runTaken'));
    await this.refresh();
  }
}
