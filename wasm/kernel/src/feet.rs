//! Dynamics of the body with feet [beyond the paper, 3.2; model 2 readings]: the pelvis free in
//! the plane (its position two coordinates, its orientation held upright from outside as in
//! the paper), each leg a thigh, a shin and a rigid foot with a heel and a toe point.
//!
//! The paper avoids double support because moving the body with both feet down "needs inverse
//! kinematics" (3.2). Integrated as a constrained system it needs none: the points on the
//! ground are held by `M q'' = Q + G^T lambda`, `G q'' = -G' q' - 2 a G q' - a^2 phi`
//! (Baumgarte), and `lambda` is the ground's force on them. A point leaves the ground when its
//! vertical force would pull (unilateral contact); a point reaching the ground is a plastic
//! impact with every point then down held. The same equations hold with no point down (flight).
//!
//! Coordinates: q = (pelvis x, pelvis y, then per leg, left first, the absolute angles of
//! thigh, shin and foot). Angles are from the downward vertical, positive forward
//! (counter-clockwise with x forward and y up): a part at angle t is its hanging shape rotated
//! by t. A foot at angle 0 is flat.
//!
//! Two legs share no part, so the angles' mass matrix is two 3x3 blocks coupled only through
//! the pelvis: `M = [[m I, U], [U^T, diag(C_left, C_right)]]`, solved by its Schur complement on
//! the pelvis (two 3x3 inverses and one 2x2 a step).
//!
//! This file is the body's parts and state, its points and pose, and its energy; the equations
//! of motion (the mass matrix by blocks and its solve) are `feet/motion.rs`, the contact and
//! impact model (the points held, let go and landing) `feet/contact.rs`, the RK4 step
//! `feet/rk4.rs`.

use crate::body::Body;
use crate::dynamics::Side;

mod contact;
mod motion;
mod rk4;

pub use motion::Damping;

/// Degrees of freedom: the pelvis's x and y, three angles per leg.
pub const DOF: usize = 8;
/// Index of leg `side`'s thigh, shin and foot angle in q.
#[inline]
pub const fn angle(side: usize, part: usize) -> usize {
    2 + 3 * side + part
}
pub const THIGH: usize = 0;
pub const SHIN: usize = 1;
pub const FOOT: usize = 2;

/// The foot's contact points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Point {
    Heel = 0,
    Toe = 1,
}

/// Rotation of a local vector by angle (sin, cos).
#[inline]
fn rot(s: f64, c: f64, r: [f64; 2]) -> [f64; 2] {
    [r[0] * c - r[1] * s, r[0] * s + r[1] * c]
}

/// A point of a leg: its local vectors on the thigh, shin and foot (each rotated by its part's
/// angle and summed from the pelvis).
#[derive(Clone, Copy, Debug)]
struct LegPoint {
    along: [[f64; 2]; 3],
}

/// The mechanics of the body with feet: constant tables and the state.
#[derive(Clone, Debug)]
pub struct Feet {
    /// Per leg (both legs alike): A_ij = sum m r_i . r_j, B_ij = sum m r_i x r_j over the leg's
    /// masses, with each part's inertia about its own centre on A's diagonal; S_i = sum m r_i.
    a: [[f64; 3]; 3],
    b: [[f64; 3]; 3],
    s: [[f64; 2]; 3],
    pub total_mass: f64,
    pub gravity: f64,
    heel: LegPoint,
    toe: LegPoint,
    pub thigh_length: f64,
    pub shin_length: f64,
    pub ankle_height: f64,
    pub q: [f64; DOF],
    pub qd: [f64; DOF],
    /// Points on the ground, by side and `Point`, with where each is held (its pin).
    pub down: [[Option<[f64; 2]>; 2]; 2],
    /// The ground's force on each point over the last solve (forward, up; N).
    pub force: [[[f64; 2]; 2]; 2],
    /// Baumgarte rate (1/s).
    pub alpha: f64,
    /// The foot sliding this step (its points held up, not forward; 2: both), if any.
    pub sliding: Option<usize>,
}

/// Which points are down (or asked about), by side and `Point`.
pub type Mask = [[bool; 2]; 2];

/// Every contact point, by side and `Point`, in the fixed order subsets are taken in.
pub const POINTS: [(usize, Point); 4] = [(0, Point::Heel), (0, Point::Toe), (1, Point::Heel), (1, Point::Toe)];

