// The run's controls: Evolve (a new run, one from a checkpoint or from "Evolve from here"),
// Pause, Resume, Reset, the buttons' state, and what each generation changes on the page (the
// chart, the progress, the gait on show following the run's best). Errors and worker faults of
// the run are said in the messages; Reset is said in the run's card, with an Undo that takes the
// run up again where it was.
import type { FitnessChart } from '../chart/page/fitness-chart';
import { WorkerError } from '../evolve/page/kernel-worker';
import type { GenerationEvent, RunCheckpoint, RunController, RunState } from '../evolve/page/run-controller';
import { toQuery, type Settings } from '../evolve/shared/settings';
import { byId as $ } from '../lib/dom';
import { CardMessage } from '../lib/card-message';
import { service } from '../evolve/page/service';
import { lang, t, type MessageKey } from '../lib/i18n';
import type { LinkPicks } from '../share/link-picks';
import type { Messages } from './messages';
import type { MetricsPanel } from './metrics-panel';
import type { PageRun } from './page-run';
import type { Progress } from './progress';
import type { SettingsForm } from './settings-form';
import type { GaitOnShow } from './shown';
import './run-panel.css';

export interface RunControlParts {
  controller: RunController;
  form: SettingsForm;
  linkPicks: LinkPicks;
  run: PageRun;
  shown: GaitOnShow;
  chart: FitnessChart;
  progress: Progress;
  metrics: MetricsPanel;
  messages: Messages;
  /** The page's query when it loaded (kept: `?lang=` stays in the address of a run). */
  query: URLSearchParams;
  /** The step length before any run or valid form (the defaults'). */
  defaultTarget: number;
}

export class RunControls {
  /** Worker faults are said once per run. */
  private workerNoticeShown = false;
  /** The run card's message line (Reset and its Undo). */
  private readonly message: CardMessage;

  constructor(private readonly p: RunControlParts) {
    const buttons = $('run-controls');
    this.message = new CardMessage(buttons.parentElement!, 'run-message');
    buttons.after(this.message.element);
    p.controller.listen({
      state: (state, error) => this.stateChanged(state, error),
      generation: (event) => this.generation(event),
      fault: () => {
        if (!this.workerNoticeShown) p.messages.notice(t('workerRedone'));
        this.workerNoticeShown = true;
      },
    });
    $('settings').addEventListener('submit', (e) => {
      e.preventDefault();
      this.evolve();
    });
    $('b-pause').addEventListener('click', () => p.controller.pause());
    $('b-resume').addEventListener('click', () => p.controller.resume());
    $('b-reset').addEventListener('click', () => this.reset());
  }

  updateButtons(): void {
    const state = this.p.controller.state;
    ($('b-evolve') as HTMLButtonElement).disabled = this.p.form.invalid || state === 'loading';
    ($('b-pause') as HTMLButtonElement).disabled = state !== 'running';
    ($('b-resume') as HTMLButtonElement).disabled = state !== 'paused';
    document.body.dataset.state = state;
  }

  /** A new run with the form's settings; `from`: a generation 0 to start at ("Evolve from here"). */
  evolve(from?: RunCheckpoint): void {
    const { p } = this;
    const settings = p.form.validate();
    if (!settings) return;
    p.shown.shared = null;
    p.messages.clear();
    // A Reset's Undo would stop this run: it is no longer offered.
    this.message.dismiss();
    // Said once more at the run the link asked for, then done with.
    for (const text of p.form.takeClampNotices()) p.messages.notice(text);
    this.workerNoticeShown = false;
    this.begin(settings, settings.generations);
    p.shown.clear();
    history.replaceState(null, '', `?${toQuery(settings)}${p.query.has('lang') ? `&lang=${lang()}` : ''}`);
    // A "Share run" link's picks go to the run it starts (checked by the kernel first).
    const picks = from ? null : p.linkPicks.take(settings.generations);
    if (picks) void picks.then((k) => p.controller.evolve({ ...settings }, from, k)).then(() => p.progress.update());
    else void p.controller.evolve({ ...settings }, from).then(() => p.progress.update());
  }

