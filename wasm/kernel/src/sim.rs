//! One walker driven by its genome: sensors -> network -> actuators -> torques -> dynamics,
//! with heel strikes and the exclusions of unnatural gaits [paper 2, 3, 4].
//!
//! Fixed order each step: read the sensors from the state at the start of the step, update
//! the network, compute the torques, integrate one fixed time step, then handle a heel strike
//! inside the step (found by interpolating the swing foot's height to its crossing).
//!
//! This file is the paper's body's step loop, and what a walk's landings and exclusions are on
//! either body; the controller the two bodies share (genes, actuator targets, eq. 1's parts) is
//! `controller.rs`.

use crate::body::Body;
use crate::controller::{balanced_stance_hip, terminal_swing, Actuators, STANCE, SWING};
use crate::dynamics::{Side, Walker, STANCE_SHIN, STANCE_THIGH, SWING_SHIN, SWING_THIGH};
use crate::genome::{Gene, Genome};
use crate::network::{Network, NODES_PER_LEG, TOUCH};

/// Physics steps per second (RK4). 240 Hz divides the export frame rates 24, 30, 60 and 120.
pub const DEFAULT_RATE_HZ: u32 = 240;

/// A swing foot must rise this high above the ground before its landing counts as a heel
/// strike: a foot scuffing along the ground is not a step.
pub const CLEARANCE: f64 = 0.01;

/// Faster than any joint of a walking body turns (rad/s): beyond it the simulation is
/// taken as blown up. Walking stays under 10 rad/s; a fast kick reaches about 30.
pub const MAX_JOINT_RATE: f64 = 40.0;

/// How far a foot may be inside the ground before the walk stops (m): landings are found
/// to well under this, so only a walker sinking on both feet reaches it.
pub const GROUND_TOLERANCE: f64 = 0.001;

/// Why a gait was stopped early as unnatural [paper 4] or unstable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exclusion {
    None = 0,
    /// The hip fell below 0.7 of the leg length.
    HipTooLow = 1,
    /// A knee fell below 0.3 of the leg length.
    KneeTooLow = 2,
    /// The state stopped being finite or a joint spun faster than any body can (blew up).
    Unstable = 3,
    /// A foot went more than 1 mm into the ground: both feet were driven down at once, a
    /// double support the model does not have [3.2], and the walker sank.
    Sank = 4,
}

impl Exclusion {
    pub const ALL: [Exclusion; 5] =
        [Exclusion::None, Exclusion::HipTooLow, Exclusion::KneeTooLow, Exclusion::Unstable, Exclusion::Sank];

    pub fn name(self) -> &'static str {
        match self {
            Exclusion::None => "none",
            Exclusion::HipTooLow => "hip too low",
            Exclusion::KneeTooLow => "knee too low",
            Exclusion::Unstable => "unstable simulation",
            Exclusion::Sank => "foot sank into the ground",
        }
    }

    pub fn from_code(code: u32) -> Option<Exclusion> {
        Exclusion::ALL.get(code as usize).copied()
    }
}

/// A landing less than this far ahead of the stance foot (m) is level with it or behind it:
/// a viewer sees the swing foot catch the ground, not a footprint ahead.
pub const STEP_MIN: f64 = 0.10;

/// A foot that lands within this distance (m) of where it last stood has landed in place.
pub const IN_PLACE: f64 = 0.01;

/// What a landing of the swing foot was. Only a `Step` is a step; every other kind is
/// counted in the outcome and never pays (docs/model.md, "Steps").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Landing {
    /// The swing foot, having cleared the ground, landed at least `STEP_MIN` ahead of the
    /// stance foot, and it is the other foot than the last step's: a footprint ahead.
    Step = 0,
    /// The swing foot, having cleared the ground, touched it level with or behind the stance
    /// foot: a toe catch, a stumble.
    Stumble = 1,
    /// The swing foot landed without having cleared the ground (a shuffle).
    Scuff = 2,
    /// The foot of the last step landed ahead again while the other foot had only re-planted:
    /// the same foot twice, not a step.
    Stutter = 3,
    /// A foot landed again where it stood: the old stance foot, still driven into the ground,
    /// touching down at once (the model's stand-in for double support [3.2]).
    Replant = 4,
}

impl Landing {
    pub const ALL: [Landing; 5] = [Landing::Step, Landing::Stumble, Landing::Scuff, Landing::Stutter, Landing::Replant];

