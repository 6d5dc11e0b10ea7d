// A course page can teach with it: the network view beside the walker (the shown
// gait's nodes lit in step with the view, its parts marked on the walker), the population view
// under the fitness chart (fed each generation, stepped by the chart's cursor), `?show=network`
// for embeds, and the example walk the page opens on when its URL names no genome.
import example from 'virtual:sanwalk-example';
import { PopulationChart } from '../population/page/population-chart';
import type { PopulationStatus } from '../population/shared/population-renderer';
import { kernelFacts } from '../lib/kernel-facts';
import { service } from '../evolve/page/service';
import { byId as $, el } from '../lib/dom';
import { onLangChange, t } from '../lib/i18n';
import { mountNetworkCard } from '../network/network-card';
import type { NetworkStatus } from '../network/network-view';
import { errorLine } from '../lib/card-message';
import type { WalkerView } from '../walker/page/walker-view';
import type { PageParts } from './capabilities';
import { mountLesson } from './lesson';
import { VIEW_FPS } from './shown';
import './course.css';

/** The example walk (chosen from the committed paper run at build time), or null if none walks. */
export const EXAMPLE = example;

/** What e2e tests read on `window.__sanwalkCourse`. */
export interface CourseStatus {
  readonly network: NetworkStatus;
  readonly population: PopulationStatus;
  /** The example walk's code while the example is on show, else ''. */
  readonly example: string;
}

declare global {
  interface Window {
    readonly __sanwalkCourse: CourseStatus;
  }
}

export interface Course {
  /** Opens the example walk if the page has no genome to show and no run to start; resolves once
   *  it is on show (or at once, when there is none). */
  openExample(): Promise<void>;
}

export function mountCourse(parts: PageParts): Course {
  const { shown, controller } = parts;
  const viewCard = $('view').closest<HTMLElement>('.view-card')!;
  const networkCard = el('article', 'card network-wrap');
  viewCard.after(networkCard);
  mountNetworkToggle(viewCard, networkCard);
  let view: WalkerView | null = null;
  const network = mountNetworkCard(networkCard, (part) => view?.mark(part), errorLine(networkCard, 'network-message'));
  void shown.viewSettled.then(() => {
    view = shown.view;
    if (view) view.onPlayback((p) => network.follow(p));
    else network.ownClock();
  });
  // The network of each walk put on show, from the kernel (the service instance), frame by frame.
  let request = 0;
  shown.onShow((genome) => {
    const r = ++request;
    if (!genome) {
      network.setWalk(null);
      return;
    }
    void service()
      .then((kernel) => kernel.network(genome.slice(), kernelFacts().replaySeconds, VIEW_FPS))
      .then((walk) => {
        if (r === request) network.setWalk(walk);
      })
      .catch((error: unknown) => parts.messages.error(error));
  });

  const population = new PopulationChart($('chart').closest<HTMLElement>('.chart-card')!);
  parts.chart.onCursor((g) => population.follow(g));
  // The step length the dots are drawn against is the run's own (its trial, as the kernel made
  // it); before any run, the settings' default.
  let last = -1;
  controller.listen({
    generation(event) {
      // A run's first generation, or one at or before the last (a new run, a restart): the view
      // starts over at the run's step length.
      if (last < 0 || event.generation <= last) population.reset(event.trial.target);
      last = event.generation;
      const size = Math.round(event.metrics.length / (event.bestMetricsRaw.length || 1));
      population.push(event.generation, event.metrics, size, event.trial.target, event.picked);
    },
    state(state) {
      if (state !== 'ready') return;
      last = -1;
      population.reset(parts.defaults.target);
    },
  });

  // After the population view's own listener, so the tour's marks go on the generation it holds.
  mountLesson(parts, { viewCard, networkCard, network, population, view: () => view });

  const note = mountExampleNote(viewCard);
  let exampleOn = false;
  shown.onShow(() => {
    exampleOn = false;
    note.hidden = true;
  });

  Object.defineProperty(window, '__sanwalkCourse', {
    get: (): CourseStatus => Object.freeze({ network: network.status(), population: population.status(), example: exampleOn && EXAMPLE ? EXAMPLE.code : '' }),
    configurable: false,
    enumerable: true,
  });
  // For the e2e tests: the network view driven frame by frame, as its clock drives it.
  Object.defineProperty(window, '__sanwalkCourseTest', {
    value: Object.freeze({
      networkAt: (time: number) => network.loaded?.paintAt(time) ?? { frame: -1, lit: '', targets: [] },
      networkTimes: () => network.loaded?.frameTimes() ?? [],
    }),
  });

  return {
    async openExample() {
      const query = new URLSearchParams(location.search);
      const linkGait = new URLSearchParams(location.hash.slice(1)).has('g') || query.has('code');
      const ex = EXAMPLE;
      if (!ex || linkGait || parts.autostart) return;
      try {
        const genome = await (await service()).decodeCode(ex.code);
        // Only while nothing else was asked for meanwhile (a run, a gallery walk, a saved gait).
        if (controller.state === 'running' || controller.currentGeneration >= 0 || shown.walk) return;
        const tag = $('gait-tag');
        tag.hidden = false;
        tag.textContent = t('exampleTag');
        await shown.showPinned(genome, ex.code, t('exampleTag'), ex.target);
        // (The walk on show may have changed while this one was simulated.)
        const onShow = (): string => shown.walk?.code ?? '';
        if (onShow() === ex.code && controller.currentGeneration < 0) {
          exampleOn = true;
          note.hidden = false;
          takeExampleSettings(parts, ex.target);
        }
      } catch {
        // The kernel could not start: the pool's start says so, in its own words; the example
        // simply does not show.
      }
    },
  };
}

