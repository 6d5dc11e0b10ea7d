// The capabilities on the page, each mounted with the hooks it needs from the page (they never
// import each other): the export menu, the saved gaits, sharing, and the gallery with paper mode.
import type { FitnessChart } from '../chart/page/fitness-chart';
import { Metric, kernelFacts } from '../lib/kernel-facts';
import type { RunController } from '../evolve/page/run-controller';
import { service } from '../evolve/page/service';
import { mountExportButton } from '../export/page/export-button';
import { byId as $ } from '../lib/dom';
import { t } from '../lib/i18n';
import { mountShare, type Share } from '../share/share';
import { mountSavedGaits, type SavedGaitsHooks } from '../store/saved-gaits';
import type { Messages } from './messages';
import { mountManyWalks, type ManyWalks, type ManyWalksHooks } from './many-walks';
import type { MetricsPanel } from './metrics-panel';
import type { PageRun } from './page-run';
import type { Progress } from './progress';
import type { RunControls } from './run-controls';
import type { SettingsForm } from './settings-form';
import type { Settings } from '../evolve/shared/settings';
import type { GaitOnShow } from './shown';

/** The page's parts the capabilities are given hooks into. */
export interface PageParts {
  controller: RunController;
  form: SettingsForm;
  run: PageRun;
  shown: GaitOnShow;
  chart: FitnessChart;
  controls: RunControls;
  progress: Progress;
  metrics: MetricsPanel;
  messages: Messages;
  /** The settings before any run or valid form. */
  defaults: Settings;
  /** Whether the page was asked to start a run at once (?autostart=1). */
  autostart: boolean;
}

/** The card the gait's tag, Save and Export sit in. */
const gaitCardHead = (): HTMLElement => $('gait-tag').parentElement!;

export function mountExport({ controller, shown, chart }: PageParts): void {
  mountExportButton(gaitCardHead(), {
    gait: () => shown.exported,
    history: () => controller.historyPoints(),
    chartPng: () => chart.png(),
    cyclePng: () => shown.cycleChart.png(),
    hasCycle: () => shown.cycleChart.hasCycle,
    view: () => shown.view,
    strip: () => shown.strip,
  });
}

/** A genome's metrics for `seconds` at `target` (10: the GA's trial; 20: the replay). */
async function measure(code: string, target: number, seconds: number): Promise<{ metrics: Float64Array; reason: string }> {
  const kernel = await service();
  const metrics = await kernel.replay(await kernel.decodeCode(code), target, seconds);
  const excluded = metrics[Metric.excluded] ?? 0;
  return { metrics, reason: excluded === 0 ? '' : (kernelFacts().exclusionReasons[excluded] ?? '') };
}

export function mountSaved(parts: PageParts, gaitLink: SavedGaitsHooks['gaitLink']): void {
  const { controller, shown, run, controls, messages } = parts;
  void mountSavedGaits($('settings').parentElement!, gaitCardHead(), {
    controller,
    notify: (text) => messages.notice(text),
    messageArea: messages.area,
    shown: () => shown.origin,
    show: async (code, title) => {
      const genome = await (await service()).decodeCode(code);
      await shown.showPinned(genome, code, title, run.settings?.target ?? parts.defaults.target);
    },
    evaluate: (code, target) => measure(code, target, kernelFacts().evaluationSeconds),
    replay: (code, target) => measure(code, target, kernelFacts().replaySeconds),
    reasonName: async (code) => (await service()).excludedReasonName(code),
    gaitLink,
    autostart: parts.autostart,
    restore(c) {
      const settings = controls.restore(c);
      if (!settings) return false;
      if (!c.bestCode) return true;
      void service()
        .then((kernel) => kernel.decodeCode(c.bestCode))
        .then((genome) => shown.showRestored(genome, c.bestCode, settings, c.start.generation))
        .catch((e: unknown) => messages.error(e));
      return true;
    },
  });
}

/** Share links, embedding and the message API (web/share); `gallery` gives the finished run's
 *  walks for `sanwalk:done`. */
export function mountSharing(parts: PageParts, gallery: () => ManyWalks | null): Share {
  const { controller, form, run, shown, controls, progress, metrics, messages } = parts;
  return mountShare({
    controller,
    card: gaitCardHead().parentElement!,
    // Read without touching the form (called on every generation).
    settings: () => form.read(),
    applySettings: (text) => {
      run.settings = form.apply(text);
    },
    showShared: (genome, code, replay, target) => {
      controls.stopForShared();
      shown.shared = { code, metrics: replay };
      const tag = $('gait-tag');
      tag.hidden = false;
      tag.textContent = t('sharedGait');
      metrics.update();
      progress.update();
      shown.showPinned(genome, code, t('sharedGait'), target).catch((e: unknown) => messages.error(e));
    },
    evolve: (from) => controls.evolve(from),
    message: (text) => messages.show(text),
    linkFailed: () => shown.linkFailedToLoad(),
    doneGallery: () => gallery()?.doneGallery() ?? Promise.resolve([]),
  });
}

/** The gallery of distinct walks and paper mode, below the chart (web/gallery, web/paper). */
export function mountWalks({ controller, form, run, shown }: PageParts, walkLink: ManyWalksHooks['walkLink']): ManyWalks {
  return mountManyWalks($('chart').closest<HTMLElement>('.stage')!, {
    controller,
    run: () => run.settings,
    walkLink,
    budget: () => form.validate(),
    showLarge: (genome, title, code, target) => shown.showPinned(genome, code, title, target),
  });
}
