//! One walker with feet driven by its genome: the paper's loop (sensors -> network ->
//! actuators -> torques -> dynamics [2, 3]) on the body with feet (`feet.rs`), where both feet
//! may be down at once.
//!
//! Roles: the stance leg is the one that landed last (the leading leg); the other is in swing
//! from the stance leg's landing on, as in the paper, whose old stance foot lifts at that
//! instant [3.2]. Here it lifts only when the ground would have to pull it down: until then it
//! is in double support, its knee bending under the swing targets and its ankle pushing off
//! (pre-swing, as people's). The touch sensors read whether any point of the foot is down.

use crate::body::{Body, BodyKind};
use crate::controller::{terminal_swing, Actuators, STANCE, SWING};
use crate::dynamics::{Pose, Side};
use crate::feet::{Damping, Feet, Point, DOF, POINTS};
use crate::genome::{AnkleGene, Gene, Genome};
use crate::network::{Network, NODES_PER_LEG, TOUCH};
use crate::sim::{Exclusion, FootContact, Landing, Strike, CLEARANCE, GROUND_TOLERANCE, MAX_JOINT_RATE};

/// The ankle's controller, read once from the genome's ankle genes.
#[derive(Clone, Debug)]
struct Ankle {
    stiffness: f64,
    damping: f64,
    stance_target: f64,
    swing_target: f64,
    /// Plantarflexion torque of the push-off (N m).
    push_off: f64,
    /// The stance thigh behind this angle (rad) starts the push-off in single support.
    push_off_hip: f64,
}

/// The walker with feet, its network and controller, and the bookkeeping of one walk.
#[derive(Clone, Debug)]
pub struct FeetSim {
    pub mech: Feet,
    net: Network,
    act: Actuators,
    ankle: Ankle,
    ankle_torque_max: f64,
    ankle_range: [f64; 2],
    ankle_stop: [f64; 2],
    hip_min: f64,
    knee_min: f64,
    leg: f64,
    pub friction: f64,
    pub dt: f64,
    pub step_index: u64,
    /// The leading leg, which landed last.
    pub stance: Side,
    /// Each foot has risen `CLEARANCE` (all of it) since it last left the ground.
    cleared: [bool; 2],
    pub last_step: Option<Side>,
    /// Where each foot's heel last touched down, and where it last left a footprint.
    pub stood: [[f64; 2]; 2],
    pub footprint: [[f64; 2]; 2],
    pub landings: [u32; 5],
    pub ground: bool,
    pub actuated: bool,
    pub excluded: Exclusion,
    pub hip_x: f64,
    /// The swing leg's foot's lowest point, as of the last step.
    pub swing_foot_y: f64,
    pub pelvis_torque: f64,
    /// Points let go of (lift-offs) and impacts so far: the contact model's own counts.
    pub lift_offs: u32,
    pub impacts: u32,
    /// A foot needs more friction than the sole has, or a pull from the ground, this step: the
    /// contact holds it all the same (as the paper's pinned foot), and the slip is counted.
    pub slipping: bool,
    /// Slips so far (at most one a step).
    pub slips: u32,
    slipped_this_step: bool,
}

/// A joint's torque as its rest part and its damping: `rest - damping x rate`.
#[derive(Clone, Copy, Debug, Default)]
struct Joint {
    rest: f64,
    damping: f64,
}

impl Joint {
    /// The torque at `rate`.
    fn now(self, rate: f64) -> f64 {
        self.rest - self.damping * rate
    }
}

/// Friction below this (N) never counts as a slip: a foot just touching carries rounding.
const FRICTION_SLACK: f64 = 1.0;

