//! The run's trial (kernel::trial): what every genome of a run is evaluated at, made and checked
//! once. A worker that evaluates a run's generations makes its `Trial` once from the run's
//! numbers and evaluates every chunk in it.

use crate::genome;
#[cfg(feature = "evolve")]
use crate::{genomes, js};
use kernel::eval;
#[cfg(feature = "evolve")]
use kernel::{eval::Style, METRICS_LEN};
use wasm_bindgen::prelude::*;

/// A run's trial (kernel::trial::Trial): the asked step length (m), each evaluation's simulated
/// seconds, and the style targets `cadence` (steps/min) and `kneeLift` (degrees), absent where
/// not asked (`sanwalk evolve --step --cadence --knee-lift`). Checked when made.
#[cfg(feature = "evolve")]
#[wasm_bindgen]
pub struct Trial {
    pub(crate) inner: kernel::trial::Trial,
}

#[cfg(feature = "evolve")]
#[wasm_bindgen]
impl Trial {
    #[wasm_bindgen(constructor)]
    pub fn new(target: f64, seconds: f64, cadence: Option<f64>, knee_lift: Option<f64>) -> Result<Trial, JsError> {
        let inner = kernel::trial::Trial::new(target, seconds, Style { cadence, knee_lift }).map_err(js)?;
        Ok(Trial { inner })
    }

    /// The asked step length (m).
    #[wasm_bindgen(getter)]
    pub fn target(&self) -> f64 {
        self.inner.target()
    }

    /// Simulated seconds of each evaluation.
    #[wasm_bindgen(getter)]
    pub fn seconds(&self) -> f64 {
        self.inner.seconds()
    }

    /// The asked cadence (steps/min), absent if not asked.
    #[wasm_bindgen(getter)]
    pub fn cadence(&self) -> Option<f64> {
        self.inner.style().cadence
    }

    /// The asked swing knee peak (degrees), absent if not asked.
    #[wasm_bindgen(getter, js_name = kneeLift)]
    pub fn knee_lift(&self) -> Option<f64> {
        self.inner.style().knee_lift
    }

    /// Metrics of each genome of `population` in this trial, `metricsLen()` f64s each, in order.
    pub fn evaluate(&self, population: &[u8]) -> Result<Vec<f64>, JsError> {
        let population = genomes(population)?;
        let mut out = Vec::with_capacity(population.len() * METRICS_LEN);
        for g in &population {
            out.extend_from_slice(&self.inner.evaluate(g).to_array());
        }
        Ok(out)
    }
}

#[cfg(feature = "evolve")]
impl Trial {
    pub(crate) fn from_kernel(inner: kernel::trial::Trial) -> Trial {
        Trial { inner }
    }
}

/// Whether a genome walks at `target`: its 20 s replay is not excluded, takes at least 15
/// steps, its mean step length is within 5% of the target, and it makes no faulty landing
/// after the start (kernel::eval::Outcome::walks).
#[wasm_bindgen]
pub fn walks(bytes: &[u8], target: f64) -> Result<bool, JsError> {
    if let Some(message) = eval::check_target(target) {
        return Err(JsError::new(&message));
    }
    Ok(kernel::trial::walks(&genome(bytes)?, target))
}
