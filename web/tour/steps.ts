// The tour's steps: the walker (its sensors ringed), the network lighting, the actuators'
// targets, one walk's fitness, each read live from the page; then selection, crossover and
// mutation of one child of the run's generation, from the kernel's record of that breeding.
import { el } from '../lib/dom';
import { lang, t, type MessageKey } from '../lib/i18n';
import type { WalkerPart } from '../walker/shared/playback';
import { geneStrip } from './gene-strip';
import type { BredGeneration, ChildLesson, Individual } from './lesson';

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

export interface Step {
  key: string;
  title: MessageKey;
  text: MessageKey;
  target(): HTMLElement;
  /** The step's live part (redrawn a few times a second while it is on show, for the walker's
   *  steps; once, and again when a generation comes, for the generation's). */
  live?(box: HTMLElement): void;
  enter?(): void;
  leave?(): void;
}

/** What the steps share with the tour: the sensor ring's turn, the child followed, and how to ask
 *  for a generation. */
export interface StepState {
  ring: number;
  lesson: ChildLesson | null;
  /** Starts a run for the generation steps; false: it cannot start now. */
  startRun(): boolean;
  /** Focus back to the step's heading. */
  refocus(): void;
}

const SENSOR_PARTS: { part: WalkerPart; key: MessageKey }[] = [
  { part: { leg: 0, joint: 'foot' }, key: 'tourRingTouch' },
  { part: { leg: 0, joint: 'hip' }, key: 'tourRingHip' },
  { part: { leg: 0, joint: 'knee' }, key: 'tourRingKnee' },
];

const fmt = (x: number, digits: number): string => new Intl.NumberFormat(lang(), { minimumFractionDigits: digits, maximumFractionDigits: digits }).format(x);
const deg = (rad: number): string => `${Math.round((rad * 180) / Math.PI)}°`;
const who = (i: Individual): string => t('tourIndividual', { i: i.index + 1, f: fmt(i.fitness, 2), s: fmt(i.stepLength, 2) });
const line = (box: HTMLElement, text: string): void => {
  el('p', '', box).textContent = text;
};

/** The body, the network, the actuators and one walk's fitness, read from the page as it plays. */
export function walkerSteps(hooks: TourHooks, state: StepState): Step[] {
  return [
    {
      key: 'body',
      title: 'tourBodyTitle',
      text: 'tourBodyText',
      target: () => hooks.viewCard,
      enter: () => (state.ring = 0),
      live(box) {
        const s = SENSOR_PARTS[state.ring % SENSOR_PARTS.length]!;
        hooks.markWalker(s.part);
        line(box, t(s.key));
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
        line(box, n.lit ? t('tourLitNow', { n: lit, of: n.lit.length }) : t('tourNoWalk'));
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
        line(box, a.length === 4 ? t('tourTargetsNow', { lh: deg(a[0]!), lk: deg(a[1]!), rh: deg(a[2]!), rk: deg(a[3]!) }) : t('tourNoWalk'));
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
        line(box, w ? t('tourFitnessNow', { step: fmt(w.stepLength, 2), target: fmt(w.target, 2), fitness: fmt(w.fitness, 2), distance: fmt(w.distance, 1), steps: w.steps }) : t('tourNoWalk'));
      },
    },
  ];
}

/** A generation step's live part: the child's, or (no generation yet) a button that runs one. */
function withLesson(state: StepState, box: HTMLElement, draw: (l: ChildLesson) => void): void {
  if (state.lesson) {
    draw(state.lesson);
    return;
  }
  const p = el('p', 'tour-wait', box);
  p.textContent = t('tourNeedsRun');
  const b = el('button', 'tour-run', box);
  b.type = 'button';
  b.textContent = t('tourRunOne');
  b.addEventListener('click', () => {
    p.textContent = state.startRun() ? t('tourRunning') : t('tourCannotRun');
    b.remove();
    state.refocus();
  });
}

/** Selection, crossover and mutation of one child, marked on the population view. */
export function generationSteps(hooks: TourHooks, state: StepState): Step[] {
  const marks = (withContests: boolean): void => {
    const l = state.lesson;
    hooks.markPopulation(l && { generation: l.generation + 1, entrants: withContests ? [...l.contestA, ...l.contestB].map((i) => i.index) : [], a: l.a.index, b: l.b.index });
  };
  const strip = (box: HTMLElement, l: ChildLesson, mutation: boolean, said: string): void => {
    line(box, said);
    box.append(geneStrip({ genes: l.genes, realCount: l.realCount, weightCount: l.weightCount, mutation }, said));
  };
  const unmark = (): void => hooks.markPopulation(null);
  return [
    {
      key: 'selection',
      title: 'tourSelectionTitle',
      text: 'tourSelectionText',
      target: () => hooks.populationCard,
      enter: () => marks(true),
      live: (box) =>
        withLesson(state, box, (l) => {
          line(box, t('tourElites', { g: l.generation + 1, n: l.elites, size: l.size }));
          const list = el('ul', 'tour-contests', box);
          for (const [k, contest, winner] of [
            ['A', l.contestA, l.a],
            ['B', l.contestB, l.b],
          ] as const) {
            const li = el('li', `tour-parent-${k.toLowerCase()}`, list);
            li.textContent = t('tourContest', { parent: k, entrants: contest.map(who).join(', '), winner: winner.index + 1 });
          }
        }),
      leave: unmark,
    },
    {
      key: 'crossover',
      title: 'tourCrossoverTitle',
      text: 'tourCrossoverText',
      target: () => hooks.populationCard,
      enter: () => marks(false),
      live: (box) =>
        withLesson(state, box, (l) => strip(box, l, false, t('tourCrossoverNow', { child: l.child + 1, g: l.generation + 2, a: l.a.index + 1, b: l.b.index + 1, fromA: l.fromA, fromB: l.fromB }))),
      leave: unmark,
    },
    {
      key: 'mutation',
      title: 'tourMutationTitle',
      text: 'tourMutationText',
      target: () => hooks.populationCard,
      enter: () => marks(false),
      live: (box) =>
        withLesson(state, box, (l) =>
          strip(box, l, true, t('tourMutationNow', { child: l.child + 1, n: l.mutatedReal + l.mutatedWeights + l.mutatedAnkle, real: l.mutatedReal, weights: l.mutatedWeights, of: l.genes.length })),
        ),
      leave: unmark,
    },
  ];
}