impl FeetSim {
    pub fn new(body: &Body, genome: &Genome, rate_hz: u32) -> FeetSim {
        let mut mech = Feet::new(body);
        let f = &body.feet;
        // The paper's starting pose (mid-stance on the left foot, the right leg just after
        // toe-off), the left foot flat, the right foot square to its shin.
        let (thigh, shin, swing_thigh, swing_shin) = (-0.08, -0.12, -0.25, -0.95);
        let hip_speed = 0.8;
        let stance_rate = -hip_speed / (f.shin.length * libm::cos(shin) + body.thigh.length * libm::cos(thigh));
        mech.q = [0.0, 0.0, thigh, shin, 0.0, swing_thigh, swing_shin, swing_shin];
        mech.qd = [0.0, 0.0, stance_rate, stance_rate, 0.0, 2.0, 2.0, 2.0];
        // The pelvis where the left ankle stands at (0, ankle height), moving so the ankle stays.
        let ankle = mech.pose().foot[0];
        mech.q[0] -= ankle[0];
        mech.q[1] += f.ankle_height - ankle[1];
        let heel = mech.point_velocity(Side::Left, Point::Heel);
        mech.qd[0] -= heel[0];
        mech.qd[1] -= heel[1];
        mech.put_down(Side::Left, Point::Heel);
        mech.put_down(Side::Left, Point::Toe);
        mech.impact(None);
        let (t, s) = (body.thigh, f.shin);
        let g = body.gravity;
        let below_knee = s.mass + f.foot_mass;
        let above_knee = body.pelvis_mass + t.mass + below_knee;
        let heel_at = mech.point(Side::Left, Point::Heel);
        let ankle_gene = |a: AnkleGene| genome.ankle(a);
        let stiffness = ankle_gene(AnkleGene::Stiffness);
        let total_mass = mech.total_mass;
        let mut sim = FeetSim {
            net: Network::new(genome, genome.real(Gene::K1), genome.real(Gene::K2)),
            act: Actuators::new(
                genome,
                body,
                [
                    g * (t.mass * t.com * t.length + below_knee * t.length),
                    g * (s.mass * s.com * s.length + f.foot_mass * s.length),
                ],
                g * (s.mass * s.com * s.length + f.foot_mass * s.length),
                g * (t.mass * (1.0 - t.com) * t.length + above_knee * t.length),
            ),
            ankle: Ankle {
                stiffness,
                damping: stiffness * f.ankle_damping_time,
                stance_target: ankle_gene(AnkleGene::StanceTarget),
                swing_target: ankle_gene(AnkleGene::SwingTarget),
                push_off: ankle_gene(AnkleGene::PushOff) * total_mass * g * f.toe,
                push_off_hip: ankle_gene(AnkleGene::PushOffHip),
            },
            ankle_torque_max: f.ankle_torque_max,
            ankle_range: f.ankle_range,
            ankle_stop: f.ankle_stop,
            hip_min: 0.7 * body.leg_length(),
            knee_min: 0.3 * body.leg_length(),
            leg: body.leg_length(),
            friction: f.friction,
            mech,
            dt: 1.0 / rate_hz as f64,
            step_index: 0,
            stance: Side::Left,
            cleared: [true, true],
            last_step: Some(Side::Left),
            stood: [heel_at, [f64::NAN; 2]],
            footprint: [heel_at, [f64::NAN; 2]],
            landings: [0; 5],
            ground: true,
            actuated: true,
            excluded: Exclusion::None,
            hip_x: 0.0,
            swing_foot_y: 0.0,
            pelvis_torque: 0.0,
            lift_offs: 0,
            impacts: 0,
            slipping: false,
            slips: 0,
            slipped_this_step: false,
        };
        sim.check_exclusion();
        sim
    }

    pub fn time(&self) -> f64 {
        self.step_index as f64 * self.dt
    }

    pub fn stance(&self) -> Side {
        self.stance
    }

    pub fn body_kind(&self) -> BodyKind {
        BodyKind::Feet
    }

    pub fn leg_length(&self) -> f64 {
        self.leg
    }

    pub fn pose(&self) -> Pose {
        self.mech.pose()
    }

    /// Hip and knee angles of a leg and their rates.
    pub fn joint_angles(&self, side: Side) -> ([f64; 2], [f64; 2]) {
        let (a, r) = self.mech.joint_angles(side);
        ([a[0], a[1]], [r[0], r[1]])
    }

    pub fn ankle_angles(&self) -> [f64; 2] {
        [self.mech.joint_angles(Side::Left).0[2], self.mech.joint_angles(Side::Right).0[2]]
    }

    pub fn contacts(&self) -> [FootContact; 2] {
        let d = &self.mech.down;
        [
            FootContact { heel: d[0][0].is_some(), toe: d[0][1].is_some() },
            FootContact { heel: d[1][0].is_some(), toe: d[1][1].is_some() },
        ]
    }

    pub fn foot_forces(&self) -> [[f64; 2]; 2] {
        let f = &self.mech.force;
        std::array::from_fn(|side| [f[side][0][0] + f[side][1][0], f[side][0][1] + f[side][1][1]])
    }

    pub fn network(&self) -> &Network {
        &self.net
    }

