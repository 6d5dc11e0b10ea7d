//! The WASM boundary: flat, primitive things only (byte and float arrays, numbers), as the
//! contract in docs/interface.md says. All behaviour lives in the kernel.

use kernel::archive::Archive;
use kernel::eval::{self, Outcome, Settings, Style};
use kernel::ga::{self, Operators};
use kernel::genome::{Genome, GENOME_BYTES};
use kernel::trial::{self as trials, Trial};
use kernel::{Exclusion, METRICS_LEN};
use wasm_bindgen::prelude::*;

/// The message of the last kernel panic: a panic ends in a trap ("RuntimeError: unreachable"),
/// so the hook keeps its text for `lastPanic()` and the page can say what went wrong.
static LAST_PANIC: std::sync::Mutex<String> = std::sync::Mutex::new(String::new());

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console)]
    fn error(message: &str);
}

/// Installed when the module starts: panics are recorded and logged, not lost in the trap.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        let message = format!("the sanwalk kernel failed: {info}");
        error(&message);
        if let Ok(mut last) = LAST_PANIC.lock() {
            *last = message;
        }
    }));
}

/// The last kernel panic's message ("" if none): read it after a call trapped.
#[wasm_bindgen(js_name = lastPanic)]
pub fn last_panic() -> String {
    LAST_PANIC.lock().map(|m| m.clone()).unwrap_or_default()
}

fn genomes(bytes: &[u8]) -> Result<Vec<Genome>, JsError> {
    if !bytes.len().is_multiple_of(GENOME_BYTES) {
        return Err(JsError::new(&format!(
            "a population must be a whole number of {GENOME_BYTES}-byte genomes, got {} bytes",
            bytes.len()
        )));
    }
    bytes
        .chunks(GENOME_BYTES)
        .enumerate()
        .map(|(i, b)| Genome::from_bytes(b).map_err(|e| JsError::new(&format!("genome {i}: {e}"))))
        .collect()
}

fn to_bytes(population: &[Genome]) -> Vec<u8> {
    let mut out = vec![0u8; population.len() * GENOME_BYTES];
    for (g, chunk) in population.iter().zip(out.chunks_mut(GENOME_BYTES)) {
        g.write_bytes(chunk);
    }
    out
}

/// A run's trial from its numbers (`trial()`'s), checked by the kernel.
fn trial_of(numbers: &[f64]) -> Result<Trial, JsError> {
    Trial::from_array(numbers).map_err(|e| JsError::new(&e))
}

/// The settings of one walk of `seconds` at `target` with no style asked (a replay, its frames,
/// its landings, its gait cycle): step length and seconds checked as a run's trial is.
fn walk_at(target: f64, seconds: f64) -> Result<Settings, JsError> {
    Ok(Trial::new(target, seconds, Style::default()).map_err(|e| JsError::new(&e))?.settings().clone())
}

/// A run's trial, made and checked once: the asked step length (m), each evaluation's simulated
/// seconds and the style targets `cadence` (steps/min) and `knee_lift` (degrees), NaN where not
/// asked (`sanwalk evolve --step --cadence --knee-lift`). Returns its `TRIAL_LEN` numbers, which
/// cross to the workers that evaluate the run's generations (`evaluate`) and come back with
/// their metrics (`Evolution.advance`, which refuses any other trial).
#[wasm_bindgen]
pub fn trial(target: f64, seconds: f64, cadence: f64, knee_lift: f64) -> Result<Vec<f64>, JsError> {
    Ok(trial_of(&[target, seconds, cadence, knee_lift])?.to_array().to_vec())
}

/// The step lengths a walk may be asked for, [min, max] m (one rule with the command).
#[wasm_bindgen(js_name = targetRange)]
pub fn target_range() -> Vec<f64> {
    vec![eval::TARGET_MIN, eval::TARGET_MAX]
}

/// The style targets a walk may be asked for: [cadence min, cadence max] steps/min, then
/// [knee lift min, knee lift max] degrees (kernel::eval::CADENCE_RANGE, KNEE_LIFT_RANGE; one
/// rule with `sanwalk evolve --cadence --knee-lift`).
#[wasm_bindgen(js_name = styleRanges)]
pub fn style_ranges() -> Vec<f64> {
    let [c0, c1] = eval::CADENCE_RANGE;
    let [k0, k1] = eval::KNEE_LIFT_RANGE;
    vec![c0, c1, k0, k1]
}

