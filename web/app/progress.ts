// The progress line: "Generation n of N", the bar, evaluations per second and the time left.
import type { RunController } from '../evolve/page/run-controller';
import { byId as $ } from '../lib/dom';
import { formatDuration, t } from '../lib/i18n';
import { PAPER_STATE_EVENT } from '../paper/paper-state';
import type { FrameBatch } from './frame';
import type { PageRun } from './page-run';

export class Progress {
  constructor(
    private readonly controller: RunController,
    private readonly run: PageRun,
    private readonly frames: FrameBatch,
  ) {
    document.addEventListener(PAPER_STATE_EVENT, (e) => {
      run.paperState = String((e as CustomEvent).detail);
      this.update();
    });
  }

  /** Redraws at the next frame. */
  update(): void {
    this.frames.schedule(this.draw);
  }

  private readonly draw = (): void => {
    const { controller, run } = this;
    const state = controller.state;
    const last = run.last;
    // The run's generations now: more than asked once a pick at an end went on past it.
    const generations = controller.totalGenerations || (run.settings?.generations ?? 0);
    // A restored run has generations done before any event of this page.
    const done = last ? last.generation + 1 : Math.max(0, controller.currentGeneration + 1);
    ($('p-bar') as HTMLProgressElement).value = generations > 0 ? done / generations : 0;
    let text: string;
    if (state === 'loading') text = t('loading');
    else if (run.paperState === 'running' && state !== 'running') text = t('paperRunsSide');
    else if (!last && state !== 'running' && done === 0) text = t('notStarted');
    else text = t('generationOf', { i: done, n: generations });
    if (state === 'paused') text += ` — ${t('paused')}`;
    if (state === 'done') text += ` — ${t('done')}`;
    $('p-status').textContent = text;
    $('p-rate').textContent = last ? t('evalsPerSecond', { n: Math.round(last.evaluationsPerSecond) }) : '';
    $('p-eta').textContent = last && state === 'running' ? t('timeLeft', { t: formatDuration(last.eta) }) : '';
  };
}
