//! Evaluation [paper 4]: simulate a genome from the fixed starting pose for a fixed time and
//! score it. Excluded as unnatural: a hip or knee that gets too low, a state that stops being
//! finite (the walk stops there). Distance above a threshold earns a high score, and a mean
//! step length close to the one asked for earns more.

use crate::body::Body;
use crate::dynamics::{Pose, Side};
use crate::gait::{Cycle, GaitTally, Measures, PATTERN_POINTS, SETTLE_SECONDS};
use crate::genome::Genome;
use crate::sim::{Exclusion, Landing, Strike, DEFAULT_RATE_HZ};
use crate::walk::Walk;

/// What an evaluation needs besides the genome.
#[derive(Clone, Debug)]
pub struct Settings {
    /// The step length the user asked for (m).
    pub target: f64,
    /// Simulated time (s); the paper's fixed time, read as 10 s.
    pub seconds: f64,
    pub rate_hz: u32,
    pub body: Body,
    /// Style targets (cadence, knee lift); the default asks for a natural walk.
    pub style: Style,
}

impl Settings {
    pub fn new(target: f64, seconds: f64) -> Settings {
        Settings { target, seconds, rate_hz: DEFAULT_RATE_HZ, body: Body::default(), style: Style::default() }
    }
}

/// Optional style targets beside the step length, as an animator asks for them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Style {
    /// Steps per minute; None: a natural cadence (`NATURAL_CADENCE`).
    pub cadence: Option<f64>,
    /// Swing knee peak (degrees); None: as much as people bend it (rewarded up to 55°).
    pub knee_lift: Option<f64>,
}

/// The cadences (steps per minute) and knee lifts (degrees) that can be asked for.
pub const CADENCE_RANGE: [f64; 2] = [crate::gait::SLOWEST_CADENCE, 160.0];
pub const KNEE_LIFT_RANGE: [f64; 2] = [20.0, 80.0];

impl Style {
    /// Why these style targets cannot be asked for, or None.
    pub fn check(&self) -> Option<String> {
        let out = |x: Option<f64>, [lo, hi]: [f64; 2]| x.is_some_and(|x| !(lo..=hi).contains(&x));
        if out(self.cadence, CADENCE_RANGE) {
            return Some(format!(
                "cadence {} steps/min is outside {}-{}",
                self.cadence.unwrap(),
                CADENCE_RANGE[0],
                CADENCE_RANGE[1]
            ));
        }
        if out(self.knee_lift, KNEE_LIFT_RANGE) {
            return Some(format!(
                "knee lift {}° is outside {}-{}°",
                self.knee_lift.unwrap(),
                KNEE_LIFT_RANGE[0],
                KNEE_LIFT_RANGE[1]
            ));
        }
        None
    }
}

/// The numbers of one simulated walk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    pub fitness: f64,
    /// Forward travel of the hip (m).
    pub distance: f64,
    /// Landings that were steps (`Landing::Step`).
    pub steps: u32,
    /// Mean step length over the steps after the start's `SETTLE_SECONDS` (m; with fewer than
    /// two such steps, over the steps after the first; 0 with fewer than two steps). A step's
    /// length is the forward distance from the stance foot's footprint to the landing foot.
    pub step_length: f64,
    pub excluded: Exclusion,
    /// Simulated time before the end or the exclusion (s).
    pub time: f64,
    /// Steps per minute, over the steps after the start's `SETTLE_SECONDS`: (steps - 1) over
    /// the time from the first of them to the last (with fewer than three, steps over `time`).
    pub cadence: f64,
    /// Range of knee flexion over both legs after the first second (rad).
    pub knee_range: f64,
    /// Mean over steps of the swing foot's highest point (m).
    pub clearance: f64,
    /// Mean forward speed of the hip (m/s).
    pub speed: f64,
    /// The gait measures (`gait.rs`).
    pub gait: Measures,
}

/// Number of f64s per outcome in flat arrays (the WASM boundary, the CLI's JSON).
pub const METRICS_LEN: usize = 29 + 2 * PATTERN_POINTS;

