//! Coupled planar dynamics of the body pinned at the stance foot [paper 3.2; model 2].
//!
//! Coordinates are absolute segment angles from the downward vertical, positive forward
//! (counter-clockwise with x forward and y up); a segment at angle q points from its proximal
//! joint along e(q) = (sin q, -cos q). The chain, from the pinned stance foot: 0 stance shin,
//! 1 stance thigh, (hip with the pelvis mass), 2 swing thigh, 3 swing shin. The pelvis never
//! tilts: its orientation is held from outside the body, so a hip torque acts on its thigh's
//! absolute angle and the pelvis has no coordinate of its own.
//!
//! For a planar chain every point mass sits at p0 + sum_i c_ki e(q_i), which gives the
//! closed forms M_ij = a_ij cos(q_i - q_j), c_i = sum_j a_ij sin(q_i - q_j) q_j'^2 and gravity
//! g b_i sin q_i with a_ij = sum_k m_k c_ki c_kj (+ I_i on the diagonal), b_i = sum_k m_k c_ki.

use crate::body::Body;

/// A planar chain of N segments hanging from (or standing on) one pinned point.
#[derive(Clone, Debug)]
pub struct Chain<const N: usize> {
    pub a: [[f64; N]; N],
    pub b: [f64; N],
    pub gravity: f64,
}

/// One point mass of a chain: its mass and coefficients on each segment direction.
#[derive(Clone, Copy, Debug)]
pub struct PointMass<const N: usize> {
    pub mass: f64,
    pub along: [f64; N],
}

impl<const N: usize> Chain<N> {
    /// Build from point masses (centres of mass) and each segment's inertia about its own
    /// centre of mass.
    pub fn new(points: &[PointMass<N>], inertia: [f64; N], gravity: f64) -> Self {
        let mut a = [[0.0; N]; N];
        let mut b = [0.0; N];
        for p in points {
            for i in 0..N {
                b[i] += p.mass * p.along[i];
                for j in 0..N {
                    a[i][j] += p.mass * p.along[i] * p.along[j];
                }
            }
        }
        for (i, inertia) in inertia.iter().enumerate() {
            a[i][i] += inertia;
        }
        Chain { a, b, gravity }
    }

    /// Accelerations under generalised forces `force`: solves M q'' = force - c - g.
    /// Always inlined: with the closed-form 4x4 solve, the four copies in `rk4_from`
    /// measured 8% faster than calls (plain `#[inline]` left it a call).
    #[inline(always)]
    pub fn accelerations(&self, sin: &[f64; N], cos: &[f64; N], qd: &[f64; N], force: &[f64; N]) -> [f64; N] {
        // cos(qi - qj) and sin(qi - qj) from the shared sines and cosines, each pair once.
        let mut m = [[0.0; N]; N];
        let mut sd = [[0.0; N]; N];
        for i in 0..N {
            m[i][i] = self.a[i][i];
            for j in i + 1..N {
                let c = cos[i] * cos[j] + sin[i] * sin[j];
                let s = sin[i] * cos[j] - cos[i] * sin[j];
                m[i][j] = self.a[i][j] * c;
                m[j][i] = m[i][j];
                sd[i][j] = s;
                sd[j][i] = -s;
            }
        }
        let mut rhs = [0.0; N];
        for i in 0..N {
            let mut coriolis = 0.0;
            for j in 0..N {
                coriolis += self.a[i][j] * sd[i][j] * qd[j] * qd[j];
            }
            rhs[i] = force[i] - coriolis - self.gravity * self.b[i] * sin[i];
        }
        solve_chain(m, rhs)
    }

    /// Kinetic plus potential energy, potential measured from the pinned point.
    pub fn energy(&self, q: &[f64; N], qd: &[f64; N]) -> f64 {
        let mut kinetic = 0.0;
        let mut potential = 0.0;
        for i in 0..N {
            for j in 0..N {
                kinetic += 0.5 * self.a[i][j] * libm::cos(q[i] - q[j]) * qd[i] * qd[j];
            }
            potential -= self.gravity * self.b[i] * libm::cos(q[i]);
        }
        kinetic + potential
    }

