//! One run of the GA a generation at a time (kernel::run): the page's run and paper mode use it
//! as `sanwalk evolve` and `sanwalk paper` do. The page evaluates `population()` over its
//! workers in the run's `trial()` and hands the metrics to `advance`.

use crate::trial::Trial;
use crate::{genome, genomes, js, to_bytes};
use kernel::archive::Archive;
use kernel::eval::{self, Outcome, Style};
use kernel::ga::Operators;
use kernel::genome::Genome;
use kernel::METRICS_LEN;
use wasm_bindgen::prelude::*;

/// What a run is (kernel::run::Config): its seed, population, generations and trial: the asked
/// step length, each evaluation's simulated seconds and the style targets (absent where not
/// asked), made and checked once, here, into the kernel's `Trial` the run holds.
#[wasm_bindgen]
pub struct RunConfig {
    inner: kernel::run::Config,
}

#[wasm_bindgen]
impl RunConfig {
    #[wasm_bindgen(constructor)]
    pub fn new(
        seed: u32,
        pop: u32,
        generations: u32,
        target: f64,
        seconds: f64,
        cadence: Option<f64>,
        knee_lift: Option<f64>,
    ) -> Result<RunConfig, JsError> {
        if pop == 0 || generations == 0 {
            return Err(JsError::new("a run needs at least one genome and one generation"));
        }
        let trial = kernel::trial::Trial::new(target, seconds, Style { cadence, knee_lift }).map_err(js)?;
        Ok(RunConfig {
            inner: kernel::run::Config {
                // The page evolves the paper's body; a link to a walk with feet replays on its own.
                body: kernel::BodyKind::Paper,
                seed: seed as u64,
                size: pop as usize,
                generations: generations as u64,
                trial,
                ops: Operators::default(),
                from: None,
            },
        })
    }
}

/// What `Evolution.advance` says of one evaluated generation (kernel::run::Generation).
#[wasm_bindgen]
pub struct Generation {
    /// The generation taken (0-based).
    pub generation: u32,
    /// Its best individual's index (in the last generation, the kernel's pick: the run's result).
    #[wasm_bindgen(js_name = bestIndex)]
    pub best_index: u32,
    /// The best fitness and the mean.
    pub best: f64,
    pub mean: f64,
    /// Distinct walks in the run's archive so far.
    pub archived: u32,
}

/// Where a run's picks reach (kernel::run::picks_reach): the run's generations with the kept
/// picks, and per pick whether the run gets to it (1) or it lies past the end (0).
#[wasm_bindgen(getter_with_clone)]
pub struct PicksReach {
    pub generations: u32,
    pub kept: Vec<u8>,
}

/// Where a run's picks reach, by the rule `Evolution.pick` extends a run with: a run of `asked`
/// generations and picks at `generations` (0-based, rising), as `sanwalk evolve --picks` refuses
/// a pick past the end.
#[wasm_bindgen(js_name = picksReach)]
pub fn picks_reach(asked: u32, generations: &[u32]) -> Result<PicksReach, JsError> {
    let at: Vec<u64> = generations.iter().map(|&g| g as u64).collect();
    let reach = kernel::run::picks_reach(asked as u64, &at);
    // Only picks at the ends of a run near u32::MAX generations could take it past (the page
    // counts generations in u32s, as `Evolution.generations()`).
    let total = u32::try_from(reach.generations).map_err(|_| {
        JsError::new(&format!("a run of {} generations is more than a run may have", reach.generations))
    })?;
    Ok(PicksReach { generations: total, kept: reach.kept.iter().map(|&kept| kept as u8).collect() })
}

/// How the generation a run evaluates next was bred (kernel::run::Breeding), child by child, in
/// flat arrays: `origin` (0 elite, 1 bred, 2 immigrant, 3 pick), `parents` two per child (-1:
/// none; indices into the parents' generation, or into the picks when `fromPicks`), `contests`
/// `tournament` entrants per parent per child (-1 padded), `genes` `geneCount` per child (bit 0:
/// from the second parent, bit 1: changed by mutation).
#[wasm_bindgen(getter_with_clone)]
pub struct Breeding {
    #[wasm_bindgen(js_name = parentsGeneration)]
    pub parents_generation: u32,
    #[wasm_bindgen(js_name = fromPicks)]
    pub from_picks: bool,
    pub tournament: u32,
    #[wasm_bindgen(js_name = geneCount)]
    pub gene_count: u32,
    /// Of them the real genes first, then the weights (then the ankle's).
    #[wasm_bindgen(js_name = realCount)]
    pub real_count: u32,
    #[wasm_bindgen(js_name = weightCount)]
    pub weight_count: u32,
    pub origin: Vec<u8>,
    pub parents: Vec<i32>,
    pub contests: Vec<i32>,
    pub genes: Vec<u8>,
}