impl Feet {
    pub fn new(body: &Body) -> Feet {
        let f = &body.feet;
        let (t, sh) = (body.thigh, f.shin);
        let knee = [0.0, -t.length];
        let ankle = [0.0, -sh.length];
        let masses = [
            (t.mass, LegPoint { along: [[0.0, -t.com * t.length], [0.0; 2], [0.0; 2]] }),
            (sh.mass, LegPoint { along: [knee, [0.0, -sh.com * sh.length], [0.0; 2]] }),
            (f.foot_mass, LegPoint { along: [knee, ankle, f.foot_com] }),
        ];
        let inertia = [t.inertia(), sh.inertia(), f.foot_mass * f.foot_gyration * f.foot_gyration];
        let (mut a, mut b, mut s) = ([[0.0; 3]; 3], [[0.0; 3]; 3], [[0.0; 2]; 3]);
        for (m, p) in &masses {
            for i in 0..3 {
                let ri = p.along[i];
                s[i][0] += m * ri[0];
                s[i][1] += m * ri[1];
                for j in 0..3 {
                    let rj = p.along[j];
                    a[i][j] += m * (ri[0] * rj[0] + ri[1] * rj[1]);
                    b[i][j] += m * (ri[0] * rj[1] - ri[1] * rj[0]);
                }
            }
        }
        for i in 0..3 {
            a[i][i] += inertia[i];
        }
        let foot_point = |r: [f64; 2]| LegPoint { along: [knee, ankle, r] };
        Feet {
            a,
            b,
            s,
            total_mass: body.pelvis_mass + 2.0 * (t.mass + sh.mass + f.foot_mass),
            gravity: body.gravity,
            heel: foot_point([-f.heel, -f.ankle_height]),
            toe: foot_point([f.toe, -f.ankle_height]),
            thigh_length: t.length,
            shin_length: sh.length,
            ankle_height: f.ankle_height,
            q: [0.0; DOF],
            qd: [0.0; DOF],
            down: [[None; 2]; 2],
            force: [[[0.0; 2]; 2]; 2],
            alpha: f.contact_stabilisation,
            sliding: None,
        }
    }

    fn leg_point(&self, point: Point) -> &LegPoint {
        match point {
            Point::Heel => &self.heel,
            Point::Toe => &self.toe,
        }
    }

    /// Sines and cosines of the six angles of `q`.
    #[inline]
    fn trig(q: &[f64; DOF]) -> ([f64; 6], [f64; 6]) {
        let (mut s, mut c) = ([0.0; 6], [0.0; 6]);
        for i in 0..6 {
            (s[i], c[i]) = libm::sincos(q[2 + i]);
        }
        (s, c)
    }

    /// Position and velocity of a contact point at state (q, qd) with trig (s, c).
    #[inline]
    fn point_state(
        &self,
        q: &[f64; DOF],
        qd: &[f64; DOF],
        s: &[f64; 6],
        c: &[f64; 6],
        side: usize,
        point: Point,
    ) -> ([f64; 2], [f64; 2]) {
        let lp = self.leg_point(point);
        let (mut p, mut v) = ([q[0], q[1]], [qd[0], qd[1]]);
        for part in 0..3 {
            let k = 3 * side + part;
            let r = rot(s[k], c[k], lp.along[part]);
            p[0] += r[0];
            p[1] += r[1];
            // d/dt R r = w J R r, J (x, y) = (-y, x).
            v[0] -= qd[2 + k] * r[1];
            v[1] += qd[2 + k] * r[0];
        }
        (p, v)
    }

    /// Where a contact point is now.
    pub fn point(&self, side: Side, point: Point) -> [f64; 2] {
        let (s, c) = Self::trig(&self.q);
        self.point_state(&self.q, &self.qd, &s, &c, side as usize, point).0
    }

    /// A contact point's velocity now.
    pub fn point_velocity(&self, side: Side, point: Point) -> [f64; 2] {
        let (s, c) = Self::trig(&self.q);
        self.point_state(&self.q, &self.qd, &s, &c, side as usize, point).1
    }

    /// Hip, knees, ankles, heels and toes (by side).
    pub fn pose(&self) -> crate::dynamics::Pose {
        let (s, c) = Self::trig(&self.q);
        let hip = [self.q[0], self.q[1]];
        let mut pose = crate::dynamics::Pose { hip, ..Default::default() };
        for side in 0..2 {
            let k = 3 * side;
            let knee = rot(s[k], c[k], [0.0, -self.thigh_length]);
            let ankle = rot(s[k + 1], c[k + 1], [0.0, -self.shin_length]);
            pose.knee[side] = [hip[0] + knee[0], hip[1] + knee[1]];
            pose.foot[side] = [pose.knee[side][0] + ankle[0], pose.knee[side][1] + ankle[1]];
            pose.heel[side] = self.point_state(&self.q, &self.qd, &s, &c, side, Point::Heel).0;
            pose.toe[side] = self.point_state(&self.q, &self.qd, &s, &c, side, Point::Toe).0;
        }
        pose
    }

