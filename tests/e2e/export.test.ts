// The Export menu in real Chromium: the BVH and trajectory CSV downloaded from the page are the
// command's bytes; the .glb built by the browser (its real FileReader) passes Khronos's glTF
// validator; the fitness history, chart PNG and WebM video of a small run download.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
// @ts-expect-error the validator ships no types; its one call is typed where it is used.
import * as validator from 'gltf-validator';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, status, waitForState, watchProblems, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';
import { sanwalk } from '../support/cli';
import { countColourPixels } from '../support/pixels';

type ValidatorReport = { issues: { numErrors: number; messages: { code: string; severity: number }[] } };
const validateBytes = (validator as { validateBytes: (data: Uint8Array) => Promise<ValidatorReport> }).validateBytes;

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;
const SHOTS = process.env.SANWALK_SHOTS; // a folder: also save screenshots of the menu there

let site: Site;
let dir: string;

beforeAll(async () => {
  site = await openSite();
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-e2e-export-'));
  sanwalk(['replay', CODE, '--seconds', '7.5', '--trace', path.join(dir, 'cli.csv'), '--bvh', path.join(dir, 'cli.bvh'), '--fps', '30']);
});

afterAll(async () => {
  await site?.close();
});

/** Clicks an Export button and returns the downloaded file's name and bytes. */
async function exportFile(page: Page, kind: string, timeout = 60_000): Promise<{ name: string; bytes: Buffer }> {
  const [download] = await Promise.all([page.waitForEvent('download', { timeout }), page.locator(`button[data-export="${kind}"]`).click()]);
  const file = path.join(dir, download.suggestedFilename());
  await download.saveAs(file);
  return { name: download.suggestedFilename(), bytes: fs.readFileSync(file) };
}

async function openMenu(page: Page): Promise<void> {
  await page.locator('#export-menu summary').click();
  await expect(page.locator('.export-panel').isVisible()).resolves.toBe(true);
}

