// The gallery and paper mode in Chromium: a small run's gallery walks side by side and equals
// the native `sanwalk evolve --out` gallery; one is viewed large; the paper's experiment with a
// small budget fills all five rows with `sanwalk paper`'s numbers, and offers the CSV.
import fs from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, waitForState, watchProblems, type Site } from '../support/browser';
import { cliGallery, cliPaper, type CliPaperRow } from '../support/gallery-cli';
import { WIDTHS, textOutsideCards } from '../support/layout';
import { countLegPixels } from '../support/pixels';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

interface GalleryStatus {
  state: string;
  archived: number;
  codes: string[];
  picked: number;
  error: string;
  busy: boolean;
}

interface PaperStatus {
  state: string;
  rows: CliPaperRow[];
  error: string;
}

describe('gallery and paper mode in Chromium', () => {
  it('shows the native gallery of ?step=0.5&pop=300&gens=60&seed=1 side by side, and views one large', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?step=0.5&pop=300&gens=60&seed=1&workers=2&autostart=1`);
    const s = await waitForState(page, ['done'], 240_000);
    // The diversity curve: one archive size per generation, never falling (cells only improve).
    const archived = (s.history as unknown as { archived: number }[]).map((h) => h.archived);
    expect(archived.length).toBe(60);
    for (let i = 1; i < archived.length; i++) expect(archived[i]).toBeGreaterThanOrEqual(archived[i - 1]!);
    // Until the gallery has loaded (shown, or none/error, which fail at once with the reason).
    await page.waitForFunction(() => ['shown', 'none', 'error'].includes((window as unknown as { __sanwalkGallery: GalleryStatus }).__sanwalkGallery.state), undefined, { timeout: 60_000 });
    const loaded = await page.evaluate(() => (window as unknown as { __sanwalkGallery: GalleryStatus }).__sanwalkGallery);
    expect(loaded.state, `gallery ${loaded.state} ${loaded.error}: the archive of this run holds ${loaded.archived} walks`).toBe('shown');
    const gallery = await page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkGallery: GalleryStatus }).__sanwalkGallery)) as GalleryStatus);
    const native = cliGallery({ step: 0.5, pop: 300, gens: 60, seed: 1 });
    expect(native.length).toBeGreaterThanOrEqual(6);
    expect(gallery.codes).toEqual(native.map((w) => w.code));
    expect(gallery.archived).toBe(archived.at(-1));
    await expect(page.locator('#gallery-list .gallery-walk').count()).resolves.toBe(native.length);
    // The lineup to choose from: each walk's gait cycle over the normal band, and a sort control
    // that reorders the cards (not the gallery): by cadence, highest first, as the CLI's replays say.
    await expect(page.locator('#gallery-list .gallery-walk canvas.gallery-cycle').count()).resolves.toBe(native.length);
    await page.locator('#gallery-sort').selectOption('cadence');
    const byCadence = native
      .map((w, i) => ({ i, c: (w as unknown as { replay: { cadence: number } }).replay.cadence }))
      .sort((a, b) => b.c - a.c || a.i - b.i)
      .map((x) => x.i);
    await page.waitForFunction((order) => JSON.stringify((window as unknown as { __sanwalkGallery: { order: number[] } }).__sanwalkGallery.order) === JSON.stringify(order), byCadence, {
      timeout: 10_000,
    });
    const ranks = await page.locator('#gallery-list .gallery-walk').evaluateAll((cards) => cards.map((c) => Number((c as HTMLElement).dataset.rank)));
    expect(ranks).toEqual(byCadence);
    await page.locator('#gallery-sort').selectOption('fitness');
    // The diversity curve is a series of the fitness panel, on its own strip (not in the legend).
    await expect(page.locator('.chart-fitness canvas').getAttribute('aria-label')).resolves.toMatch(/Different walks found/);
    await expect(page.locator('.chart-fitness .chart-legend').innerText()).resolves.not.toMatch(/Different walks/);

    // No text leaves its card, the gallery's walks among them, from a phone to a large desktop.
    for (const width of WIDTHS) {
      await page.setViewportSize({ width, height: 900 });
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      expect(await textOutsideCards(page), `at ${width} px`).toEqual([]);
    }
    await page.setViewportSize({ width: 1280, height: 800 });
    // All walkers drawn in the one lineup view.
    await page.locator('#gallery-lineup').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => !(window as unknown as { __sanwalkGallery: GalleryStatus }).__sanwalkGallery.busy, undefined, { timeout: 60_000 });
    // The lineup renders in its worker: poll what is on screen until the walkers are there.
    await expect
      .poll(
        async () => {
          // The main view's figure: both legs in their colours, the left blue.
          const { left, right, total } = countLegPixels(await page.locator('#gallery-lineup canvas').screenshot());
          return Math.min(left, right) / total;
        },
        { timeout: 20_000 },
      )
      .toBeGreaterThan(0.002);
    if (process.env.SANWALK_SHOTS) fs.writeFileSync(`${process.env.SANWALK_SHOTS}/gallery.png`, await page.screenshot({ fullPage: true }));

    // Viewing the third walk large puts its code in the main view's place (the third of the
    // gallery's own order, human walks first: its card, wherever the fitness sort put it).
    await page.locator('#gallery-list .gallery-walk[data-rank="2"]').locator('.gallery-large').click();
    await page.waitForFunction(() => (window as unknown as { __sanwalkGallery: GalleryStatus }).__sanwalkGallery.picked === 2, undefined, { timeout: 30_000 });
    await expect(page.locator('#gallery-list .gallery-walk[data-rank="2"]').getAttribute('class')).resolves.toMatch(/picked/);
    // The view shows it once its replay is simulated (the HUD follows within a moment).
    await expect.poll(() => page.locator('#view .view-hud').textContent(), { timeout: 30_000 }).toMatch(/walk 3/i);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it('runs the paper experiment (pop 60, gens 10, seed 1) to the five rows of sanwalk paper', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?pop=60&gens=10&seed=1&workers=2`);
    await waitForState(page, ['ready'], 60_000);
    // Paper mode's code loads as its card nears the viewport.
    await page.locator('#paper-mode').scrollIntoViewIfNeeded();
    await page.locator('#b-paper').click();
    await page.waitForFunction(() => ['done', 'error'].includes((window as unknown as { __sanwalkPaper: PaperStatus }).__sanwalkPaper.state), undefined, { timeout: 240_000, polling: 200 });
    const paper = await page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkPaper: PaperStatus }).__sanwalkPaper)) as PaperStatus);
    expect(paper.error).toBe('');
    expect(paper.state).toBe('done');
    expect(paper.rows.length).toBe(5);
    expect(paper.rows).toEqual(cliPaper({ pop: 60, gens: 10, seed: 1 }));
    // The table shows all five, none left pending, and the CSV has a header and five lines.
    await expect(page.locator('#paper-table tbody tr.filled').count()).resolves.toBe(5);
    const csvHref = await page.locator('#paper-csv').getAttribute('href');
    expect(csvHref).toMatch(/^blob:/);
    // The page's CSP allows no fetch of blob: URLs; the download is what a person gets anyway.
    const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#paper-csv').click()]);
    expect(download.suggestedFilename()).toBe('sanwalk-paper.csv');
    const csv = fs.readFileSync((await download.path())!, 'utf8');
    const lines = csv.trimEnd().split('\n');
    expect(lines.length).toBe(6);
    expect(lines[1]!.split(',').at(-1)).toBe(paper.rows[0]!.code);
    // The five walkers side by side (if the lineup could not start, the page says why).
    const lineupShown = await page
      .waitForFunction(() => !document.querySelector<HTMLElement>('#paper-lineup')!.hidden, undefined, { timeout: 30_000 })
      .then(
        () => true,
        () => false,
      );
    expect(lineupShown, await page.locator('#messages').innerText()).toBe(true);
    await page.locator('#paper-lineup').scrollIntoViewIfNeeded();
    await expect
      .poll(
        async () => {
          // The main view's figure: both legs in their colours, the left blue.
          const { left, right, total } = countLegPixels(await page.locator('#paper-lineup canvas').screenshot());
          return Math.min(left, right) / total;
        },
        { timeout: 20_000 },
      )
      .toBeGreaterThan(0.002);
    if (process.env.SANWALK_SHOTS) fs.writeFileSync(`${process.env.SANWALK_SHOTS}/paper.png`, await page.screenshot({ fullPage: true }));
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });
});
