//! The paper's controller [2.3, 3.3.2, 3.3.3], the same on both bodies: the genome's real
//! parameters (`Controller`), each actuator's node value mapped onto its target angle, and what
//! eq. 1 needs to make joint torques of them on a body (`Actuators`: the gains by role, the weak
//! straight knee, the compliant swing knee, the assists against gravity, terminal swing, the
//! pelvis balanced by the hips and the torque limits). Each body's step loop (`sim.rs`,
//! `feet_sim.rs`) reads its sensors, updates its network and adds these up its own way.

use crate::body::Body;
use crate::dynamics::Side;
use crate::genome::{Gene, Genome};
use crate::network::{Network, HIP_ACTUATOR, HIP_BACK, HIP_FRONT, KNEE_ACTUATOR, KNEE_BACK};

/// Stance and swing roles index the role-dependent genes.
pub(crate) const STANCE: usize = 0;
pub(crate) const SWING: usize = 1;

/// The controller's real parameters, read once from the genome.
#[derive(Clone, Debug)]
pub struct Controller {
    pub ks: f64,
    pub kd: f64,
    pub stance_factor: f64,
    /// Per role: hip-front, hip-back and knee-back thresholds.
    pub thresholds: [[f64; 3]; 2],
    /// Per role: target angle at actuator value -2 and +2, for the hip and the knee.
    pub hip_target: [[f64; 2]; 2],
    pub knee_target: [[f64; 2]; 2],
    pub swing_assist: f64,
    pub stance_assist: f64,
}

impl Controller {
    pub fn new(g: &Genome) -> Controller {
        Controller {
            ks: g.real(Gene::Ks),
            kd: g.real(Gene::Kd),
            stance_factor: g.real(Gene::StanceFactor),
            thresholds: [
                [g.real(Gene::StanceHipFront), g.real(Gene::StanceHipBack), g.real(Gene::StanceKneeBack)],
                [g.real(Gene::SwingHipFront), g.real(Gene::SwingHipBack), g.real(Gene::SwingKneeBack)],
            ],
            hip_target: [
                [g.real(Gene::StanceHipMin), g.real(Gene::StanceHipMax)],
                [g.real(Gene::SwingHipMin), g.real(Gene::SwingHipMax)],
            ],
            knee_target: [
                [g.real(Gene::StanceKneeMin), g.real(Gene::StanceKneeMax)],
                [g.real(Gene::SwingKneeMin), g.real(Gene::SwingKneeMax)],
            ],
            swing_assist: g.real(Gene::SwingAssist),
            stance_assist: g.real(Gene::StanceAssist),
        }
    }
}

/// Actuator [2.3]: the node value, clamped to [-2, 2], maps linearly onto the target range.
#[inline]
pub(crate) fn target_angle(value: f64, range: [f64; 2]) -> f64 {
    let u = (value.clamp(-2.0, 2.0) + 2.0) * 0.25;
    range[0] + (range[1] - range[0]) * u
}

/// Terminal swing (`Body::terminal_swing_*`: thigh angle, knee target, stiffness, damping): once
/// the swing thigh is forward of the angle and retracting, the knee torque that extends it to
/// land; None before then (eq. 1 drives the knee).
#[inline]
pub(crate) fn terminal_swing(
    [thigh, knee, stiffness, damping]: [f64; 4],
    [hip, swing_knee]: [f64; 2],
    [hip_rate, knee_rate]: [f64; 2],
) -> Option<f64> {
    (stiffness > 0.0 && hip > thigh && hip_rate < 0.0).then_some(stiffness * (knee - swing_knee) - damping * knee_rate)
}

/// The stance hip's torque when it balances `balance` of the swing hip's (`Body::pelvis_balance`):
/// the pelvis is then held by (1 - balance) of the two hips' sum.
#[inline]
pub(crate) fn balanced_stance_hip(stance: f64, swing: f64, balance: f64) -> f64 {
    (1.0 - balance) * stance - balance * swing
}

/// What turns the network's actuator values into joint torques on one body [2.3, 3.3.2, 3.3.3]:
/// the controller's genes and the body's constants, kept flat for the step loop.
#[derive(Clone, Debug)]
pub(crate) struct Actuators {
    pub ctrl: Controller,
    pub hip_torque_max: f64,
    pub knee_torque_max: f64,
    /// The knee's hyper-extension stop: stiffness, damping.
    pub knee_stop: [f64; 2],
    /// The weak straight knee: its floor and the angle it is at full strength from.
    pub knee_weak: [f64; 2],
    pub swing_knee_compliance: f64,
    /// Terminal swing: thigh angle, knee target, stiffness, damping (`Body`).
    pub terminal_swing: [f64; 4],
    pub pelvis_balance: f64,
    /// Gravity moment coefficients: swing leg about the hip (on the thigh and shin angles),
    /// swing shin about the knee, body above the stance knee. Each body's own, from its masses.
    pub swing_hip_moment: [f64; 2],
    pub swing_knee_moment: f64,
    pub stance_knee_moment: f64,
}

impl Actuators {
    /// The genome's controller on `body`, with the body's gravity moments (`Actuators`'s fields).
    pub fn new(
        genome: &Genome,
        body: &Body,
        swing_hip_moment: [f64; 2],
        swing_knee_moment: f64,
        stance_knee_moment: f64,
    ) -> Actuators {
        Actuators {
            ctrl: Controller::new(genome),
            hip_torque_max: body.hip_torque_max,
            knee_torque_max: body.knee_torque_max,
            knee_stop: [body.knee_stop_stiffness, body.knee_stop_damping],
            knee_weak: [body.knee_weak_floor, body.knee_weak_angle],
            swing_knee_compliance: body.swing_knee_compliance,
            terminal_swing: [
                body.terminal_swing_thigh,
                body.terminal_swing_knee,
                body.terminal_swing_stiffness,
                body.terminal_swing_damping,
            ],
            pelvis_balance: body.pelvis_balance,
            swing_hip_moment,
            swing_knee_moment,
            stance_knee_moment,
        }
    }

