//! A generation seen as a population (kernel::population): what became of each individual, and
//! how many lead the next generation.

use kernel::ga::Operators;
use wasm_bindgen::prelude::*;

/// What became of each individual of a generation in its trial (kernel::population::fate):
/// one code each, `fateName(code)` its name (0 walks, 1 not yet a walk, 2 fell, 3 knee
/// buckled, 4 foot in the ground, 5 broke the simulation). `metrics` is `Trial.evaluate`'s.
#[wasm_bindgen(js_name = populationFates)]
pub fn population_fates(metrics: &[f64], target: f64) -> Result<Vec<u8>, JsError> {
    let fates = kernel::population::fates(metrics, target).ok_or_else(|| JsError::new("metrics are not outcomes"))?;
    Ok(fates.iter().map(|&f| f as u8).collect())
}

/// The name of a fate code (`populationFates`).
#[wasm_bindgen(js_name = fateName)]
pub fn fate_name(code: u32) -> String {
    kernel::population::Fate::ALL.get(code as usize).map_or("unknown", |f| f.name()).to_string()
}

/// How many of a generation of `size` are elites, carried over unchanged as the first
/// individuals of the next generation (with the default operators, as the page's runs).
#[wasm_bindgen(js_name = eliteCount)]
pub fn elite_count(size: usize) -> usize {
    kernel::population::elite_count(size, &Operators::default())
}
