//! How many evaluations a run does not make because it knows their outcome (`Evolution::pending`),
//! and where the repeated genomes come from.
//!
//! `cargo run --release --manifest-path wasm/Cargo.toml -p sanwalk-kernel --example repeat_study -- 1000 100 1`
//! (population, generations, seed; at 0.5 m, the default operators, as `sanwalk evolve`).
//!
//! Each generation is evaluated whole, on two threads, and handed to two copies of the run: one
//! takes every outcome (`advance`), the other only those of `pending()` (`advance_pending`); the
//! two must agree to the bit, generation by generation. Prints the evaluations saved, the
//! repeats by where the genome was last seen (earlier in the same generation, the generation
//! before, only an older one), and the simulated seconds the saved evaluations would have cost.

use kernel::eval::Style;
use kernel::ga::Operators;
use kernel::run::{Config, Evolution};
use kernel::{Genome, Outcome, Trial, GENOME_BYTES};
use std::collections::BTreeMap;

fn evaluate_all(trial: &Trial, population: &[Genome]) -> Vec<Outcome> {
    let (a, b) = population.split_at(population.len() / 2);
    std::thread::scope(|s| {
        let first = s.spawn(|| a.iter().map(|g| trial.evaluate(g)).collect::<Vec<_>>());
        let second: Vec<Outcome> = b.iter().map(|g| trial.evaluate(g)).collect();
        let mut all = first.join().expect("an evaluation thread");
        all.extend(second);
        all
    })
}

fn main() {
    let args: Vec<u64> = std::env::args().skip(1).map(|a| a.parse().expect("whole numbers")).collect();
    let &[size, generations, seed] = &args[..] else {
        eprintln!("usage: repeat_study POPULATION GENERATIONS SEED");
        std::process::exit(2);
    };
    let trial = Trial::new(0.5, 10.0, Style::default()).expect("the paper's trial");
    let config = Config {
        seed,
        size: size as usize,
        generations,
        trial: trial.clone(),
        ops: Operators::default(),
        from: None,
        body: kernel::BodyKind::Paper,
    };
    let (mut known, mut whole) = (Evolution::new(config.clone()), Evolution::new(config));
    let mut last_seen: BTreeMap<[u8; GENOME_BYTES], u64> = BTreeMap::new();
    let (mut in_generation, mut previous, mut older) = (0u64, 0u64, 0u64);
    let (mut simulated, mut saved_simulated) = (0.0, 0.0);
    while !whole.is_done() {
        let g = whole.generation();
        let mut here = BTreeMap::new();
        for x in whole.population() {
            let bytes = x.to_bytes();
            if here.insert(bytes, ()).is_some() {
                in_generation += 1;
            } else if let Some(&k) = last_seen.get(&bytes) {
                if k + 1 == g {
                    previous += 1;
                } else {
                    older += 1;
                }
            }
        }
        let outcomes = evaluate_all(&trial, whole.population());
        let pending = known.pending();
        let mut is_pending = vec![false; outcomes.len()];
        for &i in &pending {
            is_pending[i] = true;
        }
        for (o, p) in outcomes.iter().zip(&is_pending) {
            simulated += o.time;
            if !p {
                saved_simulated += o.time;
            }
        }
        for x in whole.population() {
            last_seen.insert(x.to_bytes(), g);
        }
        let a = known.advance_pending(&trial, pending.iter().map(|&i| outcomes[i]).collect()).expect("advance");
        let b = whole.advance(&trial, outcomes).expect("advance");
        assert_eq!((a.best, a.mean_fitness.to_bits()), (b.best, b.mean_fitness.to_bits()), "generation {g}");
        assert_eq!(known.population(), whole.population(), "generation {g}");
    }
    let total = size * generations;
    println!(
        "population {size}, {generations} generations, seed {seed}: {} of {total} evaluations saved ({:.2}%), \
         {saved_simulated:.0} of {simulated:.0} simulated s ({:.1}%)",
        known.saved(),
        100.0 * known.saved() as f64 / total as f64,
        100.0 * saved_simulated / simulated
    );
    println!(
        "repeats: {in_generation} earlier in the same generation, {previous} from the generation before, \
         {older} seen only in older generations; distinct genomes {}",
        last_seen.len()
    );
}
