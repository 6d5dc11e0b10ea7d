//! The network seen working: frame by frame through a replay, each of the 20 nodes'
//! binary outputs (8 sensors, 8 hidden, 4 actuators) and each actuator's target angle. The
//! page's network view and `sanwalk replay CODE --network FILE.csv` both read these frames, at
//! the trajectory's frame times (`eval::trajectory`), so frame i lights the nodes of the pose
//! the walker view draws at frame i.

use crate::eval::{simulate, Outcome, Settings};
use crate::genome::Genome;
use crate::network::SOURCES;
use crate::sim::Exclusion;
use crate::walk::Walk;
use core::fmt::Write;

/// One frame: the time, the stance foot, the node outputs and the actuator targets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NetworkFrame {
    pub time: f64,
    pub stance: crate::dynamics::Side,
    /// The 20 node outputs, bit `s` for node `s` (the network's numbering: left leg 0..10 is
    /// touch, hip-front, hip-back, knee-back, hidden 1-4, hip actuator, knee actuator; right
    /// leg 10..20 the same).
    pub outputs: u32,
    /// [hip_l, knee_l, hip_r, knee_r] target angles (rad), `Sim::actuator_targets`.
    pub targets: [f64; 4],
}

/// Each node's name in the network's numbering (the CSV's column names).
pub const NODE_NAMES: [&str; SOURCES] = [
    "touch_l",
    "hip_front_l",
    "hip_back_l",
    "knee_back_l",
    "hidden1_l",
    "hidden2_l",
    "hidden3_l",
    "hidden4_l",
    "hip_actuator_l",
    "knee_actuator_l",
    "touch_r",
    "hip_front_r",
    "hip_back_r",
    "knee_back_r",
    "hidden1_r",
    "hidden2_r",
    "hidden3_r",
    "hidden4_r",
    "hip_actuator_r",
    "knee_actuator_r",
];

/// The target columns after the nodes.
pub const TARGET_NAMES: [&str; 4] = ["hip_target_l", "knee_target_l", "hip_target_r", "knee_target_r"];

/// Numbers per frame in `to_array`: time, stance, the outputs word, four targets.
pub const FRAME_LEN: usize = 7;

impl NetworkFrame {
    pub fn of(sim: &Walk) -> NetworkFrame {
        NetworkFrame {
            time: sim.time(),
            stance: sim.stance(),
            outputs: sim.network().outputs(),
            targets: sim.actuator_targets(),
        }
    }

    /// Whether node `s` outputs 1.
    pub fn lit(&self, s: usize) -> bool {
        self.outputs & (1 << s) != 0
    }

    /// [time, stance (0 left, 1 right), outputs word, hip_l, knee_l, hip_r, knee_r targets].
    pub fn to_array(&self) -> [f64; FRAME_LEN] {
        let [a, b, c, d] = self.targets;
        [self.time, self.stance as u32 as f64, self.outputs as f64, a, b, c, d]
    }
}

/// The network's frames at `fps` (which must divide the physics rate) from t = 0, taken at the
/// same steps as `eval::trajectory`'s, and the outcome. Frame 0 is before the first update: every
/// output 0, the targets at the actuators' resting value.
pub fn network_frames(genome: &Genome, settings: &Settings, fps: u32) -> Result<(Vec<NetworkFrame>, Outcome), String> {
    if fps == 0 || !settings.rate_hz.is_multiple_of(fps) {
        return Err(format!("frame rate {fps} must divide the physics rate {} Hz", settings.rate_hz));
    }
    let every = (settings.rate_hz / fps) as u64;
    let mut frames = Vec::with_capacity((settings.seconds * fps as f64) as usize + 2);
    frames.push(NetworkFrame::of(&Walk::new(&settings.body, genome, settings.rate_hz)));
    let outcome = simulate(genome, settings, |sim, _| {
        if sim.step_index() % every == 0 || sim.excluded() != Exclusion::None {
            frames.push(NetworkFrame::of(sim));
        }
    });
    Ok((frames, outcome))
}

