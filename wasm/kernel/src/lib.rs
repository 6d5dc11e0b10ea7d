//! sanwalk's kernel: the walking model of Ueda, Lee & Yachida, "Human Walking Animation with
//! Genetic Algorithm", as pure, deterministic Rust. No wasm-bindgen here: the binding crate
//! and the `sanwalk` command both build on this.

// Index loops read like the equations they implement (M_ij, sums over j); keep them.
#![allow(clippy::needless_range_loop)]

pub mod archive;
pub mod body;
pub mod controller;
pub mod cycle;
pub mod dynamics;
pub mod eval;
pub mod export;
#[cfg(feature = "feet")]
pub mod feet;
#[cfg(feature = "feet")]
pub mod feet_sim;
pub mod ga;
pub mod gait;
pub mod genome;
pub mod network;
pub mod network_trace;
pub mod outcome;
pub mod population;
pub mod reference;
pub mod rng;
pub mod run;
pub mod sim;
pub mod stride;
pub mod trial;
pub mod walk;

pub use body::{Body, BodyKind};
pub use eval::{evaluate, trajectory, Frame, Outcome, Settings, METRICS_LEN, METRIC_NAMES};
pub use genome::{DecodeError, Genome, GENOME_BYTES};
pub use sim::{Exclusion, Sim};
pub use trial::Trial;
pub use walk::Walk;