    fn foot_down(&self, side: Side) -> bool {
        self.mech.down[side as usize].iter().any(|p| p.is_some())
    }

    fn role(&self, side: Side) -> usize {
        if side == self.stance {
            STANCE
        } else {
            SWING
        }
    }

    /// Sensor bits of one leg [2.2]: touch (any point of the foot down), hip-front, hip-back,
    /// knee-back with the role's thresholds.
    fn sensors(&self, side: Side) -> u32 {
        let ([hip, knee], _) = self.joint_angles(side);
        (self.foot_down(side) as u32) << TOUCH | self.act.angle_sensors(self.role(side), hip, knee)
    }

    /// Each actuator's target angle now (rad), [hip_l, knee_l, hip_r, knee_r].
    pub fn actuator_targets(&self) -> [f64; 4] {
        self.act.all_targets(&self.net, self.stance)
    }

    /// Hip and knee torques of one leg, each as (rest, damping): the torque is rest - damping x
    /// rate. The paper's eq. 1 with the stance factor, the weak straight knee and the assists,
    /// from the controller both bodies share (`Actuators`), as on the paper's body
    /// (`Sim::leg_torques`); the limits are applied once the damping's share is known (`step`).
    fn leg_torques(&self, side: Side, hip_falling: bool) -> [Joint; 2] {
        let role = self.role(side);
        let stance = role == STANCE;
        let ([hip, knee], _) = self.joint_angles(side);
        let a = &self.act;
        let leg = side as usize;
        let [hip_target, knee_target] = a.targets(&self.net, leg, role);
        let (ks, kd) = a.gains(role);
        let mut hip_torque = Joint { rest: ks * (hip_target - hip), damping: kd };
        let gain = a.knee_compliance(role) * a.knee_weakness(knee);
        let mut knee_torque = Joint { rest: gain * ks * (knee_target - knee), damping: gain * kd };
        let q = &self.mech.q;
        let (thigh, shin) = (q[crate::feet::angle(leg, 0)], q[crate::feet::angle(leg, 1)]);
        if stance {
            if hip_falling {
                knee_torque.rest -= a.stance_assist(libm::sin(thigh));
            }
        } else {
            if hip_target > hip {
                hip_torque.rest += a.swing_hip_assist(libm::sin(thigh), libm::sin(shin));
            }
            if knee_target > knee {
                knee_torque.rest += a.swing_knee_assist(libm::sin(shin));
            }
        }
        [hip_torque, knee_torque]
    }

    /// The ankle's torque (dorsiflexion positive) as (rest, damping): the stance ankle held
    /// towards its target, pushing off once the stance thigh is behind the push-off angle; the
    /// trailing foot, still down after the other's landing, pushing off; the swing ankle lifting
    /// the toe.
    fn ankle_torque(&self, side: Side) -> Joint {
        let (angles, _) = self.mech.joint_angles(side);
        let (hip, ankle) = (angles[0], angles[2]);
        let a = &self.ankle;
        if !self.actuated {
            Joint::default()
        } else if self.role(side) == STANCE {
            if hip < a.push_off_hip {
                Joint { rest: -a.push_off, damping: a.damping }
            } else {
                Joint { rest: a.stiffness * (a.stance_target - ankle), damping: a.damping }
            }
        } else if self.foot_down(side) {
            Joint { rest: -a.push_off, damping: a.damping }
        } else {
            Joint { rest: 0.3 * a.stiffness * (a.swing_target - ankle), damping: 0.3 * a.damping }
        }
    }

    /// A one-sided stop past `[low, high]` (stiffness, damping), as (rest, damping), or None.
    fn stop(angle: f64, [low, high]: [f64; 2], [k, d]: [f64; 2]) -> Option<Joint> {
        if angle < low {
            Some(Joint { rest: k * (low - angle), damping: d })
        } else if angle > high {
            Some(Joint { rest: k * (high - angle), damping: d })
        } else {
            None
        }
    }

