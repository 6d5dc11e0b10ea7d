// A generation seen as a population (wasm/bindings/src/population.rs): each individual's fate
// and how many lead the next generation.
import * as raw from '../../../../wasm/pkg/sanwalk_wasm.js';
import { assertReady } from './ready';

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
