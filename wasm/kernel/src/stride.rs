//! One stride of one leg, heel strike to heel strike, on the walk's own clock: the samples it
//! keeps as it runs (fixed buffers, no allocation) and what a biomechanist reads from them once
//! it ends (docs/model.md, "Gait measures"): the leg's toe-off and stance share, its double
//! support, its knee at toe-off and its loading-response bend, whether the heel landed first
//! and the toe left last, the friction its foot needed, the ankle's push-off, and its hip, knee
//! and ankle curves resampled to the cycle points.

use crate::reference::CYCLE_POINTS;
use crate::sim::FootContact;

/// Longest stride kept (samples, one per physics step): 5 s at 240 Hz. A longer one is no walk.
pub const STRIDE_MAX: usize = 1200;

/// Fewest samples a kept stride has: 0.1 s at 240 Hz. A shorter one is a stutter, not a stride.
pub const STRIDE_MIN: usize = 24;

/// A sample of the stance foot counts for the friction it needs when its vertical force is at
/// least this share of the body's weight (the stride's mean vertical force on both feet): near
/// lift-off and touch-down the ratio of two small forces says nothing of the ground.
pub const FRICTION_LOAD: f64 = 0.1;

/// Strides whose friction goes into the median (`Readings::friction_median`): ten minutes of
/// walking. Later strides count in the largest only.
pub const FRICTION_KEPT: usize = 1024;

/// The window about toe-off (share of the stride, each side) in which the push-off is read.
pub const PUSH_OFF_WINDOW: f64 = 0.1;

const OWN_HEEL: u8 = 1;
const OWN_TOE: u8 = 2;
const OTHER_DOWN: u8 = 4;

/// What one physics step gives the stride: the leg's angles (rad), which of its foot's points
/// are down and whether the other foot is, and the ground's force on each foot, [forward, up]
/// (N).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    pub hip: f64,
    pub knee: f64,
    pub ankle: f64,
    pub own: FootContact,
    pub other_down: bool,
    pub own_force: [f64; 2],
    pub other_force: [f64; 2],
}

/// The samples of the stride under way (angles in degrees).
#[derive(Clone)]
pub struct Stride {
    len: usize,
    overflowed: bool,
    hip: [f32; STRIDE_MAX],
    knee: [f32; STRIDE_MAX],
    ankle: [f32; STRIDE_MAX],
    fx: [f32; STRIDE_MAX],
    fy: [f32; STRIDE_MAX],
    contact: [u8; STRIDE_MAX],
    /// Both feet's vertical force summed over the samples (N).
    load_sum: f64,
    /// The sample at which the other foot struck, if it has in this stride.
    other_strike: Option<usize>,
}

/// What one stride says.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// Hip, knee and ankle (degrees) at the cycle points, 0, 2, ..., 98% from heel strike.
    pub hip: [f64; CYCLE_POINTS],
    pub knee: [f64; CYCLE_POINTS],
    pub ankle: [f64; CYCLE_POINTS],
    /// The sample at which the foot left the ground for its swing, and that as a share of the
    /// stride: the leg's stance share.
    pub toe_off: usize,
    pub stance: f64,
    /// Share of the stride with both feet down.
    pub double_support: f64,
    /// Knee flexion as the foot leaves (degrees).
    pub knee_at_toe_off: f64,
    /// The stance knee's largest flexion in early stance (heel strike to half the stance) above
    /// its flexion at heel strike (degrees).
    pub loading_bend: f64,
    /// The heel touched down alone (the toe after it), and the toe was the last point down.
    pub heel_first: bool,
    pub toe_last: bool,
    /// The largest |forward| / up force of the foot over its stance while it carried at least
    /// `FRICTION_LOAD` of the weight; None where no force was measured (the paper's pinned feet).
    pub friction: Option<f64>,
    /// The ankle's largest plantarflexion (degrees, plantarflexion positive) within
    /// `PUSH_OFF_WINDOW` of toe-off.
    pub push_off: f64,
}

impl Default for Stride {
    fn default() -> Self {
        Stride::new()
    }
}

const DEG: f64 = 180.0 / core::f64::consts::PI;

impl Stride {
    pub fn new() -> Stride {
        Stride {
            len: 0,
            overflowed: false,
            hip: [0.0; STRIDE_MAX],
            knee: [0.0; STRIDE_MAX],
            ankle: [0.0; STRIDE_MAX],
            fx: [0.0; STRIDE_MAX],
            fy: [0.0; STRIDE_MAX],
            contact: [0; STRIDE_MAX],
            load_sum: 0.0,
            other_strike: None,
        }
    }