/// The paper's five step lengths (m), our reading.
#[wasm_bindgen(js_name = paperSteps)]
pub fn paper_steps() -> Vec<f64> {
    eval::PAPER_STEPS.to_vec()
}

/// Simulated seconds of one evaluation during evolution, of the replay every shown number
/// comes from, and of the stability check.
#[wasm_bindgen(js_name = evaluationSeconds)]
pub fn evaluation_seconds() -> f64 {
    eval::EVALUATION_SECONDS
}

/// Physics steps per simulated second (kernel::sim::DEFAULT_RATE_HZ, the GA's and the replay's).
#[wasm_bindgen(js_name = rateHz)]
pub fn rate_hz() -> u32 {
    kernel::sim::DEFAULT_RATE_HZ
}

/// Above this cadence (steps per minute) a walk is a hurried shuffle (kernel::eval::HURRIED_CADENCE).
#[wasm_bindgen(js_name = hurriedCadence)]
pub fn hurried_cadence() -> f64 {
    eval::HURRIED_CADENCE
}

/// The fitness's tempo without an asked cadence (steps per minute, kernel::eval::NATURAL_CADENCE)
/// and how far from it (relative, kernel::eval::TEMPO_BAND) a walk is still at a human tempo.
#[wasm_bindgen(js_name = humanTempo)]
pub fn human_tempo() -> Vec<f64> {
    vec![eval::NATURAL_CADENCE, eval::TEMPO_BAND]
}

#[wasm_bindgen(js_name = replaySeconds)]
pub fn replay_seconds() -> f64 {
    eval::REPLAY_SECONDS
}

/// The start (s): faults before it do not count, and the step length and cadence are measured
/// over the steps after it (kernel::gait::SETTLE_SECONDS).
#[wasm_bindgen(js_name = settleSeconds)]
pub fn settle_seconds() -> f64 {
    kernel::gait::SETTLE_SECONDS
}

#[wasm_bindgen(js_name = stableSeconds)]
pub fn stable_seconds() -> f64 {
    eval::STABLE_SECONDS
}

#[wasm_bindgen(js_name = genomeBytes)]
pub fn genome_bytes() -> usize {
    GENOME_BYTES
}

#[wasm_bindgen(js_name = metricsLen)]
pub fn metrics_len() -> usize {
    METRICS_LEN
}

#[wasm_bindgen(js_name = traceColumns)]
pub fn trace_columns() -> usize {
    kernel::Frame::COLUMNS.len()
}

#[wasm_bindgen(js_name = initialPopulation)]
pub fn initial_population(seed: u32, pop: u32) -> Vec<u8> {
    to_bytes(&ga::initial_population(seed as u64, pop as usize))
}

/// Metrics of each genome in the run's `trial` (`trial()`'s numbers), `metricsLen()` f64s each.
#[wasm_bindgen]
pub fn evaluate(population: &[u8], trial: &[f64]) -> Result<Vec<f64>, JsError> {
    let trial = trial_of(trial)?;
    let population = genomes(population)?;
    let mut out = Vec::with_capacity(population.len() * METRICS_LEN);
    for g in &population {
        out.extend_from_slice(&trial.evaluate(g).to_array());
    }
    Ok(out)
}

/// Metrics of one genome over `seconds` (the `replay` command's numbers).
#[wasm_bindgen]
pub fn replay(genome: &[u8], target: f64, seconds: f64) -> Result<Vec<f64>, JsError> {
    let settings = walk_at(target, seconds)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(eval::evaluate(&g, &settings).to_array().to_vec())
}

/// Frames at `fps`, `traceColumns()` f64s each, in the `replay --trace` column order.
#[wasm_bindgen]
pub fn trajectory(genome: &[u8], seconds: f64, fps: u32) -> Result<Vec<f64>, JsError> {
    // The step length only scores a walk; the frames never read it.
    let settings = walk_at(eval::TARGET_MIN, seconds)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    let (frames, _) = eval::trajectory(&g, &settings, fps).map_err(|e| JsError::new(&e))?;
    Ok(frames.iter().flat_map(|f| f.to_array()).collect())
}

