// No two text labels overlap, at the embeds' sizes (320x240, 640x480) and the full page's
// (390x844, 1440x900): every visible piece of text on the page (each line box of the HTML, the
// network's SVG labels), the walker view's labels (its metre marks and the step lengths it
// shows, from the scene's own layout) and the stride strip's labels (the kernel's SVG, laid over
// its image at its drawn size), each pair's boxes apart. And in the 320x240 player its step
// length, distance and steps stay on show, readable, the walker large in its frame.
import fs from 'node:fs';
import path from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, waitForShown, waitForStrip, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;

interface Box {
  what: string;
  /** Boxes of one piece of text (its line boxes) are not held apart from each other. */
  piece: number;
  x: number;
  y: number;
  width: number;
  height: number;
}

let site: Site;

beforeAll(async () => {
  site = await openSite({ width: 1280, height: 800 });
});

afterAll(async () => {
  await site?.close();
});

/** Every visible text label's box on the page (page coordinates), as described above. */
async function labelBoxes(page: Page): Promise<Box[]> {
  return page.evaluate(async () => {
    const out: Box[] = [];
    let piece = 0;
    const add = (what: string, r: { left: number; top: number; width: number; height: number }): void => {
      // Text clipped to 1 px is for screen readers only.
      if (r.width > 1 && r.height > 1) out.push({ what, piece, x: r.left + scrollX, y: r.top + scrollY, width: r.width, height: r.height });
    };
    /** The part of `r` left by the boxes that clip it (overflow other than visible), the text's
     *  own element first. */
    const clipped = (e: Element, r: DOMRect): DOMRect | null => {
      let left = r.left;
      let top = r.top;
      let right = r.right;
      let bottom = r.bottom;
      for (let a: Element | null = e; a && a !== document.documentElement; a = a.parentElement) {
        const s = getComputedStyle(a);
        if (s.overflowX === 'visible' && s.overflowY === 'visible') continue;
        const c = a.getBoundingClientRect();
        left = Math.max(left, c.left);
        top = Math.max(top, c.top);
        right = Math.min(right, c.right);
        bottom = Math.min(bottom, c.bottom);
      }
      return right - left > 0.5 && bottom - top > 0.5 ? new DOMRect(left, top, right - left, bottom - top) : null;
    };
    const shown = (e: Element): boolean => e.checkVisibility({ opacityProperty: true, visibilityProperty: true, contentVisibilityAuto: true });
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const text = (n.textContent ?? '').trim();
      const parent = n.parentElement;
      if (!text || !parent || parent.closest('script, style, noscript, option, select, textarea') || !shown(parent)) continue;
      piece++;
      if (parent instanceof SVGElement) {
        const r = clipped(parent, parent.getBoundingClientRect());
        if (r) add(`svg "${text.slice(0, 30)}"`, r);
        continue;
      }
      const range = document.createRange();
      range.selectNodeContents(n);
      for (const line of range.getClientRects()) {
        // Text drawn 1 px small is for screen readers only.
        if (line.width <= 1 || line.height <= 1) continue;
        const r = clipped(parent, line);
        if (r) add(`"${text.slice(0, 30)}"`, r);
      }
    }
    // The walker view's labels, from the scene's layout (CSS px from the canvas's top left).
    const canvas = document.querySelector('canvas.walker-canvas');
    const view = (window as unknown as { __sanwalkView?: { labels: { text: string; x: number; y: number; width: number; height: number }[] } | null }).__sanwalkView;
    if (canvas && view && shown(canvas)) {
      const c = canvas.getBoundingClientRect();
      for (const l of view.labels) {
        piece++;
        const r = clipped(canvas, new DOMRect(c.left + l.x, c.top + l.y, l.width, l.height));
        if (r) add(`walker view "${l.text}"`, r);
      }
    }
    // The stride strip: the kernel's SVG laid over its image, at the size it is drawn.
    const img = document.querySelector<HTMLImageElement>('img.strip-image');
    if (img?.src && shown(img)) {
      const svgText = (window as unknown as { __sanwalkTest: { stripSvg(): string | null } }).__sanwalkTest.stripSvg() ?? '';
      const svg = new DOMParser().parseFromString(svgText, 'image/svg+xml').documentElement;
      const r = img.getBoundingClientRect();
      const host = document.createElement('div');
      host.style.cssText = `position:fixed;left:${r.left}px;top:${r.top}px;width:${r.width}px;height:${r.height}px;pointer-events:none;`;
      svg.setAttribute('width', String(r.width));
      svg.setAttribute('height', String(r.height));
      host.append(document.importNode(svg, true));
      document.body.append(host);
      for (const t of host.querySelectorAll('text')) {
        piece++;
        const b = clipped(img, t.getBoundingClientRect());
        if (b) add(`strip "${(t.textContent ?? '').trim()}"`, b);
      }
      host.remove();
    }
    return out;
  });
}

/** Pairs of boxes of different pieces of text that overlap by more than 2 px each way (a text
 *  box is its font's whole height, accents and descenders included: boxes 2 px into each other
 *  leave their glyphs apart). */
function overlaps(boxes: Box[]): string[] {
  const out: string[] = [];
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i]!;
      const b = boxes[j]!;
      if (a.piece === b.piece) continue;
      const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
      const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
      if (w > 2 && h > 2) out.push(`${a.what} and ${b.what} overlap by ${w.toFixed(1)} x ${h.toFixed(1)} px at (${Math.round(a.x)}, ${Math.round(a.y)})`);
    }
  }
  return out;
}

