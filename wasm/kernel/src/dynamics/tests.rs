//! Tests of the chain and the walker: the solves agree, a hanging leg swings at its period, the
//! energy holds without torques, and the heel strike moves no point and keeps the angular momentum.

use super::*;
use crate::body::Body;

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
    let own: [f64; 4] =
        std::array::from_fn(|i| inertia[i] - w.points.iter().map(|p| p.mass * p.along[i] * p.along[i]).sum::<f64>());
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
