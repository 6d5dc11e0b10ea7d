//! The equations of motion of the body with feet, `M q'' = Q` [model 2 readings]: the mass
//! matrix's blocks (two legs coupled only through the pelvis), factored by its Schur complement
//! on the pelvis and solved; the generalised forces of torques, gravity and the velocity terms;
//! and the joints' damping taken at the step's end.

use super::{rot, Feet, DOF};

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
    pub(super) fn matrix(&self, leg: usize) -> [[f64; 3]; 3] {
        let [h, k, a] = self.joints[leg];
        [[h + k, -k, 0.0], [-k, k + a, -a], [0.0, -a, a]]
    }
}

/// The pieces of M for one state, ready to solve with.
pub(super) struct Factored {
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
    /// M's blocks at trig (s, c), factored for solving.
    pub(super) fn factor(&self, s: &[f64; 6], c: &[f64; 6]) -> Factored {
        self.factor_damped(s, c, None)
    }

    /// `factor` of M + dt D for the joints' damping D (`Damping`), or of M alone.
    pub(super) fn factor_damped(&self, s: &[f64; 6], c: &[f64; 6], damping: Option<&Damping>) -> Factored {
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
    pub(super) fn solve(f: &Factored, v: &[f64; DOF]) -> [f64; DOF] {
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
    pub(super) fn free_forces(&self, s: &[f64; 6], c: &[f64; 6], qd: &[f64; DOF], torque: &[f64; 6]) -> [f64; DOF] {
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
