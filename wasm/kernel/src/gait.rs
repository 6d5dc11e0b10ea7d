//! Gait measures: what a biomechanist reads from a walk's footprints and joint curves, measured
//! on the simulated walk as it runs (no allocation, so evaluation can use them too), and the
//! normal adult reference that "human" is measured against (docs/model.md, "Gait measures").
//!
//! A leg's stride runs from its step to its next step. The model has no double support
//! [3.2], so the leg is in stance from its own step to the other foot's step, and in swing from
//! there to its next step.

use crate::dynamics::Side;
use crate::reference::{SpeedGroup, GROUPS};
use crate::sim::{Landing, Strike, CLEARANCE};
use crate::walk::Walk;

/// Points of a gait-cycle curve: 0, 2, ..., 98% of the stride (100% is the next 0%).
pub const CYCLE_POINTS: usize = 50;

/// Longest stride the curves keep (physics steps): 5 s at 240 Hz. A longer one is no walk.
const STRIDE_MAX: usize = 1200;

/// Strides and stumbles before this time (s) are the start from the fixed pose, not the walk.
pub const SETTLE_SECONDS: f64 = 2.0;

/// Half-width of the normal band drawn around the reference (degrees): about one standard
/// deviation of the between-subject spread in the reference's data (5-7°).
pub const REFERENCE_BAND: f64 = 6.0;

/// The reference at a step of `step` leg lengths: the thigh and knee curves (51 points, 0 to
/// 100% of the cycle) and the toe-off, interpolated between the two speed groups whose mean
/// steps bracket it (people who take longer steps walk faster: the groups are the same curves
/// by speed) and held at the slowest and the fastest group. Below the slowest group's step
/// the thigh's swing about its mean is scaled by the step ratio: a leg that lands straight
/// swings its thigh in proportion to the step (docs/model.md, "The normal reference").
fn reference_curves(step: f64) -> ([f64; 51], [f64; 51], f64) {
    let (slowest, fastest) = (&GROUPS[0], &GROUPS[GROUPS.len() - 1]);
    let blend = |a: &SpeedGroup, b: &SpeedGroup, u: f64| {
        let mut thigh = [0.0; 51];
        let mut knee = [0.0; 51];
        for i in 0..51 {
            thigh[i] = a.thigh[i] + (b.thigh[i] - a.thigh[i]) * u;
            knee[i] = a.knee[i] + (b.knee[i] - a.knee[i]) * u;
        }
        (thigh, knee, a.toe_off + (b.toe_off - a.toe_off) * u)
    };
    // (A step that is not a number, as from a walk with no step, takes the slowest group's.)
    if step <= slowest.step || step.is_nan() {
        let (mut thigh, knee, toe_off) = blend(slowest, slowest, 0.0);
        let scale = (step / slowest.step).clamp(0.0, 1.0);
        let mean = thigh[..50].iter().sum::<f64>() / 50.0;
        for t in thigh.iter_mut() {
            *t = mean + (*t - mean) * scale;
        }
        return (thigh, knee, toe_off);
    }
    for w in GROUPS.windows(2) {
        if step <= w[1].step {
            return blend(&w[0], &w[1], (step - w[0].step) / (w[1].step - w[0].step));
        }
    }
    blend(fastest, fastest, 0.0)
}

/// The natural cadence (steps per minute) of a person taking steps of `step` m on a leg of
/// `leg` m under gravity `gravity`: the reference's groups' cadences by their steps, in Hof's
/// dimensionless numbers (so scaled to this leg), interpolated. Shorter steps than the slowest
/// group's keep its walk ratio (step over cadence, which rises as people slow down: Murakami &
/// Otaka, J. Phys. Ther. Sci. 29 (2017) 722-725, so people taking such steps walk slower
/// still), and no natural cadence is below the slowest one a person can ask for
/// (`SLOWEST_CADENCE`); longer steps than the fastest group's keep its cadence.
pub fn natural_cadence(step: f64, leg: f64, gravity: f64) -> f64 {
    let s = step / leg;
    let (slowest, fastest) = (&GROUPS[0], &GROUPS[GROUPS.len() - 1]);
    let f = if s <= slowest.step {
        slowest.cadence * s / slowest.step
    } else if s >= fastest.step {
        fastest.cadence
    } else {
        let w = GROUPS.windows(2).find(|w| s <= w[1].step).expect("bracketed");
        w[0].cadence + (w[1].cadence - w[0].cadence) * (s - w[0].step) / (w[1].step - w[0].step)
    };
    (60.0 * f * libm::sqrt(gravity / leg)).max(SLOWEST_CADENCE)
}

