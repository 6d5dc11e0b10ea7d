// The files a walk is exported as (wasm/bindings/src/export.rs): each written by the kernel, so
// it is byte-identical to what `sanwalk replay` writes; the .glb is built from `clipTrajectory`'s
// frames (export/worker/gltf.ts).
import * as raw from '../../../../wasm/pkg/sanwalk_wasm.js';
import { assertReady, said } from './ready';

/**
 * The BVH text of a genome's walk (byte-identical to `sanwalk replay CODE --bvh`): `cycles` > 0
 * exports that many loopable walk cycles from a left heel strike, otherwise `seconds` from the
 * start. Throws an Error saying why not.
 */
export function bvh(genome: Uint8Array, fps: number, seconds: number, cycles: number): string {
  return said(() => raw.bvh(genome, fps, seconds, cycles));
}

/** The frames an export covers: `cycles` > 0 gives the loopable walk cycles the BVH exports
 *  (from a left heel strike after 2 s), else `seconds` from the start. Throws when the gait does
 *  not walk that many cycles. */
export function clipTrajectory(genome: Uint8Array, fps: number, seconds: number, cycles: number): Float64Array {
  assertReady();
  return raw.clipTrajectory(genome, fps, seconds, cycles);
}

/** The trajectory CSV (`sanwalk replay --trace`'s bytes): `cycles` > 0 the loopable walk cycles,
 *  else `seconds` from the start, at `fps`. */
export function trajectoryCsv(genome: Uint8Array, fps: number, seconds: number, cycles: number): string {
  assertReady();
  return raw.trajectoryCsv(genome, fps, seconds, cycles);
}

/** The gait cycle as CSV: byte-identical to `sanwalk replay CODE --cycle FILE.csv`. */
export function gaitCycleCsv(genome: Uint8Array, target: number, seconds: number): string {
  assertReady();
  return raw.gaitCycleCsv(genome, target, seconds);
}

/** A stick-figure strip of one stride of the walk (the paper's figure 4) as SVG text
 *  (kernel::export::strip_svg): `figures` poses over one walk cycle, side by side. Throws an
 *  Error saying why not (a walk without a whole stride). */
export function stripSvg(genome: Uint8Array, target: number, figures: number, title: string): string {
  return said(() => raw.stripSvg(genome, target, figures, title));
}

/** One outcome's metrics as the command's metrics JSON (the kernel writes it). */
export function metricsJson(metrics: Float64Array): string {
  assertReady();
  return raw.metricsJson(metrics);
}
