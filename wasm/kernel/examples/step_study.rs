//! Which terms bound the physics step, and how accurate a coarser step is.
//!
//! `cargo run --release --manifest-path wasm/Cargo.toml -p sanwalk-kernel --example step_study`
//! (add `-- --rates 0,240,160,120` to choose the rates compared against the 1920 Hz reference;
//! rate 0 is the chaos floor, 240 Hz with gravity changed by 1 part in 10^12 against 240 Hz;
//! `--accuracy-only` skips point 2; `--time` prints each rate's cost instead; `--chain` prints
//! only the hanging chain's errors, as JSON). Figures and what
//! they say: docs/model.md, "Dynamics"; the numerics tried against them are in the commit
//! before the one that added this paragraph.
//!
//! Prints, over the walking set (web/bench/walking-set.txt, 10 s at 0.5 m):
//! 1. the hanging chain's energy error over 10 s at each rate (the kernel test's set-up);
//! 2. the largest stable step of each stiff term alone, from the linearised step map along each
//!    genome's trajectory (torques are held over a step, so a term with joint-space stiffness K
//!    and damping C, through G = J M^-1 J^T, maps (x, v) by A = [[I - h²GK/2, hI - h²GC/2],
//!    [-hGK, I - hGC]]; the step is stable while A's spectral radius is at most 1);
//! 3. joint angles (hip and knee of each leg) over the first 2 s against the reference, sampled
//!    at 40 Hz (a rate every compared rate divides);
//! 4. the 10 s trial's outcome against the reference: the same exclusion (or none) and the step
//!    length within 1%.

// Index loops read like the equations they implement, as in the kernel.
#![allow(clippy::needless_range_loop)]

use kernel::body::Body;
use kernel::dynamics::{solve4, Side, Walker};
use kernel::eval::{evaluate, Settings};
use kernel::genome::{Gene, Genome};
use kernel::sim::{Exclusion, Sim};

const REFERENCE_HZ: u32 = 1920;
const WALKING_SET: &str = include_str!("../../../web/bench/walking-set.txt");

fn walking_set() -> Vec<Genome> {
    WALKING_SET
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| Genome::from_code(l).expect("walking-set code"))
        .collect()
}

fn percentile(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    if v.is_empty() {
        return f64::NAN;
    }
    v[((v.len() - 1) as f64 * p).round() as usize]
}

/// The hanging chain of `energy_drift_without_torques_or_contact_is_bounded`: worst energy
/// error over 10 s as a share of the motion's energy, and that energy (J).
fn hanging_chain(rate: u32) -> (f64, f64) {
    let pi = std::f64::consts::PI;
    let mut w = Walker::new(&Body::default());
    w.set(Side::Left, [0.0, 0.0], [pi, pi, 0.0, 0.0], [0.0; 4]);
    let rest = w.energy();
    w.set(Side::Left, [0.0, 0.0], [pi + 0.2, pi - 0.1, 0.3, 0.1], [0.0; 4]);
    let e0 = w.energy();
    let dt = 1.0 / rate as f64;
    let mut worst: f64 = 0.0;
    for _ in 0..(10 * rate) {
        let (q, qd) = (&mut w.q, &mut w.qd);
        w.chain.rk4(q, qd, &[0.0; 4], dt);
        worst = worst.max((w.energy() - e0).abs());
    }
    (worst / (e0 - rest), e0 - rest)
}

type M4 = [[f64; 4]; 4];