/** One truth on the first screen: with no step length in its URL, the page takes the example's
 *  (its other settings are the paper's budget, the form's defaults), so the form, the selected
 *  preset, the chart's target line and every link carry the step the example was evolved at, and
 *  Evolve grows it again. */
function takeExampleSettings(parts: PageParts, target: number): void {
  if (new URLSearchParams(location.search).has('step')) return;
  parts.run.settings = parts.form.apply({ target: target.toFixed(2) });
  parts.chart.reset(target);
  parts.controls.updateButtons();
  parts.progress.update();
  parts.metrics.update();
  $('settings').dispatchEvent(new Event('change'));
}

/** The example's note, in the view card under its heading. */
function mountExampleNote(viewCard: HTMLElement): HTMLElement {
  const note = el('p', 'example-note');
  note.id = 'example-note';
  note.hidden = true;
  viewCard.querySelector('.card-head')?.after(note);
  const relabel = (): void => {
    note.textContent = EXAMPLE ? t('exampleNote', { step: EXAMPLE.target.toFixed(2) }) : '';
  };
  relabel();
  onLangChange(relabel);
  return note;
}

/** `?embed=1&show=network`: the player with the network beside it, or, in a small frame, a toggle
 *  between the two (embed.css lays them out). */
function mountNetworkToggle(viewCard: HTMLElement, networkCard: HTMLElement): void {
  if (new URLSearchParams(location.search).get('show') === 'network') document.documentElement.dataset.show = 'network';
  const toggles = [viewCard.querySelector('.card-head'), networkCard].map((parent) => {
    const b = el('button', 'network-toggle');
    b.type = 'button';
    b.addEventListener('click', () => {
      const on = document.documentElement.dataset.networkShown !== '1';
      document.documentElement.dataset.networkShown = on ? '1' : '0';
      relabel();
      // The other card's toggle takes the focus, so the keyboard stays where the person is.
      (on ? toggles[1] : toggles[0])?.focus();
    });
    if (parent === networkCard) parent.prepend(b);
    else parent?.append(b);
    return b;
  });
  const relabel = (): void => {
    const on = document.documentElement.dataset.networkShown === '1';
    toggles.forEach((b, i) => {
      b.textContent = t(i === 0 ? 'networkShow' : 'networkShowWalker');
      b.title = t('networkToggleHint');
      b.setAttribute('aria-pressed', String(i === 0 ? on : !on));
    });
  };
  relabel();
  onLangChange(relabel);
}
