//! `sanwalk bench`: the kernel's evaluation speed on this machine, on one thread and on all, over
//! a set of genomes (generation 0, the walking set or a file).

use crate::args::Args;
use crate::evaluate_all;
use kernel::eval::{Settings, EVALUATION_SECONDS as EVAL_SECONDS};
use kernel::genome::Genome;
use kernel::sim::DEFAULT_RATE_HZ;
use serde_json::json;
use std::time::Instant;

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{cpu}, {cores} cores, {} {}", std::env::consts::OS, std::env::consts::ARCH)
}

/// The bench's walking set: genomes from late generations that walk the whole trial,
/// one code a line; made by `scripts/walking-set.mjs`, which says how in the file's header.
const WALKING_SET: &str = include_str!("../../../web/bench/walking-set.txt");

/// Genome codes one a line; blank lines and lines starting with `#` are comments.
fn genome_set(text: &str, name: &str) -> Result<Vec<Genome>, String> {
    let genomes = text
        .lines()
        .map(str::trim)
        .enumerate()
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
        .map(|(i, l)| Genome::from_code(l).map_err(|e| format!("{name} line {}: {e}", i + 1)))
        .collect::<Result<Vec<_>, _>>()?;
    if genomes.is_empty() {
        return Err(format!("{name} holds no genome codes"));
    }
    Ok(genomes)
}

/// `--set`: generation 0 of seed 1 (2000 random genomes, most fall early and exit early; the
/// default), the walking set, or a file of codes.
fn bench_set(a: &Args) -> Result<(String, Vec<Genome>), String> {
    match a.text("set") {
        None if a.has("set") => Err("--set needs gen0, walking or a file of genome codes".into()),
        None | Some("gen0") => Ok((
            "generation 0 of seed 1: 2000 random genomes, 10 s each at 0.5 m".into(),
            kernel::ga::initial_population(1, 2000),
        )),
        Some("walking") => {
            let set = genome_set(WALKING_SET, "the walking set")?;
            Ok((
                format!("the walking set: {} genomes from late generations that walk, 10 s each at 0.5 m", set.len()),
                set,
            ))
        }
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {path}: {e}"))?;
            let set = genome_set(&text, path)?;
            Ok((format!("{path}: {} genomes, 10 s each at 0.5 m", set.len()), set))
        }
    }
}

pub(crate) fn bench_cmd(a: &Args) -> Result<(), String> {
    let settings = Settings::new(0.5, EVAL_SECONDS);
    let (set_name, population) = bench_set(a)?;
    let all = a.threads()?;
    let mut runs = Vec::new();
    for threads in if all > 1 { vec![1, all] } else { vec![1] } {
        // Best of three, to step around other load on the machine.
        let mut best: Option<(f64, f64)> = None;
        for _ in 0..3 {
            let start = Instant::now();
            let outcomes = evaluate_all(&population, &settings, threads);
            let secs = start.elapsed().as_secs_f64();
            let steps: f64 = outcomes.iter().map(|o| (o.time * DEFAULT_RATE_HZ as f64).round()).sum();
            if best.is_none_or(|(s, _)| secs < s) {
                best = Some((secs, steps));
            }
        }
        let (secs, steps) = best.unwrap();
        runs.push(json!({
            "threads": threads,
            "evals_per_s": population.len() as f64 / secs,
            "steps_per_s": steps / secs,
            "steps_per_s_per_core": steps / secs / threads as f64,
            "simulated_s_per_s": steps / DEFAULT_RATE_HZ as f64 / secs,
            "mean_simulated_s": steps / DEFAULT_RATE_HZ as f64 / population.len() as f64,
        }));
    }
    let report = json!({
        "machine": machine(),
        "integrator": format!("RK4 at {DEFAULT_RATE_HZ} Hz"),
        "genome_set": set_name,
        "genomes": population.len(),
        "runs": runs,
    });
    if a.has("json") {
        println!("{}", serde_json::to_string_pretty(&report).unwrap());
        return Ok(());
    }
    println!("sanwalk bench on {}", machine());
    println!("physics: RK4 at {DEFAULT_RATE_HZ} Hz; set: {}", report["genome_set"].as_str().unwrap());
    for r in report["runs"].as_array().unwrap() {
        println!(
            "  {:>2} thread(s): {:>8.0} evals/s  {:>10.0} steps/s ({:>9.0} per core)  {:>7.0} simulated s/s",
            r["threads"],
            r["evals_per_s"].as_f64().unwrap(),
            r["steps_per_s"].as_f64().unwrap(),
            r["steps_per_s_per_core"].as_f64().unwrap(),
            r["simulated_s_per_s"].as_f64().unwrap()
        );
    }
    Ok(())
}
