//! The paper's walker [3.2]: the four-segment chain pinned at the stance foot, its pose and
//! joint angles, and the heel strike, a plastic impact that makes the swing foot the new stance
//! foot.

use super::{solve_spd, Chain, PointMass};
use crate::body::Body;

/// Which foot is the stance foot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Left = 0,
    Right = 1,
}

impl Side {
    pub fn other(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }
    pub fn letter(self) -> char {
        match self {
            Side::Left => 'L',
            Side::Right => 'R',
        }
    }
}

/// Chain segment indices.
pub const STANCE_SHIN: usize = 0;
pub const STANCE_THIGH: usize = 1;
pub const SWING_THIGH: usize = 2;
pub const SWING_SHIN: usize = 3;

/// Points of the body in the plane (x forward, y up), indexed by side. `foot` is the ankle
/// (the shin's end); `heel` and `toe` are the foot's contact points, both at the ankle on the
/// paper's point feet.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    pub hip: [f64; 2],
    pub knee: [[f64; 2]; 2],
    pub foot: [[f64; 2]; 2],
    pub heel: [[f64; 2]; 2],
    pub toe: [[f64; 2]; 2],
}

/// The mechanical state of the walker: the stance foot's pin and the chain's angles.
#[derive(Clone, Debug)]
pub struct Walker {
    pub chain: Chain<4>,
    pub thigh: f64,
    pub shin: f64,
    pub total_mass: f64,
    /// Centres of mass of the five bodies (stance shin, stance thigh, pelvis, swing thigh,
    /// swing shin) as coefficients on the segment directions, from the stance foot.
    pub points: [PointMass<4>; 5],
    /// Coefficients of the swing foot on each segment direction.
    foot_along: [f64; 4],
    pub stance: Side,
    /// The stance foot's pin.
    pub foot: [f64; 2],
    pub q: [f64; 4],
    pub qd: [f64; 4],
}

impl Walker {
    pub fn new(body: &Body) -> Walker {
        let (t, s) = (body.thigh, body.shin);
        let (lt, ls) = (t.length, s.length);
        let points = [
            PointMass { mass: s.mass, along: [-(1.0 - s.com) * ls, 0.0, 0.0, 0.0] },
            PointMass { mass: t.mass, along: [-ls, -(1.0 - t.com) * lt, 0.0, 0.0] },
            PointMass { mass: body.pelvis_mass, along: [-ls, -lt, 0.0, 0.0] },
            PointMass { mass: t.mass, along: [-ls, -lt, t.com * lt, 0.0] },
            PointMass { mass: s.mass, along: [-ls, -lt, lt, s.com * ls] },
        ];
        let inertia = [s.inertia(), t.inertia(), t.inertia(), s.inertia()];
        Walker {
            chain: Chain::new(&points, inertia, body.gravity),
            points,
            thigh: lt,
            shin: ls,
            total_mass: body.total_mass(),
            foot_along: [-ls, -lt, lt, ls],
            stance: Side::Left,
            foot: [0.0, 0.0],
            q: [0.0; 4],
            qd: [0.0; 4],
        }
    }

    /// Place the walker: stance side, stance foot position, angles and rates.
    pub fn set(&mut self, stance: Side, foot: [f64; 2], q: [f64; 4], qd: [f64; 4]) {
        self.stance = stance;
        self.foot = foot;
        self.q = q;
        self.qd = qd;
    }

    pub fn hip(&self) -> [f64; 2] {
        let (s0, c0) = libm::sincos(self.q[0]);
        let (s1, c1) = libm::sincos(self.q[1]);
        [self.foot[0] - self.shin * s0 - self.thigh * s1, self.foot[1] + self.shin * c0 + self.thigh * c1]
    }

    /// Hip, knees and feet, indexed by side (0 left, 1 right).
    pub fn pose(&self) -> Pose {
        let (mut sin, mut cos) = ([0.0; 4], [0.0; 4]);
        for i in 0..4 {
            (sin[i], cos[i]) = libm::sincos(self.q[i]);
        }
        self.pose_from(&sin, &cos)
    }

    /// `pose` from the sines and cosines of the chain's angles, already computed.
    pub fn pose_from(&self, sin: &[f64; 4], cos: &[f64; 4]) -> Pose {
        let e = |i: usize| [sin[i], -cos[i]];
        let (e0, e1, e2, e3) = (e(0), e(1), e(2), e(3));
        let stance_foot = self.foot;
        let stance_knee = [stance_foot[0] - self.shin * e0[0], stance_foot[1] - self.shin * e0[1]];
        let hip = [stance_knee[0] - self.thigh * e1[0], stance_knee[1] - self.thigh * e1[1]];
        let swing_knee = [hip[0] + self.thigh * e2[0], hip[1] + self.thigh * e2[1]];
        let swing_foot = [swing_knee[0] + self.shin * e3[0], swing_knee[1] + self.shin * e3[1]];
        let st = self.stance as usize;
        let mut pose = Pose { hip, ..Pose::default() };
        pose.knee[st] = stance_knee;
        pose.foot[st] = stance_foot;
        pose.knee[1 - st] = swing_knee;
        pose.foot[1 - st] = swing_foot;
        pose.heel = pose.foot;
        pose.toe = pose.foot;
        pose
    }