    /// Kinds that mean the walk went wrong (a replant is the normal double-support chatter).
    pub fn is_fault(self) -> bool {
        matches!(self, Landing::Stumble | Landing::Scuff | Landing::Stutter)
    }

    pub fn name(self) -> &'static str {
        match self {
            Landing::Step => "step",
            Landing::Stumble => "stumble",
            Landing::Scuff => "scuff",
            Landing::Stutter => "stutter",
            Landing::Replant => "replant",
        }
    }

    pub fn from_code(code: u32) -> Option<Landing> {
        Landing::ALL.get(code as usize).copied()
    }

    /// What a landing is, on either body: `moved`, how far forward the foot landed from where
    /// it last stood; `cleared`, whether it cleared the ground since it left it; `length`, the
    /// step's length from the other foot's footprint; `again`, whether it is the foot of the
    /// last step.
    pub(crate) fn of(moved: f64, cleared: bool, length: f64, again: bool) -> Landing {
        if moved.abs() < IN_PLACE {
            Landing::Replant
        } else if !cleared {
            Landing::Scuff
        } else if length < STEP_MIN {
            Landing::Stumble
        } else if again {
            Landing::Stutter
        } else {
            Landing::Step
        }
    }
}

/// A landing of the swing foot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Strike {
    /// The foot that landed.
    pub side: Side,
    pub time: f64,
    /// Forward distance from the stance foot's footprint (where it landed) to the one that
    /// landed (negative if it landed behind).
    pub length: f64,
    pub at: [f64; 2],
    pub kind: Landing,
}

/// Which of a foot's contact points are on the ground. On the paper's point feet both are the
/// one point at the shin's end.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FootContact {
    pub heel: bool,
    pub toe: bool,
}

impl FootContact {
    /// Any point of the foot is down: the leg is in stance.
    pub fn down(self) -> bool {
        self.heel || self.toe
    }
}

/// The walker, its network and controller, and the bookkeeping of one simulated walk.
#[derive(Clone, Debug)]
pub struct Sim {
    pub walker: Walker,
    net: Network,
    act: Actuators,
    hip_min: f64,
    knee_min: f64,
    /// sin and cos of the chain's angles for the current state, computed once per step.
    sin: [f64; 4],
    cos: [f64; 4],
    pub dt: f64,
    pub step_index: u64,
    pub swing_cleared: bool,
    /// The foot of the last counted step: steps alternate feet, so a foot that lands again
    /// after a stutter (its re-planted partner kept the body) is not a second step.
    pub last_step: Option<Side>,
    /// Where each foot (by `Side`) last stood, to tell a landing in place.
    pub stood: [[f64; 2]; 2],
    /// Where each foot last left a footprint (a landing that is not a replant; the start's
    /// stance foot): a step's length is from the other foot's footprint, as a viewer measures
    /// the drawn footprints, though replants may have crept the foot since.
    pub footprint: [[f64; 2]; 2],
    /// Landings so far, by `Landing` kind.
    pub landings: [u32; 5],
    /// Off for physics tests: no heel strikes, feet pass through the ground.
    pub ground: bool,
    /// Off for physics tests: no actuator or assist torques (the knee stop stays).
    pub actuated: bool,
    pub excluded: Exclusion,
    /// The hip's forward position as of the last finite state (distance survives a blow-up).
    pub hip_x: f64,
    /// The swing foot's height as of the last step.
    pub swing_foot_y: f64,
    /// The torque holding the pelvis upright over the last step (N m): the sum of the hip
    /// torques, whose reaction on the pelvis the body does not balance (docs/model.md).
    pub pelvis_torque: f64,
}