    /// Start a new stride: its heel strike is the next sample.
    pub fn restart(&mut self) {
        self.len = 0;
        self.overflowed = false;
        self.load_sum = 0.0;
        self.other_strike = None;
    }

    /// Samples so far.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The other foot struck: at the next sample.
    pub fn other_struck(&mut self) {
        self.other_strike = Some(self.len);
    }

    /// Add one physics step's sample (a stride longer than `STRIDE_MAX` is kept as none).
    pub fn push(&mut self, s: &Sample) {
        if self.len == STRIDE_MAX {
            self.overflowed = true;
            return;
        }
        let i = self.len;
        self.hip[i] = (s.hip * DEG) as f32;
        self.knee[i] = (s.knee * DEG) as f32;
        self.ankle[i] = (s.ankle * DEG) as f32;
        self.fx[i] = s.own_force[0] as f32;
        self.fy[i] = s.own_force[1] as f32;
        let bit = |on: bool, b: u8| if on { b } else { 0 };
        self.contact[i] = bit(s.own.heel, OWN_HEEL) | bit(s.own.toe, OWN_TOE) | bit(s.other_down, OTHER_DOWN);
        self.load_sum += s.own_force[1] + s.other_force[1];
        self.len += 1;
    }

    fn down(&self, i: usize) -> bool {
        self.contact[i] & (OWN_HEEL | OWN_TOE) != 0
    }

    /// The foot's toe-off: the start of the time off the ground that holds the other foot's
    /// strike (the foot was already up as the other landed: no double support) or, if the foot
    /// was still down then, that follows it (the trailing foot leaves after the other lands).
    fn toe_off(&self) -> Option<usize> {
        let n = self.len;
        let s = self.other_strike.filter(|&s| s < n)?;
        if self.down(s) {
            (s + 1..n).find(|&i| !self.down(i))
        } else {
            Some((1..=s).rev().find(|&i| self.down(i - 1)).unwrap_or(s))
        }
    }

    /// What the stride says, if it is one: between `STRIDE_MIN` and `STRIDE_MAX` samples, with
    /// the other foot's strike and this foot's toe-off inside it.
    pub fn read(&self) -> Option<Reading> {
        let n = self.len;
        if self.overflowed || n < STRIDE_MIN {
            return None;
        }
        let toe_off = self.toe_off()?;
        let resample = |curve: &[f32; STRIDE_MAX]| {
            let mut out = [0.0; CYCLE_POINTS];
            for (i, o) in out.iter_mut().enumerate() {
                let x = i as f64 / CYCLE_POINTS as f64 * n as f64;
                let k = (x as usize).min(n - 1);
                let u = x - k as f64;
                let next = (k + 1).min(n - 1);
                *o = curve[k] as f64 * (1.0 - u) + curve[next] as f64 * u;
            }
            out
        };
        let both = (0..n).filter(|&i| self.down(i) && self.contact[i] & OTHER_DOWN != 0).count();
        let knee = |i: usize| self.knee[i] as f64;
        let early = (0..=toe_off / 2).map(knee).fold(f64::NEG_INFINITY, f64::max);
        let last_down = self.contact[toe_off - 1];
        let weight = self.load_sum / n as f64;
        let friction = (weight > 0.0)
            .then(|| {
                (0..toe_off)
                    .filter(|&i| self.down(i) && self.fy[i] as f64 >= FRICTION_LOAD * weight)
                    .map(|i| (self.fx[i] as f64 / self.fy[i] as f64).abs())
                    .reduce(f64::max)
            })
            .flatten();
        let window = PUSH_OFF_WINDOW * n as f64;
        let lo = libm::ceil(toe_off as f64 - window).max(0.0) as usize;
        let hi = (libm::floor(toe_off as f64 + window) as usize).min(n - 1);
        let push_off = 0.0 - (lo..=hi).map(|i| self.ankle[i] as f64).fold(f64::INFINITY, f64::min);
        Some(Reading {
            hip: resample(&self.hip),
            knee: resample(&self.knee),
            ankle: resample(&self.ankle),
            toe_off,
            stance: toe_off as f64 / n as f64,
            double_support: both as f64 / n as f64,
            knee_at_toe_off: knee(toe_off),
            loading_bend: (early - knee(0)).max(0.0),
            heel_first: self.contact[0] & (OWN_HEEL | OWN_TOE) == OWN_HEEL,
            toe_last: last_down & (OWN_HEEL | OWN_TOE) == OWN_TOE,
            friction,
            push_off,
        })
    }
}