    /// Hip and knee angles of one leg (model 1: hip = thigh from the downward vertical,
    /// knee = flexion of the shin behind the thigh) and their rates.
    #[inline]
    pub fn joint_angles(&self, side: Side) -> ([f64; 2], [f64; 2]) {
        let (thigh, shin) = if side == self.stance { (STANCE_THIGH, STANCE_SHIN) } else { (SWING_THIGH, SWING_SHIN) };
        ([self.q[thigh], self.q[thigh] - self.q[shin]], [self.qd[thigh], self.qd[thigh] - self.qd[shin]])
    }

    /// Total mechanical energy, potential from the ground.
    pub fn energy(&self) -> f64 {
        self.chain.energy(&self.q, &self.qd) + self.total_mass * self.chain.gravity * self.foot[1]
    }

    /// Height and vertical velocity of the swing foot.
    #[inline]
    pub fn swing_foot_height(&self, sin: &[f64; 4], cos: &[f64; 4]) -> (f64, f64) {
        let mut y = self.foot[1];
        let mut vy = 0.0;
        for i in 0..4 {
            y -= self.foot_along[i] * cos[i];
            vy += self.foot_along[i] * sin[i] * self.qd[i];
        }
        (y, vy)
    }

    /// Generalised forces from joint torques of the stance and swing legs
    /// ([hip, knee] each; a positive knee torque flexes the knee).
    #[inline]
    pub fn joint_forces(stance: [f64; 2], swing: [f64; 2]) -> [f64; 4] {
        [-stance[1], stance[0] + stance[1], swing[0] + swing[1], -swing[1]]
    }

    /// Heel strike: the swing foot becomes the stance foot at this instant. The impact is
    /// plastic: the new stance foot stops, and the joint velocities follow from the impact
    /// equations of the chain with its base free, M_e (v+ - v-) = J^T lambda, J v+ = 0, where J
    /// is the swing foot's Jacobian. Positions do not change; only labels and velocities do.
    pub fn heel_strike(&mut self) {
        let (mut sin, mut cos) = ([0.0; 4], [0.0; 4]);
        for i in 0..4 {
            (sin[i], cos[i]) = libm::sincos(self.q[i]);
        }
        // Extended coordinates (x0, y0, q0..q3) of the chain with its base free.
        let mut m = [[0.0; 6]; 6];
        m[0][0] = self.total_mass;
        m[1][1] = self.total_mass;
        for i in 0..4 {
            let b = self.chain.b[i];
            m[0][2 + i] = b * cos[i];
            m[2 + i][0] = b * cos[i];
            m[1][2 + i] = b * sin[i];
            m[2 + i][1] = b * sin[i];
            for j in 0..4 {
                m[2 + i][2 + j] = self.chain.a[i][j] * (cos[i] * cos[j] + sin[i] * sin[j]);
            }
        }
        let mut jac = [[0.0; 6]; 2];
        jac[0][0] = 1.0;
        jac[1][1] = 1.0;
        for i in 0..4 {
            jac[0][2 + i] = self.foot_along[i] * cos[i];
            jac[1][2 + i] = self.foot_along[i] * sin[i];
        }
        let mut v = [0.0; 6];
        v[2..].copy_from_slice(&self.qd);
        // M^-1 J^T, column by column.
        let minv_jt = [solve_spd(m, jac[0]), solve_spd(m, jac[1])];
        // The 2x2 operator J M^-1 J^T and the foot's velocity J v.
        let mut op = [[0.0; 2]; 2];
        let mut jv = [0.0; 2];
        for r in 0..2 {
            for c in 0..2 {
                op[r][c] = dot(&jac[r], &minv_jt[c]);
            }
            jv[r] = dot(&jac[r], &v);
        }
        let lambda = solve_spd(op, jv);
        for k in 0..6 {
            v[k] -= minv_jt[0][k] * lambda[0] + minv_jt[1][k] * lambda[1];
        }
        let pose = self.pose();
        let new_stance = self.stance.other();
        self.foot = pose.foot[new_stance as usize];
        self.stance = new_stance;
        self.q = [self.q[3], self.q[2], self.q[1], self.q[0]];
        self.qd = [v[5], v[4], v[3], v[2]];
    }
}

#[inline]
fn dot(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
