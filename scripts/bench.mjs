#!/usr/bin/env node
// `npm run bench`: builds what it needs, then measures on this machine, in one run: the kernel
// natively and as WASM (in Node and in headless Chromium) on the same two genome sets
// (generation 0 of seed 1, and the walking set of scripts/walking-set.mjs: genomes that walk the
// whole trial), worker scaling in Chromium on both, time to the first walking gait, the paper's
// full run for one step length and its first honest walk, sizes, time to the first rendered
// frame, and (when mujoco-js is installed) MuJoCo's WASM build on the same biped at 1/240 s RK4.
// Prints a table with the physics-speed targets, met or not (or, with --json, ends with one JSON
// object). `--write` puts the table into BENCHMARKS.md between its bench markers; without it
// the tree is left as it was. `--quick` checks the plumbing in a minute (never written).
// `--sizes` measures the sizes only (the kernel, the JavaScript, the first screen and its three.js
// copies per thread: scripts/first-screen.mjs), in a minute, and prints them. `--workers` measures
// only the worker scaling in Chromium (1, 2 and 4 workers, in rounds) and the paper run with its
// workers' idle time and the evaluations it did not make, in a few minutes, and prints them.
// A benchmark, not a test: it asserts nothing, it reports figures and the machine.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { chromium } from 'playwright-core';
import { RATE_HZ, bestWasm, genomeSets, log, nativeBench, replayWasmFile, root, run, wasmFile, wasmKernel, writeBenchmarks } from './bench-sets.mjs';
import { chromiumPath } from './browsers.mjs';
import { measureFirstScreen } from './first-screen.mjs';
import { loadMujoco, mujocoRig } from './peer-biped.mjs';
import { serveStatic } from './static-server.mjs';

const asJson = process.argv.includes('--json');
const quick = process.argv.includes('--quick');
const write = process.argv.includes('--write');
const sizesOnly = process.argv.includes('--sizes');
const workersOnly = process.argv.includes('--workers');

function machine() {
  const cpu = (fs.readFileSync('/proc/cpuinfo', 'utf8').match(/model name\s*:\s*(.*)/) ?? [])[1] ?? os.cpus()[0]?.model ?? 'unknown CPU';
  return `${cpu.trim()}, ${os.cpus().length} cores, ${Math.round(os.totalmem() / 2 ** 30)} GiB, ${os.platform()} ${os.arch()}, Node ${process.versions.node}`;
}

// 1. Build: the kernel package and the site (setup skips what is current), the native command.
run('node', ['scripts/setup.mjs', '--test']);
run(path.join(root, 'node_modules', '.bin', 'vite'), ['build', '--logLevel', 'warn']);

/** What the first screen loads at gzip -9 and the three.js copies each thread loads. */
async function firstScreenOf(context, url) {
  const r = await measureFirstScreen(context, url, path.join(root, 'dist'));
  return { first_screen_gzip_bytes: r.total_gzip_bytes, first_screen_by_kind_gzip_bytes: r.by_kind_gzip_bytes, first_screen_threads: r.threads };
}
const threeCopies = (threads) => threads.map((t) => `${t.three_copies} in ${t.thread.replace(/-[\w-]{8}\.js$/, '.js')}${t.count > 1 ? ` (${t.count} threads)` : ''}`).join(', ');