/// The name of each number of `Outcome::to_array`, in order: the CLI's JSON keys and the page's
/// metric names (docs/interface.md). Angles in degrees, lengths in metres, shares in 0..1.
pub const METRIC_NAMES: [&str; METRICS_LEN] = [
    "fitness",
    "distance",
    "steps",
    "step_length",
    "excluded",
    "time",
    "cadence",
    "knee_range",
    "clearance",
    "speed",
    "swing_knee_peak",
    "knee_at_strike",
    "stance_knee",
    "mid_swing_clearance",
    "cleared_share",
    "scuff_share",
    "stumbles",
    "scuffs",
    "stutters",
    "replants",
    "late_faults",
    "asymmetry",
    "step_cv",
    "stance_share",
    "hip_rms",
    "knee_rms",
    "human_rms",
    "strides",
    "pelvis_torque",
    "hip_cycle_0",
    "hip_cycle_10",
    "hip_cycle_20",
    "hip_cycle_30",
    "hip_cycle_40",
    "hip_cycle_50",
    "hip_cycle_60",
    "hip_cycle_70",
    "hip_cycle_80",
    "hip_cycle_90",
    "knee_cycle_0",
    "knee_cycle_10",
    "knee_cycle_20",
    "knee_cycle_30",
    "knee_cycle_40",
    "knee_cycle_50",
    "knee_cycle_60",
    "knee_cycle_70",
    "knee_cycle_80",
    "knee_cycle_90",
];

/// An outcome as a JSON object: every metric under its `METRIC_NAMES` name, in order, with the
/// exclusion as `walked` (bool) and `excluded_reason` (its name, or null) in place of its code,
/// and counts as whole numbers. The command's JSON and the page's saved gaits write this.
pub fn metrics_json(o: &Outcome) -> String {
    let mut out = String::from("{");
    for (i, (name, value)) in METRIC_NAMES.iter().zip(o.to_array()).enumerate() {
        if i > 0 {
            out.push(',');
        }
        if *name == "excluded" {
            let reason =
                if o.excluded == Exclusion::None { "null".to_string() } else { format!("\"{}\"", o.excluded.name()) };
            out.push_str(&format!("\"walked\":{},\"excluded_reason\":{reason}", o.excluded == Exclusion::None));
        } else if COUNT_METRICS.contains(name) {
            out.push_str(&format!("\"{name}\":{}", value as u64));
        } else {
            // Rust prints the shortest text that reads back as the same f64 (finite always).
            out.push_str(&format!("\"{name}\":{value:?}"));
        }
    }
    out.push('}');
    out
}

/// The metrics that are counts (whole numbers).
pub const COUNT_METRICS: [&str; 7] = ["steps", "stumbles", "scuffs", "stutters", "replants", "late_faults", "strides"];

impl Outcome {
    pub fn to_array(&self) -> [f64; METRICS_LEN] {
        let g = &self.gait;
        let mut out = [0.0; METRICS_LEN];
        let head = [
            self.fitness,
            self.distance,
            self.steps as f64,
            self.step_length,
            self.excluded as u32 as f64,
            self.time,
            self.cadence,
            self.knee_range,
            self.clearance,
            self.speed,
            g.swing_knee_peak,
            g.knee_at_strike,
            g.stance_knee,
            g.mid_swing_clearance,
            g.cleared_share,
            g.scuff_share,
            g.stumbles as f64,
            g.scuffs as f64,
            g.stutters as f64,
            g.replants as f64,
            g.late_faults as f64,
            g.asymmetry,
            g.step_cv,
            g.stance_share,
            g.hip_rms,
            g.knee_rms,
            g.human_rms,
            g.strides as f64,
            g.pelvis_torque,
        ];
        out[..head.len()].copy_from_slice(&head);
        out[head.len()..head.len() + PATTERN_POINTS].copy_from_slice(&g.hip_cycle);
        out[head.len() + PATTERN_POINTS..].copy_from_slice(&g.knee_cycle);
        out
    }