    /// Advance one fixed time step; returns the step's landing, if any (as `Sim::step`).
    pub fn step(&mut self) -> Option<Strike> {
        if self.excluded != Exclusion::None {
            return None;
        }
        let stance = self.stance;
        let swing = stance.other();
        // Per leg: hip, knee, ankle; then the actuators' limits, and whether a stop is engaged.
        let mut joints = [[Joint::default(); 3]; 2];
        if self.actuated {
            let sensors = self.sensors(Side::Left) | self.sensors(Side::Right) << NODES_PER_LEG;
            self.net.update(sensors, self.dt);
            let hip_falling = self.mech.qd[1] < 0.0;
            let [st_hip, st_knee] = self.leg_torques(stance, hip_falling);
            let [sw_hip, mut sw_knee] = self.leg_torques(swing, false);
            let (angles, rates) = self.joint_angles(swing);
            let ts = self.act.terminal_swing;
            if terminal_swing(ts, angles, rates).is_some() {
                sw_knee = Joint { rest: ts[2] * (ts[1] - angles[1]), damping: ts[3] };
            }
            // The stance hip balances a share of the swing hip's torque (as it is now).
            let swing_hip_torque = sw_hip.now(rates[0]);
            let b = self.act.pelvis_balance;
            let st_hip =
                Joint { rest: (1.0 - b) * st_hip.rest - b * swing_hip_torque, damping: (1.0 - b) * st_hip.damping };
            joints[stance as usize] = [st_hip, st_knee, self.ankle_torque(stance)];
            joints[swing as usize] = [sw_hip, sw_knee, self.ankle_torque(swing)];
        }
        let limits = [self.act.hip_torque_max, self.act.knee_torque_max, self.ankle_torque_max];
        let mut stops = [[None; 3]; 2];
        for side in [Side::Left, Side::Right] {
            let (a, _) = self.mech.joint_angles(side);
            stops[side as usize][1] = Self::stop(a[1], [0.0, f64::INFINITY], self.act.knee_stop);
            stops[side as usize][2] = Self::stop(a[2], self.ankle_range, self.ankle_stop);
        }
        let rest: [[f64; 3]; 2] = std::array::from_fn(|l| {
            std::array::from_fn(|j| joints[l][j].rest + stops[l][j].map_or(0.0, |s: Joint| s.rest))
        });
        let damping = Damping {
            joints: std::array::from_fn(|l| {
                std::array::from_fn(|j| joints[l][j].damping + stops[l][j].map_or(0.0, |s: Joint| s.damping))
            }),
            dt: self.dt,
        };
        let rest_force = Feet::joint_forces(rest);
        let qdd = if self.ground {
            let (settled, qdd) = self.mech.settle(&rest_force, &damping);
            let mut slipping = match settled {
                Some(n) => {
                    self.lift_offs += n;
                    false
                }
                None => true,
            };
            for [fx, fy] in self.foot_forces() {
                slipping |= fx.abs() > self.friction * fy + FRICTION_SLACK;
            }
            // A slip is a fault, as a stumble is: counted at most once a step (between one
            // landing and the next), so a foot's contact chattering at the edge of its friction
            // is one slip, not dozens.
            if slipping && !self.slipped_this_step {
                self.slips += 1;
                self.slipped_this_step = true;
            }
            self.slipping = slipping;
            qdd
        } else {
            [0.0; DOF]
        };
        // The torques held over the step: damping at the step's end, then the limits (a stop,
        // the body's own, is not limited).
        let mut torques = [[0.0; 3]; 2];
        for side in [Side::Left, Side::Right] {
            let l = side as usize;
            let (_, rates) = self.mech.joint_angles(side);
            let (t, sh, f) = (2 + 3 * l, 3 + 3 * l, 4 + 3 * l);
            let accel = [qdd[t], qdd[t] - qdd[sh], qdd[f] - qdd[sh]];
            for j in 0..3 {
                let end_rate = rates[j] + self.dt * accel[j];
                let actuator = joints[l][j].rest - joints[l][j].damping * end_rate;
                let actuator = actuator.clamp(-limits[j], limits[j]);
                let stop = stops[l][j].map_or(0.0, |s| s.rest - s.damping * end_rate);
                torques[l][j] = actuator + stop;
            }
        }
        self.pelvis_torque = torques[0][0] + torques[1][0];
        let force = Feet::joint_forces(torques);
        let strike = self.integrate(&force);
        self.mech.follow_slide();
        self.step_index += 1;
        self.check_exclusion();
        strike
    }

