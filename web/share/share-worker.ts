// A module worker with its own kernel instance for share links: decoding a link, replaying its
// gait (the `sanwalk replay` numbers) and building a seeded generation 0. It is apart from the
// GA's pool so that opening a link never waits behind a generation being evaluated.
import * as Comlink from 'comlink';
import wasmUrl from '../../wasm/pkg/sanwalk_wasm_bg.wasm?url';
import * as kernel from '../engine/kernel';
import { loadLink, replayMetrics, type LoadedLink } from './load';
import { seededPopulation } from './seeded';

let ready: Promise<void> | null = null;
function whenReady(): Promise<void> {
  ready ??= kernel.initKernel(new URL(wasmUrl, self.location.href));
  return ready;
}

const api = {
  async init(): Promise<number> {
    await whenReady();
    return kernel.genomeBytes();
  },

  /** Decodes a link and replays its gait at the link's step length (else `target`). */
  async load(text: string, target: number): Promise<LoadedLink> {
    await whenReady();
    return loadLink(kernel, text, target);
  },

  async replay(genome: Uint8Array, target: number): Promise<kernel.GaitMetrics> {
    await whenReady();
    return replayMetrics(kernel, genome, target);
  },

  /** Generation 0 of a run seeded with `genome` (seeded.ts). */
  async seededPopulation(seed: number, pop: number, genome: Uint8Array): Promise<Uint8Array> {
    await whenReady();
    const population = seededPopulation(kernel.initialPopulation(seed, pop), genome, kernel.genomeBytes());
    return Comlink.transfer(population, [population.buffer as ArrayBuffer]);
  },
};

export type ShareWorkerApi = typeof api;

Comlink.expose(api);
