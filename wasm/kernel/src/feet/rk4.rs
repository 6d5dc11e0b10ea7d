//! The RK4 step of the body with feet: one classical Runge-Kutta step with the points down held,
//! its later stages' sines and cosines by angle addition as the paper's body takes them.

use super::{Feet, DOF};

impl Feet {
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
