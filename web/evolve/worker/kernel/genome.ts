// Genomes (wasm/bindings/src/genome.rs): generation 0 of a run and a genome's link text.
import * as raw from '../../../../wasm/pkg/sanwalk_wasm.js';
import { asError } from '../../../lib/errors';
import { assertReady } from './ready';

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
  assertReady();
  try {
    return raw.decodeCode(code);
  } catch (error) {
    // wasm-bindgen may throw a plain string (JsValue); callers always get an Error.
    throw asError(error);
  }
}