fn breeding(b: &kernel::run::Breeding, tournament: usize) -> Breeding {
    let index = |i: Option<usize>| i.map_or(-1, |i| i as i32);
    let gene_count = b.children.first().map_or(0, |l| l.from_b.len());
    let mut out = Breeding {
        parents_generation: b.parents as u32,
        from_picks: b.from_picks,
        tournament: tournament as u32,
        gene_count: gene_count as u32,
        real_count: kernel::genome::REAL_COUNT as u32,
        weight_count: kernel::genome::FREE_WEIGHTS as u32,
        origin: Vec::with_capacity(b.children.len()),
        parents: Vec::with_capacity(2 * b.children.len()),
        contests: Vec::with_capacity(2 * tournament * b.children.len()),
        genes: Vec::with_capacity(gene_count * b.children.len()),
    };
    for l in &b.children {
        out.origin.push(l.origin as u8);
        out.parents.extend([index(l.a), index(l.b)]);
        for c in [&l.contest_a, &l.contest_b] {
            out.contests.extend((0..tournament).map(|k| index(c.get(k).copied())));
        }
        out.genes.extend(l.from_b.iter().zip(&l.mutated).map(|(&b, &m)| u8::from(b) | (u8::from(m) << 1)));
    }
    out
}

fn outcomes(metrics: &[f64], count: usize) -> Result<Vec<Outcome>, JsError> {
    if metrics.len() != count * METRICS_LEN {
        return Err(JsError::new(&format!("{count} genomes but {} metric values", metrics.len())));
    }
    metrics
        .chunks(METRICS_LEN)
        .map(|m| Outcome::from_array(m).ok_or_else(|| JsError::new("metrics are not finite outcomes")))
        .collect()
}

/// One run of the GA, a generation at a time (kernel::run::Evolution).
#[wasm_bindgen]
pub struct Evolution {
    inner: kernel::run::Evolution,
}

#[wasm_bindgen]
impl Evolution {
    /// Generation 0 of the run `config`; `from` (a genome's bytes, or empty) replaces individual
    /// 0 ("evolve from here").
    #[wasm_bindgen(constructor)]
    pub fn new(config: &RunConfig, from: &[u8]) -> Result<Evolution, JsError> {
        let mut config = config.inner.clone();
        if !from.is_empty() {
            config.from = Some(genome(from)?);
        }
        Ok(Evolution { inner: kernel::run::Evolution::new(config) })
    }

    /// A run saved before evaluating `generation`: its population and its archive's parts.
    /// `config`'s generations are the run's then (more than `asked` when picks at an end went on
    /// past it).
    pub fn resume(
        config: &RunConfig,
        asked: u32,
        generation: u32,
        population: &[u8],
        archive_genomes: &[u8],
        archive_metrics: &[f64],
    ) -> Result<Evolution, JsError> {
        let archive = Archive::from_parts(archive_genomes, archive_metrics).map_err(js)?;
        let inner = kernel::run::Evolution::resume(
            config.inner.clone(),
            asked as u64,
            generation as u64,
            genomes(population)?,
            archive,
        )
        .map_err(js)?;
        Ok(Evolution { inner })
    }

    /// The run's trial: what its generations are evaluated at and handed back with to `advance`.
    pub fn trial(&self) -> Trial {
        Trial::from_kernel(self.inner.trial().clone())
    }

    /// The generation `population()` is (0-based).
    pub fn generation(&self) -> u32 {
        self.inner.generation() as u32
    }

    /// How many generations the run has: the asked number, plus `moreGenerations()` for each
    /// time the person bred from picks at its end.
    pub fn generations(&self) -> u32 {
        self.inner.config().generations as u32
    }

    /// What to evaluate next.
    pub fn population(&self) -> Vec<u8> {
        to_bytes(self.inner.population())
    }

    #[wasm_bindgen(js_name = isDone)]
    pub fn is_done(&self) -> bool {
        self.inner.is_done()
    }

    /// Take the metrics of `population()` (`metricsLen()` each, in order) with the trial they
    /// were evaluated at (a generation evaluated at any other than the run's is refused); in the
    /// last generation the best is the run's result (the kernel's pick).
    pub fn advance(&mut self, trial: &Trial, metrics: &[f64]) -> Result<Generation, JsError> {
        let outcomes = outcomes(metrics, self.inner.population().len())?;
        Ok(self.inner.advance(&trial.inner, outcomes).map_err(js)?.into())
    }

    /// The individuals of `population()` whose outcome the run does not know yet, in order
    /// (kernel::run::Evolution::pending): only these need evaluating; the others are genomes the
    /// run evaluated before (an elite carried over, a copy of a parent) or repeats of an earlier
    /// individual of the generation.
    pub fn pending(&self) -> Vec<u32> {
        self.inner.pending().into_iter().map(|i| i as u32).collect()
    }

    /// `advance` with the metrics of the `pending()` individuals only, in its order, and the trial
    /// they were evaluated at: the others take the outcome the run knows for their genome. The
    /// same summary, and the same run, as `advance` with every individual evaluated.
    #[wasm_bindgen(js_name = advancePending)]
    pub fn advance_pending(&mut self, trial: &Trial, metrics: &[f64]) -> Result<Generation, JsError> {
        let outcomes = outcomes(metrics, self.inner.pending().len())?;
        Ok(self.inner.advance_pending(&trial.inner, outcomes).map_err(js)?.into())
    }

