//! The GA loop, the same natively and in the browser (docs/interface.md): evaluate the whole
//! generation, report it, breed the next once. Who evaluates is the caller's business (threads
//! natively, Web Workers in the browser); results are placed by index, so it cannot matter.

use crate::archive::Archive;
use crate::body::BodyKind;
use crate::eval::{Outcome, Settings, REPLAY_MIN_STEPS};
use crate::ga::{best_index, breed, breed_from_picks, initial_population_for, ranking, Lineage, Operators};
use crate::genome::{Genome, GENOME_BYTES};
use crate::trial::{replay, stable, Trial};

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

/// The outcomes a run knows already, by the genome's bytes: those of the generation it last
/// evaluated and those of its archive's walks. A run has one trial for its whole life (`advance`
/// refuses any other), and an evaluation is a pure function of the genome and the trial, so
/// within a run the bytes alone key an outcome, and the outcome found here is the one evaluating
/// the genome again would give, to the bit: an elite carried over, an archive walk brought back,
/// a child that is a copy of its parent keep the outcome they had. A genome seen only in older
/// generations is evaluated again: it is rare (a copy of a parent is a copy of the last
/// generation), and keeping every outcome of a run would hold one per evaluation.
#[derive(Clone, Debug, Default)]
struct Known {
    genomes: Table,
    /// In the order of `genomes`.
    outcomes: Vec<Outcome>,
}

impl Known {
    fn get(&self, key: &[u8; GENOME_BYTES]) -> Option<&Outcome> {
        self.genomes.get(key).map(|p| &self.outcomes[p])
    }

    /// What a run knows after evaluating `population` (`outcomes`) and filing it in `archive`:
    /// this generation's outcomes, and those of the archive's walks it knew already. A walk of
    /// a resumed run's archive is known only once the run evaluates it itself: the archive was
    /// saved by whatever build ran the run then, whose outcomes this build need not give.
    fn remember(&mut self, population: &[Genome], outcomes: &[Outcome], archive: &Archive) {
        let entries = archive.ranked();
        let mut now = Known { genomes: Table::with_room(population.len() + entries.len()), outcomes: Vec::new() };
        let mut add = |key: [u8; GENOME_BYTES], o: &Outcome| {
            if now.genomes.add(key).1 {
                now.outcomes.push(*o);
            }
        };
        for (g, o) in population.iter().zip(outcomes) {
            add(g.to_bytes(), o);
        }
        for e in entries {
            let key = e.genome.to_bytes();
            if let Some(o) = self.get(&key) {
                add(key, o);
            }
        }
        *self = now;
    }
}

/// Genomes' bytes, each at the position it was added in: a hash table with open addressing
/// (far less code in the kernel's wasm than a map of 90-byte keys).
#[derive(Clone, Debug)]
struct Table {
    keys: Vec<[u8; GENOME_BYTES]>,
    /// For each slot, 1 + the position in `keys` of the key in it, or 0 for none. A power of
    /// two long, more than twice the keys.
    slots: Vec<u32>,
}

impl Default for Table {
    fn default() -> Table {
        Table::with_room(0)
    }
}

impl Table {
    fn with_room(keys: usize) -> Table {
        Table { keys: Vec::with_capacity(keys), slots: vec![0; (2 * keys + 2).next_power_of_two()] }
    }

    /// The slot holding `key`, or the empty slot where it goes.
    fn slot(&self, key: &[u8; GENOME_BYTES]) -> usize {
        let mask = self.slots.len() - 1;
        // A genome's bytes end with its CRC and its last weights: mixed, they spread well.
        let tail = u64::from_le_bytes(key[GENOME_BYTES - 8..].try_into().expect("8 bytes"));
        let mut s = (tail.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 32) as usize & mask;
        while self.slots[s] != 0 && self.keys[self.slots[s] as usize - 1] != *key {
            s = (s + 1) & mask;
        }
        s
    }

    fn get(&self, key: &[u8; GENOME_BYTES]) -> Option<usize> {
        (self.slots[self.slot(key)] as usize).checked_sub(1)
    }

