#!/usr/bin/env node
// `npm run bench`: builds what it needs, then measures on this machine, in one run: the kernel
// natively and as WASM (in Node and in headless Chromium) on the same fixed genome set, worker
// scaling in Chromium, time to the first walking gait, the paper's full run for one step
// length, sizes and time to the first rendered frame. Prints a table (or, with --json, one JSON
// object) and writes the table into BENCHMARKS.md between its bench markers.
// A benchmark, not a test: it asserts nothing, it reports figures and the machine.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { chromiumPath } from './browsers.mjs';
import { serveStatic } from './static-server.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const asJson = process.argv.includes('--json');
// --quick: check the plumbing in a minute; its figures are not written to BENCHMARKS.md.
const quick = process.argv.includes('--quick');
const log = (m) => process.stderr.write(`[bench] ${m}\n`);
const RATE_HZ = 240;

function run(cmd, args) {
  log(`$ ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 1 << 26 });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with ${r.status}`);
  return r.stdout;
}

function machine() {
  const cpu = (fs.readFileSync('/proc/cpuinfo', 'utf8').match(/model name\s*:\s*(.*)/) ?? [])[1] ?? os.cpus()[0]?.model ?? 'unknown CPU';
  return `${cpu.trim()}, ${os.cpus().length} cores, ${Math.round(os.totalmem() / 2 ** 30)} GiB, ${os.platform()} ${os.arch()}, Node ${process.versions.node}`;
}

// 1. Build: the kernel package and the site (setup skips what is current), the native command.
run('node', ['scripts/setup.mjs', '--test']);
run(path.join(root, 'node_modules', '.bin', 'vite'), ['build', '--logLevel', 'warn']);
run('cargo', ['build', '--release', '--manifest-path', 'wasm/Cargo.toml', '--bin', 'sanwalk']);

// 2. Native: `sanwalk bench` on the fixed set (one thread and all).
log('native kernel');
const native = JSON.parse(run(path.join(root, 'wasm', 'target', 'release', 'sanwalk'), ['bench', '--json']));
const native1 = native.runs.find((r) => r.threads === 1);

// 3. WASM in Node, the same set.
log('WASM kernel in Node');
const pkg = await import(path.join(root, 'wasm', 'pkg', 'sanwalk_wasm.js'));
const wasmFile = path.join(root, 'wasm', 'pkg', 'sanwalk_wasm_bg.wasm');
pkg.initSync({ module: fs.readFileSync(wasmFile) });
const population = pkg.initialPopulation(1, 2000);
const stride = pkg.metricsLen();
pkg.evaluate(population, 0.5, 10); // untimed warm-up, as in the browser
let nodeBest = Infinity;
let nodeSteps = 0;
for (let i = 0; i < 3; i++) {
  const t0 = performance.now();
  const m = pkg.evaluate(population, 0.5, 10);
  const s = (performance.now() - t0) / 1000;
  if (s < nodeBest) {
    nodeBest = s;
    nodeSteps = 0;
    for (let k = 0; k < 2000; k++) nodeSteps += Math.round(m[k * stride + 5] * RATE_HZ);
  }
}
const nodeStepsPerS = nodeSteps / nodeBest;

// 4. Chromium: the bench page (workers, time to walk, paper run) and the app's first frame.
const server = await serveStatic(path.join(root, 'dist'), { prefix: '/bench/' });
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-bench-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: await chromiumPath(),
  headless: true,
  viewport: { width: 1280, height: 800 },
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});
let browser;
let firstFrame;
try {
  // First rendered frame: navigation start to the view's canvas showing more than one colour.
  const page = await context.newPage();
  const t0 = Date.now();
  await page.goto(`${server.url}index.html`);
  const fcp = await page.evaluate(
    () =>
      new Promise((resolve) => {
        new PerformanceObserver((list) => {
          const e = list.getEntriesByName('first-contentful-paint')[0];
          if (e) resolve(e.startTime);
        }).observe({ type: 'paint', buffered: true });
      }),
  );
  let viewMs = null;
  for (let i = 0; i < 400 && viewMs === null; i++) {
    const canvas = page.locator('canvas').first();
    if ((await canvas.count()) > 0) {
      const png = await canvas.screenshot();
      // A blank canvas compresses to almost nothing; a drawn scene does not.
      if (png.length > 4000) viewMs = Date.now() - t0;
    }
    if (viewMs === null) await page.waitForTimeout(25);
  }
  firstFrame = { first_contentful_paint_ms: fcp, first_view_frame_ms: viewMs };
  await page.close();

  log('Chromium: worker scaling, time to the first walk, the paper run (a few minutes)');
  const bench = await context.newPage();
  bench.on('console', (m) => m.type() === 'error' && log(`page: ${m.text()}`));
  await bench.goto(`${server.url}bench.html?run=1${quick ? '&quick=1' : ''}`);
  let shown = '';
  for (;;) {
    const state = await bench.evaluate(() => ({ result: window.__benchResult, error: window.__benchError, status: document.querySelector('#status')?.textContent ?? '' }));
    if (state.result) {
      browser = state.result;
      break;
    }
    if (state.error) throw new Error(`bench page: ${state.error}`);
    if (state.status !== shown) {
      shown = state.status;
      log(`  ${shown}`);
    }
    await bench.waitForTimeout(1000);
  }
} finally {
  await context.close();
  await server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}

