//! Gait measures: what a biomechanist reads from a walk's footprints and joint curves, measured
//! on the simulated walk as it runs (no allocation, so evaluation can use them too), and how far
//! its curves are from people's at its step (docs/model.md, "Gait measures").
//!
//! A leg's stride runs from its step (its heel strike) to its next step, on the walk's own
//! clock. The leg's foot is down from its strike to its toe-off (`stride.rs`); on the paper's
//! body [3.2] the toe-off is the other foot's step, so stance is half the stride. For the knee
//! and foot measures a leg is in stance from its step to the other foot's step (its loading and
//! single support) and in swing from there to its next step.

use crate::body::BodyKind;
use crate::dynamics::Side;
use crate::reference::People;
pub use crate::reference::{natural_cadence, CYCLE_POINTS, REFERENCE_BAND, SLOWEST_CADENCE};
use crate::sim::{FootContact, Landing, Strike, CLEARANCE};
use crate::stride::{Readings, Sample, Stride};
use crate::walk::Walk;

/// Strides and stumbles before this time (s) are the start from the fixed pose, not the walk.
pub const SETTLE_SECONDS: f64 = 2.0;

/// The gait measures of a walk.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measures {
    /// Mean over strides of the swing knee's largest flexion (degrees; people: 60-65).
    pub swing_knee_peak: f64,
    /// Mean knee flexion of the landing leg at its heel strike (degrees; people: about 5).
    pub knee_at_strike: f64,
    /// Mean over stances (heel strike to the other foot's) of the stance knee's largest flexion
    /// (degrees; people: 15-20).
    pub stance_knee: f64,
    /// Mean height of the swing foot's lowest point as it passes the stance foot (m; people: a
    /// few cm).
    pub mid_swing_clearance: f64,
    /// Share of swings whose foot cleared `CLEARANCE` as it passed the stance foot.
    pub cleared_share: f64,
    /// Share of the swing foot's forward travel off the ground spent less than `CLEARANCE` up.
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
    /// Mean share of the stride the leg's foot is down, heel strike to toe-off (the paper's
    /// body: 0.5; people: `people_toe_off`).
    pub stance_share: f64,
    /// RMS difference of the hip and knee curves from people's at this step, on the walk's own
    /// clock (degrees).
    pub hip_rms: f64,
    pub knee_rms: f64,
    /// The human-likeness distance, timed as people are: sqrt((hip_rms² + knee_rms²) / 2),
    /// degrees; 0 is people's walk at this step, toe-off and all.
    pub human_rms: f64,
    /// Strides (of either leg) that went into the curves.
    pub strides: u32,
    /// Mean magnitude of the torque that holds the pelvis upright from outside (N m) after the
    /// start: the sum of the hip torques, whose reaction the never-tilting pelvis [3.1] takes.
    /// A person's hips balance the trunk as well; what this holds is what they did not.
    pub pelvis_torque: f64,
    /// The shape-only distance: as `human_rms`, against people's curves with their stance
    /// stretched over the walk's stance and their swing over its swing (degrees).
    pub human_shape_rms: f64,
    /// RMS difference of the ankle curve from people's at this step, on the walk's own clock
    /// (degrees; the paper's body, whose ankle never turns, shows what a footless walk misses).
    pub ankle_rms: f64,
    /// People's toe-off at this walk's step (share of the stride).
    pub people_toe_off: f64,
    /// Mean share of the stride with both feet down (people: twice their stance share less 1).
    pub double_support_share: f64,
    /// Share of strides with both feet down at some time in them.
    pub double_support_stride_share: f64,
    /// Mean knee flexion as the foot leaves the ground (degrees; people: 35-40).
    pub knee_at_toe_off: f64,
    /// Mean over strides of the loading-response bend: the stance knee's flexion peak in early
    /// stance above its flexion at heel strike (degrees; people: about 15-20).
    pub loading_response_flexion: f64,
    /// Share of strides whose heel landed first, whose toe left last, and both.
    pub heel_first_share: f64,
    pub toe_last_share: f64,
    pub heel_toe_share: f64,
    /// The friction the stance foot needed: over each stride the largest |forward| / up force
    /// of the foot while it carried at least a tenth of the weight; the largest and the median
    /// over strides (0 where no force is measured: the paper's pinned feet).
    pub required_friction_max: f64,
    pub required_friction_median: f64,
    /// Mean over strides of the ankle's largest plantarflexion within a tenth of the stride of
    /// toe-off (degrees, plantarflexion positive; people: 4-22 by speed).
    pub push_off_plantarflexion: f64,
    /// Slips of a foot of the body with feet: times a foot needed more friction than the sole
    /// has (`Feet::friction`) or a pull from the ground (each counted as it starts; those after
    /// `SETTLE_SECONDS` are faults, in `late_faults`).
    pub slips: u32,
    /// The body the walk was on.
    pub body: crate::body::BodyKind,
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

