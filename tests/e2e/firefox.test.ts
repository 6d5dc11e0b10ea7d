// The core user paths in Firefox (Debian's firefox-esr through puppeteer-core, WebDriver BiDi):
// a small run evolves to the native genome, a share link shows the numbers `sanwalk replay`
// prints, the embed page plays it, and an export writes the command's bytes. Headless Firefox
// here has no WebGL: the page must say so in place of the 3D view, and everything else works.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cliEvolveCode, sanwalk } from '../support/cli';
import { cliReplay } from '../support/cli-replay';
import { keepSavedFiles, openFirefox, waitForRunState, watchPageErrors, type FirefoxSite } from '../support/firefox';

const RUN = { step: 0.5, pop: 40, gens: 3, seed: 3 };
let site: FirefoxSite;
/** The native genome of RUN: what the evolve test must reach, and the gait the others open. */
let bestCode = '';

beforeAll(async () => {
  bestCode = cliEvolveCode(RUN);
  site = await openFirefox();
});

afterAll(async () => {
  await site?.close();
});

type Shown = { code: string; replay: unknown; view: 'starting' | 'shown' | 'unavailable' };
type Share = { code: string; metrics: { distance: number; steps: number; stepLength: number } | null; error: string; embed: string };

function shown(page: Page): Promise<Shown> {
  return page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkShown: unknown }).__sanwalkShown)) as Shown);
}

/** The 3D view started, or in its place the note that it needs WebGL (never nothing). */
async function expectViewOrNote(page: Page): Promise<void> {
  await page.waitForFunction(() => (window as unknown as { __sanwalkShown: Shown }).__sanwalkShown.view !== 'starting', { timeout: 60_000, polling: 100 });
  const view = (await shown(page)).view;
  if (view === 'shown') {
    expect(await page.$$eval('canvas.walker-canvas', (c) => c.length)).toBe(1);
    return;
  }
  const note = await page.$eval('#view-note', (e) => ({
    text: e.textContent ?? '',
    visible: (e as HTMLElement).offsetHeight > 0 && (e as HTMLElement).offsetWidth > 0,
    inView: e.parentElement?.id === 'view',
  }));
  expect(note.inView).toBe(true);
  expect(note.visible).toBe(true);
  expect(note.text).toMatch(/The 3D view needs WebGL/);
  expect(note.text).toMatch(/Everything else works/);
}

async function waitForShare(page: Page, code: string): Promise<Share> {
  await page.waitForFunction(
    (c: string) => {
      const s = (window as unknown as { __sanwalkShare?: Share }).__sanwalkShare;
      return s !== undefined && ((s.code === c && s.metrics !== null) || s.error !== '');
    },
    { timeout: 60_000, polling: 100 },
    code,
  );
  const s = await page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkShare: unknown }).__sanwalkShare)) as Share);
  expect(s.error).toBe('');
  return s;
}

const text = (page: Page, selector: string): Promise<string> => page.$eval(selector, (e) => e.textContent ?? '');

