// sanwalk's page entry: styles, then the app. If start-up itself fails, say so on the page
// instead of leaving it blank.
import './lib/page.css';
import { startApp } from './app/app';
import { errorMessage } from './lib/errors';

startApp().catch((error: unknown) => {
  const box = document.getElementById('messages') ?? document.body;
  const message = document.createElement('div');
  message.className = 'message';
  message.textContent = `sanwalk could not start: ${errorMessage(error)}`;
  box.append(message);
  throw error;
});
// Offline after this visit: the service worker's part of the page is loaded and registers the
// worker a few seconds after load, when the page is idle, so neither its code nor its caching
// is part of the first screen.
window.addEventListener(
  'load',
  () =>
    setTimeout(() => {
      const go = (): void => void import('./lib/offline').then((m) => m.registerOffline());
      if ('requestIdleCallback' in window) requestIdleCallback(go, { timeout: 3000 });
      else go();
    }, 8000),
  { once: true },
);
