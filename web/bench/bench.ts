// The browser half of `npm run bench` (and a page anyone can open to measure their own
// machine): WASM kernel throughput on one worker, evaluations per second with 1..N workers, on
// generation 0 and on the walking set (genomes that walk the whole trial), time to the first
// walking gait at 0.5 m, and the paper's full run for one step length with its first honest walk.
// Every run goes through the app's own worker pool and GA loop, so it measures what users get.
import wasmUrl from '../../wasm/pkg/sanwalk_wasm_bg.wasm?url';
import { facade } from '../evolve/worker/facade';
import { EvolutionRun, type RunSettings, type GenerationResult } from '../evolve/page/evolution-run';
import { decodeCode, genomeBytes, initKernel, initialPopulation, trial, walks } from '../evolve/worker/kernel';
import { Metric, kernelFacts } from '../lib/kernel-facts';
import { WorkerPool } from '../evolve/page/pool';
import { errorMessage } from '../lib/errors';
import walkingSetText from './walking-set.txt?raw';

/** The generation-0 set, the same as `sanwalk bench`: generation 0 of seed 1, 2000 genomes. */
const SET = { seed: 1, size: 2000, target: 0.5 };

/** The walking set, the same as `sanwalk bench --set walking` (scripts/walking-set.mjs made it):
 *  the kernel's genome bytes, one genome after another. */
function walkingSet(): Uint8Array {
  const codes = walkingSetText
    .split('\n')
    .map((l) => l.trim())
    .filter((l) => l !== '' && !l.startsWith('#'))
    .slice(0, QUICK ? 100 : undefined);
  const bytes = new Uint8Array(codes.length * genomeBytes());
  for (const [k, code] of codes.entries()) bytes.set(decodeCode(code), k * genomeBytes());
  return bytes;
}
/** Physics steps per simulated second (the kernel's RK4 rate). */
const RATE_HZ = 240;

export interface BrowserBench {
  userAgent: string;
  hardwareConcurrency: number;
  wasm_steps_per_s: number;
  wasm_evals_per_s: number;
  workers: WorkerRow[];
  walking_genomes: number;
  walking_wasm_steps_per_s: number;
  walking_wasm_evals_per_s: number;
  walking_workers: WorkerRow[];
  time_to_walk_s: number | null;
  time_to_walk_runs: { seed: number; seconds: number | null; generation: number | null }[];
  paper_one_step_s: number;
  paper_one_step_walked: boolean;
  /** Seconds from the start of the paper run to the first generation whose best walks in its
   *  20 s replay (the `walks` binding), and that generation; null if none did. */
  paper_first_walk_s: number | null;
  paper_first_walk_generation: number | null;
}

interface WorkerRow {
  workers: number;
  evals_per_s: number;
  steps_per_s: number;
  speedup: number;
  efficiency: number;
}

const out = document.querySelector<HTMLPreElement>('#out')!;
const status = document.querySelector<HTMLSpanElement>('#status')!;
const progress = document.querySelector<HTMLProgressElement>('#progress')!;
const button = document.querySelector<HTMLButtonElement>('#run')!;

function say(line: string): void {
  out.textContent += `${line}\n`;
}

function setStatus(text: string, fraction: number): void {
  status.textContent = text;
  progress.value = fraction;
}

/** Best of `tries` timings of evaluating `population` on `pool`; returns seconds and steps. */
async function timeSet(pool: WorkerPool, population: Uint8Array, tries: number): Promise<{ seconds: number; steps: number }> {
  const size = population.length / genomeBytes();
  // One untimed pass first: the engine compiles the kernel's hot code to its optimising tier
  // while it runs, and the figure is for the code users run after the first seconds.
  const at = trial(SET.target, kernelFacts().evaluationSeconds);
  await pool.evaluate(population.slice(), at);
  let best = Infinity;
  let steps = 0;
  for (let i = 0; i < (QUICK ? 1 : tries); i++) {
    const t0 = performance.now();
    const { metrics } = await pool.evaluate(population.slice(), at);
    const seconds = (performance.now() - t0) / 1000;
    if (seconds < best) {
      best = seconds;
      steps = 0;
      for (let k = 0; k < size; k++) steps += Math.round(metrics[k * pool.metricsLen + Metric.survived]! * RATE_HZ);
    }
  }
  return { seconds: best, steps };
}

/** Evaluations per second on `population` with 1..`cores` workers. */
async function workerScaling(population: Uint8Array, cores: number, label: string, progress: [number, number]): Promise<WorkerRow[]> {
  const size = population.length / genomeBytes();
  const rows: WorkerRow[] = [];
  for (let n = 1; n <= cores; n++) {
    setStatus(`${label}: ${n} worker(s)`, progress[0] + (progress[1] * n) / cores);
    const pool = await WorkerPool.create(n);
    const r = await timeSet(pool, population, 3);
    pool.terminate();
    const evals = size / r.seconds;
    const speedup = evals / (rows[0]?.evals_per_s ?? evals);
    rows.push({ workers: n, evals_per_s: evals, steps_per_s: r.steps / r.seconds, speedup, efficiency: speedup / n });
    say(`${label}, ${n} worker(s): ${evals.toFixed(0)} evals/s, ${(r.steps / r.seconds).toFixed(0)} steps/s, speed-up ${speedup.toFixed(2)}, efficiency ${((100 * speedup) / n).toFixed(0)}%`);
  }
  return rows;
}