/** The walker view's footprints down so far, once it has laid out its labels (0 before). */
function footprintsDown(page: Page): Promise<number> {
  return page.evaluate(async () => {
    const w = window as unknown as { __sanwalkView?: { labels: unknown[] } | null; __sanwalkTest: { viewPlayback(): Promise<{ footprints: { shown: number } } | null> } };
    if ((w.__sanwalkView?.labels.length ?? 0) === 0) return 0;
    return (await w.__sanwalkTest.viewPlayback())?.footprints.shown ?? 0;
  });
}

/** Waits until the walk on show has put `steps` footprints down (it plays as the page opens). */
async function waitForSteps(page: Page, steps: number): Promise<void> {
  await expect.poll(() => footprintsDown(page), { timeout: 60_000, interval: 250 }).toBeGreaterThanOrEqual(steps);
}

const SIZES = [
  { name: 'the 320x240 player', size: { width: 320, height: 240 }, query: `embed=1&lang=en#g=${CODE}`, full: false },
  { name: 'the 320x240 player in Japanese', size: { width: 320, height: 240 }, query: `embed=1&lang=ja#g=${CODE}`, full: false },
  { name: 'the 320x240 player with its network', size: { width: 320, height: 240 }, query: `embed=1&show=network&lang=en#g=${CODE}`, full: false },
  { name: 'the 640x480 player', size: { width: 640, height: 480 }, query: `embed=1&lang=en#g=${CODE}`, full: false },
  { name: 'the 640x480 player with its network', size: { width: 640, height: 480 }, query: `embed=1&show=network&lang=en#g=${CODE}`, full: false },
  { name: 'the 640x480 evolver', size: { width: 640, height: 480 }, query: 'embed=1&lang=en', full: false },
  { name: 'the full page at 390x844', size: { width: 390, height: 844 }, query: `lang=en#g=${CODE}`, full: true },
  { name: 'the full page at 390x844 in Japanese', size: { width: 390, height: 844 }, query: `lang=ja#g=${CODE}`, full: true },
  { name: 'the full page at 1440x900', size: { width: 1440, height: 900 }, query: `lang=en#g=${CODE}`, full: true },
  { name: 'the full page at 1440x900 in Japanese', size: { width: 1440, height: 900 }, query: `lang=ja#g=${CODE}`, full: true },
];

describe('no two text labels overlap', () => {
  for (const s of SIZES) {
    it(s.name, async () => {
      const page = await site.context.newPage();
      await page.setViewportSize(s.size);
      await page.goto(`${site.server.url}?${s.query}`);
      if (s.query.includes('#g=')) await waitForShown(page, CODE, 90_000);
      if (s.full) await waitForStrip(page, CODE, 90_000);
      await waitForSteps(page, 6);
      const boxes = await labelBoxes(page);
      // The check sees the page's text, the walker view's labels and (full page) the strip's.
      expect(boxes.length).toBeGreaterThan(10);
      expect(boxes.some((b) => b.what.startsWith('walker view'))).toBe(true);
      if (s.full) expect(boxes.some((b) => b.what.startsWith('strip'))).toBe(true);
      if (s.query.includes('show=network') && s.size.width > 400) expect(boxes.some((b) => b.what.startsWith('svg'))).toBe(true);
      expect(overlaps(boxes)).toEqual([]);
      await page.close();
    });
  }

  it('the 320x240 player keeps its numbers readable and its walker large', async () => {
    const page = await site.context.newPage();
    await page.setViewportSize({ width: 320, height: 240 });
    await page.goto(`${site.server.url}?embed=1&lang=en#g=${CODE}`);
    await waitForShown(page, CODE, 90_000);
    await waitForSteps(page, 1);
    const shown = await page.evaluate(() => (window as unknown as { __sanwalkShown: { replay: { stepLength: number; distance: number; steps: number } } }).__sanwalkShown.replay);
    for (const [id, text] of [
      ['m-step', `${shown.stepLength.toFixed(3)} m`],
      ['m-distance', `${shown.distance.toFixed(2)} m`],
      ['m-steps', String(shown.steps)],
    ] as const) {
      const dd = page.locator(`#${id}`);
      await expect(dd.isVisible()).resolves.toBe(true);
      // Whole (not cut to an ellipsis), inside the frame, at a readable size, named beside it.
      expect(await dd.evaluate((e) => ({ text: e.textContent, fits: e.scrollWidth <= e.clientWidth }))).toEqual({ text, fits: true });
      const box = (await dd.boundingBox())!;
      expect(box.y + box.height).toBeLessThanOrEqual(240);
      expect(await dd.evaluate((e) => Number.parseFloat(getComputedStyle(e).fontSize))).toBeGreaterThanOrEqual(12);
      // Named beside it by its short name (the long one is the full page's).
      const name = await dd.evaluate((e) => {
        const short = e.previousElementSibling?.querySelector('.metric-short');
        return short?.checkVisibility() ? (short.textContent ?? '').trim() : '';
      });
      expect(name.length).toBeGreaterThan(2);
    }
    // The walker: at least 80 px of the 240 (it was about 50 with the numbers hidden).
    const view = (await page.locator('canvas.walker-canvas').boundingBox())!;
    const fraction = await page.evaluate(() => (window as unknown as { __sanwalkView: { walkerHeightFraction: number } }).__sanwalkView.walkerHeightFraction);
    expect(view.height * fraction).toBeGreaterThanOrEqual(80);
    await page.close();
  });
});
