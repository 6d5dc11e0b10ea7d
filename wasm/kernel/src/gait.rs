//! Gait measures: what a biomechanist reads from a walk's footprints and joint curves, measured
//! on the simulated walk as it runs (no allocation, so evaluation can use them too), and the
//! normal adult reference that "human" is measured against (docs/model.md, "Gait measures").
//!
//! A leg's stride runs from its step to its next step. The model has no double support
//! [3.2], so the leg is in stance from its own step to the other foot's step, and in swing from
//! there to its next step.

use crate::dynamics::Side;
use crate::sim::{Landing, Sim, Strike, CLEARANCE};

/// Points of a gait-cycle curve: 0, 2, ..., 98% of the stride (100% is the next 0%).
pub const CYCLE_POINTS: usize = 50;

/// Longest stride the curves keep (physics steps): 5 s at 240 Hz. A longer one is no walk.
const STRIDE_MAX: usize = 1200;

/// Strides and stumbles before this time (s) are the start from the fixed pose, not the walk.
pub const SETTLE_SECONDS: f64 = 2.0;

/// Normal adult level walking, knee flexion (degrees) at 0, 2, ..., 100% of the gait cycle from
/// heel strike: the mean curve of typically developing children at free speed in Schwartz,
/// Rozumalski & Trost, "The effect of walking speed on the gait of typically developing
/// children", J. Biomech. 41 (2008) 1639-1650 (its "free" speed group), as tabulated at 2%
/// steps in the detrend1d example data. Loading bend 19.7° at 12%, 6.7° at 42%, peak 60.5° at
/// 72%, matching Winter's adult figures (docs/model.md).
const KNEE_REFERENCE: [f64; 51] = [
    5.5, 7.9, 11.0, 14.4, 17.2, 18.9, 19.7, 19.6, 18.9, 18.0, 16.9, 15.7, 14.5, 13.2, 12.0, 10.8, 9.8, 8.8, 7.9, 7.2,
    6.8, 6.7, 7.1, 8.0, 9.5, 11.6, 14.4, 18.1, 22.6, 28.0, 34.1, 40.6, 47.0, 52.5, 56.8, 59.4, 60.5, 60.0, 58.2, 55.0,
    50.8, 45.5, 39.5, 32.9, 26.0, 19.0, 12.6, 7.5, 4.5, 3.8, 5.2,
];

/// Normal hip flexion (degrees) at cycle landmarks, (fraction of the cycle, angle): Winter,
/// *Biomechanics and Motor Control of Human Movement* (4th ed., 2009), normal natural cadence:
/// about +30° at heel strike, extension to about -10° near 50% (just before toe-off), peak
/// flexion about +35° in late swing (85%), back to +30° at the next heel strike. The curve
/// between landmarks is a cosine ease (smooth, monotone between them).
const HIP_LANDMARKS: [(f64, f64); 5] = [(0.0, 30.0), (0.12, 26.0), (0.52, -10.0), (0.85, 35.0), (1.0, 30.0)];

/// Half-width of the normal band drawn around the reference (degrees): about one standard
/// deviation of Winter's and Schwartz's between-subject spread (5-7°).
pub const REFERENCE_BAND: f64 = 6.0;

/// Toe-off in normal walking: stance is 60% of the cycle.
pub const REFERENCE_TOE_OFF: f64 = 0.6;

fn hip_reference_at(t: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    for w in HIP_LANDMARKS.windows(2) {
        let ((t0, a0), (t1, a1)) = (w[0], w[1]);
        if t <= t1 {
            let u = (t - t0) / (t1 - t0);
            let ease = 0.5 - 0.5 * libm::cos(core::f64::consts::PI * u);
            return a0 + (a1 - a0) * ease;
        }
    }
    HIP_LANDMARKS[HIP_LANDMARKS.len() - 1].1
}

fn knee_reference_at(t: f64) -> f64 {
    let x = t.clamp(0.0, 1.0) * 50.0;
    let i = (x as usize).min(49);
    let u = x - i as f64;
    KNEE_REFERENCE[i] * (1.0 - u) + KNEE_REFERENCE[i + 1] * u
}

/// The reference's cycle time for a walk whose stance lasts `stance` of the stride: the model
/// has no double support, so its toe-off comes at about 50%, not 60%. Stance is compared with
/// stance and swing with swing: the reference's 0-60% is stretched over the walk's stance and
/// its 60-100% over the swing (docs/model.md).
fn warp(t: f64, stance: f64) -> f64 {
    let s = stance.clamp(0.2, 0.8);
    if t < s {
        REFERENCE_TOE_OFF * t / s
    } else {
        REFERENCE_TOE_OFF + (1.0 - REFERENCE_TOE_OFF) * (t - s) / (1.0 - s)
    }
}

/// The normal reference, hip and knee (degrees), at the cycle points, for a walk with this
/// stance share.
pub fn reference(stance: f64) -> ([f64; CYCLE_POINTS], [f64; CYCLE_POINTS]) {
    let mut hip = [0.0; CYCLE_POINTS];
    let mut knee = [0.0; CYCLE_POINTS];
    for i in 0..CYCLE_POINTS {
        let t = warp(i as f64 / CYCLE_POINTS as f64, stance);
        hip[i] = hip_reference_at(t);
        knee[i] = knee_reference_at(t);
    }
    (hip, knee)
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
        }
    }

    /// Record the state after one physics step, and its landing if it had one.
    pub fn record(&mut self, sim: &Sim, strike: Option<Strike>) {
        let time = sim.time();
        let settled = time > SETTLE_SECONDS;
        let w = &sim.walker;
        // Count every landing of this physics step (several may happen in one).
        for (k, (now, before)) in sim.landings.iter().zip(self.landings.iter_mut()).enumerate() {
            if settled && Landing::ALL[k].is_fault() {
                self.late_faults += now - *before;
            }
            *before = *now;
        }
        let mut angles = [[0.0; 2]; 2];
        for side in [Side::Left, Side::Right] {
            angles[side as usize] = w.joint_angles(side).0;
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
            let (ref_hip, ref_knee) = reference(stance);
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
            hip_cycle: self.pattern(|l| &l.hip_sum),
            knee_cycle: self.pattern(|l| &l.knee_sum),
        }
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
        let (reference_hip, reference_knee) = reference(stance);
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
    fn the_reference_has_the_published_landmarks() {
        // Unwarped (stance 60%): knee 5.5° at heel strike, loading bend near 12%, peak 60.5° at 72%.
        let (hip, knee) = reference(REFERENCE_TOE_OFF);
        assert!((knee[0] - 5.5).abs() < 1e-9);
        assert!((knee[6] - 19.7).abs() < 1e-9);
        assert!((knee[36] - 60.5).abs() < 1e-9);
        assert!((hip[0] - 30.0).abs() < 1e-9);
        let (min_at, _) = hip.iter().enumerate().fold((0, f64::MAX), |a, (i, &h)| if h < a.1 { (i, h) } else { a });
        assert_eq!(min_at, 26, "hip extension peaks at 52%");
        // Warped to a 50% stance, the knee peak moves with the swing: 0.6 + 0.4 (t - 0.5) / 0.5
        // = 0.72 at t = 0.65, point 32.5.
        let (_, knee50) = reference(0.5);
        let peak = knee50.iter().enumerate().fold((0, 0.0), |a, (i, &k)| if k > a.1 { (i, k) } else { a });
        assert!((32..=33).contains(&peak.0), "{peak:?}");
    }
}
