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

use crate::body::Body;
use crate::dynamics::Side;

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

/// One constraint row: a point's x or y.
#[derive(Clone, Copy, Debug)]
struct Row {
    side: usize,
    point: Point,
    axis: usize,
}

/// A vertical force (N) or impulse (N s) below minus this pulls: the point lets go. Rounding
/// leaves a point resting on the ground with a force of order 1e-12 either way; it stays down.
const PULL_TOLERANCE: f64 = 1e-6;

/// The joints' damping coefficients (N m s/rad, per leg: hip, knee, ankle), taken at the end of
/// the step: the torque held over a step is `tau0 - d (rate + dt rate')`, with the rates'
/// change solved with M + dt D (Tan, Liu & Turk 2011, "Stable Proportional-Derivative
/// Controllers"). Held at the step's start instead, a stance knee's damping against the small
/// inertia of a leg pinned at its toe and hip rang at the step's rate and blew up.
#[derive(Clone, Copy, Debug, Default)]
pub struct Damping {
    pub joints: [[f64; 3]; 2],
    pub dt: f64,
}

impl Damping {
    /// Leg `leg`'s damping on its thigh, shin and foot angles: the hip turns the thigh, the
    /// knee the thigh against the shin, the ankle the foot against the shin.
    fn matrix(&self, leg: usize) -> [[f64; 3]; 3] {
        let [h, k, a] = self.joints[leg];
        [[h + k, -k, 0.0], [-k, k + a, -a], [0.0, -a, a]]
    }
}

/// Which points are down (or asked about), by side and `Point`.
pub type Mask = [[bool; 2]; 2];

/// Every contact point, by side and `Point`, in the fixed order subsets are taken in.
pub const POINTS: [(usize, Point); 4] = [(0, Point::Heel), (0, Point::Toe), (1, Point::Heel), (1, Point::Toe)];

/// The subsets of `all`, largest first, then by the fixed order of `POINTS` (the lower
/// points kept longest): the order contact problems are tried in.
fn subsets(all: &Mask) -> impl Iterator<Item = Mask> {
    let bits: u8 = POINTS.iter().enumerate().map(|(i, &(side, p))| (all[side][p as usize] as u8) << i).sum();
    let mut masks: [u8; 16] = std::array::from_fn(|m| m as u8);
    masks.sort_by_key(|&m| (std::cmp::Reverse(m.count_ones()), std::cmp::Reverse(m)));
    masks
        .into_iter()
        .filter(move |&m| m & !bits == 0)
        .map(|m| std::array::from_fn(|side| std::array::from_fn(|p| m & (1 << (2 * side + p)) != 0)))
}

/// A landing point moving up slower than this (m/s) after an impact rests on the ground.
const REST_SPEED: f64 = 0.05;

/// Most rows at once: both feet flat (heel x, heel y, toe y each).
const MAX_ROWS: usize = 6;