/// The slowest cadence (steps per minute) a person can ask for (`eval::CADENCE_RANGE`), and the
/// slowest natural one.
pub const SLOWEST_CADENCE: f64 = 70.0;

/// The reference's cycle time for a walk whose stance lasts `stance` of the stride, against a
/// reference whose toe-off is at `toe_off`: the model has no double support, so its toe-off
/// comes at about 50%, not 56-68%. Stance is compared with stance and swing with swing: the
/// reference's stance is stretched over the walk's stance and its swing over the walk's swing.
fn warp(t: f64, stance: f64, toe_off: f64) -> f64 {
    let s = stance.clamp(0.2, 0.8);
    if t < s {
        toe_off * t / s
    } else {
        toe_off + (1.0 - toe_off) * (t - s) / (1.0 - s)
    }
}

/// The normal reference, thigh and knee (degrees), at the cycle points, for a walk with this
/// stance share and a step of `step` leg lengths.
pub fn reference(stance: f64, step: f64) -> ([f64; CYCLE_POINTS], [f64; CYCLE_POINTS]) {
    let (thigh, knee, toe_off) = reference_curves(step);
    let at = |curve: &[f64; 51], t: f64| {
        let x = t.clamp(0.0, 1.0) * 50.0;
        let i = (x as usize).min(49);
        let u = x - i as f64;
        curve[i] * (1.0 - u) + curve[i + 1] * u
    };
    let mut hip = [0.0; CYCLE_POINTS];
    let mut kn = [0.0; CYCLE_POINTS];
    for i in 0..CYCLE_POINTS {
        let t = warp(i as f64 / CYCLE_POINTS as f64, stance, toe_off);
        hip[i] = at(&thigh, t);
        kn[i] = at(&knee, t);
    }
    (hip, kn)
}

/// The gait measures of a walk.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measures {
    /// Mean over strides of the swing knee's largest flexion (degrees; people: 60-65).
    pub swing_knee_peak: f64,
    /// Mean knee flexion of the landing leg at its heel strike (degrees; people: about 5).
    pub knee_at_strike: f64,
    /// Mean over stances of the stance knee's largest flexion (degrees; people: 15-20).
    pub stance_knee: f64,
    /// Mean height of the swing foot as it passes the stance foot (m; people: a few cm).
    pub mid_swing_clearance: f64,
    /// Share of swings whose foot cleared `CLEARANCE` as it passed the stance foot.
    pub cleared_share: f64,
    /// Share of the swing foot's forward travel spent less than `CLEARANCE` above the ground.
    pub scuff_share: f64,
    /// Landings that were not steps, by kind: stumbles, scuffs, stutters, replants.
    pub stumbles: u32,
    pub scuffs: u32,
    pub stutters: u32,
    pub replants: u32,
    /// Faulty landings (stumbles, scuffs, stutters) after `SETTLE_SECONDS`.
    pub late_faults: u32,
    /// |mean left step - mean right step| / mean step.
    pub asymmetry: f64,
    /// Coefficient of variation of the step length (standard deviation / mean).
    pub step_cv: f64,
    /// Share of the stride in stance (the model: about 0.5).
    pub stance_share: f64,
    /// RMS difference of the hip and knee curves from the normal reference (degrees).
    pub hip_rms: f64,
    pub knee_rms: f64,
    /// The human-likeness distance: sqrt((hip_rms² + knee_rms²) / 2), degrees; 0 is normal.
    pub human_rms: f64,
    /// Strides (of either leg) that went into the curves.
    pub strides: u32,
    /// Mean magnitude of the torque that holds the pelvis upright from outside (N m) after the
    /// start: the sum of the hip torques, whose reaction the never-tilting pelvis [3.1] takes.
    /// A person's hips balance the trunk as well; what this holds is what they did not.
    pub pelvis_torque: f64,
    /// The walk's pattern: its mean hip and knee curves (both legs) at 0, 10, ..., 90% of the
    /// stride (degrees); two walks differ in pattern by the RMS distance of these.
    pub hip_cycle: [f64; PATTERN_POINTS],
    pub knee_cycle: [f64; PATTERN_POINTS],
}

