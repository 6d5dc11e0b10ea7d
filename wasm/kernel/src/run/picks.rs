//! The person's picks [paper 5]: 1 to 4 favourites that breed the next generation, and where
//! picks take a run (a pick at the last generation goes on past it), foreseen before the run as
//! the run itself goes.

use super::{Breeding, Config, Evolution};
use crate::ga::breed_from_picks;
use crate::genome::Genome;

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
}
