// A course page can teach with it, in Chromium: the page with no genome opens on the
// example walk walking with its numbers filled; the network view's lights and targets equal
// `sanwalk replay --network` frame for frame for three genomes, change in the frame the output
// does and follow the walker view; `?embed=1&show=network` fits its frames; the population view
// fills during a run and follows the fitness chart's cursor.
import fs from 'node:fs';
import path from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { exampleWalk } from '../../scripts/example-walk.mjs';
import { openSite, waitForAsync, waitForState, watchProblems, type Site } from '../support/browser';
import { cliNetwork } from '../support/cli-replay';
import { ROOT } from '../support/kernel-node';
import { WIDTHS, layoutProblems, textOutsideCards } from '../support/layout';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
/** Three walks of the paper run, at three step lengths. */
const GENOMES = [0.3, 0.5, 0.7].map((target) => runs.find((r) => r.target === target)!.code);
const EXAMPLE = exampleWalk(ROOT).example!;

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

interface Course {
  network: { frame: number; frames: number; time: number; lit: string; targets: number[]; circles: number; connections: number; focused: string };
  population: { generation: number; generations: number; individuals: number; counts: number[]; elites: number; picks: number };
  example: string;
}

function course(page: Page): Promise<Course> {
  return page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkCourse: unknown }).__sanwalkCourse)) as Course);
}

async function waitForNetwork(page: Page): Promise<void> {
  await page.waitForFunction(() => ((window as unknown as { __sanwalkCourse?: Course }).__sanwalkCourse?.network.frames ?? 0) > 0, undefined, { timeout: 60_000, polling: 50 });
}

describe('the first screen walks', () => {
  for (const device of [
    { name: 'desktop', size: { width: 1280, height: 800 } },
    { name: 'phone', size: { width: 390, height: 844 } },
  ]) {
    it(`opens on the example walk, walking, its numbers filled (${device.name})`, async () => {
      const page = await site.context.newPage();
      const problems = watchProblems(page);
      await page.setViewportSize(device.size);
      await page.goto(`${site.server.url}?lang=en`);
      // Walking: the view draws the figure and its clock moves; the numbers are the example's.
      await page.waitForFunction(
        (code) => {
          const w = window as unknown as { __sanwalkShown?: { code: string; replay: unknown }; __sanwalkView?: { walkerHeightFraction: number } | null };
          const step = document.querySelector('#m-step')?.textContent ?? '–';
          return w.__sanwalkShown?.code === code && w.__sanwalkShown.replay !== null && (w.__sanwalkView?.walkerHeightFraction ?? 0) > 0 && step !== '–';
        },
        EXAMPLE.code,
        { timeout: 60_000, polling: 20 },
      );
      const ms = await page.evaluate(() => performance.now());
      console.log(`${device.name}: the example walk walks with its numbers filled ${Math.round(ms)} ms after navigation started (target: 2000 ms)`);
      const first = await page.evaluate(() => (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<{ time: number; playing: boolean } | null> } }).__sanwalkTest.viewPlayback());
      await page.waitForTimeout(300);
      const later = await page.evaluate(() => (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<{ time: number; playing: boolean } | null> } }).__sanwalkTest.viewPlayback());
      expect(later!.playing).toBe(true);
      expect(later!.time).toBeGreaterThan(first!.time);
      for (const id of ['m-step', 'm-distance', 'm-steps', 'm-cadence', 'm-fitness', 'm-outcome']) expect(await page.locator(`#${id}`).textContent(), id).not.toBe('–');
      await expect(page.locator('#m-step').textContent()).resolves.toMatch(/^0\.\d{3} m$/);
      // Said plainly to be an example, with the step length it was evolved at.
      await expect(page.locator('#example-note').textContent()).resolves.toBe(`An example: evolved with the paper’s budget at ${EXAMPLE.target.toFixed(2)} m; press Evolve to grow your own.`);
      await expect(page.locator('#example-note').isVisible()).resolves.toBe(true);
      expect((await course(page)).example).toBe(EXAMPLE.code);
      expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
      await page.close();
    });
  }

  it('is the most human of the committed paper walks, and Evolve replaces it', async () => {
    const all = runs as unknown as { code: string; walked: boolean; stable_120s: boolean; replay: { human_rms: number } }[];
    const eligible = all.filter((r) => r.walked && r.stable_120s);
    expect(eligible.length).toBeGreaterThan(1);
    for (const r of eligible) expect(EXAMPLE.humanRms).toBeLessThanOrEqual(r.replay.human_rms);
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&pop=20&gens=2&seed=1&workers=1`);
    await page.waitForFunction((code) => (window as unknown as { __sanwalkCourse?: Course }).__sanwalkCourse?.example === code, EXAMPLE.code, { timeout: 60_000 });
    await waitForState(page, ['ready'], 60_000);
    await page.locator('#b-evolve').click();
    await waitForState(page, ['done'], 120_000);
    await page.waitForFunction((code) => {
      const s = (window as unknown as { __sanwalkShown: { code: string } }).__sanwalkShown;
      return s.code !== '' && s.code !== code;
    }, EXAMPLE.code);
    expect((await course(page)).example).toBe('');
    await expect(page.locator('#example-note').isHidden()).resolves.toBe(true);
    await page.close();
  });

  it('a link with a genome opens that genome, not the example', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en#g=${GENOMES[1]}`);
    await page.waitForFunction((code) => (window as unknown as { __sanwalkShown?: { code: string; replay: unknown } }).__sanwalkShown?.code === code, GENOMES[1], { timeout: 60_000 });
    await waitForNetwork(page);
    expect((await course(page)).example).toBe('');
    await page.close();
  });
});

