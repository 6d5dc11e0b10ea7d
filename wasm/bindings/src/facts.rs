//! What the kernel says of itself (kernel::eval's, gait's, sim's, run's and export's constants
//! and names): read once where a kernel starts (`kernelFacts()` in web/lib/kernel-facts.ts).

use kernel::eval;
use kernel::genome::GENOME_BYTES;
use kernel::{Exclusion, METRICS_LEN};
use wasm_bindgen::prelude::*;

/// The step lengths a walk may be asked for, [min, max] m (one rule with the command).
#[wasm_bindgen(js_name = targetRange)]
pub fn target_range() -> Vec<f64> {
    vec![eval::TARGET_MIN, eval::TARGET_MAX]
}

/// The style targets a walk may be asked for: [cadence min, cadence max] steps/min, then
/// [knee lift min, knee lift max] degrees (kernel::eval::CADENCE_RANGE, KNEE_LIFT_RANGE; one
/// rule with `sanwalk evolve --cadence --knee-lift`).
#[wasm_bindgen(js_name = styleRanges)]
pub fn style_ranges() -> Vec<f64> {
    let [c0, c1] = eval::CADENCE_RANGE;
    let [k0, k1] = eval::KNEE_LIFT_RANGE;
    vec![c0, c1, k0, k1]
}

/// The paper's five step lengths (m), our reading.
#[wasm_bindgen(js_name = paperSteps)]
pub fn paper_steps() -> Vec<f64> {
    eval::PAPER_STEPS.to_vec()
}

/// Simulated seconds of one evaluation during evolution.
#[wasm_bindgen(js_name = evaluationSeconds)]
pub fn evaluation_seconds() -> f64 {
    eval::EVALUATION_SECONDS
}

/// Physics steps per simulated second (kernel::sim::DEFAULT_RATE_HZ, the GA's and the replay's).
#[wasm_bindgen(js_name = rateHz)]
pub fn rate_hz() -> u32 {
    kernel::sim::DEFAULT_RATE_HZ
}

/// Above this cadence (steps per minute) a walk is a hurried shuffle (kernel::eval::HURRIED_CADENCE).
#[wasm_bindgen(js_name = hurriedCadence)]
pub fn hurried_cadence() -> f64 {
    eval::HURRIED_CADENCE
}

/// The fitness's tempo without an asked cadence (steps per minute, kernel::eval::NATURAL_CADENCE)
/// and how far from it (relative, kernel::eval::TEMPO_BAND) a walk is still at a human tempo.
#[wasm_bindgen(js_name = humanTempo)]
pub fn human_tempo() -> Vec<f64> {
    vec![eval::NATURAL_CADENCE, eval::TEMPO_BAND]
}

/// Simulated seconds of the replay every shown number comes from.
#[wasm_bindgen(js_name = replaySeconds)]
pub fn replay_seconds() -> f64 {
    eval::REPLAY_SECONDS
}

/// The start (s): faults before it do not count, and the step length and cadence are measured
/// over the steps after it (kernel::gait::SETTLE_SECONDS).
#[wasm_bindgen(js_name = settleSeconds)]
pub fn settle_seconds() -> f64 {
    kernel::gait::SETTLE_SECONDS
}

/// Simulated seconds of the stability check.
#[wasm_bindgen(js_name = stableSeconds)]
pub fn stable_seconds() -> f64 {
    eval::STABLE_SECONDS
}

#[wasm_bindgen(js_name = genomeBytes)]
pub fn genome_bytes() -> usize {
    GENOME_BYTES
}

#[wasm_bindgen(js_name = metricsLen)]
pub fn metrics_len() -> usize {
    METRICS_LEN
}

/// The name of each of an outcome's `metricsLen()` numbers, in order (the CLI's JSON keys).
#[wasm_bindgen(js_name = metricNames)]
pub fn metric_names() -> Vec<String> {
    kernel::METRIC_NAMES.iter().map(|s| s.to_string()).collect()
}

#[wasm_bindgen(js_name = traceColumns)]
pub fn trace_columns() -> usize {
    kernel::Frame::COLUMNS.len()
}

/// The names of a trajectory frame's `traceColumns()` numbers, in order (kernel::Frame::COLUMNS).
#[wasm_bindgen(js_name = traceColumnNames)]
pub fn trace_column_names() -> Vec<String> {
    kernel::Frame::COLUMNS.iter().map(|s| s.to_string()).collect()
}

/// How many exclusion codes there are (0 is "none"); `excludedReasonName(code)` names each.
#[wasm_bindgen(js_name = exclusionCount)]
pub fn exclusion_count() -> u32 {
    Exclusion::ALL.len() as u32
}

#[wasm_bindgen(js_name = excludedReasonName)]
pub fn excluded_reason_name(code: u32) -> String {
    Exclusion::from_code(code).map_or("unknown", |e| e.name()).to_string()
}

/// The name of a landing kind ("step", "stumble", "scuff", "stutter", "replant").
#[wasm_bindgen(js_name = landingName)]
pub fn landing_name(kind: u32) -> String {
    kernel::sim::Landing::from_code(kind).map_or("unknown", |k| k.name()).to_string()
}

/// The body the view draws, from the kernel's model: [thigh length, shin length, hip joints'
/// half distance (the skeleton's, the planar model has none), visual toe] in metres, then the
/// pelvis-with-upper-body mass, thigh and shin masses in kg.
#[wasm_bindgen(js_name = bodyDimensions)]
pub fn body_dimensions() -> Vec<f64> {
    let b = kernel::Body::default();
    vec![
        b.thigh.length,
        b.shin.length,
        kernel::export::HIP_HALF_WIDTH,
        kernel::export::TOE,
        b.pelvis_mass,
        b.thigh.mass,
        b.shin.mass,
    ]
}

/// How many favourites a person may pick at once (`Evolution.pick`, `--picks`).
#[wasm_bindgen(js_name = maxPicks)]
pub fn max_picks() -> usize {
    kernel::run::MAX_PICKS
}

/// How many generations a run goes on for when the person breeds from picks at its end.
#[wasm_bindgen(js_name = moreGenerations)]
pub fn more_generations() -> u32 {
    kernel::run::MORE_GENERATIONS as u32
}

/// Numbers per frame of `networkTrace`.
#[wasm_bindgen(js_name = networkFrameLen)]
pub fn network_frame_len() -> usize {
    kernel::network_trace::FRAME_LEN
}

/// The 20 nodes' names in the network's numbering (the `--network` CSV's node columns).
#[wasm_bindgen(js_name = networkNodeNames)]
pub fn network_node_names() -> Vec<String> {
    kernel::network_trace::NODE_NAMES.iter().map(|s| s.to_string()).collect()
}