impl Sim {
    pub fn new(body: &Body, genome: &Genome, rate_hz: u32) -> Sim {
        let mut walker = Walker::new(body);
        // Reading for the fixed starting pose: mid-stance on the left foot, the right leg
        // behind just after toe-off, the hip moving forward at a slow walking speed.
        let q = [-0.12, -0.08, -0.25, -0.95];
        let hip_speed = 0.8;
        let stance_rate = -hip_speed / (body.shin.length * libm::cos(q[0]) + body.thigh.length * libm::cos(q[1]));
        walker.set(Side::Left, [0.0, 0.0], q, [stance_rate, stance_rate, 2.0, 2.0]);
        let (t, s) = (body.thigh, body.shin);
        let g = body.gravity;
        let above_knee = body.pelvis_mass + t.mass + s.mass;
        let mut sim = Sim {
            walker,
            net: Network::new(genome, genome.real(Gene::K1), genome.real(Gene::K2)),
            act: Actuators::new(
                genome,
                body,
                [g * (t.mass * t.com * t.length + s.mass * t.length), g * s.mass * s.com * s.length],
                g * s.mass * s.com * s.length,
                g * (t.mass * (1.0 - t.com) * t.length + above_knee * t.length),
            ),
            hip_min: 0.7 * body.leg_length(),
            knee_min: 0.3 * body.leg_length(),
            sin: [0.0; 4],
            cos: [0.0; 4],
            dt: 1.0 / rate_hz as f64,
            step_index: 0,
            swing_cleared: true,
            last_step: Some(Side::Left),
            stood: [[0.0; 2], [f64::NAN; 2]],
            footprint: [[0.0; 2], [f64::NAN; 2]],
            landings: [0; 5],
            ground: true,
            actuated: true,
            excluded: Exclusion::None,
            hip_x: 0.0,
            swing_foot_y: 0.0,
            pelvis_torque: 0.0,
        };
        sim.refresh_trig();
        sim.check_exclusion();
        sim
    }

    /// Recompute the shared sines and cosines after the state changed.
    #[inline]
    fn refresh_trig(&mut self) {
        for i in 0..4 {
            (self.sin[i], self.cos[i]) = libm::sincos(self.walker.q[i]);
        }
    }

    /// Where the joints and feet are now (from the step's cached sines and cosines).
    pub fn pose(&self) -> crate::dynamics::Pose {
        self.walker.pose_from(&self.sin, &self.cos)
    }

    pub fn time(&self) -> f64 {
        self.step_index as f64 * self.dt
    }

    /// Sensor bits of one leg [2.2]: touch, hip-front, hip-back, knee-back.
    #[inline]
    fn sensors(&self, side: Side) -> u32 {
        let role = if side == self.walker.stance { STANCE } else { SWING };
        let ([hip, knee], _) = self.walker.joint_angles(side);
        ((role == STANCE) as u32) << TOUCH | self.act.angle_sensors(role, hip, knee)
    }

    /// Torques of one leg, [hip, knee]: eq. 1 with the stance factor, the weak straight knee,
    /// the assist torques and the limits [2.3, 3.3.2, 3.3.3].
    #[inline]
    fn leg_torques(&self, side: Side, sin: &[f64; 4], hip_falling: bool) -> [f64; 2] {
        let stance = side == self.walker.stance;
        let role = if stance { STANCE } else { SWING };
        let ([hip, knee], [hip_rate, knee_rate]) = self.walker.joint_angles(side);
        let a = &self.act;
        let [hip_target, knee_target] = a.targets(&self.net, side as usize, role);
        let (ks, kd) = a.gains(role);
        let mut hip_torque = ks * (hip_target - hip) - kd * hip_rate;
        let weak = a.knee_weakness(knee);
        let compliance = a.knee_compliance(role);
        let mut knee_torque = compliance * (ks * (knee_target - knee) - kd * knee_rate) * weak;
        if stance {
            if hip_falling {
                knee_torque -= a.stance_assist(sin[STANCE_THIGH]);
            }
        } else {
            if hip_target > hip {
                hip_torque += a.swing_hip_assist(sin[SWING_THIGH], sin[SWING_SHIN]);
            }
            if knee_target > knee {
                knee_torque += a.swing_knee_assist(sin[SWING_SHIN]);
            }
        }
        [
            hip_torque.clamp(-a.hip_torque_max, a.hip_torque_max),
            knee_torque.clamp(-a.knee_torque_max, a.knee_torque_max),
        ]
    }

    /// The knee's hyper-extension stop: a stiff one-sided spring-damper below zero flexion.
    #[inline]
    fn knee_stop(&self, knee: f64, knee_rate: f64) -> f64 {
        if knee < 0.0 {
            (-self.act.knee_stop[0] * knee - self.act.knee_stop[1] * knee_rate).max(0.0)
        } else {
            0.0
        }
    }