describe('one look', () => {
  it('no text leaves its card at any width from 320 to 1920 px (the page with the example, and after a run)', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&pop=30&gens=2&seed=1&workers=2`);
    await waitForNetwork(page);
    const check = async (when: string): Promise<void> => {
      for (const width of WIDTHS) {
        await page.setViewportSize({ width, height: 900 });
        await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
        expect(await textOutsideCards(page), `${when} at ${width} px`).toEqual([]);
        expect(await layoutProblems(page, { frame: false }), `${when} at ${width} px`).toEqual([]);
      }
    };
    await check('the example');
    await page.locator('#b-evolve').click();
    await waitForState(page, ['done'], 120_000);
    await page.waitForFunction(() => (window as unknown as { __sanwalkCourse: Course }).__sanwalkCourse.population.generations === 2, undefined, { timeout: 30_000 });
    await check('after a run');
    await page.close();
  });
});

describe('the network view', () => {
  it('lights each node and shows each target as `sanwalk replay --network` says, frame for frame, for three genomes', async () => {
    const page = await site.context.newPage();
    for (const code of GENOMES) {
      const cli = cliNetwork(code);
      expect(cli.header.slice(2, 4)).toEqual(['touch_l', 'hip_front_l']);
      await page.goto(`${site.server.url}?lang=en#g=${code}`);
      await page.waitForFunction((c) => (window as unknown as { __sanwalkShown?: { code: string } }).__sanwalkShown?.code === c, code, { timeout: 60_000 });
      await page.waitForFunction((n) => (window as unknown as { __sanwalkCourse?: Course }).__sanwalkCourse?.network.frames === n, cli.rows.length, { timeout: 60_000, polling: 50 });
      const c = await course(page);
      expect(c.network.circles).toBe(20);
      expect(c.network.connections).toBeGreaterThan(0);
      // Every frame as the view draws it at the frame's time, and half a frame before it (still
      // the frame before: the light changes in the frame the output does, not earlier or later).
      const drawn = await page.evaluate(() => {
        const test = (window as unknown as { __sanwalkCourseTest: { networkAt(t: number): { frame: number; lit: string; targets: string[] }; networkTimes(): number[] } }).__sanwalkCourseTest;
        const times = test.networkTimes();
        return times.map((t, i) => {
          const at = test.networkAt(t);
          const before = i > 0 ? test.networkAt((t + times[i - 1]!) / 2) : at;
          return { t, ...at, before: before.lit, beforeFrame: before.frame };
        });
      });
      expect(drawn.length).toBe(cli.rows.length);
      let changes = 0;
      drawn.forEach((d, i) => {
        const row = cli.rows[i]!;
        expect(d.t).toBeCloseTo(row.t, 5);
        expect(d.frame).toBe(i);
        expect(d.lit, `frame ${i}`).toBe(row.lit);
        expect(d.targets, `frame ${i}`).toEqual(row.targets.map((x) => `${Math.round((x * 180) / Math.PI)}°`));
        if (i > 0) {
          expect(d.beforeFrame).toBe(i - 1);
          expect(d.before).toBe(cli.rows[i - 1]!.lit);
          if (row.lit !== cli.rows[i - 1]!.lit) changes++;
        }
      });
      // A walk switches its nodes many times in 20 s.
      expect(changes).toBeGreaterThan(20);
      // The targets the view holds are the kernel's, to the CSV's 6 decimals.
      const status = (await course(page)).network;
      for (const [k, x] of cli.rows[status.frame]!.targets.entries()) expect(Math.abs(status.targets[k]! - x)).toBeLessThanOrEqual(5e-7 + 1e-9);
    }
    await page.close();
  });

  it('follows the walker view: paused by the stride scrubber, it shows the frame the view is at', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en#g=${GENOMES[1]}`);
    await waitForNetwork(page);
    await page.waitForFunction(() => (window as unknown as { __sanwalkView?: { walkerHeightFraction: number } | null }).__sanwalkView?.walkerHeightFraction !== undefined, undefined, {
      timeout: 60_000,
    });
    for (const phase of ['20', '65']) {
      await page.locator('#view-scrub').fill(phase);
      await waitForAsync(
        page,
        async () => {
          const w = window as unknown as { __sanwalkTest: { viewPlayback(): Promise<{ time: number; playing: boolean } | null> }; __sanwalkCourse: Course };
          const p = await w.__sanwalkTest.viewPlayback();
          return p !== null && !p.playing && w.__sanwalkCourse.network.frame === Math.floor(p.time * 60 + 1e-6);
        },
        { timeout: 10_000, polling: 50 },
      );
    }
    // Pointing at a node names it, in English and in Japanese, and marks its part on the walker.
    await page.locator('.network-node[data-node="0"]').hover();
    await expect(page.locator('.network-caption').textContent()).resolves.toMatch(/^touch sensor, left foot: (on|off) \(output [01]\)$/);
    await page.waitForFunction(() => (window as unknown as { __sanwalkView: { mark: string | null } }).__sanwalkView.mark === '0:foot', undefined, { timeout: 10_000 });
    await page.locator('.network-node[data-node="12"]').hover();
    await page.waitForFunction(() => (window as unknown as { __sanwalkView: { mark: string | null } }).__sanwalkView.mark === '1:hip', undefined, { timeout: 10_000 });
    await page.mouse.move(0, 0);
    await page.waitForFunction(() => (window as unknown as { __sanwalkView: { mark: string | null } }).__sanwalkView.mark === null, undefined, { timeout: 10_000 });
    await page.locator('#lang').selectOption('ja');
    // The Japanese words are fetched when first chosen: the page switches once they are in.
    await page.waitForFunction(() => document.documentElement.lang === 'ja', undefined, { timeout: 10_000 });
    await page.locator('.network-node[data-node="19"]').focus();
    await expect(page.locator('.network-caption').textContent()).resolves.toMatch(/^膝アクチュエータ \(右\): オ[ンフ] \(出力 [01]\); 目標角度 -?\d+°$/);
    expect(await page.locator('.network-node[data-node="19"]').getAttribute('aria-label')).toMatch(/^膝アクチュエータ \(右\)/);
    await page.close();
  });

  it('exports an SVG with one circle a node, and a PNG', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en#g=${GENOMES[0]}`);
    await waitForNetwork(page);
    const [svgDownload] = await Promise.all([page.waitForEvent('download'), page.locator('.network-export[data-kind="svg"]').click()]);
    expect(svgDownload.suggestedFilename()).toBe('sanwalk-network.svg');
    const svg = fs.readFileSync((await svgDownload.path())!, 'utf8');
    expect(svg.startsWith('<?xml')).toBe(true);
    expect(svg.match(/<circle /g)?.length).toBe(20);
    expect(svg).not.toContain('tabindex');
    const [pngDownload] = await Promise.all([page.waitForEvent('download'), page.locator('.network-export[data-kind="png"]').click()]);
    const png = fs.readFileSync((await pngDownload.path())!);
    expect(png.subarray(1, 4).toString()).toBe('PNG');
    expect(png.readUInt32BE(16)).toBe(1080);
    await page.close();
  });
});

