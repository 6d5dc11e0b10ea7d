//! The contact and impact model of the body with feet [beyond the paper, 3.2]: the points on
//! the ground held by constraint rows (`M q'' = Q + G^T lambda` with Baumgarte stabilisation), a
//! point let go when its vertical force would pull, a foot sliding where no set of points holds
//! without a pull, and a point reaching the ground as a plastic impact.

use super::{rot, Damping, Feet, Mask, Point, DOF, POINTS};

/// One constraint row: a point's x or y.
#[derive(Clone, Copy, Debug)]
pub(super) struct Row {
    side: usize,
    point: Point,
    axis: usize,
}

/// A vertical force (N) or impulse (N s) below minus this pulls: the point lets go. Rounding
/// leaves a point resting on the ground with a force of order 1e-12 either way; it stays down.
pub(super) const PULL_TOLERANCE: f64 = 1e-6;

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
pub(super) const REST_SPEED: f64 = 0.05;

/// Most rows at once: both feet flat (heel x, heel y, toe y each).
const MAX_ROWS: usize = 6;

impl Feet {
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
    pub(super) fn accelerations_at(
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
}

#[inline]
fn dot(a: &[f64; DOF], b: &[f64; DOF]) -> f64 {
    let mut s = 0.0;
    for i in 0..DOF {
        s += a[i] * b[i];
    }
    s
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