/// One leg's mean gait cycle: hip, knee and ankle (degrees at the cycle points, 0-98% from heel
/// strike) and its stance share (its toe-off).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegCurve {
    pub hip: [f64; CYCLE_POINTS],
    pub knee: [f64; CYCLE_POINTS],
    pub ankle: [f64; CYCLE_POINTS],
    pub stance: f64,
}

/// One leg's running state.
#[derive(Clone)]
struct Leg {
    /// Time of this leg's last step, if any, and the stride under way since then.
    stepped_at: Option<f64>,
    stride: Stride,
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
    ankle_sum: [f64; CYCLE_POINTS],
    stance_sum: f64,
    strides: u32,
}

impl Leg {
    fn new() -> Leg {
        Leg {
            stepped_at: None,
            stride: Stride::new(),
            swing_peak: 0.0,
            stance_peak: 0.0,
            in_swing: false,
            passed: false,
            steps: 0,
            length_sum: 0.0,
            hip_sum: [0.0; CYCLE_POINTS],
            knee_sum: [0.0; CYCLE_POINTS],
            ankle_sum: [0.0; CYCLE_POINTS],
            stance_sum: 0.0,
            strides: 0,
        }
    }

    /// The leg's mean curves, if it has a kept stride.
    fn curve(&self) -> Option<LegCurve> {
        if self.strides == 0 {
            return None;
        }
        let n = self.strides as f64;
        let mean = |sum: &[f64; CYCLE_POINTS]| sum.map(|x| x / n);
        Some(LegCurve {
            hip: mean(&self.hip_sum),
            knee: mean(&self.knee_sum),
            ankle: mean(&self.ankle_sum),
            stance: self.stance_sum / n,
        })
    }
}

/// The measures of one walk, fed one physics step at a time.
pub struct GaitTally {
    legs: [Leg; 2],
    sums: Readings,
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
    slips: u32,
    /// Each foot's x as of the last physics step.
    foot_x: [f64; 2],
    /// The pelvis's holding torque summed in magnitude over the settled physics steps.
    pelvis_sum: f64,
    pelvis_samples: u32,
    /// The steps after the start, summed, and the leg's length: the reference is people's
    /// walk at this walk's step (`reference::People::at`).
    settled_length_sum: f64,
    settled_steps: u32,
    leg: f64,
    body: crate::body::BodyKind,
    /// The foot of the last step.
    planted: Option<Side>,
}

const DEG: f64 = 180.0 / core::f64::consts::PI;

impl Default for GaitTally {
    fn default() -> Self {
        GaitTally::new()
    }
}

