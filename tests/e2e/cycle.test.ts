// The shown walk in Chromium is one measurement: its numbers are `sanwalk replay CODE`'s 20 s
// replay, its footprints are the kernel's steps of that replay, and its gait-cycle chart draws
// both legs over the normal band; the gait cycle's CSV export is `sanwalk replay --cycle`'s file.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, waitForState, watchProblems, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';
import { countColourPixels } from '../support/pixels';
import { cliCycleCsv, cliReplayJson } from '../support/cli-replay';
import { CYCLE_COLORS } from '../../web/chart/shared/draw';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;

interface Shown {
  code: string;
  target: number;
  replay: Record<string, number> | null;
  trial: Record<string, number> | null;
  landings: { steps: number; faults: number };
  cycle: { drawn: number; points: number; legs: { left: boolean; right: boolean } };
}

let site: Site;
let dir: string;

beforeAll(async () => {
  site = await openSite();
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-e2e-cycle-'));
});

afterAll(async () => {
  await site?.close();
});

const shown = (page: Page): Promise<Shown> => page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkShown: unknown }).__sanwalkShown)) as Shown);

async function exportFile(page: Page, kind: string): Promise<{ name: string; bytes: Buffer }> {
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator(`button[data-export="${kind}"]`).click()]);
  const file = path.join(dir, download.suggestedFilename());
  await download.saveAs(file);
  return { name: download.suggestedFilename(), bytes: fs.readFileSync(file) };
}

describe('the shown walk: one 20 s replay for numbers, footprints and gait cycle', () => {
  it('a linked gait: measures = sanwalk replay, footprints = its steps, the gait cycle drawn and exported as the CLI writes it', async () => {
    const cli = cliReplayJson(CODE, 0.5) as Record<string, number>;
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?lang=en#g=${CODE}`);
    await page.waitForFunction(() => (window as unknown as { __sanwalkShown: Shown }).__sanwalkShown.cycle.drawn > 0, undefined, { timeout: 60_000 });
    const s = await shown(page);
    expect(s.code).toBe(CODE);
    // Every replay metric is the CLI's (names differ: camelCase on the page).
    expect(s.replay).toMatchObject({
      steps: cli.steps,
      stepLength: cli.step_length,
      distance: cli.distance,
      swingKneePeak: cli.swing_knee_peak,
      kneeAtStrike: cli.knee_at_strike,
      humanRms: cli.human_rms,
      stumbles: cli.stumbles,
      scuffs: cli.scuffs,
      stutters: cli.stutters,
    });
    // The panel draws the shown walk on the next animation frame (one draw fills all of it).
    await expect.poll(() => page.locator('#m-steps').textContent(), { timeout: 10_000 }).toBe(String(cli.steps));
    await expect(page.locator('#gait-measures [data-measure="human-rms"] dd').textContent()).resolves.toBe(`${cli.human_rms.toFixed(0)}°`);
    await expect(page.locator('#gait-measures [data-measure="swing-knee-peak"] dd').textContent()).resolves.toBe(`${cli.swing_knee_peak.toFixed(0)}°`);
    await expect(page.locator('#gait-measures [data-measure="faults"] dd').textContent()).resolves.toBe(`${cli.stumbles} · ${cli.scuffs} · ${cli.stutters}`);
    await expect(page.locator('#measures-title').textContent()).resolves.toMatch(/20 s replay/);
    await expect(page.locator('#metrics').textContent()).resolves.toMatch(/Fitness \(10 s trial\)/);

    // Footprints: the kernel's landings of this replay, given to the view.
    expect(s.landings).toEqual({ steps: cli.steps, faults: cli.stumbles + cli.scuffs + cli.stutters });
    // (Polled: waitForFunction takes an async predicate's promise as already true.)
    await expect
      .poll(
        () =>
          page.evaluate(
            async () => (await (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<{ footprints: { steps: number } } | null> } }).__sanwalkTest.viewPlayback())?.footprints.steps ?? 0,
          ),
        { timeout: 30_000 },
      )
      .toBeGreaterThan(0);
    const playback = await page.evaluate(() => (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<{ footprints: { steps: number; faults: number } }> } }).__sanwalkTest.viewPlayback());
    expect({ steps: playback.footprints.steps, faults: playback.footprints.faults }).toEqual(s.landings);

    // The gait-cycle chart: both legs' colours on each panel.
    expect(s.cycle.legs).toEqual({ left: true, right: true });
    await page.locator('#cycle').scrollIntoViewIfNeeded();
    for (const joint of ['hip', 'knee']) {
      const shot = await page.locator(`#cycle-${joint}`).screenshot();
      expect(countColourPixels(shot, CYCLE_COLORS.left, 30), `${joint} left`).toBeGreaterThan(40);
      expect(countColourPixels(shot, CYCLE_COLORS.right, 30), `${joint} right`).toBeGreaterThan(40);
      expect(countColourPixels(shot, CYCLE_COLORS.band, 6), `${joint} band`).toBeGreaterThan(200);
    }
    // Axis words are drawn on the canvases; the caption names the reference.
    await expect(page.locator('#cycle .cycle-caption').textContent()).resolves.toMatch(
      /people walking at this walk’s step length \(Schwartz et al. 2008, by speed[^)]*\), aligned to this walk’s toe-off/,
    );
    await expect(page.locator('#cycle').textContent()).resolves.toMatch(/Hip flexion \(degrees\)[\s\S]*Knee flexion \(degrees\)/);

    // Export: the CSV is the command's file byte for byte; the PNG has both legs.
    await page.locator('#export-menu summary').click();
    const csv = await exportFile(page, 'cycleCsv');
    expect(csv.name).toMatch(/-cycle\.csv$/);
    expect(csv.bytes.toString('utf8')).toBe(cliCycleCsv(CODE, 0.5));
    const png = await exportFile(page, 'cyclePng');
    expect(png.name).toMatch(/-cycle\.png$/);
    expect(countColourPixels(png.bytes, CYCLE_COLORS.left, 30)).toBeGreaterThan(80);
    expect(countColourPixels(png.bytes, CYCLE_COLORS.right, 30)).toBeGreaterThan(80);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it("a run's best: the page shows its 20 s replay (= sanwalk replay of the best code), fitness from the 10 s trial", async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?step=0.5&pop=30&gens=3&seed=2&workers=2&autostart=1&lang=en`);
    const s = await waitForState(page, ['done'], 240_000);
    // The view follows the best: the last gait it switched to has the run's best fitness.
    const best = s.history.at(-1)!.best;
    await page.waitForFunction((b) => (window as unknown as { __sanwalkShown: Shown }).__sanwalkShown.trial?.fitness === b, best, { timeout: 60_000 });
    const walk = await shown(page);
    const cli = cliReplayJson(walk.code, 0.5) as Record<string, number>;
    expect(walk.replay).toMatchObject({ steps: cli.steps, stepLength: cli.step_length, distance: cli.distance, humanRms: cli.human_rms });
    // The trial is the run's own evaluation of the genome: the run's best fitness.
    expect(walk.trial!.fitness).toBe(best);
    // The panel draws the shown walk on the next animation frame: wait for that frame's text.
    const text = (id: string) => expect.poll(() => page.locator(id).textContent(), { timeout: 10_000 });
    await text('#m-steps').toBe(String(cli.steps));
    await text('#m-step').toBe(`${cli.step_length.toFixed(3)} m`);
    await text('#m-fitness').toBe(best.toFixed(3));
    await text('#m-code').toBe(walk.code);
    expect(walk.landings.steps).toBe(cli.steps);
    expect(problems.pageErrors).toEqual([]);
    await page.close();
  });
});
