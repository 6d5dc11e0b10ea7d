// The browser half of `npm run bench` (and a page anyone can open to measure their own
// machine): WASM kernel throughput on one worker, evaluations per second with 1..N workers,
// time to the first walking gait at 0.5 m, and the paper's full run for one step length.
// Every run goes through the app's own worker pool and GA loop, so it measures what users get.
import wasmUrl from '../../wasm/pkg/sanwalk_wasm_bg.wasm?url';
import { facade } from '../engine/facade';
import { EvolutionRun, type GaSettings, type GenerationResult } from '../engine/ga';
import { Metric, initKernel, kernelFacts, walks } from '../engine/kernel';
import { WorkerPool } from '../engine/pool';
import { errorMessage } from '../lib/errors';

/** The fixed genome set, the same as `sanwalk bench`: generation 0 of seed 1, 2000 genomes. */
const SET = { seed: 1, size: 2000, target: 0.5 };
/** Physics steps per simulated second (the kernel's RK4 rate). */
const RATE_HZ = 240;

export interface BrowserBench {
  userAgent: string;
  hardwareConcurrency: number;
  wasm_steps_per_s: number;
  wasm_evals_per_s: number;
  workers: { workers: number; evals_per_s: number; speedup: number; efficiency: number }[];
  time_to_walk_s: number | null;
  time_to_walk_runs: { seed: number; seconds: number | null; generation: number | null }[];
  paper_one_step_s: number;
  paper_one_step_walked: boolean;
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

/** Best of `tries` timings of evaluating the fixed set on `pool`; returns seconds and steps. */
async function timeSet(pool: WorkerPool, tries: number): Promise<{ seconds: number; steps: number }> {
  const population = await pool.initialPopulation(SET.seed, SET.size);
  // One untimed pass first: the engine compiles the kernel's hot code to its optimising tier
  // while it runs, and the figure is for the code users run after the first seconds.
  await pool.evaluate(population.slice(), SET.target, kernelFacts().evaluationSeconds);
  let best = Infinity;
  let steps = 0;
  for (let i = 0; i < (QUICK ? 1 : tries); i++) {
    const t0 = performance.now();
    const metrics = await pool.evaluate(population.slice(), SET.target, kernelFacts().evaluationSeconds);
    const seconds = (performance.now() - t0) / 1000;
    if (seconds < best) {
      best = seconds;
      steps = 0;
      for (let k = 0; k < SET.size; k++) steps += Math.round(metrics[k * pool.metricsLen + Metric.survived]! * RATE_HZ);
    }
  }
  return { seconds: best, steps };
}

/** A run as the page drives it: the kernel's Evolution (here on this page's own kernel, as the
 *  service instance would hold it), its generations evaluated on `pool`. */
async function* evolve(pool: WorkerPool, settings: GaSettings): AsyncGenerator<GenerationResult, void, void> {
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
  for await (const g of evolve(pool, { target: 0.5, population: 1000, generations, seed, seconds: kernelFacts().evaluationSeconds })) {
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

  setStatus('WASM kernel on one worker', 0.02);
  const one = await WorkerPool.create(1);
  const single = await timeSet(one, 3);
  one.terminate();
  const wasmSteps = single.steps / single.seconds;
  say(`one worker: ${(SET.size / single.seconds).toFixed(0)} evals/s, ${wasmSteps.toFixed(0)} steps/s`);

  const workers: BrowserBench['workers'] = [];
  for (let n = 1; n <= cores; n++) {
    setStatus(`${n} worker(s)`, 0.05 + (0.1 * n) / cores);
    const pool = await WorkerPool.create(n);
    const r = await timeSet(pool, 3);
    pool.terminate();
    const evals = SET.size / r.seconds;
    const speedup = evals / (workers[0]?.evals_per_s ?? evals);
    workers.push({ workers: n, evals_per_s: evals, speedup, efficiency: speedup / n });
    say(`${n} worker(s): ${evals.toFixed(0)} evals/s, speed-up ${speedup.toFixed(2)}, efficiency ${((100 * speedup) / n).toFixed(0)}%`);
  }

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
  const paper = QUICK ? { population: 60, generations: 3 } : { population: 1000, generations: 100 };
  for await (const g of evolve(pool, { target: 0.5, ...paper, seed: 1, seconds: kernelFacts().evaluationSeconds })) {
    last = g;
    setStatus(`the paper’s full run: generation ${g.generation + 1} of ${paper.generations}`, 0.55 + (0.45 * (g.generation + 1)) / paper.generations);
  }
  const paperSeconds = (performance.now() - t0) / 1000;
  pool.terminate();
  const walked = last ? walks(last.bestGenome, 0.5) : false;
  say(`paper run, one step length: ${paperSeconds.toFixed(1)} s (best walks: ${walked ? 'yes' : 'no'})`);
  setStatus('done', 1);
  return {
    userAgent: navigator.userAgent,
    hardwareConcurrency: cores,
    wasm_steps_per_s: wasmSteps,
    wasm_evals_per_s: SET.size / single.seconds,
    workers,
    time_to_walk_s: median,
    time_to_walk_runs: runs,
    paper_one_step_s: paperSeconds,
    paper_one_step_walked: walked,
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
