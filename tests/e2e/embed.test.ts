// The embed fits its frame: the player and the evolver lay out at the sizes "Copy
// embed code" offers and at a phone's width with no sideways or inner scrolling, no text cut and
// nothing outside the frame; the walker fills its view; the snippet offers the sizes and says
// when the page's address is this computer's.
import fs from 'node:fs';
import path from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, waitForState, watchProblems, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';
import { layoutProblems } from '../support/layout';
import { countLegPixels } from '../support/pixels';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;
/** The snippet's sizes and a phone-width frame. */
const FRAMES = [
  { width: 320, height: 240 },
  { width: 640, height: 480 },
  { width: 390, height: 600 },
];

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

async function walkerFraction(page: Page): Promise<number> {
  return page.evaluate(() => (window as unknown as { __sanwalkView: { walkerHeightFraction: number } | null }).__sanwalkView?.walkerHeightFraction ?? 0);
}

describe('the embed in a frame', () => {
  for (const frame of FRAMES) {
    it(`the player fits ${frame.width}×${frame.height}, the walker large and both legs seen`, async () => {
      const page = await site.context.newPage();
      const problems = watchProblems(page);
      await page.setViewportSize(frame);
      await page.goto(`${site.server.url}?embed=1&lang=en#g=${CODE}`);
      await page.waitForFunction(
        (code) => {
          const w = window as unknown as { __sanwalkShown?: { code: string; replay: unknown }; __sanwalkView?: { walkerHeightFraction: number } | null };
          return w.__sanwalkShown?.code === code && w.__sanwalkShown.replay !== null && (w.__sanwalkView?.walkerHeightFraction ?? 0) > 0;
        },
        CODE,
        { timeout: 60_000, polling: 100 },
      );
      expect(await walkerFraction(page)).toBeGreaterThanOrEqual(0.4);
      await expect
        .poll(
          async () => {
            const legs = countLegPixels(await page.locator('canvas.walker-canvas').screenshot());
            return Math.min(legs.left, legs.right);
          },
          { timeout: 20_000 },
        )
        .toBeGreaterThan(20);
      expect(await layoutProblems(page, { frame: true })).toEqual([]);
      await expect(page.locator('button.view-play').isVisible()).resolves.toBe(true);
      expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
      await page.close();
    });

    it(`the evolver fits ${frame.width}×${frame.height}, Evolve inside the frame, also when a run is done`, async () => {
      const page = await site.context.newPage();
      const problems = watchProblems(page);
      await page.setViewportSize(frame);
      await page.goto(`${site.server.url}?embed=1&lang=en&step=0.5&pop=30&gens=3&seed=2&workers=2`);
      await waitForState(page, ['ready'], 60_000);
      await page.waitForFunction(() => ((window as unknown as { __sanwalkView?: { walkerHeightFraction: number } | null }).__sanwalkView?.walkerHeightFraction ?? 0) > 0, undefined, {
        timeout: 60_000,
      });
      expect(await layoutProblems(page, { frame: true })).toEqual([]);
      const evolve = (await page.locator('#b-evolve').boundingBox())!;
      expect(evolve.y + evolve.height).toBeLessThanOrEqual(frame.height);
      expect(evolve.x + evolve.width).toBeLessThanOrEqual(frame.width);
      // After a run the status and the exclusion line are longest: still no text cut.
      await page.locator('#b-evolve').click();
      await waitForState(page, ['done'], 120_000);
      await page.waitForFunction(() => /3 of 3/.test(document.querySelector('#p-status')?.textContent ?? ''), undefined, { timeout: 10_000 });
      expect(await layoutProblems(page, { frame: true })).toEqual([]);
      expect(await walkerFraction(page)).toBeGreaterThanOrEqual(0.4);
      expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
      await page.close();
    });
  }

  it('Copy embed code offers the frame sizes and warns that a local address works only here', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&step=0.5#g=${CODE}`);
    await page.waitForFunction((code) => (window as unknown as { __sanwalkShown?: { code: string } }).__sanwalkShown?.code === code, CODE, { timeout: 60_000 });
    const sizes = await page.locator('#share-embed-size option').evaluateAll((o) => o.map((e) => (e as HTMLOptionElement).value));
    expect(sizes).toEqual(['320x240', '640x480', '800x600']);
    await page.locator('#share-embed-size').selectOption('320x240');
    await page.locator('#b-share-embed').click();
    await page.waitForFunction(() => (document.querySelector('#share-out') as HTMLInputElement).value.startsWith('<iframe'), undefined, { timeout: 10_000 });
    const snippet = await page.locator('#share-out').inputValue();
    expect(snippet).toContain('width="320" height="240"');
    // The test server is 127.0.0.1: the note says the snippet works on this computer only.
    await page.waitForFunction(() => /this computer only/.test(document.querySelector('#share-status')?.textContent ?? ''), undefined, { timeout: 10_000 });
    await page.close();
  });
});
