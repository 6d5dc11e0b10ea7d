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
import { type PoolUsage, WorkerPool } from '../evolve/page/pool';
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
  /** Evaluations the paper run did not make because it knew their outcome, of population x
   *  generations. */
  paper_evaluations_saved: number;
  paper_evaluations: number;
  /** The paper run's use of its workers (`PoolUse`). */
  paper_workers: PoolUse;
}

interface WorkerRow {
  workers: number;
  evals_per_s: number;
  steps_per_s: number;
  /** The median over the rounds of each round's speed-up against one worker in the same round,
   *  and the lowest and highest of them. */
  speedup: number;
  speedup_min: number;
  speedup_max: number;
  efficiency: number;
  rounds: number;
}

/** How a run used its pool: of the workers' time over the whole run (workers x wall time), the
 *  share idle while another worker finished its chunks (`waiting`), the share with every worker
 *  idle between generations (the kernel breeding, the page), and both; and the generation with
 *  the most waiting (ms). */
export interface PoolUse {
  workers: number;
  run_s: number;
  waiting_share: number;
  between_share: number;
  idle_share: number;
  worst_waiting_ms: number;
  worst_generation: number;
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

/** One timing of evaluating `population` on `pool`: seconds and physics steps. */
async function timeSet(pool: WorkerPool, population: Uint8Array): Promise<{ seconds: number; steps: number }> {
  const size = population.length / genomeBytes();
  const at = trial(SET.target, kernelFacts().evaluationSeconds);
  const t0 = performance.now();
  const { metrics } = await pool.evaluate(population.slice(), at);
  const seconds = (performance.now() - t0) / 1000;
  let steps = 0;
  for (let k = 0; k < size; k++) steps += Math.round(metrics[k * pool.metricsLen + Metric.survived]! * RATE_HZ);
  return { seconds, steps };
}

const median = (xs: number[]): number => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2;
};

/** Rounds of the bench's scaling: each round times every pool size once, one after another, so
 *  a round's speed-ups compare timings a few seconds apart on a shared machine. */
const ROUNDS = 5;

/** Evaluations per second on `population` with each of `counts` workers, over `ROUNDS` rounds:
 *  the median round's rate, and each pool size's speed-up against one worker in the same round
 *  (median, lowest, highest). The pools are made and warmed up first (one untimed pass: the
 *  engine compiles the kernel's hot code to its optimising tier while it runs). */
async function workerScaling(population: Uint8Array, counts: number[], label: string, progress: [number, number]): Promise<WorkerRow[]> {
  const size = population.length / genomeBytes();
  const rounds = QUICK ? 1 : ROUNDS;
  const pools: WorkerPool[] = [];
  try {
    for (const n of counts) {
      const pool = await WorkerPool.create(n);
      pools.push(pool);
      await timeSet(pool, population);
    }
    const times = counts.map(() => [] as { seconds: number; steps: number }[]);
    for (let r = 0; r < rounds; r++) {
      setStatus(`${label}: round ${r + 1} of ${rounds}`, progress[0] + (progress[1] * (r + 1)) / rounds);
      for (const [k, pool] of pools.entries()) times[k]!.push(await timeSet(pool, population));
    }
    return counts.map((n, k) => {
      const ratios = times[k]!.map((t, r) => times[0]![r]!.seconds / t.seconds);
      const seconds = median(times[k]!.map((t) => t.seconds));
      const steps = times[k]![0]!.steps;
      const speedup = median(ratios);
      const row = {
        workers: n,
        evals_per_s: size / seconds,
        steps_per_s: steps / seconds,
        speedup,
        speedup_min: Math.min(...ratios),
        speedup_max: Math.max(...ratios),
        efficiency: speedup / n,
        rounds,
      };
      say(
        `${label}, ${n} worker(s): ${row.evals_per_s.toFixed(0)} evals/s, ${row.steps_per_s.toFixed(0)} steps/s, speed-up ${speedup.toFixed(2)} (${row.speedup_min.toFixed(2)}-${row.speedup_max.toFixed(2)} over ${rounds} rounds), efficiency ${((100 * speedup) / n).toFixed(0)}%`,
      );
      return row;
    });
  } finally {
    for (const pool of pools) pool.terminate();
  }
}

/** Pool sizes the scaling measures: 1 to the cores, and 4 (more workers than cores, on a
 *  2-core machine, says what oversubscribing costs). */
