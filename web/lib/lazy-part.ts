// A part of the page the first screen does not need loads its code when it is first needed:
// when its card comes within a screen of the viewport (when-near.ts), when a person is about to
// use it (a pointer over it, the focus in it), or when it is asked for (a press, a run's first
// generation), whichever comes first. Its code is a chunk of its own (a dynamic import), which
// the offline worker precaches like every built file. If the chunk cannot load (offline before
// it was ever cached, a damaged deployment), the part's card says so, once, in plain words.
import { el } from './dom';
import { t, type MessageKey } from './i18n';
import { whenNear } from './when-near';

export interface LazyPart<T> {
  /** The part, loaded first if it is not yet; rejects (the card has said why) if its code
   *  could not load. */
  get(): Promise<T>;
  /** The part once it has loaded, else null. */
  readonly loaded: T | null;
}

export interface LazyPartOptions {
  /** Loads once this element comes within a screen of the viewport. */
  near?: Element;
  /** Loads once a pointer goes over or presses this element, or the focus goes into it. */
  hint?: Element;
  /** Says in the part's card that it could not load. */
  failed(text: string): void;
}

/** A person about to use something: a pointer over it or pressing it, the focus in it. */
const HINTS = ['pointerover', 'pointerdown', 'focusin'] as const;

/** Calls `go` once, on the first hint (a pointer over or a press on, the focus into) at any of
 *  `elements`. */
export function onFirstHint(elements: readonly Element[], go: () => void): void {
  const once = (): void => {
    for (const e of elements) for (const type of HINTS) e.removeEventListener(type, once);
    go();
  };
  for (const e of elements) for (const type of HINTS) e.addEventListener(type, once, { passive: true });
}

export function lazyPart<T>(load: () => Promise<T>, options: LazyPartOptions): LazyPart<T> {
  let loaded: T | null = null;
  let pending: Promise<T> | null = null;
  const get = (): Promise<T> => {
    pending ??= load().then(
      (part) => {
        loaded = part;
        return part;
      },
      (error: unknown) => {
        // A module that failed to load stays failed until the page is loaded again.
        options.failed(t('partLoadFailed'));
        throw error;
      },
    );
    return pending;
  };
  const soon = (): void => void get().catch(() => undefined);
  if (options.near) void whenNear(options.near).near.then(soon);
  if (options.hint) onFirstHint([options.hint], soon);
  return {
    get,
    get loaded() {
      return loaded;
    },
  };
}

/** A card whose code loads later (as `lazyPart`, once it nears the viewport or a pointer or the
 *  focus comes to it, or `get()` asks): until then it shows its title alone, so it is never an
 *  empty box; once its code is in, `mount` builds the card in its place. If the code cannot
 *  load, the title stays and the card's error line (`failed`) says so. */
export function lazyCard<M, T>(card: HTMLElement, title: MessageKey, load: () => Promise<M>, mount: (module: M) => T, failed: (text: string) => void): LazyPart<T> {
  const head = el('div', 'card-head', card);
  const h2 = el('h2', '', head);
  h2.dataset.i18n = title;
  h2.textContent = t(title);
  card.setAttribute('aria-busy', 'true');
  return lazyPart(
    async () => {
      const module = await load();
      card.removeAttribute('aria-busy');
      head.remove();
      return mount(module);
    },
    { near: card, hint: card, failed },
  );
}
