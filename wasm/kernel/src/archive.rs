//! Many walks for one step length [paper 5, figure 4]: an archive in the manner of
//! MAP-Elites. Every evaluated genome that walks (not excluded, far enough) at a step length
//! within 10% of the target is filed in a cell by its movement pattern (its swing knee peak in
//! 8° bins, its hip swing in 6° bins) and its cadence (bins 10% wide on a log scale), and each
//! cell keeps its fittest. The gallery is the fittest honest, stable walks whose patterns
//! differ from each other: knee curves at least 8° RMS apart over the stride, or hip curves at
//! least 6° (`gait::pattern_distance`).
//!
//! Filing is in index order and cells are kept in cell order, so the archive is a pure
//! function of the run: the same natively and in the browser.

use crate::eval::{Outcome, Settings, METRICS_LEN};
use crate::gait::pattern_distance;
use crate::genome::{Genome, GENOME_BYTES};
use crate::sim::Exclusion;

/// Most cells kept; past it the least fit cell goes.
pub const CAPACITY: usize = 64;
/// Relative width of a cadence cell, and how close the step length must be to be filed.
pub const DISTINCT: f64 = 0.10;

/// Two walks differ in pattern when their knee curves are this far apart (degrees RMS)...
pub const KNEE_APART: f64 = 8.0;
/// ...or their hip curves this far.
pub const HIP_APART: f64 = 6.0;

#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub genome: Genome,
    /// Its evaluation (the run's trial).
    pub outcome: Outcome,
    /// Whether it walks honestly at the target in its 20 s replay and keeps walking for 120 s,
    /// once checked (the check costs two replays, so it is made once, when the gallery asks).
    pub honest: Option<bool>,
}

#[derive(Clone, Debug, Default)]
pub struct Archive {
    /// Sorted by cell, each cell once (a sorted list: less code in the wasm than a map).
    cells: Vec<(Cell, Entry)>,
}

/// Whether an evaluated walk belongs in the archive for `target`.
pub fn qualifies(o: &Outcome, target: f64, seconds: f64) -> bool {
    o.excluded == Exclusion::None
        && o.steps >= 3
        && o.distance >= 0.8 * target * seconds
        && (o.step_length - target).abs() <= DISTINCT * target
        && o.cadence > 0.0
        && o.gait.strides > 0
}

fn bin(x: f64) -> i32 {
    (libm::log(x) / libm::log1p(DISTINCT)).floor() as i32
}

/// Whether two walks move differently (the gallery's "different").
pub fn differs(a: &Outcome, b: &Outcome) -> bool {
    let (hip, knee) = pattern_distance(&a.gait, &b.gait);
    knee >= KNEE_APART || hip >= HIP_APART
}

/// The paper's figure 4: of these walks, the two that move most differently (their hip and knee
/// curves farthest apart, combined), in order; one walk alone, or none.
pub fn most_different(walks: &[&Outcome]) -> Vec<usize> {
    let mut pair = None;
    let mut widest = -1.0;
    for i in 0..walks.len() {
        for j in i + 1..walks.len() {
            let (hip, knee) = pattern_distance(&walks[i].gait, &walks[j].gait);
            if hip.hypot(knee) > widest {
                widest = hip.hypot(knee);
                pair = Some((i, j));
            }
        }
    }
    match pair {
        Some((i, j)) => vec![i, j],
        None => (0..walks.len()).collect(),
    }
}

/// The largest set of up to `max` walks (given fittest first) that move differently pairwise;
/// of equal sizes, the one first in rank order. A depth-first search in rank
/// order with a size bound; it stops at `max`, and after `SEARCH_BUDGET` tries keeps the best so
/// far, so its time is bounded whatever the archive holds.
pub fn largest_lineup(walks: &[&Outcome], max: usize) -> Vec<usize> {
    if walks.is_empty() || max == 0 {
        return Vec::new();
    }
    let apart: Vec<Vec<bool>> =
        (0..walks.len()).map(|i| (0..walks.len()).map(|j| i != j && differs(walks[i], walks[j])).collect()).collect();
    struct Search<'a> {
        apart: &'a [Vec<bool>],
        max: usize,
        best: Vec<usize>,
        tries: u32,
    }
    impl Search<'_> {
        fn grow(&mut self, lineup: &mut Vec<usize>, candidates: &[usize]) {
            if lineup.len() > self.best.len() {
                self.best = lineup.clone();
            }
            for (k, &c) in candidates.iter().enumerate() {
                if self.best.len() >= self.max
                    || lineup.len() + candidates.len() - k <= self.best.len()
                    || self.tries >= SEARCH_BUDGET
                {
                    return;
                }
                self.tries += 1;
                let next: Vec<usize> = candidates[k + 1..].iter().copied().filter(|&x| self.apart[c][x]).collect();
                lineup.push(c);
                self.grow(lineup, &next);
                lineup.pop();
            }
        }
    }
    let mut search = Search { apart: &apart, max, best: Vec::new(), tries: 0 };
    let all: Vec<usize> = (0..walks.len()).collect();
    search.grow(&mut Vec::new(), &all);
    search.best
}

