//! The files a walk is exported as (kernel::export): BVH, the trajectory and gait-cycle CSVs,
//! the stick-figure strip, the metrics JSON, and the frames the glTF export animates. The replay
//! kernel (no `evolve` feature) keeps only the strip: the first screen shows it.

use crate::{genome, js, walk_at};
use kernel::eval;
#[cfg(feature = "evolve")]
use kernel::{
    eval::{Outcome, Settings},
    export::Length,
    genome::Genome,
};
use wasm_bindgen::prelude::*;

/// An export's genome, settings and length: `cycles` > 0 walk cycles, else `seconds` from the
/// start (kernel::export::Length).
#[cfg(feature = "evolve")]
fn export_of(bytes: &[u8], seconds: f64, cycles: u32) -> Result<(Genome, Settings, Length), JsError> {
    let g = genome(bytes)?;
    let settings = Settings::new(0.5, seconds.max(0.1));
    let length = if cycles > 0 { Length::Cycles(cycles) } else { Length::Seconds(seconds) };
    Ok((g, settings, length))
}

/// The BVH text of a genome's walk: `cycles` > 0 exports that many loopable walk cycles,
/// otherwise `seconds` from the start (see kernel::export for the conventions).
#[cfg(feature = "evolve")]
#[wasm_bindgen]
pub fn bvh(bytes: &[u8], fps: u32, seconds: f64, cycles: u32) -> Result<String, JsError> {
    let (g, settings, length) = export_of(bytes, seconds, cycles)?;
    kernel::export::bvh(&g, &settings, fps, length).map_err(js)
}

/// The frames an export covers, `traceColumns()` each: with `cycles` > 0 the loopable walk
/// cycles the BVH exports (from a left heel strike after 2 s), else `seconds` from the start.
#[cfg(feature = "evolve")]
#[wasm_bindgen(js_name = clipTrajectory)]
pub fn clip_trajectory(bytes: &[u8], fps: u32, seconds: f64, cycles: u32) -> Result<Vec<f64>, JsError> {
    let (g, settings, length) = export_of(bytes, seconds, cycles)?;
    let frames = kernel::export::clip(&g, &settings, fps, length).map_err(js)?;
    Ok(frames.iter().flat_map(|f| f.to_array()).collect())
}

/// The trajectory CSV of `clipTrajectory`'s frames (kernel::export::trajectory_csv): the
/// same bytes as `sanwalk replay --trace` for the same frames.
#[cfg(feature = "evolve")]
#[wasm_bindgen(js_name = trajectoryCsv)]
pub fn trajectory_csv(bytes: &[u8], fps: u32, seconds: f64, cycles: u32) -> Result<String, JsError> {
    let (g, settings, length) = export_of(bytes, seconds, cycles)?;
    let frames = kernel::export::clip(&g, &settings, fps, length).map_err(js)?;
    Ok(kernel::export::trajectory_csv(&frames))
}

/// The gait cycle as CSV (the `replay --cycle` file): kernel::gait::Cycle::to_csv.
#[cfg(feature = "evolve")]
#[wasm_bindgen(js_name = gaitCycleCsv)]
pub fn gait_cycle_csv(bytes: &[u8], target: f64, seconds: f64) -> Result<String, JsError> {
    let settings = walk_at(target, seconds)?;
    Ok(eval::gait_cycle(&genome(bytes)?, &settings).0.to_csv())
}

/// A stick-figure strip of one stride of the walk (the paper's figure 4), as SVG text
/// (kernel::export::strip_svg): `figures` poses over one walk cycle, side by side.
#[wasm_bindgen(js_name = stripSvg)]
pub fn strip_svg(bytes: &[u8], target: f64, figures: usize, title: &str) -> Result<String, JsError> {
    let settings = walk_at(target, eval::REPLAY_SECONDS)?;
    kernel::export::strip_svg(&genome(bytes)?, &settings, figures, title).map_err(js)
}

/// One outcome's metrics (`metricsLen()` f64s) as the command's metrics JSON
/// (kernel::eval::metrics_json): what a saved gait's export writes.
#[cfg(feature = "evolve")]
#[wasm_bindgen(js_name = metricsJson)]
pub fn metrics_json(metrics: &[f64]) -> Result<String, JsError> {
    let o = Outcome::from_array(metrics).ok_or_else(|| JsError::new("metrics are not an outcome"))?;
    Ok(eval::metrics_json(&o))
}