/// The network seen working: frames at `fps` over `seconds`, at the `trajectory` frames' times,
/// `networkFrameLen()` f64s each: time, stance (0 left, 1 right), the 20 node outputs as one
/// word (bit s for node s, `networkNodeNames()` order), and the hip_l, knee_l, hip_r, knee_r
/// actuator target angles (rad). The same frames as `sanwalk replay --network`.
#[wasm_bindgen(js_name = networkTrace)]
pub fn network_trace(genome: &[u8], seconds: f64, fps: u32) -> Result<Vec<f64>, JsError> {
    // The step length only scores a walk; the frames never read it.
    let settings = walk_at(eval::TARGET_MIN, seconds)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    let (frames, _) = kernel::network_trace::network_frames(&g, &settings, fps).map_err(|e| JsError::new(&e))?;
    Ok(frames.iter().flat_map(|f| f.to_array()).collect())
}

/// Numbers per frame of `networkTrace`.
#[wasm_bindgen(js_name = networkFrameLen)]
pub fn network_frame_len() -> usize {
    kernel::network_trace::FRAME_LEN
}

/// The 20 nodes' names in the network's numbering (the `--network` CSV's node columns).
#[wasm_bindgen(js_name = networkNodeNames)]
pub fn network_node_names() -> Vec<String> {
    kernel::network_trace::NODE_NAMES.iter().map(|s| s.to_string()).collect()
}

/// The genome's full 20 x 12 weight matrix, mirror expanded (kernel::network::expand_weights):
/// `weights[source * 12 + target]`, sources in node numbering, targets the 12 hidden and actuator
/// nodes (left leg's 6, then the right's: hidden 1-4, hip actuator, knee actuator).
#[wasm_bindgen(js_name = networkWeights)]
pub fn network_weights(genome: &[u8]) -> Result<Vec<i32>, JsError> {
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(kernel::network::expand_weights(&g).iter().flat_map(|c| c.iter().copied()).collect())
}

/// What became of each individual of a generation in its trial (kernel::population::fate):
/// one code each, `fateName(code)` its name (0 walks, 1 not yet a walk, 2 fell, 3 knee
/// buckled, 4 foot in the ground, 5 broke the simulation). `metrics` is `evaluate`'s output.
#[wasm_bindgen(js_name = populationFates)]
pub fn population_fates(metrics: &[f64], target: f64) -> Result<Vec<u8>, JsError> {
    let fates = kernel::population::fates(metrics, target).ok_or_else(|| JsError::new("metrics are not outcomes"))?;
    Ok(fates.iter().map(|&f| f as u8).collect())
}

/// The name of a fate code (`populationFates`).
#[wasm_bindgen(js_name = fateName)]
pub fn fate_name(code: u32) -> String {
    kernel::population::Fate::ALL.get(code as usize).map_or("unknown", |f| f.name()).to_string()
}

/// How many of a generation of `size` are elites, carried over unchanged as the first
/// individuals of the next generation (with the default operators, as the page's runs).
#[wasm_bindgen(js_name = eliteCount)]
pub fn elite_count(size: usize) -> usize {
    kernel::population::elite_count(size, &Operators::default())
}

/// The landings a viewer sees: 5 f64s each, (time s, side 0 = left / 1 = right, x of the
/// landed foot m, forward distance from the stance foot m, kind: `landingName(kind)`, 0 is a
/// step). Footprints come from these; replants (double-support chatter) are left out.
#[wasm_bindgen]
pub fn steps(genome: &[u8], target: f64, seconds: f64) -> Result<Vec<f64>, JsError> {
    let settings = walk_at(target, seconds)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    let (strikes, _) = eval::steps(&g, &settings);
    Ok(strikes.iter().flat_map(|s| [s.time, s.side as u32 as f64, s.at[0], s.length, s.kind as u32 as f64]).collect())
}

/// The name of a landing kind ("step", "stumble", "scuff", "stutter", "replant").
#[wasm_bindgen(js_name = landingName)]
pub fn landing_name(kind: u32) -> String {
    kernel::sim::Landing::from_code(kind).map_or("unknown", |k| k.name()).to_string()
}

/// The name of each of an outcome's `metricsLen()` numbers, in order (the CLI's JSON keys).
#[wasm_bindgen(js_name = metricNames)]
pub fn metric_names() -> Vec<String> {
    kernel::METRIC_NAMES.iter().map(|s| s.to_string()).collect()
}

