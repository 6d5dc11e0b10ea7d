// One walk seen (wasm/bindings/src/replay.rs): its metrics, frames, landings, gait cycle and
// network over any number of simulated seconds, as `sanwalk replay` gives them.
import * as raw from '../../../../wasm/pkg/sanwalk_wasm.js';
import { assertReady } from './ready';

/** Metrics of one genome (the `replay` command's numbers). */
export function replay(genome: Uint8Array, target: number, seconds: number): Float64Array {
  assertReady();
  return raw.replay(genome, target, seconds);
}

/** Frames of one walk, `traceColumns()` f64s each (see `Trace`). */
export function trajectory(genome: Uint8Array, seconds: number, fps: number): Float64Array {
  assertReady();
  return raw.trajectory(genome, seconds, fps);
}

/** Landings of one walk, `STEP_COLUMNS` f64s each: steps and faults (stumble, scuff, stutter),
 *  never replants (see `landingsOf`). */
export function steps(genome: Uint8Array, target: number, seconds: number): Float64Array {
  assertReady();
  return raw.steps(genome, target, seconds);
}

/** The gait cycle (see `parseGaitCycle`): hip and knee angles over one stride, both legs, and
 *  the normal reference. */
export function gaitCycle(genome: Uint8Array, target: number, seconds: number): Float64Array {
  assertReady();
  return raw.gaitCycle(genome, target, seconds);
}

/** The network seen working over one walk (kernel::network_trace), at the trajectory's frame
 *  times: per frame `networkFrameLen()` numbers, [time, stance (0 left, 1 right), the 20 node
 *  outputs as one word (bit s for node s), hip_l, knee_l, hip_r, knee_r target angles (rad)];
 *  the same frames as `sanwalk replay --network`. */
export function networkTrace(genome: Uint8Array, seconds: number, fps: number): Float64Array {
  assertReady();
  return raw.networkTrace(genome, seconds, fps);
}

/** The mirror-expanded weights, `weights[source * 12 + target]` (kernel::network::expand_weights). */
export function networkWeights(genome: Uint8Array): Int32Array {
  assertReady();
  return raw.networkWeights(genome);
}
