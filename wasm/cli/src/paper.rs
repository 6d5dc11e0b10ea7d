//! `sanwalk paper`: the paper's experiment [5], one run at each of its step lengths, as a table
//! or JSON, with the paper's figure 4 for each if asked.

use crate::args::{body, operators, style, Args};
use crate::evolve::{run_one, RunSpec};
use crate::metrics_json;
use kernel::eval::{Outcome, Settings, PAPER_STEPS, REPLAY_MIN_STEPS};
use kernel::genome::Genome;
use kernel::run;
use kernel::trial;
use serde_json::{json, Value};
use std::time::Instant;

pub(crate) fn paper_cmd(a: &Args) -> Result<(), String> {
    let pop = a.in_range("pop", 1000, 2, 100_000)?;
    let gens = a.in_range("gens", 100, 1, 100_000)?;
    let seed: u64 = a.number("seed", 1)?;
    let threads = a.threads()?;
    let ops = operators(a)?;
    let json_out = a.has("json");
    let mut rows = Vec::new();
    if !json_out {
        println!("The paper's experiment: population {pop}, {gens} generations, seed {seed}");
        println!("{PAPER_HEADER}");
    }
    for target in PAPER_STEPS {
        let started = Instant::now();
        let spec = RunSpec {
            target,
            pop,
            gens,
            seed,
            threads,
            ops: ops.clone(),
            from: None,
            style: style(a)?,
            picks: Vec::new(),
            body: body(a)?,
        };
        let (mut evolved, first_walk, _) = run_one(&spec, false)?;
        if let Some(dir) = a.text("figures") {
            paper_figure(dir, &spec.settings(), &mut evolved)?;
        }
        // The run's distinct walks, each with its 20 s replay (the page's gallery).
        let gallery: Vec<Value> = evolved
            .archive
            .gallery(8, &spec.settings())
            .iter()
            .map(|e| json!({"code": e.genome.to_code(), "replay": metrics_json(&trial::replay(&e.genome, target))}))
            .collect();
        let genome = &evolved.population[evolved.best];
        let body = kernel::body::Body::default();
        let r = trial::replay(genome, target);
        let walked = r.walks(target, REPLAY_MIN_STEPS);
        let stable = trial::stable(genome, target);
        let mut row = json!({
            "target": target,
            "walked": walked,
            "stable_120s": stable,
            "generations_to_walk": first_walk,
            "code": genome.to_code(),
            "seconds": started.elapsed().as_secs_f64(),
            "replay": metrics_json(&r),
            // People's cadence at this step on this leg (the reference's speed groups).
            "natural_cadence": kernel::gait::natural_cadence(target, body.leg_length(), body.gravity),
            "gallery": gallery,
        });
        // The table's columns at the top level too, as earlier runs wrote them.
        for key in ["step_length", "distance", "steps"] {
            row[key] = row["replay"][key].clone();
        }
        if !json_out {
            println!("{}", paper_line(target, &r, walked, stable, first_walk, genome));
        }
        rows.push(row);
    }
    if json_out {
        println!("{}", serde_json::to_string_pretty(&Value::Array(rows)).unwrap());
    }
    Ok(())
}

/// The paper's figure 4 for one step length: the two gallery walks that move most differently,
/// as stick-figure strips of one stride, in `DIR/paper-figure-<target>.svg`.
fn paper_figure(dir: &str, settings: &Settings, evolved: &mut run::Evolved) -> Result<(), String> {
    let target = settings.target;
    let gallery: Vec<(Genome, Outcome)> =
        evolved.archive.gallery(8, settings).iter().map(|e| (e.genome.clone(), e.outcome)).collect();
    let svg = kernel::export::paper_figure(&gallery, target)?;
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {dir}: {e}"))?;
    let path = format!("{dir}/paper-figure-{target:.2}.svg");
    std::fs::write(&path, svg).map_err(|e| format!("cannot write {path}: {e}"))
}

const PAPER_HEADER: &str = "target  step_len  err%  steps  faults  knee_peak  knee_strike  cleared  cadence  human_rms  walks  120s  gens  code";

/// One row of the paper table: the 20 s replay's measures (degrees, %, steps/min).
fn paper_line(target: f64, r: &Outcome, walked: bool, stable: bool, first_walk: Option<u64>, g: &Genome) -> String {
    let g_ = &r.gait;
    format!(
        "{:>6.2} {:>9.3} {:>5.1} {:>6} {:>7} {:>9.1}° {:>11.1}° {:>7.0}% {:>8.0} {:>9.1}° {:>6} {:>5} {:>5}  {}",
        target,
        r.step_length,
        100.0 * (r.step_length - target) / target,
        r.steps,
        g_.late_faults,
        g_.swing_knee_peak,
        g_.knee_at_strike,
        100.0 * g_.cleared_share,
        r.cadence,
        g_.human_rms,
        if walked { "yes" } else { "no" },
        if stable { "yes" } else { "no" },
        first_walk.map_or("-".into(), |g| g.to_string()),
        g.to_code()
    )
}
