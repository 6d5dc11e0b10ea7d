//! The WASM boundary, one file per kernel module it speaks for: `facts` (the kernel's constants
//! and names), `genome` (generation 0 and the genome's link text), `trial` (the run's `Trial`,
//! made and checked once, and what a generation is evaluated at), `population` (each
//! individual's fate), `replay` (one walk seen: its metrics, frames, landings, gait cycle and
//! network), `export` (the files) and `run` (`Evolution`, a run a generation at a time). Typed
//! handles (`Trial`, `RunConfig`, `Evolution`) and named results (`Generation`, `PicksReach`)
//! cross it; the bulk data is flat byte and float arrays, as docs/interface.md says. All
//! behaviour lives in the kernel. `web/evolve/worker/kernel/` mirrors these files. Built without
//! the `evolve` feature, the same files make the replay kernel: no `run`, no `population`, no
//! run's `Trial` and no export files, the rest as here (Cargo.toml says why).

mod export;
mod facts;
mod genome;
#[cfg(feature = "evolve")]
mod population;
mod replay;
#[cfg(feature = "evolve")]
mod run;
mod trial;

use kernel::eval::{Settings, Style};
use kernel::genome::Genome;
#[cfg(feature = "evolve")]
use kernel::genome::GENOME_BYTES;
use wasm_bindgen::prelude::*;

/// The message of the last kernel panic: a panic ends in a trap ("RuntimeError: unreachable"),
/// so the hook keeps its text for `lastPanic()` and the page can say what went wrong.
static LAST_PANIC: std::sync::Mutex<String> = std::sync::Mutex::new(String::new());

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console)]
    fn error(message: &str);
}

/// Installed when the module starts: panics are recorded and logged, not lost in the trap.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        let message = format!("the sanwalk kernel failed: {info}");
        error(&message);
        if let Ok(mut last) = LAST_PANIC.lock() {
            *last = message;
        }
    }));
}

/// The last kernel panic's message ("" if none): read it after a call trapped.
#[wasm_bindgen(js_name = lastPanic)]
pub fn last_panic() -> String {
    LAST_PANIC.lock().map(|m| m.clone()).unwrap_or_default()
}

/// A kernel error as the JavaScript error it becomes.
fn js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// One genome from its codec bytes.
fn genome(bytes: &[u8]) -> Result<Genome, JsError> {
    Genome::from_bytes(bytes).map_err(js)
}

/// A population from its genomes' bytes, one after another.
#[cfg(feature = "evolve")]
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

#[cfg(feature = "evolve")]
fn to_bytes(population: &[Genome]) -> Vec<u8> {
    let mut out = vec![0u8; population.len() * GENOME_BYTES];
    for (g, chunk) in population.iter().zip(out.chunks_mut(GENOME_BYTES)) {
        g.write_bytes(chunk);
    }
    out
}

/// The settings of one walk of `seconds` at `target` with no style asked (a replay, its frames,
/// its landings, its gait cycle, its strip): step length and seconds checked as a run's trial is.
fn walk_at(target: f64, seconds: f64) -> Result<Settings, JsError> {
    Ok(kernel::trial::Trial::new(target, seconds, Style::default()).map_err(js)?.settings().clone())
}
