// The network card as the page holds it: the view itself (network-view.ts, its styles) loads at
// once on a wide screen, where the card sits beside the walker, and on a phone (the walker, its
// numbers and the run's controls come first) when the card first comes within a screen of the
// viewport (lib/lazy-part.ts), or a test reads its status. Until then the card
// shows its title and keeps what it is told (the walk on show, the walker's clock), so the view
// starts on the walker's frame.
import type { NetworkWalk } from '../evolve/worker/facade';
import { lazyCard } from '../lib/lazy-part';
import type { WalkerPart } from '../walker/shared/playback';
import type { NetworkStatus, NetworkView } from './network-view';

/** Where the card sits beside the walker (app/layout.css; below it, a phone's order). */
const WIDE = '(min-width: 700px)';

/** The walker view's playback as it reports it. */
type Playback = Parameters<NetworkView['follow']>[0];

/** What the status says before the view's code is in: nothing drawn yet. */
const NOT_DRAWN: NetworkStatus = Object.freeze({ frame: -1, frames: 0, time: 0, lit: '', targets: Object.freeze([]), circles: 0, connections: 0, focused: '', weights: Object.freeze([]) });

export interface NetworkCard {
  setWalk(walk: NetworkWalk | null): void;
  follow(p: Playback): void;
  ownClock(): void;
  /** The view's status, and a request for the view (as a test reads it, so it is drawn). */
  status(): NetworkStatus;
  /** The view once its code is in, else null (the tests drive it frame by frame). */
  readonly loaded: NetworkView | null;
}

/** `mark` is told the walker part of the node pointed at; `failed` says in the card that the
 *  view's code could not load. */
export function mountNetworkCard(card: HTMLElement, mark: (part: WalkerPart | null) => void, failed: (text: string) => void): NetworkCard {
  let walk: NetworkWalk | null = null;
  let clock: Playback | 'own' | null = null;
  const part = lazyCard(
    card,
    'networkTitle',
    () => import('./network-view'),
    (m) => {
      const view = new m.NetworkView(card, mark);
      if (walk) view.setWalk(walk);
      if (clock === 'own') view.ownClock();
      else if (clock) view.follow(clock);
      return view;
    },
    failed,
  );
  const ask = (): void => void part.get().catch(() => undefined);
  // Beside the walker (a wide screen, an embed that asks for it): part of the first screen, at once.
  if (matchMedia(WIDE).matches || document.documentElement.dataset.show === 'network') ask();
  return {
    setWalk(w) {
      walk = w;
      part.loaded?.setWalk(w);
    },
    follow(p) {
      clock = p;
      part.loaded?.follow(p);
    },
    ownClock() {
      clock = 'own';
      part.loaded?.ownClock();
    },
    status() {
      if (part.loaded) return part.loaded.status();
      ask();
      return NOT_DRAWN;
    },
    get loaded() {
      return part.loaded;
    },
  };
}