    /// Hip and knee angles of a leg (model 1) and the ankle's (dorsiflexion positive: the foot
    /// turned up from square to the shin), with their rates.
    #[inline]
    pub fn joint_angles(&self, side: Side) -> ([f64; 3], [f64; 3]) {
        let (t, s, f) = (angle(side as usize, THIGH), angle(side as usize, SHIN), angle(side as usize, FOOT));
        let (q, v) = (&self.q, &self.qd);
        ([q[t], q[t] - q[s], q[f] - q[s]], [v[t], v[t] - v[s], v[f] - v[s]])
    }

    /// Generalised forces on the six angles from joint torques per leg [hip, knee, ankle]:
    /// a hip torque turns its thigh against the pelvis held from outside; a positive knee
    /// torque flexes the knee; a positive ankle torque turns the foot up (dorsiflexion).
    #[inline]
    pub fn joint_forces(torques: [[f64; 3]; 2]) -> [f64; 6] {
        let mut f = [0.0; 6];
        for (side, [hip, knee, ankle]) in torques.into_iter().enumerate() {
            f[3 * side + THIGH] = hip + knee;
            f[3 * side + SHIN] = -knee - ankle;
            f[3 * side + FOOT] = ankle;
        }
        f
    }

    /// Which points are down, by side and `Point`.
    pub fn down_mask(&self) -> Mask {
        std::array::from_fn(|side| std::array::from_fn(|p| self.down[side][p].is_some()))
    }

    /// Hold a point where it is now (it has reached the ground).
    pub fn put_down(&mut self, side: Side, point: Point) {
        let mut at = self.point(side, point);
        at[1] = 0.0;
        self.down[side as usize][point as usize] = Some(at);
    }

    /// Kinetic plus potential energy (potential from the ground).
    pub fn energy(&self) -> f64 {
        let (s, c) = Self::trig(&self.q);
        let f = self.mass_matrix(&s, &c);
        let mut kinetic = 0.0;
        for i in 0..DOF {
            for j in 0..DOF {
                kinetic += 0.5 * f[i][j] * self.qd[i] * self.qd[j];
            }
        }
        // Potential: m_total g y_pelvis + g sum over legs and parts of (R_i S_i)_y.
        let mut potential = self.total_mass * self.gravity * self.q[1];
        for leg in 0..2 {
            for i in 0..3 {
                let k = 3 * leg + i;
                potential += self.gravity * rot(s[k], c[k], self.s[i])[1];
            }
        }
        kinetic + potential
    }

    /// The centre of mass of the whole body.
    pub fn centre_of_mass(&self) -> [f64; 2] {
        let (s, c) = Self::trig(&self.q);
        let mut m = [self.total_mass * self.q[0], self.total_mass * self.q[1]];
        for leg in 0..2 {
            for i in 0..3 {
                let k = 3 * leg + i;
                let r = rot(s[k], c[k], self.s[i]);
                m[0] += r[0];
                m[1] += r[1];
            }
        }
        [m[0] / self.total_mass, m[1] / self.total_mass]
    }

    /// Trig of the current angles (for callers that measure).
    pub fn trig_now(&self) -> ([f64; 6], [f64; 6]) {
        Self::trig(&self.q)
    }

    /// Height and vertical velocity of every contact point (in `POINTS` order: left heel, left
    /// toe, right heel, right toe), from one evaluation of the angles' sines and cosines.
    pub fn heights(&self) -> [(f64, f64); 4] {
        let (s, c) = Self::trig(&self.q);
        std::array::from_fn(|i| {
            let (side, point) = POINTS[i];
            let (p, v) = self.point_state(&self.q, &self.qd, &s, &c, side, point);
            (p[1], v[1])
        })
    }

    /// Height and vertical velocity of a point at the current state.
    pub fn height(&self, side: usize, point: Point) -> (f64, f64) {
        let (s, c) = Self::trig(&self.q);
        let (p, v) = self.point_state(&self.q, &self.qd, &s, &c, side, point);
        (p[1], v[1])
    }
}

#[cfg(test)]
mod tests;
