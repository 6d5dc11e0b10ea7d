// Offline after a first visit, and installable, in Chromium: after one visit the service worker
// has cached the built site; with the server gone and the browser offline, a reload shows the
// app, a 100 x 5 run completes, a share link replays and the saved gaits are listed. The manifest
// and the worker make the page installable (Chromium's own check). A new deployment is noticed
// and offered, and taken only when asked (Chromium and Firefox). Inside a frame on another origin
// the player still walks.
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import puppeteer, { type Browser } from 'puppeteer-core';
import { afterAll, describe, expect, it } from 'vitest';
import { firefoxPath } from '../../scripts/browsers.mjs';
import { serveStatic, type StaticServer } from '../../scripts/static-server.mjs';
import { CHROMIUM, SUB_PATH, waitForShared, waitForShown, waitForState, watchProblems } from '../support/browser';
import { ROOT } from '../support/kernel-node';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.7)!.code;

const cleanups: (() => Promise<void>)[] = [];
afterAll(async () => {
  for (const c of cleanups.reverse()) await c();
});

/** A fresh browser profile (its own service workers and storage) and a copy of dist/ served
 *  under the sub-path, so a test can change the deployment or take the server away. */
async function fresh(): Promise<{ context: BrowserContext; server: StaticServer; dist: string }> {
  const dist = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-dist-'));
  if (!fs.existsSync(path.join(ROOT, 'dist', 'sw.js'))) throw new Error('dist/sw.js is missing: run `npx vite build` first');
  fs.cpSync(path.join(ROOT, 'dist'), dist, { recursive: true });
  const server = await serveStatic(dist, { prefix: SUB_PATH });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  let closed = false;
  cleanups.push(async () => {
    await context.close();
    if (!closed) await server.close();
    fs.rmSync(profile, { recursive: true, force: true });
    fs.rmSync(dist, { recursive: true, force: true });
  });
  const close = server.close;
  server.close = async () => {
    closed = true;
    await close();
  };
  return { context, server, dist };
}

/** Waits until this page's service worker is active: every file of the build is cached. */
async function waitForCached(page: Page): Promise<void> {
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
  });
}

async function waitForApp(page: Page): Promise<void> {
  await waitForState(page, ['ready'], 60_000);
  await page.waitForFunction(() => ((window as unknown as { __sanwalkShown?: { code: string } }).__sanwalkShown?.code ?? '') !== '', undefined, { timeout: 60_000 });
}

describe('offline after a first visit', () => {
  it('is installable, and with no network a reload shows the app, a 100 x 5 run completes, a link replays, the saved gaits are listed', async () => {
    const { context, server } = await fresh();
    const page = await context.newPage();
    await page.goto(`${server.url}?lang=en`);
    await waitForApp(page);
    // Something to find again offline: the walk on show, saved.
    await page.waitForFunction(() => !(document.querySelector('#b-save-gait') as HTMLButtonElement | null)?.disabled, undefined, { timeout: 10_000 });
    await page.locator('#b-save-gait').click();
    await page.waitForFunction(() => document.querySelectorAll('#saved-list .saved-item').length === 1, undefined, { timeout: 10_000 });
    const saved = await page.locator('#saved-list .saved-item').getAttribute('data-code');
    await waitForCached(page);

    // Installable by Chromium's own rules (a manifest with a name, a start URL in scope, 192 and
    // 512 px icons that load, standalone display, a service worker controlling the page).
    const cdp = await context.newCDPSession(page);
    const manifest = (await cdp.send('Page.getAppManifest')) as { url: string; errors: unknown[] };
    expect(manifest.url).toBe(`${server.url}manifest.webmanifest`);
    expect(manifest.errors).toEqual([]);
    const installability = (await cdp.send('Page.getInstallabilityErrors')) as { installabilityErrors: { errorId: string }[] };
    expect(installability.installabilityErrors.map((e) => e.errorId)).toEqual([]);
    await cdp.detach();

    // No network: the server is gone and the browser is offline.
    await server.close();
    await context.setOffline(true);
    await expect(fetch(server.url)).rejects.toThrow();
    const problems = watchProblems(page);
    await page.reload();
    await waitForApp(page);
    await expect(page.locator('#b-evolve').isVisible()).resolves.toBe(true);
    await page.waitForFunction((code) => [...document.querySelectorAll<HTMLElement>('#saved-list .saved-item')].some((e) => e.dataset.code === code), saved, { timeout: 20_000 });

    // A run of 100 individuals for 5 generations, from a link with its settings.
    await page.goto(`${server.url}?lang=en&pop=100&gens=5&seed=1&workers=2`);
    await waitForState(page, ['ready'], 60_000);
    await page.locator('#b-evolve').click();
    const done = await waitForState(page, ['done'], 240_000);
    expect(done.history.length).toBe(5);
    expect(done.bestCode).not.toBe('');

    // A shared walk replays, and the Japanese page has its words.
    await page.goto(`${server.url}?lang=ja#g=${CODE}`);
    await waitForShared(page, CODE);
    await waitForShown(page, CODE);
    await expect(page.locator('#b-evolve').textContent()).resolves.not.toBe('Evolve');
    expect(problems.pageErrors).toEqual([]);
    await page.close();
  });
});

