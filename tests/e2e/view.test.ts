// The walker view a person judges a walk by: a side view that frames the figure,
// both legs in their own colours, orbit and zoom with a way back (by pointer and by keyboard),
// step labels readable on a phone, slow motion, and a scrubber over the stride that the
// gait-cycle chart follows. Everything waits on the page's own state
// (`window.__sanwalkView`, `__sanwalkShown`, `__sanwalkTest.viewPlayback()`).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, watchProblems, type Site } from '../support/browser';
import { ROOT, loadKernel } from '../support/kernel-node';
import { countColourPixels, countLegPixels } from '../support/pixels';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;

interface ViewReport {
  walkerHeightFraction: number;
  distance: number;
  azimuth: number;
  elevation: number;
  isDefault: boolean;
  stepLabelPx: number | null;
}

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

const viewReport = (page: Page): Promise<ViewReport> => page.evaluate(() => (window as unknown as { __sanwalkView: ViewReport }).__sanwalkView);
const playback = (page: Page): Promise<{ playing: boolean; speed: number; phase: number | null; time: number }> =>
  page.evaluate(() => (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<never> } }).__sanwalkTest.viewPlayback());

/** Waits until the view reports `field` moved off `from`, and returns that report. */
async function moved(page: Page, field: 'azimuth' | 'elevation' | 'distance', from: number): Promise<ViewReport> {
  await page.waitForFunction(([f, x]) => Math.abs((window as unknown as { __sanwalkView: ViewReport }).__sanwalkView[f] - x) > 1e-4, [field, from] as const, { timeout: 10_000, polling: 100 });
  return viewReport(page);
}

/** Opens the linked gait and waits until the view reports it walking in its default framing. */
async function openWalk(page: Page): Promise<void> {
  await page.goto(`${site.server.url}?lang=en#g=${CODE}`);
  await page.waitForFunction(
    (code) => {
      const w = window as unknown as { __sanwalkShown?: { code: string; replay: unknown }; __sanwalkView?: ViewReport | null };
      return w.__sanwalkShown?.code === code && w.__sanwalkShown.replay !== null && (w.__sanwalkView?.walkerHeightFraction ?? 0) > 0;
    },
    CODE,
    { timeout: 60_000, polling: 100 },
  );
  // And the view has the walk (its clock runs), not only the standing figure.
  await expect.poll(async () => (await playback(page)).time, { timeout: 60_000 }).toBeGreaterThan(0);
}

