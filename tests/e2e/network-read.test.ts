// A network a student can read, in Chromium: in the paper's figure 1 layout, every label is drawn
// over the connections, weak connections (weight ±1) are fainter than strong ones (±2), and a node
// focused or pointed at brings out its own connections with each one's weight written on it and
// listed in words, the weights being the kernel's (`networkWeights`, the mirror-expanded genome).
import fs from 'node:fs';
import path from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, type Site } from '../support/browser';
import { ROOT, loadKernel } from '../support/kernel-node';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;
const k = loadKernel();
const WEIGHTS = Array.from(k.networkWeights(k.decodeCode(CODE)));
/** Node of target t: each leg's hidden 1-4, hip and knee actuator (kernel::network's order). */
const targetNode = (t: number): number => Math.floor(t / 6) * 10 + 4 + (t % 6);
const written = (w: number): string => `${w > 0 ? '+' : '\u2212'}${Math.abs(w)}`;

/** The kernel's connections of node n, out and in, as the view writes their weights. */
function connectionsOf(n: number): string[] {
  const out: string[] = [];
  for (let s = 0; s < 20; s++) {
    for (let t = 0; t < 12; t++) {
      const w = WEIGHTS[s * 12 + t]!;
      if (w !== 0 && (s === n || targetNode(t) === n)) out.push(written(w));
    }
  }
  return out.sort();
}

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

async function open(page: Page, query = 'lang=en'): Promise<void> {
  await page.goto(`${site.server.url}?${query}#g=${CODE}`);
  await page.waitForFunction(() => ((window as unknown as { __sanwalkCourse?: { network: { frames: number } } }).__sanwalkCourse?.network.frames ?? 0) > 0, undefined, { timeout: 60_000 });
}

function weightsShown(page: Page): Promise<string[]> {
  return page.evaluate(() => [...(window as unknown as { __sanwalkCourse: { network: { weights: string[] } } }).__sanwalkCourse.network.weights].sort());
}

describe('the network, read', () => {
  it('draws every label over the connections, and weak connections fainter than strong ones', async () => {
    const page = await site.context.newPage();
    await open(page);
    const drawn = await page.evaluate(() => {
      const svg = document.querySelector('.network-svg')!;
      const paths = [...svg.querySelectorAll('path[data-weight]')];
      const lastPath = paths[paths.length - 1]!;
      const texts = [...svg.querySelectorAll('text')];
      return {
        paths: paths.length,
        textsUnderLines: texts.filter((t) => !(lastPath.compareDocumentPosition(t) & Node.DOCUMENT_POSITION_FOLLOWING)).map((t) => t.textContent),
        weak: paths.filter((p) => Math.abs(Number(p.getAttribute('data-weight'))) === 1).map((p) => Number(p.getAttribute('stroke-opacity'))),
        strong: paths.filter((p) => Math.abs(Number(p.getAttribute('data-weight'))) === 2).map((p) => Number(p.getAttribute('stroke-opacity'))),
        labels: texts
          .filter((t) => (t.textContent ?? '') !== '')
          .map((t) => {
            const r = t.getBoundingClientRect();
            return { text: t.textContent, x: r.x, y: r.y, w: r.width, h: r.height };
          }),
      };
    });
    expect(drawn.paths).toBe(WEIGHTS.filter((w) => w !== 0).length);
    expect(drawn.textsUnderLines).toEqual([]);
    expect(drawn.weak.length).toBeGreaterThan(0);
    expect(drawn.strong.length).toBeGreaterThan(0);
    expect(Math.max(...drawn.weak)).toBeLessThan(Math.min(...drawn.strong));
    // No two of the figure's labels overlap.
    const overlaps: string[] = [];
    for (const [i, a] of drawn.labels.entries()) {
      for (const b of drawn.labels.slice(i + 1)) {
        if (a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h) overlaps.push(`${a.text} / ${b.text}`);
      }
    }
    expect(overlaps).toEqual([]);
    await page.close();
  });

  it('brings out a node’s connections with the kernel’s weights, on focus and on hover, in English and Japanese', async () => {
    const page = await site.context.newPage();
    await open(page);
    expect(await weightsShown(page)).toEqual([]);
    await expect(page.locator('#network-weights').isHidden()).resolves.toBe(true);
    // The left hip actuator (node 8), from the keyboard.
    await page.locator('.network-node[data-node="8"]').focus();
    expect(await weightsShown(page)).toEqual(connectionsOf(8));
    const list = (await page.locator('#network-weights').textContent()) ?? '';
    expect(list).toMatch(/^Drives: .+ Driven by: /);
    // Each connection in words, with its weight: what it drives, then what drives it (a
    // connection to itself is in both).
    const out = WEIGHTS.filter((w, i) => w !== 0 && Math.floor(i / 12) === 8).length;
    const into = WEIGHTS.filter((w, i) => w !== 0 && targetNode(i % 12) === 8).length;
    expect(into).toBeGreaterThan(0);
    expect(list.match(/[+\u2212][12]/g)?.length).toBe(out + into);
    // The others fade, the node's own stand out.
    const opacity = await page.evaluate(() => {
      const paths = [...document.querySelectorAll<SVGPathElement>('.network-svg path[data-weight]')];
      const own = (p: SVGPathElement): boolean => p.parentElement?.getAttribute('data-source') === '8' || p.getAttribute('data-target') === '8';
      return { own: paths.filter(own).map((p) => Number(p.getAttribute('stroke-opacity'))), other: paths.filter((p) => !own(p)).map((p) => Number(p.getAttribute('stroke-opacity'))) };
    });
    expect(Math.min(...opacity.own)).toBeGreaterThan(0.9);
    expect(Math.max(...opacity.other)).toBeLessThan(0.1);
    // A hidden node of the right leg, pointed at.
    await page.locator('.network-node[data-node="15"]').hover();
    expect(await weightsShown(page)).toEqual(connectionsOf(15));
    await page.mouse.move(0, 0);
    await page.locator('#lang').focus();
    expect(await weightsShown(page)).toEqual([]);
    await page.locator('#lang').selectOption('ja');
    await page.locator('.network-node[data-node="0"]').focus();
    expect(await weightsShown(page)).toEqual(connectionsOf(0));
    await expect(page.locator('#network-weights').textContent()).resolves.toMatch(/^出力先: /);
    await page.close();
  });
});