/// Sums over a walk's kept strides (both legs) of what each says.
#[derive(Clone)]
pub struct Readings {
    pub double_support: f64,
    pub with_double_support: u32,
    pub knee_at_toe_off: f64,
    pub loading: f64,
    pub heel_first: u32,
    pub toe_last: u32,
    pub heel_toe: u32,
    pub push_off: f64,
    pub friction_max: f64,
    pub friction: [f32; FRICTION_KEPT],
    pub friction_strides: usize,
}

impl Default for Readings {
    fn default() -> Self {
        Readings::new()
    }
}

impl Readings {
    pub fn new() -> Readings {
        Readings {
            double_support: 0.0,
            with_double_support: 0,
            knee_at_toe_off: 0.0,
            loading: 0.0,
            heel_first: 0,
            toe_last: 0,
            heel_toe: 0,
            push_off: 0.0,
            friction_max: 0.0,
            friction: [0.0; FRICTION_KEPT],
            friction_strides: 0,
        }
    }

    pub fn add(&mut self, r: &Reading) {
        self.double_support += r.double_support;
        self.with_double_support += (r.double_support > 0.0) as u32;
        self.knee_at_toe_off += r.knee_at_toe_off;
        self.loading += r.loading_bend;
        self.heel_first += r.heel_first as u32;
        self.toe_last += r.toe_last as u32;
        self.heel_toe += (r.heel_first && r.toe_last) as u32;
        self.push_off += r.push_off;
        if let Some(f) = r.friction {
            self.friction_max = self.friction_max.max(f);
            if self.friction_strides < FRICTION_KEPT {
                self.friction[self.friction_strides] = f as f32;
                self.friction_strides += 1;
            }
        }
    }