    /// Integrate one step under `force` with the points down held. When a point reaches the
    /// ground inside the step, the step is redone up to the crossing (the point's height
    /// interpolated), the point is put down with a plastic impact, and the rest of the step
    /// runs with it held; the same can happen again. A foot that comes down from the air is a
    /// landing, classified as on the paper's body (`Landing`), its place its heel's.
    fn integrate(&mut self, force: &[f64; 6]) -> Option<Strike> {
        const MAX_EVENTS: u32 = 8;
        let mut strike = None;
        let mut remaining = self.dt;
        let mut events = 0;
        let mut before = self.mech.heights();
        loop {
            let (q0, qd0): ([f64; DOF], [f64; DOF]) = (self.mech.q, self.mech.qd);
            self.mech.rk4(force, remaining);
            let after = self.mech.heights();
            for side in 0..2 {
                if !self.foot_down(side_of(side)) && after[2 * side].0 > CLEARANCE && after[2 * side + 1].0 > CLEARANCE
                {
                    self.cleared[side] = true;
                }
            }
            if !self.ground || events == MAX_EVENTS {
                return strike;
            }
            // The earliest point to reach the ground within the step.
            let mut first: Option<(usize, f64)> = None;
            for (i, &(side, point)) in POINTS.iter().enumerate() {
                if self.mech.down[side][point as usize].is_some() {
                    continue;
                }
                let (y, vy) = after[i];
                if y >= 0.0 || (before[i].0 <= 0.0 && vy >= 0.0) {
                    continue;
                }
                let alpha = if before[i].0 > 0.0 { (before[i].0 / (before[i].0 - y)).clamp(0.0, 1.0) } else { 0.0 };
                if first.is_none_or(|(_, a)| alpha < a) {
                    first = Some((i, alpha));
                }
            }
            let Some((i, alpha)) = first else { return strike };
            events += 1;
            self.mech.q = q0;
            self.mech.qd = qd0;
            if alpha > 0.0 {
                self.mech.rk4(force, alpha * remaining);
            }
            let (side, point) = POINTS[i];
            let foot = side_of(side);
            let was_down = self.foot_down(foot);
            self.mech.put_down(foot, point);
            self.lift_offs += self.mech.impact(Some((side, point)));
            self.impacts += 1;
            let time = self.step_index as f64 * self.dt + (self.dt - remaining) + alpha * remaining;
            if !was_down && self.foot_down(foot) {
                let landing = self.land(foot, time);
                if strike.is_none_or(|s: Strike| (landing.kind as u32) < s.kind as u32) {
                    strike = Some(landing);
                }
            }
            remaining *= 1.0 - alpha;
            before = self.mech.heights();
        }
    }

    /// A foot came down from the air: what kind of landing it was, by the paper's body's rules,
    /// measured at the heel (a viewer measures heel prints).
    fn land(&mut self, landed: Side, time: f64) -> Strike {
        let i = landed as usize;
        let mut at = self.mech.point(landed, Point::Heel);
        at[1] = at[1].max(0.0);
        let from = self.footprint[1 - i];
        let length = at[0] - from[0];
        let stood = self.stood[i];
        let kind = Landing::of(at[0] - stood[0], self.cleared[i], length, self.last_step == Some(landed));
        self.stood[i] = at;
        if kind != Landing::Replant {
            self.footprint[i] = at;
            self.stance = landed;
        }
        self.landings[kind as usize] += 1;
        if kind == Landing::Step {
            self.last_step = Some(landed);
        }
        self.cleared[i] = false;
        self.slipped_this_step = false;
        Strike { side: landed, time, length, at, kind }
    }

    fn check_exclusion(&mut self) {
        let m = &self.mech;
        let finite = m.q.iter().chain(m.qd.iter()).all(|x| x.is_finite());
        if !finite || m.qd[2..].iter().any(|x| x.abs() > MAX_JOINT_RATE) {
            self.excluded = Exclusion::Unstable;
            return;
        }
        let pose = m.pose();
        self.hip_x = pose.hip[0];
        let swing = self.stance.other() as usize;
        self.swing_foot_y = pose.heel[swing][1].min(pose.toe[swing][1]);
        let lowest = (0..2).map(|s| pose.heel[s][1].min(pose.toe[s][1])).fold(f64::INFINITY, f64::min);
        if pose.hip[1] < self.hip_min {
            self.excluded = Exclusion::HipTooLow;
        } else if pose.knee[0][1] < self.knee_min || pose.knee[1][1] < self.knee_min {
            self.excluded = Exclusion::KneeTooLow;
        } else if self.ground && lowest < -GROUND_TOLERANCE {
            self.excluded = Exclusion::Sank;
        }
    }
}

#[inline]
fn side_of(i: usize) -> Side {
    if i == 0 {
        Side::Left
    } else {
        Side::Right
    }
}