    /// The inverse of `to_array`; None if the numbers cannot be an outcome.
    pub fn from_array(m: &[f64]) -> Option<Outcome> {
        if m.len() != METRICS_LEN || m.iter().any(|x| !x.is_finite()) || m[2] < 0.0 {
            return None;
        }
        let count = |x: f64| if x >= 0.0 { Some(x as u32) } else { None };
        Some(Outcome {
            fitness: m[0],
            distance: m[1],
            steps: m[2] as u32,
            step_length: m[3],
            excluded: Exclusion::from_code(m[4] as u32)?,
            time: m[5],
            cadence: m[6],
            knee_range: m[7],
            clearance: m[8],
            speed: m[9],
            gait: Measures {
                swing_knee_peak: m[10],
                knee_at_strike: m[11],
                stance_knee: m[12],
                mid_swing_clearance: m[13],
                cleared_share: m[14],
                scuff_share: m[15],
                stumbles: count(m[16])?,
                scuffs: count(m[17])?,
                stutters: count(m[18])?,
                replants: count(m[19])?,
                late_faults: count(m[20])?,
                asymmetry: m[21],
                step_cv: m[22],
                stance_share: m[23],
                hip_rms: m[24],
                knee_rms: m[25],
                human_rms: m[26],
                strides: count(m[27])?,
                pelvis_torque: m[28],
                hip_cycle: m[29..29 + PATTERN_POINTS].try_into().ok()?,
                knee_cycle: m[29 + PATTERN_POINTS..].try_into().ok()?,
            },
        })
    }

    /// Whether this walk, simulated for the replay time, walks honestly at `target`: not
    /// excluded, at least `min_steps` steps, mean step length within `STEP_TOLERANCE` of the
    /// target, and no faulty landing (stumble, scuff, stutter) after the start.
    pub fn walks(&self, target: f64, min_steps: u32) -> bool {
        self.excluded == Exclusion::None
            && self.steps >= min_steps
            && (self.step_length - target).abs() <= STEP_TOLERANCE * target
            && self.gait.late_faults == 0
    }
}

/// The step lengths a walk may be asked for (m), for the leg of 0.86 m: the same rule for the
/// command, the page's form and the WASM boundary.
pub const TARGET_MIN: f64 = 0.2;
pub const TARGET_MAX: f64 = 0.9;

/// The paper gives no step lengths; these five are our reading [model 7].
pub const PAPER_STEPS: [f64; 5] = [0.30, 0.40, 0.50, 0.60, 0.70];

/// Simulated time of one evaluation during evolution (s): the paper's fixed time [model 6].
pub const EVALUATION_SECONDS: f64 = 10.0;

/// Why a step length cannot be asked for, or None.
pub fn check_target(target: f64) -> Option<String> {
    if (TARGET_MIN..=TARGET_MAX).contains(&target) {
        None
    } else {
        Some(format!("step length {target} m is outside {TARGET_MIN}-{TARGET_MAX} m"))
    }
}

/// How close to the target a walk's step length must be to walk at it (relative).
pub const STEP_TOLERANCE: f64 = 0.05;

/// How long a walk must keep walking to count as stable (s): a loop an animator can export.
pub const STABLE_SECONDS: f64 = 120.0;

/// Steps a 20 s replay must take to count as walking.
pub const REPLAY_MIN_STEPS: u32 = 15;
/// The replay's length (s).
pub const REPLAY_SECONDS: f64 = 20.0;

