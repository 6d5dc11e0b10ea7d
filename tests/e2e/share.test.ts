// Share links and embedding in real Chromium: a `#g=` link shows exactly the `sanwalk replay`
// numbers; the app embedded in an <iframe> on a second origin talks the message API; bad links
// leave a visible message and a working app with its defaults.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import { serveStatic, type StaticServer } from '../../scripts/static-server.mjs';
import { openSite, status, waitForState, watchProblems, type Site } from '../support/browser';
import { cliEvolveCode } from '../support/cli';
import { cliReplay } from '../support/cli-replay';

let site: Site;
let host: StaticServer;
let hostDir: string;
let code: string;

interface ShareStatus {
  code: string;
  link: string;
  metrics: { distance: number; steps: number; stepLength: number } | null;
  error: string;
}

function shareStatus(page: Page | Frame): Promise<ShareStatus> {
  return page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkShare: unknown }).__sanwalkShare)) as never);
}

beforeAll(async () => {
  site = await openSite();
  code = cliEvolveCode({ step: 0.5, pop: 40, gens: 3, seed: 1 });
  // The course page: another port of the same static server, so another origin.
  hostDir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-host-'));
  fs.writeFileSync(
    path.join(hostDir, 'index.html'),
    `<!doctype html><meta charset="utf-8"><title>course page</title>
<p>A course page embedding sanwalk.</p>
<script>
  window.received = [];
  window.origins = [];
  addEventListener('message', (e) => {
    if (!e.data || typeof e.data.type !== 'string' || !e.data.type.startsWith('sanwalk:')) return;
    window.received.push(e.data);
    window.origins.push(e.origin);
  });
  window.embed = (src) => {
    const f = document.createElement('iframe');
    f.src = src; f.width = '640'; f.height = '480'; f.id = 'app';
    document.body.append(f);
  };
  window.send = (m, origin) => document.getElementById('app').contentWindow.postMessage(m, origin);
</script>`,
  );
  host = await serveStatic(hostDir, { prefix: '/' });
});

afterAll(async () => {
  await site?.close();
  await host?.close();
  if (hostDir) fs.rmSync(hostDir, { recursive: true, force: true });
});