describe('?embed=1&show=network', () => {
  for (const frame of [
    { width: 640, height: 480 },
    { width: 320, height: 240 },
  ]) {
    it(`fits ${frame.width}×${frame.height}: the player and its network, no scrolling, no text cut`, async () => {
      const page = await site.context.newPage();
      const problems = watchProblems(page);
      await page.setViewportSize(frame);
      await page.goto(`${site.server.url}?embed=1&show=network&lang=en#g=${GENOMES[1]}`);
      await waitForNetwork(page);
      await page.waitForFunction(() => ((window as unknown as { __sanwalkView?: { walkerHeightFraction: number } | null }).__sanwalkView?.walkerHeightFraction ?? 0) > 0, undefined, {
        timeout: 60_000,
      });
      expect(await layoutProblems(page, { frame: true })).toEqual([]);
      const network = page.locator('.network-svg');
      const view = page.locator('canvas.walker-canvas');
      if (frame.width >= 640) {
        // Side by side, both whole in the frame.
        await expect(network.isVisible()).resolves.toBe(true);
        const n = (await network.boundingBox())!;
        const v = (await view.boundingBox())!;
        expect(n.x).toBeGreaterThanOrEqual(v.x + v.width - 1);
        expect(n.y + n.height).toBeLessThanOrEqual(frame.height);
      } else {
        // Under a toggle: the walker first, the network one press away, and back.
        await expect(network.isVisible()).resolves.toBe(false);
        await page.locator('.view-card .network-toggle').click();
        await expect(network.isVisible()).resolves.toBe(true);
        await expect(view.isVisible()).resolves.toBe(false);
        expect(await layoutProblems(page, { frame: true })).toEqual([]);
        const n = (await network.boundingBox())!;
        expect(n.y + n.height).toBeLessThanOrEqual(frame.height + 1);
        await page.locator('.network-wrap .network-toggle').click();
        await expect(view.isVisible()).resolves.toBe(true);
      }
      // The step labels never cover the walker: looked at over two seconds of the walk, once it
      // has stepped (a frame too low for a label under the ground shows none).
      await expect
        .poll(
          () =>
            page.evaluate(
              async () => (await (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<{ footprints: { shown: number } } | null> } }).__sanwalkTest.viewPlayback())?.footprints.shown ?? 0,
            ),
          {
            timeout: 30_000,
          },
        )
        .toBeGreaterThanOrEqual(3);
      for (let i = 0; i < 5; i++) {
        expect(await page.evaluate(() => (window as unknown as { __sanwalkView: { stepLabelsOverWalker: number } }).__sanwalkView.stepLabelsOverWalker)).toBe(0);
        await page.waitForTimeout(400);
      }
      expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
      await page.close();
    });
  }
});

