//! The genetic algorithm [paper 4, 5]. The paper names no operators; ours:
//! - elitism: the best 2% (at least one) pass unchanged;
//! - selection: tournaments of three, the fitter wins (ties to the lower index);
//! - crossover: uniform, gene by gene, with probability 0.9 (otherwise a copy of one parent);
//! - mutation: each weight becomes another value in -2..=2 with probability 1/60, each real
//!   moves by a normal step of 0.1 of its range with probability 1/10, clamped to its bounds.
//!
//! Child i of generation g+1 draws only from the stream (seed, g + 1, i), and generation 0's
//! individual i from (seed, 0, i): who computes what cannot change the run.

use crate::body::BodyKind;
use crate::genome::{Genome, ANKLE_COUNT, FREE_WEIGHTS, REAL_COUNT};
use crate::rng::SplitMix64;

#[derive(Clone, Debug)]
pub struct Operators {
    pub elite_fraction: f64,
    pub tournament: u32,
    pub crossover: f64,
    pub weight_mutation: f64,
    pub real_mutation: f64,
    pub real_step: f64,
    /// Share of each new generation taken from the archive's fittest distinct walks
    /// (0 = plain elitism).
    pub archive_share: f64,
}

impl Default for Operators {
    fn default() -> Self {
        Operators {
            elite_fraction: 0.02,
            tournament: 3,
            crossover: 0.9,
            weight_mutation: 1.0 / 60.0,
            real_mutation: 0.1,
            real_step: 0.1,
            archive_share: 0.0,
        }
    }
}

/// Generation 0: random genomes, on the paper's body.
pub fn initial_population(seed: u64, size: usize) -> Vec<Genome> {
    initial_population_for(BodyKind::Paper, seed, size)
}

/// Generation 0: random genomes for `body`.
pub fn initial_population_for(body: BodyKind, seed: u64, size: usize) -> Vec<Genome> {
    (0..size).map(|i| Genome::random_for(body, &mut SplitMix64::stream(seed, 0, i as u64))).collect()
}

/// Fitness with NaN as the worst, so that ordering is total.
#[inline]
fn key(f: f64) -> f64 {
    if f.is_nan() {
        f64::NEG_INFINITY
    } else {
        f
    }
}

/// Index of the fittest individual, the lowest index on ties. None for an empty population.
pub fn best_index(fitness: &[f64]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, &f) in fitness.iter().enumerate() {
        if best.is_none_or(|b| key(f) > key(fitness[b])) {
            best = Some(i);
        }
    }
    best
}

/// Indices from fittest to least fit, ties by index.
pub fn ranking(fitness: &[f64]) -> Vec<usize> {
    stable_order(fitness.len(), &|a, b| key(fitness[b]).total_cmp(&key(fitness[a])))
}

/// The indices `0..n` in the order `cmp` puts them, equal ones in index order: a stable sort, so
/// its order is the one any stable sort gives. Every ordering the kernel makes goes through this
/// one function: each `sort_by` would be a copy of the standard library's sort in the wasm.
pub fn stable_order(n: usize, cmp: &dyn Fn(usize, usize) -> std::cmp::Ordering) -> Vec<usize> {
    // Bottom-up merge sort: runs of `width` merged pairwise from `from` into `to`.
    let mut from: Vec<usize> = (0..n).collect();
    let mut to = from.clone();
    let mut width = 1;
    while width < n {
        for start in (0..n).step_by(2 * width) {
            let (mid, end) = ((start + width).min(n), (start + 2 * width).min(n));
            let (mut i, mut j) = (start, mid);
            for slot in &mut to[start..end] {
                // The left run's element goes first unless the right one is strictly before it.
                let left = i < mid && (j >= end || cmp(from[j], from[i]) != std::cmp::Ordering::Less);
                if left {
                    *slot = from[i];
                    i += 1;
                } else {
                    *slot = from[j];
                    j += 1;
                }
            }
        }
        std::mem::swap(&mut from, &mut to);
        width *= 2;
    }
    from
}