/// A walk's gait cycle over `seconds`: [points, stance share, band half-width (degrees),
/// hip_l, knee_l, hip_r, knee_r, normal hip, normal knee, people's toe-off, ankle_l, ankle_r,
/// normal ankle] with `points` values for each curve (degrees at 0, 100/points, ... % of the
/// stride from heel strike, people's on the same clock), NaN for a leg without a stride. See
/// kernel::cycle::Cycle.
#[wasm_bindgen(js_name = gaitCycle)]
pub fn gait_cycle(genome: &[u8], target: f64, seconds: f64) -> Result<Vec<f64>, JsError> {
    let settings = walk_at(target, seconds)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(eval::gait_cycle(&g, &settings).0.to_flat())
}

/// The gait cycle as CSV (the `replay --cycle` file): kernel::cycle::Cycle::to_csv.
#[wasm_bindgen(js_name = gaitCycleCsv)]
pub fn gait_cycle_csv(genome: &[u8], target: f64, seconds: f64) -> Result<String, JsError> {
    let settings = walk_at(target, seconds)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(eval::gait_cycle(&g, &settings).0.to_csv())
}

#[wasm_bindgen(js_name = encodeCode)]
pub fn encode_code(genome: &[u8]) -> Result<String, JsError> {
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(g.to_code())
}

#[wasm_bindgen(js_name = decodeCode)]
pub fn decode_code(code: &str) -> Result<Vec<u8>, JsError> {
    let g = Genome::from_code(code).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(g.to_bytes().to_vec())
}

#[wasm_bindgen(js_name = excludedReasonName)]
pub fn excluded_reason_name(code: u32) -> String {
    Exclusion::from_code(code).map_or("unknown", |e| e.name()).to_string()
}

