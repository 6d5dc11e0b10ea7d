// The kernel's typed wrappers, used where a kernel runs (its workers, Node): the only module that
// imports the wasm-bindgen package (docs/interface.md). Everything that must match the native CLI
// (simulation, fitness, breeding, codec) runs in Rust; this file only initialises the wasm and
// gives its functions typed, paper-named wrappers. What the page knows of the kernel without
// one (metric names, facts) is kernel-facts.ts.
import init, * as raw from '../../../wasm/pkg/sanwalk_wasm.js';
import { asError } from '../../lib/errors';
import { NO_STYLE, layoutOf, setKernelFacts, setMetricNames, type EvolutionConfig, type KernelFacts, type PicksReach, type Style, type Trial } from '../../lib/kernel-facts';

/** A style target as the kernel takes it: NaN where not asked. */
const orNaN = (x: number | null | undefined): number => x ?? Number.NaN;

// The registry too, for the worker side and Node, which have both (the page imports kernel-facts.ts).
export * from '../../lib/kernel-facts';

function readFacts(): KernelFacts {
  const reasons: string[] = [];
  for (let c = 0; c < raw.exclusionCount(); c++) reasons.push(raw.excludedReasonName(c));
  return {
    paperSteps: Array.from(raw.paperSteps()),
    evaluationSeconds: raw.evaluationSeconds(),
    replaySeconds: raw.replaySeconds(),
    settleSeconds: raw.settleSeconds(),
    stableSeconds: raw.stableSeconds(),
    rateHz: raw.rateHz(),
    hurriedCadence: raw.hurriedCadence(),
    naturalCadence: raw.humanTempo()[0]!,
    tempoBand: raw.humanTempo()[1]!,
    exclusionReasons: reasons,
    layout: layoutOf(raw.traceColumnNames(), raw.bodyDimensions()),
    moreGenerations: raw.moreGenerations(),
  };
}

let ready = false;

function assertReady(): void {
  if (!ready) throw new Error('sanwalk kernel used before initKernel()/initKernelSync()');
}

/** Browser: fetch and instantiate the wasm from its URL (or a compiled module). */
export async function initKernel(source: string | URL | WebAssembly.Module): Promise<void> {
  if (ready) return;
  await init({ module_or_path: source });
  setMetricNames(raw.metricNames());
  setKernelFacts(readFacts());
  ready = true;
}

