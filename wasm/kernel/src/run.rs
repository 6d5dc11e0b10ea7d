//! The GA loop, the same natively and in the browser (docs/interface.md): evaluate the whole
//! generation, report it, breed the next once. Who evaluates is the caller's business (threads
//! natively, Web Workers in the browser); results are placed by index, so it cannot matter.
//!
//! This file is the run, `Evolution`: its generations, their reports and the breeding. What a run
//! knows already, so that only the rest is evaluated, is `run/known.rs`; the person's picks and
//! where they take the run, `run/picks.rs`.

use crate::archive::Archive;
use crate::body::BodyKind;
use crate::eval::{Outcome, Settings, REPLAY_MIN_STEPS};
use crate::ga::{best_index, breed, breed_from_picks, initial_population_for, ranking, Lineage, Operators};
use crate::genome::Genome;
use crate::trial::{replay, stable, Trial};

mod known;
mod picks;

use known::Known;
pub use picks::{picks_reach, Reach, MAX_PICKS, MORE_GENERATIONS};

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

/// How the generation `Evolution::population()` was bred: from `evaluated()` (generation
/// `parents`), or from the person's picks, each child's lineage in order.
#[derive(Clone, Debug)]
pub struct Breeding {
    /// The parents' generation.
    pub parents: u64,
    /// The parents are the picks (the lineages index them), not `evaluated()`.
    pub from_picks: bool,
    pub children: Vec<Lineage>,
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

/// How many of the gallery's walks join the last generation (the one the result is picked from).
pub const LAST_GALLERY: usize = 8;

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
    /// What every genome of the run is evaluated at (checked when it was made).
    pub trial: Trial,
    pub ops: Operators,
    /// "Evolve from here": generation 0 is the usual random one with individual 0 replaced by
    /// this genome (as the page's "evolve from here" does).
    pub from: Option<Genome>,
    /// The body the run's genomes drive: the paper's (point feet, one foot down at a time) or
    /// the one with feet.
    pub body: BodyKind,
}

/// One run of the GA, a generation at a time: the one GA loop of the command (`evolve`,
/// `paper`) and the page (its run and paper mode). The caller evaluates `population()` however
/// it likes (threads, Web Workers) and hands the outcomes, in order, to `advance`, which files
/// them in the archive, picks the generation's best and breeds the next generation.
#[derive(Clone, Debug)]
pub struct Evolution {
    config: Config,
    generation: u64,
    population: Vec<Genome>,
    /// The generation `advance` last took, and its outcomes (what a report shows).
    evaluated: Vec<Genome>,
    outcomes: Vec<Outcome>,
    best: usize,
    archive: Archive,
    done: bool,
    /// The person's favourites for the next breeding, if they picked (`pick`).
    picks: Vec<Genome>,
    /// Picks came at the last generation before it was evaluated: it is still an end, whose
    /// report's best is the run's pick, as when the picks come after it.
    end_picked: bool,
    /// The generations the run was asked for: its ends are this and each `MORE_GENERATIONS`
    /// after it that a pick went on to (`was_an_end`).
    asked: u64,
    /// Outcomes already known in the run (`Known`).
    known: Known,
    /// Evaluations the run did not make because it knew their outcome (`saved`).
    saved: u64,
    /// How the population was bred (`breeding`); None for generation 0 and a resumed run's first.
    bred: Option<Breeding>,
}

impl Evolution {
    /// Generation 0: random genomes from the seed, individual 0 replaced by `config.from`.
    pub fn new(config: Config) -> Evolution {
        let mut population = initial_population_for(config.body, config.seed, config.size);
        if let Some(g) = &config.from {
            population[0] = g.clone();
        }
        let asked = config.generations;
        Evolution::resume(config, asked, 0, population, Archive::new()).expect("a fresh run is whole")
    }