fn mat_mul<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N]) -> [[f64; N]; N] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..N).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Spectral radius of a 4x4 matrix: the roots of its characteristic polynomial (Faddeev-LeVerrier
/// for the coefficients, Durand-Kerner for the roots).
fn radius(a: M4) -> f64 {
    // c[k]: coefficients of det(lambda I - A) = lambda^4 + c1 lambda^3 + ... + c4.
    let mut c = [1.0, 0.0, 0.0, 0.0, 0.0];
    let mut m: M4 = [[0.0; 4]; 4];
    for k in 1..=4 {
        // M_k = A M_{k-1} + c_{k-1} I; c_k = -tr(A M_k) / k.
        let mut next = mat_mul(&a, &m);
        for i in 0..4 {
            next[i][i] += c[k - 1];
        }
        m = next;
        let am = mat_mul(&a, &m);
        c[k] = -(0..4).map(|i| am[i][i]).sum::<f64>() / k as f64;
    }
    type C = (f64, f64);
    let mul = |a: C, b: C| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let sub = |a: C, b: C| (a.0 - b.0, a.1 - b.1);
    let div = |a: C, b: C| {
        let d = b.0 * b.0 + b.1 * b.1;
        ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
    };
    let poly = |z: C| {
        let mut r = (1.0, 0.0);
        for k in 1..=4 {
            r = mul(r, z);
            r.0 += c[k];
        }
        r
    };
    let mut roots: [C; 4] = std::array::from_fn(|k| {
        let mut z = (1.0, 0.0);
        for _ in 0..k {
            z = mul(z, (0.4, 0.9));
        }
        z
    });
    for _ in 0..200 {
        let mut moved: f64 = 0.0;
        for i in 0..4 {
            let mut den = (1.0, 0.0);
            for j in 0..4 {
                if j != i {
                    den = mul(den, sub(roots[i], roots[j]));
                }
            }
            let step = div(poly(roots[i]), den);
            moved = moved.max(step.0.abs() + step.1.abs());
            roots[i] = sub(roots[i], step);
        }
        if moved < 1e-13 {
            break;
        }
    }
    roots.iter().map(|z| (z.0 * z.0 + z.1 * z.1).sqrt()).fold(0.0, f64::max)
}

/// Largest stable step of the held-torque step map of one term with G K and G C (2x2).
fn largest_step_2(gk: [[f64; 2]; 2], gc: [[f64; 2]; 2]) -> f64 {
    let stable = |h: f64| {
        let mut a = [[0.0; 4]; 4];
        for i in 0..2 {
            for j in 0..2 {
                let id = if i == j { 1.0 } else { 0.0 };
                a[i][j] = id - 0.5 * h * h * gk[i][j];
                a[i][2 + j] = h * id - 0.5 * h * h * gc[i][j];
                a[2 + i][j] = -h * gk[i][j];
                a[2 + i][2 + j] = id - h * gc[i][j];
            }
        }
        radius(a) <= 1.0 + 1e-7
    };
    let (mut lo, mut hi) = (1e-5, 0.05);
    if stable(hi) {
        return hi;
    }
    for _ in 0..16 {
        let mid = (lo * hi).sqrt();
        if stable(mid) {
            lo = mid
        } else {
            hi = mid
        }
    }
    lo
}

/// G = J M^-1 J^T for the two joints (rows of J) at the walker's state.
fn mobility(w: &Walker, rows: [[f64; 4]; 2]) -> [[f64; 2]; 2] {
    let m: M4 = std::array::from_fn(|i| std::array::from_fn(|j| w.chain.a[i][j] * libm::cos(w.q[i] - w.q[j])));
    let x = [solve4(m, rows[0]), solve4(m, rows[1])];
    std::array::from_fn(|i| std::array::from_fn(|j| (0..4).map(|k| rows[i][k] * x[j][k]).sum()))
}

/// Largest eigenvalue of a 2x2 matrix with real eigenvalues (G C with G and C positive definite).
fn largest_eigenvalue(m: [[f64; 2]; 2]) -> f64 {
    let (t, d) = (m[0][0] + m[1][1], m[0][0] * m[1][1] - m[0][1] * m[1][0]);
    0.5 * (t + (t * t - 4.0 * d).max(0.0).sqrt())
}

fn scale(g: [[f64; 2]; 2], d: [f64; 2]) -> [[f64; 2]; 2] {
    std::array::from_fn(|i| std::array::from_fn(|j| g[i][j] * d[j]))
}

const TERMS: [&str; 5] = [
    "knee stop (3000 N m/rad, 30 N m s/rad), when engaged",
    "stance damping (kd x stance factor, eq. 1) alone",
    "swing damping (kd; knee x 0.15) alone",
    "stance PD (ks and kd x stance factor) alone",
    "swing PD (ks, kd; knee x 0.15) alone",
];

/// Largest stable step of each term along the genome's trajectory at `rate` (the smallest over
/// the visited states; NaN for a knee stop that never engaged).
fn stiff_bounds(g: &Genome, rate: u32) -> [f64; 5] {
    let body = Body::default();
    let mut sim = Sim::new(&body, g, rate);
    let (ks, kd, f) = (g.real(Gene::Ks), g.real(Gene::Kd), g.real(Gene::StanceFactor));
    let comp = body.swing_knee_compliance;
    let weak =
        |knee: f64| body.knee_weak_floor + (1.0 - body.knee_weak_floor) * (knee / body.knee_weak_angle).clamp(0.0, 1.0);
    let stance_rows = [[0.0, 1.0, 0.0, 0.0], [-1.0, 1.0, 0.0, 0.0]];
    let swing_rows = [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 1.0, -1.0]];
    let mut out = [f64::INFINITY; 5];
    let mut stop_seen = false;
    let total = 10 * rate as u64;
    while sim.step_index < total && sim.excluded == Exclusion::None {
        let w = &sim.walker;
        let stance = w.stance;
        let ([_, sk], _) = w.joint_angles(stance);
        let ([_, wk], _) = w.joint_angles(stance.other());
        let engaged = [sk < 0.0, wk < 0.0];
        let every = sim.step_index.is_multiple_of(12);
        if engaged[0] || engaged[1] || every {
            let gs = mobility(w, stance_rows);
            let gw = mobility(w, swing_rows);
            for (leg, g2) in [gs, gw].iter().enumerate() {
                if engaged[leg] {
                    stop_seen = true;
                    // One joint: the step map's characteristic polynomial is l^2 - T l + D with
                    // T = 2 - hc - h^2 k / 2, D = 1 - hc + h^2 k / 2 (c, k through the knee's
                    // mobility): |l| <= 1 while h <= 2c/k and h <= 2/c.
                    let (k, c) = (g2[1][1] * body.knee_stop_stiffness, g2[1][1] * body.knee_stop_damping);
                    let h = (2.0 * c / k).min(2.0 / c);
                    out[0] = out[0].min(h);
                }
            }
            if every {
                let cs = [kd * f, kd * f * weak(sk)];
                let cw = [kd, kd * comp * weak(wk)];
                let kss = [ks * f, ks * f * weak(sk)];
                let ksw = [ks, ks * comp * weak(wk)];
                // Damping alone: v+ = (I - hGC) v, stable while h <= 2 / (GC's largest eigenvalue).
                out[1] = out[1].min(2.0 / largest_eigenvalue(scale(gs, cs)));
                out[2] = out[2].min(2.0 / largest_eigenvalue(scale(gw, cw)));
                out[3] = out[3].min(largest_step_2(scale(gs, kss), scale(gs, cs)));
                out[4] = out[4].min(largest_step_2(scale(gw, ksw), scale(gw, cw)));
            }
        }
        sim.step();
    }
    if !stop_seen {
        out[0] = f64::NAN;
    }
    out
}