/** Node and tests: instantiate from the .wasm bytes synchronously. */
export function initKernelSync(bytes: BufferSource | WebAssembly.Module): void {
  if (ready) return;
  raw.initSync({ module: bytes });
  setMetricNames(raw.metricNames());
  setKernelFacts(readFacts());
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

/** The kernel's metric names, in the order of `evaluate`'s metrics (METRIC_NAMES). */
export function metricNames(): string[] {
  assertReady();
  return raw.metricNames();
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

/** A trial made and checked by the kernel (`trial()`): the asked step length (m), the simulated
 *  seconds of each evaluation and the style targets (none by default). A run makes its own
 *  (`newEvolution`, `Evolution.trial()`); this one is for evaluations outside a run (tests,
 *  the bench, `facade.trial`). */
export function trial(target: number, seconds: number, style: Style = NO_STYLE): Trial {
  assertReady();
  try {
    return raw.trial(target, seconds, orNaN(style.cadence), orNaN(style.kneeLift));
  } catch (error) {
    throw asError(error);
  }
}

/** Metrics of each genome in the run's `trial`, `metricsLen()` f64s each, in population order. */
export function evaluate(genomes: Uint8Array, at: Trial): Float64Array {
  assertReady();
  return raw.evaluate(genomes, at);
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

/** The network seen working over one walk (kernel::network_trace), at the trajectory's frame
 *  times: per frame `networkFrameLen()` numbers, [time, stance (0 left, 1 right), the 20 node
 *  outputs as one word (bit s for node s), hip_l, knee_l, hip_r, knee_r target angles (rad)];
 *  the same frames as `sanwalk replay --network`. */
export function networkTrace(genome: Uint8Array, seconds: number, fps: number): Float64Array {
  assertReady();
  return raw.networkTrace(genome, seconds, fps);
}

export function networkFrameLen(): number {
  assertReady();
  return raw.networkFrameLen();
}

/** The 20 nodes' kernel names in node order (touch_l, hip_front_l, ..., knee_actuator_r). */
export function networkNodeNames(): string[] {
  assertReady();
  return raw.networkNodeNames();
}

/** The mirror-expanded weights, `weights[source * 12 + target]` (kernel::network::expand_weights). */
export function networkWeights(genome: Uint8Array): Int32Array {
  assertReady();
  return raw.networkWeights(genome);
}

/** Each individual's fate code in its trial (kernel::population::fate; `fateName(code)`). */
export function populationFates(metrics: Float64Array, target: number): Uint8Array {
  assertReady();
  return raw.populationFates(metrics, target);
}

export function fateName(code: number): string {
  assertReady();
  return raw.fateName(code);
}

/** How many of a generation of `size` lead the next one unchanged as its elites. */
export function eliteCount(size: number): number {
  assertReady();
  return raw.eliteCount(size);
}

/** Landings of one walk, `STEP_COLUMNS` f64s each: steps and faults (stumble, scuff, stutter),
 *  never replants (see `landingsOf`). */
export function steps(genome: Uint8Array, target: number, seconds: number): Float64Array {
  assertReady();
  return raw.steps(genome, target, seconds);
}

/** "step", "stumble", "scuff", "stutter" or "replant". */
export function landingName(kind: number): string {
  assertReady();
  return raw.landingName(kind);
}

/** The gait cycle (see `parseGaitCycle`): hip and knee angles over one stride, both legs, and
 *  the normal reference. */
export function gaitCycle(genome: Uint8Array, target: number, seconds: number): Float64Array {
  assertReady();
  return raw.gaitCycle(genome, target, seconds);
}

/** The gait cycle as CSV: byte-identical to `sanwalk replay CODE --cycle FILE.csv`. */
export function gaitCycleCsv(genome: Uint8Array, target: number, seconds: number): string {
  assertReady();
  return raw.gaitCycleCsv(genome, target, seconds);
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
    throw asError(error);
  }
}

/** The target step lengths (m) the kernel accepts, `[min, max]` (its `targetRange()`): the one
 *  bound the kernel, the CLI and the page's form share. */
export function targetRange(): [number, number] {
  assertReady();
  const r = raw.targetRange();
  return [r[0]!, r[1]!];
}

/** The style targets the kernel accepts: [cadence min, max] steps/min, [knee lift min, max]
 *  degrees (its `styleRanges()`, the `--cadence` and `--knee-lift` bounds). */
export function styleRanges(): [number, number, number, number] {
  assertReady();
  const r = raw.styleRanges();
  return [r[0]!, r[1]!, r[2]!, r[3]!];
}

export function excludedReasonName(code: number): string {
  assertReady();
  return raw.excludedReasonName(code);
}

/** One outcome's metrics as the command's metrics JSON (the kernel writes it). */
export function metricsJson(metrics: Float64Array): string {
  assertReady();
  return raw.metricsJson(metrics);
}

/** The trajectory CSV (`sanwalk replay --trace`'s bytes): `cycles` > 0 the loopable walk cycles,
 *  else `seconds` from the start, at `fps`. */
export function trajectoryCsv(genome: Uint8Array, fps: number, seconds: number, cycles: number): string {
  assertReady();
  return raw.trajectoryCsv(genome, fps, seconds, cycles);
}

/** Whether a genome walks at `target`: its 20 s replay is not excluded, takes at least 15 steps,
 *  its step length is within 5% of the target and no landing after 2 s is a fault (the kernel
 *  decides, as natively). */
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
    throw asError(error);
  }
}

/** How many favourites one pick may hold (kernel::run::MAX_PICKS; `picks.ts` keeps it for link
 *  checks made before a kernel is loaded, and a unit test holds the two equal). */
export function maxPicks(): number {
  assertReady();
  return raw.maxPicks();
}

