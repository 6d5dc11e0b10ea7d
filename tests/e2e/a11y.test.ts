// Accessibility: axe-core finds no serious or critical violation on the desktop page,
// the phone page and the embeds, in English and Japanese, with a walk shown.
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;
const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

/** axe-core's serious and critical violations on the page, one line each. */
async function seriousViolations(page: Page): Promise<string[]> {
  // Evaluated through the test's connection: the page's CSP (script-src 'self') keeps out a tag.
  await page.evaluate(fs.readFileSync(AXE, 'utf8'));
  return page.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(context: Document, options: object): Promise<{ violations: { id: string; impact: string; nodes: { target: string[] }[] }[] }> } }).axe;
    const result = await axe.run(document, { resultTypes: ['violations'] });
    return result.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => `${v.impact} ${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
  });
}

const PAGES = [
  { name: 'desktop', size: { width: 1280, height: 800 }, query: 'lang=en' },
  { name: 'desktop in Japanese', size: { width: 1280, height: 800 }, query: 'lang=ja' },
  { name: 'phone', size: { width: 390, height: 844 }, query: 'lang=en' },
  { name: 'embedded player', size: { width: 640, height: 480 }, query: 'embed=1&lang=en' },
  { name: 'embedded player, small', size: { width: 320, height: 240 }, query: 'embed=1&lang=en' },
  { name: 'embedded player with its network', size: { width: 640, height: 480 }, query: 'embed=1&show=network&lang=en' },
  { name: 'embedded player with its network, small', size: { width: 320, height: 240 }, query: 'embed=1&show=network&lang=en' },
  { name: 'embedded player with its network, in Japanese', size: { width: 640, height: 480 }, query: 'embed=1&show=network&lang=ja' },
];

describe('axe-core', () => {
  for (const p of PAGES) {
    it(`finds no serious or critical violation: ${p.name}`, async () => {
      const page = await site.context.newPage();
      await page.setViewportSize(p.size);
      await page.goto(`${site.server.url}?${p.query}#g=${CODE}`);
      await page.waitForFunction(
        (code) => {
          const s = (window as unknown as { __sanwalkShown?: { code: string; replay: unknown; strip: { figures: number } } }).__sanwalkShown;
          return s?.code === code && s.replay !== null;
        },
        CODE,
        { timeout: 60_000, polling: 100 },
      );
      expect(await seriousViolations(page)).toEqual([]);
      // Every page has its level-one heading (the embed's is for screen readers only).
      // (Rendered ones: the hidden page header's does not count.)
      await expect(page.evaluate(() => [...document.querySelectorAll('h1')].filter((h) => h.getClientRects().length > 0).length)).resolves.toBe(1);
      await page.close();
    });
  }

  it('finds no serious or critical violation: the embedded evolver', async () => {
    const page = await site.context.newPage();
    await page.setViewportSize({ width: 640, height: 480 });
    await page.goto(`${site.server.url}?embed=1&lang=en&step=0.5&pop=30&gens=2`);
    await page.waitForFunction(() => (window as unknown as { __sanwalk?: { state: string } }).__sanwalk?.state === 'ready', undefined, { timeout: 60_000 });
    expect(await seriousViolations(page)).toEqual([]);
    await page.close();
  });
});
