// The kernel facade: every call the page makes into a kernel instance, in one object. The
// kernel worker (worker.ts) exposes exactly this with comlink, started as the N pool workers
// (they evaluate chunks of a generation) and one service instance (the runs' `Evolution`s,
// replays, exports, links, the gallery); the unit tests call the same object in Node. Results
// are marked for transfer (comlink's `transfer`), so they move between threads without a copy.
import * as Comlink from 'comlink';
import { seededPopulation } from './seeded';
import * as kernel from './kernel';
import type { Settings } from '../shared/settings';

/** What a run is asked for: its settings (the page's, the run's and the store's one type; the
 *  pool's size is not the run's), the style targets null or absent when not asked. */
export type RunSettings = Pick<Settings, 'target' | 'population' | 'generations' | 'seed'> & Partial<Pick<Settings, 'cadence' | 'kneeLift'>>;

/** What the page needs to know of the kernel once it has started. */
export interface KernelSizes {
  genomeBytes: number;
  metricsLen: number;
  traceColumns: number;
  /** The kernel's metric names in order: the page's metric table (kernel.ts) is built from them. */
  metricNames: string[];
  /** The target step lengths the kernel accepts (its `targetRange()`): the form's bounds. */
  targetRange: [number, number];
  /** The style targets' bounds (its `styleRanges()`): [cadence min, max, knee lift min, max]. */
  styleRanges: [number, number, number, number];
  /** Paper step lengths, seconds, exclusion reasons, the frame layout and body (kernel.ts). */
  facts: kernel.KernelFacts;
}

/** One gait as the main view shows it (`walk`). */
export interface ShownWalk {
  /** Trajectory frames, `traceColumns()` each. */
  frames: Float64Array;
  /** Metrics of the replay the view shows (`metricsLen()` f64s). */
  replay: Float64Array;
  /** Metrics of the GA's evaluation (the fitness the run ranks by). */
  trial: Float64Array;
  /** `steps()` of the same replay, 5 f64s per landing. */
  steps: Float64Array;
  /** `gaitCycle()` of the same replay. */
  cycle: Float64Array;
}

/** One genome's network over its walk (`network`). */
export interface NetworkWalk {
  frames: Float64Array;
  frameLen: number;
  weights: Int32Array;
  names: string[];
}

/** Where a saved run resumes: the generation to evaluate next, its population and the archive's
 *  parts (empty for a run seeded by "evolve from here"), and the generations it was asked for
 *  when picks at an end took it past them (the run's config has its generations then). */
export interface RunStart {
  generation: number;
  population: Uint8Array;
  archive?: ArchiveParts;
  asked?: number;
}

export interface ArchiveParts {
  genomes: Uint8Array;
  metrics: Float64Array;
}

/** The generation a run asks to have evaluated next. */
export interface RunStep {
  generation: number;
  population: Uint8Array;
  /** The individuals whose outcome the run does not know yet, in order (`Evolution.pending`):
   *  only these are evaluated; elites carried over and copies of a parent keep their outcome. */
  pending: Uint32Array;
}

/** What `Evolution.advance` said of one evaluated generation. */
export interface RunAdvance {
  generation: number;
  /** The run's generations now (the kernel's `generations()`: the asked number, plus
   *  `moreGenerations()` for each pick at an end). */
  generations: number;
  /** The generation's best (in the last generation, the kernel's pick: the run's result). */
  bestIndex: number;
  best: number;
  mean: number;
  /** Distinct walks in the run's archive so far. */
  archived: number;
  bestGenome: Uint8Array;
  /** The whole generation's metrics, `metricsLen()` each, in population order (the evaluated
   *  ones and the ones the run knew). */
  metrics: Float64Array;
  /** Evaluations the run has not made because it knew their outcome, in all. */
  saved: number;
  /** The next generation to evaluate, or null after the last. */
  next: RunStep | null;
  /** How the next generation was bred from this one (selection, crossover, mutation), or null. */
  breeding: kernel.Breeding | null;
}

/** A gallery as it crosses a worker boundary: genomes, their metrics and codes, fittest first. */
export interface GalleryParts {
  genomes: Uint8Array;
  metrics: Float64Array;
  codes: string[];
}

function bytes(value: Uint8Array): Uint8Array {
  return Comlink.transfer(value, [value.buffer as ArrayBuffer]);
}

function floats(value: Float64Array): Float64Array {
  return Comlink.transfer(value, [value.buffer as ArrayBuffer]);
}