impl GaitTally {
    pub fn new() -> GaitTally {
        GaitTally {
            legs: [Leg::new(), Leg::new()],
            sums: Readings::new(),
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
            slips: 0,
            foot_x: [f64::NAN; 2],
            pelvis_sum: 0.0,
            pelvis_samples: 0,
            settled_length_sum: 0.0,
            settled_steps: 0,
            leg: 0.0,
            body: crate::body::BodyKind::Paper,
            planted: None,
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
        // A slip is a fault too, once the walk has settled.
        let slips = sim.slips();
        if settled {
            self.late_faults += slips - self.slips;
        }
        self.slips = slips;
        self.leg = sim.leg_length();
        self.body = sim.body_kind();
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
            self.planted = Some(s.side);
        }
        // On the paper's body the foot is down from its step to the other foot's, as the paper
        // defines stance [3.2]: an old stance foot that replants as the other lands (its stand-in
        // for double support) has not stayed down.
        let contacts = match sim.body_kind() {
            BodyKind::Paper => {
                let planted = self.planted.unwrap_or(sim.stance()) as usize;
                let mut c = [FootContact::default(); 2];
                c[planted] = FootContact { heel: true, toe: true };
                c
            }
            BodyKind::Feet => sim.contacts(),
        };
        // The swing foot's travel off the ground, and the height of its lowest point as it
        // passes the stance foot. Feet are followed by side: the stance foot flips back and
        // forth while a foot replants.
        let pose = sim.pose();
        for i in 0..2 {
            let (x, y) = (pose.foot[i][0], pose.heel[i][1].min(pose.toe[i][1]));
            let was = self.foot_x[i];
            self.foot_x[i] = x;
            let leg = &mut self.legs[i];
            if !leg.in_swing || !settled || !was.is_finite() || contacts[i].down() {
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
        let ankles = sim.ankle_angles();
        let forces = sim.foot_forces();
        for (i, leg) in self.legs.iter_mut().enumerate() {
            let [hip, knee] = angles[i];
            if leg.in_swing {
                leg.swing_peak = leg.swing_peak.max(knee);
            } else {
                leg.stance_peak = leg.stance_peak.max(knee);
            }
            if leg.stepped_at.is_some() {
                leg.stride.push(&Sample {
                    hip,
                    knee,
                    ankle: ankles[i],
                    own: contacts[i],
                    other_down: contacts[1 - i].down(),
                    own_force: forces[i],
                    other_force: forces[1 - i],
                });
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
                if let Some(r) = leg.stride.read() {
                    for i in 0..CYCLE_POINTS {
                        leg.hip_sum[i] += r.hip[i];
                        leg.knee_sum[i] += r.knee[i];
                        leg.ankle_sum[i] += r.ankle[i];
                    }
                    leg.stance_sum += r.stance;
                    leg.strides += 1;
                    self.sums.add(&r);
                }
            }
            leg.stepped_at = Some(s.time);
            leg.stride.restart();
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
        leg.stride.other_struck();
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
        let people = People::at(self.step_ratio());
        let timed = people.timed();
        // Squared differences over the cycle points: hip, knee, ankle timed, hip and knee shaped.
        let mut sq = [0.0; 5];
        let (mut points, mut stance_sum) = (0u32, 0.0);
        for curve in self.legs.iter().filter_map(Leg::curve) {
            let aligned = people.aligned(curve.stance);
            for i in 0..CYCLE_POINTS {
                let d = [
                    curve.hip[i] - timed.thigh[i],
                    curve.knee[i] - timed.knee[i],
                    curve.ankle[i] - timed.ankle[i],
                    curve.hip[i] - aligned.thigh[i],
                    curve.knee[i] - aligned.knee[i],
                ];
                for (s, d) in sq.iter_mut().zip(d) {
                    *s += d * d;
                }
            }
            points += CYCLE_POINTS as u32;
        }
        for leg in &self.legs {
            stance_sum += leg.stance_sum;
        }
        let rms = sq.map(|s| if points > 0 { libm::sqrt(s / points as f64) } else { 90.0 });
        let [hip_rms, knee_rms, ankle_rms, hip_shape, knee_shape] = rms;
        let both = |a: f64, b: f64| libm::sqrt((a * a + b * b) / 2.0);
        let strides = self.legs[0].strides + self.legs[1].strides;
        let s = &self.sums;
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
            slips: self.slips,
            body: self.body,
            asymmetry,
            step_cv,
            stance_share: mean(stance_sum, strides),
            hip_rms,
            knee_rms,
            human_rms: both(hip_rms, knee_rms),
            strides,
            pelvis_torque: mean(self.pelvis_sum, self.pelvis_samples),
            human_shape_rms: both(hip_shape, knee_shape),
            ankle_rms,
            people_toe_off: people.toe_off,
            double_support_share: mean(s.double_support, strides),
            double_support_stride_share: mean(s.with_double_support as f64, strides),
            knee_at_toe_off: mean(s.knee_at_toe_off, strides),
            loading_response_flexion: mean(s.loading, strides),
            heel_first_share: mean(s.heel_first as f64, strides),
            toe_last_share: mean(s.toe_last as f64, strides),
            heel_toe_share: mean(s.heel_toe as f64, strides),
            required_friction_max: s.friction_max,
            required_friction_median: s.friction_median(),
            push_off_plantarflexion: mean(s.push_off, strides),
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

    /// The walk's mean gait cycle per leg (left, right); None for a leg with no kept stride.
    pub fn curves(&self) -> [Option<LegCurve>; 2] {
        [self.legs[0].curve(), self.legs[1].curve()]
    }
}
