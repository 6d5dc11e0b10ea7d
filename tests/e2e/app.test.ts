// The built site in real Chromium under a sub-path: loads cleanly, runs a small GA to the end
// in two workers, charts it (drawn by the chart's worker, read by the cursor), draws the walker,
// and ends with the native CLI's genome.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { exampleWalk } from '../../scripts/example-walk.mjs';
import { openSite, status, waitForShown, waitForState, watchProblems, type Site } from '../support/browser';
import { cliEvolveCode } from '../support/cli';
import { ROOT } from '../support/kernel-node';
import { countColourPixels, countWalkerPixels } from '../support/pixels';
import type { Area } from '../../web/chart/shared/draw';

let site: Site;
/** The walk the build opens on (scripts/example-walk.mjs's pick from docs/runs, as vite.config.ts
 *  makes it): with no step length in the URL, the form takes its step length. */
const EXAMPLE = exampleWalk(ROOT).example!;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

describe('sanwalk in Chromium', () => {
  it('loads with no console error and no failed request, ready to evolve', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(site.server.url);
    const s = await waitForState(page, ['ready'], 60_000);
    expect(s.state).toBe('ready');
    expect(s.history).toEqual([]);
    await expect(page.locator('#b-evolve').isEnabled()).resolves.toBe(true);
    // The example opens once the kernel has replayed it, and the form then carries its step length.
    await page.waitForFunction((code) => (window as unknown as { __sanwalkCourse?: { example: string } }).__sanwalkCourse?.example === code, EXAMPLE.code, { timeout: 60_000 });
    await expect(page.locator('#f-step').inputValue()).resolves.toBe(EXAMPLE.target.toFixed(2));
    await expect(page.locator('#f-pop').inputValue()).resolves.toBe('1000');
    await expect(page.locator('canvas.walker-canvas').count()).resolves.toBe(1);
    await page.waitForTimeout(500);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    // Every request stayed under the sub-path and was served.
    expect(site.server.requests.length).toBeGreaterThan(3);
    for (const r of site.server.requests) {
      expect(r.path.startsWith('/sub/dir/')).toBe(true);
      expect(r.status).toBe(200);
    }
    await page.close();
  });

  it('runs ?step=0.5&pop=60&gens=5&seed=3&workers=2&autostart=1 to the CLI genome', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?step=0.5&pop=60&gens=5&seed=3&workers=2&autostart=1`);
    const s = await waitForState(page, ['done'], 240_000);
    expect(s.state).toBe('done');

    // Five generations in the history, in order, and all five drawn by the chart's worker.
    expect(s.history.length).toBe(5);
    expect(s.history.map((h) => h.generation)).toEqual([0, 1, 2, 3, 4]);
    for (const h of s.history) expect(h.best).toBeGreaterThanOrEqual(h.mean);
    await expect(page.locator('#chart canvas.chart-canvas').count()).resolves.toBe(2);
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { __sanwalkTest: { chartDrawn(): Promise<{ points: number } | null> } }).__sanwalkTest.chartDrawn().then((d) => d?.points)), {
        timeout: 10_000,
      })
      .toBe(5);
    // On screen: the best fitness line's blue and the best step length's green.
    await page.locator('#chart').scrollIntoViewIfNeeded();
    await expect.poll(async () => countColourPixels(await page.locator('.chart-fitness canvas').screenshot(), '#1f6feb'), { timeout: 10_000 }).toBeGreaterThan(40);
    expect(countColourPixels(await page.locator('.chart-step canvas').screenshot(), '#0f9d76')).toBeGreaterThan(40);
    // The archive's count on its own strip under the fitness plot: its purple line is drawn
    // there, and none of it in the fitness plot (no second axis over the fitness).
    const layout = await page.evaluate(() =>
      (window as unknown as { __sanwalkTest: { chartDrawn(): Promise<{ layout: { fitness: { height: number; plot: Area; strip: Area | null } } } | null> } }).__sanwalkTest
        .chartDrawn()
        .then((d) => d?.layout.fitness),
    );
    expect(layout?.strip).toBeTruthy();
    const strip = layout!.strip!;
    expect(strip.top).toBeGreaterThan(layout!.plot.bottom);
    const fitnessBox = (await page.locator('.chart-fitness canvas').boundingBox())!;
    expect(fitnessBox.height).toBeCloseTo(layout!.height, 0);
    // The canvas's own screenshot (CSS pixels at this page's scale 1), the areas with their edges.
    const shot = await page.locator('.chart-fitness canvas').screenshot();
    const around = (r: Area) => ({ left: r.left - 2, top: r.top - 2, right: r.right + 2, bottom: r.bottom + 2 });
    expect(countColourPixels(shot, '#8e44ad', 40, around(strip))).toBeGreaterThan(20);
    expect(countColourPixels(shot, '#8e44ad', 40, around(layout!.plot))).toBe(0);
    // The cursor reads out the generation under it.
    const box = (await page.locator('.chart-fitness canvas').boundingBox())!;
    await page.mouse.move(box.x + box.width - 41, box.y + box.height / 2);
    await expect
      .poll(() => page.locator('.chart-fitness .chart-readout').textContent(), { timeout: 10_000 })
      .toMatch(/^Generation 5 · Best -?\d+\.\d{3} · Mean -?\d+\.\d{3} · Different walks found \d+$/);
    // And the keys, on the step-length panel: Home to generation 1, the target beside it.
    await page.locator('.chart-step canvas').focus();
    await page.keyboard.press('Home');
    await expect.poll(() => page.locator('.chart-step .chart-readout').textContent(), { timeout: 10_000 }).toMatch(/^Generation 1 · Best step length -?\d+\.\d{3} · Target 0\.500$/);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => page.locator('.chart-step .chart-readout').textContent(), { timeout: 10_000 }).toMatch(/^Generation 2 · /);
    // The page draws on its next frame.
    await page.waitForFunction(() => document.querySelector('#p-status')?.textContent?.includes('5 of 5'), undefined, { timeout: 10_000 });

    // Both workers evaluated, and together exactly pop × gens individuals less those whose
    // outcome the run knew (each generation's elite after the first, at least).
    expect(s.workerEvaluations.length).toBe(2);
    expect(s.workerEvaluations.filter((n) => n > 0).length).toBeGreaterThanOrEqual(2);
    expect(s.evaluationsSaved).toBeGreaterThanOrEqual(4);
    expect(s.workerEvaluations.reduce((a, b) => a + b, 0) + s.evaluationsSaved).toBe(60 * 5);

    // Same result as the native GA.
    expect(s.bestCode).toBe(cliEvolveCode({ step: 0.5, pop: 60, gens: 5, seed: 3 }));
    await page.waitForFunction((code) => document.querySelector('#m-code')?.textContent === code, s.bestCode, { timeout: 10_000 });

    // The best gait is drawn: walker-coloured pixels on the 3D canvas, once the page shows it.
    await waitForShown(page, s.bestCode);
    await expect
      .poll(
        async () => {
          const { walker, total } = countWalkerPixels(await page.locator('canvas.walker-canvas').screenshot());
          return walker / total;
        },
        { timeout: 20_000 },
      )
      .toBeGreaterThan(0.002);

    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it('pauses between generations, resumes, and resets to an empty history', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?pop=40&gens=200&seed=2&workers=2&autostart=1`);
    await page.waitForFunction(() => (window as unknown as { __sanwalk: { history: unknown[] } }).__sanwalk.history.length >= 2, undefined, { timeout: 120_000 });
    await page.locator('#b-pause').click();
    const paused = await waitForState(page, ['paused'], 60_000);
    await page.waitForTimeout(1000);
    const still = await status(page);
    expect(still.state).toBe('paused');
    expect(still.history.length).toBe(paused.history.length);
    await expect(page.locator('#b-resume').isEnabled()).resolves.toBe(true);
    await page.locator('#b-resume').click();
    await page.waitForFunction((n) => (window as unknown as { __sanwalk: { history: unknown[] } }).__sanwalk.history.length > n, paused.history.length, { timeout: 120_000 });
    await page.locator('#b-reset').click();
    // Reset stops after the generation in flight: wait for the run's own state, not a time.
    await page.waitForFunction(
      () => {
        const s = (window as unknown as { __sanwalk: { state: string; history: unknown[] } }).__sanwalk;
        return s.state === 'ready' && s.history.length === 0;
      },
      undefined,
      { timeout: 60_000 },
    );
    const reset = await status(page);
    expect(reset.state).toBe('ready');
    expect(reset.history).toEqual([]);
    expect(reset.bestCode).toBe('');
    await page.close();
  });

  it('fits a phone-size viewport: no sideways scrolling, the view and Evolve visible', async () => {
    const page = await site.context.newPage();
    await page.setViewportSize({ width: 390, height: 844 });
    await page.goto(site.server.url);
    await waitForState(page, ['ready'], 60_000);
    const layout = await page.evaluate(() => {
      const canvas = document.querySelector('canvas.walker-canvas')!.getBoundingClientRect();
      const panel = document.querySelector('.panel')!.getBoundingClientRect();
      return { scrollWidth: document.documentElement.scrollWidth, canvasWidth: canvas.width, canvasHeight: canvas.height, canvasTop: canvas.top, panelTop: panel.top };
    });
    expect(layout.scrollWidth).toBeLessThanOrEqual(390);
    expect(layout.canvasWidth).toBeGreaterThan(300);
    expect(layout.canvasHeight).toBeGreaterThan(150);
    // Stacked: the view comes first, the controls below it.
    expect(layout.panelTop).toBeGreaterThan(layout.canvasTop);
    await expect(page.locator('#b-evolve').isVisible()).resolves.toBe(true);
    await page.close();
  });

  it('shows an inline message for invalid settings from the URL, and does not start', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?pop=abc&step=1.5&autostart=1`);
    await waitForState(page, ['ready'], 60_000);
    await expect(page.locator('#e-population').isVisible()).resolves.toBe(true);
    await expect(page.locator('#e-population').textContent()).resolves.toMatch(/number/);
    // A number out of range in the link is clamped, with a notice, not refused.
    await expect(page.locator('#f-step').inputValue()).resolves.toBe('0.90');
    await expect(page.locator('#messages').textContent()).resolves.toMatch(/1\.5.*0\.2.*0\.9/);
    await expect(page.locator('#b-evolve').isDisabled()).resolves.toBe(true);
    await page.waitForTimeout(500);
    expect((await status(page)).state).toBe('ready');
    // Fixing the field clears its message.
    await page.locator('#f-pop').fill('50');
    await expect(page.locator('#e-population').isVisible()).resolves.toBe(false);
    await page.close();
  });

  it('speaks Japanese with ?lang=ja and switches back to English', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=ja`);
    // The Japanese words are fetched as the page starts: it speaks Japanese once they are in.
    await page.waitForFunction(() => document.documentElement.lang === 'ja', undefined, { timeout: 10_000 });
    await expect(page.locator('#b-evolve').textContent()).resolves.toBe('進化開始');
    await page.locator('#lang').selectOption('en');
    await expect(page.locator('#b-evolve').textContent()).resolves.toBe('Evolve');
    await page.close();
  });

  it('shows a visible message, not a blank page, when the kernel cannot load', async () => {
    // A profile of its own with no service worker: the other tests' visits installed the site's,
    // which would serve the kernel from its cache where the route below cannot reach.
    const bare = await openSite(undefined, { serviceWorkers: 'block' });
    const page = await bare.context.newPage();
    let refused = 0;
    await page.route('**/*.wasm', (route) => {
      refused += 1;
      return route.fulfill({ status: 404, body: 'gone' });
    });
    await page.goto(bare.server.url);
    await expect(page.evaluate(() => navigator.serviceWorker?.controller ?? null)).resolves.toBeNull();
    const s = await waitForState(page, ['error'], 60_000);
    expect(s.state).toBe('error');
    await expect(page.locator('#messages .message').first().textContent()).resolves.toMatch(/WebAssembly/);
    await expect(page.locator('#settings').isVisible()).resolves.toBe(true);
    expect(refused).toBeGreaterThan(0);
    await bare.close();
  });
});
