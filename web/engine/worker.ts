// A module Web Worker holding one wasm kernel instance for its whole life (the wasm is
// instantiated once, not per call). Its API is a typed object exposed with comlink; the page
// wraps it with `WorkerApi`. Results are transferred back, never copied or shared.
import * as Comlink from 'comlink';
import wasmUrl from '../../wasm/pkg/sanwalk_wasm_bg.wasm?url';
import * as kernel from './kernel';

let ready: Promise<void> | null = null;

function whenReady(): Promise<void> {
  ready ??= kernel.initKernel(new URL(wasmUrl, self.location.href));
  return ready;
}

function transferBytes(value: Uint8Array): Uint8Array {
  return Comlink.transfer(value, [value.buffer as ArrayBuffer]);
}

function transferFloats(value: Float64Array): Float64Array {
  return Comlink.transfer(value, [value.buffer as ArrayBuffer]);
}

const api = {
  /** Loads the kernel; returns the sizes the page needs to slice populations. */
  async init(): Promise<{ genomeBytes: number; metricsLen: number; traceColumns: number; metricNames: string[]; targetRange: [number, number] }> {
    await whenReady();
    return {
      genomeBytes: kernel.genomeBytes(),
      metricsLen: kernel.metricsLen(),
      traceColumns: kernel.traceColumns(),
      metricNames: [...kernel.metricNamesInOrder()],
      targetRange: kernel.targetRange(),
    };
  },

  async initialPopulation(seed: number, pop: number): Promise<Uint8Array> {
    await whenReady();
    return transferBytes(kernel.initialPopulation(seed, pop));
  },

  /** Metrics of a contiguous chunk of a population. */
  async evaluate(genomes: Uint8Array, target: number, seconds: number): Promise<Float64Array> {
    await whenReady();
    return transferFloats(kernel.evaluate(genomes, target, seconds));
  },

  async nextPopulation(seed: number, generation: number, genomes: Uint8Array, fitness: Float64Array): Promise<Uint8Array> {
    await whenReady();
    return transferBytes(kernel.nextPopulation(seed, generation, genomes, fitness));
  },

  async bestIndex(fitness: Float64Array): Promise<number> {
    await whenReady();
    return kernel.bestIndex(fitness);
  },

  async pickWalker(genomes: Uint8Array, fitness: Float64Array, target: number, candidates: number): Promise<number> {
    await whenReady();
    return kernel.pickWalker(genomes, fitness, target, candidates);
  },

  /** Frames of one genome's walk, for the view. */
  async trajectory(genome: Uint8Array, seconds: number, fps: number): Promise<Float64Array> {
    await whenReady();
    return transferFloats(kernel.trajectory(genome, seconds, fps));
  },

  /** Everything the main view shows of one gait, from one replay length: its frames, the
   *  replay's metrics (`sanwalk replay`'s numbers at `seconds`), the kernel's landings (the
   *  footprints) and its gait cycle; and the `trialSeconds` evaluation the GA ranks it by. */
  async walk(genome: Uint8Array, target: number, seconds: number, fps: number, trialSeconds: number): Promise<ShownWalk> {
    await whenReady();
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

  async encodeCode(genome: Uint8Array): Promise<string> {
    await whenReady();
    return kernel.encodeCode(genome);
  },

  async decodeCode(code: string): Promise<Uint8Array> {
    await whenReady();
    return transferBytes(kernel.decodeCode(code));
  },

  async excludedReasonName(code: number): Promise<string> {
    await whenReady();
    return kernel.excludedReasonName(code);
  },
};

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

export type WorkerApi = typeof api;

Comlink.expose(api);
