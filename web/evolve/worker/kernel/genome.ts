// Genomes (wasm/bindings/src/genome.rs): generation 0 of a run, a genome's link text, and whether
// this kernel walks its body.
import * as raw from '../../../../wasm/pkg/sanwalk_wasm.js';
import { assertReady, said } from './ready';

/** Generation 0: `pop` genomes, `pop * genomeBytes()` bytes. */
export function initialPopulation(seed: number, pop: number): Uint8Array {
  assertReady();
  return raw.initialPopulation(seed, pop);
}

/** A genome's link text: base64url without padding of its codec bytes. */
export function encodeCode(genome: Uint8Array): string {
  assertReady();
  return raw.encodeCode(genome);
}

/** Genome bytes from link text; throws an Error saying what is wrong. */
export function decodeCode(code: string): Uint8Array {
  // wasm-bindgen may throw a plain string (JsValue); callers always get an Error.
  return said(() => raw.decodeCode(code));
}

/** Whether this kernel walks the genome's body: the whole kernel every body, the replay kernel
 *  the paper's (it is built without the body with feet). */
export function walksHere(genome: Uint8Array): boolean {
  return said(() => raw.walksHere(genome));
}
