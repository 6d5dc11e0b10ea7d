//! The WASM boundary: flat, primitive things only (byte and float arrays, numbers), as the
//! contract in docs/interface.md says. All behaviour lives in the kernel.

use kernel::eval::{self, Settings};
use kernel::ga::{self, Operators};
use kernel::genome::{Genome, GENOME_BYTES};
use kernel::{Exclusion, METRICS_LEN};
use wasm_bindgen::prelude::*;

fn genomes(bytes: &[u8]) -> Result<Vec<Genome>, JsError> {
    if !bytes.len().is_multiple_of(GENOME_BYTES) {
        return Err(JsError::new(&format!(
            "a population must be a whole number of {GENOME_BYTES}-byte genomes, got {} bytes",
            bytes.len()
        )));
    }
    bytes
        .chunks(GENOME_BYTES)
        .enumerate()
        .map(|(i, b)| Genome::from_bytes(b).map_err(|e| JsError::new(&format!("genome {i}: {e}"))))
        .collect()
}

fn to_bytes(population: &[Genome]) -> Vec<u8> {
    let mut out = vec![0u8; population.len() * GENOME_BYTES];
    for (g, chunk) in population.iter().zip(out.chunks_mut(GENOME_BYTES)) {
        g.write_bytes(chunk);
    }
    out
}

fn check_target(target: f64, seconds: f64) -> Result<Settings, JsError> {
    if !(0.05..=2.0).contains(&target) {
        return Err(JsError::new(&format!(
            "step length {target} m is outside 0.05-2 m"
        )));
    }
    if !(seconds > 0.0 && seconds <= 600.0) {
        return Err(JsError::new(&format!(
            "simulated time {seconds} s is outside 0-600 s"
        )));
    }
    Ok(Settings::new(target, seconds))
}

#[wasm_bindgen(js_name = genomeBytes)]
pub fn genome_bytes() -> usize {
    GENOME_BYTES
}

#[wasm_bindgen(js_name = metricsLen)]
pub fn metrics_len() -> usize {
    METRICS_LEN
}

#[wasm_bindgen(js_name = traceColumns)]
pub fn trace_columns() -> usize {
    kernel::Frame::COLUMNS.len()
}

#[wasm_bindgen(js_name = initialPopulation)]
pub fn initial_population(seed: u32, pop: u32) -> Vec<u8> {
    to_bytes(&ga::initial_population(seed as u64, pop as usize))
}

/// Metrics of each genome, `metricsLen()` f64s each.
#[wasm_bindgen]
pub fn evaluate(population: &[u8], target: f64, seconds: f64) -> Result<Vec<f64>, JsError> {
    let settings = check_target(target, seconds)?;
    let population = genomes(population)?;
    let mut out = Vec::with_capacity(population.len() * METRICS_LEN);
    for g in &population {
        out.extend_from_slice(&eval::evaluate(g, &settings).to_array());
    }
    Ok(out)
}

#[wasm_bindgen(js_name = nextPopulation)]
pub fn next_population(
    seed: u32,
    generation: u32,
    population: &[u8],
    fitness: &[f64],
) -> Result<Vec<u8>, JsError> {
    let population = genomes(population)?;
    if population.len() != fitness.len() {
        return Err(JsError::new(&format!(
            "{} genomes but {} fitness values",
            population.len(),
            fitness.len()
        )));
    }
    let next = ga::next_generation(
        seed as u64,
        generation as u64,
        &population,
        fitness,
        &Operators::default(),
    );
    Ok(to_bytes(&next))
}

#[wasm_bindgen(js_name = bestIndex)]
pub fn best_index(fitness: &[f64]) -> i32 {
    ga::best_index(fitness).map_or(-1, |i| i as i32)
}

/// Metrics of one genome over `seconds` (the `replay` command's numbers).
#[wasm_bindgen]
pub fn replay(genome: &[u8], target: f64, seconds: f64) -> Result<Vec<f64>, JsError> {
    let settings = check_target(target, seconds)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(eval::evaluate(&g, &settings).to_array().to_vec())
}

/// Frames at `fps`, `traceColumns()` f64s each, in the `replay --trace` column order.
#[wasm_bindgen]
pub fn trajectory(genome: &[u8], seconds: f64, fps: u32) -> Result<Vec<f64>, JsError> {
    let settings = check_target(0.5, seconds)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    let (frames, _) = eval::trajectory(&g, &settings, fps).map_err(|e| JsError::new(&e))?;
    Ok(frames.iter().flat_map(|f| f.to_array()).collect())
}

#[wasm_bindgen(js_name = encodeCode)]
pub fn encode_code(genome: &[u8]) -> Result<String, JsError> {
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(g.to_code())
}

#[wasm_bindgen(js_name = decodeCode)]
pub fn decode_code(code: &str) -> Result<Vec<u8>, JsError> {
    let g = Genome::from_code(code).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(g.to_bytes().to_vec())
}

#[wasm_bindgen(js_name = excludedReasonName)]
pub fn excluded_reason_name(code: u32) -> String {
    Exclusion::from_code(code)
        .map_or("unknown", |e| e.name())
        .to_string()
}
