// Screenshot tests: the page on a desktop and a phone, in English and in Japanese (with
// the CJK font set-up installs), shows the walker at least 40% of its view's height with both legs
// in their colours, and no text is cut, spills out of its box or makes the page scroll sideways.
// The embed at 320×240 and 640×480 is checked alike in embed.test.ts. The screenshots are kept in
// test-results/screens/ for a person to look at.
import fs from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';
import { layoutProblems } from '../support/layout';
import { countLegPixels } from '../support/pixels';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;
const SHOTS = path.join(ROOT, 'test-results', 'screens');

let site: Site;

beforeAll(async () => {
  site = await openSite();
  fs.mkdirSync(SHOTS, { recursive: true });
});

afterAll(async () => {
  await site?.close();
});

const SCREENS = [
  { name: 'desktop', size: { width: 1280, height: 800 }, lang: 'en' },
  { name: 'phone', size: { width: 390, height: 844 }, lang: 'en' },
  { name: 'desktop-ja', size: { width: 1280, height: 800 }, lang: 'ja' },
  { name: 'phone-ja', size: { width: 390, height: 844 }, lang: 'ja' },
];

describe('screenshots', () => {
  for (const s of SCREENS) {
    it(`${s.name}: the walker large, both legs seen, no text cut`, async () => {
      const page = await site.context.newPage();
      await page.setViewportSize(s.size);
      await page.goto(`${site.server.url}?lang=${s.lang}#g=${CODE}`);
      await page.waitForFunction(
        (code) => {
          const w = window as unknown as { __sanwalkShown?: { code: string; replay: unknown; strip: { figures: number } }; __sanwalkView?: { walkerHeightFraction: number } | null };
          return w.__sanwalkShown?.code === code && w.__sanwalkShown.replay !== null && w.__sanwalkShown.strip.figures > 0 && (w.__sanwalkView?.walkerHeightFraction ?? 0) > 0;
        },
        CODE,
        { timeout: 60_000, polling: 100 },
      );
      await page.evaluate(() => document.fonts.ready);
      const fraction = await page.evaluate(() => (window as unknown as { __sanwalkView: { walkerHeightFraction: number } }).__sanwalkView.walkerHeightFraction);
      expect(fraction).toBeGreaterThanOrEqual(0.4);
      await expect
        .poll(
          async () => {
            const legs = countLegPixels(await page.locator('canvas.walker-canvas').screenshot());
            return Math.min(legs.left, legs.right) / legs.total;
          },
          { timeout: 20_000 },
        )
        .toBeGreaterThan(0.002);
      expect(await layoutProblems(page, { frame: false })).toEqual([]);
      await page.screenshot({ path: path.join(SHOTS, `${s.name}.png`), fullPage: s.name.startsWith('phone') });
      await page.close();
    });
  }
});
