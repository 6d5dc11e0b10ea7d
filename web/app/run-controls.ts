// The run's controls: Evolve (a new run, one from a checkpoint or from "Evolve from here"),
// Pause, Resume, Reset, the buttons' state, and what each generation changes on the page (the
// chart, the progress, the gait on show following the run's best). Errors and worker faults of
// the run are said in the messages.
import type { FitnessChart } from '../chart/page/fitness-chart';
import { WorkerError } from '../evolve/page/pool';
import type { GenerationEvent, RunCheckpoint, RunController, RunState } from '../evolve/page/run-controller';
import { toQuery, type Settings } from '../evolve/shared/settings';
import { byId as $ } from '../lib/dom';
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

  constructor(private readonly p: RunControlParts) {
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
    this.begin(settings, c.generations ?? settings.generations);
    p.shown.followRun();
    for (const h of c.history) p.chart.push({ generation: h.generation + 1, best: h.best, mean: h.mean, stepLength: h.stepLength, archived: h.archived });
    void p.controller.evolve({ ...settings }, c).then(() => p.progress.update());
    p.progress.update();
    return settings;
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
    p.controller.reset();
    p.run.last = null;
    p.shown.clear();
    p.chart.reset(p.run.settings?.target ?? p.defaultTarget);
    p.metrics.update();
    p.progress.update();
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