function poolSizes(cores: number): number[] {
  return [...new Set([...Array.from({ length: cores }, (_, i) => i + 1), 4])].sort((a, b) => a - b);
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
/** `?workers=1`: only the worker scaling and the paper run (`npm run bench -- --workers`). */
const WORKERS_ONLY = new URLSearchParams(location.search).get('workers') === '1';

/** The paper run on `pool`, with how it used its workers (`PoolUse`). */
async function paperRun(pool: WorkerPool, paper: { population: number; generations: number }) {
  const t0 = performance.now();
  let last = null as null | GenerationResult;
  let firstWalk = null as null | { seconds: number; generation: number };
  let [waitingMs, evaluatingMs, busyMs, worst, worstGeneration] = [0, 0, 0, 0, 0];
  pool.lastUsage = null;
  for await (const g of evolve(pool, { target: 0.5, ...paper, seed: 1 })) {
    last = g;
    const use = pool.lastUsage as PoolUsage | null;
    pool.lastUsage = null;
    if (use) {
      const waiting = use.busyMs.reduce((idle, busy) => idle + use.wallMs - busy, 0);
      [waitingMs, evaluatingMs, busyMs] = [waitingMs + waiting, evaluatingMs + use.wallMs, busyMs + use.busyMs.reduce((a, b) => a + b, 0)];
      if (waiting > worst) [worst, worstGeneration] = [waiting, g.generation];
    }
    if (!firstWalk && g.bestMetrics[Metric.distance]! > 0 && walks(g.bestGenome, 0.5)) firstWalk = { seconds: (performance.now() - t0) / 1000, generation: g.generation };
    setStatus(`the paper’s full run: generation ${g.generation + 1} of ${paper.generations}`, 0.55 + (0.45 * (g.generation + 1)) / paper.generations);
  }
  const runMs = performance.now() - t0;
  const capacity = pool.size * runMs;
  const use: PoolUse = {
    workers: pool.size,
    run_s: runMs / 1000,
    waiting_share: waitingMs / capacity,
    between_share: (pool.size * (runMs - evaluatingMs)) / capacity,
    idle_share: 1 - busyMs / capacity,
    worst_waiting_ms: worst,
    worst_generation: worstGeneration,
  };
  const walked = last ? walks(last.bestGenome, 0.5) : false;
  const saved = last?.saved ?? 0;
  const pct = (x: number) => `${(100 * x).toFixed(1)}%`;
  say(
    `paper run, one step length: ${use.run_s.toFixed(1)} s (best walks: ${walked ? 'yes' : 'no'}); first honest walk ${firstWalk ? `${firstWalk.seconds.toFixed(2)} s in (generation ${firstWalk.generation})` : 'none'}`,
  );
  say(`paper run: ${saved} of ${paper.population * paper.generations} evaluations not made (their outcome was known)`);
  say(
    `paper run, ${pool.size} workers: idle ${pct(use.idle_share)} of their time (${pct(use.waiting_share)} waiting for each other's chunks, ${pct(use.between_share)} between generations); most waiting ${use.worst_waiting_ms.toFixed(0)} ms (generation ${use.worst_generation})`,
  );
  return { seconds: use.run_s, walked, firstWalk, saved, use };
}

export async function runBench(): Promise<BrowserBench> {
  await initKernel(new URL(wasmUrl, location.href));
  const cores = Math.max(1, navigator.hardwareConcurrency || 1);
  out.textContent = '';
  say(`${navigator.userAgent}\nhardwareConcurrency ${cores}`);

  // One worker's figures are the first row of each scaling.
  const workers = await workerScaling(initialPopulation(SET.seed, SET.size), poolSizes(cores), 'generation 0', [0.02, 0.09]);
  const walking = walkingSet();
  const walkingWorkers = await workerScaling(walking, poolSizes(cores), 'walking set', [0.11, 0.09]);

  const pool = await WorkerPool.create(cores);
  const runs: BrowserBench['time_to_walk_runs'] = [];
  const seeds = WORKERS_ONLY ? [] : QUICK ? [1] : [1, 2, 3, 4, 5];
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
  const timeToWalk_ = times.length === seeds.length && seeds.length > 0 ? times[Math.floor(times.length / 2)]! : null;

  setStatus('the paper’s full run for one step length (1000 x 100)', 0.55);
  const paper = await paperRun(pool, QUICK ? { population: 60, generations: 3 } : { population: 1000, generations: 100 });
  pool.terminate();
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
    time_to_walk_s: timeToWalk_,
    time_to_walk_runs: runs,
    paper_one_step_s: paper.seconds,
    paper_one_step_walked: paper.walked,
    paper_first_walk_s: paper.firstWalk?.seconds ?? null,
    paper_first_walk_generation: paper.firstWalk?.generation ?? null,
    paper_evaluations_saved: paper.saved,
    paper_evaluations: QUICK ? 180 : 100_000,
    paper_workers: paper.use,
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
