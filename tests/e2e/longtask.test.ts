// The main thread stays free while paper-sized generations (population 1000) are evaluated:
// no main-thread task that keeps the thread busy for over 50 ms (its own CPU time in Chromium's
// trace, so load from other processes on the machine does not count as the page's), and
// requestAnimationFrame keeps firing (at a quiet machine's rate, scaled by the share of the cores
// other processes left to the browser, tests/support/machine-load.ts). The page as a person sees
// it during the paper's 1000 × 100 run, the population view drawing each generation's thousand
// dots among it.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, status, waitForState, type Site } from '../support/browser';
import { cpuSample, shareLeft } from '../support/machine-load';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

/** One event of Chromium's trace (the fields used here; times in microseconds). */
interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  ts?: number;
  dur?: number;
  tdur?: number;
  args?: { name?: string };
}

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
    await page.goto(`${site.server.url}?pop=1000&gens=100&workers=2&autostart=1`);
    const before = await waitForState(page, ['running'], 60_000);
    // Chromium's own trace of the window: every main-thread task with its wall time (dur) and the
    // CPU time its thread spent on it (tdur). Load from other processes stretches the wall time
    // of a task the page did not make longer; only the thread's own time says how long the page
    // kept its main thread busy.
    const cdp = await site.context.newCDPSession(page);
    const events: TraceEvent[] = [];
    cdp.on('Tracing.dataCollected', (e) => {
      events.push(...(e.value as unknown as TraceEvent[]));
    });
    await cdp.send('Tracing.start', { traceConfig: { includedCategories: ['toplevel', 'devtools.timeline', 'disabled-by-default-devtools.timeline'] }, transferMode: 'ReportEvents' });
    const start = await page.evaluate(() => performance.now());
    const cpuBefore = cpuSample(site.profile);
    await Promise.race([waitForState(page, ['done'], 300_000), page.waitForTimeout(4000)]);
    const end = await page.evaluate(() => performance.now());
    const cpuAfter = cpuSample(site.profile);
    const traced = new Promise<void>((resolve) => cdp.once('Tracing.tracingComplete', () => resolve()));
    await cdp.send('Tracing.end');
    await traced;
    const after = await status(page);
    const probe = await page.evaluate(() => (window as unknown as { __probe: Probe }).__probe);
    const population = await page.evaluate(() => (window as unknown as { __sanwalkCourse: { population: { generations: number; individuals: number } } }).__sanwalkCourse.population);
    await page.locator('#b-reset').click();
    // The window saw population-1000 generations being evaluated, not an idle page, and the
    // population view took them in.
    expect(after.history.length - before.history.length).toBeGreaterThanOrEqual(1);
    expect(population.generations).toBeGreaterThanOrEqual(1);
    expect(population.individuals).toBe(1000);

    // The page's main thread (CrRendererMain of the page's renderer): its tasks in the window.
    const mains = new Set(events.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
    const tasks = events.filter((e) => e.name === 'RunTask' && e.ph === 'X' && mains.has(`${e.pid}:${e.tid}`));
    expect(tasks.length, 'main-thread tasks traced').toBeGreaterThan(10);
    // Each such task with the heaviest work traced inside it (a script's function call, a
    // garbage collection, a layout…), so a failure says what kept the thread busy.
    const inside = (task: TraceEvent): string[] =>
      events
        .filter((e) => e !== task && e.ph === 'X' && e.pid === task.pid && e.tid === task.tid && (e.ts ?? 0) >= (task.ts ?? 0) && (e.ts ?? 0) + (e.dur ?? 0) <= (task.ts ?? 0) + (task.dur ?? 0))
        .sort((a, b) => (b.dur ?? 0) - (a.dur ?? 0))
        .slice(0, 4)
        .map((e) => `${e.name} ${Math.round((e.dur ?? 0) / 1000)} ms`);
    const busy = tasks.filter((e) => (e.tdur ?? e.dur ?? 0) > 50_000).map((e) => ({ wallMs: Math.round((e.dur ?? 0) / 1000), cpuMs: Math.round((e.tdur ?? 0) / 1000), inside: inside(e) }));
    expect(busy, `main-thread tasks over 50 ms of the thread's own time: ${JSON.stringify(busy)}`).toEqual([]);
    // What the page's own long-task observer saw (wall time), for the record: with the machine
    // otherwise quiet it sees none; a task stretched by other processes shows here but not above.
    const during = probe.longTasks.filter((t) => t.start + t.duration >= start && t.start <= end).map((t) => ({ ...t, afterRunStart: Math.round(t.start - start) }));
    if (during.length > 0) console.log(`long tasks by wall time (the thread's own time was under 50 ms): ${JSON.stringify(during)}`);

    const frames = probe.frames.filter((t) => t >= start && t <= end);
    const seconds = (end - start) / 1000;
    expect(seconds).toBeGreaterThan(0.5);
    const fps = frames.length / seconds;
    let maxGap = 0;
    for (let i = 1; i < frames.length; i++) maxGap = Math.max(maxGap, frames[i]! - frames[i - 1]!);
    // Other processes on the machine take frames from the page as they take the cores from it:
    // the floors are a quiet machine's, scaled by the share of the cores that was left to the
    // browser (1 on a quiet machine, so there the floors are as they read). The main thread's
    // own busy time is the page's alone, loaded or not.
    const { share, others } = shareLeft(cpuBefore, cpuAfter);
    const own = tasks.reduce((sum, e) => sum + (e.tdur ?? e.dur ?? 0), 0) / 1e6;
    console.log(
      `run ${seconds.toFixed(1)} s, ${fps.toFixed(1)} frames/s, longest gap between frames ${maxGap.toFixed(0)} ms; main thread busy ${((own / seconds) * 100).toFixed(1)}% of the time by its own clock; other processes kept ${others.toFixed(2)} cores busy, ${(share * 100).toFixed(0)}% of the machine left to the browser`,
    );
    // Lenient for software WebGL on two busy cores, yet a blocked main thread fails both.
    expect(fps, `frames/s, with ${(share * 100).toFixed(0)}% of the machine left to the browser`).toBeGreaterThan(15 * share);
    expect(maxGap, `longest gap (ms), with ${(share * 100).toFixed(0)}% of the machine left to the browser`).toBeLessThan(1000 / share);
    await page.close();
  });
});