/// How one child of a generation came to be, as the breeding made it: the kernel's own record
/// of its operators at work (what a guided look at one generation shows), not a retelling.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lineage {
    pub origin: Origin,
    /// The first parent (the genome the child starts as): an index into the parents'
    /// generation, or into the picks for a generation bred from picks. None for an immigrant.
    pub a: Option<usize>,
    /// The second parent, when crossover happened.
    pub b: Option<usize>,
    /// The tournaments' entrants that chose `a` and `b`, in the order drawn (the winner is the
    /// fittest of each, ties to the lower index); empty for picks, elites and immigrants.
    pub contest_a: Vec<usize>,
    pub contest_b: Vec<usize>,
    /// Gene by gene, in genome order (reals, weights, then the ankle's genes on the body with
    /// feet): whether the gene came from `b`, and whether mutation changed it after.
    pub from_b: Vec<bool>,
    pub mutated: Vec<bool>,
}

/// Where a child of a generation comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Origin {
    /// One of the fittest, passed unchanged.
    Elite = 0,
    /// Selected, crossed (or copied) and mutated.
    Bred = 1,
    /// Taken from the archive's walks.
    Immigrant = 2,
    /// A favourite the person picked, passed unchanged.
    Pick = 3,
}

impl Lineage {
    fn carried(origin: Origin, a: Option<usize>, genes: usize) -> Lineage {
        Lineage {
            origin,
            a,
            b: None,
            contest_a: Vec::new(),
            contest_b: Vec::new(),
            from_b: vec![false; genes],
            mutated: vec![false; genes],
        }
    }
}

/// How many genes a genome of `body` has in genome order (reals, weights, ankle).
pub fn gene_count(body: BodyKind) -> usize {
    REAL_COUNT + FREE_WEIGHTS + if body == BodyKind::Feet { ANKLE_COUNT } else { 0 }
}

/// Breed generation `generation + 1` from `population` (generation `generation`) and its
/// fitness. The new population has the same size.
pub fn next_generation(
    seed: u64,
    generation: u64,
    population: &[Genome],
    fitness: &[f64],
    ops: &Operators,
    immigrants: &[Genome],
) -> Vec<Genome> {
    breed(seed, generation, population, fitness, ops, immigrants).0
}

/// `next_generation` with each child's lineage: the one breeding, so the record is of what the
/// GA did.
pub fn breed(
    seed: u64,
    generation: u64,
    population: &[Genome],
    fitness: &[f64],
    ops: &Operators,
    immigrants: &[Genome],
) -> (Vec<Genome>, Vec<Lineage>) {
    assert_eq!(population.len(), fitness.len());
    let n = population.len();
    if n == 0 {
        return (Vec::new(), Vec::new());
    }
    let order = ranking(fitness);
    let elites = ((n as f64 * ops.elite_fraction) as usize).clamp(1, n);
    let mut next: Vec<Genome> = order[..elites].iter().map(|&i| population[i].clone()).collect();
    let mut lineage: Vec<Lineage> = order[..elites]
        .iter()
        .map(|&i| Lineage::carried(Origin::Elite, Some(i), gene_count(population[i].body)))
        .collect();
    for child in elites..n {
        let mut rng = SplitMix64::stream(seed, generation + 1, child as u64);
        let mut contest_a = Vec::with_capacity(ops.tournament as usize);
        let a = tournament(&mut rng, fitness, ops.tournament, &mut contest_a);
        let mut g = population[a].clone();
        let mut l = Lineage { contest_a, ..Lineage::carried(Origin::Bred, Some(a), gene_count(g.body)) };
        if rng.chance(ops.crossover) {
            let b = tournament(&mut rng, fitness, ops.tournament, &mut l.contest_b);
            uniform_crossover(&mut g, &population[b], &mut rng, &mut l.from_b);
            l.b = Some(b);
        }
        mutate_marking(&mut g, &mut rng, ops, &mut l.mutated);
        next.push(g);
        lineage.push(l);
    }
    let room = n - elites;
    let first = n - immigrants.len().min(room);
    for ((slot, l), g) in next[first..].iter_mut().zip(&mut lineage[first..]).zip(immigrants) {
        *slot = g.clone();
        *l = Lineage::carried(Origin::Immigrant, None, gene_count(g.body));
    }
    (next, lineage)
}