    /// A leg's angle sensors [2.2] with `role`'s thresholds: hip-front, hip-back, knee-back (the
    /// touch sensor is the body's own).
    #[inline]
    pub fn angle_sensors(&self, role: usize, hip: f64, knee: f64) -> u32 {
        let th = &self.ctrl.thresholds[role];
        ((hip > th[0]) as u32) << HIP_FRONT | ((hip < th[1]) as u32) << HIP_BACK | ((knee > th[2]) as u32) << KNEE_BACK
    }

    /// Leg `leg`'s target angles [hip, knee] in `role`: its actuators' node values mapped onto
    /// the role's ranges [2.3].
    #[inline]
    pub fn targets(&self, net: &Network, leg: usize, role: usize) -> [f64; 2] {
        [
            target_angle(net.actuator(leg, HIP_ACTUATOR), self.ctrl.hip_target[role]),
            target_angle(net.actuator(leg, KNEE_ACTUATOR), self.ctrl.knee_target[role]),
        ]
    }

    /// Each actuator's target angle (rad), [hip_l, knee_l, hip_r, knee_r], with `stance` the
    /// stance leg and the other in swing.
    pub fn all_targets(&self, net: &Network, stance: Side) -> [f64; 4] {
        let mut targets = [0.0; 4];
        for side in [Side::Left, Side::Right] {
            let role = if side == stance { STANCE } else { SWING };
            let leg = side as usize;
            [targets[2 * leg], targets[2 * leg + 1]] = self.targets(net, leg, role);
        }
        targets
    }

    /// Eq. 1's stiffness and damping (ks, kd) in `role`: the stance leg's are the stance factor
    /// times the swing leg's [3.3.2].
    #[inline]
    pub fn gains(&self, role: usize) -> (f64, f64) {
        let c = &self.ctrl;
        let factor = if role == STANCE { c.stance_factor } else { 1.0 };
        (c.ks * factor, c.kd * factor)
    }

    /// The weak straight knee: the straighter the knee, the less it can do (a share of its torque).
    #[inline]
    pub fn knee_weakness(&self, knee: f64) -> f64 {
        self.knee_weak[0] + (1.0 - self.knee_weak[0]) * (knee / self.knee_weak[1]).clamp(0.0, 1.0)
    }

    /// The swing knee is compliant: its gains are a share of the leg's (docs/model.md).
    #[inline]
    pub fn knee_compliance(&self, role: usize) -> f64 {
        if role == STANCE {
            1.0
        } else {
            self.swing_knee_compliance
        }
    }

    /// When the body starts to fall, the stance knee's help against the weight above it [3.3.3],
    /// taken off its torque: `sin_thigh` is the stance thigh angle's sine.
    #[inline]
    pub fn stance_assist(&self, sin_thigh: f64) -> f64 {
        let collapse = self.stance_knee_moment * sin_thigh;
        self.ctrl.stance_assist * collapse.max(0.0)
    }

    /// While the swing leg is being raised, the swing hip's help against the leg's own weight
    /// [3.3.3], from the swing thigh and shin angles' sines.
    #[inline]
    pub fn swing_hip_assist(&self, sin_thigh: f64, sin_shin: f64) -> f64 {
        let moment = self.swing_hip_moment[0] * sin_thigh + self.swing_hip_moment[1] * sin_shin;
        self.ctrl.swing_assist * moment.max(0.0)
    }

    /// The swing knee's help against the shin's weight while it is being raised [3.3.3].
    #[inline]
    pub fn swing_knee_assist(&self, sin_shin: f64) -> f64 {
        let moment = -self.swing_knee_moment * sin_shin;
        self.ctrl.swing_assist * moment.max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terminal_swing_extends_the_knee_only_once_the_thigh_retracts_ahead() {
        let b = Body::default();
        let params =
            [b.terminal_swing_thigh, b.terminal_swing_knee, b.terminal_swing_stiffness, b.terminal_swing_damping];
        // Forward of 0.1 rad and swinging back: the knee bent 0.6 rad is driven towards 0.05 rad.
        let t = terminal_swing(params, [0.3, 0.6], [-1.0, 0.0]).expect("in terminal swing");
        assert!((t - 80.0 * (0.05 - 0.6)).abs() < 1e-12, "{t}");
        // It damps the knee's own motion.
        let moving = terminal_swing(params, [0.3, 0.6], [-1.0, -2.0]).unwrap();
        assert!((moving - t - 16.0).abs() < 1e-12);
        // Still swinging forward, or not yet ahead: eq. 1 keeps the knee.
        assert_eq!(terminal_swing(params, [0.3, 0.6], [1.0, 0.0]), None);
        assert_eq!(terminal_swing(params, [0.05, 0.6], [-1.0, 0.0]), None);
        assert_eq!(terminal_swing([0.1, 0.05, 0.0, 8.0], [0.3, 0.6], [-1.0, 0.0]), None, "switched off");
    }

    #[test]
    fn the_balanced_stance_hip_leaves_the_pelvis_a_share_of_the_hips_sum() {
        for (stance, swing) in [(40.0, 30.0), (-25.0, 60.0), (0.0, -10.0)] {
            for balance in [0.0, 0.5, 1.0] {
                let held = balanced_stance_hip(stance, swing, balance) + swing;
                assert!((held - (1.0 - balance) * (stance + swing)).abs() < 1e-12);
            }
        }
    }
}
