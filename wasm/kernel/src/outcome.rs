//! The numbers of one simulated walk as the command, the page and saved runs read them: an
//! outcome's metrics by name (`METRIC_NAMES`, docs/interface.md) and a trajectory frame's
//! columns (`Frame::COLUMNS`, the `replay --trace` file).

use crate::dynamics::{Pose, Side};
use crate::gait::{Measures, PATTERN_POINTS};
use crate::sim::Exclusion;
use crate::walk::Walk;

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

/// Metrics before the walk's pattern (`hip_cycle_*`, `knee_cycle_*`), which ends the list.
const HEAD_LEN: usize = 43;

/// Number of f64s per outcome in flat arrays (the WASM boundary, the CLI's JSON).
pub const METRICS_LEN: usize = HEAD_LEN + 2 * PATTERN_POINTS;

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
    "human_shape_rms",
    "ankle_rms",
    "people_toe_off",
    "double_support_share",
    "double_support_stride_share",
    "knee_at_toe_off",
    "loading_response_flexion",
    "heel_first_share",
    "toe_last_share",
    "heel_toe_share",
    "required_friction_max",
    "required_friction_median",
    "push_off_plantarflexion",
    "slips",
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
pub const COUNT_METRICS: [&str; 8] =
    ["steps", "stumbles", "scuffs", "stutters", "replants", "late_faults", "strides", "slips"];

impl Outcome {
    pub fn to_array(&self) -> [f64; METRICS_LEN] {
        let g = &self.gait;
        let mut out = [0.0; METRICS_LEN];
        let head: [f64; HEAD_LEN] = [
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
            g.human_shape_rms,
            g.ankle_rms,
            g.people_toe_off,
            g.double_support_share,
            g.double_support_stride_share,
            g.knee_at_toe_off,
            g.loading_response_flexion,
            g.heel_first_share,
            g.toe_last_share,
            g.heel_toe_share,
            g.required_friction_max,
            g.required_friction_median,
            g.push_off_plantarflexion,
            g.slips as f64,
        ];
        out[..HEAD_LEN].copy_from_slice(&head);
        out[HEAD_LEN..HEAD_LEN + PATTERN_POINTS].copy_from_slice(&g.hip_cycle);
        out[HEAD_LEN + PATTERN_POINTS..].copy_from_slice(&g.knee_cycle);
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
                human_shape_rms: m[29],
                ankle_rms: m[30],
                people_toe_off: m[31],
                double_support_share: m[32],
                double_support_stride_share: m[33],
                knee_at_toe_off: m[34],
                loading_response_flexion: m[35],
                heel_first_share: m[36],
                toe_last_share: m[37],
                heel_toe_share: m[38],
                required_friction_max: m[39],
                required_friction_median: m[40],
                push_off_plantarflexion: m[41],
                slips: count(m[42])?,
                // The body is the genome's: the metrics do not carry it.
                body: crate::body::BodyKind::Paper,
                hip_cycle: m[HEAD_LEN..HEAD_LEN + PATTERN_POINTS].try_into().ok()?,
                knee_cycle: m[HEAD_LEN + PATTERN_POINTS..].try_into().ok()?,
            },
        })
    }
}

/// One frame of a trajectory: the `replay --trace` row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub time: f64,
    pub stance: Side,
    /// The joints, and each foot's ankle (`foot`), heel and toe (all three the same point on the
    /// paper's point feet).
    pub pose: Pose,
    /// hip_l, knee_l, hip_r, knee_r (rad).
    pub angles: [f64; 4],
    /// ankle_l, ankle_r (rad, dorsiflexion positive; 0 on the paper's point feet).
    pub ankles: [f64; 2],
}

impl Frame {
    pub fn of(sim: &Walk) -> Frame {
        let ([hl, kl], _) = sim.joint_angles(Side::Left);
        let ([hr, kr], _) = sim.joint_angles(Side::Right);
        Frame {
            time: sim.time(),
            stance: sim.stance(),
            pose: sim.pose(),
            angles: [hl, kl, hr, kr],
            ankles: sim.ankle_angles(),
        }
    }

    /// The columns: the first sixteen as before the walker had feet, the feet after them.
    pub const COLUMNS: [&'static str; 26] = [
        "t", "stance", "hip_x", "hip_y", "knee_l_x", "knee_l_y", "foot_l_x", "foot_l_y", "knee_r_x", "knee_r_y",
        "foot_r_x", "foot_r_y", "hip_l", "knee_l", "hip_r", "knee_r", "heel_l_x", "heel_l_y", "toe_l_x", "toe_l_y",
        "heel_r_x", "heel_r_y", "toe_r_x", "toe_r_y", "ankle_l", "ankle_r",
    ];

