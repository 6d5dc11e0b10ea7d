//! Selection seen working: what became of each individual of a generation, in the
//! words a population view colours its dots by, and which of the next generation are the
//! elites the GA carried over unchanged.

use crate::eval::{Outcome, EVALUATION_SECONDS, REPLAY_MIN_STEPS, REPLAY_SECONDS};
use crate::ga::Operators;
use crate::sim::Exclusion;

/// What became of one individual in its trial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fate {
    /// Walks at the target: `Outcome::walks` with the replay's steps per second.
    Walks = 0,
    /// Stayed up to the end of the trial but does not walk at the target yet.
    NotYet = 1,
    /// The hip fell below 0.7 of the leg length.
    Fell = 2,
    /// A knee fell below 0.3 of the leg length.
    KneeBuckled = 3,
    /// A foot went into the ground.
    FootInGround = 4,
    /// The simulation blew up.
    BrokeSimulation = 5,
}

impl Fate {
    pub const ALL: [Fate; 6] =
        [Fate::Walks, Fate::NotYet, Fate::Fell, Fate::KneeBuckled, Fate::FootInGround, Fate::BrokeSimulation];

    pub fn name(self) -> &'static str {
        match self {
            Fate::Walks => "walks",
            Fate::NotYet => "not yet a walk",
            Fate::Fell => "fell",
            Fate::KneeBuckled => "knee buckled",
            Fate::FootInGround => "foot in the ground",
            Fate::BrokeSimulation => "broke the simulation",
        }
    }
}

/// Steps a trial of `seconds` must take to walk: the replay's `REPLAY_MIN_STEPS` per
/// `REPLAY_SECONDS`, for the trial's length (8 in the GA's 10 s trial).
pub fn min_steps(seconds: f64) -> u32 {
    (REPLAY_MIN_STEPS as f64 * seconds / REPLAY_SECONDS).ceil() as u32
}

/// What became of an individual whose trial of `seconds` gave `o`, asked for `target`.
pub fn fate(o: &Outcome, target: f64, seconds: f64) -> Fate {
    match o.excluded {
        Exclusion::HipTooLow => Fate::Fell,
        Exclusion::KneeTooLow => Fate::KneeBuckled,
        Exclusion::Sank => Fate::FootInGround,
        Exclusion::Unstable => Fate::BrokeSimulation,
        Exclusion::None if o.walks(target, min_steps(seconds)) => Fate::Walks,
        Exclusion::None => Fate::NotYet,
    }
}

/// The fate of each individual in a generation's metrics (`METRICS_LEN` f64s each), from the
/// GA's trial; `None` if the metrics are not whole outcomes.
pub fn fates(metrics: &[f64], target: f64) -> Option<Vec<Fate>> {
    if !metrics.len().is_multiple_of(crate::METRICS_LEN) {
        return None;
    }
    metrics
        .chunks(crate::METRICS_LEN)
        .map(|m| Outcome::from_array(m).map(|o| fate(&o, target, EVALUATION_SECONDS)))
        .collect()
}

/// How many of a generation of `size` are elites: the first individuals of the next
/// generation, the fittest carried over unchanged (`ga::next_generation`'s rule).
pub fn elite_count(size: usize, ops: &Operators) -> usize {
    if size == 0 {
        return 0;
    }
    ((size as f64 * ops.elite_fraction) as usize).clamp(1, size)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::{evaluate, Settings};
    use crate::ga::{initial_population, next_generation, ranking};

    #[test]
    fn the_elites_lead_the_next_generation_unchanged() {
        let ops = Operators::default();
        let population = initial_population(3, 120);
        let settings = Settings::new(0.5, 2.0);
        let fitness: Vec<f64> = population.iter().map(|g| evaluate(g, &settings).fitness).collect();
        let next = next_generation(3, 0, &population, &fitness, &ops, &[]);
        let e = elite_count(population.len(), &ops);
        assert_eq!(e, 2);
        for (k, &i) in ranking(&fitness)[..e].iter().enumerate() {
            assert_eq!(next[k], population[i], "elite {k}");
        }
        assert_eq!(elite_count(10, &ops), 1, "at least one");
        assert_eq!(elite_count(0, &ops), 0);
    }

    #[test]
    fn random_walkers_meet_every_early_fate_and_the_metrics_round_trip() {
        let population = initial_population(1, 300);
        let settings = Settings::new(0.5, EVALUATION_SECONDS);
        let metrics: Vec<f64> = population.iter().flat_map(|g| evaluate(g, &settings).to_array()).collect();
        let all = fates(&metrics, 0.5).unwrap();
        assert_eq!(all.len(), 300);
        for (f, m) in all.iter().zip(metrics.chunks(crate::METRICS_LEN)) {
            let o = Outcome::from_array(m).unwrap();
            assert_eq!(*f == Fate::Walks || *f == Fate::NotYet, o.excluded == Exclusion::None);
        }
        assert!([Fate::Fell, Fate::KneeBuckled, Fate::FootInGround].iter().all(|f| all.contains(f)));
        assert!(fates(&metrics[..5], 0.5).is_none());
        assert_eq!(min_steps(10.0), 8);
        assert_eq!(min_steps(REPLAY_SECONDS), REPLAY_MIN_STEPS);
    }

    #[test]
    fn a_walk_of_the_paper_run_walks_in_its_trial() {
        let text =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/runs/paper-small-seed1.json"))
                .unwrap();
        let at = text.find("\"target\": 0.5").unwrap();
        // Each run's "code" follows its "target".
        let from = at + text[at..].find("\"code\": \"").unwrap() + 9;
        let g = crate::Genome::from_code(&text[from..from + crate::genome::PAPER_CODE_CHARS]).unwrap();
        let o = evaluate(&g, &Settings::new(0.5, EVALUATION_SECONDS));
        assert_eq!(fate(&o, 0.5, EVALUATION_SECONDS), Fate::Walks);
        assert_eq!(fate(&o, 0.8, EVALUATION_SECONDS), Fate::NotYet, "not at a step length it was not evolved for");
    }
}
