// "How it works": a short guided look at one generation over the live page. It points at the
// walker (its touch and angle sensors ringed on it, as the view marks a part), the network as it
// lights, the actuators' target angles, one walk's fitness, then at the population view for one
// generation of the run: the tournaments that chose a child's parents, the genes it took from
// each (uniform crossover) and those mutation changed, all from the kernel's record of that
// breeding. A non-modal dialog: focus goes to each step's heading, Next/Back/Close, Escape
// closes and focus goes back where it came from. `?show=lesson` opens it at once (the embed for
// a course page). The page hands it hooks; it imports no other capability.
import { el } from '../lib/dom';
import { lang, onLangChange, t, type MessageKey } from '../lib/i18n';
import type { WalkerPart } from '../walker/shared/playback';
import { geneStrip } from './gene-strip';
import { childLesson, type BredGeneration, type ChildLesson, type Individual } from './lesson';
import './tour.css';

/** What the tour reads of the page and asks of it. */
export interface TourHooks {
  viewCard: HTMLElement;
  networkCard: HTMLElement;
  populationCard: HTMLElement;
  /** Rings a part of the walker (null: none). */
  markWalker(part: WalkerPart | null): void;
  /** The network now: its lit nodes (0/1 per node) and the four target angles (rad: left hip,
   *  left knee, right hip, right knee). */
  network(): { lit: string; targets: readonly number[] };
  /** The walk on show, as its 10 s trial measured it, against its target step length. */
  walk(): { stepLength: number; target: number; fitness: number; distance: number; steps: number } | null;
  /** The last generation the run bred from, and a listener for the next. */
  bred(): BredGeneration | null;
  onBred(listener: (g: BredGeneration) => void): void;
  /** Starts a run with the form's settings (false: it cannot start now); the tour pauses it once
   *  it has bred one generation. */
  startRun(): boolean;
  pauseRun(): void;
  /** Rings a child's tournaments' entrants and parents on their generation (null: none). */
  markPopulation(marks: { generation: number; entrants: number[]; a: number; b: number } | null): void;
}

/** What tests read on `window.__sanwalkTour`. */
export interface TourStatus {
  readonly open: boolean;
  /** The step on show (from 0) and its key. */
  readonly step: number;
  readonly steps: number;
  readonly key: string;
  /** The child the selection, crossover and mutation steps follow, once a generation is bred. */
  readonly lesson: ChildLesson | null;
}

declare global {
  interface Window {
    readonly __sanwalkTour: TourStatus;
  }
}

interface Step {
  key: string;
  title: MessageKey;
  text: MessageKey;
  target(): HTMLElement;
  /** The step's live part (redrawn a few times a second while it is on show). */
  live?(box: HTMLElement): void;
  enter?(): void;
  leave?(): void;
}

const SENSOR_PARTS: { part: WalkerPart; key: MessageKey }[] = [
  { part: { leg: 0, joint: 'foot' }, key: 'tourRingTouch' },
  { part: { leg: 0, joint: 'hip' }, key: 'tourRingHip' },
  { part: { leg: 0, joint: 'knee' }, key: 'tourRingKnee' },
];

const fmt = (x: number, digits: number): string => new Intl.NumberFormat(lang(), { minimumFractionDigits: digits, maximumFractionDigits: digits }).format(x);
const deg = (rad: number): string => `${Math.round((rad * 180) / Math.PI)}°`;
const who = (i: Individual): string => t('tourIndividual', { i: i.index + 1, f: fmt(i.fitness, 2), s: fmt(i.stepLength, 2) });

export interface Tour {
  open(): void;
  close(): void;
}