/** Runs held by this instance, by handle (only the service instance holds any). */
const runs = new Map<number, kernel.Evolution>();
let nextRun = 1;
/** Trials held by this instance for the chunks that refer to them, by the pool's number. */
const trials = new Map<number, kernel.KernelTrial>();

function run(id: number): kernel.Evolution {
  const r = runs.get(id);
  if (!r) throw new Error(`no run ${id} (it was freed, or its worker restarted)`);
  return r;
}

function step(r: kernel.Evolution): RunStep | null {
  return r.isDone() ? null : { generation: r.generation(), population: r.population(), pending: r.pending() };
}

/** What a run said of the generation it just took, with the whole generation's metrics and
 *  the next generation. */
function advanced(r: kernel.Evolution, g: kernel.Generation): RunAdvance {
  const next = step(r);
  if (next) bytes(next.population);
  return { ...g, generations: r.generations(), bestGenome: bytes(r.evaluatedGenome(g.bestIndex)), metrics: floats(r.evaluatedMetrics()), saved: r.saved(), next, breeding: next ? r.breeding() : null };
}

/** Every call into one kernel instance (which must be initialised first: worker.ts does it). */
export const facade = {
  /** The sizes and names the page slices populations and reads metrics by. */
  async init(): Promise<KernelSizes> {
    return {
      genomeBytes: kernel.genomeBytes(),
      metricsLen: kernel.metricsLen(),
      traceColumns: kernel.traceColumns(),
      metricNames: [...kernel.metricNamesInOrder()],
      targetRange: kernel.targetRange(),
      styleRanges: kernel.styleRanges(),
      facts: kernel.kernelFacts(),
    };
  },

  async initialPopulation(seed: number, pop: number): Promise<Uint8Array> {
    return bytes(kernel.initialPopulation(seed, pop));
  },

  /** Holds a run's trial in this instance under `id` (the pool's number for it): the kernel makes
   *  its own `Trial` from the numbers once, checked, and every chunk of the run refers to it by
   *  `id`. A pool worker receives each run's trial once. */
  async holdTrial(id: number, at: kernel.Trial): Promise<void> {
    if (trials.has(id)) return;
    trials.set(id, kernel.holdTrial(at));
  },

  /** Metrics of a contiguous chunk of a population in the held trial `trialId` (what the pool
   *  workers do), handed back with that trial's numbers. */
  async evaluate(genomes: Uint8Array, trialId: number): Promise<kernel.Evaluated> {
    const held = trials.get(trialId);
    if (!held) throw new Error(`no trial ${trialId} is held by this kernel instance`);
    return { metrics: floats(kernel.evaluate(genomes, held)), trial: kernel.trialOf(held) };
  },

  /** A trial made by the kernel (for a generation evaluated outside a run: tests, bench). */
  async trial(target: number, seconds: number, style?: kernel.Style): Promise<kernel.Trial> {
    return kernel.trial(target, seconds, style);
  },

  /** A new run of `settings` (or a saved one resumed): the kernel makes its trial once, with the
   *  run, from the asked step length and style and the kernel's evaluation seconds. Returns its
   *  handle, its trial's numbers and the generation to evaluate. */
  async runStart(settings: RunSettings, start?: RunStart): Promise<{ id: number; archived: number; generations: number; trial: kernel.Trial } & RunStep> {
    const at = { target: settings.target, seconds: kernel.kernelFacts().evaluationSeconds, cadence: settings.cadence ?? null, kneeLift: settings.kneeLift ?? null };
    const r = start
      ? kernel.Evolution.resume(
          settings,
          at,
          start.asked ?? settings.generations,
          start.generation,
          start.population,
          start.archive?.genomes ?? new Uint8Array(0),
          start.archive?.metrics ?? new Float64Array(0),
        )
      : kernel.Evolution.start(settings, at);
    const id = nextRun++;
    runs.set(id, r);
    return { id, archived: r.archiveSize(), generations: r.generations(), trial: r.trial(), generation: r.generation(), population: bytes(r.population()), pending: r.pending() };
  },

  /** Hands a run the metrics of the generation it asked for, with the trial they were evaluated
   *  at (the kernel refuses any but the run's); the kernel files the archive, picks the best and
   *  breeds the next generation. */
  async runAdvance(id: number, evaluated: kernel.Evaluated): Promise<RunAdvance> {
    const r = run(id);
    return advanced(r, r.advance(evaluated.trial, evaluated.metrics));
  },

  /** `runAdvance` with the metrics of the generation's `pending` individuals only, in their
   *  order: the others take the outcome the run knows for their genome (the same run). */
  async runAdvancePending(id: number, evaluated: kernel.Evaluated): Promise<RunAdvance> {
    const r = run(id);
    return advanced(r, r.advancePending(evaluated.trial, evaluated.metrics));
  },

  /** "Breed from these": 1-4 favourite genomes (bytes, one after another) are the parents of
   *  the generation the run's next `runAdvance` breeds (`Evolution.pick`). At the last
   *  generation the run goes on past its end (`generations` grows by `moreGenerations()`); on a
   *  run that had ended the kernel breeds at once, and `next` is the generation to evaluate
   *  (null when the run had not ended: the next `runAdvance` breeds). */
  async runPick(id: number, favourites: Uint8Array): Promise<{ generations: number; next: RunStep | null }> {
    const r = run(id);
    const ended = r.isDone();
    r.pick(favourites);
    const next = ended ? step(r) : null;
    if (next) bytes(next.population);
    return { generations: r.generations(), next };
  },

  /** The paper's figure 4 for the run's gallery of `max` walks: the two that move most
   *  differently (indices into the gallery's order) and the kernel's SVG of them. */
  async runFigure(id: number, max: number): Promise<{ pair: number[]; svg: string }> {
    const r = run(id);
    const pair = Array.from(r.figurePair(max));
    return { pair, svg: pair.length > 0 ? r.figureSvg(max) : '' };
  },

  /** Up to `max` distinct honest, stable walks of the run's archive, fittest first. */
  async runGallery(id: number, max: number): Promise<GalleryParts> {
    const r = run(id);
    const genomes = r.galleryGenomes(max);
    const gb = kernel.genomeBytes();
    const codes: string[] = [];
    for (let i = 0; i < genomes.length / gb; i++) codes.push(kernel.encodeCode(genomes.slice(i * gb, (i + 1) * gb)));
    return { genomes, metrics: r.galleryMetrics(max), codes };
  },

  /** The run's archive as parts (what a saved run carries). */
  async runArchive(id: number): Promise<ArchiveParts> {
    const r = run(id);
    return { genomes: r.archiveGenomes(), metrics: r.archiveMetrics() };
  },

  async runFree(id: number): Promise<void> {
    runs.get(id)?.free();
    runs.delete(id);
  },

  /** Whether a genome walks at `target` in its 20 s replay (the kernel's rule). */
  async walks(genome: Uint8Array, target: number): Promise<boolean> {
    return kernel.walks(genome, target);
  },

  async replay(genome: Uint8Array, target: number, seconds: number): Promise<Float64Array> {
    return floats(kernel.replay(genome, target, seconds));
  },

  /** Frames of one genome's walk. */
  async trajectory(genome: Uint8Array, seconds: number, fps: number): Promise<Float64Array> {
    return floats(kernel.trajectory(genome, seconds, fps));
  },

  /** Everything the main view shows of one gait, from one replay length: its frames, the
   *  replay's metrics (`sanwalk replay`'s numbers at `seconds`), the kernel's landings (the
   *  footprints) and its gait cycle; and the `trialSeconds` evaluation the GA ranks it by. */
  async walk(genome: Uint8Array, target: number, seconds: number, fps: number, trialSeconds: number): Promise<ShownWalk> {
    const walk: ShownWalk = {
      frames: kernel.trajectory(genome, seconds, fps),
      replay: kernel.replay(genome, target, seconds),
      trial: kernel.replay(genome, target, trialSeconds),
      steps: kernel.steps(genome, target, seconds),
      cycle: kernel.gaitCycle(genome, target, seconds),
    };
    return Comlink.transfer(
      walk,
      [walk.frames, walk.replay, walk.trial, walk.steps, walk.cycle].map((a) => a.buffer as ArrayBuffer),
    );
  },

  /** The network of one genome's walk as the network view draws it: its frames over `seconds`
   *  at `fps` (kernel.ts `networkTrace`), its weights and its nodes' kernel names. */
  async network(genome: Uint8Array, seconds: number, fps: number): Promise<NetworkWalk> {
    const walk: NetworkWalk = { frames: kernel.networkTrace(genome, seconds, fps), frameLen: kernel.networkFrameLen(), weights: kernel.networkWeights(genome), names: kernel.networkNodeNames() };
    return Comlink.transfer(walk, [walk.frames.buffer as ArrayBuffer, walk.weights.buffer as ArrayBuffer]);
  },

  /** What became of each individual of a generation (`evaluate`'s metrics) at `target`, and how
   *  many of the next generation are its elites. */
  async population(metrics: Float64Array, target: number, size: number): Promise<{ fates: Uint8Array; elites: number }> {
    const fates = kernel.populationFates(metrics, target);
    return Comlink.transfer({ fates, elites: kernel.eliteCount(size) }, [fates.buffer as ArrayBuffer]);
  },

  async encodeCode(genome: Uint8Array): Promise<string> {
    return kernel.encodeCode(genome);
  },

  async decodeCode(code: string): Promise<Uint8Array> {
    return bytes(kernel.decodeCode(code));
  },

  async excludedReasonName(code: number): Promise<string> {
    return kernel.excludedReasonName(code);
  },

  /** One outcome's metrics as the command's metrics JSON (the kernel writes it). */
  async metricsJson(metrics: Float64Array): Promise<string> {
    return kernel.metricsJson(metrics);
  },

  // Links (share/): a link's gait is decoded (`decodeCode`) and replayed here, its picks' reach,
  // and "evolve from here".

  /** Where a link's picks (at `generations`, rising) reach in a run of `asked` generations, and
   *  which the run gets to (the kernel's rule: `kernel.picksReach`). */
  async picksReach(asked: number, generations: number[]): Promise<kernel.PicksReach> {
    return kernel.picksReach(asked, generations);
  },

  /** The step lengths (m) the kernel accepts (a link's `step` is checked against them). */
  async targetRange(): Promise<[number, number]> {
    return kernel.targetRange();
  },

  /** The replay metrics of one genome, by name (`sanwalk replay`'s numbers, its replay seconds). */
  async replayMetrics(genome: Uint8Array, target: number): Promise<kernel.GaitMetrics> {
    return kernel.metricsAt(kernel.replay(genome, target, kernel.kernelFacts().replaySeconds), 0, kernel.metricsLen(), (c) => kernel.excludedReasonName(c));
  },

  /** Generation 0 of a run seeded with `genome` (share/seeded.ts). */
  async seededPopulation(seed: number, pop: number, genome: Uint8Array): Promise<Uint8Array> {
    return bytes(seededPopulation(kernel.initialPopulation(seed, pop), genome, kernel.genomeBytes()));
  },

  // Exports (export/): every file is the kernel's, but for the .glb built with three.js here.

  /** The kernel's BVH: byte-identical to `sanwalk replay CODE --bvh`. */
  async bvh(genome: Uint8Array, fps: number, seconds: number, cycles: number): Promise<string> {
    return kernel.bvh(genome, fps, seconds, cycles);
  },

  /** The trajectory CSV, byte-identical to `sanwalk replay CODE --seconds S --trace FILE.csv`
   *  (`cycles` > 0: the BVH's loopable walk cycles instead). */
  async trajectoryCsv(genome: Uint8Array, fps: number, seconds: number, cycles: number): Promise<string> {
    return kernel.trajectoryCsv(genome, fps, seconds, cycles);
  },

  /** The gait cycle as `sanwalk replay CODE --step TARGET --seconds S --cycle FILE.csv` writes it. */
  /** One walk's gait cycle (`gaitCycle()`: hip and knee over one stride, the normal band). */
  async gaitCycle(genome: Uint8Array, target: number, seconds: number): Promise<Float64Array> {
    return floats(kernel.gaitCycle(genome, target, seconds));
  },

  /** A walk's stick-figure strip of one stride as the kernel's SVG (the paper's figure 4). */
  async stripSvg(genome: Uint8Array, target: number, figures: number, title: string): Promise<string> {
    return kernel.stripSvg(genome, target, figures, title);
  },

  async gaitCycleCsv(genome: Uint8Array, target: number, seconds: number): Promise<string> {
    return kernel.gaitCycleCsv(genome, target, seconds);
  },

  /** The walker's meshes and its walk over `seconds` at `fps` (or `cycles` walk cycles), as glTF
   *  binary. three.js is loaded with the first glTF export only. */
  async glb(genome: Uint8Array, fps: number, seconds: number, cycles: number): Promise<ArrayBuffer> {
    const { exportGlb } = await import('../../export/worker/gltf');
    const frames = cycles > 0 ? kernel.clipTrajectory(genome, fps, seconds, cycles) : kernel.trajectory(genome, seconds, fps);
    const glb = await exportGlb(frames, kernel.kernelFacts().layout);
    return Comlink.transfer(glb, [glb]);
  },
};

export type KernelApi = typeof facade;
