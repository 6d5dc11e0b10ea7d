// The page's start: composes the parts, each with one job (messages.ts, the settings form, the
// gait on show and where it came from: shown.ts, progress.ts, metrics-panel.ts, the run's
// controls: run-controls.ts, the capabilities: capabilities.ts, the tests' hooks: test-hooks.ts),
// then reads the kernel's bounds from the replay kernel and opens the page's own link.
// The layout first: the rooms' own styles come after it and refine it.
import './layout.css';
import { FitnessChart } from '../chart/page/fitness-chart';
import { kernelFacts } from '../lib/kernel-facts';
import { RunController } from '../evolve/page/run-controller';
import { service, warmService } from '../evolve/page/service';
import { autostartAsked, defaultSettings } from '../evolve/shared/settings';
import { byId as $ } from '../lib/dom';
import { holdNearUntil } from '../lib/when-near';
import { onFirstHint } from '../lib/lazy-part';
import { detectLang, lang, loadLanguage, onLangChange, rememberLang, rememberedLang, setLang, translateTree, type Lang } from '../lib/i18n';
import type { ManyWalks } from './many-walks';
import { mountExport, mountSaved, mountSharing, mountWalks, type PageParts } from './capabilities';
import { mountCourse } from './course';
import { mountExclusions } from './exclusions';
import { FrameBatch } from './frame';
import { LinkPicks } from '../share/link-picks';
import { Messages } from './messages';
import { MetricsPanel } from './metrics-panel';
import { PageRun } from './page-run';
import { mountPhoneFirst } from './phone-first';
import { Progress } from './progress';
import { RunControls } from './run-controls';
import { SettingsForm } from './settings-form';
import { GaitOnShow } from './shown';
import { publishTestHooks } from './test-hooks';
import { savedGaitLink, walkLink } from '../share/link';

export async function startApp(): Promise<void> {
  const query = new URLSearchParams(location.search);
  const language = detectLang(query, navigator.language, rememberedLang());
  await loadLanguage(language);
  setLang(language);
  const langSelect = $('lang') as HTMLSelectElement;
  langSelect.value = lang();
  translateTree(document);
  const messages = new Messages($('messages'));
  messages.catchPageErrors();

  const parts = compose(query, messages);
  const { controller, run, shown, chart } = parts;
  publishTestHooks({ controller, shown, chart, workers: () => run.settings?.workers ?? parts.defaults.workers });
  mountExport(parts);
  mountExclusions($('progress-title').parentElement!, controller);
  mountSaved(parts, savedGaitLink);
  let gallery: ManyWalks | null = null;
  const share = mountSharing(parts, () => gallery);
  gallery = mountWalks(parts, walkLink);
  mountPhoneFirst(parts.shown.viewSettled);
  // The course page's parts: the network and population views; with no genome in the URL, the example walk.
  void mountCourse(parts).openExample();

  langSelect.addEventListener('change', () => {
    const chosen = langSelect.value as Lang;
    rememberLang(chosen);
    loadLanguage(chosen).then(
      () => setLang(chosen),
      (error: unknown) => messages.error(error),
    );
  });
  onLangChange(() => {
    translateTree(document);
    parts.form.validate();
    parts.progress.update();
    parts.metrics.relabel();
  });
  void warmUp(parts).then(async (ok) => {
    if (!ok) return;
    // `#g=CODE` (or the older `?code=`): that gait walks at once; a bad link says why.
    await share.openFromPage();
    share.ready();
    if (parts.autostart && run.settings) {
      // Start once the page has finished setting itself up (view, first paint), so the run's
      // first generations do not share the main thread with page start-up work.
      await shown.viewSettled;
      await new Promise<void>((resolve) => ('requestIdleCallback' in window ? requestIdleCallback(() => resolve(), { timeout: 1000 }) : setTimeout(resolve, 100)));
      parts.controls.evolve();
    }
  });
}

/** The page's own parts, made once: the form from the defaults and the URL, the gait on show,
 *  progress, metrics and the run's controls over one run controller. */
function compose(query: URLSearchParams, messages: Messages): PageParts {
  const controller = new RunController();
  // Settings: defaults, then whatever the URL says (checked like typed input).
  const defaults = defaultSettings(navigator.hardwareConcurrency);
  let controls: RunControls | null = null;
  const form = new SettingsForm(
    query,
    defaults,
    (text) => messages.notice(text),
    () => controls?.updateButtons(),
  );
  const run = new PageRun();
  const frames = new FrameBatch();
  const progress = new Progress(controller, run, frames);
  let metrics: MetricsPanel | null = null;
  const shown = new GaitOnShow($('view'), $('cycle'), messages, () => metrics?.update());
  // The cards made from here on (the charts, the population view, the gallery, paper mode, the
  // network) measure how near they are on the layout the page has once its view has started.
  holdNearUntil(shown.viewSettled);
  metrics = new MetricsPanel(shown, run, frames);
  const chart = new FitnessChart($('chart'));
  const linkPicks = new LinkPicks(query, (text) => messages.show(text));
  controls = new RunControls({ controller, form, linkPicks, run, shown, chart, progress, metrics, messages, query, defaultTarget: defaults.target });
  run.settings = form.validate();
  progress.update();
  return { controller, form, run, shown, chart, controls, progress, metrics, messages, defaults, autostart: autostartAsked(query) };
}

/** The kernel's bounds and paper step lengths into the form, its frame layout to the view, from
 *  the replay kernel the first screen loads anyway to show its walk. The pool and the whole
 *  kernel start when a run is first reached for (`prepareRuns`), so the first screen loads
 *  neither. A kernel that cannot load puts the page in its error state, with the reason. */
function warmUp(parts: PageParts): Promise<boolean> {
  const { controller, form, run, shown } = parts;
  return service()
    .then((kernel) => kernel.init())
    .then(
      (sizes) => {
        form.applyTargetBounds(sizes.targetRange);
        form.applyStyleBounds(sizes.styleRanges);
        form.showPresets(kernelFacts().paperSteps);
        void shown.viewSettled.then(() => shown.view?.setLayout(kernelFacts().layout));
        run.settings = form.validate();
        parts.controls.updateButtons();
        parts.progress.update();
        prepareRuns(parts);
        return true;
      },
      (error: unknown) => {
        controller.kernelFailed(error);
        return false;
      },
    );
}

/** Starts the pool and the whole kernel's service once a run is first reached for (the pointer
 *  over, or the focus in, the run's controls or settings), so Evolve finds them up. */
function prepareRuns(parts: PageParts): void {
  const cards = [$('b-evolve'), $('settings')].map((e) => e.closest('.card') ?? e);
  onFirstHint(cards, () => {
    void parts.controller.ensurePool(parts.run.settings?.workers ?? parts.defaults.workers, true).catch(() => undefined);
    void warmService().catch(() => undefined);
  });
}
