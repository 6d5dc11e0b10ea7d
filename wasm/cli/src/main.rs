//! `sanwalk`: the native command. evolve, the paper's experiment, replay and bench, parallel
//! across cores with plain threads; every number comes from the kernel, so a run here equals
//! the same run in the browser.
//!
//! One file per sub-command (`evolve.rs`, `paper.rs`, `replay.rs`, `bench.rs`) and the flags
//! apart (`args.rs`); this file dispatches, and evaluates a population across threads.

mod args;
mod bench;
mod evolve;
mod paper;
mod replay;

use args::Args;
use kernel::eval::{self, Outcome, Settings};
use kernel::genome::Genome;
use serde_json::Value;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The command's usage. Its "20 more generations" is `kernel::run::MORE_GENERATIONS` (a CLI test
/// holds the two equal).
const USAGE: &str = "sanwalk: evolve human walking gaits (Ueda, Lee & Yachida)

usage:
  sanwalk evolve --step M [--pop 1000] [--gens 100] [--seed S] [--threads N] [--out FILE]
                 [--cadence STEPS_PER_MIN (70-160)] [--knee-lift DEGREES (20-80)]
                 [--picks K:CODE,CODE;K2:CODE]  (favourites at generation K breed generation K+1;
                                                 at the last generation, 20 more generations)
                 [--from CODE|FILE]  (generation 0 with individual 0 replaced: evolve from here)
  sanwalk paper [--pop 1000] [--gens 100] [--seed S] [--threads N] [--json] [--figures DIR]
  sanwalk replay FILE|CODE [--seconds 20] [--step M] [--trace FILE.csv] [--cycle FILE.csv] [--strip FILE.svg]
                 [--hz N (60-7680)]  (a study: the walk simulated at another physics rate; prints
                                      the rate and whether it still walks honestly)
                 [--network FILE.csv]  (each node's output and actuator target, frame by frame at 60 fps)
                 [--bvh FILE.bvh [--fps 30|60|120] [--cycles N]]
  sanwalk bench [--json] [--threads N] [--set gen0|walking|FILE]";

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("evolve") => evolve::evolve_cmd(&Args::parse(&args[1..])),
        Some("paper") => paper::paper_cmd(&Args::parse(&args[1..])),
        Some("replay") => replay::replay_cmd(&Args::parse(&args[1..])),
        Some("bench") => bench::bench_cmd(&Args::parse(&args[1..])),
        Some("-h" | "--help" | "help") => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(format!("unknown or missing sub-command\n\n{USAGE}")),
    };
    if let Err(e) = result {
        eprintln!("sanwalk: {e}");
        std::process::exit(2);
    }
}

/// Evaluate a population on `threads` threads. Work is handed out in small blocks from a
/// shared counter (walks end early at different times), and results land by index.
fn evaluate_all(population: &[Genome], settings: &Settings, threads: usize) -> Vec<Outcome> {
    const BLOCK: usize = 4;
    let mut out = vec![None; population.len()];
    let next = AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<&mut [Option<Outcome>]>> =
        out.chunks_mut(BLOCK).map(std::sync::Mutex::new).collect();
    std::thread::scope(|scope| {
        for _ in 0..threads.min(population.len().div_ceil(BLOCK)).max(1) {
            scope.spawn(|| loop {
                let b = next.fetch_add(1, Ordering::Relaxed);
                if b >= slots.len() {
                    break;
                }
                let mut slot = slots[b].lock().unwrap();
                for (k, o) in slot.iter_mut().enumerate() {
                    *o = Some(eval::evaluate(&population[b * BLOCK + k], settings));
                }
            });
        }
    });
    drop(slots);
    out.into_iter().map(|o| o.expect("every genome evaluated")).collect()
}

/// An outcome as JSON: the kernel's `metrics_json`, so the page's saved gaits say the same.
fn metrics_json(o: &Outcome) -> Value {
    serde_json::from_str(&eval::metrics_json(o)).expect("the kernel writes JSON")
}