describe('Copy embed code', () => {
  it('offers player, player and network, evolver and paper experiment at a chosen size, with a live preview', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&step=0.5#g=${GENOMES[1]}`);
    await page.waitForFunction((code) => (window as unknown as { __sanwalkShown?: { code: string } }).__sanwalkShown?.code === code, GENOMES[1], { timeout: 60_000 });
    const kinds = await page.locator('#share-embed-kind option').evaluateAll((o) => o.map((e) => `${(e as HTMLOptionElement).value}:${e.textContent}`));
    expect(kinds).toEqual(['player:Player', 'playerNetwork:Player and network', 'evolver:Evolver', 'paper:Paper experiment']);
    const snippet = async (): Promise<string> => {
      await page.locator('#share-out').evaluate((e) => ((e as HTMLInputElement).value = ''));
      await page.locator('#b-share-embed').click();
      await page.waitForFunction(() => (document.querySelector('#share-out') as HTMLInputElement).value.startsWith('<iframe'), undefined, { timeout: 10_000 });
      return page.locator('#share-out').inputValue();
    };
    await page.locator('#share-embed-kind').selectOption('playerNetwork');
    await page.locator('#share-embed-size').selectOption('320x240');
    const withNetwork = await snippet();
    expect(withNetwork).toContain('width="320" height="240"');
    expect(withNetwork).toMatch(/\?embed=1&amp;show=network&amp;step=0\.5.*#g=/);
    await page.locator('#share-embed-kind').selectOption('paper');
    const paper = await snippet();
    expect(paper).toMatch(/\?embed=1&amp;step=0\.5&amp;pop=1000&amp;gens=100&amp;seed=1"/);
    await page.locator('#share-embed-kind').selectOption('evolver');
    expect(await snippet()).not.toContain('#g=');
    // The preview: the chosen embed, live, at the chosen size scaled to the card; it follows the lists.
    await page.locator('#share-embed-kind').selectOption('playerNetwork');
    await page.locator('.share-preview summary').click();
    const frame = page.locator('.share-preview-frame');
    await expect(frame.getAttribute('src')).resolves.toMatch(/embed=1&show=network/);
    await expect(frame.getAttribute('width')).resolves.toBe('320');
    await page.locator('#share-embed-size').selectOption('640x480');
    await expect(frame.getAttribute('width')).resolves.toBe('640');
    const inner = page.frameLocator('.share-preview-frame');
    await expect(inner.locator('.network-svg').waitFor({ timeout: 60_000 })).resolves.toBeUndefined();
    await page.close();
  });
});

describe('the population view', () => {
  it('shows each generation’s individuals by fate, elites marked, and follows the fitness chart’s cursor', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&pop=60&gens=4&seed=2&workers=2`);
    await waitForState(page, ['ready'], 60_000);
    await page.locator('#b-evolve').click();
    await waitForState(page, ['done'], 180_000);
    await page.waitForFunction(() => (window as unknown as { __sanwalkCourse: Course }).__sanwalkCourse.population.generations === 4, undefined, { timeout: 30_000 });
    const latest = (await course(page)).population;
    expect(latest.generation).toBe(4);
    expect(latest.individuals).toBe(60);
    expect(latest.counts.reduce((a, b) => a + b, 0)).toBe(60);
    expect(latest.elites).toBe(1);
    // The cursor at generation 1 (Home on the fitness panel): the random generation, no elites.
    await page.locator('.chart-fitness canvas').focus();
    await page.keyboard.press('Home');
    await page.waitForFunction(() => (window as unknown as { __sanwalkCourse: Course }).__sanwalkCourse.population.generation === 1, undefined, { timeout: 10_000 });
    const first = (await course(page)).population;
    expect(first.elites).toBe(0);
    expect(first.counts.reduce((a, b) => a + b, 0)).toBe(60);
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => (window as unknown as { __sanwalkCourse: Course }).__sanwalkCourse.population.generation === 2, undefined, { timeout: 10_000 });
    await expect(page.locator('#population canvas').getAttribute('aria-label')).resolves.toMatch(/^Population of generation 2: \d+ walk, \d+ not yet a walk, \d+ fell/);
    await page.close();
  });
});
