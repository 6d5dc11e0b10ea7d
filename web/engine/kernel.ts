// The kernel facade: the only module that imports the wasm-bindgen package (docs/interface.md).
// Everything that must match the native CLI (simulation, fitness, breeding, codec) runs in Rust;
// this file only initialises the wasm and gives its functions typed, paper-named wrappers.
import init, * as raw from '../../wasm/pkg/sanwalk_wasm.js';

/** Indices into one individual's metrics (`metricsLen()` f64s each). */
export const Metric = {
  fitness: 0,
  distance: 1,
  steps: 2,
  stepLength: 3,
  excluded: 4,
  survived: 5,
  cadence: 6,
  kneeRange: 7,
  clearance: 8,
  speed: 9,
} as const;

/** Columns of one trajectory frame (`traceColumns()` f64s each). */
export const Trace = {
  t: 0,
  stance: 1,
  hipX: 2,
  hipY: 3,
  kneeLX: 4,
  kneeLY: 5,
  footLX: 6,
  footLY: 7,
  kneeRX: 8,
  kneeRY: 9,
  footRX: 10,
  footRY: 11,
  hipL: 12,
  kneeL: 13,
  hipR: 14,
  kneeR: 15,
} as const;

/** Simulated seconds per evaluation in the GA loop (the paper's fixed time; interface.md). */
export const EVALUATION_SECONDS = 10;

/** One individual's metrics, by name. */
export interface GaitMetrics {
  fitness: number;
  distance: number;
  steps: number;
  stepLength: number;
  excluded: number;
  excludedReason: string;
  survived: number;
  cadence: number;
  kneeRange: number;
  /** Swing-foot clearance (m) and mean speed (m/s): with cadence and knee range, what tells
   *  two walks at one step length apart (the gallery shows them). */
  clearance: number;
  speed: number;
}

let ready = false;

function assertReady(): void {
  if (!ready) throw new Error('sanwalk kernel used before initKernel()/initKernelSync()');
}

/** Browser: fetch and instantiate the wasm from its URL (or a compiled module). */
export async function initKernel(source: string | URL | WebAssembly.Module): Promise<void> {
  if (ready) return;
  await init({ module_or_path: source });
  ready = true;
}

/** Node and tests: instantiate from the .wasm bytes synchronously. */
export function initKernelSync(bytes: BufferSource | WebAssembly.Module): void {
  if (ready) return;
  raw.initSync({ module: bytes });
  ready = true;
}

export function genomeBytes(): number {
  assertReady();
  return raw.genomeBytes();
}

export function metricsLen(): number {
  assertReady();
  return raw.metricsLen();
}

export function traceColumns(): number {
  assertReady();
  return raw.traceColumns();
}

/** Generation 0: `pop` genomes, `pop * genomeBytes()` bytes. */
export function initialPopulation(seed: number, pop: number): Uint8Array {
  assertReady();
  return raw.initialPopulation(seed, pop);
}

/** Metrics of each genome, `metricsLen()` f64s each, in population order. */
export function evaluate(genomes: Uint8Array, target: number, seconds: number): Float64Array {
  assertReady();
  return raw.evaluate(genomes, target, seconds);
}

/** Breeds generation + 1 from a generation and its fitness (one f64 per individual). */
export function nextPopulation(seed: number, generation: number, genomes: Uint8Array, fitness: Float64Array): Uint8Array {
  assertReady();
  return raw.nextPopulation(seed, generation, genomes, fitness);
}

/** Argmax of fitness, lowest index on ties. */
export function bestIndex(fitness: Float64Array): number {
  assertReady();
  return raw.bestIndex(fitness);
}

/** Metrics of one genome (the `replay` command's numbers). */
export function replay(genome: Uint8Array, target: number, seconds: number): Float64Array {
  assertReady();
  return raw.replay(genome, target, seconds);
}

/** Frames of one walk, `traceColumns()` f64s each (see `Trace`). */
export function trajectory(genome: Uint8Array, seconds: number, fps: number): Float64Array {
  assertReady();
  return raw.trajectory(genome, seconds, fps);
}