describe('sanwalk in Firefox', () => {
  it('evolves ?step=0.5&pop=40&gens=3&seed=3 to the native genome, charts it, and the view is there or says why not', async () => {
    const page = await site.browser.newPage();
    const seen = watchPageErrors(page);
    await page.goto(`${site.server.url}?step=0.5&pop=40&gens=3&seed=3&workers=2&autostart=1&lang=en`);
    const s = await waitForRunState(page, ['done'], 240_000);
    expect(s.history.length).toBe(3);
    expect(s.bestCode).toBe(bestCode);
    await page.waitForFunction(() => document.querySelector('#p-status')?.textContent?.includes('3 of 3'), { timeout: 10_000, polling: 100 });
    await page.waitForFunction((c: string) => document.querySelector('#m-code')?.textContent === c, { timeout: 30_000, polling: 100 }, s.bestCode);
    expect(await page.$$eval('#chart canvas.chart-canvas', (c) => c.length)).toBe(2);
    await expectViewOrNote(page);
    expect(seen.pageErrors).toEqual([]);
    await page.close();
  });

  it('opens a share link and shows the numbers `sanwalk replay` prints', async () => {
    const cli = cliReplay(bestCode);
    const page = await site.browser.newPage();
    const seen = watchPageErrors(page);
    await page.goto(`${site.server.url}?lang=en#g=${bestCode}`);
    const shared = await waitForShare(page, bestCode);
    expect(shared.metrics).toEqual({ distance: cli.distance, steps: cli.steps, stepLength: cli.step_length });
    await page.waitForFunction((want: string) => document.querySelector('#m-steps')?.textContent === want, { timeout: 30_000, polling: 100 }, String(cli.steps));
    expect(await text(page, '#m-step')).toBe(`${cli.step_length.toFixed(3)} m`);
    expect(await text(page, '#m-distance')).toBe(`${cli.distance.toFixed(2)} m`);
    await expectViewOrNote(page);
    expect(seen.pageErrors).toEqual([]);
    await page.close();
  });

  it('plays a gait on the embed page', async () => {
    const cli = cliReplay(bestCode);
    const page = await site.browser.newPage();
    const seen = watchPageErrors(page);
    await page.goto(`${site.server.url}?embed=1&lang=en#g=${bestCode}`);
    const shared = await waitForShare(page, bestCode);
    expect(shared.embed).toBe('player');
    expect(shared.metrics).toEqual({ distance: cli.distance, steps: cli.steps, stepLength: cli.step_length });
    await expectViewOrNote(page);
    expect(seen.pageErrors).toEqual([]);
    await page.close();
  });

  it('exports the shown gait as BVH and trajectory CSV, byte-identical to the command', async () => {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-ff-export-'));
    sanwalk(['replay', bestCode, '--seconds', '4', '--trace', path.join(dir, 'cli.csv'), '--bvh', path.join(dir, 'cli.bvh'), '--fps', '30']);
    const page = await site.browser.newPage();
    const seen = watchPageErrors(page);
    await keepSavedFiles(page);
    await page.goto(`${site.server.url}?lang=en&code=${bestCode}`);
    await waitForShare(page, bestCode);
    await page.click('#export-menu summary');
    // The menu's code loads as the button is first reached: its fields come once it is in.
    await page.waitForSelector('#export-fps', { timeout: 30_000 });
    await page.select('#export-fps', '30');
    await page.$eval('#export-length', (e) => {
      const input = e as HTMLInputElement;
      input.value = '4';
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await page.waitForFunction(() => !(document.querySelector('button[data-export="bvh"]') as HTMLButtonElement).disabled, { timeout: 30_000, polling: 100 });
    const saved = (n: number) => page.waitForFunction((k: number) => (window as unknown as { __saved: unknown[] }).__saved.length >= k, { timeout: 60_000, polling: 100 }, n);
    await page.click('button[data-export="bvh"]');
    await saved(1);
    await page.click('button[data-export="trace"]');
    await saved(2);
    const files = await page.evaluate(() => (window as unknown as { __saved: { name: string; text: string }[] }).__saved);
    expect(files[0]!.name).toMatch(/-30fps-4s\.bvh$/);
    expect(files[0]!.text).toBe(fs.readFileSync(path.join(dir, 'cli.bvh'), 'utf8'));
    expect(files[1]!.name).toMatch(/\.csv$/);
    expect(files[1]!.text).toBe(fs.readFileSync(path.join(dir, 'cli.csv'), 'utf8'));
    // Video records the 3D view: without WebGL the menu says so instead of offering it.
    if ((await shown(page)).view === 'unavailable') {
      expect(await page.$eval('button[data-export="video"]', (b) => (b as HTMLButtonElement).disabled)).toBe(true);
      expect(await text(page, '#export-video-note')).toMatch(/^Video cannot be recorded in this browser \(it records the 3D view, which needs WebGL/);
    }
    expect(seen.pageErrors).toEqual([]);
    await page.close();
  });
});