if (sizesOnly) {
  const server = await serveStatic(path.join(root, 'dist'), { prefix: '/bench/' });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-bench-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: await chromiumPath(),
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  try {
    const sizes = await firstScreenOf(context, server.url);
    const wasm = fs.readFileSync(wasmFile);
    const kb = (x) => `${(x / 1000).toFixed(1)} KB (${(x / 1024).toFixed(1)} KiB)`;
    const result = {
      machine: machine(),
      wasm_pkg_gzip_bytes: zlib.gzipSync(wasm, { level: 9 }).length,
      replay_wasm_pkg_gzip_bytes: zlib.gzipSync(fs.readFileSync(replayWasmFile), { level: 9 }).length,
      ...sizes,
    };
    if (asJson) console.log(JSON.stringify(result, null, 2));
    else {
      console.log(`kernel .wasm (wasm/pkg): ${kb(result.wasm_pkg_gzip_bytes)} gzip`);
      console.log(`replay kernel .wasm (wasm/pkg-replay, the first screen's): ${kb(result.replay_wasm_pkg_gzip_bytes)} gzip`);
      for (const [kind, bytes] of Object.entries(result.first_screen_by_kind_gzip_bytes)) console.log(`first screen ${kind}: ${kb(bytes)} gzip`);
      console.log(`first screen: ${kb(result.first_screen_gzip_bytes)} gzip (target under 300 KB: ${result.first_screen_gzip_bytes < 300_000 ? 'met' : 'not met'})`);
      console.log(`three.js copies: ${threeCopies(result.first_screen_threads)}`);
    }
  } finally {
    await context.close();
    await server.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  process.exit(0);
}
if (workersOnly) {
  const server = await serveStatic(path.join(root, 'dist'), { prefix: '/bench/' });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-bench-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: await chromiumPath(),
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  try {
    const page = await context.newPage();
    await page.goto(`${server.url}bench.html?run=1&workers=1${quick ? '&quick=1' : ''}`);
    let shown = '';
    for (;;) {
      const state = await page.evaluate(() => ({
        result: window.__benchResult,
        error: window.__benchError,
        status: document.querySelector('#status')?.textContent ?? '',
        out: document.querySelector('#out')?.textContent ?? '',
      }));
      if (state.error) throw new Error(`bench page: ${state.error}`);
      if (state.result) {
        const loads = os
          .loadavg()
          .map((x) => x.toFixed(1))
          .join(', ');
        if (asJson) console.log(JSON.stringify({ machine: machine(), load_average: loads, ...state.result }, null, 2));
        else console.log(`${machine()}; load average ${loads}\n${state.out}`);
        break;
      }
      if (state.status !== shown) {
        shown = state.status;
        log(`  ${shown}`);
      }
      await page.waitForTimeout(1000);
    }
  } finally {
    await context.close();
    await server.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  process.exit(0);
}
run('cargo', ['build', '--release', '--manifest-path', 'wasm/Cargo.toml', '--bin', 'sanwalk']);

// 2. Native: `sanwalk bench` on both sets (one thread and all).
log('native kernel');
const native = nativeBench('gen0');
const native1 = native.runs.find((r) => r.threads === 1);
const walkingNative = nativeBench('walking');
const walkingNative1 = walkingNative.runs.find((r) => r.threads === 1);

// 3. WASM in Node, the same sets.
log('WASM kernel in Node');
const pkg = await wasmKernel();
const sets = genomeSets(pkg);
const nodeGen0 = bestWasm(pkg, sets.gen0, 3);
const nodeWalking = bestWasm(pkg, sets.walking, quick ? 1 : 3);
const nodeStepsPerS = nodeGen0.steps_per_s;

// 3b. MuJoCo's WASM build on the same biped at 1/240 s RK4, if it is installed (an optional dev
// dependency; `npm run bench:peer` has both integrators side by side and more rounds).
const mujoco = await loadMujoco();
let mujocoRk4 = null;
if (mujoco.error) log(`MuJoCo: not measured: ${mujoco.error}`);
else {
  log(`${mujoco.name}: the biped at 1/240 s RK4`);
  const rig = mujocoRig(mujoco, 'RK4');
  rig.time();
  mujocoRk4 = Math.max(...Array.from({ length: quick ? 1 : 3 }, () => rig.time().steps_per_s));
  rig.free();
}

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
  // What the first screen loads, and three.js per thread.
  Object.assign(firstFrame, await firstScreenOf(context, server.url));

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
const replayWasmGzip = gz(fs.readFileSync(replayWasmFile));
const assets = path.join(root, 'dist', 'assets');
const jsFiles = fs.readdirSync(assets).filter((f) => f.endsWith('.js'));
const jsGzip = jsFiles.reduce((sum, f) => sum + gz(fs.readFileSync(path.join(assets, f))), 0);
const pageJs = jsFiles.filter((f) => f.startsWith('main') || f.startsWith('index'));
const pageJsGzip = pageJs.reduce((sum, f) => sum + gz(fs.readFileSync(path.join(assets, f))), 0);

const twoWorkers = browser.walking_workers.find((w) => w.workers === 2);
/** The physics-speed targets: the figure, the target and whether it is met, on this run. Simulated
 *  seconds per second: steps/s over the kernel's rate; twice the figures before the physics was made faster (17,600
 *  natively and about 11,900 in Chromium on the walking set, one core). */
const targets = {
  walking_native_simulated_s_per_s: { value: walkingNative1.steps_per_s / RATE_HZ, target: 35200 },
  walking_wasm_simulated_s_per_s: { value: browser.walking_wasm_steps_per_s / RATE_HZ, target: 23800 },
  walking_two_workers_speedup: { value: twoWorkers?.speedup ?? null, target: 1.9 },
  paper_one_step_s: { value: browser.paper_one_step_s, target: 10, at_most: true },
  // Like for like: sanwalk's WASM kernel against MuJoCo's WASM build, both in Node, both 1/240 s RK4.
  mujoco_wasm_rk4_ratio: { value: mujocoRk4 === null ? null : nodeWalking.steps_per_s / mujocoRk4, target: 120 },
  wasm_gzip_kib: { value: null, target: 100, at_most: true },
  first_screen_kb: { value: firstFrame.first_screen_gzip_bytes / 1000, target: 300, at_most: true },
};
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
  walking_genomes: walkingNative.genomes,
  walking_mean_simulated_s: walkingNative1.mean_simulated_s,
  walking_native_steps_per_s: walkingNative1.steps_per_s,
  walking_native_evals_per_s: walkingNative1.evals_per_s,
  walking_native_all_cores: walkingNative.runs.at(-1),
  walking_wasm_node_steps_per_s: nodeWalking.steps_per_s,
  walking_wasm_node_evals_per_s: nodeWalking.evals_per_s,
  walking_wasm_steps_per_s: browser.walking_wasm_steps_per_s,
  walking_wasm_evals_per_s: browser.walking_wasm_evals_per_s,
  walking_wasm_native_ratio: browser.walking_wasm_steps_per_s / walkingNative1.steps_per_s,
  walking_wasm_node_native_ratio: nodeWalking.steps_per_s / walkingNative1.steps_per_s,
  walking_workers: browser.walking_workers.map((w) => ({
    workers: w.workers,
    evals_per_s: w.evals_per_s,
    steps_per_s: w.steps_per_s,
    speedup: w.speedup,
    speedup_min: w.speedup_min,
    speedup_max: w.speedup_max,
    rounds: w.rounds,
  })),
  time_to_walk_s: browser.time_to_walk_s,
  time_to_walk_runs: browser.time_to_walk_runs,
  paper_one_step_s: browser.paper_one_step_s,
  paper_workers: browser.paper_workers,
  paper_evaluations_saved: browser.paper_evaluations_saved,
  paper_one_step_walked: browser.paper_one_step_walked,
  paper_first_walk_s: browser.paper_first_walk_s,
  paper_first_walk_generation: browser.paper_first_walk_generation,
  mujoco: mujoco.name ?? null,
  mujoco_rk4_steps_per_s: mujocoRk4,
  wasm_bytes: wasmRaw,
  wasm_gzip_bytes: wasmGzip,
  replay_wasm_gzip_bytes: replayWasmGzip,
  js_gzip_bytes: jsGzip,
  page_js_gzip_bytes: pageJsGzip,
  ...firstFrame,
  integrator: native.integrator,
  targets,
};
targets.wasm_gzip_kib.value = wasmGzip / 1024;
// A --quick run's figures are not figures (one try, a tiny paper run): no verdicts.
for (const t of Object.values(targets)) t.met = t.value === null || quick ? null : t.at_most ? t.value <= t.target : t.value >= t.target;

const f0 = (x) => (x === null || x === undefined ? '-' : Math.round(x).toLocaleString('en'));
const f2 = (x) => (x === null || x === undefined ? '-' : x.toFixed(2));
const kb = (x) => `${(x / 1024).toFixed(1)} KiB`;
/** "target X: met" beside a figure. */
const aim = (name, text) => `target ${text}: **${quick ? 'not judged (--quick)' : targets[name].met === null ? 'not measured' : targets[name].met ? 'met' : 'not met'}**`;
const rates = (r) => `${f0(r.steps_per_s)} steps/s, ${f0(r.evals_per_s)} evals/s`;
const rows = [
  ['native kernel, one core, generation 0', rates({ steps_per_s: result.native_steps_per_s, evals_per_s: result.native_evals_per_s }), ''],
  ['native kernel, one core, walking set', rates(walkingNative1), `${f0(targets.walking_native_simulated_s_per_s.value)} simulated s/s (${aim('walking_native_simulated_s_per_s', '35,200')})`],
  [`native kernel, ${result.walking_native_all_cores.threads} threads, walking set`, rates(result.walking_native_all_cores), ''],
  ['WASM kernel in Node, one core, generation 0', `${f0(result.wasm_node_steps_per_s)} steps/s`, `${f2(result.wasm_node_native_ratio)}x native`],
  ['WASM kernel in Node, one core, walking set', rates(nodeWalking), `${f2(result.walking_wasm_node_native_ratio)}x native`],
  ['WASM kernel in Chromium, one worker, generation 0', `${f0(result.wasm_steps_per_s)} steps/s`, `${f2(result.wasm_native_ratio)}x native`],
  [
    'WASM kernel in Chromium, one worker, walking set',
    rates({ steps_per_s: result.walking_wasm_steps_per_s, evals_per_s: result.walking_wasm_evals_per_s }),
    `${f2(result.walking_wasm_native_ratio)}x native; ${f0(targets.walking_wasm_simulated_s_per_s.value)} simulated s/s (${aim('walking_wasm_simulated_s_per_s', '23,800')})`,
  ],
  ...result.workers.map((w) => [`Chromium, ${w.workers} worker(s), generation 0`, `${f0(w.evals_per_s)} evals/s`, `speed-up ${f2(w.speedup)}, efficiency ${(100 * w.efficiency).toFixed(0)}%`]),
  ...browser.walking_workers.map((w) => [
    `Chromium, ${w.workers} worker(s), walking set`,
    `${f0(w.evals_per_s)} evals/s`,
    `speed-up ${f2(w.speedup)} (median of ${w.rounds} rounds, ${f2(w.speedup_min)}-${f2(w.speedup_max)}), efficiency ${(100 * w.efficiency).toFixed(0)}%${w.workers === 2 ? ` (${aim('walking_two_workers_speedup', '1.9')})` : ''}`,
  ]),
  [
    'first walking gait at 0.5 m (median of 5 seeds)',
    `${f2(result.time_to_walk_s)} s`,
    `runs: ${result.time_to_walk_runs.map((r) => (r.seconds === null ? '-' : r.seconds.toFixed(1))).join(', ')} s (target 5 s)`,
  ],
  ['paper run, one step length (1000 x 100), all cores', `${f2(result.paper_one_step_s)} s`, `best walks: ${result.paper_one_step_walked ? 'yes' : 'no'} (${aim('paper_one_step_s', '10 s')})`],
  [
    `paper run: its ${browser.paper_workers.workers} workers' time idle`,
    `${(100 * browser.paper_workers.idle_share).toFixed(1)}%`,
    `${(100 * browser.paper_workers.waiting_share).toFixed(1)}% waiting for each other's chunks, ${(100 * browser.paper_workers.between_share).toFixed(1)}% between generations (target under 5%)`,
  ],
  ['paper run: evaluations not made (outcome known)', `${f0(browser.paper_evaluations_saved)} of ${f0(browser.paper_evaluations)}`, 'elites carried over, copies of a parent, repeats in a generation'],
  [
    'paper run: its first honest walk (20 s replay walks)',
    result.paper_first_walk_s === null ? 'none' : `${f2(result.paper_first_walk_s)} s`,
    result.paper_first_walk_generation === null ? '' : `generation ${result.paper_first_walk_generation}`,
  ],
  [
    `${result.mujoco ?? 'MuJoCo WASM'} in Node, 1/240 s RK4, same biped`,
    mujocoRk4 === null ? 'not installed' : `${f0(mujocoRk4)} steps/s`,
    `WASM walking set in Node is ${f2(targets.mujoco_wasm_rk4_ratio.value)}x it (${aim('mujoco_wasm_rk4_ratio', '120x')}); \`npm run bench:peer\` for native against native and equal accuracy`,
  ],
  ['kernel .wasm', `${kb(result.wasm_bytes)}, ${kb(result.wasm_gzip_bytes)} gzip`, aim('wasm_gzip_kib', '100 KiB gzip')],
  ["replay kernel .wasm (the first screen's)", `${kb(result.replay_wasm_gzip_bytes)} gzip`, 'the bindings without the GA, the runs, the export files and the body with feet'],
  ['JavaScript (gzip)', `${kb(result.page_js_gzip_bytes)} page, ${kb(result.js_gzip_bytes)} with workers`, ''],
  [
    'first screen (JS, CSS, WASM, HTML it loads; gzip -9)',
    `${(result.first_screen_gzip_bytes / 1000).toFixed(1)} KB`,
    `${aim('first_screen_kb', 'under 300 KB')}; three.js copies: ${threeCopies(result.first_screen_threads)}`,
  ],
  ['first contentful paint / first 3D view frame', `${f0(result.first_contentful_paint_ms)} ms / ${f0(result.first_view_frame_ms)} ms`, 'headless Chromium, software WebGL'],
];
const table = [
  `Measured ${result.date} on ${result.machine}; ${result.browser.match(/Chrom\S+/)?.[0] ?? result.browser}. Physics: ${result.integrator} (one step = 1/${RATE_HZ} s simulated). Genome sets, 10 s each at 0.5 m: generation 0 of seed 1 (2000 random genomes, mean ${f2(native1.mean_simulated_s)} s simulated) and the walking set (${result.walking_genomes} genomes from generations 40-59 of seeded runs, \`web/bench/walking-set.txt\`, mean ${f2(result.walking_mean_simulated_s)} s simulated). Command: \`npm run bench${quick ? ' -- --quick' : ''}\`.`,
  '',
  '| measure | figure | note |',
  '| --- | --- | --- |',
  ...rows.map((r) => `| ${r.join(' | ')} |`),
].join('\n');

if (write && !quick) {
  writeBenchmarks('bench', 'Speed (`npm run bench`)', table);
} else if (write) log('--quick figures are not written to BENCHMARKS.md');

if (asJson) console.log(JSON.stringify(result, null, 2));
else console.log(`\n${table}\n`);
