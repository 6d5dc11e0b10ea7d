// "How it works": a short guided look at one generation over the live page. It points at the
// walker (its touch and angle sensors ringed on it, as the view marks a part), the network as it
// lights, the actuators' target angles, one walk's fitness, then at the population view for one
// generation of the run: the tournaments that chose a child's parents, the genes it took from
// each (uniform crossover) and those mutation changed, all from the kernel's record of that
// breeding (steps.ts). A non-modal dialog: focus goes to each step's heading, Next/Back/Close,
// Escape closes and focus goes back where it came from. The page hands it hooks; it imports no
// other capability.
import { el } from '../lib/dom';
import { onLangChange, t } from '../lib/i18n';
import { childLesson, type BredGeneration, type ChildLesson } from './lesson';
import { generationSteps, walkerSteps, type Step, type StepState, type TourHooks } from './steps';
import './tour.css';

export type { TourHooks } from './steps';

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

/** The live lines' refresh (ms), and how many refreshes the sensor ring stays on a part. */
const TICK_MS = 250;
const RING_TICKS = 6;

function button(className: string, parent: HTMLElement): HTMLButtonElement {
  const b = el('button', className, parent);
  b.type = 'button';
  return b;
}

export class Tour {
  private readonly dialog: HTMLElement;
  private readonly count: HTMLElement;
  private readonly title: HTMLElement;
  private readonly text: HTMLElement;
  private readonly live: HTMLElement;
  private readonly back: HTMLButtonElement;
  private readonly next: HTMLButtonElement;
  private readonly close: HTMLButtonElement;
  private readonly steps: Step[];
  /** The first of the generation's steps (which keep the generation they show). */
  private readonly gaFirst: number;
  private readonly state: StepState;
  private at = -1;
  private opener: HTMLElement | null = null;
  private timer = 0;
  /** The tour started a run and pauses it at its first bred generation. */
  private pauseAtBred = false;

  /** `entry`: the "How it works" button (tour-entry.ts), which opens the tour. */
  constructor(
    private readonly hooks: TourHooks,
    readonly entry: HTMLButtonElement,
  ) {
    this.dialog = el('section', 'tour');
    this.dialog.id = 'tour';
    this.dialog.setAttribute('role', 'dialog');
    this.dialog.setAttribute('aria-modal', 'false');
    this.dialog.setAttribute('aria-labelledby', 'tour-title');
    this.dialog.hidden = true;
    this.count = el('p', 'tour-count', this.dialog);
    this.title = el('h2', 'tour-title', this.dialog);
    this.title.id = 'tour-title';
    this.title.tabIndex = -1;
    this.text = el('p', 'tour-text', this.dialog);
    this.live = el('div', 'tour-live', this.dialog);
    this.live.setAttribute('aria-live', 'polite');
    const nav = el('div', 'tour-nav', this.dialog);
    this.back = button('tour-back', nav);
    this.next = button('tour-next primary', nav);
    this.close = button('tour-close', nav);
    document.body.append(this.dialog);
    this.state = {
      ring: 0,
      lesson: null,
      startRun: () => {
        this.pauseAtBred = hooks.startRun();
        return this.pauseAtBred;
      },
      refocus: () => this.title.focus(),
    };
    const walker = walkerSteps(hooks, this.state);
    this.gaFirst = walker.length;
    this.steps = [...walker, ...generationSteps(hooks, this.state)];
    this.takeBred(hooks.bred());
    hooks.onBred((g) => this.bred(g));
    this.listen();
    onLangChange(() => this.relabel());
    this.relabel();
  }

  status(): TourStatus {
    return Object.freeze({ open: this.at >= 0, step: this.at, steps: this.steps.length, key: this.steps[this.at]?.key ?? '', lesson: this.state.lesson });
  }

  open(): void {
    if (this.at >= 0) {
      this.title.focus();
      return;
    }
    const active = document.activeElement;
    this.opener = active instanceof HTMLElement && active !== document.body ? active : this.entry;
    this.dialog.hidden = false;
    document.documentElement.dataset.tour = 'open';
    // The walker's steps follow the page a few times a second (the ring moves on every 1.5 s).
    let ticks = 0;
    this.timer = window.setInterval(() => {
      if (++ticks % RING_TICKS === 0) this.state.ring++;
      if (this.at >= 0 && this.at < this.gaFirst) this.drawLive();
    }, TICK_MS);
    this.go(0);
  }

  shut(): void {
    if (this.at < 0) return;
    this.leave();
    this.at = -1;
    clearInterval(this.timer);
    this.dialog.hidden = true;
    delete document.documentElement.dataset.tour;
    (this.opener?.isConnected ? this.opener : this.entry).focus();
  }

  private listen(): void {
    this.back.addEventListener('click', () => this.go(this.at - 1));
    this.next.addEventListener('click', () => (this.at === this.steps.length - 1 ? this.shut() : this.go(this.at + 1)));
    this.close.addEventListener('click', () => this.shut());
    document.addEventListener('keydown', (e) => {
      if (e.key !== 'Escape' || this.at < 0) return;
      e.preventDefault();
      this.shut();
    });
  }

  /** A generation bred: the child to follow, unless the generation's steps are showing one. */
  private bred(g: BredGeneration): void {
    if (this.at >= this.gaFirst && this.state.lesson) return;
    this.takeBred(g);
    if (this.at >= this.gaFirst) {
      this.steps[this.at]!.enter?.();
      this.render();
    }
  }

  private takeBred(g: BredGeneration | null): void {
    const l = g && childLesson(g);
    if (!l) return;
    this.state.lesson = l;
    if (this.pauseAtBred) {
      this.pauseAtBred = false;
      this.hooks.pauseRun();
    }
  }

  private leave(): void {
    const s = this.steps[this.at];
    s?.leave?.();
    s?.target().classList.remove('tour-target');
  }

  private go(to: number): void {
    this.leave();
    this.at = Math.max(0, Math.min(this.steps.length - 1, to));
    const s = this.steps[this.at]!;
    s.enter?.();
    const target = s.target();
    target.classList.add('tour-target');
    this.render();
    target.scrollIntoView({ block: 'start', behavior: 'instant' });
    this.title.focus({ preventScroll: true });
  }

  private drawLive(): void {
    this.live.replaceChildren();
    this.steps[this.at]?.live?.(this.live);
  }

  private render(): void {
    const s = this.steps[this.at];
    if (!s) return;
    this.count.textContent = t('tourStepOf', { i: this.at + 1, n: this.steps.length });
    this.title.textContent = t(s.title);
    this.text.textContent = t(s.text);
    this.drawLive();
    this.back.textContent = t('tourBack');
    this.back.disabled = this.at === 0;
    this.next.textContent = this.at === this.steps.length - 1 ? t('tourDone') : t('tourNext');
    this.close.textContent = t('tourClose');
  }

  private relabel(): void {
    this.render();
  }
}

/** The tour opened from `entry` (its status for tests is published by tour-entry.ts). */
export function mountTour(hooks: TourHooks, entry: HTMLButtonElement): Tour {
  return new Tour(hooks, entry);
}