    /// The median of the kept strides' friction (0 without one).
    pub fn friction_median(&self) -> f64 {
        let n = self.friction_strides;
        if n == 0 {
            return 0.0;
        }
        let mut kept = self.friction;
        let kept = &mut kept[..n];
        kept.sort_unstable_by(f32::total_cmp);
        if n % 2 == 1 {
            kept[n / 2] as f64
        } else {
            0.5 * (kept[n / 2 - 1] as f64 + kept[n / 2] as f64)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEEL: FootContact = FootContact { heel: true, toe: false };
    const FLAT: FootContact = FootContact { heel: true, toe: true };
    const TOE: FootContact = FootContact { heel: false, toe: true };
    const UP: FootContact = FootContact { heel: false, toe: false };

    /// A person's stride of 100 samples, as a foot with a heel and a toe walks it: heel strike
    /// at 0, foot flat from 2, heel rise at 40, the other foot's heel strike at 50 (double
    /// support from 0 to 10 and from 50 to 60), toe-off at 60; knee 5° at strike, 18° at 12,
    /// 38° at toe-off; ankle most plantarflexed (-20°) at 62; the foot carrying 700 N with
    /// 70 N forward at most.
    fn person() -> Vec<Sample> {
        (0..100)
            .map(|i| {
                let own = match i {
                    0..=1 => HEEL,
                    2..=39 => FLAT,
                    40..=59 => TOE,
                    _ => UP,
                };
                let knee = match i {
                    0..=12 => 5.0 + 13.0 * i as f64 / 12.0,
                    13..=30 => 18.0 - 12.0 * (i - 12) as f64 / 18.0,
                    31..=60 => 6.0 + 32.0 * (i - 30) as f64 / 30.0,
                    _ => 38.0 + 20.0 * libm::sin((i - 60) as f64 / 40.0 * core::f64::consts::PI),
                };
                let ankle = if (55..70).contains(&i) { -20.0 + (i as f64 - 62.0).abs() } else { 5.0 };
                let (own_force, other_force) = match i {
                    0..10 => ([50.0, 350.0], [-30.0, 350.0]),
                    10..50 => ([if i == 20 { 70.0 } else { 20.0 }, 700.0], [0.0, 0.0]),
                    50..60 => ([-30.0, 350.0], [50.0, 350.0]),
                    _ => ([0.0, 0.0], [10.0, 700.0]),
                };
                Sample {
                    hip: 0.1,
                    knee: knee.to_radians(),
                    ankle: ankle.to_radians(),
                    own,
                    other_down: !(10..50).contains(&i),
                    own_force,
                    other_force,
                }
            })
            .collect()
    }

    fn stride(samples: &[Sample], other_strike: usize) -> Stride {
        let mut s = Stride::new();
        for (i, x) in samples.iter().enumerate() {
            if i == other_strike {
                s.other_struck();
            }
            s.push(x);
        }
        s
    }

    #[test]
    fn a_person_s_stride_reads_as_a_person_s() {
        let r = stride(&person(), 50).read().expect("a stride");
        assert_eq!(r.toe_off, 60);
        assert!((r.stance - 0.6).abs() < 1e-12);
        assert!((r.double_support - 0.2).abs() < 1e-12, "{}", r.double_support);
        assert!((r.knee_at_toe_off - 38.0).abs() < 1e-4, "{}", r.knee_at_toe_off);
        assert!((r.loading_bend - 13.0).abs() < 1e-4, "{}", r.loading_bend);
        assert!(r.heel_first && r.toe_last);
        // 70 N forward on 700 N at sample 20; the 50 N on 350 N of double support is more.
        assert!((r.friction.unwrap() - 50.0 / 350.0).abs() < 1e-6, "{:?}", r.friction);
        assert!((r.push_off - 20.0).abs() < 1e-4, "{}", r.push_off);
        assert!((r.knee[6] - 18.0).abs() < 1e-4 && (r.hip[0] - 0.1f64.to_degrees()).abs() < 1e-4);
    }

    #[test]
    fn the_paper_s_body_stands_half_the_stride_with_no_double_support() {
        // Point feet, one foot down at a time: the stance foot has both points until the other
        // foot strikes at 50 and none after; no force is measured on the pinned foot.
        let paper: Vec<Sample> = person()
            .into_iter()
            .enumerate()
            .map(|(i, s)| Sample {
                own: if i < 50 { FLAT } else { UP },
                other_down: i >= 50,
                own_force: [0.0; 2],
                other_force: [0.0; 2],
                ankle: 0.0,
                ..s
            })
            .collect();
        let r = stride(&paper, 50).read().expect("a stride");
        assert_eq!((r.toe_off, r.stance, r.double_support), (50, 0.5, 0.0));
        assert!(!r.heel_first && !r.toe_last, "a point foot lands and leaves all at once");
        assert_eq!((r.friction, r.push_off), (None, 0.0));
    }

    #[test]
    fn a_foot_that_leaves_before_the_other_lands_leaves_when_it_lifts() {
        // Up at 45, the other foot down at 50: a flight, no double support after it.
        let flight: Vec<Sample> =
            person().into_iter().enumerate().map(|(i, s)| if i >= 45 { Sample { own: UP, ..s } } else { s }).collect();
        let r = stride(&flight, 50).read().unwrap();
        assert_eq!(r.toe_off, 45);
        // A foot lifted for a moment at 30 and put down again is not the toe-off.
        let lifted: Vec<Sample> =
            person().into_iter().enumerate().map(|(i, s)| if i == 30 { Sample { own: UP, ..s } } else { s }).collect();
        assert_eq!(stride(&lifted, 50).read().unwrap().toe_off, 60);
    }

    #[test]
    fn what_is_not_a_stride_says_nothing() {
        assert_eq!(stride(&person(), 100).read(), None, "the other foot never struck");
        assert_eq!(stride(&person()[..20], 10).read(), None, "too short");
        let mut long = stride(&person(), 50);
        for _ in 0..STRIDE_MAX {
            long.push(&Sample { own: UP, ..Sample::default() });
        }
        assert_eq!(long.read(), None, "longer than a walk's stride");
        long.restart();
        assert!(long.is_empty() && long.read().is_none());
    }

    #[test]
    fn a_walk_s_readings_add_up_stride_by_stride() {
        let r = stride(&person(), 50).read().unwrap();
        let mut sums = Readings::new();
        assert_eq!((sums.friction_median(), sums.friction_max), (0.0, 0.0), "no stride yet");
        sums.add(&Reading { friction: Some(0.3), ..r });
        sums.add(&Reading { friction: Some(0.1), heel_first: false, double_support: 0.0, ..r });
        sums.add(&Reading { friction: Some(0.2), toe_last: false, ..r });
        sums.add(&Reading { friction: None, ..r });
        assert_eq!((sums.heel_first, sums.toe_last, sums.heel_toe, sums.with_double_support), (3, 3, 2, 3));
        assert!((sums.double_support - 0.6).abs() < 1e-12);
        // The median of the strides with a force measured: 0.1, 0.2, 0.3; then 0.1-0.4.
        assert!((sums.friction_median() - 0.2).abs() < 1e-7 && (sums.friction_max - 0.3).abs() < 1e-12);
        sums.add(&Reading { friction: Some(0.4), ..r });
        assert!((sums.friction_median() - 0.25).abs() < 1e-7 && (sums.friction_max - 0.4).abs() < 1e-12);
    }
}