    /// Advance one fixed time step. Returns the landing of the step, if any: a step if one
    /// was made, else the most telling other landing (`Landing` order).
    pub fn step(&mut self) -> Option<Strike> {
        if self.excluded != Exclusion::None {
            return None;
        }
        let w = &self.walker;
        let sin = self.sin;
        let stance = w.stance;
        let swing = stance.other();
        let mut stance_torque = [0.0; 2];
        let mut swing_torque = [0.0; 2];
        if self.actuated {
            let sensors = self.sensors(Side::Left) | self.sensors(Side::Right) << NODES_PER_LEG;
            self.net.update(sensors, self.dt);
            let hip_vy =
                -w.shin * sin[STANCE_SHIN] * w.qd[STANCE_SHIN] - w.thigh * sin[STANCE_THIGH] * w.qd[STANCE_THIGH];
            stance_torque = self.leg_torques(stance, &sin, hip_vy < 0.0);
            swing_torque = self.leg_torques(swing, &sin, false);
            let (angles, rates) = self.walker.joint_angles(swing);
            let a = &self.act;
            if let Some(t) = terminal_swing(a.terminal_swing, angles, rates) {
                swing_torque[1] = t.clamp(-a.knee_torque_max, a.knee_torque_max);
            }
            stance_torque[0] = balanced_stance_hip(stance_torque[0], swing_torque[0], a.pelvis_balance)
                .clamp(-a.hip_torque_max, a.hip_torque_max);
        }
        self.pelvis_torque = stance_torque[0] + swing_torque[0];
        let w = &self.walker;
        stance_torque[1] +=
            self.knee_stop(w.q[STANCE_THIGH] - w.q[STANCE_SHIN], w.qd[STANCE_THIGH] - w.qd[STANCE_SHIN]);
        swing_torque[1] += self.knee_stop(w.q[SWING_THIGH] - w.q[SWING_SHIN], w.qd[SWING_THIGH] - w.qd[SWING_SHIN]);
        let force = Walker::joint_forces(stance_torque, swing_torque);

        let strike = self.integrate(force);
        self.step_index += 1;
        self.check_exclusion();
        strike
    }

    /// Integrate one time step under `force`. When the swing foot reaches the ground inside
    /// the step, the step is redone up to the crossing (found by interpolating the foot's
    /// height), the feet swap with a plastic impact, and the rest of the step runs on the new
    /// stance foot; the same can happen again within the rest of the step. Double support is
    /// not modelled [3.2]: a foot that lifts but is still driven into the ground lands again
    /// at once (a replant), and such alternations converge on the velocities of double
    /// support. Each landing is classified (`Landing`); only a step is a step.
    fn integrate(&mut self, mut force: [f64; 4]) -> Option<Strike> {
        const MAX_EVENTS: u32 = 8;
        let mut strike = None;
        let mut remaining = self.dt;
        let mut events = 0;
        let mut first_rk4 = true;
        // The two feet's pins while they swap within this step, so a foot that lands back
        // where it stood is pinned exactly there, to the bit.
        let mut pins: [Option<[f64; 2]>; 2] = [None, None];
        pins[self.walker.stance as usize] = Some(self.walker.foot);
        loop {
            let (y_before, _) = self.walker.swing_foot_height(&self.sin, &self.cos);
            let (q0, qd0) = (self.walker.q, self.walker.qd);
            let w = &mut self.walker;
            if first_rk4 {
                w.chain.rk4_from(&mut w.q, &mut w.qd, &self.sin, &self.cos, &force, remaining);
                first_rk4 = false;
            } else {
                w.chain.rk4(&mut w.q, &mut w.qd, &force, remaining);
            }
            self.refresh_trig();
            let (y_after, _) = self.walker.swing_foot_height(&self.sin, &self.cos);
            if y_after > CLEARANCE {
                self.swing_cleared = true;
            }
            if !self.ground || y_after >= 0.0 || events == MAX_EVENTS {
                return strike;
            }
            events += 1;
            let alpha = if y_before > 0.0 { (y_before / (y_before - y_after)).clamp(0.0, 1.0) } else { 0.0 };
            let w = &mut self.walker;
            w.q = q0;
            w.qd = qd0;
            if alpha > 0.0 {
                w.chain.rk4(&mut w.q, &mut w.qd, &force, alpha * remaining);
            }
            // From the other foot's footprint (where the old stance foot landed), not from
            // where replants may have crept it since.
            let from = self.footprint[w.stance as usize];
            w.heel_strike();
            let landed = w.stance;
            match pins[landed as usize] {
                Some(pin) => w.foot = pin,
                None => pins[landed as usize] = Some(w.foot),
            }
            let length = w.foot[0] - from[0];
            let stood = self.stood[landed as usize];
            let kind = Landing::of(w.foot[0] - stood[0], self.swing_cleared, length, self.last_step == Some(landed));
            self.stood[landed as usize] = w.foot;
            if kind != Landing::Replant {
                self.footprint[landed as usize] = w.foot;
            }
            self.landings[kind as usize] += 1;
            if kind == Landing::Step {
                self.last_step = Some(landed);
            }
            if strike.is_none_or(|s: Strike| (kind as u32) < s.kind as u32) {
                strike = Some(Strike {
                    side: landed,
                    time: self.step_index as f64 * self.dt + (self.dt - remaining) + alpha * remaining,
                    length,
                    at: w.foot,
                    kind,
                });
            }
            self.swing_cleared = false;
            // The joint torques stay on their physical segments: relabel them for the new chain.
            force = [force[3], force[2], force[1], force[0]];
            remaining *= 1.0 - alpha;
            self.refresh_trig();
        }
    }