/** A run as the page drives it: the kernel's Evolution (here on this page's own kernel, as the
 *  service instance would hold it), its generations evaluated on `pool`. */
async function* evolve(pool: WorkerPool, settings: RunSettings): AsyncGenerator<GenerationResult, void, void> {
  const run = await EvolutionRun.start(facade, settings);
  try {
    yield* run.generations(pool);
  } finally {
    run.free();
  }
}

/** Seconds until the first generation whose best walks, or null within `generations`. */
async function timeToWalk(pool: WorkerPool, seed: number, generations: number): Promise<{ seconds: number | null; generation: number | null }> {
  const t0 = performance.now();
  for await (const g of evolve(pool, { target: 0.5, population: 1000, generations, seed })) {
    if (g.bestMetrics[Metric.distance]! > 0 && walks(g.bestGenome, 0.5)) {
      return { seconds: (performance.now() - t0) / 1000, generation: g.generation };
    }
  }
  return { seconds: null, generation: null };
}

/** `?quick=1`: a smoke run of the plumbing (one seed, a tiny "paper" run); not figures. */
const QUICK = new URLSearchParams(location.search).get('quick') === '1';

export async function runBench(): Promise<BrowserBench> {
  await initKernel(new URL(wasmUrl, location.href));
  const cores = Math.max(1, navigator.hardwareConcurrency || 1);
  out.textContent = '';
  say(`${navigator.userAgent}\nhardwareConcurrency ${cores}`);

  // One worker's figures are the first row of each scaling.
  const workers = await workerScaling(initialPopulation(SET.seed, SET.size), cores, 'generation 0', [0.02, 0.09]);
  const walking = walkingSet();
  const walkingWorkers = await workerScaling(walking, cores, 'walking set', [0.11, 0.09]);

  const pool = await WorkerPool.create(cores);
  const runs: BrowserBench['time_to_walk_runs'] = [];
  const seeds = QUICK ? [1] : [1, 2, 3, 4, 5];
  for (const seed of seeds) {
    setStatus(`time to the first walk, seed ${seed} of 5`, 0.2 + 0.06 * seed);
    const r = await timeToWalk(pool, seed, QUICK ? 3 : 100);
    runs.push({ seed, ...r });
    say(`first walk at 0.5 m, seed ${seed}: ${r.seconds === null ? 'none in 100 generations' : `${r.seconds.toFixed(2)} s (generation ${r.generation})`}`);
  }
  const times = runs
    .map((r) => r.seconds)
    .filter((s): s is number => s !== null)
    .sort((a, b) => a - b);
  const median = times.length === seeds.length ? times[Math.floor(times.length / 2)]! : null;

  setStatus('the paper’s full run for one step length (1000 x 100)', 0.55);
  const t0 = performance.now();
  let last = null as null | { bestGenome: Uint8Array; generation: number };
  let firstWalk = null as null | { seconds: number; generation: number };
  const paper = QUICK ? { population: 60, generations: 3 } : { population: 1000, generations: 100 };
  for await (const g of evolve(pool, { target: 0.5, ...paper, seed: 1 })) {
    last = g;
    if (!firstWalk && g.bestMetrics[Metric.distance]! > 0 && walks(g.bestGenome, 0.5)) firstWalk = { seconds: (performance.now() - t0) / 1000, generation: g.generation };
    setStatus(`the paper’s full run: generation ${g.generation + 1} of ${paper.generations}`, 0.55 + (0.45 * (g.generation + 1)) / paper.generations);
  }
  const paperSeconds = (performance.now() - t0) / 1000;
  pool.terminate();
  const walked = last ? walks(last.bestGenome, 0.5) : false;
  say(
    `paper run, one step length: ${paperSeconds.toFixed(1)} s (best walks: ${walked ? 'yes' : 'no'}); first honest walk ${firstWalk ? `${firstWalk.seconds.toFixed(2)} s in (generation ${firstWalk.generation})` : 'none'}`,
  );
  setStatus('done', 1);
  return {
    userAgent: navigator.userAgent,
    hardwareConcurrency: cores,
    wasm_steps_per_s: workers[0]!.steps_per_s,
    wasm_evals_per_s: workers[0]!.evals_per_s,
    workers,
    walking_genomes: walking.length / genomeBytes(),
    walking_wasm_steps_per_s: walkingWorkers[0]!.steps_per_s,
    walking_wasm_evals_per_s: walkingWorkers[0]!.evals_per_s,
    walking_workers: walkingWorkers,
    time_to_walk_s: median,
    time_to_walk_runs: runs,
    paper_one_step_s: paperSeconds,
    paper_one_step_walked: walked,
    paper_first_walk_s: firstWalk?.seconds ?? null,
    paper_first_walk_generation: firstWalk?.generation ?? null,
  };
}

declare global {
  interface Window {
    __benchResult?: BrowserBench;
    __benchError?: string;
  }
}

async function start(): Promise<void> {
  button.disabled = true;
  try {
    window.__benchResult = await runBench();
  } catch (error) {
    const message = errorMessage(error);
    window.__benchError = message;
    setStatus(`failed: ${message}`, 0);
  } finally {
    button.disabled = false;
  }
}

button.addEventListener('click', () => void start());
if (new URLSearchParams(location.search).get('run') === '1') void start();
