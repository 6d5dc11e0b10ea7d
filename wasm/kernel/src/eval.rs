//! Evaluation [paper 4]: simulate a genome from the fixed starting pose for a fixed time and
//! score it. Excluded as unnatural: a hip or knee that gets too low, a state that stops being
//! finite (the walk stops there). Distance above a threshold earns a high score, and a mean
//! step length close to the one asked for earns more.

use crate::body::{Body, BodyKind};
use crate::cycle::Cycle;
use crate::dynamics::Side;
use crate::gait::{GaitTally, SETTLE_SECONDS};
use crate::genome::Genome;
pub use crate::outcome::{metrics_json, Frame, Outcome, COUNT_METRICS, METRICS_LEN, METRIC_NAMES};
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

impl Outcome {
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
        // The whole cycle: the hip and knee curves near people's at this step (0 is people's
        // mean walk; 10° RMS earns a third). The body with feet is held to people's curves on
        // the walk's own clock with people's toe-off (`human_rms`), and to people's stance share
        // at the step (their toe-off, within about 4 points). The paper's body, one foot down
        // at a time, cannot stand for more than half its stride [3.2]: it keeps the distance of
        // the curves' shapes with its stance stretched over people's (`human_shape_rms`), so its
        // walks, and every link to them, stay what they were.
        let feet = g.body == BodyKind::Feet;
        let h = human_distance(g, g.body) / 10.0;
        let human = libm::exp(-h * h);
        let style = 8.0 * natural + 4.0 * knee_lift + 8.0 * landing + 0.5 * g.cleared_share + 8.0 * human;
        let style = if feet {
            let t = (g.stance_share - g.people_toe_off) / STANCE_WIDTH;
            style + 6.0 * libm::exp(-t * t)
        } else {
            style
        };
        style * (matching / 3.0)
    } else {
        0.0
    };
    alive + progress + 0.5 * stepping + honest * (alive * matching * weight + walking as u32 as f64 + style)
}

/// How far a walk is from people's, as its body is held to them (degrees RMS): on the walk's own
/// clock for the body with feet (`human_rms`), by shape for the paper's body, which stands on
/// one foot at a time (`human_shape_rms`, what its walks evolved on). The fitness, the run's
/// pick and the gallery's order all read this one, so a body's walks are chosen as they evolve.
pub fn human_distance(g: &crate::gait::Measures, body: BodyKind) -> f64 {
    match body {
        BodyKind::Feet => g.human_rms,
        BodyKind::Paper => g.human_shape_rms,
    }
}

/// How far (share of the stride) the body with feet's stance share may be from people's toe-off
/// at its step to earn most of its timing term.
pub const STANCE_WIDTH: f64 = 0.04;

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
    use crate::gait::Measures;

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
            // At most 1 + 1 + 0.5 + 3.5 + 1 + (8 + 4 + 8 + 0.5 + 8 + 6) x 3.5 / 3 = 47.25 (the
            // stance share's 6 on the body with feet only).
            assert!(f.is_finite() && (-1.0..47.5).contains(&f), "{f}");
        }
    }
}
