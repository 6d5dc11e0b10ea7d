//! What a simulated second costs on each body: each genome's 20 s walk, 20 times over, timed.
//! `cargo run --release --manifest-path wasm/Cargo.toml -p sanwalk-kernel --example body_cost -- CODE...`
//! (a genome carries its body: give one of each to compare them).
use kernel::eval::{evaluate, Settings};
use kernel::genome::Genome;
use std::time::Instant;

fn main() {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("machine: {} {}, {cores} cores (one used)", std::env::consts::OS, std::env::consts::ARCH);
    for code in std::env::args().skip(1) {
        let Ok(g) = Genome::from_code(&code) else {
            eprintln!("not a gait code: {code}");
            std::process::exit(2);
        };
        let settings = Settings::new(0.5, 20.0);
        let started = Instant::now();
        let simulated: f64 = (0..20).map(|_| evaluate(&g, &settings).time).sum();
        let took = started.elapsed().as_secs_f64();
        let per_step = took / (simulated * settings.rate_hz as f64) * 1e6;
        println!("{:?} body: {:.0} simulated s per s, {per_step:.2} us per physics step", g.body, simulated / took);
    }
}