describe('Export menu', () => {
  it('downloads the shared gait as the command writes it: BVH and trajectory CSV byte-identical, a valid .glb, a WebM of the walk', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?code=${CODE}&lang=en`);
    await waitForState(page, ['ready'], 60_000);
    await page.waitForFunction(() => document.querySelector('.view-hud')?.textContent?.includes('t ='), undefined, { timeout: 60_000 });
    await openMenu(page);
    await page.locator('#export-fps').selectOption('30');
    await page.locator('#export-length').fill('7.5');
    await page.waitForFunction(() => !(document.querySelector('button[data-export="bvh"]') as HTMLButtonElement).disabled, undefined, { timeout: 10_000 });
    if (SHOTS) await page.screenshot({ path: path.join(SHOTS, 'export-menu.png') });

    const bvh = await exportFile(page, 'bvh');
    expect(bvh.name).toMatch(/^sanwalk-[A-Za-z0-9_-]{10}-30fps-7\.5s\.bvh$/);
    expect(bvh.bytes.length).toBeGreaterThan(1000);
    expect(bvh.bytes.equals(fs.readFileSync(path.join(dir, 'cli.bvh')))).toBe(true);
    await page.waitForFunction(() => document.querySelector('.export-status-text')?.textContent?.startsWith('Saved'), undefined, { timeout: 10_000 });

    const csv = await exportFile(page, 'trace');
    expect(csv.bytes.equals(fs.readFileSync(path.join(dir, 'cli.csv')))).toBe(true);

    const glb = await exportFile(page, 'glb');
    expect(glb.bytes.subarray(0, 4).toString('latin1')).toBe('glTF');
    const report = await validateBytes(new Uint8Array(glb.bytes));
    expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    expect(report.issues.numErrors).toBe(0);

    // Video: at 4× the 20 s walk records in about 6 s, with progress shown meanwhile.
    await page.locator('.view-speed select').selectOption('4');
    const recorded = exportFile(page, 'video', 120_000);
    await page.waitForFunction(() => /Recording the walk… \d+%/.test(document.querySelector('.export-status-text')?.textContent ?? ''), undefined, { timeout: 20_000 });
    await expect(page.locator('.export-progress').isVisible()).resolves.toBe(true);
    if (SHOTS) await page.screenshot({ path: path.join(SHOTS, 'export-recording.png') });
    const video = await recorded;
    expect(video.name).toMatch(/\.webm$/);
    expect(video.bytes.readUInt32BE(0)).toBe(0x1a45dfa3); // EBML, the container WebM is
    expect(video.bytes.subarray(0, 64).toString('latin1')).toContain('webm');
    expect(video.bytes.length).toBeGreaterThan(100_000); // seconds of a moving walker, not one frame
    // A video track (VP9 or VP8) and many clusters of frames. (Decoding it in this page is
    // refused by headless Chromium's media URL check, so the container is read here.)
    expect(video.bytes.includes(Buffer.from('V_VP9')) || video.bytes.includes(Buffer.from('V_VP8'))).toBe(true);
    let clusters = 0;
    const clusterId = Buffer.from([0x1f, 0x43, 0xb6, 0x75]);
    for (let at = video.bytes.indexOf(clusterId); at >= 0; at = video.bytes.indexOf(clusterId, at + 4)) clusters++;
    expect(clusters).toBeGreaterThanOrEqual(1);

    // A bad length is refused at the field, and BVH stays off until it is fixed.
    await page.locator('#export-length').fill('abc');
    await expect(page.locator('.export-error').isVisible()).resolves.toBe(true);
    await expect(page.locator('button[data-export="bvh"]').isDisabled()).resolves.toBe(true);
    // Walk cycles: a loopable BVH, and glTF/CSV cut the same cycles (the kernel's clip).
    await page.locator('#export-unit').selectOption('cycles');
    await expect(page.locator('#export-length').inputValue()).resolves.toBe('2');
    await expect(page.locator('button[data-export="glb"]').isDisabled()).resolves.toBe(false);
    const cycles = await exportFile(page, 'bvh');
    expect(cycles.name).toMatch(/-30fps-2cycles\.bvh$/);
    expect(cycles.bytes.toString('utf8')).toMatch(/^HIERARCHY\nROOT Hips/);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it('after a small run: the fitness history CSV and the chart PNG', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?step=0.5&pop=30&gens=3&seed=4&workers=1&autostart=1&lang=en`);
    const s = await waitForState(page, ['done'], 240_000);
    await page.waitForFunction(() => document.querySelector('.view-hud')?.textContent?.includes('t ='), undefined, { timeout: 60_000 });
    await openMenu(page);

    const history = await exportFile(page, 'history');
    const lines = history.bytes.toString('utf8').trimEnd().split('\n');
    expect(lines[0]).toBe('generation,best_fitness,mean_fitness,best_step_length,best_distance');
    expect(lines.length).toBe(1 + s.history.length);
    lines.slice(1).forEach((line, i) => {
      const [g, best, mean] = line.split(',').map(Number);
      expect(g).toBe(s.history[i]!.generation);
      expect(best).toBeCloseTo(s.history[i]!.best, 5);
      expect(mean).toBeCloseTo(s.history[i]!.mean, 5);
    });

    // This run's best falls within seconds: asked for walk cycles, the menu says why not, and the page works on.
    await page.locator('#export-unit').selectOption('cycles');
    await page.locator('button[data-export="bvh"]').click();
    await page.waitForFunction(() => document.querySelector('.export-status')?.classList.contains('export-failed'), undefined, { timeout: 60_000 });
    await expect(page.locator('.export-status-text').textContent()).resolves.toMatch(/^Export failed: this gait does not walk 2 full cycles \(it stops: .+\)/);

    const chart = await exportFile(page, 'chart');
    const png = PNG.sync.read(chart.bytes);
    expect(png.width).toBeGreaterThan(200);
    expect(png.height).toBeGreaterThan(300); // two panels, one under the other
    // Not blank: the best-fitness line's blue is drawn.
    expect(countColourPixels(chart.bytes, '#1f6feb')).toBeGreaterThan(20);
    // and the step length's green, in the second panel (the lower half).
    const lower = new PNG({ width: png.width, height: png.height >> 1 });
    PNG.bitblt(png, lower, 0, png.height - lower.height, png.width, lower.height, 0, 0);
    expect(countColourPixels(PNG.sync.write(lower), '#0f9d76')).toBeGreaterThan(20);
    if (SHOTS) fs.writeFileSync(path.join(SHOTS, 'export-chart.png'), chart.bytes);

    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    expect((await status(page)).state).toBe('done');
    await page.close();
  });

  it('says clearly when the browser cannot record video, and the other exports still work', async () => {
    const page = await site.context.newPage();
    await page.addInitScript(() => {
      delete (window as { MediaRecorder?: unknown }).MediaRecorder;
    });
    await page.goto(`${site.server.url}?code=${CODE}&lang=en`);
    await waitForState(page, ['ready'], 60_000);
    await page.waitForFunction(() => document.querySelector('.view-hud')?.textContent?.includes('t ='), undefined, { timeout: 60_000 });
    await openMenu(page);
    await page.locator('button[data-export="video"]').click();
    await page.waitForFunction(() => document.querySelector('.export-status')?.classList.contains('export-failed'), undefined, { timeout: 10_000 });
    await expect(page.locator('.export-status-text').textContent()).resolves.toContain('Video cannot be recorded in this browser (MediaRecorder is missing)');
    const bvh = await exportFile(page, 'bvh');
    expect(bvh.bytes.toString('utf8')).toMatch(/^HIERARCHY/);
    await page.close();
  });
});