    /// One classical Runge-Kutta (RK4) step with the generalised forces held over the step.
    /// Chosen by measured accuracy per cost: semi-implicit Euler, symplectic only for a
    /// constant mass matrix, lost half the energy of a hanging chain in 10 s at 1200 Hz,
    /// where RK4 at 240 Hz, for less work, loses 0.03% (docs/model.md).
    #[inline]
    pub fn rk4(&self, q: &mut [f64; N], qd: &mut [f64; N], force: &[f64; N], dt: f64) {
        let mut sin = [0.0; N];
        let mut cos = [0.0; N];
        for i in 0..N {
            (sin[i], cos[i]) = libm::sincos(q[i]);
        }
        self.rk4_from(q, qd, &sin, &cos, force, dt);
    }

    /// `rk4` with the sines and cosines of `q` already known (the step loop shares them).
    #[inline]
    pub fn rk4_from(
        &self,
        q: &mut [f64; N],
        qd: &mut [f64; N],
        sin: &[f64; N],
        cos: &[f64; N],
        force: &[f64; N],
        dt: f64,
    ) {
        // Each later stage's angles are q + h v: their sines and cosines by angle addition
        // from those of q, with sin(h v) and cos(h v) by `small_sincos` while every |h v| is
        // at most 0.1; libm for larger steps.
        let deriv = |h: f64, v: &[f64; N], qd: &[f64; N]| {
            let d: [f64; N] = std::array::from_fn(|i| h * v[i]);
            let mut s = [0.0; N];
            let mut c = [0.0; N];
            if d.iter().all(|x| x.abs() <= 0.1) {
                for i in 0..N {
                    let (sd, cd) = small_sincos(d[i]);
                    s[i] = sin[i] * cd + cos[i] * sd;
                    c[i] = cos[i] * cd - sin[i] * sd;
                }
            } else {
                for i in 0..N {
                    (s[i], c[i]) = libm::sincos(q[i] + d[i]);
                }
            }
            self.accelerations(&s, &c, qd, force)
        };
        let a1 = self.accelerations(sin, cos, qd, force);
        let v1 = *qd;
        let v2: [f64; N] = std::array::from_fn(|i| qd[i] + 0.5 * dt * a1[i]);
        let a2 = deriv(0.5 * dt, &v1, &v2);
        let v3: [f64; N] = std::array::from_fn(|i| qd[i] + 0.5 * dt * a2[i]);
        let a3 = deriv(0.5 * dt, &v2, &v3);
        let v4: [f64; N] = std::array::from_fn(|i| qd[i] + dt * a3[i]);
        let a4 = deriv(dt, &v3, &v4);
        for i in 0..N {
            q[i] += dt / 6.0 * (v1[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
            qd[i] += dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]);
        }
    }
}

/// sin and cos of an angle of at most 0.1 rad by their Taylor series (Horner, through the ninth
/// power, multiplying by reciprocal constants: a division there costs more than libm):
/// truncation under 1e-18, within 3.4e-16 of libm's. Both bodies' RK4 stages take their angles'
/// sines and cosines by angle addition with these.
#[inline(always)]
pub(crate) fn small_sincos(d: f64) -> (f64, f64) {
    let x2 = d * d;
    let sd = d
        * (1.0 - x2 * (1.0 / 6.0) * (1.0 - x2 * (1.0 / 20.0) * (1.0 - x2 * (1.0 / 42.0) * (1.0 - x2 * (1.0 / 72.0)))));
    let cd = 1.0 - x2 * (1.0 / 2.0) * (1.0 - x2 * (1.0 / 12.0) * (1.0 - x2 * (1.0 / 30.0) * (1.0 - x2 * (1.0 / 56.0))));
    (sd, cd)
}

/// The chain's solve: the walker's 4x4 in closed form, any other size by `solve_spd`.
#[inline]
fn solve_chain<const N: usize>(m: [[f64; N]; N], rhs: [f64; N]) -> [f64; N] {
    if N == 4 {
        let x = solve4(std::array::from_fn(|i| std::array::from_fn(|j| m[i][j])), std::array::from_fn(|i| rhs[i]));
        std::array::from_fn(|i| x[i])
    } else {
        solve_spd(m, rhs)
    }
}

