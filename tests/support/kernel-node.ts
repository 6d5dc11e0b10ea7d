// Loads the built kernel (wasm/pkg) in Node the way the browser worker does, and offers the GA
// loop's kernel over it, optionally splitting each evaluation into chunks like the worker pool.
import fs from 'node:fs';
import path from 'node:path';
import * as kernel from '../../web/evolve/worker/kernel';
import { facade, type KernelApi, type RunStart } from '../../web/evolve/worker/facade';
import { EvolutionRun, type Evaluator, type RunSettings, type GenerationResult } from '../../web/evolve/page/evolution-run';
import { chunkRanges } from '../../web/evolve/page/pool';
import type { RunPick } from '../../web/evolve/page/picks';

export const ROOT = path.resolve(import.meta.dirname, '..', '..');
export const WASM = path.join(ROOT, 'wasm', 'pkg', 'sanwalk_wasm_bg.wasm');

export function loadKernel(): typeof kernel {
  kernel.initKernelSync(fs.readFileSync(WASM));
  return kernel;
}

/** Evaluates a population in `parts` contiguous chunks at a run's `trial` and joins the metrics
 *  by index. */
export function evaluateInChunks(genomes: Uint8Array, trial: kernel.Trial, parts: number): Float64Array {
  const gb = kernel.genomeBytes();
  const ml = kernel.metricsLen();
  const count = genomes.length / gb;
  const out = new Float64Array(count * ml);
  for (const { start, size } of chunkRanges(count, parts)) {
    out.set(kernel.evaluate(genomes.slice(start * gb, (start + size) * gb), trial), start * ml);
  }
  return out;
}

/** The pool's part over the kernel in Node: each evaluation in `parts` chunks, joined by index. */
export function nodeGaKernel(parts = 1): Evaluator {
  loadKernel();
  return {
    genomeBytes: kernel.genomeBytes(),
    metricsLen: kernel.metricsLen(),
    evaluate: async (genomes, trial) => ({ metrics: evaluateInChunks(genomes, trial, parts), trial }),
  };
}

/** The service instance's part: the kernel facade on this thread (what the workers expose). */
export function nodeService(): KernelApi {
  loadKernel();
  return facade;
}

/** The page's run (the kernel's `Evolution` in the service, evaluated in `parts` chunks), in Node. */
export async function* evolveInNode(parts: number, settings: RunSettings, start?: RunStart, picks: readonly RunPick[] = []): AsyncGenerator<GenerationResult, void, void> {
  const run = await EvolutionRun.start(nodeService(), settings, start, picks);
  try {
    yield* run.generations(nodeGaKernel(parts));
  } finally {
    run.free();
  }
}