/** A genome's link text: base64url without padding of its codec bytes. */
export function encodeCode(genome: Uint8Array): string {
  assertReady();
  return raw.encodeCode(genome);
}

/** Genome bytes from link text; throws an Error saying what is wrong. */
export function decodeCode(code: string): Uint8Array {
  assertReady();
  try {
    return raw.decodeCode(code);
  } catch (error) {
    // wasm-bindgen may throw a plain string (JsValue); callers always get an Error.
    throw error instanceof Error ? error : new Error(String(error));
  }
}

export function excludedReasonName(code: number): string {
  assertReady();
  return raw.excludedReasonName(code);
}

/** The fitness column (metric 0) of a metrics array: what bestIndex and nextPopulation take. */
export function fitnessOf(metrics: Float64Array, stride: number): Float64Array {
  const count = Math.floor(metrics.length / stride);
  const fitness = new Float64Array(count);
  for (let i = 0; i < count; i++) fitness[i] = metrics[i * stride + Metric.fitness]!;
  return fitness;
}

/** Named metrics of individual `index` in a metrics array. */
export function metricsAt(metrics: Float64Array, index: number, stride: number, reasonName: (code: number) => string): GaitMetrics {
  const at = (m: number): number => metrics[index * stride + m]!;
  const excluded = at(Metric.excluded);
  return {
    fitness: at(Metric.fitness),
    distance: at(Metric.distance),
    steps: at(Metric.steps),
    stepLength: at(Metric.stepLength),
    excluded,
    excludedReason: excluded === 0 ? '' : reasonName(excluded),
    survived: at(Metric.survived),
    cadence: at(Metric.cadence),
    kneeRange: at(Metric.kneeRange),
    clearance: at(Metric.clearance),
    speed: at(Metric.speed),
  };
}

/** Whether a genome walks at `target`: its 20 s replay is not excluded, takes at least 15 steps
 *  and its mean step length is within 10% of the target (the kernel decides, as natively). */
export function walks(genome: Uint8Array, target: number): boolean {
  assertReady();
  return raw.walks(genome, target);
}

/**
 * The BVH text of a genome's walk (written by the kernel, so it is byte-identical to
 * `sanwalk replay CODE --bvh`): `cycles` > 0 exports that many loopable walk cycles from a
 * left heel strike, otherwise `seconds` from the start. Throws an Error saying why not.
 */
export function bvh(genome: Uint8Array, fps: number, seconds: number, cycles: number): string {
  assertReady();
  try {
    return raw.bvh(genome, fps, seconds, cycles);
  } catch (error) {
    throw error instanceof Error ? error : new Error(String(error));
  }
}

/** The gait `sanwalk paper` reports for a final generation: among the `candidates` fittest, the
 *  fittest that walks in its 20 s replay, else the fittest of all (kernel::run::pick). */
export function pickWalker(genomes: Uint8Array, fitness: Float64Array, target: number, candidates: number): number {
  assertReady();
  return raw.pickWalker(genomes, fitness, target, candidates);
}

/** The kernel's archive of distinct walks (MAP-Elites over cadence and knee range). */
export type GaitArchive = raw.GaitArchive;

/** A new, empty archive for a run at `target` evaluated for `seconds`. */
export function newGaitArchive(target: number, seconds: number): GaitArchive {
  assertReady();
  return new raw.GaitArchive(target, seconds);
}

/** An archive rebuilt from what `genomes()` and `metrics()` gave. */
export function gaitArchiveFromParts(target: number, seconds: number, genomes: Uint8Array, metrics: Float64Array): GaitArchive {
  assertReady();
  return raw.GaitArchive.fromParts(target, seconds, genomes, metrics);
}

/** The frames an export covers: `cycles` > 0 gives the loopable walk cycles the BVH exports
 *  (from a left heel strike after 2 s), else `seconds` from the start. Throws when the gait does
 *  not walk that many cycles. */
export function clipTrajectory(genome: Uint8Array, fps: number, seconds: number, cycles: number): Float64Array {
  assertReady();
  return raw.clipTrajectory(genome, fps, seconds, cycles);
}