    /// The metrics of the whole generation `advance` last took (`metricsLen()` each, in order).
    #[wasm_bindgen(js_name = evaluatedMetrics)]
    pub fn evaluated_metrics(&self) -> Vec<f64> {
        self.inner.outcomes().iter().flat_map(|o| o.to_array()).collect()
    }

    /// Evaluations the run has not made because it knew their outcome, in all.
    pub fn saved(&self) -> f64 {
        self.inner.saved() as f64
    }

    /// "Breed from these": 1-4 favourite genomes (bytes, one after another) become the parents
    /// of the generation the next `advance` breeds (kernel::run::Evolution::pick). Record them
    /// with the generation they were picked at (`generation()`): `sanwalk evolve --picks
    /// K:CODE,...` replays the same run. Picks at the last generation (before or after it is
    /// evaluated) go on past the end, for `moreGenerations()` more.
    pub fn pick(&mut self, favourites: &[u8]) -> Result<(), JsError> {
        self.inner.pick(genomes(favourites)?).map_err(js)
    }

    /// How the generation to evaluate next was bred from the one `advance` last took (or from
    /// the picks); undefined for generation 0 and a resumed run's first.
    pub fn breeding(&self) -> Option<Breeding> {
        self.inner.breeding().map(|b| breeding(b, self.inner.config().ops.tournament as usize))
    }

    /// The genome at `index` of the generation `advance` last took.
    #[wasm_bindgen(js_name = evaluatedGenome)]
    pub fn evaluated_genome(&self, index: usize) -> Result<Vec<u8>, JsError> {
        let g = self.inner.evaluated().get(index).ok_or_else(|| JsError::new(&format!("no genome {index}")))?;
        Ok(g.to_bytes().to_vec())
    }

    /// The run's archive as parts (genomes, then `archiveMetrics`), for a saved run.
    #[wasm_bindgen(js_name = archiveGenomes)]
    pub fn archive_genomes(&self) -> Vec<u8> {
        self.inner.archive().to_parts().0
    }

    #[wasm_bindgen(js_name = archiveMetrics)]
    pub fn archive_metrics(&self) -> Vec<f64> {
        self.inner.archive().to_parts().1
    }

    /// The gallery: up to `max` distinct honest, stable walks (kernel::archive::Archive::gallery).
    #[wasm_bindgen(js_name = galleryGenomes)]
    pub fn gallery_genomes(&mut self, max: usize) -> Vec<u8> {
        let settings = self.inner.trial().settings().clone();
        let g: Vec<Genome> =
            self.inner.archive_mut().gallery(max, &settings).iter().map(|e| e.genome.clone()).collect();
        to_bytes(&g)
    }

    /// ...and their metrics (their evaluations, as filed), `metricsLen()` each.
    #[wasm_bindgen(js_name = galleryMetrics)]
    pub fn gallery_metrics(&mut self, max: usize) -> Vec<f64> {
        let settings = self.inner.trial().settings().clone();
        self.inner.archive_mut().gallery(max, &settings).iter().flat_map(|e| e.outcome.to_array()).collect()
    }

    /// The paper's figure 4 from the gallery of `max` walks: which two move most differently,
    /// as indices into the gallery's order (one index if it holds one walk, none if empty).
    #[wasm_bindgen(js_name = figurePair)]
    pub fn figure_pair(&mut self, max: usize) -> Vec<u32> {
        let settings = self.inner.trial().settings().clone();
        let gallery = self.inner.archive_mut().gallery(max, &settings);
        let outcomes: Vec<&eval::Outcome> = gallery.iter().map(|e| &e.outcome).collect();
        kernel::archive::most_different(&outcomes).into_iter().map(|i| i as u32).collect()
    }

    /// ...and the figure as SVG: the two walks' stick-figure strips of one stride, titled with
    /// their 20 s replays' measures (the same file as `sanwalk paper --figures DIR` writes).
    #[wasm_bindgen(js_name = figureSvg)]
    pub fn figure_svg(&mut self, max: usize) -> Result<String, JsError> {
        let settings = self.inner.trial().settings().clone();
        let target = settings.target;
        let gallery: Vec<(Genome, eval::Outcome)> =
            self.inner.archive_mut().gallery(max, &settings).iter().map(|e| (e.genome.clone(), e.outcome)).collect();
        kernel::export::paper_figure(&gallery, target).map_err(js)
    }

    /// Distinct walks in the run's archive.
    #[wasm_bindgen(js_name = archiveSize)]
    pub fn archive_size(&self) -> usize {
        self.inner.archive().len()
    }
}

/// A generation's summary as the page reads it.
impl From<kernel::run::Generation> for Generation {
    fn from(g: kernel::run::Generation) -> Generation {
        Generation {
            generation: g.index as u32,
            best_index: g.best as u32,
            best: g.best_outcome.fitness,
            mean: g.mean_fitness,
            archived: g.archived as u32,
        }
    }
}
