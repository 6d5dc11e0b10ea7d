//! A walk's gait cycle, as the page's gait-cycle chart and the "Gait cycle CSV" show it: the
//! walk's mean hip, knee and ankle curves per leg over the stride on its own clock, and people's
//! at its step on the same clock, with both toe-offs to mark.

use crate::gait::{GaitTally, LegCurve};
use crate::reference::{People, CYCLE_POINTS, REFERENCE_BAND};

/// A walk's gait cycle: its mean curves per leg over the stride (0-98% from heel strike,
/// `CYCLE_POINTS` points, degrees) and people's at its step, timed as people are (no
/// stretching to the walk's stance).
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    /// Left, right; None for a leg without a stride after the start.
    pub legs: [Option<LegCurve>; 2],
    pub reference_hip: [f64; CYCLE_POINTS],
    pub reference_knee: [f64; CYCLE_POINTS],
    pub reference_ankle: [f64; CYCLE_POINTS],
    /// The walk's toe-off: the legs' mean stance share (the paper's 0.5 without a stride).
    pub stance: f64,
    /// People's toe-off at the walk's step (share of the stride).
    pub people_toe_off: f64,
}

impl Cycle {
    pub fn of(tally: &GaitTally) -> Cycle {
        let legs = tally.curves();
        let shares: Vec<f64> = legs.iter().flatten().map(|l| l.stance).collect();
        let stance = if shares.is_empty() { 0.5 } else { shares.iter().sum::<f64>() / shares.len() as f64 };
        let people = People::at(tally.step_ratio());
        let timed = people.timed();
        Cycle {
            legs,
            reference_hip: timed.thigh,
            reference_knee: timed.knee,
            reference_ankle: timed.ankle,
            stance,
            people_toe_off: people.toe_off,
        }
    }

    /// Cycle position (percent) of point `i`.
    pub fn percent(i: usize) -> f64 {
        100.0 * i as f64 / CYCLE_POINTS as f64
    }

    /// The columns of `to_csv`: the first nine as before the ankle was measured, the ankle and
    /// people's toe-off after them.
    pub const COLUMNS: [&'static str; 13] = [
        "cycle_percent",
        "hip_l",
        "knee_l",
        "hip_r",
        "knee_r",
        "normal_hip",
        "normal_knee",
        "normal_band_half_width",
        "stance_share",
        "ankle_l",
        "ankle_r",
        "normal_ankle",
        "normal_toe_off",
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
                    Some(l) => out.push_str(&format!(",{:.3},{:.3}", l.hip[i], l.knee[i])),
                    None => out.push_str(",,"),
                }
            }
            out.push_str(&format!(
                ",{:.3},{:.3},{:.1},{:.3}",
                self.reference_hip[i], self.reference_knee[i], REFERENCE_BAND, self.stance
            ));
            for leg in &self.legs {
                match leg {
                    Some(l) => out.push_str(&format!(",{:.3}", l.ankle[i])),
                    None => out.push(','),
                }
            }
            out.push_str(&format!(",{:.3},{:.3}\n", self.reference_ankle[i], self.people_toe_off));
        }
        out
    }

    /// Flat numbers for the WASM boundary: [points, stance, band, hip_l.., knee_l.., hip_r..,
    /// knee_r.., normal_hip.., normal_knee.., people_toe_off, ankle_l.., ankle_r..,
    /// normal_ankle..], NaN for a leg without a stride (the ankle and people's toe-off after
    /// what a reader of the hip and knee alone reads).
    pub fn to_flat(&self) -> Vec<f64> {
        let mut v = vec![CYCLE_POINTS as f64, self.stance, REFERENCE_BAND];
        let nan = [f64::NAN; CYCLE_POINTS];
        for leg in &self.legs {
            let (hip, knee) = leg.as_ref().map_or((&nan, &nan), |l| (&l.hip, &l.knee));
            v.extend_from_slice(hip);
            v.extend_from_slice(knee);
        }
        v.extend_from_slice(&self.reference_hip);
        v.extend_from_slice(&self.reference_knee);
        v.push(self.people_toe_off);
        for leg in &self.legs {
            v.extend_from_slice(leg.as_ref().map_or(&nan, |l| &l.ankle));
        }
        v.extend_from_slice(&self.reference_ankle);
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::GROUPS;

    fn cycle() -> Cycle {
        let free = People::at(GROUPS[2].step);
        let t = free.timed();
        let left = LegCurve { hip: t.thigh, knee: t.knee, ankle: [0.0; CYCLE_POINTS], stance: 0.5 };
        Cycle {
            legs: [Some(left), None],
            reference_hip: t.thigh,
            reference_knee: t.knee,
            reference_ankle: t.ankle,
            stance: 0.5,
            people_toe_off: free.toe_off,
        }
    }

    #[test]
    fn the_csv_and_the_flat_numbers_carry_the_ankle_and_both_toe_offs() {
        let c = cycle();
        let csv = c.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), CYCLE_POINTS + 1);
        assert_eq!(lines[0].split(',').collect::<Vec<_>>(), Cycle::COLUMNS);
        // At 64% people's ankle is at its most plantarflexed; the walk's leg without a stride
        // is empty.
        let row: Vec<&str> = lines[33].split(',').collect();
        assert_eq!(row.len(), Cycle::COLUMNS.len());
        assert_eq!((row[0], row[3], row[10]), ("64", "", ""));
        assert_eq!((row[8], row[9], row[11], row[12]), ("0.500", "0.000", "-19.800", "0.590"));
        let flat = c.to_flat();
        let p = CYCLE_POINTS;
        assert_eq!(flat.len(), 3 + 6 * p + 1 + 3 * p);
        assert_eq!((flat[0], flat[1]), (p as f64, 0.5));
        assert!(flat[3 + 2 * p..3 + 4 * p].iter().all(|x| x.is_nan()), "no right stride");
        assert_eq!(flat[3 + 6 * p], 0.59);
        assert_eq!(&flat[3 + 6 * p + 1..3 + 7 * p + 1], &[0.0; CYCLE_POINTS]);
        assert!(flat[3 + 7 * p + 1..3 + 8 * p + 1].iter().all(|x| x.is_nan()));
        assert_eq!(&flat[3 + 8 * p + 1..], &c.reference_ankle);
    }
}
