//! `sanwalk evolve`: one run of the GA at a step length, the person's picks made where `--picks`
//! says, printed a generation a line; the result, its gallery and their replays as JSON.

use crate::args::{body, load_genome, operators, picks, style, Args};
use crate::{evaluate_all, metrics_json};
use kernel::eval::{Settings, EVALUATION_SECONDS as EVAL_SECONDS, TARGET_MAX, TARGET_MIN};
use kernel::ga::Operators;
use kernel::genome::Genome;
use kernel::run::{self, Generation};
use kernel::trial::{self, Trial};
use serde_json::{json, Value};
use std::time::Instant;

/// One line per generation. Everything before the `|` is deterministic; the rate after it
/// is a measurement.
fn generation_line(g: &Generation, evals_per_s: f64) -> String {
    let o = &g.best_outcome;
    format!(
        "generation {:>4}  best {:>8.5}  mean {:>8.5}  step_length {:>6.4} m  distance {:>7.3} m  | {:>8.0} evals/s",
        g.index, o.fitness, g.mean_fitness, o.step_length, o.distance, evals_per_s
    )
}

pub(crate) struct RunSpec {
    pub(crate) target: f64,
    pub(crate) pop: usize,
    pub(crate) gens: u64,
    pub(crate) seed: u64,
    pub(crate) threads: usize,
    pub(crate) ops: Operators,
    pub(crate) from: Option<Genome>,
    pub(crate) style: kernel::eval::Style,
    pub(crate) picks: Vec<(u64, Vec<Genome>)>,
    pub(crate) body: kernel::BodyKind,
}

impl RunSpec {
    /// The run's evaluation settings: the paper's 10 s trial at the step length, with the style.
    pub(crate) fn settings(&self) -> Settings {
        let mut settings = Settings::new(self.target, EVAL_SECONDS);
        settings.style = self.style;
        settings
    }
}

/// Evolve at one step length, printing generation lines when `verbose`; also finds the first
/// generation whose best walks in its 20 s replay, and counts the generations run (more than
/// asked when picks at the end went on past it).
pub(crate) fn run_one(spec: &RunSpec, verbose: bool) -> Result<(run::Evolved, Option<u64>, u64), String> {
    // Where the picks reach, before anything runs: a pick past the end is refused at once, not
    // found out after the whole evolution (the kernel's rule, the one `Evolution::pick` uses).
    let reach = run::picks_reach(spec.gens, &spec.picks.iter().map(|(k, _)| *k).collect::<Vec<_>>());
    if let Some(past) = reach.kept.iter().position(|kept| !kept) {
        return Err(format!(
            "--picks at generation {}, but the run ends at generation {} (counted from 0; only a pick at the \
             last generation goes on past the end, for {} more)",
            spec.picks[past].0,
            reach.generations - 1,
            run::MORE_GENERATIONS
        ));
    }
    let mut first_walk = None;
    let mut clock = Instant::now();
    let config = run::Config {
        seed: spec.seed,
        size: spec.pop,
        generations: spec.gens,
        trial: Trial::new(spec.target, EVAL_SECONDS, spec.style)?,
        ops: spec.ops.clone(),
        from: spec.from.clone(),
        body: spec.body,
    };
    let mut run = run::Evolution::new(config);
    let mut picked = 0;
    while !run.is_done() {
        // Picks at generation K are the parents of generation K + 1 (the page's "Breed from
        // these"); at the last generation they go on past the end (run::MORE_GENERATIONS).
        if let Some((_, favourites)) = spec.picks.iter().find(|(k, _)| *k == run.generation()) {
            run.pick(favourites.clone()).map_err(|e| format!("--picks at generation {}: {e}", run.generation()))?;
            picked += 1;
        }
        // The run's trial goes to the evaluation and comes back with its outcomes; only the
        // genomes whose outcome the run does not know yet are evaluated (elites, copies).
        let trial = run.trial().clone();
        let pending: Vec<Genome> = run.pending().into_iter().map(|i| run.population()[i].clone()).collect();
        let outcomes = evaluate_all(&pending, trial.settings(), spec.threads);
        let g = run.advance_pending(&trial, outcomes)?;
        let rate = spec.pop as f64 / clock.elapsed().as_secs_f64();
        if first_walk.is_none() && g.best_outcome.distance > 0.0 && trial::walks(&run.evaluated()[g.best], spec.target)
        {
            first_walk = Some(g.index);
        }
        if verbose {
            println!("{}", generation_line(&g, rate));
        }
        clock = Instant::now();
    }
    let generations = run.config().generations;
    // The reach said so before the run: the kernel extends a run by the same rule.
    assert_eq!((picked, generations), (spec.picks.len(), reach.generations), "the picks reach where the run went");
    Ok((run.finish(), first_walk, generations))
}

pub(crate) fn evolve_cmd(a: &Args) -> Result<(), String> {
    if !a.has("step") {
        return Err("evolve needs --step M (the step length to walk at, in metres)".into());
    }
    let spec = RunSpec {
        target: a.in_range("step", 0.5, TARGET_MIN, TARGET_MAX)?,
        pop: a.in_range("pop", 1000, 2, 100_000)?,
        gens: a.in_range("gens", 100, 1, 100_000)?,
        seed: a.number("seed", 1)?,
        threads: a.threads()?,
        ops: operators(a)?,
        from: a.text("from").map(load_genome).transpose()?,
        style: style(a)?,
        picks: picks(a)?,
        body: body(a)?,
    };
    let (mut evolved, first_walk, generations_run) = run_one(&spec, true)?;
    let best = evolved.population[evolved.best].clone();
    // Each gallery walk with its 20 s replay: the numbers the page shows for it.
    let gallery: Vec<Value> = evolved
        .archive
        .gallery(8, &spec.settings())
        .iter()
        .map(|e| {
            json!({"code": e.genome.to_code(), "metrics": metrics_json(&e.outcome), "replay": metrics_json(&trial::replay(&e.genome, spec.target))})
        })
        .collect();
    let out = json!({
        "code": best.to_code(),
        "target": spec.target,
        "cadence": spec.style.cadence,
        "knee_lift": spec.style.knee_lift,
        "seed": spec.seed,
        "pop": spec.pop,
        "gens": spec.gens,
        "generations_run": generations_run,
        "generations_to_walk": first_walk,
        "metrics": metrics_json(&evolved.outcomes[evolved.best]),
        "gallery": gallery,
        "replay": metrics_json(&trial::replay(&best, spec.target)),
    });
    let text = serde_json::to_string_pretty(&out).unwrap();
    match a.text("out") {
        Some(path) => std::fs::write(path, text + "\n").map_err(|e| format!("cannot write {path}: {e}"))?,
        None => println!("{text}"),
    }
    Ok(())
}
