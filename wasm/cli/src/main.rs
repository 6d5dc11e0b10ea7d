//! `sanwalk`: the native command. evolve, the paper's experiment, replay and bench, parallel
//! across cores with plain threads; every number comes from the kernel, so a run here equals
//! the same run in the browser.

use kernel::eval::{self, Outcome, Settings, REPLAY_MIN_STEPS, REPLAY_SECONDS};
use kernel::ga::Operators;
use kernel::genome::Genome;
use kernel::run::{self, Generation};
use kernel::sim::DEFAULT_RATE_HZ;
use kernel::trial::{self, Trial};
use serde_json::{json, Value};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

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

use kernel::eval::{EVALUATION_SECONDS as EVAL_SECONDS, PAPER_STEPS, TARGET_MAX, TARGET_MIN};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("evolve") => evolve_cmd(&Args::parse(&args[1..])),
        Some("paper") => paper_cmd(&Args::parse(&args[1..])),
        Some("replay") => replay_cmd(&Args::parse(&args[1..])),
        Some("bench") => bench_cmd(&Args::parse(&args[1..])),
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

/// Flags as `--name value` (or bare `--name`), plus positional words.
struct Args {
    flags: Vec<(String, Option<String>)>,
    words: Vec<String>,
}

impl Args {
    fn parse(args: &[String]) -> Args {
        let mut flags = Vec::new();
        let mut words = Vec::new();
        let mut i = 0;
        while i < args.len() {
            if let Some(name) = args[i].strip_prefix("--") {
                let value = args.get(i + 1).filter(|v| !v.starts_with("--")).cloned();
                if value.is_some() {
                    i += 1;
                }
                flags.push((name.to_string(), value));
            } else {
                words.push(args[i].clone());
            }
            i += 1;
        }
        Args { flags, words }
    }

    fn has(&self, name: &str) -> bool {
        self.flags.iter().any(|(n, _)| n == name)
    }

    fn text(&self, name: &str) -> Option<&str> {
        self.flags.iter().find(|(n, _)| n == name).and_then(|(_, v)| v.as_deref())
    }

    fn number<T: std::str::FromStr>(&self, name: &str, default: T) -> Result<T, String> {
        match self.text(name) {
            None if self.has(name) => Err(format!("--{name} needs a value")),
            None => Ok(default),
            Some(v) => v.parse().map_err(|_| format!("--{name}: '{v}' is not a valid number")),
        }
    }

    fn in_range<T: std::str::FromStr + PartialOrd + std::fmt::Display + Copy>(
        &self,
        name: &str,
        default: T,
        lo: T,
        hi: T,
    ) -> Result<T, String> {
        let v = self.number(name, default)?;
        if v < lo || v > hi {
            return Err(format!("--{name} {v} is out of range ({lo} to {hi})"));
        }
        Ok(v)
    }