/// Hip and knee of each leg at 40 Hz over the first 2 s (shorter if excluded).
fn angles(g: &Genome, settings: &Settings) -> Vec<[f64; 4]> {
    let rate = settings.rate_hz;
    let mut sim = Sim::new(&settings.body, g, rate);
    let every = (rate / 40) as u64;
    let mut out = Vec::new();
    let read = |sim: &Sim| {
        let ([lh, lk], _) = sim.walker.joint_angles(Side::Left);
        let ([rh, rk], _) = sim.walker.joint_angles(Side::Right);
        [lh, lk, rh, rk]
    };
    out.push(read(&sim));
    while sim.step_index < 2 * rate as u64 && sim.excluded == Exclusion::None {
        sim.step();
        if sim.step_index.is_multiple_of(every) && sim.excluded == Exclusion::None {
            out.push(read(&sim));
        }
    }
    out
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rates: Vec<u32> = args
        .iter()
        .position(|a| a == "--rates")
        .map(|i| args[i + 1].split(',').map(|r| r.parse().expect("rate")).collect())
        .unwrap_or_else(|| vec![240, 160, 120]);
    if args.iter().any(|a| a == "--chain") {
        // Only the hanging chain, as JSON (`npm run bench:peer` compares it with MuJoCo's).
        let errors: Vec<String> = rates.iter().map(|&r| format!("\"{r}\": {:e}", hanging_chain(r).0)).collect();
        println!(
            "{{\"motion_energy_j\": {}, \"energy_error_share\": {{{}}}}}",
            hanging_chain(240).1,
            errors.join(", ")
        );
        return;
    }
    let set = walking_set();
    let settings = |rate| Settings { rate_hz: rate, ..Settings::new(0.5, 10.0) };
    if args.iter().any(|a| a == "--time") {
        // Cost per simulated second at each rate (best of 5 passes over the set; a busy machine
        // is noisy, so read the ratios between rates).
        for &r in &rates {
            let mut best = f64::INFINITY;
            let mut simulated = 0.0;
            for _ in 0..5 {
                let t = std::time::Instant::now();
                simulated = set.iter().map(|g| evaluate(g, &settings(r)).time).sum::<f64>();
                best = best.min(t.elapsed().as_secs_f64());
            }
            println!("   {r} Hz: {:.0} simulated s/s ({:.0} steps/s)", simulated / best, simulated * r as f64 / best);
        }
        return;
    }
    println!("walking set: {} genomes, 10 s at 0.5 m; reference RK4 at {REFERENCE_HZ} Hz", set.len());

    println!("\n1. hanging chain (no torques, no ground), worst energy error in 10 s, share of the motion's energy");
    for &r in [REFERENCE_HZ].iter().chain(rates.iter()) {
        if r > 0 {
            println!("   {r:>5} Hz: {:.5}%", 100.0 * hanging_chain(r).0);
        }
    }

    // `--accuracy-only` skips the stiffness bounds (the slowest part).
    if !args.iter().any(|a| a == "--accuracy-only") {
        println!(
            "\n2. largest stable step of each stiff term alone (linearised held-torque step map along 240 Hz trajectories)"
        );
        let bounds: Vec<[f64; 5]> = set.iter().map(|g| stiff_bounds(g, 240)).collect();
        for (t, name) in TERMS.iter().enumerate() {
            let mut hz: Vec<f64> = bounds.iter().map(|b| 1.0 / b[t]).filter(|x| x.is_finite()).collect();
            let n = hz.len();
            let (med, p99, max) = (percentile(&mut hz, 0.5), percentile(&mut hz, 0.99), percentile(&mut hz, 1.0));
            println!(
                "   {name}: needs >= {med:.0} Hz (median genome), {p99:.0} Hz (99%), {max:.0} Hz (all); {n} genomes"
            );
        }
    }

    let reference: Vec<_> = set.iter().map(|g| evaluate(g, &settings(REFERENCE_HZ))).collect();
    let ref_angles: Vec<_> = set.iter().map(|g| angles(g, &settings(REFERENCE_HZ))).collect();
    // A rate of 0 stands for the chaos floor: 240 Hz with gravity changed by 1 part in 10^12,
    // compared with 240 Hz itself.
    let nudged = || {
        let mut s = settings(240);
        s.body.gravity *= 1.0 + 1e-12;
        s
    };
    let today: Vec<_> = set.iter().map(|g| evaluate(g, &settings(240))).collect();
    let today_angles: Vec<_> = set.iter().map(|g| angles(g, &settings(240))).collect();
    for &r in &rates {
        let (reference, ref_angles, run) = if r == 0 {
            println!("\nchaos floor: 240 Hz with gravity x (1 + 1e-12) against 240 Hz:");
            (&today, &today_angles, nudged())
        } else {
            println!("\n{r} Hz against {REFERENCE_HZ} Hz:");
            (&reference, &ref_angles, settings(r))
        };
        let mut dev = Vec::new();
        let mut dev_half = Vec::new();
        let mut apart = Vec::new();
        for (g, ra) in set.iter().zip(ref_angles) {
            let a = angles(g, &run);
            let diffs: Vec<f64> = a
                .iter()
                .zip(ra)
                .map(|(x, y)| (0..4).map(|k| (x[k] - y[k]).abs()).fold(0.0f64, f64::max).to_degrees())
                .collect();
            dev.push(diffs.iter().copied().fold(0.0, f64::max));
            dev_half.push(diffs.iter().take(21).copied().fold(0.0, f64::max));
            apart.push(diffs.iter().position(|&d| d > 1.0).map_or(2.0, |i| i as f64 / 40.0));
        }
        println!(
            "   3. first 0.5 s, worst |difference|: median {:.4}°, 99% {:.3}°; time until the angles first differ by 1°: median {:.3} s, 1% {:.3} s",
            percentile(&mut dev_half.clone(), 0.5),
            percentile(&mut dev_half, 0.99),
            percentile(&mut apart.clone(), 0.5),
            percentile(&mut apart, 0.01)
        );
        let within = |tol: f64| dev.iter().filter(|&&d| d <= tol).count();
        println!(
            "   3. joint angles, first 2 s, worst |difference| per genome: median {:.4}°, 95% {:.3}°, 99% {:.3}°, max {:.2}°; within 0.1°: {}, within 1°: {} of {}",
            percentile(&mut dev.clone(), 0.5),
            percentile(&mut dev.clone(), 0.95),
            percentile(&mut dev.clone(), 0.99),
            percentile(&mut dev.clone(), 1.0),
            within(0.1),
            within(1.0),
            dev.len()
        );
        let mut same = 0;
        let mut why = std::collections::BTreeMap::<String, u32>::new();
        let mut sl_diff = Vec::new();
        for (g, o_ref) in set.iter().zip(reference) {
            let o = evaluate(g, &run);
            let both_walk = o.excluded == Exclusion::None && o_ref.excluded == Exclusion::None;
            let d = if o_ref.step_length > 0.0 {
                (o.step_length - o_ref.step_length).abs() / o_ref.step_length
            } else {
                0.0
            };
            if both_walk {
                sl_diff.push(100.0 * d);
            }
            if o.excluded == o_ref.excluded && d <= 0.01 {
                same += 1;
            } else {
                let key = if o.excluded != o_ref.excluded {
                    format!("{} -> {}", o_ref.excluded.name(), o.excluded.name())
                } else {
                    "step length off by more than 1%".into()
                };
                *why.entry(key).or_default() += 1;
            }
        }
        println!(
            "   4. 10 s outcome unchanged (same exclusion, step length within 1%): {same} of {} ({:.1}%); step length difference where both ran 10 s: median {:.3}%, 95% {:.2}%",
            set.len(),
            100.0 * same as f64 / set.len() as f64,
            percentile(&mut sl_diff.clone(), 0.5),
            percentile(&mut sl_diff, 0.95)
        );
        for (k, n) in why {
            println!("      {n:>4} {k}");
        }
    }
}
