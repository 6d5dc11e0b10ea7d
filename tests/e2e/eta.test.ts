// The time left is honest over a real run in the browser (issue 17): from generation 5 on, each
// generation's prediction is within 25% of the running time the rest of the run then took, while
// three or more generations remain (`__sanwalk.timing`: the prediction and the running time at
// each generation; the rows are printed).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, waitForState, type Site } from '../support/browser';
import { waitForQuietMachine } from '../support/quiet';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

describe('the time left', () => {
  it('is within 25% of the real remaining time from generation 5 on', async () => {
    const page = await site.context.newPage();
    // A short run first: a browser just launched is still starting its own processes, and in
    // 1 of 6 runs whose generations were recorded without it that slowed the measured run's
    // first generations by half (417-555 ms against 290-330), which no estimate made from them
    // can know.
    await page.goto(`${site.server.url}?lang=en&pop=200&gens=2&seed=1&workers=2&autostart=1`);
    await waitForState(page, ['done'], 120_000);
    // And the machine quiet (the test before may still be closing its browser; the walker drawn
    // at the warm-up's end keeps a core busy): the estimate's honesty is measured, not the
    // machine's other work.
    await page.goto('about:blank');
    const busy = await waitForQuietMachine();
    console.log(`machine ${busy === null ? 'load not measurable' : `${Math.round(busy * 100)}% busy`} before the run`);
    await page.goto(`${site.server.url}?lang=en&pop=6000&gens=12&seed=1&workers=2&autostart=1`);
    await waitForState(page, ['done'], 300_000);
    const timing = await page.evaluate(
      () => (window as unknown as { __sanwalk: { timing: { generation: number; eta: number; elapsed: number; work: number; simulated: number }[] } }).__sanwalk.timing,
    );
    expect(timing.map((t) => t.generation)).toEqual([...Array(12).keys()]);
    const end = timing.at(-1)!.elapsed;
    const rows = timing.slice(4, -1).map((t) => ({ generation: t.generation + 1, predicted: t.eta, actual: end - t.elapsed, left: 11 - t.generation }));
    console.log(rows.map((r) => `generation ${r.generation}: ${r.predicted.toFixed(2)} s predicted, ${r.actual.toFixed(2)} s taken`).join('\n'));
    // For the record (eta.ts prices by the first): least-squares lines of each generation's
    // running time in its physics work and in its simulated seconds, after the start-up
    // generation, and where each meets zero.
    const gens = timing.slice(1).map((t, i) => ({ ms: (t.elapsed - timing[i]!.elapsed) * 1000, work: t.work, simulated: t.simulated }));
    const mean = (f: (g: (typeof gens)[number]) => number): number => gens.reduce((a, g) => a + f(g), 0) / gens.length;
    const ms = mean((g) => g.ms);
    for (const x of ['work', 'simulated'] as const) {
      const mx = mean((g) => g[x]);
      const slope = mean((g) => (g[x] - mx) * (g.ms - ms)) / mean((g) => (g[x] - mx) ** 2);
      console.log(`running time in ${x}: ${(ms - slope * mx).toFixed(0)} ms at zero (a generation: ${ms.toFixed(0)} ms on average)`);
    }
    // Within 25% while three or more generations remain; with one or two left the time left is
    // one or two generations, whose own jitter on this shared 2-core machine reaches 25% (measured
    // up to 35%), so those rows are held to 50%.
    for (const r of rows) expect(Math.abs(r.predicted - r.actual), `generation ${r.generation}`).toBeLessThanOrEqual((r.left >= 3 ? 0.25 : 0.5) * r.actual);
    expect(timing.at(-1)!.eta).toBe(0);
    await page.close();
  });
});