    fn threads(&self) -> Result<usize, String> {
        let all = std::thread::available_parallelism().map_or(1, |n| n.get());
        self.in_range("threads", all, 1, 256)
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

/// One line per generation. Everything before the `|` is deterministic; the rate after it
/// is a measurement.
fn generation_line(g: &Generation, evals_per_s: f64) -> String {
    let o = &g.best_outcome;
    format!(
        "generation {:>4}  best {:>8.5}  mean {:>8.5}  step_length {:>6.4} m  distance {:>7.3} m  | {:>8.0} evals/s",
        g.index, o.fitness, g.mean_fitness, o.step_length, o.distance, evals_per_s
    )
}

struct RunSpec {
    target: f64,
    pop: usize,
    gens: u64,
    seed: u64,
    threads: usize,
    ops: Operators,
    from: Option<Genome>,
    style: kernel::eval::Style,
    picks: Vec<(u64, Vec<Genome>)>,
    body: kernel::BodyKind,
}

impl RunSpec {
    /// The run's evaluation settings: the paper's 10 s trial at the step length, with the style.
    fn settings(&self) -> Settings {
        let mut settings = Settings::new(self.target, EVAL_SECONDS);
        settings.style = self.style;
        settings
    }
}

/// `--cadence N` and `--knee-lift DEG`: the style targets beside the step length.
fn style(a: &Args) -> Result<kernel::eval::Style, String> {
    let optional = |name: &str| -> Result<Option<f64>, String> {
        if a.has(name) {
            Ok(Some(a.number(name, 0.0)?))
        } else {
            Ok(None)
        }
    };
    let s = kernel::eval::Style { cadence: optional("cadence")?, knee_lift: optional("knee-lift")? };
    match s.check() {
        Some(e) => Err(e),
        None => Ok(s),
    }
}

/// `--body paper|feet`: the paper's body (point feet, one foot down at a time; the default) or
/// the body with feet and ankles.
fn body(a: &Args) -> Result<kernel::BodyKind, String> {
    match a.text("body") {
        None if a.has("body") => Err("--body needs paper or feet".into()),
        None => Ok(kernel::BodyKind::Paper),
        Some(name) => kernel::BodyKind::from_name(name)
            .ok_or(format!("--body {name}: the bodies are paper (point feet, one foot down at a time) and feet")),
    }
}

fn operators(a: &Args) -> Result<Operators, String> {
    Ok(Operators { archive_share: a.in_range("archive", 0.0, 0.0, 0.5)?, ..Operators::default() })
}

/// Evolve at one step length, printing generation lines when `verbose`; also finds the first
/// generation whose best walks in its 20 s replay, and counts the generations run (more than
/// asked when picks at the end went on past it).
fn run_one(spec: &RunSpec, verbose: bool) -> Result<(run::Evolved, Option<u64>, u64), String> {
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

/// `--picks "K:CODE,CODE;K2:CODE"`: at generation K the favourites (1-4 genome codes) become the
/// parents of generation K + 1.
fn picks(a: &Args) -> Result<Vec<(u64, Vec<Genome>)>, String> {
    let Some(text) = a.text("picks") else {
        return if a.has("picks") { Err("--picks needs a value, e.g. 12:CODE,CODE".into()) } else { Ok(Vec::new()) };
    };
    text.split(';')
        .filter(|group| !group.trim().is_empty())
        .map(|group| {
            let (k, codes) = group.split_once(':').ok_or(format!("--picks: '{group}' is not GENERATION:CODE,CODE"))?;
            let k: u64 = k.trim().parse().map_err(|_| format!("--picks: '{k}' is not a generation"))?;
            let genomes = codes
                .split(',')
                .map(|c| Genome::from_code(c.trim()).map_err(|e| format!("--picks: {e}")))
                .collect::<Result<Vec<_>, _>>()?;
            Ok((k, genomes))
        })
        .collect::<Result<Vec<_>, String>>()
        .and_then(|picks| match picks.windows(2).find(|w| w[1].0 <= w[0].0) {
            Some(w) => Err(format!("--picks: generation {} after {}; generations must rise", w[1].0, w[0].0)),
            None => Ok(picks),
        })
}

fn evolve_cmd(a: &Args) -> Result<(), String> {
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

fn paper_cmd(a: &Args) -> Result<(), String> {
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

/// The physics rates `replay --hz` may simulate at: from a quarter of the kernel's to 32 times it.
const MIN_STUDY_HZ: u32 = 60;
const MAX_STUDY_HZ: u32 = 7680;

/// A genome from a code, or from a JSON file with a `code` field (what `evolve --out` writes).
fn load_genome(arg: &str) -> Result<Genome, String> {
    if std::path::Path::new(arg).is_file() {
        let text = std::fs::read_to_string(arg).map_err(|e| format!("cannot read {arg}: {e}"))?;
        let code = match serde_json::from_str::<Value>(&text) {
            Ok(v) => v
                .get("code")
                .and_then(Value::as_str)
                .map(str::to_string)
                .ok_or(format!("{arg} has no \"code\" field"))?,
            Err(_) => text.trim().to_string(),
        };
        return Genome::from_code(&code).map_err(|e| format!("{arg}: {e}"));
    }
    Genome::from_code(arg).map_err(|e| e.to_string())
}

fn replay_cmd(a: &Args) -> Result<(), String> {
    let arg = a.words.first().ok_or("replay needs a genome: a code or a JSON file from evolve --out")?;
    let genome = load_genome(arg)?;
    let mut settings = Settings::new(a.in_range("step", 0.5, TARGET_MIN, TARGET_MAX)?, REPLAY_SECONDS);
    settings.seconds = a.in_range("seconds", REPLAY_SECONDS, 0.1, 3600.0)?;
    // A study of the physics step: the same walk simulated at another rate (the walk's own is
    // the kernel's); its output then says the rate and whether the walk still walks honestly.
    let study_hz =
        if a.has("hz") { Some(a.in_range("hz", DEFAULT_RATE_HZ, MIN_STUDY_HZ, MAX_STUDY_HZ)?) } else { None };
    if let Some(hz) = study_hz {
        settings.rate_hz = hz;
    }
    let outcome = if let Some(path) = a.text("trace") {
        let (frames, outcome) = eval::trajectory(&genome, &settings, 60)?;
        std::fs::write(path, kernel::export::trajectory_csv(&frames))
            .map_err(|e| format!("cannot write {path}: {e}"))?;
        outcome
    } else {
        eval::evaluate(&genome, &settings)
    };
    if let Some(path) = a.text("network") {
        let (frames, _) = kernel::network_trace::network_frames(&genome, &settings, 60)?;
        std::fs::write(path, kernel::network_trace::network_csv(&frames))
            .map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    if let Some(path) = a.text("strip") {
        let title = format!("{} · one stride", &genome.to_code()[..12]);
        let svg = kernel::export::strip_svg(&genome, &settings, 9, &title)?;
        std::fs::write(path, svg).map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    if let Some(path) = a.text("cycle") {
        let (cycle, _) = eval::gait_cycle(&genome, &settings);
        std::fs::write(path, cycle.to_csv()).map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    if let Some(path) = a.text("bvh") {
        let fps = a.number("fps", 60)?;
        let length = match a.text("cycles") {
            Some(_) => kernel::export::Length::Cycles(a.number("cycles", 2)?),
            None => kernel::export::Length::Seconds(settings.seconds),
        };
        let text = kernel::export::bvh(&genome, &settings, fps, length)?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    let mut m = metrics_json(&outcome);
    m["code"] = json!(genome.to_code());
    m["seconds"] = json!(settings.seconds);
    if let Some(hz) = study_hz {
        m["hz"] = json!(hz);
        // The kernel's rule for a walk: not excluded, the replay's steps for its length, the
        // step length within 5% of the one asked for, no stumble after the start.
        let min_steps = kernel::population::min_steps(settings.seconds);
        m["walks"] = json!(outcome.walks(settings.target, min_steps));
    }
    println!("{}", serde_json::to_string(&m).unwrap());
    Ok(())
}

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

fn bench_cmd(a: &Args) -> Result<(), String> {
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
