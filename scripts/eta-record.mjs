#!/usr/bin/env node
// Records what a real run's generations cost in the browser, for the time left's deterministic
// test (tests/unit/eta.test.ts judges web/evolve/page/eta.ts against these timings, so its verdict no
// longer rides the machine's load on the day the suite runs). Opens the built app in headless
// Chromium, runs `?pop=6000&gens=12&seed=1&workers=2` (after a short warm-up run) and writes each
// generation's running time (ms), physics work and simulated seconds, as the page measured them
// (`__sanwalk.timing`), with the machine and the date.
//
//   npx vite build && node scripts/eta-record.mjs [--out tests/fixtures/eta-chromium.json]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { chromiumPath } from './browsers.mjs';
import { serveStatic } from './static-server.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const at = process.argv.indexOf('--out');
const out = at > 0 ? path.resolve(process.argv[at + 1]) : path.join(root, 'tests', 'fixtures', 'eta-chromium.json');
const RUN = { population: 6000, generations: 12, seed: 1, workers: 2 };

const server = await serveStatic(path.join(root, 'dist'), { prefix: '/sub/dir/' });
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-eta-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: await chromiumPath(),
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});
try {
  const page = await context.newPage();
  const done = () => page.waitForFunction(() => window.__sanwalk?.state === 'done', null, { timeout: 600_000, polling: 250 });
  // A short run first: a browser just launched is still starting its own processes.
  await page.goto(`${server.url}?lang=en&pop=200&gens=2&seed=1&workers=2&autostart=1`);
  await done();
  await page.goto(`${server.url}?lang=en&pop=${RUN.population}&gens=${RUN.generations}&seed=${RUN.seed}&workers=${RUN.workers}&autostart=1`);
  await done();
  const timing = await page.evaluate(() => window.__sanwalk.timing);
  const generations = timing.map((t, i) => ({ ms: Math.round((t.elapsed - (i > 0 ? timing[i - 1].elapsed : 0)) * 1e6) / 1e3, work: t.work, simulated: t.simulated }));
  const cpu = (fs.readFileSync('/proc/cpuinfo', 'utf8').match(/model name\s*:\s*(.*)/) ?? [])[1] ?? os.cpus()[0]?.model ?? 'unknown CPU';
  const load = os.loadavg()[0];
  const record = {
    what: "a real run's generation timings in headless Chromium, recorded by scripts/eta-record.mjs",
    run: { ...RUN, target: 0.5, seconds: 10 },
    machine: `${cpu.trim()}, ${os.cpus().length} cores`,
    load_average_after: Math.round(load * 100) / 100,
    date: new Date().toISOString().slice(0, 10),
    generations,
  };
  fs.mkdirSync(path.dirname(out), { recursive: true });
  fs.writeFileSync(out, `${JSON.stringify(record, null, 2)}\n`);
  console.log(generations.map((g, i) => `generation ${i + 1}: ${g.ms.toFixed(0)} ms, work ${g.work}, simulated ${g.simulated.toFixed(1)} s`).join('\n'));
  console.log(`written: ${path.relative(root, out)} (load average ${load.toFixed(2)} after the run)`);
} finally {
  await context.close();
  await server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
