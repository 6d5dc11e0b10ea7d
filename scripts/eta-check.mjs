#!/usr/bin/env node
// The time left's figures from the kernel (web/evolve/page/eta.ts, BENCHMARKS.md "The time left" and
// docs/web.md): runs the page's GA in Node for each run below, counts each generation's physics
// work and simulated seconds, costs each generation in proportion to its work (as Chromium's
// running time is, `tests/e2e/eta.test.ts` prints that line), and prints, for the estimate
// with TREND_FADE and with a straight trend, how far the time left predicted after each
// generation from the fifth is from what the rest of the run then cost. Deterministic: the
// figures are the kernel's, not this machine's. About 3 minutes on 2 cores.
//
//   node scripts/eta-check.mjs [POPxGENS:SEED ...]   (default: the runs below)
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer } from 'vite';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const runs = (args.length > 0 ? args : ['200x20:1', '6000x12:1', '6000x12:2', '6000x12:3', '1000x100:1', '1000x100:2', '1000x100:3']).map((a) => {
  const m = /^(\d+)x(\d+):(\d+)$/.exec(a);
  if (!m) {
    console.error(`"${a}" is not POPxGENS:SEED (e.g. 1000x100:1)`);
    process.exit(2);
  }
  return { population: Number(m[1]), generations: Number(m[2]), seed: Number(m[3]) };
});

// The page's own modules (TypeScript), loaded through Vite.
const server = await createServer({ root, server: { middlewareMode: true }, appType: 'custom', logLevel: 'silent' });
const eta = await server.ssrLoadModule('/web/evolve/page/eta.ts');
const node = await server.ssrLoadModule('/tests/support/kernel-node.ts');
const kernel = node.loadKernel();
const facts = kernel.kernelFacts();

const pct = (x) => `${x >= 0 ? '+' : ''}${Math.round(100 * x)}%`;
console.log(`| run | work per simulated second, first → last | fade | within 25% from gen 5 | mean error, gens 5-20 | worst (3+ left) |`);
console.log('| --- | --- | --- | --- | --- | --- |');
for (const r of runs) {
  const costs = [];
  for await (const g of node.evolveInNode(1, { target: 0.5, population: r.population, generations: r.generations, seed: r.seed, seconds: facts.evaluationSeconds })) {
    const { work, simulated } = eta.generationWork(g.metrics, kernel.metricsLen(), facts.rateHz);
    // Running time in proportion to the work (the price cancels out of every relative error).
    costs.push({ ms: work, work, simulated });
  }
  const ratio = (c) => Math.round(c.work / c.simulated);
  for (const fade of [eta.TREND_FADE, 1]) {
    const errors = [];
    for (let g = 4; g < costs.length - 1; g++) {
      const left = costs.length - g - 1;
      const predicted = eta.remainingSeconds(costs.slice(0, g + 1), left, r.population, facts.evaluationSeconds, fade) * 1000;
      // The last generation also picks the result, as the estimate prices it.
      const actual = costs.slice(g + 1).reduce((a, c) => a + c.ms, 0) + costs.at(-1).ms * eta.PICK_GENERATIONS;
      errors.push({ error: (predicted - actual) / actual, left });
    }
    const within = errors.filter((e) => Math.abs(e.error) <= 0.25).length / errors.length;
    const early = errors.slice(0, 16);
    const meanEarly = early.reduce((a, e) => a + e.error, 0) / early.length;
    const worst = Math.max(...errors.filter((e) => e.left >= 3).map((e) => Math.abs(e.error)));
    console.log(
      `| ${r.population} × ${r.generations}, seed ${r.seed} | ${ratio(costs[0])} → ${ratio(costs.at(-1))} | ${fade} | ${Math.round(100 * within)}% | ${pct(meanEarly)} | ${Math.round(100 * worst)}% |`,
    );
  }
}
await server.close();