/// Solve M x = r for a 4x4 symmetric positive definite M by 2x2 blocks, M = [[A, B], [B^T, C]]:
/// the Schur complement S = C - B^T A^-1 B is SPD too, and with S' = det(A) S every 2x2 inverse
/// is its adjugate over its determinant, two independent divisions. Only the lower triangle
/// of M is read.
#[inline]
pub fn solve4(m: [[f64; 4]; 4], r: [f64; 4]) -> [f64; 4] {
    let (a00, a01, a11) = (m[0][0], m[1][0], m[1][1]);
    let (b00, b01, b10, b11) = (m[2][0], m[3][0], m[2][1], m[3][1]);
    let (c00, c01, c11) = (m[2][2], m[3][2], m[3][3]);
    let det_a = a00 * a11 - a01 * a01;
    // K = adj(A) B.
    let k00 = a11 * b00 - a01 * b10;
    let k01 = a11 * b01 - a01 * b11;
    let k10 = a00 * b10 - a01 * b00;
    let k11 = a00 * b11 - a01 * b01;
    let s00 = det_a * c00 - (b00 * k00 + b10 * k10);
    let s01 = det_a * c01 - (b00 * k01 + b10 * k11);
    let s11 = det_a * c11 - (b01 * k01 + b11 * k11);
    // t = det(A) r2 - B^T adj(A) r1.
    let u0 = a11 * r[0] - a01 * r[1];
    let u1 = a00 * r[1] - a01 * r[0];
    let t0 = det_a * r[2] - (b00 * u0 + b10 * u1);
    let t1 = det_a * r[3] - (b01 * u0 + b11 * u1);
    let inv_a = 1.0 / det_a;
    let inv_s = 1.0 / (s00 * s11 - s01 * s01);
    let y0 = (s11 * t0 - s01 * t1) * inv_s;
    let y1 = (s00 * t1 - s01 * t0) * inv_s;
    let w0 = r[0] - (b00 * y0 + b01 * y1);
    let w1 = r[1] - (b10 * y0 + b11 * y1);
    [(a11 * w0 - a01 * w1) * inv_a, (a00 * w1 - a01 * w0) * inv_a, y0, y1]
}

/// Solve M x = rhs for a symmetric positive definite M (LDL^T, no square roots; only the
/// lower triangle of M is read).
#[inline]
pub fn solve_spd<const N: usize>(m: [[f64; N]; N], rhs: [f64; N]) -> [f64; N] {
    solve_spd_leading(&m, rhs, N)
}