/** How many generations a run goes on for when the person breeds from favourites at its end
 *  (kernel::run::MORE_GENERATIONS; a thread without a kernel reads it in `kernelFacts()`). */
export function moreGenerations(): number {
  assertReady();
  return raw.moreGenerations();
}

/** How far a run of `asked` generations goes with picks at `generations` (0-based, rising, as
 *  `parsePicks` gives them), and which of them it gets to: the kernel's rule
 *  (kernel::run::picks_reach, the one `Evolution.pick` extends a run by, and `sanwalk evolve
 *  --picks` refuses a pick past the end with). A pick at the last generation so far goes on past
 *  the end for `moreGenerations()`, so a later pick may lie in generations only it made. */
export function picksReach(asked: number, generations: readonly number[]): PicksReach {
  assertReady();
  // The kernel counts generations in u32s: a number that is not one would wrap silently.
  for (const n of [asked, ...generations]) if (!Number.isInteger(n) || n < 0 || n > 0xffffffff) throw new Error(`${n} is not a generation`);
  let r: Uint32Array;
  try {
    r = raw.picksReach(asked, Uint32Array.from(generations));
  } catch (error) {
    throw asError(error);
  }
  return { generations: r[0]!, kept: Array.from(r.subarray(1), (k) => k === 1) };
}

/** A stick-figure strip of one stride of the walk (the paper's figure 4) as SVG text, written
 *  by the kernel (kernel::export::strip_svg): `figures` poses over one walk cycle, side by side.
 *  Throws an Error saying why not (a walk without a whole stride). */
export function stripSvg(genome: Uint8Array, target: number, figures: number, title: string): string {
  assertReady();
  try {
    return raw.stripSvg(genome, target, figures, title);
  } catch (error) {
    throw asError(error);
  }
}

/** One run of the GA, a generation at a time (the kernel's `run::Evolution`, the loop of
 *  `sanwalk evolve` and `sanwalk paper`): archive, picks and breeding all inside. */
export type Evolution = raw.Evolution;

/** A run's config as the kernel makes and checks it (kernel::run::Config): its trial is made
 *  there, once, from the asked step length, seconds and style (NaN: not asked). */
function runConfig(c: EvolutionConfig, generations = c.generations): raw.RunConfig {
  try {
    const numbers = Float64Array.of(c.target, c.seconds, orNaN(c.style?.cadence), orNaN(c.style?.kneeLift));
    return new raw.RunConfig(c.seed, c.population, generations, c.archiveShare, numbers);
  } catch (error) {
    throw asError(error);
  }
}

/** Generation 0 of a run; `from` (a genome, or empty) replaces individual 0. */
export function newEvolution(c: EvolutionConfig, from: Uint8Array = new Uint8Array(0)): Evolution {
  assertReady();
  const config = runConfig(c);
  try {
    return new raw.Evolution(config, from);
  } finally {
    config.free();
  }
}

/** A run saved before evaluating `generation`: its population and its archive's parts.
 *  `c.generations` is the run's generations then, `askedGenerations` what it was asked for
 *  (fewer when picks at an end went on past it). */
export function resumeEvolution(c: EvolutionConfig, askedGenerations: number, generation: number, population: Uint8Array, archiveGenomes: Uint8Array, archiveMetrics: Float64Array): Evolution {
  assertReady();
  const config = runConfig(c);
  try {
    return raw.Evolution.resume(config, askedGenerations, generation, population, archiveGenomes, archiveMetrics);
  } finally {
    config.free();
  }
}

/** The message of the kernel's last panic ('' if none): what a trapped call really failed on. */
export function lastPanic(): string {
  if (!ready) return '';
  try {
    return raw.lastPanic();
  } catch {
    return '';
  }
}

/** The frames an export covers: `cycles` > 0 gives the loopable walk cycles the BVH exports
 *  (from a left heel strike after 2 s), else `seconds` from the start. Throws when the gait does
 *  not walk that many cycles. */
export function clipTrajectory(genome: Uint8Array, fps: number, seconds: number, cycles: number): Float64Array {
  assertReady();
  return raw.clipTrajectory(genome, fps, seconds, cycles);
}
