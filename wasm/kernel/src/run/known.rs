//! What a run knows already: the outcomes of the genomes it evaluated last and of its archive's
//! walks, by the genome's bytes, so that a generation evaluates only the genomes the run has
//! not seen (an elite carried over, an archive walk brought back, a copy of a parent keep their
//! outcome, to the bit).

use super::{Evolution, Generation};
use crate::archive::Archive;
use crate::eval::Outcome;
use crate::genome::{Genome, GENOME_BYTES};
use crate::trial::Trial;

/// The outcomes a run knows already, by the genome's bytes: those of the generation it last
/// evaluated and those of its archive's walks. A run has one trial for its whole life (`advance`
/// refuses any other), and an evaluation is a pure function of the genome and the trial, so
/// within a run the bytes alone key an outcome, and the outcome found here is the one evaluating
/// the genome again would give, to the bit: an elite carried over, an archive walk brought back,
/// a child that is a copy of its parent keep the outcome they had. A genome seen only in older
/// generations is evaluated again: it is rare (a copy of a parent is a copy of the last
/// generation), and keeping every outcome of a run would hold one per evaluation.
#[derive(Clone, Debug, Default)]
pub(super) struct Known {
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
    pub(super) fn remember(&mut self, population: &[Genome], outcomes: &[Outcome], archive: &Archive) {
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

impl Default for Table {
    fn default() -> Table {
        Table::with_room(0)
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

impl Evolution {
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
}