/// Breed generation `generation + 1` from the person's favourites [paper 5: "a person looks and
/// uses the walk they like"]: the picks pass unchanged (as elites), and every other child is a
/// uniform crossover of two picks drawn at random, mutated. Child i draws only from the stream
/// (seed, generation + 1, i), as in `next_generation`.
pub fn next_generation_from_picks(
    seed: u64,
    generation: u64,
    size: usize,
    picks: &[Genome],
    ops: &Operators,
) -> Vec<Genome> {
    breed_from_picks(seed, generation, size, picks, ops).0
}

/// `next_generation_from_picks` with each child's lineage (parents index the picks).
pub fn breed_from_picks(
    seed: u64,
    generation: u64,
    size: usize,
    picks: &[Genome],
    ops: &Operators,
) -> (Vec<Genome>, Vec<Lineage>) {
    assert!(!picks.is_empty() && picks.len() <= size);
    let mut next: Vec<Genome> = picks.to_vec();
    let mut lineage: Vec<Lineage> =
        picks.iter().enumerate().map(|(i, g)| Lineage::carried(Origin::Pick, Some(i), gene_count(g.body))).collect();
    for child in picks.len()..size {
        let mut rng = SplitMix64::stream(seed, generation + 1, child as u64);
        let a = rng.below(picks.len() as u32) as usize;
        let mut g = picks[a].clone();
        let b = rng.below(picks.len() as u32) as usize;
        let mut l = Lineage { b: Some(b), ..Lineage::carried(Origin::Bred, Some(a), gene_count(g.body)) };
        uniform_crossover(&mut g, &picks[b], &mut rng, &mut l.from_b);
        mutate_marking(&mut g, &mut rng, ops, &mut l.mutated);
        next.push(g);
        lineage.push(l);
    }
    (next, lineage)
}

/// Uniform crossover: each gene of `g` becomes `b`'s with probability 1/2 (reals, then weights),
/// marked in `from_b` (genome order).
fn uniform_crossover(g: &mut Genome, b: &Genome, rng: &mut SplitMix64, from_b: &mut [bool]) {
    for i in 0..REAL_COUNT {
        if rng.chance(0.5) {
            g.reals[i] = b.reals[i];
            from_b[i] = true;
        }
    }
    for i in 0..FREE_WEIGHTS {
        if rng.chance(0.5) {
            g.weights[i] = b.weights[i];
            from_b[REAL_COUNT + i] = true;
        }
    }
    // The ankle's genes last, and only where they are read: the paper's body draws the same
    // stream as before there were feet.
    if g.body == BodyKind::Feet {
        for i in 0..ANKLE_COUNT {
            if rng.chance(0.5) {
                g.ankle[i] = b.ankle[i];
                from_b[REAL_COUNT + FREE_WEIGHTS + i] = true;
            }
        }
    }
}

/// A tournament of `size`: the entrants drawn go into `entrants`, the fittest wins (ties to the
/// lower index).
fn tournament(rng: &mut SplitMix64, fitness: &[f64], size: u32, entrants: &mut Vec<usize>) -> usize {
    let mut best = rng.below(fitness.len() as u32) as usize;
    entrants.push(best);
    for _ in 1..size {
        let other = rng.below(fitness.len() as u32) as usize;
        entrants.push(other);
        let (fo, fb) = (key(fitness[other]), key(fitness[best]));
        if fo > fb || (fo == fb && other < best) {
            best = other;
        }
    }
    best
}

pub fn mutate(g: &mut Genome, rng: &mut SplitMix64, ops: &Operators) {
    let mut marks = vec![false; gene_count(g.body)];
    mutate_marking(g, rng, ops, &mut marks);
}