    /// The frame as numbers in `COLUMNS` order (stance 0 = left, 1 = right).
    pub fn to_array(&self) -> [f64; 26] {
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
            p.heel[0][0],
            p.heel[0][1],
            p.toe[0][0],
            p.toe[0][1],
            p.heel[1][0],
            p.heel[1][1],
            p.toe[1][0],
            p.toe[1][1],
            self.ankles[0],
            self.ankles[1],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An outcome whose every metric is a different number: its position says which it is.
    fn numbered() -> Outcome {
        let mut m: Vec<f64> = (0..METRICS_LEN).map(|i| i as f64 + 0.5).collect();
        m[4] = 3.0; // an exclusion's code
        for name in COUNT_METRICS {
            let i = METRIC_NAMES.iter().position(|n| *n == name).unwrap();
            m[i] = i as f64;
        }
        Outcome::from_array(&m).expect("an outcome")
    }

    #[test]
    fn every_metric_reads_back_under_its_own_name() {
        let o = numbered();
        assert_eq!(Outcome::from_array(&o.to_array()), Some(o));
        let names: std::collections::BTreeSet<&str> = METRIC_NAMES.iter().copied().collect();
        assert_eq!(names.len(), METRICS_LEN, "each name once");
        let at = |name: &str| o.to_array()[METRIC_NAMES.iter().position(|n| *n == name).unwrap()];
        let g = &o.gait;
        for (name, value) in [
            ("human_rms", g.human_rms),
            ("pelvis_torque", g.pelvis_torque),
            ("human_shape_rms", g.human_shape_rms),
            ("ankle_rms", g.ankle_rms),
            ("people_toe_off", g.people_toe_off),
            ("double_support_share", g.double_support_share),
            ("double_support_stride_share", g.double_support_stride_share),
            ("knee_at_toe_off", g.knee_at_toe_off),
            ("loading_response_flexion", g.loading_response_flexion),
            ("heel_first_share", g.heel_first_share),
            ("toe_last_share", g.toe_last_share),
            ("heel_toe_share", g.heel_toe_share),
            ("required_friction_max", g.required_friction_max),
            ("required_friction_median", g.required_friction_median),
            ("push_off_plantarflexion", g.push_off_plantarflexion),
            ("hip_cycle_0", g.hip_cycle[0]),
            ("knee_cycle_90", g.knee_cycle[9]),
        ] {
            assert_eq!(at(name), value, "{name}");
        }
        // The JSON names them all (the exclusion as walked and its reason).
        let json = metrics_json(&o);
        assert!(json.contains("\"push_off_plantarflexion\":41.5") && json.contains("\"excluded_reason\":\"unstable"));
        assert!(json.contains("\"strides\":27,"), "{json}");
        // Damaged numbers are no outcome.
        let mut bad = o.to_array();
        bad[30] = f64::NAN;
        assert_eq!(Outcome::from_array(&bad), None);
        assert_eq!(Outcome::from_array(&bad[1..]), None);
    }

    #[test]
    fn a_frame_names_each_number_it_carries() {
        let mut pose = Pose { hip: [1.0, 2.0], ..Pose::default() };
        pose.heel = [[3.0, 4.0], [5.0, 6.0]];
        pose.toe = [[7.0, 8.0], [9.0, 10.0]];
        pose.foot = [[11.0, 12.0], [13.0, 14.0]];
        let f = Frame { time: 0.5, stance: Side::Right, pose, angles: [0.1, 0.2, 0.3, 0.4], ankles: [-0.25, 0.125] };
        let v = f.to_array();
        let col = |name: &str| v[Frame::COLUMNS.iter().position(|c| *c == name).unwrap()];
        assert_eq!((col("t"), col("stance"), col("hip_y"), col("foot_r_x")), (0.5, 1.0, 2.0, 13.0));
        assert_eq!((col("heel_l_x"), col("heel_l_y"), col("toe_l_x"), col("toe_l_y")), (3.0, 4.0, 7.0, 8.0));
        assert_eq!((col("heel_r_x"), col("heel_r_y"), col("toe_r_x"), col("toe_r_y")), (5.0, 6.0, 9.0, 10.0));
        assert_eq!((col("knee_r"), col("ankle_l"), col("ankle_r")), (0.4, -0.25, 0.125));
    }
}
