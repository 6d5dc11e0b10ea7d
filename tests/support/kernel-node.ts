// Loads the built kernel (wasm/pkg) in Node the way the browser worker does, and offers the GA
// loop's kernel over it, optionally splitting each evaluation into chunks like the worker pool.
import fs from 'node:fs';
import path from 'node:path';
import * as kernel from '../../web/engine/kernel';
import type { GaKernel } from '../../web/engine/ga';
import { chunkRanges } from '../../web/engine/pool';

export const ROOT = path.resolve(import.meta.dirname, '..', '..');
export const WASM = path.join(ROOT, 'wasm', 'pkg', 'sanwalk_wasm_bg.wasm');

export function loadKernel(): typeof kernel {
  kernel.initKernelSync(fs.readFileSync(WASM));
  return kernel;
}

/** Evaluates a population in `parts` contiguous chunks and joins the metrics by index. */
export function evaluateInChunks(genomes: Uint8Array, target: number, seconds: number, parts: number): Float64Array {
  const gb = kernel.genomeBytes();
  const ml = kernel.metricsLen();
  const count = genomes.length / gb;
  const out = new Float64Array(count * ml);
  for (const { start, size } of chunkRanges(count, parts)) {
    out.set(kernel.evaluate(genomes.slice(start * gb, (start + size) * gb), target, seconds), start * ml);
  }
  return out;
}

export function nodeGaKernel(parts = 1): GaKernel {
  loadKernel();
  return {
    genomeBytes: kernel.genomeBytes(),
    metricsLen: kernel.metricsLen(),
    initialPopulation: async (seed, pop) => kernel.initialPopulation(seed, pop),
    evaluate: async (genomes, target, seconds) => evaluateInChunks(genomes, target, seconds, parts),
    nextPopulation: async (seed, generation, genomes, fitness) => kernel.nextPopulation(seed, generation, genomes, fitness),
    bestIndex: async (fitness) => kernel.bestIndex(fitness),
    pickWalker: async (genomes, fitness, target, candidates) => kernel.pickWalker(genomes, fitness, target, candidates),
  };
}