/// Points of a walk's pattern (`Measures::hip_cycle`, `knee_cycle`): every 10% of the stride.
pub const PATTERN_POINTS: usize = 10;

/// RMS distance (degrees) of two walks' hip curves, and of their knee curves, over the stride.
pub fn pattern_distance(a: &Measures, b: &Measures) -> (f64, f64) {
    let rms = |x: &[f64; PATTERN_POINTS], y: &[f64; PATTERN_POINTS]| {
        libm::sqrt(x.iter().zip(y).map(|(p, q)| (p - q) * (p - q)).sum::<f64>() / PATTERN_POINTS as f64)
    };
    (rms(&a.hip_cycle, &b.hip_cycle), rms(&a.knee_cycle, &b.knee_cycle))
}

/// One leg's mean gait-cycle curves: hip, knee (degrees at the cycle points), stance share.
pub type LegCurve = ([f64; CYCLE_POINTS], [f64; CYCLE_POINTS], f64);

/// One leg's running state.
#[derive(Clone)]
struct Leg {
    /// Time of this leg's last step, if any, and the stride samples since then.
    stepped_at: Option<f64>,
    samples: usize,
    hip: [f32; STRIDE_MAX],
    knee: [f32; STRIDE_MAX],
    /// Sample index at which the other foot stepped (this leg's toe-off).
    toe_off: Option<usize>,
    swing_peak: f64,
    stance_peak: f64,
    in_swing: bool,
    /// Whether this swing has passed the stance foot yet.
    passed: bool,
    /// Step lengths of this leg: count, sum.
    steps: u32,
    length_sum: f64,
    /// Mean curves: sums over kept strides.
    hip_sum: [f64; CYCLE_POINTS],
    knee_sum: [f64; CYCLE_POINTS],
    stance_sum: f64,
    strides: u32,
}

impl Leg {
    fn new() -> Leg {
        Leg {
            stepped_at: None,
            samples: 0,
            hip: [0.0; STRIDE_MAX],
            knee: [0.0; STRIDE_MAX],
            toe_off: None,
            swing_peak: 0.0,
            stance_peak: 0.0,
            in_swing: false,
            passed: false,
            steps: 0,
            length_sum: 0.0,
            hip_sum: [0.0; CYCLE_POINTS],
            knee_sum: [0.0; CYCLE_POINTS],
            stance_sum: 0.0,
            strides: 0,
        }
    }

    /// Resample the stride just ended into the mean curves.
    fn close_stride(&mut self) {
        let n = self.samples;
        let Some(toe_off) = self.toe_off else { return };
        if !(24..=STRIDE_MAX).contains(&n) {
            return;
        }
        for i in 0..CYCLE_POINTS {
            let x = i as f64 / CYCLE_POINTS as f64 * n as f64;
            let k = (x as usize).min(n - 1);
            let u = x - k as f64;
            let next = (k + 1).min(n - 1);
            self.hip_sum[i] += self.hip[k] as f64 * (1.0 - u) + self.hip[next] as f64 * u;
            self.knee_sum[i] += self.knee[k] as f64 * (1.0 - u) + self.knee[next] as f64 * u;
        }
        self.stance_sum += toe_off as f64 / n as f64;
        self.strides += 1;
    }
}

/// The measures of one walk, fed one physics step at a time.
pub struct GaitTally {
    legs: [Leg; 2],
    swings: u32,
    swing_peak_sum: f64,
    strike_knee_sum: f64,
    strikes: u32,
    stances: u32,
    stance_peak_sum: f64,
    passes: u32,
    pass_height_sum: f64,
    cleared_passes: u32,
    travel: f64,
    low_travel: f64,
    length_sq_sum: f64,
    landings: [u32; 5],
    late_faults: u32,
    /// Each foot's x as of the last physics step.
    foot_x: [f64; 2],
    /// The pelvis's holding torque summed in magnitude over the settled physics steps.
    pelvis_sum: f64,
    pelvis_samples: u32,
    /// The steps after the start, summed, and the leg's length: the reference is people's
    /// walk at this walk's step (`reference`).
    settled_length_sum: f64,
    settled_steps: u32,
    leg: f64,
}

