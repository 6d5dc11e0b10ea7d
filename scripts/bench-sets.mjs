// The bench's two genome sets and the measurements `npm run bench` and `npm run bench:peer`
// share: generation 0 of seed 1 (2000 random genomes, most fall within a second) and the
// walking set (web/bench/walking-set.txt, made by scripts/walking-set.mjs: every genome walks
// the whole 10 s trial), timed natively through `sanwalk bench` and as WASM in Node.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
/** Physics steps per simulated second (the kernel's RK4 rate). */
export const RATE_HZ = 240;
export const WALKING_SET_FILE = path.join(root, 'web', 'bench', 'walking-set.txt');
export const wasmFile = path.join(root, 'wasm', 'pkg', 'sanwalk_wasm_bg.wasm');
/** The replay kernel, the first screen's (the bindings built without `evolve`). */
export const replayWasmFile = path.join(root, 'wasm', 'pkg-replay', 'sanwalk_wasm_bg.wasm');
export const sanwalkBin = path.join(root, 'wasm', 'target', 'release', 'sanwalk');
export const log = (m) => process.stderr.write(`[bench] ${m}\n`);

export function run(cmd, args) {
  log(`$ ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 1 << 26 });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with ${r.status}`);
  return r.stdout;
}

/** Genome codes one a line; blank lines and `#` lines are comments (as `sanwalk bench --set`). */
export function walkingCodes() {
  return fs
    .readFileSync(WALKING_SET_FILE, 'utf8')
    .split('\n')
    .map((l) => l.trim())
    .filter((l) => l !== '' && !l.startsWith('#'));
}

/** The WASM kernel package, started in this Node process. */
export async function wasmKernel() {
  const pkg = await import(path.join(root, 'wasm', 'pkg', 'sanwalk_wasm.js'));
  pkg.initSync({ module: fs.readFileSync(wasmFile) });
  return pkg;
}

/** Both sets as the kernel's flat genome bytes. */
export function genomeSets(pkg) {
  const codes = walkingCodes();
  const walking = new Uint8Array(codes.length * pkg.genomeBytes());
  for (const [k, c] of codes.entries()) walking.set(pkg.decodeCode(c), k * pkg.genomeBytes());
  return { gen0: pkg.initialPopulation(1, 2000), walking };
}

/** One timed evaluation of `population` (10 s trials at 0.5 m) by the WASM kernel in Node. */
export function timeWasm(pkg, population) {
  const count = population.length / pkg.genomeBytes();
  const time = pkg.metricNames().indexOf('time');
  const t0 = performance.now();
  const m = new pkg.Trial(0.5, 10).evaluate(population);
  const seconds = (performance.now() - t0) / 1000;
  let steps = 0;
  for (let k = 0; k < count; k++) steps += Math.round(m[k * pkg.metricsLen() + time] * RATE_HZ);
  return { seconds, steps_per_s: steps / seconds, evals_per_s: count / seconds, mean_simulated_s: steps / RATE_HZ / count };
}

/** Best of `tries` timings (after one untimed pass, as in the browser: the engine tiers up). */
export function bestWasm(pkg, population, tries) {
  new pkg.Trial(0.5, 10).evaluate(population);
  let best = null;
  for (let i = 0; i < tries; i++) {
    const r = timeWasm(pkg, population);
    if (!best || r.seconds < best.seconds) best = r;
  }
  return best;
}

/** `sanwalk bench --json` on a set (`gen0` or `walking`), best of its three timings. */
export function nativeBench(set, threads) {
  return JSON.parse(run(sanwalkBin, ['bench', '--json', '--set', set, ...(threads ? ['--threads', String(threads)] : [])]));
}

/** Puts `table` into BENCHMARKS.md between `<!-- NAME:start -->` and `<!-- NAME:end -->`, or
 *  under a new `## heading` after the title when the markers are not there yet. */
export function writeBenchmarks(name, heading, table) {
  const file = path.join(root, 'BENCHMARKS.md');
  const block = `<!-- ${name}:start -->\n${table}\n<!-- ${name}:end -->`;
  let text = fs.existsSync(file) ? fs.readFileSync(file, 'utf8') : '# Benchmarks\n';
  const marked = new RegExp(`<!-- ${name}:start -->[\\s\\S]*<!-- ${name}:end -->`);
  if (marked.test(text)) text = text.replace(marked, () => block);
  else text = text.replace(/^(# .*\n)/, (title) => `${title}\n## ${heading}\n\n${block}\n`);
  fs.writeFileSync(file, text);
  log(`wrote the ${name} table into BENCHMARKS.md`);
}
