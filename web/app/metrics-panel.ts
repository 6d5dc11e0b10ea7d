// The numbers above the measures and the gait's measures: every number but fitness is the shown
// gait's 20 s replay (the one its link, the embed player and `sanwalk replay` show); fitness is
// the GA's 10 s trial of the same genome (what the run ranks by).
import { kernelFacts, type GaitMetrics } from '../lib/kernel-facts';
import { byId as $ } from '../lib/dom';
import { reasonText, t, type MessageKey } from '../lib/i18n';
import { setInfo } from '../lib/info';
import { gaitHref } from '../share/share';
import { renderMeasures } from '../walker/page/measures';
import type { FrameBatch } from './frame';
import type { PageRun } from './page-run';
import type { GaitOnShow } from './shown';
import './metrics-panel.css';

function formatNumber(value: number, digits: number): string {
  return Number.isFinite(value) ? value.toFixed(digits) : '–';
}

export class MetricsPanel {
  /** The walk the measures list was last filled for (it is rebuilt only when that changes). */
  private measuresShown: GaitMetrics | null | undefined;

  constructor(
    private readonly shown: GaitOnShow,
    private readonly run: PageRun,
    private readonly frames: FrameBatch,
  ) {
    explainMetrics();
  }

  /** Redraws at the next frame. */
  update(): void {
    this.frames.schedule(this.draw);
  }

  /** The language changed: the hints and the measures list are written again. */
  relabel(): void {
    explainMetrics();
    this.measuresShown = undefined;
    this.update();
  }

  private readonly draw = (): void => {
    const walk = this.shown.walk;
    const last = this.run.last;
    // A gait opened from a link has its replay metrics before its view does.
    const m = walk?.replay ?? this.shown.shared?.metrics ?? null;
    $('m-step').textContent = m ? `${formatNumber(m.stepLength, 3)} m` : '–';
    $('m-distance').textContent = m ? `${formatNumber(m.distance, 2)} m` : '–';
    $('m-steps').textContent = m ? String(m.steps) : '–';
    $('m-cadence').textContent = m ? `${formatNumber(m.cadence, 0)} ${t('perMinute')}` : '–';
    const fitness = walk ? walk.trial.fitness : last ? last.best : null;
    $('m-fitness').textContent = fitness !== null && m ? formatNumber(fitness, 3) : '–';
    const outcome = $('m-outcome');
    outcome.textContent = m ? outcomeText(m, walk?.walks === true && m === walk.replay) : '–';
    outcome.title = outcome.textContent;
    if (m !== this.measuresShown) {
      this.measuresShown = m;
      renderMeasures($('gait-measures'), m);
    }
    const code = $('m-code') as HTMLAnchorElement;
    const shownCode = walk?.code ?? last?.bestCode ?? this.shown.shared?.code;
    if (shownCode) {
      code.textContent = shownCode;
      code.href = gaitHref(shownCode, this.run.settings);
    } else {
      code.textContent = '–';
      code.removeAttribute('href');
    }
  };
}

/** The hint of each number above the measures (fitness among them) behind its ⓘ button too. */
function explainMetrics(): void {
  for (const row of document.querySelectorAll<HTMLElement>('#metrics > div[data-i18n-title]')) {
    const key = row.querySelector<HTMLElement>('dt [data-i18n]')?.dataset.i18n as MessageKey | undefined;
    if (key) setInfo(row, t(key), t(row.dataset.i18nTitle as MessageKey));
  }
}

/** The walk's outcome in plain words. "Walks" is the kernel's word for it (walks()); a walk that
 *  steps at the target faster than people walk is said to be a hurried shuffle, not a walk;
 *  standing up alone is said apart. */
export function outcomeText(m: GaitMetrics, walks: boolean): string {
  if (m.excluded) return `${t('excluded')}: ${reasonText(m.excludedReason)}`;
  if (!walks) return t('walking');
  return m.cadence > kernelFacts().hurriedCadence ? t('hurriedShuffle', { cadence: Math.round(m.cadence) }) : t('walksTick');
}