impl Default for GaitTally {
    fn default() -> Self {
        GaitTally::new()
    }
}

const DEG: f64 = 180.0 / core::f64::consts::PI;

impl GaitTally {
    pub fn new() -> GaitTally {
        GaitTally {
            legs: [Leg::new(), Leg::new()],
            swings: 0,
            swing_peak_sum: 0.0,
            strike_knee_sum: 0.0,
            strikes: 0,
            stances: 0,
            stance_peak_sum: 0.0,
            passes: 0,
            pass_height_sum: 0.0,
            cleared_passes: 0,
            travel: 0.0,
            low_travel: 0.0,
            length_sq_sum: 0.0,
            landings: [0; 5],
            late_faults: 0,
            foot_x: [f64::NAN; 2],
            pelvis_sum: 0.0,
            pelvis_samples: 0,
            settled_length_sum: 0.0,
            settled_steps: 0,
            leg: 0.0,
        }
    }

    /// Record the state after one physics step, and its landing if it had one.
    pub fn record(&mut self, sim: &Walk, strike: Option<Strike>) {
        let time = sim.time();
        let settled = time > SETTLE_SECONDS;
        // Count every landing of this physics step (several may happen in one).
        for (k, (now, before)) in sim.landings().iter().zip(self.landings.iter_mut()).enumerate() {
            if settled && Landing::ALL[k].is_fault() {
                self.late_faults += now - *before;
            }
            *before = *now;
        }
        self.leg = sim.leg_length();
        if settled {
            self.pelvis_sum += sim.pelvis_torque().abs();
            self.pelvis_samples += 1;
        }
        let mut angles = [[0.0; 2]; 2];
        for side in [Side::Left, Side::Right] {
            angles[side as usize] = sim.joint_angles(side).0;
        }
        if let Some(s) = strike.filter(|s| s.kind == Landing::Step) {
            self.step(s, angles, settled);
        }
        // The swing foot's travel, and its height as it passes the stance foot. Feet are
        // followed by side: the stance foot flips back and forth while a foot replants.
        let pose = sim.pose();
        for i in 0..2 {
            let (x, y) = (pose.foot[i][0], pose.foot[i][1]);
            let was = self.foot_x[i];
            self.foot_x[i] = x;
            let leg = &mut self.legs[i];
            if !leg.in_swing || !settled || !was.is_finite() {
                continue;
            }
            let dx = (x - was).abs();
            self.travel += dx;
            if y < CLEARANCE {
                self.low_travel += dx;
            }
            let stance_x = pose.foot[1 - i][0];
            if !leg.passed && was < stance_x && x >= stance_x {
                leg.passed = true;
                self.passes += 1;
                self.pass_height_sum += y;
                if y >= CLEARANCE {
                    self.cleared_passes += 1;
                }
            }
        }
        for (i, leg) in self.legs.iter_mut().enumerate() {
            let [hip, knee] = angles[i];
            if leg.in_swing {
                leg.swing_peak = leg.swing_peak.max(knee);
            } else {
                leg.stance_peak = leg.stance_peak.max(knee);
            }
            if leg.stepped_at.is_some() && leg.samples < STRIDE_MAX {
                leg.hip[leg.samples] = (hip * DEG) as f32;
                leg.knee[leg.samples] = (knee * DEG) as f32;
                leg.samples += 1;
            }
        }
    }

