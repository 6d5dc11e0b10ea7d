//! Genomes (kernel::genome, kernel::ga): generation 0 of a run, a genome's link text, and
//! whether this kernel walks its body.

#[cfg(feature = "evolve")]
use crate::to_bytes;
use crate::{genome, js};
#[cfg(feature = "evolve")]
use kernel::ga;
use kernel::genome::Genome;
use wasm_bindgen::prelude::*;

/// Generation 0: `pop` genomes, `pop * genomeBytes()` bytes.
#[cfg(feature = "evolve")]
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

/// Whether this kernel walks the genome's body: the whole kernel every body, the replay kernel
/// (built without the body with feet) the paper's. The page asks the whole kernel otherwise.
#[wasm_bindgen(js_name = walksHere)]
pub fn walks_here(bytes: &[u8]) -> Result<bool, JsError> {
    let g = genome(bytes)?;
    Ok(cfg!(feature = "evolve") || g.body == kernel::BodyKind::Paper)
}
