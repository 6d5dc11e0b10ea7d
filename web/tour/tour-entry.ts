// The "How it works" button in the walker's card heading, on the first screen; the tour itself
// (tour.ts, steps.ts, lesson.ts, gene-strip.ts) is not, so its code loads when first needed
// (lib/lazy-part.ts): as a pointer or the focus comes to the button, or when the tour is opened
// (a press, or `?show=lesson` once the view has settled). A press before the code is in opens
// the tour once it is; if the code cannot load, `failed` says so in the walker's card.
import { el } from '../lib/dom';
import { onLangChange, t } from '../lib/i18n';
import { lazyPart } from '../lib/lazy-part';
import type { TourHooks } from './steps';
import type { TourStatus } from './tour';
import './tour-entry.css';

/** The tour's status (for tests) before its code is in: closed, with no steps yet. */
const NOT_LOADED: TourStatus = Object.freeze({ open: false, step: -1, steps: 0, key: '', lesson: null });

export interface TourEntry {
  /** Opens the tour (its code loaded first if it is not yet). */
  open(): void;
}

export function mountTourEntry(hooks: TourHooks, entryHost: HTMLElement, failed: (text: string) => void): TourEntry {
  const entry = el('button', 'tour-entry', entryHost);
  entry.type = 'button';
  entry.id = 'b-tour';
  const relabel = (): void => {
    entry.textContent = t('tourEntry');
  };
  relabel();
  onLangChange(relabel);
  const tour = lazyPart(() => import('./tour').then((m) => m.mountTour(hooks, entry)), { hint: entry, failed });
  Object.defineProperty(window, '__sanwalkTour', { get: (): TourStatus => tour.loaded?.status() ?? NOT_LOADED, configurable: false, enumerable: true });
  const open = (): void =>
    void tour.get().then(
      (part) => part.open(),
      () => undefined,
    );
  entry.addEventListener('click', open);
  return { open };
}
