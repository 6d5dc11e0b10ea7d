// Long-run memory check (issue 6, point 5; not part of `npm test`: it takes a few minutes).
// Runs 500 generations of population 200 in Chromium against dist/ and reads the page's JS heap
// through CDP after forcing garbage collection, at generation 50 and every 50 after. Passes if
// the heap at the end is within 10% of its size at generation 50.
// V8 keeps compiling the page's functions to faster code long after generation 50, and that
// code is in the same heap; so at generation 50 and at the end a heap snapshot also splits
// the heap into compiled code and everything else (the objects the app holds), to tell a
// leak from the JIT warming up.
//
//   npx vite build && node scripts/heap-check.mjs [--gens 500] [--pop 200] [--workers 2]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serveStatic } from './static-server.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const GENS = arg('gens', 500);
const POP = arg('pop', 200);
const WORKERS = arg('workers', 2);
const BASE_GEN = 50;
const EVERY = 50;
const LIMIT = 0.1;

if (!fs.existsSync(path.join(ROOT, 'dist', 'index.html'))) {
  console.error('dist/index.html is missing: run `npx vite build` first');
  process.exit(2);
}
const server = await serveStatic(path.join(ROOT, 'dist'), { prefix: '/sub/dir/' });
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-heap-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1280, height: 800 },
  // JS_FLAGS (e.g. "--no-opt --no-maglev") is for telling the JIT's code from a leak.
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--no-first-run', ...(process.env.JS_FLAGS ? [`--js-flags=${process.env.JS_FLAGS}`] : [])],
});
let failed = false;
try {
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('HeapProfiler.enable');
  page.on('pageerror', (e) => console.error('page error:', e.message));

  /** Used JS heap of the page (bytes) after two forced collections. */
  async function heap() {
    await cdp.send('HeapProfiler.collectGarbage');
    await cdp.send('HeapProfiler.collectGarbage');
    const { usedSize } = await cdp.send('Runtime.getHeapUsage');
    return usedSize;
  }

  /** Bytes of the heap snapshot by kind: compiled code (V8 'code' nodes) and all the rest. */
  async function split() {
    await cdp.send('HeapProfiler.collectGarbage');
    const chunks = [];
    const onChunk = (e) => chunks.push(e.chunk);
    cdp.on('HeapProfiler.addHeapSnapshotChunk', onChunk);
    await cdp.send('HeapProfiler.takeHeapSnapshot', { reportProgress: false });
    cdp.off('HeapProfiler.addHeapSnapshotChunk', onChunk);
    const snap = JSON.parse(chunks.join(''));
    const fields = snap.snapshot.meta.node_fields;
    const types = snap.snapshot.meta.node_types[0];
    const typeAt = fields.indexOf('type');
    const sizeAt = fields.indexOf('self_size');
    let code = 0;
    let other = 0;
    for (let i = 0; i < snap.nodes.length; i += fields.length) {
      if (types[snap.nodes[i + typeAt]] === 'code') code += snap.nodes[i + sizeAt];
      else other += snap.nodes[i + sizeAt];
    }
    return { code, other };
  }
  const splits = [];

  const started = Date.now();
  await page.goto(`${server.url}?step=0.5&pop=${POP}&gens=${GENS}&seed=1&workers=${WORKERS}&autostart=1`);
  const samples = [];
  for (let g = BASE_GEN; g <= GENS; g += EVERY) {
    // Sample between generations: pause, measure, resume, so a generation in flight (its
    // population and metrics buffers) does not count as growth.
    await page.waitForFunction((n) => window.__sanwalk.history.length >= n || window.__sanwalk.state === 'error', g, { timeout: 1_800_000, polling: 50 });
    const state = await page.evaluate(() => window.__sanwalk.state);
    if (state === 'error') throw new Error(`page error: ${await page.evaluate(() => window.__sanwalk.error)}`);
    if (g < GENS) {
      await page.locator('#b-pause').click();
      await page.waitForFunction(() => window.__sanwalk.state === 'paused', undefined, { timeout: 600_000 });
    } else {
      await page.waitForFunction(() => window.__sanwalk.state === 'done', undefined, { timeout: 600_000 });
    }
    await page.waitForTimeout(500);
    const done = await page.evaluate(() => window.__sanwalk.history.length);
    const used = await heap();
    samples.push({ generation: done, used });
    if (g === BASE_GEN || g + EVERY > GENS) splits.push({ generation: done, ...(await split()) });
    console.log(`generation ${String(done).padStart(4)}  heap ${(used / 1048576).toFixed(2)} MB  (${((Date.now() - started) / 1000).toFixed(0)} s)`);
    if (g < GENS) await page.locator('#b-resume').click();
  }
  const base = samples[0].used;
  const end = samples[samples.length - 1].used;
  const max = Math.max(...samples.map((s) => s.used));
  const change = (end - base) / base;
  console.log(
    `heap at generation ${samples[0].generation}: ${(base / 1048576).toFixed(2)} MB; at ${samples[samples.length - 1].generation}: ${(end / 1048576).toFixed(2)} MB ` +
      `(${change >= 0 ? '+' : ''}${(change * 100).toFixed(1)}%; largest ${(max / 1048576).toFixed(2)} MB, ${(((max - base) / base) * 100).toFixed(1)}% over) in ${((Date.now() - started) / 1000).toFixed(0)} s`,
  );
  const mb = (b) => (b / 1048576).toFixed(2);
  const pct = (a, b) => `${b >= a ? '+' : ''}${(((b - a) / a) * 100).toFixed(1)}%`;
  const [s0, s1] = [splits[0], splits[splits.length - 1]];
  console.log(
    `snapshot split, generation ${s0.generation} -> ${s1.generation}: compiled code ${mb(s0.code)} -> ${mb(s1.code)} MB (${pct(s0.code, s1.code)}); ` +
      `everything else ${mb(s0.other)} -> ${mb(s1.other)} MB (${pct(s0.other, s1.other)})`,
  );
  if (Math.abs(change) > LIMIT || (max - base) / base > LIMIT) {
    console.error(`FAIL: the heap moved more than ${LIMIT * 100}% from generation ${BASE_GEN}`);
    failed = true;
  } else console.log(`OK: within ${LIMIT * 100}% of generation ${BASE_GEN}`);
} finally {
  await context.close();
  await server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