/** A copy of dist/ served under the sub-path, to be changed as a new deployment would be. */
async function deployment(): Promise<{ server: StaticServer; dist: string }> {
  const dist = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-dist-'));
  fs.cpSync(path.join(ROOT, 'dist'), dist, { recursive: true });
  const server = await serveStatic(dist, { prefix: SUB_PATH });
  cleanups.push(async () => {
    await server.close();
    fs.rmSync(dist, { recursive: true, force: true });
  });
  return { server, dist };
}

// Driven through puppeteer-core: under Playwright, Chromium's update check of a registered worker
// waits on the test's own hold on service workers and never runs, which is not what a person's
// browser does.
describe('a new deployment', () => {
  for (const name of ['chromium', 'firefox'] as const) {
    it(`is noticed and offered, and taken only when asked (${name})`, async () => {
      const { server, dist } = await deployment();
      const browser: Browser =
        name === 'chromium'
          ? await puppeteer.launch({ executablePath: CHROMIUM, headless: true, args: ['--no-sandbox', '--disable-gpu'] })
          : await puppeteer.launch({ browser: 'firefox', executablePath: firefoxPath(), headless: true });
      cleanups.push(() => browser.close());
      const page = await browser.newPage();
      const ready = async (): Promise<void> => {
        await page.waitForFunction(() => (window as unknown as { __sanwalk?: { state: string } }).__sanwalk?.state === 'ready', { timeout: 60_000 });
      };
      await page.goto(`${server.url}?lang=en`);
      await ready();
      await page.evaluate(async () => {
        await navigator.serviceWorker.ready;
      });
      await page.waitForFunction(() => navigator.serviceWorker.controller !== null, { timeout: 20_000 });
      // The next deployment: a worker whose precache list differs (one revision changed).
      const sw = path.join(dist, 'sw.js');
      fs.writeFileSync(sw, fs.readFileSync(sw, 'utf8').replace(/url:"index\.html",revision:"[0-9a-f]+"/, 'url:"index.html",revision:"0000"'));
      expect(fs.readFileSync(sw, 'utf8')).toContain('revision:"0000"');
      await page.reload();
      await ready();
      await page.waitForSelector('#update-offer', { visible: true, timeout: 90_000 });
      expect(await page.$eval('#update-offer', (e) => e.textContent)).toContain('A new version of sanwalk is ready.');
      // Not taken until asked: the new worker waits.
      expect(await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.waiting != null)).toBe(true);
      await page.evaluate(() => {
        (window as unknown as { __beforeUpdate: boolean }).__beforeUpdate = true;
      });
      await Promise.all([page.waitForNavigation({ timeout: 30_000 }), page.click('#update-offer button.update-reload')]);
      await ready();
      const after = await page.evaluate(async () => {
        const r = await navigator.serviceWorker.getRegistration();
        return { reloaded: !(window as unknown as { __beforeUpdate?: boolean }).__beforeUpdate, waiting: r?.waiting ?? null, offer: document.getElementById('update-offer') !== null };
      });
      expect(after).toEqual({ reloaded: true, waiting: null, offer: false });
      await page.close();
    });
  }
});

describe('inside a frame on another origin', () => {
  it('the embedded player walks', async () => {
    const { context, server } = await fresh();
    // The course page: another origin (localhost, not 127.0.0.1) framing the player.
    const embed = `${server.url}?embed=1&lang=en#g=${CODE}`;
    const course = http.createServer((_req, res) => {
      res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
      res.end(`<!doctype html><title>course</title><iframe src="${embed}" width="640" height="480" title="sanwalk"></iframe>`);
    });
    await new Promise<void>((resolve) => course.listen(0, '127.0.0.1', resolve));
    cleanups.push(
      () =>
        new Promise((resolve) => {
          course.closeAllConnections();
          course.close(() => resolve());
        }),
    );
    const port = (course.address() as { port: number }).port;
    const page = await context.newPage();
    const problems = watchProblems(page);
    await page.goto(`http://localhost:${port}/`);
    const frame = await (await page.waitForSelector('iframe')).contentFrame();
    if (!frame) throw new Error('no frame');
    await frame.waitForFunction(
      (code) => {
        const s = (window as unknown as { __sanwalkShown?: { code: string; replay: unknown } }).__sanwalkShown;
        return s?.code === code && s.replay !== null;
      },
      CODE,
      { timeout: 60_000 },
    );
    expect(new URL(frame.url()).origin).not.toBe(new URL(page.url()).origin);
    // Its worker registered in the frame's own (partitioned) storage, or was refused; either way
    // the player works and nothing failed.
    await frame.waitForFunction(() => ['ready', 'failed'].includes((window as unknown as { __sanwalkOffline?: () => string }).__sanwalkOffline?.() ?? ''), undefined, { timeout: 60_000 });
    await expect(frame.evaluate(() => (window as unknown as { __sanwalkShown: { code: string } }).__sanwalkShown.code)).resolves.toBe(CODE);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });
});
