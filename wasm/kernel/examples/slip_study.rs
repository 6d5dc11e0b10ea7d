//! Where the body with feet's walks need friction: each foot's |Fx| / Fy step by step after the
//! start's 2 s, for the foot carrying more than a tenth of the body's weight (as gait labs
//! measure the friction a walk uses: the ratio means nothing as the load vanishes), by stance
//! and trailing foot, and how many steps need more than the sole's mu, loaded or light.
//! `cargo run --release --manifest-path wasm/Cargo.toml -p sanwalk-kernel --example slip_study -- TARGET:CODE...`
use kernel::eval::{simulate, Settings};
use kernel::genome::Genome;

/// The share of the body's weight above which a foot counts as loaded.
const LOADED: f64 = 0.1;

fn quantile(v: &mut [f64], p: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * p) as usize]
}

fn main() {
    for arg in std::env::args().skip(1) {
        let Some((target, code)) = arg.split_once(':') else {
            eprintln!("give TARGET:CODE, not {arg}");
            std::process::exit(2);
        };
        let (Ok(target), Ok(g)) = (target.parse::<f64>(), Genome::from_code(code)) else {
            eprintln!("not a step length and a gait code: {arg}");
            std::process::exit(2);
        };
        let settings = Settings::new(target, 20.0);
        let weight = settings.body.total_mass() * settings.body.gravity;
        let mu = settings.body.feet.friction;
        let (mut stance, mut trailing) = (Vec::new(), Vec::new());
        let (mut loaded_over, mut light_over) = (0, 0);
        let o = simulate(&g, &settings, |w, _| {
            let Some(f) = w.feet().filter(|_| w.time() >= 2.0) else { return };
            let (forces, contacts) = (f.foot_forces(), f.contacts());
            for side in 0..2 {
                if !contacts[side].down() {
                    continue;
                }
                let [fx, fy] = forces[side];
                if fy > LOADED * weight {
                    let ratio = fx.abs() / fy;
                    loaded_over += (ratio > mu) as u32;
                    if f.stance() as usize == side {
                        stance.push(ratio)
                    } else {
                        trailing.push(ratio)
                    }
                } else if fx.abs() > mu * fy.max(0.0) + 1.0 {
                    light_over += 1;
                }
            }
        });
        let mut all: Vec<f64> = stance.iter().chain(trailing.iter()).copied().collect();
        println!(
            "{target} m: walks {} ({} steps, {} slips) | loaded |Fx|/Fy median {:.2}, 90% {:.2}, 99% {:.2}, most {:.2}; stance foot 99% {:.2}, trailing foot 99% {:.2} | steps over mu {mu}: loaded {loaded_over}, light {light_over}",
            o.walks(target, 15),
            o.steps,
            o.gait.slips,
            quantile(&mut all, 0.5),
            quantile(&mut all, 0.9),
            quantile(&mut all, 0.99),
            quantile(&mut all, 1.0),
            quantile(&mut stance, 0.99),
            quantile(&mut trailing, 0.99),
        );
    }
}
