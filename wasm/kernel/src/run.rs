//! The GA loop, the same natively and in the browser (docs/interface.md): evaluate the whole
//! generation, report it, breed the next once. Who evaluates is the caller's business (threads
//! natively, Web Workers in the browser); results are placed by index, so it cannot matter.

use crate::archive::Archive;
use crate::eval::{evaluate, Outcome, Settings, REPLAY_MIN_STEPS, REPLAY_SECONDS, STABLE_SECONDS};
use crate::ga::{best_index, initial_population, next_generation, ranking, Operators};
use crate::genome::Genome;
use crate::sim::Exclusion;

/// A generation's summary.
#[derive(Clone, Debug)]
pub struct Generation {
    pub index: u64,
    pub best: usize,
    pub best_outcome: Outcome,
    pub mean_fitness: f64,
    /// Distinct walks in the archive so far (the run's diversity).
    pub archived: usize,
}

/// The final population and its outcomes; `best` is the run's result (`pick`).
pub struct Evolved {
    pub population: Vec<Genome>,
    pub outcomes: Vec<Outcome>,
    pub best: usize,
    pub archive: Archive,
}

/// How many of the last generation's fittest the run's result is picked from.
pub const PICK_CANDIDATES: usize = 20;

/// How many archive walks join each new generation.
pub fn immigrant_count(size: usize, ops: &Operators) -> usize {
    (size as f64 * ops.archive_share) as usize
}

/// What a run is: seed, population size, generations, what to evaluate at, and the operators.
#[derive(Clone, Debug)]
pub struct Config {
    pub seed: u64,
    pub size: usize,
    pub generations: u64,
    pub settings: Settings,
    pub ops: Operators,
    /// "Evolve from here": generation 0 is the usual random one with individual 0 replaced by
    /// this genome (as the page's "evolve from here" does).
    pub from: Option<Genome>,
}

/// Run the GA. `evaluate_all` must return one outcome per genome, in order (evaluated with
/// `config.settings`); `report` sees each generation with its population.
pub fn evolve(
    config: &Config,
    mut evaluate_all: impl FnMut(&[Genome]) -> Vec<Outcome>,
    mut report: impl FnMut(&Generation, &[Genome]),
) -> Evolved {
    let Config { seed, size, generations, ref settings, ref ops, ref from } = *config;
    assert!(size > 0 && generations > 0);
    let mut population = initial_population(seed, size);
    if let Some(g) = from {
        population[0] = g.clone();
    }
    let mut archive = Archive::new();
    let mut g = 0;
    loop {
        let outcomes = evaluate_all(&population);
        assert_eq!(outcomes.len(), population.len());
        let fitness: Vec<f64> = outcomes.iter().map(|o| o.fitness).collect();
        let last = g + 1 == generations;
        // The run's result is the kernel's pick: a walk that walks honestly and stays up.
        let best = if last {
            pick(&population, &fitness, settings.target, PICK_CANDIDATES)
        } else {
            best_index(&fitness).expect("a population is never empty")
        };
        let mean_fitness = fitness.iter().sum::<f64>() / fitness.len() as f64;
        archive.update(&population, &outcomes, settings.target, settings.seconds);
        let archived = archive.len();
        report(&Generation { index: g, best, best_outcome: outcomes[best], mean_fitness, archived }, &population);
        if last {
            return Evolved { population, outcomes, best, archive };
        }
        let immigrants = archive.elites(immigrant_count(size, ops));
        population = next_generation(seed, g, &population, &fitness, ops, &immigrants);
        g += 1;
    }
}

/// The 20 s replay of a genome at a target.
pub fn replay(genome: &Genome, target: f64) -> Outcome {
    let mut s = Settings::new(target, REPLAY_SECONDS);
    s.seconds = REPLAY_SECONDS;
    evaluate(genome, &s)
}

/// Whether a genome walks at `target` in its 20 s replay.
pub fn walks(genome: &Genome, target: f64) -> bool {
    replay(genome, target).walks(target, REPLAY_MIN_STEPS)
}

/// Whether a genome keeps walking for `STABLE_SECONDS` (not excluded, stepping to the end).
pub fn stable(genome: &Genome, target: f64) -> bool {
    let o = evaluate(genome, &Settings::new(target, STABLE_SECONDS));
    o.excluded == Exclusion::None && o.steps as f64 >= REPLAY_MIN_STEPS as f64 * STABLE_SECONDS / REPLAY_SECONDS
}

/// The person picks the gait in the end [paper 5]; the run picks for them: among the
/// `candidates` fittest of the final generation, the fittest one that walks in its 20 s
/// replay and keeps walking for 120 s; else the fittest that walks; else the fittest of all.
pub fn pick(population: &[Genome], fitness: &[f64], target: f64, candidates: usize) -> usize {
    let top: Vec<usize> = ranking(fitness).into_iter().take(candidates).collect();
    let walking: Vec<usize> = top.iter().copied().filter(|&i| walks(&population[i], target)).collect();
    walking
        .iter()
        .copied()
        .find(|&i| stable(&population[i], target))
        .or(walking.first().copied())
        .unwrap_or_else(|| best_index(fitness).unwrap_or(0))
}