/// `mutate`, marking in `mutated` (genome order) each gene the operator changed.
fn mutate_marking(g: &mut Genome, rng: &mut SplitMix64, ops: &Operators, mutated: &mut [bool]) {
    for (i, w) in g.weights.iter_mut().enumerate() {
        if rng.chance(ops.weight_mutation) {
            // Another of the five values, uniformly.
            let shift = 1 + rng.below(4) as i8;
            *w = (*w + 2 + shift) % 5 - 2;
            mutated[REAL_COUNT + i] = true;
        }
    }
    let reals = g.reals.iter_mut().enumerate();
    let ankle = if g.body == BodyKind::Feet { &mut g.ankle[..] } else { &mut [][..] };
    let ankle = ankle.iter_mut().enumerate().map(|(i, r)| (REAL_COUNT + FREE_WEIGHTS + i, r));
    for (i, r) in reals.chain(ankle) {
        if rng.chance(ops.real_mutation) {
            let step = rng.normalish() * ops.real_step * 65535.0;
            let before = *r;
            *r = (*r as f64 + step).round().clamp(0.0, 65535.0) as u16;
            // A step that rounds to nothing, or pushes a gene at its bound further out, leaves it.
            mutated[i] = *r != before;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn best_index_prefers_lowest_index_and_ignores_nan() {
        assert_eq!(best_index(&[1.0, 3.0, 3.0, f64::NAN]), Some(1));
        assert_eq!(best_index(&[f64::NAN, 0.5]), Some(1));
        assert_eq!(best_index(&[]), None);
    }

    #[test]
    fn elites_survive_and_children_stay_valid() {
        let pop = initial_population(5, 100);
        let fitness: Vec<f64> = (0..100).map(|i| ((i * 37) % 100) as f64).collect();
        let next = next_generation(5, 0, &pop, &fitness, &Operators::default(), &[]);
        assert_eq!(next.len(), 100);
        let top = ranking(&fitness);
        assert_eq!(next[0], pop[top[0]]);
        assert_eq!(next[1], pop[top[1]]);
        for g in &next {
            assert!(g.weights.iter().all(|w| (-2..=2).contains(w)));
            assert_eq!(Genome::from_bytes(&g.to_bytes()).unwrap(), *g);
        }
        // Breeding is a pure function of its inputs.
        assert_eq!(next, next_generation(5, 0, &pop, &fitness, &Operators::default(), &[]));
        assert_ne!(next, next_generation(6, 0, &pop, &fitness, &Operators::default(), &[]));
    }

    /// The kernel's one sort orders as the standard library's stable sort does, ties kept in
    /// index order, NaN fitness last.
    #[test]
    fn stable_order_is_a_stable_sort() {
        let mut rng = SplitMix64::new(9);
        for n in [0, 1, 2, 3, 7, 8, 9, 64, 1000] {
            // Few distinct values: many ties.
            let values: Vec<u32> = (0..n).map(|_| rng.below(5)).collect();
            let mut expected: Vec<usize> = (0..n).collect();
            expected.sort_by(|&a, &b| values[b].cmp(&values[a]));
            assert_eq!(stable_order(n, &|a, b| values[b].cmp(&values[a])), expected, "n = {n}");
        }
        assert_eq!(ranking(&[1.0, f64::NAN, 3.0, 1.0, 3.0]), [2, 4, 0, 3, 1]);
    }

    #[test]
    fn selection_favours_the_fit() {
        // With fitness equal to the index, tournaments of three pick from the top on average.
        let fitness: Vec<f64> = (0..1000).map(|i| i as f64).collect();
        let mut rng = SplitMix64::new(1);
        let mean: f64 =
            (0..10_000).map(|_| tournament(&mut rng, &fitness, 3, &mut Vec::new()) as f64).sum::<f64>() / 10_000.0;
        // The expected maximum of three uniform draws is 3/4 of the range.
        assert!((mean - 750.0).abs() < 15.0, "{mean}");
    }

    #[test]
    fn weight_mutation_never_keeps_the_value_it_changes() {
        let mut rng = SplitMix64::new(2);
        let ops = Operators { weight_mutation: 1.0, real_mutation: 0.0, ..Operators::default() };
        let g0 = Genome::random(&mut rng);
        let mut g = g0.clone();
        mutate(&mut g, &mut rng, &ops);
        for i in 0..FREE_WEIGHTS {
            assert_ne!(g.weights[i], g0.weights[i]);
            assert!((-2..=2).contains(&g.weights[i]));
        }
    }
}
