//! Genomes (kernel::genome, kernel::ga): generation 0 of a run and a genome's link text.

use crate::{genome, js, to_bytes};
use kernel::ga;
use kernel::genome::Genome;
use wasm_bindgen::prelude::*;

/// Generation 0: `pop` genomes, `pop * genomeBytes()` bytes.
#[wasm_bindgen(js_name = initialPopulation)]
pub fn initial_population(seed: u32, pop: u32) -> Vec<u8> {
    to_bytes(&ga::initial_population(seed as u64, pop as usize))
}

/// A genome's link text: base64url without padding of its codec bytes.
#[wasm_bindgen(js_name = encodeCode)]
pub fn encode_code(bytes: &[u8]) -> Result<String, JsError> {
    Ok(genome(bytes)?.to_code())
}

/// Genome bytes from link text, or why not.
#[wasm_bindgen(js_name = decodeCode)]
pub fn decode_code(code: &str) -> Result<Vec<u8>, JsError> {
    let g = Genome::from_code(code).map_err(js)?;
    Ok(g.to_bytes().to_vec())
}
