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
  async init(): Promise<{ genomeBytes: number; metricsLen: number; traceColumns: number }> {
    await whenReady();
    return { genomeBytes: kernel.genomeBytes(), metricsLen: kernel.metricsLen(), traceColumns: kernel.traceColumns() };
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

  /** Frames of one genome's walk, for the view. */
  async trajectory(genome: Uint8Array, seconds: number, fps: number): Promise<Float64Array> {
    await whenReady();
    return transferFloats(kernel.trajectory(genome, seconds, fps));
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

export type WorkerApi = typeof api;

Comlink.expose(api);