/// The pieces of M for one state, ready to solve with.
struct Factored {
    /// Per leg, C^-1 (3x3, symmetric).
    c_inv: [[[f64; 3]; 3]; 2],
    /// Per leg, U's columns (2-vectors) for the leg's three angles.
    u: [[[f64; 2]; 3]; 2],
    /// Per leg, W = C^-1 U^T (3 rows of 2).
    w: [[[f64; 2]; 3]; 2],
    /// The pelvis's Schur complement m I - U W, inverted.
    s_inv: [[f64; 2]; 2],
}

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

    /// M's blocks at trig (s, c), factored for solving.
    fn factor(&self, s: &[f64; 6], c: &[f64; 6]) -> Factored {
        self.factor_damped(s, c, None)
    }

    /// `factor` of M + dt D for the joints' damping D (`Damping`), or of M alone.
    fn factor_damped(&self, s: &[f64; 6], c: &[f64; 6], damping: Option<&Damping>) -> Factored {
        let mut out =
            Factored { c_inv: [[[0.0; 3]; 3]; 2], u: [[[0.0; 2]; 3]; 2], w: [[[0.0; 2]; 3]; 2], s_inv: [[0.0; 2]; 2] };
        let mut schur = [[self.total_mass, 0.0], [0.0, self.total_mass]];
        for leg in 0..2 {
            let k = 3 * leg;
            let mut m = [[0.0; 3]; 3];
            for i in 0..3 {
                m[i][i] = self.a[i][i];
                for j in i + 1..3 {
                    // cos and sin of (theta_j - theta_i).
                    let cd = c[k + j] * c[k + i] + s[k + j] * s[k + i];
                    let sd = s[k + j] * c[k + i] - c[k + j] * s[k + i];
                    m[i][j] = self.a[i][j] * cd - self.b[i][j] * sd;
                    m[j][i] = m[i][j];
                }
                // U's column: R_i J S_i.
                let js = [-self.s[i][1], self.s[i][0]];
                out.u[leg][i] = rot(s[k + i], c[k + i], js);
            }
            if let Some(d) = damping {
                let dd = d.matrix(leg);
                for i in 0..3 {
                    for j in 0..3 {
                        m[i][j] += d.dt * dd[i][j];
                    }
                }
            }
            let inv = inverse3(m);
            out.c_inv[leg] = inv;
            for i in 0..3 {
                for d in 0..2 {
                    out.w[leg][i][d] = (0..3).map(|j| inv[i][j] * out.u[leg][j][d]).sum();
                }
            }
            for r in 0..2 {
                for d in 0..2 {
                    schur[r][d] -= (0..3).map(|i| out.u[leg][i][r] * out.w[leg][i][d]).sum::<f64>();
                }
            }
        }
        let det = schur[0][0] * schur[1][1] - schur[0][1] * schur[1][0];
        out.s_inv = [[schur[1][1] / det, -schur[0][1] / det], [-schur[1][0] / det, schur[0][0] / det]];
        out
    }

    /// Solve M x = v with the factored blocks.
    #[inline]
    fn solve(f: &Factored, v: &[f64; DOF]) -> [f64; DOF] {
        let mut y = [0.0; 6];
        let mut r = [v[0], v[1]];
        for leg in 0..2 {
            for i in 0..3 {
                y[3 * leg + i] = (0..3).map(|j| f.c_inv[leg][i][j] * v[2 + 3 * leg + j]).sum();
            }
            for i in 0..3 {
                r[0] -= f.u[leg][i][0] * y[3 * leg + i];
                r[1] -= f.u[leg][i][1] * y[3 * leg + i];
            }
        }
        let xp = [f.s_inv[0][0] * r[0] + f.s_inv[0][1] * r[1], f.s_inv[1][0] * r[0] + f.s_inv[1][1] * r[1]];
        let mut x = [0.0; DOF];
        x[0] = xp[0];
        x[1] = xp[1];
        for leg in 0..2 {
            for i in 0..3 {
                let w = f.w[leg][i];
                x[2 + 3 * leg + i] = y[3 * leg + i] - (w[0] * xp[0] + w[1] * xp[1]);
            }
        }
        x
    }

    /// The generalised forces besides the ground's: torques, gravity and the velocity terms.
    fn free_forces(&self, s: &[f64; 6], c: &[f64; 6], qd: &[f64; DOF], torque: &[f64; 6]) -> [f64; DOF] {
        let mut q = [0.0; DOF];
        q[1] = -self.total_mass * self.gravity;
        for leg in 0..2 {
            let k = 3 * leg;
            for i in 0..3 {
                let w2 = qd[2 + k + i] * qd[2 + k + i];
                // The pelvis: + sum w_i^2 R_i S_i (the parts' centripetal pull).
                let rs = rot(s[k + i], c[k + i], self.s[i]);
                q[0] += w2 * rs[0];
                q[1] += w2 * rs[1];
            }
            for j in 0..3 {
                let js = [-self.s[j][1], self.s[j][0]];
                let gj = -self.gravity * rot(s[k + j], c[k + j], js)[1];
                // - c_j = sum_i w_i^2 [B_ji cos(t_i - t_j) + A_ji sin(t_i - t_j)].
                let mut vel = 0.0;
                for i in 0..3 {
                    if i == j {
                        continue;
                    }
                    let cd = c[k + i] * c[k + j] + s[k + i] * s[k + j];
                    let sd = s[k + i] * c[k + j] - c[k + i] * s[k + j];
                    vel += qd[2 + k + i] * qd[2 + k + i] * (self.b[j][i] * cd + self.a[j][i] * sd);
                }
                q[2 + k + j] = torque[k + j] + gj + vel;
            }
        }
        q
    }

    /// Which points are down, by side and `Point`.
    pub fn down_mask(&self) -> Mask {
        std::array::from_fn(|side| std::array::from_fn(|p| self.down[side][p].is_some()))
    }

    /// The rows the points of `mask` make: a foot with both points down is held by its heel's
    /// x and y and its toe's y (its toe's x would repeat them: the foot is rigid). `slip`'s foot
    /// has no forward row (a foot landing while sliding; `Some(2)`: neither foot has).
    fn rows_of(mask: &Mask, slip: Option<usize>) -> ([Row; MAX_ROWS], usize) {
        let mut rows = [Row { side: 0, point: Point::Heel, axis: 0 }; MAX_ROWS];
        let mut n = 0;
        for side in 0..2 {
            let [heel, toe] = mask[side];
            if !heel && !toe {
                continue;
            }
            let first = if heel { Point::Heel } else { Point::Toe };
            if slip != Some(side) && slip != Some(2) {
                rows[n] = Row { side, point: first, axis: 0 };
                n += 1;
            }
            rows[n] = Row { side, point: first, axis: 1 };
            n += 1;
            if heel && toe {
                rows[n] = Row { side, point: Point::Toe, axis: 1 };
                n += 1;
            }
        }
        (rows, n)
    }

    /// A row's Jacobian (over q) at trig (s, c), and its velocity-product term G' q'.
    #[inline]
    fn row_jacobian(&self, row: Row, s: &[f64; 6], c: &[f64; 6], qd: &[f64; DOF]) -> ([f64; DOF], f64) {
        let lp = self.leg_point(row.point);
        let mut g = [0.0; DOF];
        g[row.axis] = 1.0;
        let mut gdot = 0.0;
        for part in 0..3 {
            let k = 3 * row.side + part;
            let r = rot(s[k], c[k], lp.along[part]);
            // d p / d t_k = J R r = (-r_y, r_x); its rate's product term -w^2 R r.
            g[2 + k] = if row.axis == 0 { -r[1] } else { r[0] };
            gdot -= qd[2 + k] * qd[2 + k] * r[row.axis];
        }
        (g, gdot)
    }

    /// Accelerations at (q, qd) under joint-space forces `torque` with the points of `mask` held
    /// (each must be down), with the joints' damping taken at the step's end (`Damping`) if
    /// given, and the ground's force on each row.
    fn accelerations_with(
        &self,
        q: &[f64; DOF],
        qd: &[f64; DOF],
        torque: &[f64; 6],
        mask: &Mask,
        damping: Option<&Damping>,
    ) -> ([f64; DOF], [f64; MAX_ROWS], ([Row; MAX_ROWS], usize)) {
        let (s, c) = Self::trig(q);
        self.accelerations_at(q, qd, &s, &c, torque, mask, damping)
    }

    /// `accelerations_with` with the angles' sines and cosines already known.
    #[allow(clippy::too_many_arguments)]
    fn accelerations_at(
        &self,
        q: &[f64; DOF],
        qd: &[f64; DOF],
        s: &[f64; 6],
        c: &[f64; 6],
        torque: &[f64; 6],
        mask: &Mask,
        damping: Option<&Damping>,
    ) -> ([f64; DOF], [f64; MAX_ROWS], ([Row; MAX_ROWS], usize)) {
        let (s, c) = (*s, *c);
        let f = self.factor_damped(&s, &c, damping);
        let mut forces = self.free_forces(&s, &c, qd, torque);
        if let Some(d) = damping {
            for leg in 0..2 {
                let dd = d.matrix(leg);
                for i in 0..3 {
                    forces[2 + 3 * leg + i] -= (0..3).map(|j| dd[i][j] * qd[2 + 3 * leg + j]).sum::<f64>();
                }
            }
        }
        let x0 = Self::solve(&f, &forces);
        let (rows, n) = Self::rows_of(mask, self.sliding);
        if n == 0 {
            return (x0, [0.0; MAX_ROWS], (rows, 0));
        }
        let mut gs = [[0.0; DOF]; MAX_ROWS];
        let mut z = [[0.0; DOF]; MAX_ROWS];
        let mut rhs = [0.0; MAX_ROWS];
        for r in 0..n {
            let (g, gdot) = self.row_jacobian(rows[r], &s, &c, qd);
            let (p, v) = self.point_state(q, qd, &s, &c, rows[r].side, rows[r].point);
            let pin = self.down[rows[r].side][rows[r].point as usize].expect("a row is a point down");
            let phi = p[rows[r].axis] - pin[rows[r].axis];
            let gv = v[rows[r].axis];
            rhs[r] = -gdot - 2.0 * self.alpha * gv - self.alpha * self.alpha * phi - dot(&g, &x0);
            z[r] = Self::solve(&f, &g);
            gs[r] = g;
        }
        let lambda = solve_rows(&gs, &z, &rhs, n);
        let mut qdd = x0;
        for r in 0..n {
            for k in 0..DOF {
                qdd[k] += z[r][k] * lambda[r];
            }
        }
        (qdd, lambda, (rows, n))
    }

    /// Let go of the points whose ground force would pull (unilateral contact): of the subsets
    /// of the points down, largest first (then in a fixed order), the first whose forces all
    /// push and whose points let go would not be driven into the ground. That is the contact
    /// problem's answer, found deterministically; letting go one point at a time instead can
    /// cycle. Records the forces of the points held; returns how many let go, or None where no
    /// subset holds without a pull and a foot slides this step (`sliding`; a slip). The
    /// accelerations are those under `torque` with the joints' damping at the step's end
    /// (`Damping`): returned, so the step's torques can be held at them.
    pub fn settle(&mut self, torque: &[f64; 6], damping: &Damping) -> (Option<u32>, [f64; DOF]) {
        // A foot that slid last step catches where it is: a plastic impact stops it (it may
        // slide again below, from rest).
        if self.sliding.take().is_some() {
            self.impact(None);
        }
        let all = self.down_mask();
        let (s, c) = Self::trig(&self.q);
        // Stick first; where no set of points holds without a pull, a foot slides (no forward
        // row), the left first, then the right, then both (frictionless, which always has an
        // answer).
        for slip in [None, Some(0), Some(1), Some(2)] {
            self.sliding = slip;
            for mask in subsets(&all) {
                let (qdd, lambda, (rows, n)) = self.accelerations_with(&self.q, &self.qd, torque, &mask, Some(damping));
                let pushes = (0..n).all(|r| rows[r].axis == 0 || lambda[r] >= -PULL_TOLERANCE);
                let clear = POINTS.iter().all(|&(side, point)| {
                    !all[side][point as usize]
                        || mask[side][point as usize]
                        || self.point_acceleration(&s, &c, &qdd, side, point) >= -PULL_TOLERANCE
                });
                if pushes && clear {
                    self.force = [[[0.0; 2]; 2]; 2];
                    for r in 0..n {
                        self.force[rows[r].side][rows[r].point as usize][rows[r].axis] = lambda[r];
                    }
                    let mut released = 0;
                    for (side, point) in POINTS {
                        if all[side][point as usize] && !mask[side][point as usize] {
                            self.down[side][point as usize] = None;
                            released += 1;
                        }
                    }
                    return (slip.is_none().then_some(released), qdd);
                }
            }
        }
        // Rounding at a point just touching can leave even that without an answer: hold all.
        self.sliding = None;
        let (qdd, lambda, (rows, n)) = self.accelerations_with(&self.q, &self.qd, torque, &all, Some(damping));
        self.force = [[[0.0; 2]; 2]; 2];
        for r in 0..n {
            self.force[rows[r].side][rows[r].point as usize][rows[r].axis] = lambda[r];
        }
        (None, qdd)
    }

    /// After a step: a sliding foot's points are held where they have slid to, and the toe of a
    /// foot held flat by its heel's forward row is held where it is (its forward place follows
    /// from the heel's), so that when the heel lifts, the toe holds from where it stands.
    pub fn follow_slide(&mut self) {
        let (s, c) = Self::trig(&self.q);
        for (side, point) in POINTS {
            let slid = self.sliding.is_some_and(|slip| slip == side || slip == 2);
            let follows = point == Point::Toe && self.down[side][Point::Heel as usize].is_some();
            if !slid && !follows {
                continue;
            }
            let x = self.point_state(&self.q, &self.qd, &s, &c, side, point).0[0];
            if let Some(pin) = self.down[side][point as usize].as_mut() {
                pin[0] = x;
            }
        }
    }

    /// A point's upward acceleration under accelerations `qdd`, with the stabilisation the
    /// rows of the points held have (so a point let go is judged as a held one is: its drift
    /// from its pin, and its velocity, count as they would count held).
    fn point_acceleration(&self, s: &[f64; 6], c: &[f64; 6], qdd: &[f64; DOF], side: usize, point: Point) -> f64 {
        let (g, gdot) = self.row_jacobian(Row { side, point, axis: 1 }, s, c, &self.qd);
        let (p, v) = self.point_state(&self.q, &self.qd, s, c, side, point);
        let pin = self.down[side][point as usize].map_or(0.0, |pin| pin[1]);
        dot(&g, qdd) + gdot + 2.0 * self.alpha * v[1] + self.alpha * self.alpha * (p[1] - pin)
    }

    /// One classical Runge-Kutta step of `dt` with the points down held and the torques held.
    pub fn rk4(&mut self, torque: &[f64; 6], dt: f64) {
        let (q, v) = (self.q, self.qd);
        let mask = self.down_mask();
        let (s0, c0) = Self::trig(&q);
        // Each later stage's angles are q + h w: their sines and cosines by angle addition from
        // those of q, as the paper's body does (`Chain::rk4_from`).
        let acc = |h: f64, w: &[f64; DOF], at: &[f64; DOF], vel: &[f64; DOF]| {
            let (s, c) = if h == 0.0 { (s0, c0) } else { stage_trig(&s0, &c0, h, w, at) };
            self.accelerations_at(at, vel, &s, &c, torque, &mask, None).0
        };
        let a1 = acc(0.0, &v, &q, &v);
        let q2: [f64; DOF] = std::array::from_fn(|i| q[i] + 0.5 * dt * v[i]);
        let v2: [f64; DOF] = std::array::from_fn(|i| v[i] + 0.5 * dt * a1[i]);
        let a2 = acc(0.5 * dt, &v, &q2, &v2);
        let q3: [f64; DOF] = std::array::from_fn(|i| q[i] + 0.5 * dt * v2[i]);
        let v3: [f64; DOF] = std::array::from_fn(|i| v[i] + 0.5 * dt * a2[i]);
        let a3 = acc(0.5 * dt, &v2, &q3, &v3);
        let q4: [f64; DOF] = std::array::from_fn(|i| q[i] + dt * v3[i]);
        let v4: [f64; DOF] = std::array::from_fn(|i| v[i] + dt * a3[i]);
        let a4 = acc(dt, &v3, &q4, &v4);
        for i in 0..DOF {
            self.q[i] += dt / 6.0 * (v[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
            self.qd[i] += dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]);
        }
    }

    /// A plastic impact as `landing` (side, point) reaches the ground: the points held stop,
    /// `M (v+ - v-) = G^T L`, `G v+ = 0`. Of the subsets of the points down (the landing one
    /// included), largest first, the first whose vertical impulses all push and whose points
    /// left out do not move into the ground: the impact's answer, found deterministically.
    /// Where none fits with the landing foot's forward motion stopped too, it lands sliding
    /// (no forward impulse; the contact holds it from then on). Positions do not change.
    /// Returns how many points let go.
    pub fn impact(&mut self, landing: Option<(usize, Point)>) -> u32 {
        let all = self.down_mask();
        let (s, c) = Self::trig(&self.q);
        let f = self.factor(&s, &c);
        // Stick; the landing foot sliding; both sliding (frictionless, which always has an
        // answer); first with a landing point held unless it really leaves, then without.
        let slips = [None, landing.map(|(side, _)| side), Some(2)];
        for (slip, rest) in [true, false].into_iter().flat_map(|rest| slips.map(|slip| (slip, rest))) {
            for mask in subsets(&all) {
                let (rows, n) = Self::rows_of(&mask, slip);
                let mut gs = [[0.0; DOF]; MAX_ROWS];
                let mut z = [[0.0; DOF]; MAX_ROWS];
                let mut rhs = [0.0; MAX_ROWS];
                for r in 0..n {
                    let (g, _) = self.row_jacobian(rows[r], &s, &c, &self.qd);
                    rhs[r] = -dot(&g, &self.qd);
                    z[r] = Self::solve(&f, &g);
                    gs[r] = g;
                }
                let impulse = if n > 0 { solve_rows(&gs, &z, &rhs, n) } else { [0.0; MAX_ROWS] };
                if (0..n).any(|r| rows[r].axis == 1 && impulse[r] < -PULL_TOLERANCE) {
                    continue;
                }
                let mut v = self.qd;
                for r in 0..n {
                    for k in 0..DOF {
                        v[k] += z[r][k] * impulse[r];
                    }
                }
                let clear = POINTS.iter().all(|&(side, point)| {
                    !all[side][point as usize] || mask[side][point as usize] || {
                        let (g, _) = self.row_jacobian(Row { side, point, axis: 1 }, &s, &c, &v);
                        // The landing point leaves only if it really moves away; at rest on the
                        // ground it stays down, and the forces decide (`settle`).
                        let least = if rest && landing == Some((side, point)) { REST_SPEED } else { -PULL_TOLERANCE };
                        dot(&g, &v) >= least
                    }
                });
                if !clear {
                    continue;
                }
                self.qd = v;
                let mut released = 0;
                for (side, point) in POINTS {
                    if all[side][point as usize] && !mask[side][point as usize] {
                        self.down[side][point as usize] = None;
                        released += 1;
                    }
                }
                return released;
            }
        }
        0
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

    /// The whole mass matrix (for the energy and tests; the step solves by blocks).
    pub fn mass_matrix(&self, s: &[f64; 6], c: &[f64; 6]) -> [[f64; DOF]; DOF] {
        let mut m = [[0.0; DOF]; DOF];
        m[0][0] = self.total_mass;
        m[1][1] = self.total_mass;
        let f = self.factor(s, c);
        for leg in 0..2 {
            let k = 3 * leg;
            for i in 0..3 {
                m[0][2 + k + i] = f.u[leg][i][0];
                m[1][2 + k + i] = f.u[leg][i][1];
                m[2 + k + i][0] = f.u[leg][i][0];
                m[2 + k + i][1] = f.u[leg][i][1];
                for j in 0..3 {
                    let cd = c[k + j] * c[k + i] + s[k + j] * s[k + i];
                    let sd = s[k + j] * c[k + i] - c[k + j] * s[k + i];
                    m[2 + k + i][2 + k + j] = if i == j { self.a[i][i] } else { self.a[i][j] * cd - self.b[i][j] * sd };
                }
            }
        }
        m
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

#[inline]
fn dot(a: &[f64; DOF], b: &[f64; DOF]) -> f64 {
    let mut s = 0.0;
    for i in 0..DOF {
        s += a[i] * b[i];
    }
    s
}

/// Sines and cosines of the stage's angles q + h w from those of q: angle addition, with sin and
/// cos of h w by `small_sincos` while every |h w| is at most 0.1, as the paper's body's RK4
/// does (`Chain::rk4_from`); libm beyond.
#[inline]
fn stage_trig(s0: &[f64; 6], c0: &[f64; 6], h: f64, w: &[f64; DOF], at: &[f64; DOF]) -> ([f64; 6], [f64; 6]) {
    let d: [f64; 6] = std::array::from_fn(|i| h * w[2 + i]);
    let (mut s, mut c) = ([0.0; 6], [0.0; 6]);
    if d.iter().all(|x| x.abs() <= 0.1) {
        for i in 0..6 {
            let (sd, cd) = crate::dynamics::small_sincos(d[i]);
            s[i] = s0[i] * cd + c0[i] * sd;
            c[i] = c0[i] * cd - s0[i] * sd;
        }
    } else {
        for i in 0..6 {
            (s[i], c[i]) = libm::sincos(at[2 + i]);
        }
    }
    (s, c)
}

/// Solve (G M^-1 G^T) lambda = rhs for the first `n` rows, with z_r = M^-1 g_r known.
fn solve_rows(
    g: &[[f64; DOF]; MAX_ROWS],
    z: &[[f64; DOF]; MAX_ROWS],
    rhs: &[f64; MAX_ROWS],
    n: usize,
) -> [f64; MAX_ROWS] {
    let mut a = [[0.0; MAX_ROWS]; MAX_ROWS];
    for r in 0..n {
        for k in 0..=r {
            a[r][k] = dot(&g[r], &z[k]);
        }
    }
    let mut x = crate::dynamics::solve_spd_leading(&a, *rhs, n);
    for v in x.iter_mut().skip(n) {
        *v = 0.0;
    }
    x
}

/// Inverse of a symmetric positive definite 3x3 matrix by its adjugate.
#[inline]
fn inverse3(m: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    let c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    let c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    let det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    let inv = 1.0 / det;
    let c11 = m[0][0] * m[2][2] - m[0][2] * m[2][0];
    let c12 = m[0][2] * m[1][0] - m[0][0] * m[1][2];
    let c22 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    [[c00 * inv, c01 * inv, c02 * inv], [c01 * inv, c11 * inv, c12 * inv], [c02 * inv, c12 * inv, c22 * inv]]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A standing pose: each leg's ankle above a flat foot at `x`, the hip at height `h` over
    /// `hip_x`, knee forward (angles from the foot up, so the feet sit on the ground).
    fn standing(m: &mut Feet, feet_x: [f64; 2], hip: [f64; 2]) {
        m.q[0] = hip[0];
        m.q[1] = hip[1];
        for (side, &x) in feet_x.iter().enumerate() {
            let ankle = [x, m.ankle_height];
            let (dx, dy) = (hip[0] - ankle[0], hip[1] - ankle[1]);
            let d = (dx * dx + dy * dy).sqrt();
            let (lt, ls) = (m.thigh_length, m.shin_length);
            // The knee from the two lengths (law of cosines), on the forward side.
            let along = (ls * ls + d * d - lt * lt) / (2.0 * d);
            let up = (ls * ls - along * along).sqrt();
            let (ux, uy) = (dx / d, dy / d);
            let (mut px, mut py) = (-uy, ux);
            if px < 0.0 {
                px = -px;
                py = -py;
            }
            let knee = [ankle[0] + along * ux + up * px, ankle[1] + along * uy + up * py];
            // A part at angle t points along (sin t, -cos t) from its upper end.
            m.q[angle(side, THIGH)] = (knee[0] - hip[0]).atan2(-(knee[1] - hip[1]));
            m.q[angle(side, SHIN)] = (ankle[0] - knee[0]).atan2(-(ankle[1] - knee[1]));
            m.q[angle(side, FOOT)] = 0.0;
        }
    }

    #[test]
    fn the_block_solve_inverts_the_mass_matrix() {
        let m = Feet::new(&Body::default());
        let mut rng = crate::rng::SplitMix64::new(3);
        for _ in 0..200 {
            let q: [f64; DOF] = std::array::from_fn(|_| (rng.next_f64() - 0.5) * 4.0);
            let v: [f64; DOF] = std::array::from_fn(|_| (rng.next_f64() - 0.5) * 100.0);
            let (s, c) = Feet::trig(&q);
            let f = m.factor(&s, &c);
            let x = Feet::solve(&f, &v);
            let mm = m.mass_matrix(&s, &c);
            for i in 0..DOF {
                let r: f64 = (0..DOF).map(|j| mm[i][j] * x[j]).sum();
                assert!((r - v[i]).abs() < 1e-9 * (1.0 + v[i].abs()), "row {i}: {r} vs {}", v[i]);
            }
        }
    }

    /// In flight, torques off: the centre of mass follows its parabola and the energy holds,
    /// to RK4's error at the step (measured: 1.3e-7 J of 1.5 kJ over a tumbling second).
    #[test]
    fn a_body_in_flight_follows_its_parabola_and_keeps_its_energy() {
        let mut m = Feet::new(&Body::default());
        m.q = [0.0, 2.0, 0.3, -0.2, 0.1, -0.4, -0.9, -0.5];
        m.qd = [1.0, 2.0, 3.0, -2.0, 1.0, 2.0, 4.0, -3.0];
        let e0 = m.energy();
        let com0 = m.centre_of_mass();
        // The centre of mass's velocity: by finite difference over a tiny free step.
        let mut probe = m.clone();
        probe.gravity = 0.0;
        probe.rk4(&[0.0; 6], 1e-6);
        let c1 = probe.centre_of_mass();
        let v0 = [(c1[0] - com0[0]) / 1e-6, (c1[1] - com0[1]) / 1e-6];
        let dt = 1.0 / 240.0;
        let mut worst: f64 = 0.0;
        for _ in 0..240 {
            m.rk4(&[0.0; 6], dt);
            worst = worst.max((m.energy() - e0).abs());
        }
        let com = m.centre_of_mass();
        let g = Body::default().gravity;
        let want = [com0[0] + v0[0], com0[1] + v0[1] - 0.5 * g];
        assert!((com[0] - want[0]).abs() < 1e-5 && (com[1] - want[1]).abs() < 1e-5, "{com:?} vs {want:?}");
        assert!(worst < 1e-6 * e0.abs(), "energy moved {worst:.3e} J of {e0:.1}");
    }

    /// Standing on both flat feet with the torques off, the body folds: every force the ground
    /// gives pushes (points whose force would pull let go), the held points stay put within the
    /// stabilisation's drift (measured: a few micrometres), and no energy appears.
    #[test]
    fn a_passive_body_on_two_feet_never_pulls_drifts_little_and_gains_no_energy() {
        let mut m = Feet::new(&Body::default());
        standing(&mut m, [0.0, 0.45], [0.2, 0.8]);
        for side in [Side::Left, Side::Right] {
            m.put_down(side, Point::Heel);
            m.put_down(side, Point::Toe);
        }
        let damping = Damping { joints: [[0.0; 3]; 2], dt: 1.0 / 240.0 };
        let e0 = m.energy();
        let (mut drift, mut gained, mut held_steps): (f64, f64, u32) = (0.0, 0.0, 0);
        let (mut sliding, mut unsolved) = (0, 0);
        for _ in 0..120 {
            let settled = m.settle(&[0.0; 6], &damping).0;
            sliding += m.sliding.is_some() as u32;
            if settled.is_none() && m.sliding.is_none() {
                unsolved += 1;
            } else {
                for side in 0..2 {
                    for p in 0..2 {
                        assert!(m.force[side][p][1] >= -PULL_TOLERANCE, "a pull of {} N", m.force[side][p][1]);
                    }
                }
            }
            m.rk4(&[0.0; 6], 1.0 / 240.0);
            m.follow_slide();
            for (side, point) in POINTS {
                if let Some(pin) = m.down[side][point as usize] {
                    let at = m.point(if side == 0 { Side::Left } else { Side::Right }, point);
                    let d = ((at[0] - pin[0]).powi(2) + (at[1] - pin[1]).powi(2)).sqrt();
                    drift = drift.max(d);
                    held_steps += 1;
                }
            }
            gained = gained.max(m.energy() - e0);
        }
        assert_eq!(unsolved, 0, "every step's contact problem has an answer");
        assert!(held_steps > 100, "the feet stayed down ({held_steps} point-steps)");
        assert!(drift < 1e-4, "held points drifted {drift:.2e} m");
        assert!(gained < 1e-3 * e0.abs(), "{gained:.3e} J appeared of {e0:.1}");
        println!("passive on two feet, 0.5 s: drift {drift:.2e} m, energy gained at most {gained:.2e} J, {sliding} of 120 steps sliding");
    }

    /// A landing is a plastic impact: whatever point lands, from whatever motion, the energy
    /// after is no more than before (to rounding), positions do not move, and every point held
    /// afterwards has stopped.
    #[test]
    fn a_landing_never_adds_energy_or_moves_the_body() {
        let mut rng = crate::rng::SplitMix64::new(11);
        let mut landed = 0;
        for _ in 0..2000 {
            let mut m = Feet::new(&Body::default());
            let apart = 0.2 + 0.2 * rng.next_f64();
            standing(&mut m, [0.0, apart], [0.5 * apart, 0.7 + 0.05 * rng.next_f64()]);
            m.qd = std::array::from_fn(|_| (rng.next_f64() - 0.5) * 3.0);
            m.qd[1] = -0.3 - rng.next_f64();
            let side = rng.below(2) as usize;
            let point = if rng.chance(0.5) { Point::Heel } else { Point::Toe };
            // Some other points already down.
            for (s, p) in POINTS {
                if (s, p) != (side, point) && rng.chance(0.3) {
                    m.put_down(if s == 0 { Side::Left } else { Side::Right }, p);
                }
            }
            m.put_down(if side == 0 { Side::Left } else { Side::Right }, point);
            let (q, e) = (m.q, m.energy());
            m.impact(Some((side, point)));
            assert_eq!(m.q, q, "positions do not change");
            assert!(m.energy() <= e + 1e-9 * e.abs(), "{} -> {}", e, m.energy());
            let heights = m.heights();
            for (i, (s, p)) in POINTS.iter().enumerate() {
                if m.down[*s][*p as usize].is_some() {
                    // Stopped; or the landing point, rising slower than it can leave, resting.
                    let resting = (*s, *p) == (side, point) && (0.0..REST_SPEED).contains(&heights[i].1);
                    assert!(heights[i].1.abs() < 1e-9 || resting, "a held point still moves at {} m/s", heights[i].1);
                }
            }
            landed += m.down[side][point as usize].is_some() as u32;
        }
        assert!(landed > 1000, "most landings stay down ({landed})");
    }
}
