// Where the browsers for the tests are: one answer for scripts/setup.mjs, the e2e tests and the
// scripts that drive a browser (screenshot, bench, heap). Node built-ins only at the top, since
// setup runs it before node_modules exist.
import fs from 'node:fs';

/** System places of Chromium, in order (Debian's first). */
export const SYSTEM_CHROMIUM = ['/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome', '/usr/bin/google-chrome-stable'];
/** System places of Firefox (Debian's ESR first). */
export const SYSTEM_FIREFOX = ['/usr/bin/firefox-esr', '/usr/bin/firefox'];

function executable(file) {
  try {
    fs.accessSync(file, fs.constants.X_OK);
    return fs.statSync(file).isFile();
  } catch {
    return false;
  }
}

/** Playwright's own Chromium (`npx playwright install chromium`), if it was ever installed. */
async function playwrightChromium() {
  try {
    const { chromium } = await import('playwright-core');
    const file = chromium.executablePath();
    return file && executable(file) ? file : null;
  } catch {
    return null;
  }
}

/**
 * Chromium: `CHROMIUM_PATH` (or the older `CHROMIUM`) if set, else the system's, else
 * Playwright's own install. `{ path, from }`, or `{ path: null, tried }` listing where it looked.
 */
export async function findChromium(env = process.env) {
  const tried = [];
  for (const name of ['CHROMIUM_PATH', 'CHROMIUM']) {
    const file = env[name];
    if (!file) continue;
    if (executable(file)) return { path: file, from: name };
    tried.push(`${name}=${file} (not an executable file)`);
  }
  for (const file of SYSTEM_CHROMIUM) {
    if (executable(file)) return { path: file, from: 'system' };
    tried.push(file);
  }
  const own = await playwrightChromium();
  if (own) return { path: own, from: 'playwright' };
  tried.push("Playwright's own install (npx playwright install chromium)");
  return { path: null, tried };
}

/** Firefox: `FIREFOX_PATH` if set, else the system's (Debian's firefox-esr). */
export function findFirefox(env = process.env) {
  const tried = [];
  if (env.FIREFOX_PATH) {
    if (executable(env.FIREFOX_PATH)) return { path: env.FIREFOX_PATH, from: 'FIREFOX_PATH' };
    tried.push(`FIREFOX_PATH=${env.FIREFOX_PATH} (not an executable file)`);
  }
  for (const file of SYSTEM_FIREFOX) {
    if (executable(file)) return { path: file, from: 'system' };
    tried.push(file);
  }
  return { path: null, tried };
}

/** The message for a browser that is not there. */
export function missingBrowser(name, tried, hint) {
  return `${name} not found (looked at: ${tried.join(', ')}). ${hint}`;
}

/** Chromium's path for a test or script, or an Error saying where it looked and what to do. */
export async function chromiumPath() {
  const found = await findChromium();
  if (found.path) return found.path;
  throw new Error(missingBrowser('Chromium', found.tried, 'Set CHROMIUM_PATH to a Chromium or Chrome binary, or run `npm test` as root on Debian to install it.'));
}

/** Firefox's path for a test, or an Error saying where it looked and what to do. */
export function firefoxPath() {
  const found = findFirefox();
  if (found.path) return found.path;
  throw new Error(missingBrowser('Firefox', found.tried, 'Set FIREFOX_PATH to a Firefox binary, or run `npm test` as root on Debian to install firefox-esr.'));
}
