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
//!
//! This file is the chain, its equations of motion and their solves; the paper's walker on it
//! (the stance foot's pin, the pose, the heel strike) is `dynamics/walker.rs`.

mod walker;

pub use walker::{Pose, Side, Walker, STANCE_SHIN, STANCE_THIGH, SWING_SHIN, SWING_THIGH};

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

#[cfg(test)]
mod tests;
