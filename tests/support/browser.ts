// Real Chromium (Debian's, through playwright-core) against the production build in dist/,
// served by our own static server under a sub-path, as a static host would serve it.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium, type BrowserContext, type ConsoleMessage, type Page } from 'playwright-core';
import { serveStatic, type StaticServer } from '../../scripts/static-server.mjs';
import { ROOT } from './kernel-node';

export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
export const SUB_PATH = '/sub/dir/';

export interface Site {
  server: StaticServer;
  context: BrowserContext;
  /** The browser's profile directory (its `--user-data-dir`): what finds its processes. */
  profile: string;
  close(): Promise<void>;
}

/** The built site in a fresh Chromium profile. `serviceWorkers: 'block'` for a test that routes
 *  the page's own requests: once the site's service worker controls a page, it answers from its
 *  cache and `page.route` never sees those requests. */
export async function openSite(viewport = { width: 1280, height: 800 }, options: { serviceWorkers?: 'allow' | 'block' } = {}): Promise<Site> {
  const dist = path.join(ROOT, 'dist');
  if (!fs.existsSync(path.join(dist, 'index.html'))) throw new Error('dist/index.html is missing: run `npx vite build` first');
  const server = await serveStatic(dist, { prefix: SUB_PATH });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport,
    serviceWorkers: options.serviceWorkers ?? 'allow',
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  return {
    server,
    context,
    profile,
    async close() {
      await context.close();
      await server.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

/** Everything that went wrong on a page: console errors, page errors, failed or 4xx/5xx requests. */
export interface PageProblems {
  console: string[];
  pageErrors: string[];
  failedRequests: string[];
}

export function watchProblems(page: Page): PageProblems {
  const problems: PageProblems = { console: [], pageErrors: [], failedRequests: [] };
  page.on('console', (m: ConsoleMessage) => {
    if (m.type() === 'error') problems.console.push(m.text());
  });
  page.on('pageerror', (e) => problems.pageErrors.push(e.message));
  page.on('requestfailed', (r) => problems.failedRequests.push(`${r.url()} ${r.failure()?.errorText ?? ''}`));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.failedRequests.push(`${r.url()} ${r.status()}`);
  });
  return problems;
}

export interface Status {
  state: string;
  generation: number;
  history: { generation: number; best: number; mean: number; stepLength: number; distance: number }[];
  bestCode: string;
  workerEvaluations: number[];
  evaluationsSaved: number;
  bestMetrics: Record<string, number | string> | null;
  error: string;
}

export function status(page: Page): Promise<Status> {
  return page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalk: unknown }).__sanwalk)) as never);
}

/** Waits until `check` (run in the page, and awaited there) gives a truthy value, and returns
 *  it. For an async check: `page.waitForFunction` does not await its predicate, and the promise
 *  an async predicate returns is truthy, so it would pass at once. */
export async function waitForAsync<R>(page: Page, check: () => Promise<R>, { timeout, polling = 100 }: { timeout: number; polling?: number }): Promise<R> {
  const until = Date.now() + timeout;
  for (;;) {
    const last = await page.evaluate(check);
    if (last) return last;
    if (Date.now() > until) throw new Error(`waited ${timeout} ms: the page's check still gave ${JSON.stringify(last)}`);
    await page.waitForTimeout(polling);
  }
}

/** Waits until the run reaches one of the states; fails early, with the page's message, on 'error'. */
export async function waitForState(page: Page, states: string[], timeout: number): Promise<Status> {
  await page.waitForFunction(
    (wanted) => {
      const s = (window as unknown as { __sanwalk?: { state: string } }).__sanwalk;
      return s !== undefined && (wanted.includes(s.state) || s.state === 'error');
    },
    states,
    { timeout, polling: 100 },
  );
  const s = await status(page);
  if (s.state === 'error' && !states.includes('error')) throw new Error(`page reported an error: ${s.error}`);
  return s;
}

/** Waits until the page shows `code` with its 20 s replay measured (`window.__sanwalkShown`). */
export async function waitForShown(page: Page, code: string, timeout = 60_000): Promise<void> {
  await page.waitForFunction(
    (c) => {
      const s = (window as unknown as { __sanwalkShown?: { code: string; replay: unknown } }).__sanwalkShown;
      return s !== undefined && s.code === c && s.replay !== null;
    },
    code,
    { timeout, polling: 50 },
  );
}

/** Waits until the stride strip of `code` is drawn and every image on the page has finished
 *  loading: a test that navigates away before then cuts off the strip's blob: load itself
 *  (net::ERR_ABORTED), which is the test's doing, not the page's. */
export async function waitForStrip(page: Page, code: string, timeout = 60_000): Promise<void> {
  await page.waitForFunction(
    (c) => {
      const s = (window as unknown as { __sanwalkShown?: { strip: { code: string } } }).__sanwalkShown;
      return s !== undefined && s.strip.code === c && [...document.images].every((i) => i.complete);
    },
    code,
    { timeout, polling: 50 },
  );
}

/** Waits until a shared link's gait is open (`window.__sanwalkShare` has its code and numbers). */
export async function waitForShared(page: Page, code: string, timeout = 60_000): Promise<void> {
  await page.waitForFunction(
    (c) => {
      const s = (window as unknown as { __sanwalkShare?: { code: string; metrics: unknown; error: string } }).__sanwalkShare;
      return s !== undefined && ((s.code === c && s.metrics !== null) || s.error !== '');
    },
    code,
    { timeout, polling: 50 },
  );
  const error = await page.evaluate(() => (window as unknown as { __sanwalkShare: { error: string } }).__sanwalkShare.error);
  if (error) throw new Error(`the page could not open the link: ${error}`);
}