describe('share links and embedding in Chromium', () => {
  it('#g=CODE shows the gait walking with the numbers `sanwalk replay CODE` prints', async () => {
    const cli = cliReplay(code);
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?pop=40&gens=2&seed=4&workers=2#g=${code}`);
    await page.waitForFunction(() => (window as unknown as { __sanwalkShare?: { metrics: unknown } }).__sanwalkShare?.metrics, undefined, { timeout: 60_000 });
    const shared = await shareStatus(page);
    expect(shared.code).toBe(code);
    expect(shared.metrics).toEqual({ distance: cli.distance, steps: cli.steps, stepLength: cli.step_length });
    // What a person reads: the same numbers at the page's precision.
    await page.waitForFunction((want) => document.querySelector('#m-steps')?.textContent === want, String(cli.steps), { timeout: 10_000 });
    await expect(page.locator('#m-step').textContent()).resolves.toBe(`${cli.step_length.toFixed(3)} m`);
    await expect(page.locator('#m-distance').textContent()).resolves.toBe(`${cli.distance.toFixed(2)} m`);
    await expect(page.locator('#gait-tag').textContent()).resolves.toBe('Genome from the link');
    await expect(page.locator('#m-code').textContent()).resolves.toBe(code);

    // Share gait: a URL of at most 300 characters that opens the same gait.
    await page.locator('#b-share-gait').click();
    await page.waitForFunction(() => (document.querySelector('#share-out') as HTMLInputElement | null)?.value, undefined, { timeout: 10_000 });
    const link = await page.locator('#share-out').inputValue();
    expect(link.length).toBeLessThanOrEqual(300);
    expect(link).toBe(`${site.server.url}?step=0.5&pop=40&gens=2&seed=4#g=${code}`);
    await page.waitForFunction(() => /clipboard|copy/i.test(document.querySelector('#share-status')?.textContent ?? ''), undefined, { timeout: 10_000 });
    // Copy embed code: an <iframe> snippet of the compact player.
    await page.locator('#b-share-embed').click();
    await page.waitForFunction(() => (document.querySelector('#share-out') as HTMLInputElement).value.startsWith('<iframe'), undefined, { timeout: 10_000 });
    const snippet = await page.locator('#share-out').inputValue();
    expect(snippet).toContain(`src="${site.server.url}?embed=1&amp;step=0.5&amp;pop=40&amp;gens=2&amp;seed=4#g=${code}"`);

    // Evolve from here: a run whose generation 0 holds the shared genome.
    await page.locator('#b-evolve-from').click();
    const s = await waitForState(page, ['done'], 120_000);
    expect(s.history.map((h) => h.generation)).toEqual([0, 1]);
    expect(s.workerEvaluations.reduce((a, b) => a + b, 0)).toBe(40 * 2);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it('embedded from a second origin: ready, generation, done, then load → gait with the same metrics', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(host.url);
    const appOrigin = new URL(site.server.url).origin;
    expect(new URL(host.url).origin).not.toBe(appOrigin);
    await page.evaluate((src) => (window as unknown as { embed(s: string): void }).embed(src), `${site.server.url}?embed=1&step=0.5&pop=40&gens=3&seed=1&workers=2`);
    const received = (): Promise<{ type: string; [k: string]: unknown }[]> => page.evaluate(() => (window as unknown as { received: never[] }).received);
    const waitFor = (type: string, count = 1): Promise<unknown> =>
      page.waitForFunction(([t, n]) => (window as unknown as { received: { type: string }[] }).received.filter((m) => m.type === t).length >= (n as number), [type, count] as const, {
        timeout: 120_000,
        polling: 100,
      });
    await waitFor('sanwalk:ready');
    expect((await received())[0]).toEqual({ type: 'sanwalk:ready', version: 1 });
    const frame = page.frames().find((f) => f.url().startsWith(site.server.url))!;
    expect(await frame.evaluate(() => document.documentElement.dataset.embed)).toBe('evolver');
    // Chrome that a player does not need is hidden; the link back to the full app is there.
    await expect(frame.locator('.chart-card').isVisible()).resolves.toBe(false);
    await expect(frame.locator('#share-full').isVisible()).resolves.toBe(true);

    // Messages of the wrong shape, or sent by anyone else, are ignored.
    await page.evaluate((o) => {
      const send = (window as unknown as { send(m: unknown, o: string): void }).send;
      for (const m of [
        'sanwalk:start',
        { type: 'sanwalk:start', extra: 1 },
        { type: 'sanwalk:load', link: 5 },
        { type: 'sanwalk:load', link: '#g=x', html: '<img src=x onerror=alert(1)>' },
        null,
        [1],
      ])
        send(m, o);
    }, appOrigin);
    await page.waitForTimeout(1500);
    expect((await status(frame as unknown as Page)).state).toBe('ready');
    expect((await received()).map((m) => m.type)).toEqual(['sanwalk:ready']);

    await page.evaluate((o) => (window as unknown as { send(m: unknown, o: string): void }).send({ type: 'sanwalk:start' }, o), appOrigin);
    await waitFor('sanwalk:done');
    const all = await received();
    const generations = all.filter((m) => m.type === 'sanwalk:generation');
    expect(generations.map((g) => g.generation)).toEqual([0, 1, 2]);
    for (const g of generations) {
      expect(Object.keys(g).sort()).toEqual(['best', 'evaluationsPerSecond', 'generation', 'mean', 'type']);
      expect(g.best as number).toBeGreaterThanOrEqual(g.mean as number);
    }
    const done = all.find((m) => m.type === 'sanwalk:done') as unknown as {
      generation: number;
      best: number;
      link: string;
      metrics: Record<string, number>;
      gallery: { link: string; metrics: Record<string, number> }[];
    };
    // The run's distinct walks travel with it; a run this small may have none yet.
    expect(Array.isArray(done.gallery)).toBe(true);
    for (const walk of done.gallery) {
      expect(walk.link).toContain('#g=');
      expect(typeof walk.metrics.stepLength).toBe('number');
    }
    expect(done.generation).toBe(2);
    expect(done.best).toBe(generations[2]!.best);
    expect(done.link.length).toBeLessThanOrEqual(300);
    // The embedded run is the native one, and its link carries it.
    expect(done.link).toBe(`${site.server.url}?step=0.5&pop=40&gens=3&seed=1#g=${code}`);
    const cli = cliReplay(code);
    expect(done.metrics).toEqual({ distance: cli.distance, steps: cli.steps, stepLength: cli.step_length });

    await page.evaluate(([m, o]) => (window as unknown as { send(m: unknown, o: string): void }).send(m, o as string), [{ type: 'sanwalk:load', link: done.link }, appOrigin] as const);
    await waitFor('sanwalk:gait');
    const gait = (await received()).find((m) => m.type === 'sanwalk:gait') as unknown as { link: string; metrics: unknown };
    expect(gait.metrics).toEqual(done.metrics);
    expect(gait.link).toBe(done.link);
    expect(new Set(await page.evaluate(() => (window as unknown as { origins: string[] }).origins))).toEqual(new Set([appOrigin]));
    await frame.waitForFunction((c) => document.querySelector('#m-code')?.textContent === c, code, { timeout: 10_000 });
    expect(problems.pageErrors).toEqual([]);
    expect(problems.failedRequests).toEqual([]);
    await page.close();
  });

  it('a player embed (?embed=1#g=) shows the walker and its metrics with minimal chrome', async () => {
    const page = await site.context.newPage();
    await page.setViewportSize({ width: 640, height: 480 });
    await page.goto(`${site.server.url}?embed=1#g=${code}`);
    await page.waitForFunction(() => (window as unknown as { __sanwalkShare?: { metrics: unknown } }).__sanwalkShare?.metrics, undefined, { timeout: 60_000 });
    await expect(page.locator('.panel').isVisible()).resolves.toBe(false);
    await expect(page.locator('.top').isVisible()).resolves.toBe(false);
    await expect(page.locator('#m-step').isVisible()).resolves.toBe(true);
    await expect(page.locator('canvas.walker-canvas').isVisible()).resolves.toBe(true);
    const href = await page.locator('#share-full').getAttribute('href');
    expect(href).toBe(`${site.server.url}?step=0.5&pop=1000&gens=100&seed=1#g=${code}`);
    await page.close();
  });

  it('bad links: a visible message, no uncaught error, the app open with its defaults', async () => {
    const truncated = code.slice(0, 80);
    const flipped = code.slice(0, 40) + (code[40] === 'A' ? 'B' : 'A') + code.slice(41);
    const otherVersion = `C${code.slice(1)}`;
    const cases: [string, RegExp][] = [
      [`#g=${truncated}`, /wrong length/],
      [`#g=${flipped}`, /damaged/],
      [`#g=${otherVersion}`, /another version/],
      [`#g=<img src=x onerror="window.__pwned=1">`, /cannot be in it/],
      [`#g=${'A'.repeat(1 << 20)}`, /characters long/],
    ];
    for (const [fragment, says] of cases) {
      const page = await site.context.newPage();
      const problems = watchProblems(page);
      await page.goto(`${site.server.url}${fragment}`);
      await waitForState(page, ['ready'], 60_000);
      await page.waitForFunction(() => (window as unknown as { __sanwalkShare?: { error: string } }).__sanwalkShare?.error, undefined, { timeout: 30_000 });
      const message = page.locator('#messages .message').first();
      await expect(message.isVisible()).resolves.toBe(true);
      const text = (await message.textContent()) ?? '';
      expect(text, fragment.slice(0, 60)).toMatch(says);
      expect(text).toMatch(/default settings/);
      expect(problems.pageErrors).toEqual([]);
      expect(problems.console).toEqual([]);
      expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
      expect(await page.locator('#messages img').count()).toBe(0);
      // The app itself is as a plain visit leaves it.
      await expect(page.locator('#f-pop').inputValue()).resolves.toBe('1000');
      await expect(page.locator('#f-step').inputValue()).resolves.toBe('0.50');
      await expect(page.locator('#b-evolve').isEnabled()).resolves.toBe(true);
      await expect(page.locator('#m-step').textContent()).resolves.toBe('–');
      await page.close();
    }
  });
});