    /// Adds `key` if it is not in yet: its position, and whether it was added.
    fn add(&mut self, key: [u8; GENOME_BYTES]) -> (usize, bool) {
        if 2 * (self.keys.len() + 1) >= self.slots.len() {
            let mut bigger = Table::with_room(2 * self.keys.len());
            for k in self.keys.drain(..) {
                bigger.add(k);
            }
            *self = bigger;
        }
        let s = self.slot(&key);
        match self.slots[s] {
            0 => {
                self.keys.push(key);
                self.slots[s] = self.keys.len() as u32;
                (self.keys.len() - 1, true)
            }
            k => (k as usize - 1, false),
        }
    }
}

/// Where an individual's outcome comes from (`Evolution::sources`).
enum Source {
    /// The run knows it (`Known`'s position).
    Known(usize),
    /// It must be evaluated (`pending`).
    Evaluate,
    /// It is the genome of an earlier individual of the generation, which is evaluated.
    SameAs(usize),
}

/// How many favourites a person may pick at once.
pub const MAX_PICKS: usize = 4;

/// How many generations a run goes on for when the person breeds from picks at its end.
pub const MORE_GENERATIONS: u64 = 20;

/// The run's generations after a pick at generation `at` (0-based) of a run of `generations`:
/// a pick at the last generation goes on past the end for `MORE_GENERATIONS` more, one before it
/// leaves the run as it is, and one past the end is `None` (the run never gets there). The one
/// rule `Evolution::pick` extends a run by and `picks_reach` foresees it with, so the two cannot
/// disagree.
fn reach_after_pick(generations: u64, at: u64) -> Option<u64> {
    if at >= generations {
        None
    } else if at + 1 == generations {
        Some(generations.saturating_add(MORE_GENERATIONS))
    } else {
        Some(generations)
    }
}

/// Where a run's picks reach (`picks_reach`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Reach {
    /// The run's generations with the kept picks: the asked number, plus `MORE_GENERATIONS` for
    /// each kept pick at an end.
    pub generations: u64,
    /// For each pick, in order: whether the run gets to its generation (false: past the end).
    pub kept: Vec<bool>,
}

