// Offline after a first visit: registers the build's service worker (Workbox's `sw.js`, made by
// vite-plugin-pwa, vite.config.ts) once the first screen is up (main.ts loads this module a few
// seconds after load), so its precaching never competes with the first screen, and offers a new deployment when its worker is waiting ("a new
// version: reload"); the page reloads only when the person takes it, so a run in progress is
// never cut short by an update. Nothing here is needed for the page to work: where service
// workers are off (a private window, a frame whose storage is blocked, the dev server) the page
// simply is not cached.
import { el } from './dom';
import { onLangChange, t } from './i18n';

/** What the page is told. `offer(apply)`: a new version is ready, `apply()` reloads into it.
 *  `ready()`: this visit's files are cached, so the next one works with no network. */
export interface OfflineHooks {
  offer(apply: () => void): void;
  ready?(): void;
}

/** Where tests read the worker's state: 'off' (none), 'installing', 'ready' (cached), 'failed'. */
export type OfflineState = 'off' | 'installing' | 'ready' | 'failed';

let state: OfflineState = 'off';

export function offlineState(): OfflineState {
  return state;
}

/** Registers `./sw.js` and links the web app manifest (main.ts calls it once the first screen
 *  is up). */
export function registerOffline(hooks: OfflineHooks = { offer: offerUpdate }): void {
  Object.defineProperty(window, '__sanwalkOffline', { value: offlineState, configurable: true });
  if (import.meta.env.DEV || !('serviceWorker' in navigator)) return;
  if (!document.querySelector('link[rel="manifest"]')) {
    const link = document.createElement('link');
    link.rel = 'manifest';
    link.href = './manifest.webmanifest';
    document.head.append(link);
  }
  void register(hooks);
}

async function register(hooks: OfflineHooks): Promise<void> {
  const container = navigator.serviceWorker;
  state = 'installing';
  let registration: ServiceWorkerRegistration | undefined;
  try {
    // A returning visit takes the registration it has (in Chromium, registering the same worker
    // again can wait on the worker that is serving this very page); a first one registers.
    registration = (await container.getRegistration('./')) ?? (await container.register('./sw.js'));
  } catch {
    // Refused (storage blocked in a frame, an insecure origin): the page works as before.
    state = 'failed';
    return;
  }
  // A browser that blocks service workers without refusing (an automation switch, some
  // privacy settings) may hand back no registration at all: the page is simply not cached.
  if (!registration) {
    state = 'off';
    return;
  }
  const held = registration;
  let applying = false;
  container.addEventListener('controllerchange', () => {
    // The first worker takes this page over (clientsClaim) with nothing to reload; a waiting one
    // takes over because the person asked for the new version.
    if (applying) location.reload();
  });
  const offer = (worker: ServiceWorker): void =>
    hooks.offer(() => {
      applying = true;
      worker.postMessage({ type: 'SKIP_WAITING' });
    });
  // A worker that is installed while another controls this page is a new deployment.
  const watch = (worker: ServiceWorker): void => {
    const settle = (): void => {
      if (worker.state === 'installed' && container.controller) offer(worker);
      if (worker.state === 'activated' && !container.controller) state = 'ready';
    };
    worker.addEventListener('statechange', settle);
    settle();
  };
  if (held.waiting && container.controller) offer(held.waiting);
  if (held.installing) watch(held.installing);
  held.addEventListener('updatefound', () => {
    if (held.installing) watch(held.installing);
  });
  void container.ready.then(() => {
    state = 'ready';
    hooks.ready?.();
  });
  // A new deployment is looked for at each visit (registering again does not look: the script's
  // URL is the same), and when a page left open for a lesson is looked at again. Offline the
  // look fails quietly: the cached version goes on.
  const look = (): void => void held.update().catch(() => {});
  if (container.controller) look();
  document.addEventListener('visibilitychange', () => {
    if (document.visibilityState === 'visible') look();
  });
}

/** The offer in the page's message area: "A new version of sanwalk is ready", Reload, dismiss. */
export function offerUpdate(apply: () => void, area: HTMLElement | null = document.getElementById('messages')): void {
  if (!area || document.getElementById('update-offer')) return;
  const item = el('div', 'message notice update-offer', area);
  item.id = 'update-offer';
  item.setAttribute('role', 'status');
  const text = el('span', '', item);
  const reload = el('button', 'update-reload', item);
  reload.type = 'button';
  reload.addEventListener('click', () => {
    reload.disabled = true;
    apply();
  });
  const close = el('button', 'dismiss', item);
  close.type = 'button';
  close.textContent = '\u00d7';
  close.addEventListener('click', () => item.remove());
  const relabel = (): void => {
    text.textContent = t('updateReady');
    reload.textContent = t('updateReload');
    close.setAttribute('aria-label', t('dismiss'));
  };
  relabel();
  onLangChange(relabel);
}