/// The score. How the paper's terms combine is ours [model 6]; it is shaped so a GA can climb
/// from random nets: first survive, then move forward, then step, then walk far enough, then
/// match the step length, then walk as people do. Every term is bounded, so the fitness is
/// finite for every genome. Only steps pay: the walking distance is the sum of the steps'
/// lengths, every faulty landing (stumble, scuff, stutter) after the start divides the
/// step-length, walking and style terms, and style pays only as far as the step length matches
/// (docs/model.md, "Fitness", with the measurements behind each term).
pub fn fitness(o: &Outcome, settings: &Settings) -> f64 {
    let (target, seconds, asked) = (settings.target, settings.seconds, &settings.style);
    let alive = o.time / seconds;
    // Walking means covering, in the fixed time, 0.8 steps a second at the asked step length.
    let threshold = 0.8 * target * seconds;
    let progress = (o.distance / threshold).clamp(-1.0, 1.0);
    let g = &o.gait;
    // A faulty landing is still a try at a step: half a step's credit here, and only here, is
    // the slope a random net climbs on (with steps alone the GA stood still: measured).
    let faults = (g.stumbles + g.scuffs + g.stutters) as f64;
    let stepping = ((o.steps as f64 + 0.5 * faults) / seconds).min(1.0);
    let honest = 1.0 / (1.0 + g.late_faults as f64);
    let matching = if o.steps >= 3 {
        let e = (o.step_length - target) / target;
        // The widest term is the slope from a walk at half again the step length: with the
        // step length measured after the start, 0.3 m runs otherwise settled at 0.45-0.48 m
        // (docs/model.md, "How the fitness was chosen").
        0.5 * libm::exp(-(e / 0.6) * (e / 0.6))
            + libm::exp(-(e / 0.25) * (e / 0.25))
            + 2.0 * libm::exp(-(e / 0.05) * (e / 0.05))
    } else {
        0.0
    };
    // An asked cadence scales the step-length match too: a walk at the step length but twice
    // the tempo keeps a tenth of it, so the GA leaves a quick walk it found first for a slower
    // one (the cadence terms measured: docs/model.md, "Style targets").
    let matching = match asked.cadence {
        Some(cadence) if o.steps >= 3 => {
            let c = (o.cadence - cadence) / (0.08 * cadence);
            matching * (0.1 + 0.9 / (1.0 + c * c))
        }
        _ => matching,
    };
    let stepped = o.step_length * o.steps.saturating_sub(1) as f64;
    let walking = o.excluded == Exclusion::None && stepped >= threshold;
    let weight = if walking { 1.0 } else { 0.25 };
    let style = if walking {
        // Human walking keeps to 90-130 steps a minute; left alone, the GA favours a quick
        // shuffle (about 200 a minute), which looks nothing like a walk.
        let natural = match asked.cadence {
            // An asked cadence is met within 10%; the wide shoulder is the slope a walk at twice
            // the tempo climbs on. Width and weight chosen over nine variants (docs/model.md,
            // "Style targets"; `node scripts/variety-targets.mjs --run` re-measures the kept one).
            Some(cadence) => {
                let c = (o.cadence - cadence) / (0.08 * cadence);
                1.5 * (0.75 * libm::exp(-c * c) + 0.25 * libm::exp(-(c / 4.0) * (c / 4.0)))
            }
            None => {
                let c = (o.cadence - NATURAL_CADENCE) / 20.0;
                libm::exp(-c * c)
            }
        };
        // The swing knee bends about 60° [model 6b]: rewarded up to 55°, or near the asked lift.
        let knee_lift = match asked.knee_lift {
            Some(lift) => {
                let k = (g.swing_knee_peak - lift) / 10.0;
                libm::exp(-k * k)
            }
            None => (g.swing_knee_peak / 55.0).clamp(0.0, 1.0),
        };
        // The foot lands on a nearly straight knee (about 5°): a slope all the way from 30°.
        let landing = (1.0 - g.knee_at_strike / 30.0).clamp(0.0, 1.0);
        // The whole cycle: the hip and knee curves near people's at this step (`human_rms`,
        // 0 is people's mean walk; 10° RMS earns a third).
        let h = g.human_rms / 10.0;
        let human = libm::exp(-h * h);
        (8.0 * natural + 4.0 * knee_lift + 8.0 * landing + 0.5 * g.cleared_share + 8.0 * human) * (matching / 3.0)
    } else {
        0.0
    };
    alive + progress + 0.5 * stepping + honest * (alive * matching * weight + walking as u32 as f64 + style)
}

/// A walk above this many steps a minute is a hurried shuffle, not a walk [model 6b: people
/// walk at 100-120 a minute; the reference's fastest walkers at about 150].
pub const HURRIED_CADENCE: f64 = 150.0;

