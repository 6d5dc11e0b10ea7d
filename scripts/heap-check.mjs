// Long-run memory check: `npm run heap`. Not part of `npm test`: it is a
// measurement of a minute or two, reported with the machine, like the benchmarks.
// Runs 500 generations of population 200 in Chromium against dist/ and reads the page's JS heap
// through CDP after forcing garbage collection, at generation 50 and every 50 after, paused
// between generations. Passes if the heap stays within 10% of its size at generation 50.
// At generation 50 and at the end a heap snapshot also splits the heap into V8's compiled code
// and everything else (the objects the app holds), to tell a leak from the JIT warming up.
//
//   npx vite build && node scripts/heap-check.mjs [--gens 500] [--pop 200] [--workers 2] [--write]
//
// --write puts the figures into BENCHMARKS.md between its heap markers.
// For finding what grows: HEAP_SPLITS=1 splits every sample, HEAP_DIFF=N prints the N kinds of
// heap node that grew most, HEAP_SNAPSHOT=/tmp/x saves the snapshots (/tmp/x-0.heapsnapshot, ...)
// for Chromium's memory panel, JS_FLAGS passes V8 flags (e.g. "--no-opt --no-maglev").
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { chromiumPath } from './browsers.mjs';
import { serveStatic } from './static-server.mjs';
import { heapSnapshot } from './heap-snapshot.mjs';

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
const WRITE = process.argv.includes('--write');

if (!fs.existsSync(path.join(ROOT, 'dist', 'index.html'))) {
  console.error('dist/index.html is missing: run `npx vite build` first');
  process.exit(2);
}
const server = await serveStatic(path.join(ROOT, 'dist'), { prefix: '/sub/dir/' });
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-heap-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: await chromiumPath(),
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

  /** The heap snapshot's bytes: compiled code, everything else, and by kind of node. */
  async function split() {
    const snap = await heapSnapshot(cdp);
    if (process.env.HEAP_SNAPSHOT) fs.writeFileSync(`${process.env.HEAP_SNAPSHOT}-${splits.length}.heapsnapshot`, snap.text);
    return { code: snap.code, other: snap.other, byName: new Map([...snap.byKind].map(([k, v]) => [k, v.size])) };
  }
  const splits = [];

  // The page is read and driven through CDP's own evaluation, not Playwright's (evaluate,
  // waitForFunction, locator clicks): those run Playwright's injected scripts in the page's
  // heap, and their code, compiled as the check goes on, would count as the app's growth
  // (measured: 1.1 MB of the heap, and a fifth of its growth).
  const run = async (expression) => (await cdp.send('Runtime.evaluate', { expression, returnByValue: true })).result.value;
  const read = () => run('(() => { const s = window.__sanwalk; return { state: s.state, done: s.generation + 1, error: s.error }; })()');
  const until = async (ok) => {
    for (;;) {
      const s = await read();
      if (s.state === 'error') throw new Error(`page error: ${s.error}`);
      if (ok(s)) return s;
      await new Promise((r) => setTimeout(r, 100));
    }
  };
  const started = Date.now();
  await page.goto(`${server.url}?step=0.5&pop=${POP}&gens=${GENS}&seed=1&workers=${WORKERS}&autostart=1`);
  const samples = [];
  for (let g = BASE_GEN; g <= GENS; g += EVERY) {
    // Sample between generations: pause, measure, resume, so a generation in flight (its
    // population and metrics buffers) does not count as growth.
    await until((s) => s.done >= g || s.state === 'done');
    if (g < GENS) {
      await run("document.getElementById('b-pause').click()");
      await until((s) => s.state === 'paused');
    } else {
      await until((s) => s.state === 'done');
    }
    await page.waitForTimeout(500);
    const { done } = await read();
    const used = await heap();
    samples.push({ generation: done, used });
    if (g === BASE_GEN || g + EVERY > GENS || process.env.HEAP_SPLITS) {
      splits.push({ generation: done, ...(await split()) });
      const last = splits[splits.length - 1];
      if (process.env.HEAP_SPLITS) console.log(`  compiled code ${(last.code / 1048576).toFixed(3)} MB, everything else ${(last.other / 1048576).toFixed(3)} MB`);
    }
    console.log(`generation ${String(done).padStart(4)}  heap ${(used / 1048576).toFixed(2)} MB  (${((Date.now() - started) / 1000).toFixed(0)} s)`);
    if (g < GENS) await run("document.getElementById('b-resume').click()");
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
  if (process.env.HEAP_DIFF) {
    const keys = new Set([...s0.byName.keys(), ...s1.byName.keys()]);
    const diffs = [...keys].map((k) => [k, (s1.byName.get(k) ?? 0) - (s0.byName.get(k) ?? 0)]).sort((a, b) => b[1] - a[1]);
    for (const [k, d] of diffs.slice(0, Number(process.env.HEAP_DIFF))) console.log(`${String(d).padStart(9)}  ${k}`);
  }
  failed = Math.abs(change) > LIMIT || (max - base) / base > LIMIT;
  if (failed) console.error(`FAIL: the heap moved more than ${LIMIT * 100}% from generation ${BASE_GEN}`);
  else console.log(`OK: within ${LIMIT * 100}% of generation ${BASE_GEN}`);
  if (WRITE) {
    const browser = await run('navigator.userAgent.match(/Chrome\\/[\\d.]+/)?.[0] ?? navigator.userAgent');
    const cpu = (fs.readFileSync('/proc/cpuinfo', 'utf8').match(/model name\s*:\s*(.*)/) ?? [])[1] ?? os.cpus()[0]?.model ?? 'unknown CPU';
    const day = new Date().toISOString().slice(0, 10);
    const block = [
      '<!-- heap:start -->',
      `Measured ${day} on ${cpu.trim()}, ${os.cpus().length} cores, ${browser} headless. Command: \`npm run heap\`.`,
      `${GENS} generations of population ${POP} (step 0.5 m, seed 1, ${WORKERS} workers), ${((Date.now() - started) / 1000).toFixed(0)} s.`,
      '',
      `| generation | ${samples.map((x) => x.generation).join(' | ')} |`,
      `| --- | ${samples.map(() => '---').join(' | ')} |`,
      `| JS heap (MB) | ${samples.map((x) => mb(x.used)).join(' | ')} |`,
      '',
      `Heap at generation ${samples[0].generation}: ${mb(base)} MB; at ${samples[samples.length - 1].generation}: ${mb(end)} MB, **${pct(base, end)}**; ` +
        `largest ${mb(max)} MB, ${pct(base, max)}: **${failed ? 'not ' : ''}within ${LIMIT * 100}%** of generation ${BASE_GEN}.`,
      `Snapshot split, generation ${s0.generation} → ${s1.generation}: compiled code ${mb(s0.code)} → ${mb(s1.code)} MB (${pct(s0.code, s1.code)}); ` +
        `everything else ${mb(s0.other)} → ${mb(s1.other)} MB (${pct(s0.other, s1.other)}).`,
      '<!-- heap:end -->',
    ].join('\n');
    const file = path.join(ROOT, 'BENCHMARKS.md');
    const text = fs.readFileSync(file, 'utf8');
    if (!text.includes('<!-- heap:start -->')) throw new Error('BENCHMARKS.md has no heap markers');
    fs.writeFileSync(file, text.replace(/<!-- heap:start -->[\s\S]*<!-- heap:end -->/, block));
    console.log('written to BENCHMARKS.md');
  }
} finally {
  await context.close();
  await server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
