// Japanese pages render real glyphs, not boxes (tofu): the machine must have a CJK font
// (scripts/setup.mjs installs Debian's fonts-noto-cjk for the tests), and a Japanese screenshot
// is checked for it. Missing glyphs all draw as the same box, so two different Japanese strings
// of the same length give the same picture; real glyphs give different ones.
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, waitForState, type Site } from '../support/browser';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

/** Pixels (of the same-sized PNGs) that differ by more than a little in any channel. */
function differingPixels(a: Buffer, b: Buffer): number {
  const x = PNG.sync.read(a);
  const y = PNG.sync.read(b);
  if (x.width !== y.width || x.height !== y.height) return Number.POSITIVE_INFINITY;
  let n = 0;
  for (let i = 0; i < x.data.length; i += 4) {
    if (Math.abs(x.data[i]! - y.data[i]!) + Math.abs(x.data[i + 1]! - y.data[i + 1]!) + Math.abs(x.data[i + 2]! - y.data[i + 2]!) > 60) n++;
  }
  return n;
}

describe('Japanese text', () => {
  it('a screenshot of the Japanese page shows glyphs, not boxes', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=ja`);
    await waitForState(page, ['ready'], 60_000);
    const button = page.locator('#b-evolve');
    await expect(button.textContent()).resolves.toBe('進化開始');
    await page.evaluate(() => document.fonts.ready);
    const real = await button.screenshot();
    // The same number of Japanese characters, other ones: as boxes they would look the same.
    await page.evaluate(() => {
      document.querySelector('#b-evolve')!.textContent = '停止再開';
    });
    const other = await button.screenshot();
    // And as boxes for sure: characters no font has (a private-use plane).
    await page.evaluate(() => {
      document.querySelector('#b-evolve')!.textContent = '\u{10fffd}\u{10fffd}\u{10fffd}\u{10fffd}';
    });
    const tofu = await button.screenshot();
    expect(differingPixels(real, other)).toBeGreaterThan(20);
    expect(differingPixels(real, tofu)).toBeGreaterThan(20);
    await page.close();
  });

  it('every Japanese character of the page has a glyph in the page font (canvas measure)', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=ja`);
    await waitForState(page, ['ready'], 60_000);
    const result = await page.evaluate(() => {
      const font = `16px ${getComputedStyle(document.body).fontFamily}`;
      const canvas = document.createElement('canvas');
      canvas.width = 32;
      canvas.height = 32;
      const ctx = canvas.getContext('2d', { willReadFrequently: true })!;
      const picture = (ch: string): string => {
        ctx.clearRect(0, 0, 32, 32);
        ctx.font = font;
        ctx.fillStyle = '#000';
        ctx.textBaseline = 'top';
        ctx.fillText(ch, 4, 4);
        return Array.from(ctx.getImageData(0, 0, 32, 32).data.filter((_, i) => i % 4 === 3)).join(',');
      };
      const tofu = picture('\u{10fffd}');
      const text = document.body.textContent ?? '';
      const chars = [...new Set([...text].filter((c) => /[\u3040-\u30ff\u4e00-\u9fff]/.test(c)))];
      return { count: chars.length, boxes: chars.filter((c) => picture(c) === tofu) };
    });
    expect(result.count).toBeGreaterThan(20);
    expect(result.boxes).toEqual([]);
    await page.close();
  });
});