/// How far (relative) a walk's cadence may be from its tempo (`tempo`) and still be in the
/// human tempo band for its step length.
pub const TEMPO_BAND: f64 = 0.15;

/// The tempo the fitness holds a walk to (steps per minute): the asked cadence, else
/// `NATURAL_CADENCE`. (People's own cadence for the step length, `gait::natural_cadence`, is
/// slower for short steps; held to it, the walks landed on a bent knee: docs/model.md,
/// "How the fitness was chosen".)
pub fn tempo(settings: &Settings) -> f64 {
    settings.style.cadence.unwrap_or(NATURAL_CADENCE)
}

/// Whether a cadence is a human tempo for the settings' step length: within `TEMPO_BAND` of
/// `tempo`, and not hurried.
pub fn human_tempo(cadence: f64, settings: &Settings) -> bool {
    let c = tempo(settings);
    (cadence - c).abs() <= TEMPO_BAND * c && cadence <= HURRIED_CADENCE
}

/// The cadence the fitness prefers (steps per minute): a comfortable human walk.
pub const NATURAL_CADENCE: f64 = 110.0;

/// Running sums for an outcome, fed one step at a time.
struct Tally {
    start_x: f64,
    steps: u32,
    length_sum: f64,
    knee_min: f64,
    knee_max: f64,
    clearance_sum: f64,
    swing_peak: f64,
    /// The steps after the start (`SETTLE_SECONDS`), the walk a viewer measures: their
    /// number, summed lengths, and when the first and the last of them landed.
    steady_steps: u32,
    steady_length_sum: f64,
    first_steady_time: f64,
    last_steady_time: f64,
    gait: GaitTally,
}

impl Tally {
    fn new(sim: &Walk) -> Tally {
        Tally {
            start_x: sim.hip_x(),
            steps: 0,
            length_sum: 0.0,
            knee_min: f64::INFINITY,
            knee_max: f64::NEG_INFINITY,
            clearance_sum: 0.0,
            swing_peak: 0.0,
            steady_steps: 0,
            steady_length_sum: 0.0,
            first_steady_time: 0.0,
            last_steady_time: 0.0,
            gait: GaitTally::new(),
        }
    }

    #[inline]
    fn record(&mut self, sim: &Walk, strike: Option<Strike>, track_knees: bool) {
        if let Some(s) = strike.filter(|s| s.kind == Landing::Step) {
            if self.steps > 0 {
                self.length_sum += s.length;
            }
            if s.time >= SETTLE_SECONDS {
                if self.steady_steps == 0 {
                    self.first_steady_time = s.time;
                }
                self.steady_steps += 1;
                self.steady_length_sum += s.length;
                self.last_steady_time = s.time;
            }
            self.steps += 1;
            self.clearance_sum += self.swing_peak;
            self.swing_peak = 0.0;
        } else {
            self.swing_peak = self.swing_peak.max(sim.swing_foot_y());
        }
        if track_knees {
            for side in [Side::Left, Side::Right] {
                let knee = sim.joint_angles(side).0[1];
                self.knee_min = self.knee_min.min(knee);
                self.knee_max = self.knee_max.max(knee);
            }
        }
        self.gait.record(sim, strike);
    }

    /// Steps per minute as a viewer times the walk: over the steps after the start, from the
    /// first to the last, one step per interval. With fewer than three such steps (a walker
    /// that fell early) there is no steady walk to time: steps over the whole time.
    fn cadence(&self, time: f64) -> f64 {
        let span = self.last_steady_time - self.first_steady_time;
        if self.steady_steps >= 3 && span > 0.0 {
            60.0 * (self.steady_steps - 1) as f64 / span
        } else if time > 0.0 {
            60.0 * self.steps as f64 / time
        } else {
            0.0
        }
    }

    /// The mean step as a viewer measures the footprints of the walk after the start; with
    /// fewer than two such steps, the mean of the steps after the first (the first is from the
    /// starting pose, not from a footprint of the walk).
    fn step_length(&self) -> f64 {
        if self.steady_steps >= 2 {
            self.steady_length_sum / self.steady_steps as f64
        } else if self.steps >= 2 {
            self.length_sum / (self.steps - 1) as f64
        } else {
            0.0
        }
    }

