//! The command line: flags as `--name value` (or bare `--name`) and positional words, and the
//! flags every sub-command reads the same way: the style targets, the body, the operators, the
//! picks and a genome given as a code or a file.

use kernel::ga::Operators;
use kernel::genome::Genome;
use serde_json::Value;

/// Flags as `--name value` (or bare `--name`), plus positional words.
pub(crate) struct Args {
    flags: Vec<(String, Option<String>)>,
    pub(crate) words: Vec<String>,
}

impl Args {
    pub(crate) fn parse(args: &[String]) -> Args {
        let mut flags = Vec::new();
        let mut words = Vec::new();
        let mut i = 0;
        while i < args.len() {
            if let Some(name) = args[i].strip_prefix("--") {
                let value = args.get(i + 1).filter(|v| !v.starts_with("--")).cloned();
                if value.is_some() {
                    i += 1;
                }
                flags.push((name.to_string(), value));
            } else {
                words.push(args[i].clone());
            }
            i += 1;
        }
        Args { flags, words }
    }

    pub(crate) fn has(&self, name: &str) -> bool {
        self.flags.iter().any(|(n, _)| n == name)
    }

    pub(crate) fn text(&self, name: &str) -> Option<&str> {
        self.flags.iter().find(|(n, _)| n == name).and_then(|(_, v)| v.as_deref())
    }

    pub(crate) fn number<T: std::str::FromStr>(&self, name: &str, default: T) -> Result<T, String> {
        match self.text(name) {
            None if self.has(name) => Err(format!("--{name} needs a value")),
            None => Ok(default),
            Some(v) => v.parse().map_err(|_| format!("--{name}: '{v}' is not a valid number")),
        }
    }

    pub(crate) fn in_range<T: std::str::FromStr + PartialOrd + std::fmt::Display + Copy>(
        &self,
        name: &str,
        default: T,
        lo: T,
        hi: T,
    ) -> Result<T, String> {
        let v = self.number(name, default)?;
        if v < lo || v > hi {
            return Err(format!("--{name} {v} is out of range ({lo} to {hi})"));
        }
        Ok(v)
    }

    pub(crate) fn threads(&self) -> Result<usize, String> {
        let all = std::thread::available_parallelism().map_or(1, |n| n.get());
        self.in_range("threads", all, 1, 256)
    }
}

/// `--cadence N` and `--knee-lift DEG`: the style targets beside the step length.
pub(crate) fn style(a: &Args) -> Result<kernel::eval::Style, String> {
    let optional = |name: &str| -> Result<Option<f64>, String> {
        if a.has(name) {
            Ok(Some(a.number(name, 0.0)?))
        } else {
            Ok(None)
        }
    };
    let s = kernel::eval::Style { cadence: optional("cadence")?, knee_lift: optional("knee-lift")? };
    match s.check() {
        Some(e) => Err(e),
        None => Ok(s),
    }
}

/// `--body paper|feet`: the paper's body (point feet, one foot down at a time; the default) or
/// the body with feet and ankles.
pub(crate) fn body(a: &Args) -> Result<kernel::BodyKind, String> {
    match a.text("body") {
        None if a.has("body") => Err("--body needs paper or feet".into()),
        None => Ok(kernel::BodyKind::Paper),
        Some(name) => kernel::BodyKind::from_name(name)
            .ok_or(format!("--body {name}: the bodies are paper (point feet, one foot down at a time) and feet")),
    }
}

pub(crate) fn operators(a: &Args) -> Result<Operators, String> {
    Ok(Operators { archive_share: a.in_range("archive", 0.0, 0.0, 0.5)?, ..Operators::default() })
}

/// `--picks "K:CODE,CODE;K2:CODE"`: at generation K the favourites (1-4 genome codes) become the
/// parents of generation K + 1.
pub(crate) fn picks(a: &Args) -> Result<Vec<(u64, Vec<Genome>)>, String> {
    let Some(text) = a.text("picks") else {
        return if a.has("picks") { Err("--picks needs a value, e.g. 12:CODE,CODE".into()) } else { Ok(Vec::new()) };
    };
    text.split(';')
        .filter(|group| !group.trim().is_empty())
        .map(|group| {
            let (k, codes) = group.split_once(':').ok_or(format!("--picks: '{group}' is not GENERATION:CODE,CODE"))?;
            let k: u64 = k.trim().parse().map_err(|_| format!("--picks: '{k}' is not a generation"))?;
            let genomes = codes
                .split(',')
                .map(|c| Genome::from_code(c.trim()).map_err(|e| format!("--picks: {e}")))
                .collect::<Result<Vec<_>, _>>()?;
            Ok((k, genomes))
        })
        .collect::<Result<Vec<_>, String>>()
        .and_then(|picks| match picks.windows(2).find(|w| w[1].0 <= w[0].0) {
            Some(w) => Err(format!("--picks: generation {} after {}; generations must rise", w[1].0, w[0].0)),
            None => Ok(picks),
        })
}

/// A genome from a code, or from a JSON file with a `code` field (what `evolve --out` writes).
pub(crate) fn load_genome(arg: &str) -> Result<Genome, String> {
    if std::path::Path::new(arg).is_file() {
        let text = std::fs::read_to_string(arg).map_err(|e| format!("cannot read {arg}: {e}"))?;
        let code = match serde_json::from_str::<Value>(&text) {
            Ok(v) => v
                .get("code")
                .and_then(Value::as_str)
                .map(str::to_string)
                .ok_or(format!("{arg} has no \"code\" field"))?,
            Err(_) => text.trim().to_string(),
        };
        return Genome::from_code(&code).map_err(|e| format!("{arg}: {e}"));
    }
    Genome::from_code(arg).map_err(|e| e.to_string())
}