describe('the walker view', () => {
  it('frames the walker side-on, legs in two colours; orbit and zoom move the camera and Reset view brings it back', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await openWalk(page);
    const start = await viewReport(page);
    expect(start.isDefault).toBe(true);
    expect(start.azimuth).toBeCloseTo(0, 3);
    expect(start.walkerHeightFraction).toBeGreaterThan(0.4);
    expect(start.walkerHeightFraction).toBeLessThan(0.8);
    // Both legs drawn, each in its own colour (once the canvas has shown a frame of the walk).
    const share = async (): Promise<number> => {
      const legs = countLegPixels(await page.locator('canvas.walker-canvas').screenshot());
      return Math.min(legs.left, legs.right) / legs.total;
    };
    await expect.poll(share, { timeout: 20_000 }).toBeGreaterThan(0.002);

    const box = (await page.locator('canvas.walker-canvas').boundingBox())!;
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    // Zoom: the wheel brings the camera closer.
    await page.mouse.move(cx, cy);
    await page.mouse.wheel(0, -600);
    await page.waitForFunction((d) => (window as unknown as { __sanwalkView: ViewReport }).__sanwalkView.distance < d * 0.9, start.distance, { timeout: 10_000, polling: 100 });
    // Orbit: a sideways drag turns the camera about the walker.
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 80, cy, { steps: 4 });
    await page.mouse.move(cx + 160, cy + 20, { steps: 4 });
    await page.mouse.up();
    await page.waitForFunction(() => Math.abs((window as unknown as { __sanwalkView: ViewReport }).__sanwalkView.azimuth) > 0.2, undefined, { timeout: 10_000, polling: 100 });
    expect((await viewReport(page)).isDefault).toBe(false);
    // Reset view: the default side view again.
    await page.locator('button.view-reset').click();
    await page.waitForFunction(() => (window as unknown as { __sanwalkView: ViewReport }).__sanwalkView.isDefault, undefined, { timeout: 10_000, polling: 100 });
    const back = await viewReport(page);
    expect(back.distance).toBeCloseTo(start.distance, 3);
    expect(back.azimuth).toBeCloseTo(0, 3);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  // The same keys whether the scene draws in its worker or, where the browser cannot hand a
  // canvas to one (no transferControlToOffscreen), on the page.
  for (const backend of ['worker', 'page'] as const) {
    it(`orbits, zooms and resets from the keyboard, drawn ${backend === 'worker' ? 'in a worker' : 'on the page'}; its keys do not scroll the page`, async () => {
      const page = await site.context.newPage();
      const problems = watchProblems(page);
      if (backend === 'page') {
        await page.addInitScript(() => {
          delete (HTMLCanvasElement.prototype as Partial<HTMLCanvasElement>).transferControlToOffscreen;
        });
      }
      await openWalk(page);
      const canvas = page.locator('canvas.walker-canvas');
      // A canvas handed to a worker has no context on the page; one drawn on the page has three's.
      const onPage = await canvas.evaluate((c: HTMLCanvasElement) => {
        try {
          return c.getContext('webgl2') !== null;
        } catch {
          return false;
        }
      });
      expect(onPage).toBe(backend === 'page');
      // Paused, so the walk does not loop back to the default view (replay resets it) mid-test.
      await page.locator('button.view-play').click();
      await expect.poll(async () => (await playback(page)).playing, { timeout: 10_000 }).toBe(false);

      // Named, described by its keys, and reached with Tab like the controls around it; the keys
      // show over the view while it has the keyboard's focus.
      expect(await canvas.getAttribute('tabindex')).toBe('0');
      expect(await canvas.getAttribute('aria-label')).toMatch(/walker/);
      const hint = page.locator(`#${await canvas.getAttribute('aria-describedby')}`);
      expect(await hint.textContent()).toBe('Arrow keys orbit, + and - zoom, 0 or Home resets the view.');
      await expect(hint.isVisible()).resolves.toBe(false);
      await canvas.focus();
      await page.keyboard.press('Shift+Tab');
      await page.keyboard.press('Tab');
      expect(await canvas.evaluate((c) => c === document.activeElement)).toBe(true);
      await expect(hint.isVisible()).resolves.toBe(true);

      // Every key as it reaches the window, after the view's listener: whether its default (a
      // scroll, a focus move) was kept from happening.
      await page.evaluate(() => {
        const w = window as unknown as { __keysSeen: [string, boolean][] };
        w.__keysSeen = [];
        window.addEventListener('keydown', (e) => w.__keysSeen.push([e.key, e.defaultPrevented]));
      });
      // The page can scroll, so an arrow key the view let through would move it.
      expect(await page.evaluate(() => document.documentElement.scrollHeight > innerHeight + 200)).toBe(true);
      const scrolled = await page.evaluate(() => window.scrollY);

      const STEP = Math.PI / 18;
      const start = await viewReport(page);
      expect(start.isDefault).toBe(true);
      // Left and right turn the camera a step about the walker (to its left: azimuth down).
      await page.keyboard.press('ArrowLeft');
      const left = await moved(page, 'azimuth', start.azimuth);
      expect(left.azimuth - start.azimuth).toBeCloseTo(-STEP, 3);
      expect(left.distance).toBeCloseTo(start.distance, 3);
      expect(left.isDefault).toBe(false);
      // Up raises it a step.
      await page.keyboard.press('ArrowUp');
      const up = await moved(page, 'elevation', left.elevation);
      expect(up.elevation - left.elevation).toBeCloseTo(STEP, 3);
      // Down stops where dragging does, just above the ground plane (scene.ts: a polar angle of
      // at most 90° - 0.02 rad). The keys reach the scene in order, so once Right has turned the
      // camera back, the three Downs before it have been done.
      for (const key of ['ArrowDown', 'ArrowDown', 'ArrowDown', 'ArrowRight']) await page.keyboard.press(key);
      const low = await moved(page, 'azimuth', left.azimuth);
      expect(low.azimuth).toBeCloseTo(start.azimuth, 3);
      expect(low.elevation).toBeCloseTo(0.02, 3);
      // And the arrows did not scroll the page (checked before Home, which would scroll it back).
      expect(await page.evaluate(() => window.scrollY)).toBe(scrolled);
      // + brings the camera 10% closer, - takes it back.
      await page.keyboard.press('+');
      const near = await moved(page, 'distance', low.distance);
      expect(near.distance / low.distance).toBeCloseTo(1 / 1.1, 3);
      await page.keyboard.press('-');
      const far = await moved(page, 'distance', near.distance);
      expect(far.distance).toBeCloseTo(low.distance, 3);
      // Home is the Reset view button: the default view again; so is 0.
      await page.keyboard.press('Home');
      await page.waitForFunction(() => (window as unknown as { __sanwalkView: ViewReport }).__sanwalkView.isDefault, undefined, { timeout: 10_000, polling: 100 });
      expect((await viewReport(page)).distance).toBeCloseTo(start.distance, 3);
      await page.keyboard.press('=');
      await moved(page, 'distance', start.distance);
      await page.keyboard.press('0');
      await page.waitForFunction(() => (window as unknown as { __sanwalkView: ViewReport }).__sanwalkView.isDefault, undefined, { timeout: 10_000, polling: 100 });

      // None of them scrolled the page.
      expect(await page.evaluate(() => window.scrollY)).toBe(scrolled);
      // Tab is the page's: focus moves on, and the hint goes.
      await page.keyboard.press('Tab');
      expect(await canvas.evaluate((c) => c === document.activeElement)).toBe(false);
      await expect(hint.isVisible()).resolves.toBe(false);
      const seen = await page.evaluate(() => (window as unknown as { __keysSeen: [string, boolean][] }).__keysSeen);
      const handled = ['ArrowLeft', 'ArrowUp', 'ArrowDown', 'ArrowDown', 'ArrowDown', 'ArrowRight', '+', '-', 'Home', '=', '0'];
      expect(seen).toEqual([...handled.map((key) => [key, true]), ['Tab', false]]);
      expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
      await page.close();
    });
  }

  it('labels each step large enough to read on a phone, and no larger than needed on a desktop', async () => {
    // The least text height of a label in view at the default framing (CSS px), and the most:
    // the labels grow to a readable size in a small view, not past it in a large one.
    const screens = [
      { name: 'phone', size: { width: 390, height: 844 }, least: 11, most: 14 },
      { name: 'desktop', size: { width: 1280, height: 800 }, least: 11, most: 14 },
    ];
    for (const screen of screens) {
      const page = await site.context.newPage();
      await page.setViewportSize(screen.size);
      await openWalk(page);
      await page.waitForFunction(
        () => {
          const v = (window as unknown as { __sanwalkView: ViewReport }).__sanwalkView;
          return v.isDefault && v.stepLabelPx !== null;
        },
        undefined,
        { timeout: 60_000, polling: 100 },
      );
      const px = (await viewReport(page)).stepLabelPx!;
      expect(px, screen.name).toBeGreaterThanOrEqual(screen.least);
      expect(px, screen.name).toBeLessThanOrEqual(screen.most);
      await page.close();
    }
  });

  it('plays in slow motion, and the scrubber pauses at a place in the stride that the gait-cycle chart marks', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await openWalk(page);
    await page.locator('.view-speed select').selectOption('0.25');
    await expect.poll(async () => (await playback(page)).speed, { timeout: 10_000 }).toBe(0.25);
    // The walk reaches its second left stride (the scrubber needs one under the playhead).
    await page.waitForFunction(() => document.querySelector<HTMLElement>('.view-bar')?.dataset.phase !== '', undefined, { timeout: 60_000, polling: 100 });
    await page.locator('#view-scrub').fill('25');
    await expect.poll(async () => (await playback(page)).playing, { timeout: 10_000 }).toBe(false);
    await expect.poll(async () => (await playback(page)).phase ?? -1, { timeout: 10_000 }).toBeCloseTo(0.25, 2);
    await page.waitForFunction(() => Math.abs(((window as unknown as { __sanwalkShown: { cycle: { cursor: number | null } } }).__sanwalkShown.cycle.cursor ?? -1) - 0.25) < 0.01, undefined, {
      timeout: 10_000,
      polling: 100,
    });
    // The bar's label follows the playhead on the view's next report: waited for, not read once.
    await expect.poll(() => page.locator('.view-phase').textContent(), { timeout: 10_000 }).toBe('25%');
    await expect.poll(() => page.locator('button.view-play').textContent(), { timeout: 10_000 }).toBe('Play');
    // The cursor is drawn on the chart: a dark vertical line at a quarter of the plot's width
    // (the plot spans x = 44 to width - 10 and y = 8 to height - 34, web/chart/shared/draw.ts).
    await page.locator('#cycle').scrollIntoViewIfNeeded();
    const knee = (await page.locator('#cycle-knee').boundingBox())!;
    const at = 44 + 0.25 * (knee.width - 54);
    const strip = await page.screenshot({ clip: { x: knee.x + at - 4, y: knee.y + 20, width: 8, height: knee.height - 60 } });
    expect(countColourPixels(strip, '#1b2330', 30)).toBeGreaterThan(knee.height - 70);
    // Scrubbing again moves the same stride's playhead, still paused.
    const first = await playback(page);
    await page.locator('#view-scrub').fill('75');
    await expect.poll(async () => (await playback(page)).phase ?? -1, { timeout: 10_000 }).toBeCloseTo(0.75, 2);
    const second = await playback(page);
    expect(second.time).toBeGreaterThan(first.time);
    expect(second.playing).toBe(false);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });
});