    fn step(&mut self, s: Strike, angles: [[f64; 2]; 2], settled: bool) {
        let landed = s.side as usize;
        let other = 1 - landed;
        // The landing leg ends its swing and its stride.
        {
            let leg = &mut self.legs[landed];
            if leg.in_swing && leg.stepped_at.is_some() && settled {
                self.swings += 1;
                self.swing_peak_sum += leg.swing_peak;
                self.strike_knee_sum += angles[landed][1];
                self.strikes += 1;
            }
            if settled && leg.stepped_at.is_some_and(|t| t > SETTLE_SECONDS * 0.5) {
                leg.close_stride();
            }
            leg.stepped_at = Some(s.time);
            leg.samples = 0;
            leg.toe_off = None;
            leg.in_swing = false;
            leg.stance_peak = angles[landed][1];
            leg.steps += 1;
            leg.length_sum += s.length;
        }
        self.length_sq_sum += s.length * s.length;
        if settled {
            self.settled_length_sum += s.length;
            self.settled_steps += 1;
        }
        // The other leg ends its stance and starts its swing.
        let leg = &mut self.legs[other];
        if !leg.in_swing && leg.stepped_at.is_some() && settled {
            self.stances += 1;
            self.stance_peak_sum += leg.stance_peak;
        }
        leg.toe_off = Some(leg.samples);
        leg.in_swing = true;
        leg.passed = false;
        leg.swing_peak = angles[other][1];
    }

    /// The measures so far.
    pub fn measures(&self) -> Measures {
        let mean = |sum: f64, n: u32| if n > 0 { sum / n as f64 } else { 0.0 };
        let steps = self.legs[0].steps + self.legs[1].steps;
        let length_sum = self.legs[0].length_sum + self.legs[1].length_sum;
        let mean_length = mean(length_sum, steps);
        let side_mean = |l: &Leg| mean(l.length_sum, l.steps);
        let asymmetry = if mean_length > 0.0 && self.legs.iter().all(|l| l.steps > 0) {
            (side_mean(&self.legs[0]) - side_mean(&self.legs[1])).abs() / mean_length
        } else {
            0.0
        };
        let step_cv = if steps >= 2 && mean_length > 0.0 {
            let var = (self.length_sq_sum / steps as f64 - mean_length * mean_length).max(0.0);
            libm::sqrt(var) / mean_length
        } else {
            0.0
        };
        let (mut hip_sq, mut knee_sq, mut points, mut stance_sum, mut strides) = (0.0, 0.0, 0u32, 0.0, 0u32);
        for leg in &self.legs {
            if leg.strides == 0 {
                continue;
            }
            let n = leg.strides as f64;
            let stance = leg.stance_sum / n;
            let (ref_hip, ref_knee) = reference(stance, self.step_ratio());
            for i in 0..CYCLE_POINTS {
                let dh = leg.hip_sum[i] / n - ref_hip[i];
                let dk = leg.knee_sum[i] / n - ref_knee[i];
                hip_sq += dh * dh;
                knee_sq += dk * dk;
            }
            points += CYCLE_POINTS as u32;
            stance_sum += leg.stance_sum;
            strides += leg.strides;
        }
        let (hip_rms, knee_rms) = if points > 0 {
            (libm::sqrt(hip_sq / points as f64), libm::sqrt(knee_sq / points as f64))
        } else {
            (90.0, 90.0)
        };
        Measures {
            swing_knee_peak: mean(self.swing_peak_sum, self.swings) * DEG,
            knee_at_strike: mean(self.strike_knee_sum, self.strikes) * DEG,
            stance_knee: mean(self.stance_peak_sum, self.stances) * DEG,
            mid_swing_clearance: mean(self.pass_height_sum, self.passes),
            cleared_share: mean(self.cleared_passes as f64, self.swings.max(self.passes)),
            scuff_share: if self.travel > 0.0 { self.low_travel / self.travel } else { 0.0 },
            stumbles: self.landings[Landing::Stumble as usize],
            scuffs: self.landings[Landing::Scuff as usize],
            stutters: self.landings[Landing::Stutter as usize],
            replants: self.landings[Landing::Replant as usize],
            late_faults: self.late_faults,
            asymmetry,
            step_cv,
            stance_share: mean(stance_sum, strides),
            hip_rms,
            knee_rms,
            human_rms: libm::sqrt((hip_rms * hip_rms + knee_rms * knee_rms) / 2.0),
            strides,
            pelvis_torque: mean(self.pelvis_sum, self.pelvis_samples),
            hip_cycle: self.pattern(|l| &l.hip_sum),
            knee_cycle: self.pattern(|l| &l.knee_sum),
        }
    }

