//! The `sanwalk` command as users run it: its output, its determinism, its errors.

use std::process::Command;

fn sanwalk(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_sanwalk")).args(args).output().expect("sanwalk runs")
}

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("sanwalk-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The deterministic part of each generation line (the rate after `|` is a measurement).
/// `sanwalk evolve` at 0.5 m, seed 2, for `pop` x `gens`: its `--out` JSON, and the file.
fn evolve_best(name: &str, pop: &str, gens: &str) -> (serde_json::Value, std::path::PathBuf) {
    let out = tmp(name);
    let r = sanwalk(&[
        "evolve",
        "--step",
        "0.5",
        "--pop",
        pop,
        "--gens",
        gens,
        "--seed",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    (serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap(), out)
}

fn deterministic_lines(stdout: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(stdout).lines().map(|l| l.split('|').next().unwrap().trim_end().to_string()).collect()
}

#[test]
fn evolve_is_the_same_on_one_thread_and_on_two() {
    let (a, b) = (tmp("one.json"), tmp("two.json"));
    let args = ["evolve", "--step", "0.4", "--pop", "80", "--gens", "6", "--seed", "5"];
    let one = sanwalk(&[&args[..], &["--threads", "1", "--out", a.to_str().unwrap()]].concat());
    let two = sanwalk(&[&args[..], &["--threads", "2", "--out", b.to_str().unwrap()]].concat());
    assert!(one.status.success() && two.status.success());
    let lines = deterministic_lines(&one.stdout);
    assert_eq!(lines.len(), 6, "one line per generation");
    assert!(lines[0].starts_with("generation    0  best"), "{}", lines[0]);
    assert_eq!(lines, deterministic_lines(&two.stdout));
    let (ja, jb) = (std::fs::read_to_string(&a).unwrap(), std::fs::read_to_string(&b).unwrap());
    assert_eq!(ja, jb, "identical best genome and metrics");
    let v: serde_json::Value = serde_json::from_str(&ja).unwrap();
    assert_eq!(v["code"].as_str().unwrap().len(), 120);
    // And a different seed gives a different run.
    let other = sanwalk(&[&args[..7], &["--seed", "6", "--threads", "2"]].concat());
    assert_ne!(deterministic_lines(&other.stdout)[..6], lines[..]);
}

#[test]
fn replay_prints_metrics_and_writes_a_trace_at_60_frames_a_second() {
    let (best, out) = evolve_best("best.json", "40", "3");
    let code = best["code"].as_str().unwrap().to_string();
    let trace = tmp("trace.csv");
    let r = sanwalk(&["replay", &code, "--seconds", "3", "--trace", trace.to_str().unwrap()]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let m: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    for key in [
        "distance",
        "steps",
        "step_length",
        "walked",
        "excluded_reason",
        "human_rms",
        "human_shape_rms",
        "ankle_rms",
        "stance_share",
        "double_support_share",
        "knee_at_toe_off",
        "push_off_plantarflexion",
    ] {
        assert!(m.get(key).is_some(), "replay output lacks {key}: {m}");
    }
    // The file form gives the same numbers as the code.
    let from_file = sanwalk(&["replay", out.to_str().unwrap(), "--seconds", "3"]);
    let mf: serde_json::Value = serde_json::from_slice(&from_file.stdout).unwrap();
    assert_eq!(mf["distance"], m["distance"]);
    let csv = std::fs::read_to_string(&trace).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,stance,hip_x,hip_y,knee_l_x,knee_l_y,foot_l_x,foot_l_y,knee_r_x,knee_r_y,foot_r_x,foot_r_y,hip_l,knee_l,hip_r,knee_r,\
         heel_l_x,heel_l_y,toe_l_x,toe_l_y,heel_r_x,heel_r_y,toe_r_x,toe_r_y,ankle_l,ankle_r"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.iter().all(|r| r.len() == 26 && (r[1] == "L" || r[1] == "R")));
    // The paper's point feet: heel and toe at the ankle (foot_*), the ankle never turning.
    for r in &rows {
        assert_eq!((r[16], r[17], r[18], r[19]), (r[6], r[7], r[6], r[7]), "left foot");
        assert_eq!((r[20], r[21], r[22], r[23]), (r[10], r[11], r[10], r[11]), "right foot");
        assert_eq!((r[24], r[25]), ("0.000000", "0.000000"));
    }
    let t_end: f64 = rows.last().unwrap()[0].parse().unwrap();
    assert!(rows.len() as f64 >= 60.0 * t_end, "{} frames over {t_end} s", rows.len());
    // BVH from the command: 30 frames a second over the replay, a skeleton named as tools expect.
    let bvh = tmp("walk.bvh");
    assert!(sanwalk(&["replay", &code, "--seconds", "3", "--bvh", bvh.to_str().unwrap(), "--fps", "30"])
        .status
        .success());
    let text = std::fs::read_to_string(&bvh).unwrap();
    assert!(text.starts_with("HIERARCHY\nROOT Hips\n"));
    for joint in ["LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg", "RightFoot"] {
        assert!(text.contains(&format!("JOINT {joint}\n")), "{joint}");
    }
    let frames: usize = text.lines().find_map(|l| l.strip_prefix("Frames: ")).unwrap().parse().unwrap();
    assert_eq!(text.lines().skip_while(|l| !l.starts_with("Frame Time")).count() - 1, frames);
    assert!(text.contains("Frame Time: 0.03333333"));
    let hip_y: f64 = rows[0][3].parse().unwrap();
    assert!((0.6..0.9).contains(&hip_y), "y is height above the ground: {hip_y}");
}

#[test]
fn a_damaged_code_is_a_clear_error() {
    let r = sanwalk(&["replay", "AwAApLxfpr1LEKcVTIEQ3myydsNc2lJfje1kciH5"]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains("wrong length"), "{err}");
    let r = sanwalk(&["evolve", "--step", "5"]);
    assert!(String::from_utf8_lossy(&r.stderr).contains("out of range"));
    let r = sanwalk(&["evolve", "--pop", "10"]);
    assert!(String::from_utf8_lossy(&r.stderr).contains("--step"));
}

#[test]
fn paper_json_has_a_row_per_step_length() {
    let r = sanwalk(&["paper", "--pop", "12", "--gens", "2", "--seed", "1", "--json"]);
    assert!(r.status.success());
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&r.stdout).unwrap();
    let targets: Vec<f64> = rows.iter().map(|r| r["target"].as_f64().unwrap()).collect();
    assert_eq!(targets, [0.3, 0.4, 0.5, 0.6, 0.7]);
    for row in &rows {
        for key in ["target", "step_length", "distance", "steps", "walked", "generations_to_walk", "code"] {
            assert!(row.get(key).is_some(), "{key} missing in {row}");
        }
    }
}

#[test]
fn bench_names_the_machine_and_reports_rates() {
    let r = sanwalk(&["bench", "--json", "--threads", "1"]);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert!(!v["machine"].as_str().unwrap().is_empty());
    assert!(v["runs"][0]["steps_per_s"].as_f64().unwrap() > 0.0);
}

/// The walking set in the repo, as `sanwalk bench --set walking` embeds it.
const WALKING_SET: &str = include_str!("../../../web/bench/walking-set.txt");

#[test]
fn bench_on_the_walking_set_evaluates_every_genome_and_each_walks_the_whole_trial() {
    let codes = WALKING_SET.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#')).count();
    assert!(codes >= 500, "{codes} genomes in the walking set");
    let r = sanwalk(&["bench", "--json", "--threads", "1", "--set", "walking"]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(v["genomes"].as_u64().unwrap() as usize, codes);
    assert!(v["genome_set"].as_str().unwrap().starts_with("the walking set"));
    // The set's claim (its header): every genome runs the full 10 s trial, 2400 steps.
    assert_eq!(v["runs"][0]["mean_simulated_s"].as_f64().unwrap(), 10.0);
}

#[test]
fn bench_reads_a_set_from_a_file_and_names_a_bad_line() {
    let first = WALKING_SET.lines().find(|l| !l.starts_with('#')).unwrap();
    let file = tmp("set.txt");
    std::fs::write(&file, format!("# two genomes\n{first}\n\n{first}\n")).unwrap();
    let r = sanwalk(&["bench", "--json", "--threads", "1", "--set", file.to_str().unwrap()]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(v["genomes"], 2);
    std::fs::write(&file, format!("{first}\nnot-a-code\n")).unwrap();
    let bad = sanwalk(&["bench", "--set", file.to_str().unwrap()]);
    assert!(!bad.status.success());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("line 2"), "{err}");
}

#[test]
fn evolve_from_a_genome_starts_with_it() {
    let (v, _) = evolve_best("from.json", "30", "3");
    let (code, fitness) = (v["code"].as_str().unwrap(), v["metrics"]["fitness"].as_f64().unwrap());
    // Another seed's generation 0, with this genome as individual 0: its best is at least it.
    let r = sanwalk(&["evolve", "--step", "0.5", "--pop", "30", "--gens", "1", "--seed", "9", "--from", code]);
    assert!(r.status.success());
    let line = String::from_utf8_lossy(&r.stdout).lines().next().unwrap().to_string();
    let best: f64 = line.split_whitespace().nth(3).unwrap().parse().unwrap();
    assert!(best >= fitness - 1e-5, "{line} vs {fitness}"); // printed to 5 decimals
    let bad = sanwalk(&["evolve", "--step", "0.5", "--from", "nonsense"]);
    assert_eq!(bad.status.code(), Some(2));
}

/// "Breed from these": favourites picked at a generation are part of the run. The same picks
/// give the same run on 1 and 2 threads; the generations up to the pick are the plain run's,
/// the ones bred from it are not.
#[test]
fn picks_are_part_of_the_run() {
    let run = |picks: Option<&str>, threads: &str| {
        let out = tmp(&format!("picks-{}-{threads}.json", picks.is_some()));
        let mut args =
            vec!["evolve", "--step", "0.5", "--pop", "40", "--gens", "6", "--seed", "2", "--threads", threads];
        let out_path = out.to_str().unwrap().to_string();
        args.extend(["--out", &out_path]);
        if let Some(p) = picks {
            args.extend(["--picks", p]);
        }
        let r = sanwalk(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        (deterministic_lines(&r.stdout).into_iter().filter(|l| l.starts_with("generation")).collect::<Vec<_>>(), json)
    };
    let (plain_lines, plain) = run(None, "2");
    let code = plain["code"].as_str().unwrap();
    // The plain run's result, picked twice (two parents that are one walk).
    let picks = format!("2:{code},{code}");
    let (one, one_json) = run(Some(&picks), "1");
    let (two, two_json) = run(Some(&picks), "2");
    assert_eq!(one, two);
    assert_eq!(one_json["code"], two_json["code"]);
    assert_eq!(one[..3], plain_lines[..3], "generations 0-2 are evaluated before the pick breeds");
    assert_ne!(one[3..], plain_lines[3..], "generation 3 on descends from the picks");
    // The usage says how many more, the kernel's number.
    let help = String::from_utf8(sanwalk(&["--help"]).stdout).unwrap();
    assert!(help.contains(&format!("{} more generations", kernel::run::MORE_GENERATIONS)), "{help}");
    // Picks at the last generation (5) go on past the end, for MORE_GENERATIONS more.
    let (more, more_json) = run(Some(&format!("5:{code}")), "2");
    let total = 6 + kernel::run::MORE_GENERATIONS as usize;
    assert_eq!(more.len(), total);
    assert_eq!(more_json["generations_run"], total);
    assert_eq!(more[..6], plain_lines[..], "the asked generations are the plain run's");
    let more = kernel::run::MORE_GENERATIONS;
    // A pick at the end a pick made (gens 2: 1 goes on to 22, 21 to 42) is reached.
    let twice =
        sanwalk(&["evolve", "--step", "0.5", "--pop", "4", "--gens", "2", "--picks", &format!("1:{code};21:{code}")]);
    assert!(twice.status.success(), "{}", String::from_utf8_lossy(&twice.stderr));
    let twice_lines = deterministic_lines(&twice.stdout).into_iter().filter(|l| l.starts_with("generation")).count();
    assert_eq!(twice_lines as u64, 2 + 2 * more);
    // Bad picks are refused before the run starts: no generation is evaluated (no line printed).
    for (picks, says) in [
        ("2:not-a-code".to_string(), "--picks".to_string()),
        (format!("1:{code};0:{code}"), "generations must rise".to_string()),
        (format!("9:{code}"), "--picks at generation 9, but the run ends at generation 1".to_string()),
        (format!("2:{code}"), "--picks at generation 2, but the run ends at generation 1".to_string()),
        (
            format!("1:{code};22:{code}"),
            format!("--picks at generation 22, but the run ends at generation {}", 1 + more),
        ),
        (format!("0:{code};1:{code};{}:{code}", 2 + 2 * more), format!("the run ends at generation {}", 1 + more)),
    ] {
        let bad = sanwalk(&["evolve", "--step", "0.5", "--pop", "4", "--gens", "2", "--picks", &picks]);
        assert_eq!(bad.status.code(), Some(2), "{picks}");
        let stderr = String::from_utf8_lossy(&bad.stderr);
        assert!(stderr.contains(&says), "{picks}: {stderr}");
        assert!(bad.stdout.is_empty(), "{picks}: refused after running: {}", String::from_utf8_lossy(&bad.stdout));
    }
}

/// The committed 0.5 m walk of the paper run (docs/runs): a genome that walks.
fn paper_walk_code() -> String {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/runs/paper-seed1.json")).unwrap();
    let runs: serde_json::Value = serde_json::from_str(&text).unwrap();
    let walk = runs.as_array().unwrap().iter().find(|r| r["target"] == 0.5).expect("a 0.5 m walk");
    walk["code"].as_str().unwrap().to_string()
}

#[test]
fn replay_writes_the_network_frame_by_frame_beside_the_trace() {
    let code = paper_walk_code();
    let (network, trace) = (tmp("network.csv"), tmp("network-trace.csv"));
    let r = sanwalk(&[
        "replay",
        &code,
        "--seconds",
        "4",
        "--network",
        network.to_str().unwrap(),
        "--trace",
        trace.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let csv = std::fs::read_to_string(&network).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), 26);
    assert_eq!(&header[..4], ["t", "stance", "touch_l", "hip_front_l"]);
    assert_eq!(header[25], "knee_target_r");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // One row per trace frame, at the same times and stance.
    let trace_rows: Vec<Vec<String>> = std::fs::read_to_string(&trace)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    assert_eq!(rows.len(), trace_rows.len());
    for (n, t) in rows.iter().zip(&trace_rows) {
        assert_eq!((n[0], n[1]), (t[0].as_str(), t[1].as_str()));
        assert!(n[2..22].iter().all(|b| *b == "0" || *b == "1"));
    }
    // The two touch sensors take turns as the feet do: each is on in some frames, off in others.
    for col in [2, 12] {
        assert!(rows.iter().any(|r| r[col] == "1") && rows.iter().any(|r| r[col] == "0"), "column {}", header[col]);
    }
    let bad = sanwalk(&["replay", &code, "--seconds", "1", "--network", "/nonexistent-dir/x.csv"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("cannot write"));
}

/// `replay --hz N`: the same walk at another physics rate, as a study. At the kernel's own rate
/// it is the plain replay with the rate and the walk rule added; at 1920 Hz it is another
/// simulation of the same walk; a rate out of range is refused.
#[test]
fn replay_at_another_physics_rate_says_the_rate_and_whether_it_walks() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/runs/paper-small-seed1.json"))
        .unwrap();
    let rows: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    let row = rows.iter().find(|r| r["target"] == 0.5).unwrap();
    let code = row["code"].as_str().unwrap();
    let json = |args: &[&str]| -> serde_json::Value {
        let r = sanwalk(&[&["replay", code, "--step", "0.5"][..], args].concat());
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        serde_json::from_slice(&r.stdout).unwrap()
    };
    let plain = json(&[]);
    assert!(plain.get("hz").is_none() && plain.get("walks").is_none(), "the plain replay is as it was");
    let mut own = json(&["--hz", "240"]);
    assert_eq!((own["hz"].as_u64(), own["walks"].as_bool()), (Some(240), Some(row["walked"].as_bool().unwrap())));
    own.as_object_mut().unwrap().retain(|k, _| k != "hz" && k != "walks");
    assert_eq!(own, plain, "at the kernel's own rate, the same replay");
    let fine = json(&["--hz", "1920"]);
    assert_eq!(fine["hz"], 1920);
    assert!(fine["walks"].is_boolean());
    assert_ne!(fine["distance"], plain["distance"], "another rate is another simulation");
    let r = sanwalk(&["replay", code, "--hz", "20"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("--hz 20 is out of range"));
}