describe('the stick-figure strip', () => {
  it('shows the kernel’s strip of one stride and exports it as SVG and PNG', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await openWalk(page);
    await page.waitForFunction(
      (code) => {
        const s = (window as unknown as { __sanwalkShown: { strip: { code: string; figures: number } } }).__sanwalkShown.strip;
        return s.code === code && s.figures > 0;
      },
      CODE,
      { timeout: 60_000, polling: 100 },
    );
    const figures = await page.evaluate(() => (window as unknown as { __sanwalkShown: { strip: { figures: number } } }).__sanwalkShown.strip.figures);
    await expect(page.locator('#strip img.strip-image').isVisible()).resolves.toBe(true);
    await page.locator('#export-menu summary').click();
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-e2e-strip-'));
    const save = async (kind: string): Promise<{ name: string; bytes: Buffer }> => {
      const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator(`button[data-export="${kind}"]`).click()]);
      const file = path.join(dir, download.suggestedFilename());
      await download.saveAs(file);
      return { name: download.suggestedFilename(), bytes: fs.readFileSync(file) };
    };
    // The SVG is the kernel's own, byte for byte (the same call in Node, with the page's title).
    const svg = await save('stripSvg');
    expect(svg.name).toMatch(/-strip\.svg$/);
    const k = loadKernel();
    expect(svg.bytes.toString('utf8')).toBe(k.stripSvg(k.decodeCode(CODE), 0.5, figures, 'Genome from the link · target step 0.50 m'));
    expect(svg.bytes.toString('utf8').match(/<g stroke-linecap/g)?.length).toBe(figures);
    // The PNG is that SVG drawn at twice its size, both legs' colours in it.
    const png = await save('stripPng');
    expect(png.name).toMatch(/-strip\.png$/);
    const image = PNG.sync.read(png.bytes);
    const [, w, h] = /width="(\d+)" height="(\d+)"/.exec(svg.bytes.toString('utf8'))!;
    expect([image.width, image.height]).toEqual([Number(w) * 2, Number(h) * 2]);
    expect(countColourPixels(png.bytes, '#2f6fd0', 30)).toBeGreaterThan(500);
    expect(countColourPixels(png.bytes, '#e8823a', 30)).toBeGreaterThan(500);
    fs.rmSync(dir, { recursive: true, force: true });
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });
});