    /// The walk's step in leg lengths, over the steps after the start (else all of them): the
    /// step the reference is taken at.
    pub fn step_ratio(&self) -> f64 {
        if self.leg <= 0.0 {
            return 0.0;
        }
        let steps = self.legs[0].steps + self.legs[1].steps;
        let length = if self.settled_steps > 0 {
            self.settled_length_sum / self.settled_steps as f64
        } else if steps > 0 {
            (self.legs[0].length_sum + self.legs[1].length_sum) / steps as f64
        } else {
            0.0
        };
        length / self.leg
    }

    /// The legs' mean curve at every 10% of the stride (0 without a stride).
    fn pattern(&self, sums: impl Fn(&Leg) -> &[f64; CYCLE_POINTS]) -> [f64; PATTERN_POINTS] {
        let mut out = [0.0; PATTERN_POINTS];
        let strides: u32 = self.legs.iter().map(|l| l.strides).sum();
        if strides == 0 {
            return out;
        }
        let step = CYCLE_POINTS / PATTERN_POINTS;
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.legs.iter().map(|l| sums(l)[i * step]).sum::<f64>() / strides as f64;
        }
        out
    }

    /// The walk's mean gait-cycle curves, degrees, per leg (left, right): hip then knee at the
    /// cycle points, and the leg's stance share; None for a leg with no kept stride.
    pub fn curves(&self) -> [Option<LegCurve>; 2] {
        let curve = |l: &Leg| {
            if l.strides == 0 {
                return None;
            }
            let n = l.strides as f64;
            let mut hip = [0.0; CYCLE_POINTS];
            let mut knee = [0.0; CYCLE_POINTS];
            for i in 0..CYCLE_POINTS {
                hip[i] = l.hip_sum[i] / n;
                knee[i] = l.knee_sum[i] / n;
            }
            Some((hip, knee, l.stance_sum / n))
        };
        [curve(&self.legs[0]), curve(&self.legs[1])]
    }
}

/// A walk's gait cycle: its mean hip and knee curves per leg over the stride (0-98% from heel
/// strike, `CYCLE_POINTS` points, degrees) and the normal reference for its stance share.
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    /// Left, right: (hip, knee, stance share); None for a leg without a stride after the start.
    pub legs: [Option<LegCurve>; 2],
    pub reference_hip: [f64; CYCLE_POINTS],
    pub reference_knee: [f64; CYCLE_POINTS],
    /// The stance share the reference is aligned to (the legs' mean, else the model's 0.5).
    pub stance: f64,
}

impl Cycle {
    pub fn of(tally: &GaitTally) -> Cycle {
        let legs = tally.curves();
        let shares: Vec<f64> = legs.iter().flatten().map(|l| l.2).collect();
        let stance = if shares.is_empty() { 0.5 } else { shares.iter().sum::<f64>() / shares.len() as f64 };
        let (reference_hip, reference_knee) = reference(stance, tally.step_ratio());
        Cycle { legs, reference_hip, reference_knee, stance }
    }

    /// Cycle position (percent) of point `i`.
    pub fn percent(i: usize) -> f64 {
        100.0 * i as f64 / CYCLE_POINTS as f64
    }

    /// The columns of `to_csv`.
    pub const COLUMNS: [&'static str; 9] = [
        "cycle_percent",
        "hip_l",
        "knee_l",
        "hip_r",
        "knee_r",
        "normal_hip",
        "normal_knee",
        "normal_band_half_width",
        "stance_share",
    ];

    /// The curves as CSV: one row per cycle point, degrees with 3 decimals; an empty field for
    /// a leg without a stride.
    pub fn to_csv(&self) -> String {
        let mut out = Cycle::COLUMNS.join(",");
        out.push('\n');
        for i in 0..CYCLE_POINTS {
            out.push_str(&format!("{:.0}", Cycle::percent(i)));
            for leg in &self.legs {
                match leg {
                    Some((hip, knee, _)) => out.push_str(&format!(",{:.3},{:.3}", hip[i], knee[i])),
                    None => out.push_str(",,"),
                }
            }
            out.push_str(&format!(
                ",{:.3},{:.3},{:.1},{:.3}\n",
                self.reference_hip[i], self.reference_knee[i], REFERENCE_BAND, self.stance
            ));
        }
        out
    }