    fn check_exclusion(&mut self) {
        let w = &self.walker;
        let finite = w.q.iter().chain(w.qd.iter()).all(|x| x.is_finite());
        if !finite || w.qd.iter().any(|x| x.abs() > MAX_JOINT_RATE) {
            self.excluded = Exclusion::Unstable;
            return;
        }
        let stance_knee = w.foot[1] + w.shin * self.cos[STANCE_SHIN];
        let hip = stance_knee + w.thigh * self.cos[STANCE_THIGH];
        let swing_knee = hip - w.thigh * self.cos[SWING_THIGH];
        self.hip_x = w.foot[0] - w.shin * self.sin[STANCE_SHIN] - w.thigh * self.sin[STANCE_THIGH];
        self.swing_foot_y = w.swing_foot_height(&self.sin, &self.cos).0;
        if hip < self.hip_min {
            self.excluded = Exclusion::HipTooLow;
        } else if stance_knee < self.knee_min || swing_knee < self.knee_min {
            self.excluded = Exclusion::KneeTooLow;
        } else if self.ground && w.foot[1].min(self.swing_foot_y) < -GROUND_TOLERANCE {
            self.excluded = Exclusion::Sank;
        }
    }

    /// The body this walker is.
    pub fn body_kind(&self) -> crate::body::BodyKind {
        crate::body::BodyKind::Paper
    }

    /// Hip to ankle with the knee straight (m).
    pub fn leg_length(&self) -> f64 {
        self.walker.thigh + self.walker.shin
    }

    /// The stance leg: the one whose foot carries the body (on two feet, the leading one, which
    /// landed last).
    pub fn stance(&self) -> Side {
        self.walker.stance
    }

    /// Hip and knee angles of one leg and their rates (`Walker::joint_angles`).
    pub fn joint_angles(&self, side: Side) -> ([f64; 2], [f64; 2]) {
        self.walker.joint_angles(side)
    }

    /// Ankle angles by side (rad, dorsiflexion positive: the foot turned up from square to the
    /// shin). The paper's point feet have no ankle: 0.
    pub fn ankle_angles(&self) -> [f64; 2] {
        [0.0; 2]
    }

    /// Which contact points of each foot (by side) are on the ground after this step.
    pub fn contacts(&self) -> [FootContact; 2] {
        let mut c = [FootContact::default(); 2];
        if self.ground {
            c[self.walker.stance as usize] = FootContact { heel: true, toe: true };
        }
        c
    }

    /// The ground's force on each foot (by side) over the last step, [forward, up] (N): the sum
    /// over the foot's points that are down. Not computed on the paper's body, whose stance
    /// foot is a pin: zeros there.
    pub fn foot_forces(&self) -> [[f64; 2]; 2] {
        [[0.0; 2]; 2]
    }

    /// Node values of the network (for inspection and tests).
    pub fn network(&self) -> &Network {
        &self.net
    }

    /// Each actuator's target angle now (rad), [hip_l, knee_l, hip_r, knee_r]: its node value
    /// mapped onto its leg's range for the leg's current role, as `leg_torques` maps it [2.3].
    pub fn actuator_targets(&self) -> [f64; 4] {
        self.act.all_targets(&self.net, self.walker.stance)
    }
}