/// How many lineups `largest_lineup` tries at most.
pub const SEARCH_BUDGET: u32 = 20_000;

/// The archive cell of a walk: cadence, swing knee peak, hip swing.
fn cell(o: &Outcome) -> Cell {
    let hip = &o.gait.hip_cycle;
    let swing = hip.iter().fold(f64::MIN, |a, &b| a.max(b)) - hip.iter().fold(f64::MAX, |a, &b| a.min(b));
    (bin(o.cadence), (o.gait.swing_knee_peak / KNEE_APART).floor() as i32, (swing / HIP_APART).floor() as i32)
}

type Cell = (i32, i32, i32);

impl Archive {
    pub fn new() -> Archive {
        Archive::default()
    }

    pub fn len(&self) -> usize {
        self.cells.len()
    }

    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// File a generation's walks.
    pub fn update(&mut self, population: &[Genome], outcomes: &[Outcome], target: f64, seconds: f64) {
        for (g, o) in population.iter().zip(outcomes) {
            if !qualifies(o, target, seconds) {
                continue;
            }
            let cell = cell(o);
            let entry = || Entry { genome: g.clone(), outcome: *o, honest: None };
            match self.cells.binary_search_by(|(c, _)| c.cmp(&cell)) {
                Ok(at) if o.fitness > self.cells[at].1.outcome.fitness => self.cells[at].1 = entry(),
                Ok(_) => {}
                Err(at) => self.cells.insert(at, (cell, entry())),
            }
        }
        while self.cells.len() > CAPACITY {
            // The least fit cell, the first in cell order on ties.
            let mut worst = 0;
            for (at, (_, e)) in self.cells.iter().enumerate() {
                if e.outcome.fitness.total_cmp(&self.cells[worst].1.outcome.fitness).is_lt() {
                    worst = at;
                }
            }
            self.cells.remove(worst);
        }
    }

    /// Entries from fittest to least fit (ties by cell order).
    pub fn ranked(&self) -> Vec<&Entry> {
        let v: Vec<&Entry> = self.cells.iter().map(|(_, e)| e).collect();
        crate::ga::stable_order(v.len(), &|a, b| v[b].outcome.fitness.total_cmp(&v[a].outcome.fitness))
            .into_iter()
            .map(|i| v[i])
            .collect()
    }

    /// The fittest `k` genomes, to keep breeding from.
    pub fn elites(&self, k: usize) -> Vec<Genome> {
        self.ranked().into_iter().take(k).map(|e| e.genome.clone()).collect()
    }

    /// The gallery [paper 5, figure 4]: up to `max` walks, each walking honestly at `target` in
    /// its 20 s replay and for 120 s (`trial::walks`, `trial::stable`), moving differently from
    /// each other (`differs`): of such lineups the largest, and of those the one whose walks
    /// rank first (`largest_lineup`). The rank puts human walks first: those at a human tempo
    /// for the step length (`eval::human_tempo`, with the run's settings), most human
    /// (`eval::human_distance`) first, then the rest, fittest first. Picking greedily found 3 walks where
    /// a 0.7 m run held 4; the first-ranked honest walk may be left out for a walk like it.
    pub fn gallery(&mut self, max: usize, settings: &Settings) -> Vec<&Entry> {
        let target = settings.target;
        let human = |o: &Outcome| crate::eval::human_tempo(o.cadence, settings);
        let distance = |e: &Entry| crate::eval::human_distance(&e.outcome.gait, e.genome.body);
        let order: Vec<usize> = crate::ga::stable_order(self.cells.len(), &|a, b| {
            let (ea, eb) = (&self.cells[a].1, &self.cells[b].1);
            let (a, b) = (&ea.outcome, &eb.outcome);
            human(b).cmp(&human(a)).then_with(|| {
                if human(a) {
                    distance(ea).total_cmp(&distance(eb))
                } else {
                    b.fitness.total_cmp(&a.fitness)
                }
            })
        });
        let honest: Vec<usize> = order
            .into_iter()
            .filter(|&at| {
                let e = &mut self.cells[at].1;
                *e.honest.get_or_insert_with(|| {
                    crate::trial::walks(&e.genome, target) && crate::trial::stable(&e.genome, target)
                })
            })
            .collect();
        let outcomes: Vec<&Outcome> = honest.iter().map(|&at| &self.cells[at].1.outcome).collect();
        largest_lineup(&outcomes, max).into_iter().map(|i| &self.cells[honest[i]].1).collect()
    }

    /// Genomes (codec bytes) and their metrics, entry by entry in cell order: what crosses the
    /// WASM boundary and what a saved run keeps.
    pub fn to_parts(&self) -> (Vec<u8>, Vec<f64>) {
        let mut bytes = Vec::with_capacity(self.len() * GENOME_BYTES);
        let mut metrics = Vec::with_capacity(self.len() * METRICS_LEN);
        for (_, e) in &self.cells {
            bytes.extend_from_slice(&e.genome.to_bytes());
            metrics.extend_from_slice(&e.outcome.to_array());
        }
        (bytes, metrics)
    }