/// `solve_spd` of the leading `n` x `n` block of M and the first `n` numbers of `rhs` (the rest
/// of `rhs` is returned as given): one fixed-size store for systems whose size varies, as the
/// body with feet's contact rows do.
#[inline]
pub fn solve_spd_leading<const N: usize>(m: &[[f64; N]; N], mut rhs: [f64; N], n: usize) -> [f64; N] {
    let mut l = [[0.0; N]; N];
    let mut inv_d = [0.0; N];
    let mut d = [0.0; N];
    for j in 0..n {
        let mut dj = m[j][j];
        for k in 0..j {
            dj -= l[j][k] * l[j][k] * d[k];
        }
        d[j] = dj;
        inv_d[j] = 1.0 / dj;
        for i in j + 1..n {
            let mut x = m[i][j];
            for k in 0..j {
                x -= l[i][k] * l[j][k] * d[k];
            }
            l[i][j] = x * inv_d[j];
        }
    }
    for i in 0..n {
        for k in 0..i {
            rhs[i] -= l[i][k] * rhs[k];
        }
    }
    for i in 0..n {
        rhs[i] *= inv_d[i];
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            rhs[i] -= l[k][i] * rhs[k];
        }
    }
    rhs
}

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

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 2], b: [f64; 2], tol: f64) -> bool {
        (a[0] - b[0]).abs() < tol && (a[1] - b[1]).abs() < tol
    }

    /// The closed-form 4x4 solve agrees with the LDL^T on the walker's own mass matrices.
    #[test]
    fn solve4_matches_solve_spd_on_the_walkers_mass_matrix() {
        let a = Walker::new(&Body::default()).chain.a;
        let mut rng = crate::rng::SplitMix64::new(5);
        for _ in 0..10_000 {
            let q: [f64; 4] = std::array::from_fn(|_| (rng.next_f64() - 0.5) * 8.0);
            let r: [f64; 4] = std::array::from_fn(|_| (rng.next_f64() - 0.5) * 200.0);
            let m: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] * libm::cos(q[i] - q[j])));
            let (x, y) = (solve4(m, r), solve_spd(m, r));
            let scale = y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for i in 0..4 {
                assert!((x[i] - y[i]).abs() <= 1e-13 * scale, "{x:?} vs {y:?}");
            }
        }
    }

    #[test]
    fn solve_spd_solves() {
        let m = [[4.0, 1.0, 0.5], [1.0, 3.0, 0.2], [0.5, 0.2, 2.0]];
        let x = solve_spd(m, [1.0, 2.0, 3.0]);
        for i in 0..3 {
            let r: f64 = (0..3).map(|j| m[i][j] * x[j]).sum();
            assert!((r - [1.0, 2.0, 3.0][i]).abs() < 1e-12);
        }
    }

    /// A leg hanging from a fixed hip, torques off: its small swings have the periods of the
    /// linearised double pendulum's normal modes, omega^2 the eigenvalues of M(0)^-1 K with
    /// K = diag(g b_i). Started on the slow mode's eigenvector, the simulated swing keeps that
    /// period.
    #[test]
    fn hanging_leg_swings_at_the_period_its_inertia_predicts() {
        let body = Body::default();
        let (t, s) = (body.thigh, body.shin);
        let leg = Chain::<2>::new(
            &[
                PointMass { mass: t.mass, along: [t.com * t.length, 0.0] },
                PointMass { mass: s.mass, along: [t.length, s.com * s.length] },
            ],
            [t.inertia(), s.inertia()],
            body.gravity,
        );
        // Generalised eigenproblem K v = w^2 M v for 2x2: det(K - w^2 M) = 0.
        let (m, k) = (leg.a, [body.gravity * leg.b[0], body.gravity * leg.b[1]]);
        let qa = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let qb = -(k[0] * m[1][1] + k[1] * m[0][0]);
        let qc = k[0] * k[1];
        let w2_slow = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        let predicted = 2.0 * std::f64::consts::PI / w2_slow.sqrt();
        // Eigenvector: (k0 - w^2 m00) v0 = w^2 m01 v1.
        let v1 = (k[0] - w2_slow * m[0][0]) / (w2_slow * m[0][1]);
        let amp = 0.01;
        let mut q = [amp, amp * v1];
        let mut qd = [0.0, 0.0];
        let dt = 1.0 / 240.0;
        // Measure the period from successive downward zero crossings of the thigh angle.
        let mut crossings = Vec::new();
        let mut prev = q[0];
        for n in 1..=(20.0 / dt) as usize {
            leg.rk4(&mut q, &mut qd, &[0.0, 0.0], dt);
            if prev > 0.0 && q[0] <= 0.0 {
                let frac = prev / (prev - q[0]);
                crossings.push((n as f64 - 1.0 + frac) * dt);
            }
            prev = q[0];
        }
        assert!(crossings.len() >= 10);
        let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        let err = (measured - predicted).abs() / predicted;
        assert!(err < 0.01, "period {measured:.5} s vs predicted {predicted:.5} s ({:.3}%)", err * 100.0);
        // And it is a leg-like period (a 0.86 m leg swings in about a second and a half).
        assert!((1.0..2.0).contains(&predicted), "{predicted}");
    }

    /// Torques off and no ground: the walker's chain hangs from its pinned foot (a 4-link
    /// pendulum), started 0.1-0.3 rad from rest, and swings for 10 s. Its energy may drift by
    /// at most 0.1% of the motion's energy (above the rest state). Why that bound: RK4's
    /// energy error per period scales as (omega dt)^4; with the chain's fastest mode under
    /// 20 rad/s and dt = 1/240 s that is of order 1e-5 per period, a few 1e-4 over the ~15
    /// periods of 10 s. Measured: 0.025%.
    #[test]
    fn energy_drift_without_torques_or_contact_is_bounded() {
        let body = Body::default();
        let pi = std::f64::consts::PI;
        let mut w = Walker::new(&body);
        w.set(Side::Left, [0.0, 0.0], [pi, pi, 0.0, 0.0], [0.0; 4]);
        let rest = w.energy();
        w.set(Side::Left, [0.0, 0.0], [pi + 0.2, pi - 0.1, 0.3, 0.1], [0.0; 4]);
        let e0 = w.energy();
        let motion = e0 - rest;
        assert!(motion > 5.0, "{motion} J");
        let dt = 1.0 / 240.0;
        let mut worst: f64 = 0.0;
        let mut swing: f64 = 0.0;
        for _ in 0..(10.0 / dt) as usize {
            let (q, qd) = (&mut w.q, &mut w.qd);
            w.chain.rk4(q, qd, &[0.0; 4], dt);
            worst = worst.max((w.energy() - e0).abs());
            swing = swing.max((w.q[3]).abs());
        }
        assert!(swing > 0.1, "it swung");
        assert!(worst / motion < 1e-3, "energy error {:.4}% of the motion's energy", 100.0 * worst / motion);
    }

    #[test]
    fn stance_foot_never_moves_and_heel_strike_moves_no_point() {
        let body = Body::default();
        let mut w = Walker::new(&body);
        w.set(Side::Left, [0.3, 0.0], [-0.2, -0.15, 0.3, 0.2], [-1.0, -1.1, 0.8, 0.3]);
        let start = w.pose();
        for _ in 0..200 {
            let (q, qd) = (&mut w.q, &mut w.qd);
            w.chain.rk4(q, qd, &[0.0; 4], 1.0 / 240.0);
            assert_eq!(w.pose().foot[0], start.foot[0], "the stance foot is pinned");
        }
        let before = w.pose();
        let e_before = w.energy();
        w.heel_strike();
        let after = w.pose();
        assert_eq!(w.stance, Side::Right);
        assert!(close(before.hip, after.hip, 1e-12));
        for side in 0..2 {
            assert!(close(before.knee[side], after.knee[side], 1e-12));
            assert!(close(before.foot[side], after.foot[side], 1e-12));
        }
        assert!(w.energy() <= e_before + 1e-9, "a plastic impact cannot add energy");
    }

    /// Angular momentum about a point, from the point masses and segment inertias.
    fn angular_momentum(w: &Walker, about: [f64; 2]) -> f64 {
        let inertia = [w.chain.a[0][0], w.chain.a[1][1], w.chain.a[2][2], w.chain.a[3][3]];
        let own: [f64; 4] = std::array::from_fn(|i| {
            inertia[i] - w.points.iter().map(|p| p.mass * p.along[i] * p.along[i]).sum::<f64>()
        });
        let mut h = 0.0;
        for p in &w.points {
            let (mut r, mut v) = (w.foot, [0.0, 0.0]);
            for i in 0..4 {
                let (s, c) = libm::sincos(w.q[i]);
                r[0] += p.along[i] * s;
                r[1] -= p.along[i] * c;
                v[0] += p.along[i] * c * w.qd[i];
                v[1] += p.along[i] * s * w.qd[i];
            }
            h += p.mass * ((r[0] - about[0]) * v[1] - (r[1] - about[1]) * v[0]);
        }
        h + (0..4).map(|i| own[i] * w.qd[i]).sum::<f64>()
    }

    /// The only impulse of a plastic heel strike acts at the new stance foot, so angular
    /// momentum about that point is conserved, and the walk loses energy.
    #[test]
    fn heel_strike_conserves_angular_momentum_about_the_new_stance_foot() {
        let body = Body::default();
        let mut w = Walker::new(&body);
        w.set(Side::Left, [0.0, 0.0], [-0.25, -0.2, 0.3, 0.25], [-1.2, -1.2, 1.5, 0.2]);
        let strike = w.pose().foot[1];
        let before = angular_momentum(&w, strike);
        let e_before = w.energy();
        w.heel_strike();
        assert_eq!(w.foot, strike);
        let after = angular_momentum(&w, strike);
        assert!((after - before).abs() < 1e-9 * before.abs().max(1.0), "{before} -> {after}");
        assert!(w.energy() < e_before, "a plastic impact loses energy");
    }
}
