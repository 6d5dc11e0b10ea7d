// The parts of the page the first screen does not show load their code when first needed, in
// Chromium: the first screen fetches none of them; a press that comes before a part's code still
// does its job once the code is in; a part whose code cannot load says so on its card; on a phone
// the network view comes as its card nears, showing the walk on show.
import type { Page, Route } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, watchProblems, type Site } from '../support/browser';

/** The built chunks of the parts that load later (Vite names a chunk after its module). */
const LATER = /\/assets\/(menu|tour|gallery-panel|paper-panel|collection-files|network-view)-[\w-]+\.js$/;
const chunk = (name: string): RegExp => new RegExp(`/assets/${name}-[\\w-]+\\.js$`);
const FAILED = 'This part of the page could not load (no network, or the site is incomplete). Reload the page to try again.';

let site: Site;

beforeAll(async () => {
  // The test routes the page's own requests: no service worker may answer them from its cache.
  site = await openSite({ width: 1280, height: 800 }, { serviceWorkers: 'block' });
});

afterAll(async () => {
  await site?.close();
});

/** Opens the page and waits until the kernel is ready and the view is shown; returns the later
 *  parts' chunks fetched so far (and keeps counting into the same list). */
async function open(page: Page, query = 'lang=en'): Promise<string[]> {
  const fetched: string[] = [];
  page.on('request', (r) => {
    const m = LATER.exec(new URL(r.url()).pathname);
    if (m) fetched.push(m[1]!);
  });
  await page.goto(`${site.server.url}?${query}`);
  await page.waitForFunction(
    () => {
      const w = window as unknown as { __sanwalk?: { state: string }; __sanwalkShown?: { view: string } };
      return w.__sanwalk?.state === 'ready' && w.__sanwalkShown?.view !== 'starting';
    },
    undefined,
    { timeout: 90_000 },
  );
  return fetched;
}

/** Holds back the requests `pattern` matches until the returned function is called. */
async function holdBack(page: Page, pattern: RegExp): Promise<() => void> {
  let release: () => void = () => undefined;
  const released = new Promise<void>((resolve) => (release = resolve));
  await page.route(pattern, async (route: Route) => {
    await released;
    await route.continue();
  });
  return release;
}

describe('parts that load later', () => {
  it('the first screen fetches none of them; the Export menu and the tour pressed before their code do their job once it is in', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    const releaseMenu = await holdBack(page, chunk('menu'));
    const releaseTour = await holdBack(page, chunk('tour'));
    const fetched = await open(page);
    // The wide screen's network view sits beside the walker: it is part of the first screen.
    expect(fetched).toEqual(['network-view']);

    await page.locator('#export-menu summary').click();
    await expect(page.locator('.export-panel').innerText()).resolves.toBe('Loading the export menu…');
    expect(await page.locator('button[data-export]').count()).toBe(0);
    releaseMenu();
    await page.locator('button[data-export="bvh"]').waitFor({ timeout: 30_000 });
    expect(await page.locator('button[data-export]').count()).toBe(10);
    // Still open, and following the gait on show (the example walk).
    expect(await page.locator('#export-menu').getAttribute('open')).toBe('');
    await page.waitForFunction(() => !(document.querySelector('button[data-export="bvh"]') as HTMLButtonElement).disabled, undefined, { timeout: 10_000 });
    await page.locator('#export-menu summary').click();

    await page.locator('#b-tour').focus();
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => (window as unknown as { __sanwalkTour: { open: boolean } }).__sanwalkTour.open)).toBe(false);
    releaseTour();
    await page.waitForFunction(() => (window as unknown as { __sanwalkTour: { open: boolean } }).__sanwalkTour.open, undefined, { timeout: 30_000 });
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('tour-title');
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('b-tour');

    // The gallery and paper mode come as their cards near the viewport.
    await page.locator('#paper-mode').scrollIntoViewIfNeeded();
    await page.locator('#b-paper').waitFor({ timeout: 30_000 });
    await page.locator('#gallery-status').waitFor({ timeout: 30_000 });
    expect(fetched).toEqual(expect.arrayContaining(['network-view', 'menu', 'tour', 'gallery-panel', 'paper-panel']));
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it('a part whose code cannot load says so on its card, and the rest of the page works on', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    for (const name of ['menu', 'tour', 'gallery-panel']) await page.route(chunk(name), (route) => route.abort('internetdisconnected'));
    await open(page);
    await page.locator('#export-menu summary').click();
    await expect.poll(() => page.locator('.export-panel').innerText(), { timeout: 10_000 }).toBe(FAILED);
    await page.locator('#export-menu summary').click();
    await page.locator('#b-tour').click();
    await page.locator('#view-message').getByText(FAILED).waitFor({ timeout: 10_000 });
    await page.locator('#gallery').scrollIntoViewIfNeeded();
    await page.locator('#gallery-message').getByText(FAILED).waitFor({ timeout: 10_000 });
    await expect(page.locator('#gallery h2').innerText()).resolves.toBe('Gallery: distinct walks');
    // Paper mode, whose code did load, beside it.
    await page.locator('#b-paper').waitFor({ timeout: 30_000 });
    // Said on the cards, not as errors of the page.
    expect(problems.pageErrors).toEqual([]);
    expect(await page.locator('#messages .message').count()).toBe(0);
    await page.close();
  });

  it('on a phone the network view comes as its card nears, on the walk on show', async () => {
    const page = await site.context.newPage();
    await page.setViewportSize({ width: 390, height: 844 });
    const fetched = await open(page);
    // Settled a moment: the walk on show has come, and still no network view.
    await page.waitForFunction(() => (window as unknown as { __sanwalkShown?: { replay: unknown } }).__sanwalkShown?.replay, undefined, { timeout: 60_000 });
    expect(fetched).toEqual([]);
    await page.locator('.network-wrap').scrollIntoViewIfNeeded();
    await page.locator('#network .network-svg').waitFor({ timeout: 30_000 });
    expect(fetched).toEqual(['network-view']);
    await page.waitForFunction(() => ((window as unknown as { __sanwalkCourse: { network: { frames: number } } }).__sanwalkCourse.network.frames ?? 0) > 0, undefined, { timeout: 30_000 });
    await page.close();
  });
});
