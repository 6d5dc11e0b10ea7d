// sanwalk's page entry: styles, then the app. If start-up itself fails, say so on the page
// instead of leaving it blank.
import './app/style.css';
import { startApp } from './app/app';
import { errorMessage } from './lib/errors';
import { registerOffline } from './lib/offline';

startApp().catch((error: unknown) => {
  const box = document.getElementById('messages') ?? document.body;
  const message = document.createElement('div');
  message.className = 'message';
  message.textContent = `sanwalk could not start: ${errorMessage(error)}`;
  box.append(message);
  throw error;
});
// Offline after this visit: the service worker is registered once the page has loaded and gone
// idle, so its caching never competes with the first screen.
registerOffline();