/// The BVH text of a genome's walk: `cycles` > 0 exports that many loopable walk cycles,
/// otherwise `seconds` from the start (see kernel::export for the conventions).
#[wasm_bindgen]
pub fn bvh(genome: &[u8], fps: u32, seconds: f64, cycles: u32) -> Result<String, JsError> {
    let (g, settings, length) = export_of(genome, seconds, cycles)?;
    kernel::export::bvh(&g, &settings, fps, length).map_err(|e| JsError::new(&e))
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

/// Whether a genome walks at `target`: its 20 s replay is not excluded, takes at least 15
/// steps, its mean step length is within 5% of the target, and it makes no faulty landing
/// after the start (kernel::eval::Outcome::walks).
#[wasm_bindgen]
pub fn walks(genome: &[u8], target: f64) -> Result<bool, JsError> {
    if let Some(message) = eval::check_target(target) {
        return Err(JsError::new(&message));
    }
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(trials::walks(&g, target))
}

/// The frames an export covers, `traceColumns()` each: with `cycles` > 0 the loopable walk
/// cycles the BVH exports (from a left heel strike after 2 s), else `seconds` from the start.
#[wasm_bindgen(js_name = clipTrajectory)]
pub fn clip_trajectory(genome: &[u8], fps: u32, seconds: f64, cycles: u32) -> Result<Vec<f64>, JsError> {
    let (g, settings, length) = export_of(genome, seconds, cycles)?;
    let frames = kernel::export::clip(&g, &settings, fps, length).map_err(|e| JsError::new(&e))?;
    Ok(frames.iter().flat_map(|f| f.to_array()).collect())
}

/// An export's genome, settings and length: `cycles` > 0 walk cycles, else `seconds` from the
/// start (kernel::export::Length).
fn export_of(genome: &[u8], seconds: f64, cycles: u32) -> Result<(Genome, Settings, kernel::export::Length), JsError> {
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    let settings = Settings::new(0.5, seconds.max(0.1));
    let length =
        if cycles > 0 { kernel::export::Length::Cycles(cycles) } else { kernel::export::Length::Seconds(seconds) };
    Ok((g, settings, length))
}

/// One run of the GA, a generation at a time (kernel::run::Evolution): the page's run and
/// paper mode use it as `sanwalk evolve` and `sanwalk paper` do. The page evaluates
/// `population()` over its workers and hands the metrics to `advance`.
#[wasm_bindgen(js_name = Evolution)]
pub struct EvolutionRun {
    inner: kernel::run::Evolution,
}

/// What a run is (kernel::run::Config): its seed, population, generations, archive share and
/// trial, all checked once, here: `trial` is the asked step length (m), seconds, cadence and knee
/// lift (NaN where not asked), made into the run's `Trial`, which the run then hands out.
#[wasm_bindgen(js_name = RunConfig)]
pub struct RunConfig {
    inner: kernel::run::Config,
}

#[wasm_bindgen(js_class = RunConfig)]
impl RunConfig {
    #[wasm_bindgen(constructor)]
    pub fn new(seed: u32, pop: u32, generations: u32, archive_share: f64, trial: &[f64]) -> Result<RunConfig, JsError> {
        if pop == 0 || generations == 0 {
            return Err(JsError::new("a run needs at least one genome and one generation"));
        }
        if !(0.0..=0.5).contains(&archive_share) {
            return Err(JsError::new(&format!("archive share {archive_share} is outside 0-0.5")));
        }
        Ok(RunConfig {
            inner: kernel::run::Config {
                body: kernel::BodyKind::Paper,
                seed: seed as u64,
                size: pop as usize,
                generations: generations as u64,
                trial: trial_of(trial)?,
                ops: Operators { archive_share, ..Operators::default() },
                from: None,
            },
        })
    }
}

#[wasm_bindgen(js_class = Evolution)]
impl EvolutionRun {
    /// Generation 0 of the run `config`; `from` (a genome's bytes, or empty) replaces individual
    /// 0 ("evolve from here").
    #[wasm_bindgen(constructor)]
    pub fn new(config: &RunConfig, from: &[u8]) -> Result<EvolutionRun, JsError> {
        let mut config = config.inner.clone();
        if !from.is_empty() {
            config.from = Some(Genome::from_bytes(from).map_err(|e| JsError::new(&e.to_string()))?);
        }
        Ok(EvolutionRun { inner: kernel::run::Evolution::new(config) })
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
    ) -> Result<EvolutionRun, JsError> {
        let archive = Archive::from_parts(archive_genomes, archive_metrics).map_err(|e| JsError::new(&e))?;
        let inner = kernel::run::Evolution::resume(
            config.inner.clone(),
            asked as u64,
            generation as u64,
            genomes(population)?,
            archive,
        )
        .map_err(|e| JsError::new(&e))?;
        Ok(EvolutionRun { inner })
    }

    /// The run's trial (`trial()`'s numbers): what its generations are evaluated at (`evaluate`)
    /// and handed back with to `advance`.
    pub fn trial(&self) -> Vec<f64> {
        self.inner.trial().to_array().to_vec()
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
    /// were evaluated at (a generation evaluated at any other than the run's is refused): returns
    /// the generation's summary [generation, best index, best fitness, mean fitness, archived];
    /// in the last generation the best is the run's result (the kernel's pick).
    pub fn advance(&mut self, trial: &[f64], metrics: &[f64]) -> Result<Vec<f64>, JsError> {
        let at = trial_of(trial)?;
        let outcomes = outcomes(metrics, self.inner.population().len())?;
        let g = self.inner.advance(&at, outcomes).map_err(|e| JsError::new(&e))?;
        Ok(vec![g.index as f64, g.best as f64, g.best_outcome.fitness, g.mean_fitness, g.archived as f64])
    }

    /// "Breed from these": 1-4 favourite genomes (bytes, one after another) become the parents
    /// of the generation the next `advance` breeds (kernel::run::Evolution::pick). Record them
    /// with the generation they were picked at (`generation()`): `sanwalk evolve --picks
    /// K:CODE,...` replays the same run. Picks at the last generation (before or after it is
    /// evaluated) go on past the end, for `moreGenerations()` more.
    pub fn pick(&mut self, favourites: &[u8]) -> Result<(), JsError> {
        self.inner.pick(genomes(favourites)?).map_err(|e| JsError::new(&e))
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
        kernel::export::paper_figure(&gallery, target).map_err(|e| JsError::new(&e))
    }

    /// Distinct walks in the run's archive.
    #[wasm_bindgen(js_name = archiveSize)]
    pub fn archive_size(&self) -> usize {
        self.inner.archive().len()
    }
}

/// One outcome's metrics (`metricsLen()` f64s) as the command's metrics JSON
/// (kernel::eval::metrics_json): what a saved gait's export writes.
#[wasm_bindgen(js_name = metricsJson)]
pub fn metrics_json(metrics: &[f64]) -> Result<String, JsError> {
    let o = Outcome::from_array(metrics).ok_or_else(|| JsError::new("metrics are not an outcome"))?;
    Ok(eval::metrics_json(&o))
}

/// The trajectory CSV of `clipTrajectory`'s frames (kernel::export::trajectory_csv): the
/// same bytes as `sanwalk replay --trace` for the same frames.
#[wasm_bindgen(js_name = trajectoryCsv)]
pub fn trajectory_csv(genome: &[u8], fps: u32, seconds: f64, cycles: u32) -> Result<String, JsError> {
    let (g, settings, length) = export_of(genome, seconds, cycles)?;
    let frames = kernel::export::clip(&g, &settings, fps, length).map_err(|e| JsError::new(&e))?;
    Ok(kernel::export::trajectory_csv(&frames))
}

/// The body the view draws, from the kernel's model: [thigh length, shin length, hip joints'
/// half distance (the skeleton's, the planar model has none), visual toe] in metres, then the
/// pelvis-with-upper-body mass, thigh and shin masses in kg.
#[wasm_bindgen(js_name = bodyDimensions)]
pub fn body_dimensions() -> Vec<f64> {
    let b = kernel::Body::default();
    vec![
        b.thigh.length,
        b.shin.length,
        kernel::export::HIP_HALF_WIDTH,
        kernel::export::TOE,
        b.pelvis_mass,
        b.thigh.mass,
        b.shin.mass,
    ]
}

/// The names of a trajectory frame's `traceColumns()` numbers, in order (kernel::Frame::COLUMNS).
#[wasm_bindgen(js_name = traceColumnNames)]
pub fn trace_column_names() -> Vec<String> {
    kernel::Frame::COLUMNS.iter().map(|s| s.to_string()).collect()
}

/// How many exclusion codes there are (0 is "none"); `excludedReasonName(code)` names each.
#[wasm_bindgen(js_name = exclusionCount)]
pub fn exclusion_count() -> u32 {
    Exclusion::ALL.len() as u32
}

/// How many favourites a person may pick at once (`Evolution.pick`, `--picks`).
#[wasm_bindgen(js_name = maxPicks)]
pub fn max_picks() -> usize {
    kernel::run::MAX_PICKS
}

/// How many generations a run goes on for when the person breeds from picks at its end.
#[wasm_bindgen(js_name = moreGenerations)]
pub fn more_generations() -> u32 {
    kernel::run::MORE_GENERATIONS as u32
}

/// Where a run's picks reach (kernel::run::picks_reach, by the rule `Evolution.pick` extends a
/// run with): for a run of `asked` generations and picks at `generations` (0-based, rising),
/// `[total, kept…]`: the run's generations with the kept picks, then per pick 1 if the run gets
/// to it and 0 if it lies past the end (as `sanwalk evolve --picks` refuses it).
#[wasm_bindgen(js_name = picksReach)]
pub fn picks_reach(asked: u32, generations: &[u32]) -> Result<Vec<u32>, JsError> {
    let at: Vec<u64> = generations.iter().map(|&g| g as u64).collect();
    let reach = kernel::run::picks_reach(asked as u64, &at);
    // Only picks at the ends of a run near u32::MAX generations could take it past (the page
    // counts generations in u32s, as `Evolution.generations()`).
    let total = u32::try_from(reach.generations).map_err(|_| {
        JsError::new(&format!("a run of {} generations is more than a run may have", reach.generations))
    })?;
    Ok(std::iter::once(total).chain(reach.kept.iter().map(|&kept| kept as u32)).collect())
}

/// A stick-figure strip of one stride of the walk (the paper's figure 4), as SVG text
/// (kernel::export::strip_svg): `figures` poses over one walk cycle, side by side.
#[wasm_bindgen(js_name = stripSvg)]
pub fn strip_svg(genome: &[u8], target: f64, figures: usize, title: &str) -> Result<String, JsError> {
    let settings = walk_at(target, eval::REPLAY_SECONDS)?;
    let g = Genome::from_bytes(genome).map_err(|e| JsError::new(&e.to_string()))?;
    kernel::export::strip_svg(&g, &settings, figures, title).map_err(|e| JsError::new(&e))
}
