//! Tests of the body with feet: the block solve inverts the mass matrix, a body in flight keeps
//! its parabola and energy, a passive body on two feet never pulls, and a landing adds no energy.

use super::contact::{PULL_TOLERANCE, REST_SPEED};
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