    fn outcome(&self, sim: &Walk, settings: &Settings) -> Outcome {
        let time = sim.time();
        let distance = sim.hip_x() - self.start_x;
        let mut o = Outcome {
            fitness: 0.0,
            distance,
            steps: self.steps,
            step_length: self.step_length(),
            excluded: sim.excluded(),
            time,
            cadence: self.cadence(time),
            knee_range: if self.knee_max >= self.knee_min { self.knee_max - self.knee_min } else { 0.0 },
            clearance: if self.steps > 0 { self.clearance_sum / self.steps as f64 } else { 0.0 },
            speed: if time > 0.0 { distance / time } else { 0.0 },
            gait: self.gait.measures(),
        };
        o.fitness = fitness(&o, settings);
        o
    }
}

/// Simulate `genome` for `settings.seconds` (or until excluded), calling `watch` after every
/// step with the landing it made, if any.
pub fn simulate(genome: &Genome, settings: &Settings, watch: impl FnMut(&Walk, Option<Strike>)) -> Outcome {
    run_tally(genome, settings, watch).1
}

fn run_tally(genome: &Genome, settings: &Settings, mut watch: impl FnMut(&Walk, Option<Strike>)) -> (Tally, Outcome) {
    let mut sim = Walk::new(&settings.body, genome, settings.rate_hz);
    let mut tally = Tally::new(&sim);
    let total = (settings.seconds * settings.rate_hz as f64).round() as u64;
    let settle = settings.rate_hz as u64;
    while sim.step_index() < total && sim.excluded() == Exclusion::None {
        let strike = sim.step();
        tally.record(&sim, strike, sim.step_index() > settle);
        watch(&sim, strike);
    }
    let outcome = tally.outcome(&sim, settings);
    (tally, outcome)
}

/// A walk's gait cycle (its hip and knee curves over the stride, and the normal reference),
/// and its outcome.
pub fn gait_cycle(genome: &Genome, settings: &Settings) -> (Cycle, Outcome) {
    let (tally, outcome) = run_tally(genome, settings, |_, _| {});
    (Cycle::of(&tally.gait), outcome)
}

/// Evaluate one genome.
pub fn evaluate(genome: &Genome, settings: &Settings) -> Outcome {
    simulate(genome, settings, |_, _| {})
}

/// One frame of a trajectory: the `replay --trace` row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub time: f64,
    pub stance: Side,
    pub pose: Pose,
    /// hip_l, knee_l, hip_r, knee_r (rad).
    pub angles: [f64; 4],
}

impl Frame {
    pub fn of(sim: &Walk) -> Frame {
        let ([hl, kl], _) = sim.joint_angles(Side::Left);
        let ([hr, kr], _) = sim.joint_angles(Side::Right);
        Frame { time: sim.time(), stance: sim.stance(), pose: sim.pose(), angles: [hl, kl, hr, kr] }
    }

    pub const COLUMNS: [&'static str; 16] = [
        "t", "stance", "hip_x", "hip_y", "knee_l_x", "knee_l_y", "foot_l_x", "foot_l_y", "knee_r_x", "knee_r_y",
        "foot_r_x", "foot_r_y", "hip_l", "knee_l", "hip_r", "knee_r",
    ];

    /// The frame as 16 numbers in `COLUMNS` order (stance 0 = left, 1 = right).
    pub fn to_array(&self) -> [f64; 16] {
        let p = &self.pose;
        [
            self.time,
            self.stance as u32 as f64,
            p.hip[0],
            p.hip[1],
            p.knee[0][0],
            p.knee[0][1],
            p.foot[0][0],
            p.foot[0][1],
            p.knee[1][0],
            p.knee[1][1],
            p.foot[1][0],
            p.foot[1][1],
            self.angles[0],
            self.angles[1],
            self.angles[2],
            self.angles[3],
        ]
    }
}