    /// Rebuild from `to_parts`' output.
    pub fn from_parts(bytes: &[u8], metrics: &[f64]) -> Result<Archive, String> {
        if !bytes.len().is_multiple_of(GENOME_BYTES) || bytes.len() / GENOME_BYTES * METRICS_LEN != metrics.len() {
            return Err("the archive's genomes and metrics do not match in length".into());
        }
        let mut a = Archive::new();
        for (b, m) in bytes.chunks(GENOME_BYTES).zip(metrics.chunks(METRICS_LEN)) {
            let genome = Genome::from_bytes(b).map_err(|e| format!("archive genome: {e}"))?;
            let outcome = Outcome::from_array(m).ok_or("archive metrics are damaged")?;
            let (cell, entry) = (cell(&outcome), Entry { genome, outcome, honest: None });
            // A cell given twice keeps the later entry.
            match a.cells.binary_search_by(|(c, _)| c.cmp(&cell)) {
                Ok(at) => a.cells[at].1 = entry,
                Err(at) => a.cells.insert(at, (cell, entry)),
            }
        }
        Ok(a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    /// A walk with a knee peak of `knee` degrees and a hip curve swinging `hip` degrees.
    fn walk(fitness: f64, cadence: f64, knee: f64, hip: f64) -> Outcome {
        let mut gait = crate::gait::Measures { swing_knee_peak: knee, strides: 8, ..Default::default() };
        for i in 0..crate::gait::PATTERN_POINTS {
            let phase = i as f64 / crate::gait::PATTERN_POINTS as f64;
            gait.hip_cycle[i] = 0.5 * hip * libm::cos(2.0 * core::f64::consts::PI * phase);
            gait.knee_cycle[i] = if phase > 0.5 { knee } else { 10.0 };
        }
        Outcome {
            fitness,
            distance: 5.0,
            steps: 15,
            step_length: 0.5,
            excluded: Exclusion::None,
            time: 10.0,
            cadence,
            knee_range: knee.to_radians(),
            clearance: 0.05,
            speed: 0.5,
            gait,
        }
    }

    #[test]
    fn cells_keep_their_fittest_and_the_gallery_is_distinct() {
        let genomes: Vec<Genome> = (0..5).map(|i| Genome::random(&mut SplitMix64::new(i))).collect();
        let outcomes = [
            walk(5.0, 100.0, 50.0, 40.0),
            walk(6.0, 101.0, 51.0, 41.0), // same cell as the first, fitter
            walk(4.0, 140.0, 50.0, 40.0), // another cadence
            walk(3.0, 100.0, 30.0, 40.0), // another knee pattern
            Outcome { excluded: Exclusion::HipTooLow, ..walk(9.0, 70.0, 50.0, 40.0) },
        ];
        // Patterns: the knee walks are 20° apart over half the stride (14° RMS), the same walk
        // at another cadence does not move differently.
        assert!(differs(&outcomes[0], &outcomes[3]));
        assert!(!differs(&outcomes[0], &outcomes[2]));
        assert!(differs(&outcomes[0], &walk(5.0, 100.0, 50.0, 60.0)), "hip swings 20° apart: 7° RMS");
        let mut a = Archive::new();
        a.update(&genomes, &outcomes, 0.5, 10.0);
        assert_eq!(a.len(), 3, "the fallen walk is not filed");
        // Random genomes do not walk: the gallery keeps only honest, stable walks.
        assert!(a.gallery(6, &Settings::new(0.5, 10.0)).is_empty());
        assert_eq!(a.ranked()[0].genome, genomes[1]);
        let (b, m) = a.to_parts();
        let back = Archive::from_parts(&b, &m).unwrap();
        let key = |x: &Archive| x.ranked().iter().map(|e| (e.genome.clone(), e.outcome)).collect::<Vec<_>>();
        assert_eq!(key(&back), key(&a));
        assert!(Archive::from_parts(&b[1..], &m).is_err());
    }

    /// Knee curves are their peak's difference / sqrt 2 apart (RMS), so walks differ when their
    /// peaks are more than 11.3° apart. Fittest first: 48°, 38°, 58°, 20°, 80°. Taken greedily,
    /// 48° shuts out 38° and 58°: three walks; the largest lineup holds four.
    #[test]
    fn the_lineup_is_the_largest_set_of_different_walks() {
        let walks = [48.0, 38.0, 58.0, 20.0, 80.0].map(|knee| walk(1.0, 100.0, knee, 40.0));
        let refs: Vec<&Outcome> = walks.iter().collect();
        assert!(!differs(&walks[0], &walks[1]) && !differs(&walks[0], &walks[2]) && differs(&walks[1], &walks[2]));
        let mut greedy: Vec<usize> = Vec::new();
        for i in 0..walks.len() {
            if greedy.iter().all(|&j| differs(&walks[i], &walks[j])) {
                greedy.push(i);
            }
        }
        assert_eq!(greedy, [0, 3, 4]);
        assert_eq!(largest_lineup(&refs, 8), [1, 2, 3, 4]);
        assert_eq!(largest_lineup(&refs, 2), [0, 3], "at most two: the pair first in rank order");
        assert!(largest_lineup(&[], 8).is_empty());
    }
}
