// The main thread stays free while paper-sized generations (population 1000) are evaluated:
// no long task (> 50 ms) during the run, and requestAnimationFrame keeps firing.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, status, waitForState, type Site } from '../support/browser';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

interface Probe {
  longTasks: { start: number; duration: number }[];
  frames: number[];
}

describe('main thread during a population-1000 run', () => {
  it('has no long task and keeps animating', async () => {
    const page = await site.context.newPage();
    await page.addInitScript(() => {
      const probe: Probe = { longTasks: [], frames: [] };
      (window as unknown as { __probe: Probe }).__probe = probe;
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) probe.longTasks.push({ start: e.startTime, duration: e.duration });
      }).observe({ type: 'longtask', buffered: true });
      const frame = (t: number): void => {
        probe.frames.push(t);
        requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
    });
    // Enough generations to watch the main thread for a few seconds however fast the kernel is.
    await page.goto(`${site.server.url}?pop=1000&gens=40&workers=2&autostart=1`);
    const before = await waitForState(page, ['running'], 60_000);
    const start = await page.evaluate(() => performance.now());
    await Promise.race([waitForState(page, ['done'], 300_000), page.waitForTimeout(4000)]);
    const end = await page.evaluate(() => performance.now());
    const after = await status(page);
    const probe = await page.evaluate(() => (window as unknown as { __probe: Probe }).__probe);
    await page.locator('#b-reset').click();
    // The window saw population-1000 generations being evaluated, not an idle page.
    expect(after.history.length - before.history.length).toBeGreaterThanOrEqual(1);

    const during = probe.longTasks.filter((t) => t.start + t.duration >= start && t.start <= end).map((t) => ({ ...t, afterRunStart: Math.round(t.start - start) }));
    expect(during, `long tasks during the run: ${JSON.stringify(during)}`).toEqual([]);

    const frames = probe.frames.filter((t) => t >= start && t <= end);
    const seconds = (end - start) / 1000;
    expect(seconds).toBeGreaterThan(0.5);
    const fps = frames.length / seconds;
    let maxGap = 0;
    for (let i = 1; i < frames.length; i++) maxGap = Math.max(maxGap, frames[i]! - frames[i - 1]!);
    console.log(`run ${seconds.toFixed(1)} s, ${fps.toFixed(1)} frames/s, longest gap between frames ${maxGap.toFixed(0)} ms`);
    // Lenient for software WebGL on two busy cores, yet a blocked main thread fails both.
    expect(fps).toBeGreaterThan(15);
    expect(maxGap).toBeLessThan(1000);
    await page.close();
  });
});