  /** Goes on with an unfinished run saved before a reload, returning its settings; not when its settings do not fit the
   *  form any more or something started meanwhile (null then). */
  restore(c: RunCheckpoint): Settings | null {
    const { p } = this;
    // The user may have started something meanwhile: that wins (a finished run does not).
    if (p.controller.state === 'running' || p.controller.state === 'paused' || p.controller.state === 'loading') return null;
    const settings = p.form.fill(c.settings);
    if (!settings) return null;
    this.continueFrom(c, settings, false);
    return settings;
  }

  /** The run from checkpoint `c` (its chart so far drawn again), paused at once if `paused`. */
  private continueFrom(c: RunCheckpoint, settings: Settings, paused: boolean): void {
    const { p } = this;
    this.begin(settings, c.generations ?? settings.generations);
    p.shown.followRun();
    for (const h of c.history) p.chart.push({ generation: h.generation + 1, best: h.best, mean: h.mean, stepLength: h.stepLength, archived: h.archived });
    void p.controller.evolve({ ...settings }, c, [], paused).then(() => p.progress.update());
    p.progress.update();
  }

  /** Stops the run and shows nothing of it (a link's gait is about to be shown). */
  stopForShared(): void {
    const { p } = this;
    p.controller.reset();
    p.run.last = null;
    p.shown.clear();
    p.chart.reset(p.run.settings?.target ?? p.defaultTarget);
  }

  private begin(settings: Settings, generations: number): void {
    const { p } = this;
    p.run.settings = settings;
    p.run.last = null;
    p.chart.reset(settings.target, generations);
    p.metrics.update();
  }

  private reset(): void {
    const { p } = this;
    // What the Undo takes up again: the run's latest checkpoint with the archive of its distinct
    // walks (asked for now, before the run is let go; breeding reads it, so the run goes on
    // as it would have, to the bit).
    const point = p.controller.resumePoint();
    const run = p.controller.evolution;
    const archive = point && run ? run.archive().catch(() => undefined) : undefined;
    const generation = p.controller.currentGeneration + 1;
    const generations = p.controller.totalGenerations;
    p.controller.reset();
    p.run.last = null;
    p.shown.clear();
    p.chart.reset(p.run.settings?.target ?? p.defaultTarget);
    p.metrics.update();
    p.progress.update();
    if (!point) return;
    this.message.show(t('runResetDone', { g: generation, n: generations }), {
      undo: async () => {
        const { checkpoint, paused } = point;
        const parts = await archive;
        this.takeUp(parts ? { ...checkpoint, archive: parts } : checkpoint, paused);
      },
    });
  }

  /** Undo of a Reset: the run from its checkpoint, paused if it was, the gait it had on show. */
  private takeUp(c: RunCheckpoint, paused: boolean): void {
    const { p } = this;
    if (p.controller.state === 'running' || p.controller.state === 'paused' || p.controller.state === 'loading') return;
    const settings = p.form.fill(c.settings);
    if (!settings) return;
    this.continueFrom(c, settings, paused);
    if (!c.bestCode) return;
    void service()
      .then((kernel) => kernel.decodeCode(c.bestCode))
      .then((genome) => p.shown.showRestored(genome, c.bestCode, settings, c.start.generation))
      .catch((e: unknown) => p.messages.error(e));
  }

  private stateChanged(state: RunState, error?: Error): void {
    const { p } = this;
    if (state === 'error' && error) {
      const last = p.run.last;
      const key: MessageKey = error instanceof WorkerError && last ? 'errorWorker' : last ? 'errorGeneric' : 'errorWasm';
      p.messages.show(t(key, { message: error.message }));
    }
    this.updateButtons();
    p.progress.update();
  }

  private generation(event: GenerationEvent): void {
    const { p } = this;
    p.run.last = event;
    // People count generations from 1 ("generation 5 of 5"); the kernel and history from 0.
    const shown = event.generation + 1;
    p.chart.push({ generation: shown, best: event.best, mean: event.mean, stepLength: event.bestMetrics.stepLength, archived: event.archived });
    p.progress.update();
    p.metrics.update();
    // The view follows the best gait so far (GaitOnShow.takesBest says when).
    if (!p.shown.takesBest(event)) return;
    const tag = $('gait-tag');
    tag.hidden = false;
    tag.textContent = t('fromGeneration', { g: shown });
    // The view shows only the latest request, so this is the gait it is about to show.
    p.shown.showBest(event, p.run.settings, p.defaultTarget);
  }
}