export function mountTour(hooks: TourHooks, entryHost: HTMLElement): Tour {
  const entry = el('button', 'tour-entry');
  entry.type = 'button';
  entry.id = 'b-tour';
  entryHost.append(entry);
  const dialog = el('section', 'tour');
  dialog.id = 'tour';
  dialog.setAttribute('role', 'dialog');
  dialog.setAttribute('aria-modal', 'false');
  dialog.setAttribute('aria-labelledby', 'tour-title');
  dialog.hidden = true;
  const count = el('p', 'tour-count', dialog);
  const title = el('h2', 'tour-title', dialog);
  title.id = 'tour-title';
  title.tabIndex = -1;
  const text = el('p', 'tour-text', dialog);
  const live = el('div', 'tour-live', dialog);
  live.setAttribute('aria-live', 'polite');
  const nav = el('div', 'tour-nav', dialog);
  const back = el('button', 'tour-back', nav);
  const next = el('button', 'tour-next primary', nav);
  const close = el('button', 'tour-close', nav);
  for (const b of [back, next, close]) b.type = 'button';
  document.body.append(dialog);

  let at = -1;
  let opener: HTMLElement | null = null;
  let timer = 0;
  let ring = 0;
  let lesson: ChildLesson | null = null;
  /** The tour started a run and pauses it at its first bred generation. */
  let pauseAtBred = false;
  const takeBred = (g: BredGeneration | null): void => {
    if (!g) return;
    const l = childLesson(g);
    if (!l) return;
    lesson = l;
    if (pauseAtBred) {
      pauseAtBred = false;
      hooks.pauseRun();
    }
  };
  takeBred(hooks.bred());
  hooks.onBred((g) => {
    // Keep the generation the tour is showing while its steps are open; take the latest otherwise.
    if (at >= GA_FIRST && lesson) return;
    takeBred(g);
    if (at >= GA_FIRST) {
      steps[at]!.enter?.();
      render();
    }
  });

  const gaLive = (box: HTMLElement, draw: (l: ChildLesson) => void): void => {
    if (!lesson) {
      const p = el('p', 'tour-wait', box);
      p.textContent = t('tourNeedsRun');
      const b = el('button', 'tour-run', box);
      b.type = 'button';
      b.textContent = t('tourRunOne');
      b.addEventListener('click', () => {
        pauseAtBred = hooks.startRun();
        p.textContent = pauseAtBred ? t('tourRunning') : t('tourCannotRun');
        b.remove();
        title.focus();
      });
      return;
    }
    draw(lesson);
  };
  const populationMarks = (withContests: boolean): void => {
    if (!lesson) {
      hooks.markPopulation(null);
      return;
    }
    hooks.markPopulation({ generation: lesson.generation + 1, entrants: withContests ? [...lesson.contestA, ...lesson.contestB].map((i) => i.index) : [], a: lesson.a.index, b: lesson.b.index });
  };

  const steps: Step[] = [
    {
      key: 'body',
      title: 'tourBodyTitle',
      text: 'tourBodyText',
      target: () => hooks.viewCard,
      enter: () => (ring = 0),
      live(box) {
        const s = SENSOR_PARTS[ring % SENSOR_PARTS.length]!;
        hooks.markWalker(s.part);
        el('p', '', box).textContent = t(s.key);
      },
      leave: () => hooks.markWalker(null),
    },
    {
      key: 'network',
      title: 'tourNetworkTitle',
      text: 'tourNetworkText',
      target: () => hooks.networkCard,
      live(box) {
        const n = hooks.network();
        const lit = [...n.lit].filter((c) => c === '1').length;
        el('p', '', box).textContent = n.lit ? t('tourLitNow', { n: lit, of: n.lit.length }) : t('tourNoWalk');
      },
    },
    {
      key: 'actuators',
      title: 'tourActuatorsTitle',
      text: 'tourActuatorsText',
      target: () => hooks.networkCard,
      enter: () => hooks.markWalker({ leg: 0, joint: 'hip' }),
      live(box) {
        const a = hooks.network().targets;
        el('p', '', box).textContent = a.length === 4 ? t('tourTargetsNow', { lh: deg(a[0]!), lk: deg(a[1]!), rh: deg(a[2]!), rk: deg(a[3]!) }) : t('tourNoWalk');
      },
      leave: () => hooks.markWalker(null),
    },
    {
      key: 'fitness',
      title: 'tourFitnessTitle',
      text: 'tourFitnessText',
      target: () => hooks.viewCard,
      live(box) {
        const w = hooks.walk();
        el('p', '', box).textContent = w
          ? t('tourFitnessNow', { step: fmt(w.stepLength, 2), target: fmt(w.target, 2), fitness: fmt(w.fitness, 2), distance: fmt(w.distance, 1), steps: w.steps })
          : t('tourNoWalk');
      },
    },
    {
      key: 'selection',
      title: 'tourSelectionTitle',
      text: 'tourSelectionText',
      target: () => hooks.populationCard,
      enter: () => populationMarks(true),
      live: (box) =>
        gaLive(box, (l) => {
          el('p', '', box).textContent = t('tourElites', { g: l.generation + 1, n: l.elites, size: l.size });
          const list = el('ul', 'tour-contests', box);
          for (const [k, contest, winner] of [
            ['A', l.contestA, l.a],
            ['B', l.contestB, l.b],
          ] as const) {
            const li = el('li', `tour-parent-${k.toLowerCase()}`, list);
            li.textContent = t('tourContest', { parent: k, entrants: contest.map(who).join(', '), winner: winner.index + 1 });
          }
        }),
      leave: () => hooks.markPopulation(null),
    },
    {
      key: 'crossover',
      title: 'tourCrossoverTitle',
      text: 'tourCrossoverText',
      target: () => hooks.populationCard,
      enter: () => populationMarks(false),
      live: (box) =>
        gaLive(box, (l) => {
          const said = t('tourCrossoverNow', { child: l.child + 1, g: l.generation + 2, a: l.a.index + 1, b: l.b.index + 1, fromA: l.fromA, fromB: l.fromB });
          el('p', '', box).textContent = said;
          box.append(geneStrip({ genes: l.genes, realCount: l.realCount, weightCount: l.weightCount, mutation: false }, said));
        }),
      leave: () => hooks.markPopulation(null),
    },
    {
      key: 'mutation',
      title: 'tourMutationTitle',
      text: 'tourMutationText',
      target: () => hooks.populationCard,
      enter: () => populationMarks(false),
      live: (box) =>
        gaLive(box, (l) => {
          const said = t('tourMutationNow', { child: l.child + 1, n: l.mutatedReal + l.mutatedWeights + l.mutatedAnkle, real: l.mutatedReal, weights: l.mutatedWeights, of: l.genes.length });
          el('p', '', box).textContent = said;
          box.append(geneStrip({ genes: l.genes, realCount: l.realCount, weightCount: l.weightCount, mutation: true }, said));
        }),
      leave: () => hooks.markPopulation(null),
    },
  ];
  const GA_FIRST = steps.findIndex((s) => s.key === 'selection');

  function render(): void {
    const s = steps[at];
    if (!s) return;
    count.textContent = t('tourStepOf', { i: at + 1, n: steps.length });
    title.textContent = t(s.title);
    text.textContent = t(s.text);
    live.replaceChildren();
    s.live?.(live);
    back.textContent = t('tourBack');
    back.disabled = at === 0;
    next.textContent = at === steps.length - 1 ? t('tourDone') : t('tourNext');
    close.textContent = t('tourClose');
  }

  function go(to: number): void {
    const was = steps[at];
    was?.leave?.();
    was?.target().classList.remove('tour-target');
    at = Math.max(0, Math.min(steps.length - 1, to));
    const s = steps[at]!;
    s.enter?.();
    const target = s.target();
    target.classList.add('tour-target');
    render();
    target.scrollIntoView({ block: 'start', behavior: 'instant' });
    title.focus({ preventScroll: true });
  }

  function open(): void {
    if (at >= 0) {
      title.focus();
      return;
    }
    opener = document.activeElement instanceof HTMLElement && document.activeElement !== document.body ? document.activeElement : entry;
    dialog.hidden = false;
    document.documentElement.dataset.tour = 'open';
    // The live lines follow the page a few times a second (the sensor ring moves on every 1.5 s).
    let ticks = 0;
    timer = window.setInterval(() => {
      if (++ticks % 6 === 0) ring++;
      const s = steps[at];
      if (s?.live && at < GA_FIRST) {
        live.replaceChildren();
        s.live(live);
      }
    }, 250);
    go(0);
  }

  function closeTour(): void {
    if (at < 0) return;
    const s = steps[at]!;
    s.leave?.();
    s.target().classList.remove('tour-target');
    at = -1;
    clearInterval(timer);
    dialog.hidden = true;
    delete document.documentElement.dataset.tour;
    (opener?.isConnected ? opener : entry).focus();
  }

  entry.addEventListener('click', open);
  back.addEventListener('click', () => go(at - 1));
  next.addEventListener('click', () => (at === steps.length - 1 ? closeTour() : go(at + 1)));
  close.addEventListener('click', closeTour);
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && at >= 0) {
      e.preventDefault();
      closeTour();
    }
  });
  const relabel = (): void => {
    entry.textContent = t('tourEntry');
    render();
  };
  relabel();
  onLangChange(relabel);

  Object.defineProperty(window, '__sanwalkTour', {
    get: (): TourStatus => Object.freeze({ open: at >= 0, step: at, steps: steps.length, key: steps[at]?.key ?? '', lesson }),
    configurable: false,
    enumerable: true,
  });
  return { open, close: closeTour };
}
