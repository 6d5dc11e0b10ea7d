//! `sanwalk replay`: one genome's walk, its metrics as JSON, and the files asked for (trajectory,
//! network, stride strip, gait cycle, BVH); `--hz` simulates it at another physics rate.

use crate::args::{load_genome, Args};
use crate::metrics_json;
use kernel::eval::{self, Settings, REPLAY_SECONDS, TARGET_MAX, TARGET_MIN};
use kernel::sim::DEFAULT_RATE_HZ;
use serde_json::json;

/// The physics rates `replay --hz` may simulate at: from a quarter of the kernel's to 32 times it.
const MIN_STUDY_HZ: u32 = 60;
const MAX_STUDY_HZ: u32 = 7680;

pub(crate) fn replay_cmd(a: &Args) -> Result<(), String> {
    let arg = a.words.first().ok_or("replay needs a genome: a code or a JSON file from evolve --out")?;
    let genome = load_genome(arg)?;
    let mut settings = Settings::new(a.in_range("step", 0.5, TARGET_MIN, TARGET_MAX)?, REPLAY_SECONDS);
    settings.seconds = a.in_range("seconds", REPLAY_SECONDS, 0.1, 3600.0)?;
    // A study of the physics step: the same walk simulated at another rate (the walk's own is
    // the kernel's); its output then says the rate and whether the walk still walks honestly.
    let study_hz =
        if a.has("hz") { Some(a.in_range("hz", DEFAULT_RATE_HZ, MIN_STUDY_HZ, MAX_STUDY_HZ)?) } else { None };
    if let Some(hz) = study_hz {
        settings.rate_hz = hz;
    }
    let outcome = if let Some(path) = a.text("trace") {
        let (frames, outcome) = eval::trajectory(&genome, &settings, 60)?;
        std::fs::write(path, kernel::export::trajectory_csv(&frames))
            .map_err(|e| format!("cannot write {path}: {e}"))?;
        outcome
    } else {
        eval::evaluate(&genome, &settings)
    };
    if let Some(path) = a.text("network") {
        let (frames, _) = kernel::network_trace::network_frames(&genome, &settings, 60)?;
        std::fs::write(path, kernel::network_trace::network_csv(&frames))
            .map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    if let Some(path) = a.text("strip") {
        let title = format!("{} · one stride", &genome.to_code()[..12]);
        let svg = kernel::export::strip_svg(&genome, &settings, 9, &title)?;
        std::fs::write(path, svg).map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    if let Some(path) = a.text("cycle") {
        let (cycle, _) = eval::gait_cycle(&genome, &settings);
        std::fs::write(path, cycle.to_csv()).map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    if let Some(path) = a.text("bvh") {
        let fps = a.number("fps", 60)?;
        let length = match a.text("cycles") {
            Some(_) => kernel::export::Length::Cycles(a.number("cycles", 2)?),
            None => kernel::export::Length::Seconds(settings.seconds),
        };
        let text = kernel::export::bvh(&genome, &settings, fps, length)?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    let mut m = metrics_json(&outcome);
    m["code"] = json!(genome.to_code());
    m["seconds"] = json!(settings.seconds);
    if let Some(hz) = study_hz {
        m["hz"] = json!(hz);
        // The kernel's rule for a walk: not excluded, the replay's steps for its length, the
        // step length within 5% of the one asked for, no stumble after the start.
        let min_steps = kernel::population::min_steps(settings.seconds);
        m["walks"] = json!(outcome.walks(settings.target, min_steps));
    }
    println!("{}", serde_json::to_string(&m).unwrap());
    Ok(())
}