    /// A run saved before evaluating `generation`: its population and archive. `asked` is the
    /// generations it was asked for, `config.generations` its generations then (more when picks
    /// at an end went on past it), so that a pick at an earlier end made again (the page replays
    /// a run's picks when it resumes) reports the run's pick there, as it did the first time.
    pub fn resume(
        config: Config,
        asked: u64,
        generation: u64,
        population: Vec<Genome>,
        archive: Archive,
    ) -> Result<Evolution, String> {
        if config.size == 0 || config.generations == 0 {
            return Err("a run needs at least one genome and one generation".into());
        }
        if asked == 0 || asked > config.generations || !(config.generations - asked).is_multiple_of(MORE_GENERATIONS) {
            return Err(format!(
                "a run asked for {asked} generations cannot have {} (picks at an end add {MORE_GENERATIONS})",
                config.generations
            ));
        }
        if population.len() != config.size {
            return Err(format!("a run of {} genomes cannot resume from {}", config.size, population.len()));
        }
        if generation >= config.generations {
            return Err(format!("generation {generation} is past the run's {}", config.generations));
        }
        Ok(Evolution {
            config,
            generation,
            population,
            evaluated: Vec::new(),
            outcomes: Vec::new(),
            best: 0,
            archive,
            done: false,
            picks: Vec::new(),
            end_picked: false,
            asked,
            known: Known::default(),
            saved: 0,
            bred: None,
        })
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The generation `population()` is (0-based).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// What to evaluate next (after the last generation: the last one, evaluated).
    pub fn population(&self) -> &[Genome] {
        &self.population
    }

    /// What to evaluate it at: the run's trial, handed to whoever evaluates a generation and
    /// handed back with the outcomes to `advance`.
    pub fn trial(&self) -> &Trial {
        &self.config.trial
    }

    pub fn archive(&self) -> &Archive {
        &self.archive
    }

    pub fn archive_mut(&mut self) -> &mut Archive {
        &mut self.archive
    }

    pub fn is_done(&self) -> bool {
        self.done
    }

    /// Take the outcomes of `population()`, in order, evaluated `at` the run's trial (any other
    /// is refused): file them in the archive, pick the generation's best (in the last
    /// generation, the run's result: `pick`), and breed the next generation (with the archive's
    /// immigrants, if the operators ask for them).
    pub fn advance(&mut self, at: &Trial, outcomes: Vec<Outcome>) -> Result<Generation, String> {
        if self.done {
            return Err("the run is over".into());
        }
        if *at != self.config.trial {
            return Err(format!(
                "generation {} was evaluated at {at}, but the run evaluates at {}",
                self.generation, self.config.trial
            ));
        }
        if outcomes.len() != self.population.len() {
            return Err(format!("{} outcomes for {} genomes", outcomes.len(), self.population.len()));
        }
        let Config { seed, size, generations, ref trial, ref ops, .. } = self.config;
        let settings = trial.settings();
        let fitness: Vec<f64> = outcomes.iter().map(|o| o.fitness).collect();
        let last = self.generation + 1 == generations;
        // The run's result is the kernel's pick: a walk that walks honestly and stays up.
        let best = if last || std::mem::take(&mut self.end_picked) {
            pick(&self.population, &fitness, settings, PICK_CANDIDATES)
        } else {
            best_index(&fitness).expect("a population is never empty")
        };
        let mean_fitness = fitness.iter().sum::<f64>() / fitness.len() as f64;
        self.archive.update(&self.population, &outcomes, settings.target, settings.seconds);
        self.known.remember(&self.population, &outcomes, &self.archive);
        let report = Generation {
            index: self.generation,
            best,
            best_outcome: outcomes[best],
            mean_fitness,
            archived: self.archive.len(),
        };
        let next = if last {
            None
        } else if !self.picks.is_empty() {
            Some((true, breed_from_picks(seed, self.generation, size, &std::mem::take(&mut self.picks), ops)))
        } else {
            let mut immigrants = self.archive.elites(immigrant_count(size, ops));
            if self.generation + 2 == generations {
                // The last generation, which the run's result is picked from, keeps the honest,
                // stable walks found on the way (the gallery): elitism alone loses them to
                // fitter walks that turn out not to walk honestly in the replay.
                // The fittest honest walk too, which a lineup of different walks may leave out.
                let lineup: Vec<Genome> =
                    self.archive.gallery(LAST_GALLERY, settings).iter().map(|e| e.genome.clone()).collect();
                let fittest =
                    self.archive.ranked().into_iter().find(|e| e.honest == Some(true)).map(|e| e.genome.clone());
                for g in fittest.into_iter().chain(lineup) {
                    if !immigrants.contains(&g) {
                        immigrants.push(g);
                    }
                }
            }
            Some((false, breed(seed, self.generation, &self.population, &fitness, ops, &immigrants)))
        };
        self.best = best;
        self.outcomes = outcomes;
        match next {
            Some((from_picks, (next, children))) => {
                self.bred = Some(Breeding { parents: self.generation, from_picks, children });
                self.evaluated = std::mem::replace(&mut self.population, next);
                self.generation += 1;
            }
            None => {
                self.evaluated = self.population.clone();
                self.done = true;
            }
        }
        Ok(report)
    }

    /// How the population to evaluate next was bred, child by child (None for generation 0 and
    /// the first generation of a resumed run).
    pub fn breeding(&self) -> Option<&Breeding> {
        self.bred.as_ref()
    }

    /// The generation `advance` last took (what its report is of).
    pub fn evaluated(&self) -> &[Genome] {
        &self.evaluated
    }

    /// Its outcomes, in order: those handed to `advance`, or to `advance_pending` with the known
    /// ones filled in.
    pub fn outcomes(&self) -> &[Outcome] {
        &self.outcomes
    }

    /// The finished run.
    pub fn finish(self) -> Evolved {
        Evolved { population: self.evaluated, outcomes: self.outcomes, best: self.best, archive: self.archive }
    }
}

/// Run the GA to the end. `evaluate_all` must return one outcome per genome, in order, of the
/// trial it is given (the run's); `report` sees each generation with its population.
pub fn evolve(
    config: &Config,
    mut evaluate_all: impl FnMut(&Trial, &[Genome]) -> Vec<Outcome>,
    mut report: impl FnMut(&Generation, &[Genome]),
) -> Evolved {
    let mut run = Evolution::new(config.clone());
    while !run.is_done() {
        let trial = run.trial().clone();
        let outcomes = evaluate_all(&trial, run.population());
        let g = run.advance(&trial, outcomes).expect("one outcome per genome, of the run's trial");
        report(&g, run.evaluated());
    }
    run.finish()
}

/// The person picks the gait in the end [paper 5]; the run picks for them: among the
/// `candidates` fittest of the final generation, the walks (in their 20 s replay) that keep
/// walking for 120 s, and of those the most human (`eval::human_distance`) at a human tempo for the step
/// length (`eval::human_tempo`); else the fittest such walk at any tempo; else the fittest that
/// walks; else the fittest of all.
pub fn pick(population: &[Genome], fitness: &[f64], settings: &Settings, candidates: usize) -> usize {
    let target = settings.target;
    let top: Vec<usize> = ranking(fitness).into_iter().take(candidates).collect();
    let walking: Vec<(usize, Outcome)> = top
        .iter()
        .map(|&i| (i, replay(&population[i], target)))
        .filter(|(_, o)| o.walks(target, REPLAY_MIN_STEPS))
        .collect();
    let human: Vec<&(usize, Outcome)> =
        walking.iter().filter(|(_, o)| crate::eval::human_tempo(o.cadence, settings)).collect();
    let distance = |(i, o): &(usize, Outcome)| crate::eval::human_distance(&o.gait, population[*i].body);
    crate::ga::stable_order(human.len(), &|a, b| distance(human[a]).total_cmp(&distance(human[b])))
        .into_iter()
        .map(|k| human[k].0)
        .find(|&i| stable(&population[i], target))
        .or_else(|| walking.iter().map(|(i, _)| *i).find(|&i| stable(&population[i], target)))
        .or(walking.first().map(|(i, _)| *i))
        .unwrap_or_else(|| best_index(fitness).unwrap_or(0))
}

#[cfg(test)]
mod tests;
