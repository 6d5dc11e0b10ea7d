//! One walk seen (kernel::eval, gait, network, network_trace): its metrics, frames, landings,
//! gait cycle and network, over any number of simulated seconds.

use crate::{genome, js, walk_at};
use kernel::eval;
use wasm_bindgen::prelude::*;

/// Metrics of one genome over `seconds` (the `replay` command's numbers).
#[wasm_bindgen]
pub fn replay(bytes: &[u8], target: f64, seconds: f64) -> Result<Vec<f64>, JsError> {
    let settings = walk_at(target, seconds)?;
    Ok(eval::evaluate(&genome(bytes)?, &settings).to_array().to_vec())
}

/// Frames at `fps`, `traceColumns()` f64s each, in the `replay --trace` column order.
#[wasm_bindgen]
pub fn trajectory(bytes: &[u8], seconds: f64, fps: u32) -> Result<Vec<f64>, JsError> {
    // The step length only scores a walk; the frames never read it.
    let settings = walk_at(eval::TARGET_MIN, seconds)?;
    let (frames, _) = eval::trajectory(&genome(bytes)?, &settings, fps).map_err(js)?;
    Ok(frames.iter().flat_map(|f| f.to_array()).collect())
}

/// The landings a viewer sees: 5 f64s each, (time s, side 0 = left / 1 = right, x of the
/// landed foot m, forward distance from the stance foot m, kind: `landingName(kind)`, 0 is a
/// step). Footprints come from these; replants (double-support chatter) are left out.
#[wasm_bindgen]
pub fn steps(bytes: &[u8], target: f64, seconds: f64) -> Result<Vec<f64>, JsError> {
    let settings = walk_at(target, seconds)?;
    let (strikes, _) = eval::steps(&genome(bytes)?, &settings);
    Ok(strikes.iter().flat_map(|s| [s.time, s.side as u32 as f64, s.at[0], s.length, s.kind as u32 as f64]).collect())
}

/// A walk's gait cycle over `seconds`: [points, stance share, band half-width (degrees),
/// hip_l, knee_l, hip_r, knee_r, normal hip, normal knee, people's toe-off, ankle_l, ankle_r,
/// normal ankle] with `points` values for each curve (degrees at 0, 100/points, ... % of the
/// stride from heel strike, people's on the same clock), NaN for a leg without a stride. See
/// kernel::cycle::Cycle.
#[wasm_bindgen(js_name = gaitCycle)]
pub fn gait_cycle(bytes: &[u8], target: f64, seconds: f64) -> Result<Vec<f64>, JsError> {
    let settings = walk_at(target, seconds)?;
    Ok(eval::gait_cycle(&genome(bytes)?, &settings).0.to_flat())
}

/// The network seen working: frames at `fps` over `seconds`, at the `trajectory` frames' times,
/// `networkFrameLen()` f64s each: time, stance (0 left, 1 right), the 20 node outputs as one
/// word (bit s for node s, `networkNodeNames()` order), and the hip_l, knee_l, hip_r, knee_r
/// actuator target angles (rad). The same frames as `sanwalk replay --network`.
#[wasm_bindgen(js_name = networkTrace)]
pub fn network_trace(bytes: &[u8], seconds: f64, fps: u32) -> Result<Vec<f64>, JsError> {
    // The step length only scores a walk; the frames never read it.
    let settings = walk_at(eval::TARGET_MIN, seconds)?;
    let (frames, _) = kernel::network_trace::network_frames(&genome(bytes)?, &settings, fps).map_err(js)?;
    Ok(frames.iter().flat_map(|f| f.to_array()).collect())
}

/// The genome's full 20 x 12 weight matrix, mirror expanded (kernel::network::expand_weights):
/// `weights[source * 12 + target]`, sources in node numbering, targets the 12 hidden and actuator
/// nodes (left leg's 6, then the right's: hidden 1-4, hip actuator, knee actuator).
#[wasm_bindgen(js_name = networkWeights)]
pub fn network_weights(bytes: &[u8]) -> Result<Vec<i32>, JsError> {
    Ok(kernel::network::expand_weights(&genome(bytes)?).iter().flat_map(|c| c.iter().copied()).collect())
}
