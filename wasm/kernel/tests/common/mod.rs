//! What the integration tests share: the committed runs' walks (docs/runs).
use kernel::genome::Genome;

/// The walks of the committed runs whose file name `keep` takes, with their galleries' (the
/// run files of `sanwalk paper --json`): step length asked, genome, in file-name order.
pub fn committed_runs(keep: impl Fn(&str) -> bool) -> Vec<(f64, Genome)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/runs");
    let mut files: Vec<_> = std::fs::read_dir(&dir).expect("docs/runs").map(|e| e.unwrap().path()).collect();
    files.sort();
    let mut out = Vec::new();
    for path in files.iter().filter(|p| keep(&p.file_name().unwrap().to_string_lossy())) {
        let text = std::fs::read_to_string(path).unwrap();
        let mut target = 0.5;
        for line in text.lines() {
            let line = line.trim();
            if let Some(t) = line.strip_prefix("\"target\": ") {
                target = t.trim_end_matches(',').parse().unwrap();
            }
            if let Some(c) = line.strip_prefix("\"code\": \"") {
                out.push((target, Genome::from_code(c.trim_end_matches(['"', ','])).unwrap()));
            }
        }
    }
    out
}