/// Frames at `fps` (which must divide the physics rate) from t = 0, and the outcome.
/// Stops at the end or at an exclusion (the last frame then shows where it fell).
pub fn trajectory(genome: &Genome, settings: &Settings, fps: u32) -> Result<(Vec<Frame>, Outcome), String> {
    if fps == 0 || !settings.rate_hz.is_multiple_of(fps) {
        return Err(format!("frame rate {fps} must divide the physics rate {} Hz", settings.rate_hz));
    }
    let every = (settings.rate_hz / fps) as u64;
    let mut frames = Vec::with_capacity((settings.seconds * fps as f64) as usize + 2);
    frames.push(Frame::of(&Walk::new(&settings.body, genome, settings.rate_hz)));
    let outcome = simulate(genome, settings, |sim, _| {
        if sim.step_index() % every == 0 || sim.excluded() != Exclusion::None {
            frames.push(Frame::of(sim));
        }
    });
    Ok((frames, outcome))
}

/// The landings of a walk that a viewer sees: steps, and the faults (stumbles, scuffs,
/// stutters); replants, the double-support chatter, are left out. And its outcome.
pub fn steps(genome: &Genome, settings: &Settings) -> (Vec<Strike>, Outcome) {
    let mut strikes = Vec::new();
    let outcome = simulate(genome, settings, |_, s| strikes.extend(s.filter(|s| s.kind != Landing::Replant)));
    (strikes, outcome)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A walk at 0.5 m as a person would walk it: 15 steps in 10 s, no fault.
    fn walk() -> Outcome {
        Outcome {
            fitness: 0.0,
            distance: 7.5,
            steps: 16,
            step_length: 0.5,
            excluded: Exclusion::None,
            time: 10.0,
            cadence: 110.0,
            knee_range: 1.0,
            clearance: 0.05,
            speed: 0.75,
            gait: Measures { swing_knee_peak: 60.0, knee_at_strike: 5.0, cleared_share: 1.0, ..Measures::default() },
        }
    }

    fn score(o: Outcome) -> f64 {
        fitness(&o, &Settings::new(0.5, 10.0))
    }

    #[test]
    fn faults_never_pay() {
        let clean = score(walk());
        let one = score(Outcome { gait: Measures { stumbles: 1, late_faults: 1, ..walk().gait }, ..walk() });
        let many = score(Outcome { gait: Measures { scuffs: 9, late_faults: 9, ..walk().gait }, ..walk() });
        assert!(clean > one && one > many, "{clean} {one} {many}");
    }

    #[test]
    fn only_steps_walk_hip_travel_alone_does_not() {
        // The same hip travel with one step of it: a shuffle, not a walk.
        let shuffle = Outcome { steps: 2, ..walk() };
        assert!(score(walk()) - score(shuffle) > 2.0, "{} {}", score(walk()), score(shuffle));
    }

    #[test]
    fn style_pays_only_at_the_asked_step_length() {
        let stiff = Outcome { gait: Measures { swing_knee_peak: 10.0, knee_at_strike: 30.0, ..walk().gait }, ..walk() };
        let at_target = score(walk()) - score(stiff);
        let long = |o: Outcome| Outcome { step_length: 0.8, distance: 12.0, ..o };
        let off_target = score(long(walk())) - score(long(stiff));
        assert!(at_target > 5.0, "{at_target}");
        assert!(off_target < 0.1 * at_target, "{off_target} against {at_target}");
    }

    #[test]
    fn natural_cadence_is_preferred() {
        let quick = Outcome { cadence: 200.0, ..walk() };
        assert!(score(walk()) > score(quick) + 1.0);
    }

    #[test]
    fn fitness_is_finite_and_bounded() {
        let dead = Outcome {
            time: 0.1,
            distance: -100.0,
            steps: 0,
            step_length: 0.0,
            excluded: Exclusion::HipTooLow,
            ..walk()
        };
        for o in [walk(), dead] {
            let f = score(o);
            // At most 1 + 1 + 0.5 + 3.5 + 1 + (8 + 4 + 8 + 0.5 + 8) x 3.5 / 3 = 40.25.
            assert!(f.is_finite() && (-1.0..40.5).contains(&f), "{f}");
        }
    }
}