// 5. Sizes.
const gz = (buf) => zlib.gzipSync(buf, { level: 9 }).length;
const wasmRaw = fs.statSync(wasmFile).size;
const wasmGzip = gz(fs.readFileSync(wasmFile));
const assets = path.join(root, 'dist', 'assets');
const jsFiles = fs.readdirSync(assets).filter((f) => f.endsWith('.js'));
const jsGzip = jsFiles.reduce((sum, f) => sum + gz(fs.readFileSync(path.join(assets, f))), 0);
const pageJs = jsFiles.filter((f) => f.startsWith('main') || f.startsWith('index'));
const pageJsGzip = pageJs.reduce((sum, f) => sum + gz(fs.readFileSync(path.join(assets, f))), 0);

const result = {
  machine: machine(),
  date: new Date().toISOString().slice(0, 10),
  browser: browser.userAgent,
  native_steps_per_s: native1.steps_per_s,
  native_evals_per_s: native1.evals_per_s,
  native_all_cores: native.runs.at(-1),
  wasm_node_steps_per_s: nodeStepsPerS,
  wasm_steps_per_s: browser.wasm_steps_per_s,
  wasm_native_ratio: browser.wasm_steps_per_s / native1.steps_per_s,
  wasm_node_native_ratio: nodeStepsPerS / native1.steps_per_s,
  workers: browser.workers,
  time_to_walk_s: browser.time_to_walk_s,
  time_to_walk_runs: browser.time_to_walk_runs,
  paper_one_step_s: browser.paper_one_step_s,
  paper_one_step_walked: browser.paper_one_step_walked,
  wasm_bytes: wasmRaw,
  wasm_gzip_bytes: wasmGzip,
  js_gzip_bytes: jsGzip,
  page_js_gzip_bytes: pageJsGzip,
  ...firstFrame,
  integrator: native.integrator,
};

const f0 = (x) => (x === null || x === undefined ? '-' : Math.round(x).toLocaleString('en'));
const f2 = (x) => (x === null || x === undefined ? '-' : x.toFixed(2));
const kb = (x) => `${(x / 1024).toFixed(1)} KiB`;
const rows = [
  ['native kernel, one core', `${f0(result.native_steps_per_s)} steps/s, ${f0(result.native_evals_per_s)} evals/s`, ''],
  ['WASM kernel in Node, one core', `${f0(result.wasm_node_steps_per_s)} steps/s`, `${f2(result.wasm_node_native_ratio)}x native`],
  ['WASM kernel in Chromium, one worker', `${f0(result.wasm_steps_per_s)} steps/s`, `${f2(result.wasm_native_ratio)}x native (target 0.8)`],
  ...result.workers.map((w) => [`Chromium, ${w.workers} worker(s)`, `${f0(w.evals_per_s)} evals/s`, `speed-up ${f2(w.speedup)}, efficiency ${(100 * w.efficiency).toFixed(0)}%`]),
  [
    'first walking gait at 0.5 m (median of 5 seeds)',
    `${f2(result.time_to_walk_s)} s`,
    `runs: ${result.time_to_walk_runs.map((r) => (r.seconds === null ? '-' : r.seconds.toFixed(1))).join(', ')} s (target 5 s)`,
  ],
  ['paper run, one step length (1000 x 100)', `${f2(result.paper_one_step_s)} s`, `best walks: ${result.paper_one_step_walked ? 'yes' : 'no'} (target 30 s)`],
  ['kernel .wasm', `${kb(result.wasm_bytes)}, ${kb(result.wasm_gzip_bytes)} gzip`, 'target 100 KB gzip'],
  ['JavaScript (gzip)', `${kb(result.page_js_gzip_bytes)} page, ${kb(result.js_gzip_bytes)} with workers`, ''],
  ['first contentful paint / first 3D view frame', `${f0(result.first_contentful_paint_ms)} ms / ${f0(result.first_view_frame_ms)} ms`, 'headless Chromium, software WebGL'],
];
const table = [
  `Measured ${result.date} on ${result.machine}; ${result.browser.match(/Chrom\S+/)?.[0] ?? result.browser}. Physics: ${result.integrator} (one step = 1/${RATE_HZ} s simulated). Fixed genome set: generation 0 of seed 1, 2000 genomes, 10 s each at 0.5 m. Command: \`npm run bench\`.`,
  '',
  '| measure | figure | note |',
  '| --- | --- | --- |',
  ...rows.map((r) => `| ${r.join(' | ')} |`),
].join('\n');

const file = path.join(root, 'BENCHMARKS.md');
const block = `<!-- bench:start -->\n${table}\n<!-- bench:end -->`;
let text = fs.existsSync(file) ? fs.readFileSync(file, 'utf8') : '# Benchmarks\n';
if (text.includes('<!-- bench:start -->')) text = text.replace(/<!-- bench:start -->[\s\S]*<!-- bench:end -->/, block);
else text = text.replace(/^(# .*\n)/, `$1\n## Speed (\`npm run bench\`)\n\n${block}\n`);
if (!quick) fs.writeFileSync(file, text);

if (asJson) console.log(JSON.stringify(result, null, 2));
else console.log(`\n${table}\n`);