/// The network CSV (`replay --network`): a header `t,stance`, the 20 `NODE_NAMES`, the 4
/// `TARGET_NAMES`; then a row per frame: time in seconds (6 decimals), stance as L or R, each
/// node's output 0 or 1, each target angle in radians (6 decimals).
pub fn network_csv(frames: &[NetworkFrame]) -> String {
    let mut csv = String::from("t,stance");
    for name in NODE_NAMES.iter().chain(TARGET_NAMES.iter()) {
        csv.push(',');
        csv.push_str(name);
    }
    csv.push('\n');
    for f in frames {
        let _ = write!(csv, "{:.6},{}", f.time, f.stance.letter());
        for s in 0..SOURCES {
            csv.push_str(if f.lit(s) { ",1" } else { ",0" });
        }
        for x in f.targets {
            let _ = write!(csv, ",{x:.6}");
        }
        csv.push('\n');
    }
    csv
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::trajectory;
    use crate::network::{NODES_PER_LEG, SENSORS_PER_LEG, TOUCH};

    fn walk() -> Genome {
        let text =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/runs/paper-small-seed1.json"))
                .unwrap();
        let at = text.find("\"code\": \"").or_else(|| text.find("\"code\":\"")).unwrap();
        let rest = &text[at..];
        let start = rest.find(": \"").map(|i| i + 3).or_else(|| rest.find(":\"").map(|i| i + 2)).unwrap();
        let code: String = rest[start..].chars().take_while(|&c| c != '"').collect();
        Genome::from_code(&code).unwrap()
    }

    #[test]
    fn frames_fall_at_the_trajectory_times_and_the_touch_sensor_follows_the_stance_foot() {
        let g = walk();
        let settings = Settings::new(0.5, 5.0);
        let (net, outcome) = network_frames(&g, &settings, 60).unwrap();
        let (traj, same) = trajectory(&g, &settings, 60).unwrap();
        assert_eq!(outcome, same);
        assert_eq!(net.len(), traj.len());
        for (n, f) in net.iter().zip(&traj) {
            assert_eq!(n.time, f.time);
            assert_eq!(n.stance, f.stance);
        }
        assert_eq!(net[0].outputs, 0, "no node has fired before the first update");
        // Once the network has run, exactly the stance leg's touch sensor is on: frames are
        // taken after a step, whose sensors were read at its start, so a frame right after a
        // heel strike may still show the old stance foot; all others agree.
        let agree = net[1..]
            .iter()
            .filter(|f| {
                let stance = f.stance as usize;
                f.lit(stance * NODES_PER_LEG + TOUCH) && !f.lit((1 - stance) * NODES_PER_LEG + TOUCH)
            })
            .count();
        assert!(agree as f64 >= 0.9 * (net.len() - 1) as f64, "{agree} of {}", net.len() - 1);
        // Hidden and actuator nodes switch during a walk: the network is not silent.
        let hidden_or_actuator =
            (0..2).flat_map(|leg| (SENSORS_PER_LEG..NODES_PER_LEG).map(move |k| leg * NODES_PER_LEG + k));
        let switching = hidden_or_actuator.filter(|&s| net.windows(2).any(|w| w[0].lit(s) != w[1].lit(s))).count();
        assert!(switching > 0);
    }

    #[test]
    fn targets_lie_in_each_role_range_and_the_csv_has_a_row_per_frame() {
        let g = walk();
        let settings = Settings::new(0.5, 3.0);
        let (frames, _) = network_frames(&g, &settings, 30).unwrap();
        let ctrl = crate::controller::Controller::new(&g);
        for f in &frames {
            for leg in 0..2 {
                let role = if f.stance as usize == leg { 0 } else { 1 };
                for (range, x) in
                    [(ctrl.hip_target[role], f.targets[2 * leg]), (ctrl.knee_target[role], f.targets[2 * leg + 1])]
                {
                    let (lo, hi) = (range[0].min(range[1]), range[0].max(range[1]));
                    assert!(x >= lo - 1e-12 && x <= hi + 1e-12, "{x} outside {lo}..{hi}");
                }
            }
        }
        let csv = network_csv(&frames);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), frames.len() + 1);
        assert_eq!(lines[0].split(',').count(), 2 + 20 + 4);
        assert!(lines[1].starts_with("0.000000,L,0,0,0,0"));
        assert!(network_frames(&g, &settings, 7).is_err(), "7 does not divide 240");
    }
}