    /// Flat numbers for the WASM boundary: [points, stance, band, hip_l.., knee_l.., hip_r..,
    /// knee_r.., normal_hip.., normal_knee..], NaN for a leg without a stride.
    pub fn to_flat(&self) -> Vec<f64> {
        let mut v = vec![CYCLE_POINTS as f64, self.stance, REFERENCE_BAND];
        for leg in &self.legs {
            match leg {
                Some((hip, knee, _)) => {
                    v.extend_from_slice(hip);
                    v.extend_from_slice(knee);
                }
                None => v.extend(std::iter::repeat_n(f64::NAN, 2 * CYCLE_POINTS)),
            }
        }
        v.extend_from_slice(&self.reference_hip);
        v.extend_from_slice(&self.reference_knee);
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_is_the_speed_groups_walk() {
        // At the free-speed group's step, aligned to its own toe-off: its curves as published
        // (thigh +23.6° at heel strike: hip 35.8° less the pelvis's 12.2°; knee peak 59.1°).
        let free = &GROUPS[2];
        let (hip, knee) = reference(free.toe_off, free.step);
        for i in 0..CYCLE_POINTS {
            assert!((hip[i] - free.thigh[i]).abs() < 1e-9 && (knee[i] - free.knee[i]).abs() < 1e-9, "point {i}");
        }
        assert!((hip[0] - 23.6).abs() < 0.1, "{}", hip[0]);
        assert!((knee.iter().cloned().fold(0.0, f64::max) - 59.1).abs() < 0.1);
        // Halfway between two groups' steps, halfway between their curves.
        let (slow, _) = (&GROUPS[1], ());
        let (mid, _) = reference(0.6, 0.5 * (slow.step + free.step));
        let (a, _) = reference(0.6, slow.step);
        let (b, _) = reference(0.6, free.step);
        for i in 0..CYCLE_POINTS {
            assert!((mid[i] - 0.5 * (a[i] + b[i])).abs() < 0.3, "point {i}");
        }
        // Shorter steps than the slowest group's: its knee, its thigh's swing scaled down.
        let slowest = &GROUPS[0];
        let (short_hip, short_knee) = reference(slowest.toe_off, 0.5 * slowest.step);
        let (hip0, knee0) = reference(slowest.toe_off, slowest.step);
        assert_eq!(short_knee, knee0);
        let swing = |h: &[f64; CYCLE_POINTS]| {
            h.iter().cloned().fold(f64::MIN, f64::max) - h.iter().cloned().fold(f64::MAX, f64::min)
        };
        assert!((swing(&short_hip) - 0.5 * swing(&hip0)).abs() < 1e-6);
        // Warped to a 50% stance, the knee peak moves into the model's swing.
        let (_, knee50) = reference(0.5, free.step);
        let peak = knee50.iter().enumerate().fold((0, 0.0), |a, (i, &k)| if k > a.1 { (i, k) } else { a });
        let peak_free = free.knee.iter().enumerate().fold((0, 0.0), |a, (i, &k)| if k > a.1 { (i, k) } else { a });
        let expected = 0.5 + 0.5 * (peak_free.0 as f64 / 50.0 - free.toe_off) / (1.0 - free.toe_off);
        assert!((peak.0 as f64 / 50.0 - expected).abs() <= 0.03, "{peak:?} {expected}");
    }

    #[test]
    fn people_who_take_short_steps_walk_slowly() {
        let (leg, g) = (0.86, 9.81);
        // The free-speed group's own step and cadence, scaled to this leg: about 114 a minute.
        let free = &GROUPS[2];
        let c = natural_cadence(free.step * leg, leg, g);
        assert!((c - 60.0 * free.cadence * libm::sqrt(g / leg)).abs() < 1e-9);
        assert!((110.0..120.0).contains(&c), "{c}");
        let paper: Vec<f64> = [0.3, 0.4, 0.5, 0.6, 0.7].iter().map(|&s| natural_cadence(s, leg, g)).collect();
        assert!(paper.windows(2).all(|w| w[0] <= w[1]), "{paper:?}");
        assert!(paper[0] >= SLOWEST_CADENCE);
        assert!(paper[4] > 120.0 && paper[4] < 135.0, "{paper:?}");
    }
}