/// How far a run of `asked` generations goes with picks at `pick_generations` (0-based, rising,
/// as `sanwalk evolve --picks` and a shared link give them), and which of them it gets to, before
/// it runs: walking the picks in order, one at or before the current last generation is kept, and
/// one at it goes on past the end (`reach_after_pick`), so a later pick may lie in generations
/// only an earlier pick made (asked 60, picks 59 and 79: a run of 100). A pick past the current
/// end is not kept and changes nothing (nor do the later ones, which are past it too).
pub fn picks_reach(asked: u64, pick_generations: &[u64]) -> Reach {
    let mut generations = asked;
    let kept = pick_generations
        .iter()
        .map(|&at| match reach_after_pick(generations, at) {
            Some(reached) => {
                generations = reached;
                true
            }
            None => false,
        })
        .collect();
    Reach { generations, kept }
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

    /// The individuals of `population()` whose outcome the run does not know yet, in order: what
    /// needs evaluating. The others are genomes the run evaluated before (`Known`), or the same
    /// genome as an earlier individual of this generation (evaluated once, for both).
    pub fn pending(&self) -> Vec<usize> {
        let sources = self.sources();
        (0..sources.len()).filter(|&i| matches!(sources[i], Source::Evaluate)).collect()
    }

    fn sources(&self) -> Vec<Source> {
        let mut first = Table::with_room(self.population.len());
        let mut firsts = Vec::new();
        let mut source = |(i, g): (usize, &Genome)| {
            let key = g.to_bytes();
            if let Some(p) = self.known.genomes.get(&key) {
                return Source::Known(p);
            }
            match first.add(key) {
                (_, true) => {
                    firsts.push(i);
                    Source::Evaluate
                }
                (p, false) => Source::SameAs(firsts[p]),
            }
        };
        self.population.iter().enumerate().map(&mut source).collect()
    }

    /// Evaluations the run has not made because it knew their outcome (`pending`), in all.
    pub fn saved(&self) -> u64 {
        self.saved
    }

    /// `advance` with the outcomes of `pending()` only, in its order: the other individuals take
    /// the outcome the run knows for their genome. The same report and the same next generation
    /// as `advance` with every individual evaluated.
    pub fn advance_pending(&mut self, at: &Trial, outcomes: Vec<Outcome>) -> Result<Generation, String> {
        let sources = self.sources();
        let pending = sources.iter().filter(|s| matches!(s, Source::Evaluate)).count();
        if outcomes.len() != pending {
            return Err(format!("{} outcomes for the {pending} genomes to evaluate", outcomes.len()));
        }
        let mut given = outcomes.into_iter();
        let mut all: Vec<Outcome> = Vec::with_capacity(sources.len());
        for s in &sources {
            let o = match *s {
                Source::Known(p) => self.known.outcomes[p],
                Source::Evaluate => given.next().expect("one outcome for each pending genome"),
                Source::SameAs(i) => all[i],
            };
            all.push(o);
        }
        let saved = (all.len() - pending) as u64;
        let report = self.advance(at, all)?;
        self.saved += saved;
        Ok(report)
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

    /// The person marks 1-4 favourites: the next generation `advance` breeds has them as its
    /// parents (and keeps them as elites); the run goes on from there. Part of the run: the
    /// same picks at the same generation give the same run (`sanwalk evolve --picks`).
    pub fn pick(&mut self, favourites: Vec<Genome>) -> Result<(), String> {
        if favourites.is_empty() || favourites.len() > MAX_PICKS {
            return Err(format!("pick 1 to {MAX_PICKS} walks, not {}", favourites.len()));
        }
        if favourites.len() > self.config.size {
            return Err("more picks than the population holds".into());
        }
        let generations =
            reach_after_pick(self.config.generations, self.generation).expect("a run's generation is within it");
        if generations > self.config.generations {
            // Picks at the last generation, before or after it is evaluated, go on past the
            // end: the run gets `MORE_GENERATIONS` more, the last of them again an end (the
            // gallery kept, the result picked). The next generation is the same either way.
            self.config.generations = generations;
            self.end_picked = !self.done;
        } else if self.was_an_end(self.generation) {
            // The same picks made again at an end they already went on from (a resumed run).
            self.end_picked = !self.done;
        }
        if self.done {
            let Config { seed, size, ref ops, .. } = self.config;
            let (next, children) = breed_from_picks(seed, self.generation, size, &favourites, ops);
            self.population = next;
            self.bred = Some(Breeding { parents: self.generation, from_picks: true, children });
            self.generation += 1;
            self.done = false;
        } else {
            self.picks = favourites;
        }
        Ok(())
    }

    /// Whether `generation` was the run's last before picks at it went on past it: the asked
    /// last generation, or the last of `MORE_GENERATIONS` more after it, within the run now.
    fn was_an_end(&self, generation: u64) -> bool {
        let after = generation + 1;
        after >= self.asked && after < self.config.generations && (after - self.asked).is_multiple_of(MORE_GENERATIONS)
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
mod tests {
    use super::*;
    use crate::eval::Style;
    use crate::ga::initial_population;

    fn config() -> Config {
        Config {
            seed: 3,
            size: 24,
            generations: 5,
            trial: Trial::new(0.5, 2.0, Style::default()).unwrap(),
            ops: Operators { archive_share: 0.1, ..Operators::default() },
            from: None,
            body: BodyKind::Paper,
        }
    }

    fn evaluate_all(population: &[Genome]) -> Vec<Outcome> {
        let t = config().trial;
        population.iter().map(|g| t.evaluate(g)).collect()
    }

    /// Advances a run with its generation evaluated at the run's own trial.
    fn step(run: &mut Evolution) -> Result<Generation, String> {
        let outcomes = evaluate_all(run.population());
        run.advance(&config().trial, outcomes)
    }

    /// A gene of a genome in genome order (reals, weights, ankle), as a number.
    fn gene(g: &Genome, i: usize) -> i64 {
        use crate::genome::{FREE_WEIGHTS, REAL_COUNT};
        if i < REAL_COUNT {
            g.reals[i] as i64
        } else if i < REAL_COUNT + FREE_WEIGHTS {
            g.weights[i - REAL_COUNT] as i64
        } else {
            g.ankle[i - REAL_COUNT - FREE_WEIGHTS] as i64
        }
    }

    /// The breeding's record is what the GA did: each child is its parents' genes where it says
    /// so, changed exactly where it says mutation changed them; the tournaments' winners are their
    /// fittest entrants; elites are the fittest, unchanged; the last slots the archive's walks;
    /// and a generation bred from picks has them as parents. On both bodies.
    #[test]
    fn the_breeding_record_is_what_the_ga_did() {
        use crate::ga::{gene_count, Origin};
        for body in [BodyKind::Paper, BodyKind::Feet] {
            let config = Config { body, ..config() };
            let mut run = Evolution::new(config.clone());
            assert!(run.breeding().is_none());
            let (mut bred, mut crossed, mut mutated) = (0, 0, 0);
            let mut favourites = Vec::new();
            while !run.is_done() {
                if run.generation() == 3 {
                    favourites = vec![run.population()[2].clone(), run.population()[5].clone()];
                    run.pick(favourites.clone()).unwrap();
                }
                let outcomes = evaluate_all(run.population());
                run.advance(&config.trial, outcomes).unwrap();
                let Some(breeding) = run.breeding() else { break };
                assert_eq!(breeding.parents + 1, run.generation());
                assert_eq!(breeding.from_picks, breeding.parents == 3);
                let fitness: Vec<f64> = run.outcomes().iter().map(|o| o.fitness).collect();
                let parents: Vec<Genome> =
                    if breeding.from_picks { favourites.clone() } else { run.evaluated().to_vec() };
                assert_eq!(breeding.children.len(), run.population().len());
                let order = ranking(&fitness);
                for (i, (l, child)) in breeding.children.iter().zip(run.population()).enumerate() {
                    assert_eq!(l.from_b.len(), gene_count(body));
                    match l.origin {
                        Origin::Elite => assert_eq!((l.a, child), (Some(order[i]), &parents[order[i]])),
                        Origin::Pick => assert_eq!(child, &parents[l.a.unwrap()]),
                        Origin::Immigrant => assert!(run.archive().ranked().iter().any(|e| e.genome == *child)),
                        Origin::Bred => {
                            bred += 1;
                            let a = &parents[l.a.unwrap()];
                            if !breeding.from_picks {
                                // The winner of each tournament is its fittest entrant.
                                let best = |c: &[usize]| {
                                    *c.iter()
                                        .max_by(|&&x, &&y| fitness[x].total_cmp(&fitness[y]).then(y.cmp(&x)))
                                        .unwrap()
                                };
                                assert_eq!(l.a, Some(best(&l.contest_a)));
                                assert_eq!(l.b, (!l.contest_b.is_empty()).then(|| best(&l.contest_b)));
                            }
                            crossed += usize::from(l.b.is_some());
                            for k in 0..gene_count(body) {
                                let from = if l.from_b[k] { &parents[l.b.expect("a gene from b has a b")] } else { a };
                                if l.mutated[k] {
                                    mutated += 1;
                                    assert_ne!(gene(child, k), gene(from, k), "child {i} gene {k}");
                                } else {
                                    assert_eq!(gene(child, k), gene(from, k), "child {i} gene {k}");
                                }
                            }
                        }
                    }
                }
            }
            // The record saw every operator at work.
            assert!(bred > 50 && crossed > 0 && mutated > 0, "{bred} {crossed} {mutated}");
        }
    }

    #[test]
    fn a_resumed_run_ends_where_the_whole_run_ends() {
        let whole = evolve(&config(), |_, population| evaluate_all(population), |_, _| {});
        let mut first = Evolution::new(config());
        for _ in 0..2 {
            let outcomes = evaluate_all(first.population());
            first.advance(&config().trial, outcomes).unwrap();
        }
        let (bytes, metrics) = first.archive().to_parts();
        let archive = Archive::from_parts(&bytes, &metrics).unwrap();
        let mut resumed =
            Evolution::resume(config(), config().generations, first.generation(), first.population().to_vec(), archive)
                .unwrap();
        assert_eq!(resumed.generation(), 2);
        while !resumed.is_done() {
            let outcomes = evaluate_all(resumed.population());
            resumed.advance(&config().trial, outcomes).unwrap();
        }
        let end = resumed.finish();
        assert_eq!(end.population, whole.population);
        assert_eq!(end.best, whole.best);
        assert_eq!(
            end.outcomes.iter().map(|o| o.fitness.to_bits()).collect::<Vec<_>>(),
            whole.outcomes.iter().map(|o| o.fitness.to_bits()).collect::<Vec<_>>()
        );
    }

    /// Outcomes as bits, to compare runs exactly.
    fn bits(outcomes: &[Outcome]) -> Vec<Vec<u64>> {
        outcomes.iter().map(|o| o.to_array().iter().map(|x| x.to_bits()).collect()).collect()
    }

    /// Only the genomes the run does not know are evaluated, and the run is the same, outcome
    /// for outcome and generation for generation, as the run that evaluates every genome: with
    /// archive walks brought back into each generation, with picks, and resumed half-way.
    #[test]
    fn a_run_that_evaluates_only_what_it_does_not_know_is_the_same_run() {
        let config = Config { ops: Operators { archive_share: 0.2, ..Operators::default() }, ..config() };
        let mut whole = Evolution::new(config.clone());
        let mut known = Evolution::new(config.clone());
        let mut evaluations = 0;
        while !whole.is_done() {
            if whole.generation() == 3 {
                let favourites = vec![whole.population()[4].clone(), whole.population()[9].clone()];
                whole.pick(favourites.clone()).unwrap();
                known.pick(favourites).unwrap();
            }
            let pending = known.pending();
            evaluations += pending.len();
            let outcomes = pending.iter().map(|&i| config.trial.evaluate(&known.population()[i])).collect();
            let a = known.advance_pending(&config.trial, outcomes).unwrap();
            let b = step(&mut whole).unwrap();
            assert_eq!((a.best, a.archived), (b.best, b.archived), "generation {}", b.index);
            assert_eq!(a.mean_fitness.to_bits(), b.mean_fitness.to_bits());
            assert_eq!(known.evaluated(), whole.evaluated());
            assert_eq!(bits(&known.outcomes), bits(&whole.outcomes), "generation {}", b.index);
            assert_eq!(known.population(), whole.population());
        }
        let saved = known.saved() as usize;
        assert_eq!(evaluations + saved, config.size * config.generations as usize);
        // Each generation after the first carries at least its elite over, and brings back
        // archive walks (a fifth of 24), evaluated before.
        let elites = crate::population::elite_count(config.size, &config.ops);
        assert!(saved >= elites * (config.generations as usize - 1), "saved {saved}");
        assert_eq!(whole.saved(), 0, "a run handed every outcome saves nothing");

        // Resumed from generation 2, the run evaluates the whole of that generation again (the
        // saved archive's outcomes are not taken on trust) and ends where the whole run ends.
        let mut first = Evolution::new(config.clone());
        for _ in 0..2 {
            let outcomes = first.pending().iter().map(|&i| config.trial.evaluate(&first.population()[i])).collect();
            first.advance_pending(&config.trial, outcomes).unwrap();
        }
        let (genomes, metrics) = first.archive().to_parts();
        let archive = Archive::from_parts(&genomes, &metrics).unwrap();
        let mut resumed = Evolution::resume(config.clone(), 5, 2, first.population().to_vec(), archive).unwrap();
        let distinct = {
            let mut d: Vec<_> = resumed.population().iter().map(Genome::to_bytes).collect();
            d.sort();
            d.dedup();
            d.len()
        };
        assert_eq!(resumed.pending().len(), distinct, "nothing is known on resuming");
        while !resumed.is_done() {
            let outcomes = resumed.pending().iter().map(|&i| config.trial.evaluate(&resumed.population()[i])).collect();
            resumed.advance_pending(&config.trial, outcomes).unwrap();
        }
        let plain = evolve(&config, |t, population| population.iter().map(|g| t.evaluate(g)).collect(), |_, _| {});
        let end = resumed.finish();
        assert_eq!(end.population, plain.population);
        assert_eq!(bits(&end.outcomes), bits(&plain.outcomes));
    }

    /// The same genome twice in a generation is evaluated once; the count of outcomes handed
    /// back is checked against what is pending.
    #[test]
    fn a_genome_twice_in_a_generation_is_evaluated_once() {
        let g = initial_population(7, 1).remove(0);
        let h = initial_population(8, 1).remove(0);
        let population = vec![g.clone(), h.clone(), g.clone(), g, h];
        let config = Config { size: 5, ..config() };
        let mut run = Evolution::resume(config.clone(), 5, 0, population.clone(), Archive::new()).unwrap();
        assert_eq!(run.pending(), vec![0, 1]);
        assert!(run.advance_pending(&config.trial, Vec::new()).unwrap_err().contains("0 outcomes for the 2"));
        let two = vec![config.trial.evaluate(&population[0]), config.trial.evaluate(&population[1])];
        run.advance_pending(&config.trial, two.clone()).unwrap();
        assert_eq!(bits(&run.outcomes), bits(&[two[0], two[1], two[0], two[0], two[1]]));
        assert_eq!(run.saved(), 3);
    }

    #[test]
    fn picks_breed_the_next_generation_and_are_part_of_the_run() {
        let run_with = |picks: bool| {
            let mut run = Evolution::new(config());
            while !run.is_done() {
                let outcomes = evaluate_all(run.population());
                run.advance(&config().trial, outcomes).unwrap();
                if picks && run.generation() == 2 {
                    let favourites = vec![run.evaluated()[3].clone(), run.evaluated()[7].clone()];
                    run.pick(favourites.clone()).unwrap();
                    let outcomes = evaluate_all(run.population());
                    run.advance(&config().trial, outcomes).unwrap();
                    // The favourites lead the bred generation unchanged; the rest descend from them.
                    assert_eq!(run.population()[..2].to_vec(), favourites);
                }
            }
            run.finish()
        };
        let (plain, picked, again) = (run_with(false), run_with(true), run_with(true));
        assert_ne!(plain.population, picked.population, "picks change the run");
        assert_eq!(picked.population, again.population, "the same picks give the same run");
        let mut run = Evolution::new(config());
        assert!(run.pick(Vec::new()).is_err());
        assert!(run.pick(vec![run.population()[0].clone(); 5]).is_err());
    }

    /// "Breed from these" at the end: the run goes on for `MORE_GENERATIONS` more, bred from the
    /// picks, and picking at the last generation before evaluating it gives the same run.
    #[test]
    fn picks_at_the_end_go_on_past_it() {
        let ended = |picks_before: bool| {
            let mut run = Evolution::new(config());
            let mut favourites = Vec::new();
            // Up to the asked end: generation 4 evaluated (the end, or picked at before it).
            let mut end_best = 0;
            while !run.is_done() && run.generation() < 5 {
                if picks_before && run.generation() == 4 {
                    favourites = vec![run.population()[5].clone()];
                    run.pick(favourites.clone()).unwrap();
                }
                let outcomes = evaluate_all(run.population());
                end_best = run.advance(&config().trial, outcomes).unwrap().best;
            }
            if !picks_before {
                favourites = vec![run.evaluated()[5].clone()];
                run.pick(favourites.clone()).unwrap();
            }
            assert!(!run.is_done(), "the run goes on");
            assert_eq!((run.generation(), run.config().generations), (5, 5 + MORE_GENERATIONS));
            assert_eq!(run.population()[0], favourites[0], "the pick leads the bred generation");
            (run, end_best)
        };
        let ((after, after_best), (before, before_best)) = (ended(false), ended(true));
        assert_eq!(after.population(), before.population());
        assert_eq!(after_best, before_best, "the end reports the same best either way");
        let mut run = after;
        while !run.is_done() {
            let outcomes = evaluate_all(run.population());
            run.advance(&config().trial, outcomes).unwrap();
        }
        assert_eq!(run.generation() + 1, 5 + MORE_GENERATIONS);
        assert!(run.advance(&config().trial, evaluate_all(run.population())).is_err(), "an end again");
    }

    /// `picks_reach` foresees what `Evolution::pick` does: a run of 2 with picks before the end
    /// (0), at it (1: on to 22), at the end that pick made (21: on to 42) and past the last end
    /// (42) ends where it said, having met exactly the picks it kept, whether the picks at an end
    /// come before it is evaluated (as `--picks` gives them) or after (as the page's end does).
    #[test]
    fn picks_reach_where_the_run_goes() {
        let asked = 2;
        let at = [0, 1, 1 + MORE_GENERATIONS, 2 + 2 * MORE_GENERATIONS];
        let reach = picks_reach(asked, &at);
        assert_eq!(reach, Reach { generations: 2 + 2 * MORE_GENERATIONS, kept: vec![true, true, true, false] });
        let config = Config { size: 8, generations: asked, ..config() };
        for after_end in [false, true] {
            let mut run = Evolution::new(config.clone());
            let mut met = vec![false; at.len()];
            let mut meet = |run: &mut Evolution, favourite: Genome| {
                if let Some(i) = at.iter().position(|&k| k == run.generation()) {
                    met[i] = true;
                    run.pick(vec![favourite]).unwrap();
                }
            };
            loop {
                let last = run.generation() + 1 == run.config().generations;
                if !(after_end && last) {
                    let favourite = run.population()[1].clone();
                    meet(&mut run, favourite);
                }
                let outcomes = evaluate_all(run.population());
                run.advance(&config.trial, outcomes).unwrap();
                if run.is_done() && after_end {
                    let favourite = run.evaluated()[1].clone();
                    meet(&mut run, favourite);
                }
                if run.is_done() {
                    break;
                }
            }
            assert_eq!(run.config().generations, reach.generations, "after the end: {after_end}");
            assert_eq!(run.generation() + 1, reach.generations);
            assert_eq!(met, reach.kept, "after the end: {after_end}");
        }
        // Past the asked end at once: nothing kept, nothing added; no picks, the asked run.
        assert_eq!(picks_reach(5, &[5, 30]), Reach { generations: 5, kept: vec![false, false] });
        assert_eq!(picks_reach(5, &[]), Reach { generations: 5, kept: Vec::new() });
        assert_eq!(picks_reach(5, &[2]), Reach { generations: 5, kept: vec![true] });
    }

    /// The run's trial is handed out with its generation and handed back with the outcomes: a
    /// generation evaluated at another step length (or other seconds, or other style targets) is
    /// refused, and the run is as it was, so the same generation evaluated at its own trial goes on.
    #[test]
    fn a_generation_evaluated_at_another_trial_is_refused() {
        let mut run = Evolution::new(config());
        step(&mut run).unwrap();
        let ours = run.trial().clone();
        for other in [
            Trial::new(0.6, ours.seconds(), ours.style()).unwrap(),
            Trial::new(ours.target(), 10.0, ours.style()).unwrap(),
            Trial::new(ours.target(), ours.seconds(), Style { cadence: Some(100.0), knee_lift: None }).unwrap(),
        ] {
            let outcomes: Vec<Outcome> = run.population().iter().map(|g| other.evaluate(g)).collect();
            let refused = run.advance(&other, outcomes).unwrap_err();
            assert!(
                refused.contains("generation 1 was evaluated at") && refused.contains(&other.to_string()),
                "{refused}"
            );
            assert_eq!(run.generation(), 1, "a refused generation changes nothing");
        }
        assert_eq!(step(&mut run).unwrap().index, 1);
    }

    #[test]
    fn advance_checks_what_it_is_given() {
        let mut run = Evolution::new(config());
        assert!(run.advance(&config().trial, Vec::new()).is_err(), "no outcomes for 24 genomes");
        for _ in 0..5 {
            let outcomes = evaluate_all(run.population());
            run.advance(&config().trial, outcomes).unwrap();
        }
        assert!(run.is_done());
        assert!(run.advance(&config().trial, evaluate_all(run.population())).is_err(), "a finished run takes no more");
        assert!(
            Evolution::resume(config(), config().generations, 5, initial_population(3, 24), Archive::new()).is_err()
        );
        assert!(
            Evolution::resume(config(), config().generations, 0, initial_population(3, 23), Archive::new()).is_err()
        );
        // The asked generations must be the run's, less whole extensions past an end.
        let extended = Config { generations: 5 + MORE_GENERATIONS, ..config() };
        assert!(Evolution::resume(extended.clone(), 5, 7, initial_population(3, 24), Archive::new()).is_ok());
        for asked in [0, 4, 6, 5 + 2 * MORE_GENERATIONS] {
            let resumed = Evolution::resume(extended.clone(), asked, 7, initial_population(3, 24), Archive::new());
            assert!(resumed.is_err(), "asked {asked}");
        }
    }
}
