// The time left in a real run in the browser, judged on what the code controls: every
// generation's prediction is the estimator (web/evolve/page/eta.ts) applied to the costs the page
// itself measured, the physics work it prices is the kernel's (the same numbers as the run in
// Node), and it falls to 0 at the end. How close a prediction comes to the time the rest of the
// run then took depends on the machine's other work too, so it is printed here, and judged
// against recorded Chromium timings in tests/unit/eta.test.ts, where the load cannot move it.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { generationWork, remainingSeconds, type GenerationCost } from '../../web/evolve/page/eta';
import { metricsLen } from '../../web/evolve/worker/kernel';
import { kernelFacts } from '../../web/lib/kernel-facts';
import { openSite, waitForState, type Site } from '../support/browser';
import { evolveInNode, loadKernel } from '../support/kernel-node';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

const RUN = { target: 0.5, population: 600, generations: 10, seed: 1 };

describe('the time left', () => {
  it('is the estimate of the costs the page measured, priced on the kernel’s work, and 0 at the end', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&step=${RUN.target}&pop=${RUN.population}&gens=${RUN.generations}&seed=${RUN.seed}&workers=2&autostart=1`);
    await waitForState(page, ['done'], 300_000);
    const timing = await page.evaluate(
      () => (window as unknown as { __sanwalk: { timing: { generation: number; eta: number; elapsed: number; work: number; simulated: number }[] } }).__sanwalk.timing,
    );
    await page.close();
    expect(timing.map((t) => t.generation)).toEqual([...Array(RUN.generations).keys()]);

    // The work the time left is priced on is the kernel's: the same run in Node gives the same.
    loadKernel();
    const { rateHz, evaluationSeconds } = kernelFacts();
    const inNode: { work: number; simulated: number }[] = [];
    for await (const g of evolveInNode(1, RUN)) inNode.push(generationWork(g.metrics, metricsLen(), rateHz));
    expect(timing.map((t) => ({ work: t.work, simulated: t.simulated }))).toEqual(inNode);

    // Each prediction is the estimator over the page's own costs up to it (their running times
    // are whatever the machine made them; the estimate must be of them).
    const costs: GenerationCost[] = timing.map((t, i) => ({ ms: (t.elapsed - (i > 0 ? timing[i - 1]!.elapsed : 0)) * 1000, work: t.work, simulated: t.simulated }));
    for (const [i, t] of timing.entries()) {
      expect(costs[i]!.ms, `generation ${i + 1} took time`).toBeGreaterThan(0);
      const expected = remainingSeconds(costs.slice(0, i + 1), RUN.generations - i - 1, RUN.population, evaluationSeconds);
      expect(Math.abs(t.eta - expected), `generation ${i + 1}: ${t.eta} s predicted, the estimator says ${expected} s`).toBeLessThanOrEqual(1e-6 * Math.max(1, expected));
      if (i < RUN.generations - 1) expect(t.eta).toBeGreaterThan(0);
    }
    expect(timing.at(-1)!.eta).toBe(0);

    // For the record: the predictions against the time the rest of the run then took.
    const end = timing.at(-1)!.elapsed;
    console.log(
      timing
        .slice(4, -1)
        .map((t) => `generation ${t.generation + 1}: ${t.eta.toFixed(2)} s predicted, ${(end - t.elapsed).toFixed(2)} s taken`)
        .join('\n'),
    );
  });
});
