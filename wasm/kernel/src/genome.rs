//! The genome [paper 4]: the real parameters of the controller and the free integer weights
//! of the mirror-symmetric network, with a compact versioned binary codec (the share link).
//!
//! Real parameters are stored as 16-bit levels across documented bounds, so a genome and its
//! decoded link are the same genome bit for bit: nothing is rounded on the way through a URL.

use crate::body::BodyKind;
use crate::rng::SplitMix64;
use std::fmt;

/// Number of free weights: 240 connections halved by mirror symmetry [3.3.1].
pub const FREE_WEIGHTS: usize = 120;

/// One real gene: its name (as the paper and docs call it), bounds and unit.
#[derive(Clone, Copy, Debug)]
pub struct RealGene {
    pub name: &'static str,
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
}

macro_rules! genes {
    ($($id:ident = $name:literal, $min:expr, $max:expr, $unit:literal;)*) => {
        /// Index of each real gene in `Genome::reals`.
        #[allow(non_camel_case_types, clippy::upper_case_acronyms)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        #[repr(usize)]
        pub enum Gene { $($id),* }
        impl Gene {
            /// Every real gene, in storage order.
            pub const ALL: &'static [Gene] = &[$(Gene::$id),*];
        }
        /// Bounds of the real genes, in `Gene` order.
        pub const REAL_GENES: &[RealGene] = &[$(RealGene { name: $name, min: $min, max: $max, unit: $unit }),*];
    };
}

genes! {
    K1 = "k1 (node rise rate)", 1.0, 60.0, "1/s";
    K2 = "k2 (node fall rate)", 1.0, 60.0, "1/s";
    Ks = "ks (swing stiffness)", 20.0, 400.0, "N m/rad";
    Kd = "kd (swing damping)", 1.0, 40.0, "N m s/rad";
    StanceFactor = "stance factor", 1.0, 6.0, "";
    StanceHipFront = "stance hip-front threshold", 0.0, 0.8, "rad";
    StanceHipBack = "stance hip-back threshold", -0.8, 0.0, "rad";
    StanceKneeBack = "stance knee-back threshold", 0.02, 1.2, "rad";
    SwingHipFront = "swing hip-front threshold", 0.0, 0.8, "rad";
    SwingHipBack = "swing hip-back threshold", -0.8, 0.0, "rad";
    SwingKneeBack = "swing knee-back threshold", 0.02, 1.2, "rad";
    StanceHipMin = "stance hip target at -2", -0.8, 0.8, "rad";
    StanceHipMax = "stance hip target at +2", -0.8, 0.8, "rad";
    StanceKneeMin = "stance knee target at -2", 0.0, 1.5, "rad";
    StanceKneeMax = "stance knee target at +2", 0.0, 1.5, "rad";
    SwingHipMin = "swing hip target at -2", -0.8, 1.0, "rad";
    SwingHipMax = "swing hip target at +2", -0.8, 1.0, "rad";
    SwingKneeMin = "swing knee target at -2", 0.0, 1.8, "rad";
    SwingKneeMax = "swing knee target at +2", 0.0, 1.8, "rad";
    SwingAssist = "swing assist", 0.0, 1.0, "of gravity moment";
    StanceAssist = "stance assist", 0.0, 1.0, "of gravity moment";
}

pub const REAL_COUNT: usize = REAL_GENES.len();
const LEVELS: f64 = 65535.0;

/// The ankle's genes, which only the body with feet reads (`BodyKind::Feet`): the stance
/// ankle's controller with a push-off assist in late stance [3.3.3's assists; SIMBICON and
/// Kuo's walking models push off at the trailing ankle], and the swing ankle's target that
/// lifts the toe for clearance.
#[allow(clippy::upper_case_acronyms)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(usize)]
pub enum AnkleGene {
    Stiffness,
    StanceTarget,
    SwingTarget,
    PushOff,
    PushOffHip,
}

/// Bounds of the ankle's genes, in `AnkleGene` order.
pub const ANKLE_GENES: [RealGene; 5] = [
    RealGene { name: "ankle stiffness", min: 10.0, max: 300.0, unit: "N m/rad" },
    RealGene { name: "stance ankle target", min: -0.3, max: 0.3, unit: "rad" },
    RealGene { name: "swing ankle target", min: -0.2, max: 0.4, unit: "rad" },
    RealGene { name: "push-off", min: 0.0, max: 1.0, unit: "of body weight at the toe" },
    RealGene { name: "push-off hip angle", min: -0.6, max: 0.1, unit: "rad" },
];
pub const ANKLE_COUNT: usize = ANKLE_GENES.len();

/// A genome: the body it drives, real genes as 16-bit levels, free weights as integers in
/// -2..=2, and the ankle's genes (read only by the body with feet).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Genome {
    pub body: BodyKind,
    pub reals: [u16; REAL_COUNT],
    pub weights: [i8; FREE_WEIGHTS],
    pub ankle: [u16; ANKLE_COUNT],
}

impl Genome {
    /// The value of real gene `g` within its bounds.
    #[inline]
    pub fn real(&self, g: Gene) -> f64 {
        let spec = &REAL_GENES[g as usize];
        spec.min + (spec.max - spec.min) * (self.reals[g as usize] as f64 / LEVELS)
    }

    /// The value of ankle gene `g` within its bounds.
    #[inline]
    pub fn ankle(&self, g: AnkleGene) -> f64 {
        let spec = &ANKLE_GENES[g as usize];
        spec.min + (spec.max - spec.min) * (self.ankle[g as usize] as f64 / LEVELS)
    }

    /// Set ankle gene `g` to the level nearest `value` (clamped to the bounds).
    pub fn set_ankle(&mut self, g: AnkleGene, value: f64) {
        let spec = &ANKLE_GENES[g as usize];
        let t = ((value - spec.min) / (spec.max - spec.min)).clamp(0.0, 1.0);
        self.ankle[g as usize] = (t * LEVELS + 0.5) as u16;
    }

    /// A uniformly random genome for `body`: the paper's draws first, so the paper's body draws
    /// the same genomes from the same stream as before there were feet; the ankle's after.
    pub fn random_for(body: BodyKind, rng: &mut SplitMix64) -> Genome {
        let mut g = Genome::random(rng);
        g.body = body;
        if body == BodyKind::Feet {
            for a in g.ankle.iter_mut() {
                *a = (rng.next_u64() >> 48) as u16;
            }
        }
        g
    }

    /// Set real gene `g` to the level nearest `value` (clamped to the bounds).
    pub fn set_real(&mut self, g: Gene, value: f64) {
        let spec = &REAL_GENES[g as usize];
        let t = ((value - spec.min) / (spec.max - spec.min)).clamp(0.0, 1.0);
        self.reals[g as usize] = (t * LEVELS + 0.5) as u16;
    }

    /// Every gene at its lower bound, every weight 0, on the paper's body.
    pub fn zero() -> Genome {
        Genome { body: BodyKind::Paper, reals: [0; REAL_COUNT], weights: [0; FREE_WEIGHTS], ankle: [0; ANKLE_COUNT] }
    }

    /// A uniformly random genome from `rng`, on the paper's body.
    pub fn random(rng: &mut SplitMix64) -> Genome {
        let mut g = Genome::zero();
        for r in g.reals.iter_mut() {
            *r = (rng.next_u64() >> 48) as u16;
        }
        for w in g.weights.iter_mut() {
            *w = rng.below(5) as i8 - 2;
        }
        g
    }

    /// Every real at one bound and every weight at -2 or 2 (for sweeps of extreme genomes).
    pub fn extreme(rng: &mut SplitMix64) -> Genome {
        let mut g = Genome::zero();
        for r in g.reals.iter_mut() {
            *r = if rng.chance(0.5) { 0 } else { u16::MAX };
        }
        for w in g.weights.iter_mut() {
            *w = if rng.chance(0.5) { -2 } else { 2 };
        }
        g
    }
}

// ---------------------------------------------------------------------------------------------
// Binary codec. Version 4, the wire and the body with feet's link:
//   byte 0            version (4)
//   byte 1            body (`BodyKind`: 0 the paper's, 1 with feet)
//   bytes 2..44       21 real genes, u16 little-endian each
//   bytes 44..89      120 weights, 3 bits each (w + 2, in 0..=4), little-endian bit order
//   bytes 89..99      5 ankle genes, u16 little-endian each
//   bytes 99..101     CRC-16/CCITT-FALSE of bytes 0..99, big-endian
// 101 bytes; as base64url without padding, 135 characters.
// Version 3, the paper's body (what every link made before the body with feet holds, and what
// a paper's-body genome's link still is, so those links and their text stay as they were):
//   byte 0 version (3), bytes 1..43 the reals, 43..88 the weights, 88..90 the CRC: 90 bytes,
//   120 characters.
// Versions 1 and 2 had version 3's layout, but their genomes walked the model before the
// compliant swing knee (1), and before the terminal-swing extension and the pelvis balanced by
// the hips (2): they are refused by name rather than replayed as another walk.

/// The newest codec version.
pub const CODEC_VERSION: u8 = 4;
/// The paper's body's links.
pub const PAPER_CODEC_VERSION: u8 = 3;

/// Where each part of a genome sits in one codec version.
#[derive(Clone, Copy)]
struct Layout {
    version: u8,
    body_at: Option<usize>,
    reals_at: usize,
    weights_at: usize,
    ankle_at: Option<usize>,
    crc_at: usize,
}

impl Layout {
    const fn v4() -> Layout {
        let reals_at = 2;
        let weights_at = reals_at + 2 * REAL_COUNT;
        let ankle_at = weights_at + (FREE_WEIGHTS * 3).div_ceil(8);
        Layout {
            version: CODEC_VERSION,
            body_at: Some(1),
            reals_at,
            weights_at,
            ankle_at: Some(ankle_at),
            crc_at: ankle_at + 2 * ANKLE_COUNT,
        }
    }

    const fn v3() -> Layout {
        let reals_at = 1;
        let weights_at = reals_at + 2 * REAL_COUNT;
        Layout {
            version: PAPER_CODEC_VERSION,
            body_at: None,
            reals_at,
            weights_at,
            ankle_at: None,
            crc_at: weights_at + (FREE_WEIGHTS * 3).div_ceil(8),
        }
    }

    const fn bytes(&self) -> usize {
        self.crc_at + 2
    }

    const fn chars(&self) -> usize {
        (self.bytes() * 8).div_ceil(6)
    }

    fn of(version: u8) -> Option<Layout> {
        match version {
            CODEC_VERSION => Some(Layout::v4()),
            PAPER_CODEC_VERSION => Some(Layout::v3()),
            _ => None,
        }
    }
}

/// Bytes of one genome on the wire (version 4): populations cross the WASM boundary in it.
pub const GENOME_BYTES: usize = Layout::v4().bytes();
/// Characters of one genome's text form in version 4.
pub const CODE_CHARS: usize = Layout::v4().chars();
/// Bytes and characters of a paper's-body link (version 3).
pub const PAPER_GENOME_BYTES: usize = Layout::v3().bytes();
pub const PAPER_CODE_CHARS: usize = Layout::v3().chars();

/// Why bytes or text are not a genome. Every malformed input ends here, never in a panic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DecodeError {
    Empty,
    /// `unit` is "characters" for the text form, "bytes" for the binary one.
    Length {
        got: usize,
        want: usize,
        unit: &'static str,
    },
    Character {
        at: usize,
    },
    Padding,
    Version {
        got: u8,
    },
    Checksum,
    Weight {
        index: usize,
        level: u8,
    },
    Body {
        got: u8,
    },
}

impl fmt::Display for DecodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DecodeError::Empty => write!(f, "the gait code is empty"),
            DecodeError::Length { got, want, unit } => write!(
                f,
                "the gait code has the wrong length ({got} {unit} instead of {want}): it was probably cut off or has extra text"
            ),
            DecodeError::Character { at } => write!(
                f,
                "the gait code has a character that cannot be in it (position {})",
                at + 1
            ),
            DecodeError::Padding => write!(f, "the gait code's last character is damaged"),
            DecodeError::Version { got } => write!(
                f,
                "the gait code is from another version of sanwalk (format {got}; this one reads formats {PAPER_CODEC_VERSION} and {CODEC_VERSION})"
            ),
            DecodeError::Checksum => {
                write!(f, "the gait code is damaged (its checksum does not match)")
            }
            DecodeError::Weight { index, level } => write!(
                f,
                "the gait code is damaged (weight {index} has the impossible value {level})"
            ),
            DecodeError::Body { got } => write!(f, "the gait code is damaged (it names body {got}, which sanwalk does not have)"),
        }
    }
}

impl std::error::Error for DecodeError {}

/// CRC-16/CCITT-FALSE: polynomial 0x1021, initial 0xFFFF. Detects every single- and
/// double-bit error and every odd number of flipped bits in a code this short.
pub fn crc16(bytes: &[u8]) -> u16 {
    let mut crc: u16 = 0xFFFF;
    for &b in bytes {
        crc ^= (b as u16) << 8;
        for _ in 0..8 {
            crc = if crc & 0x8000 != 0 { (crc << 1) ^ 0x1021 } else { crc << 1 };
        }
    }
    crc
}

impl Genome {
    /// The genome's bytes on the wire (codec version 4).
    pub fn to_bytes(&self) -> [u8; GENOME_BYTES] {
        let mut out = [0u8; GENOME_BYTES];
        self.write_bytes(&mut out);
        out
    }

    /// Write the genome's wire bytes into `out` (exactly `GENOME_BYTES` long).
    pub fn write_bytes(&self, out: &mut [u8]) {
        self.write_layout(Layout::v4(), out);
    }

    /// The bytes of the genome's link: version 3 for the paper's body (as every such link was
    /// made), version 4 with feet.
    pub fn link_bytes(&self) -> Vec<u8> {
        let layout = if self.body == BodyKind::Paper { Layout::v3() } else { Layout::v4() };
        let mut out = vec![0u8; layout.bytes()];
        self.write_layout(layout, &mut out);
        out
    }

    fn write_layout(&self, layout: Layout, out: &mut [u8]) {
        assert_eq!(out.len(), layout.bytes());
        out.fill(0);
        out[0] = layout.version;
        if let Some(at) = layout.body_at {
            out[at] = self.body as u8;
        }
        for (i, r) in self.reals.iter().enumerate() {
            out[layout.reals_at + 2 * i..layout.reals_at + 2 * i + 2].copy_from_slice(&r.to_le_bytes());
        }
        for (i, &w) in self.weights.iter().enumerate() {
            let level = (w + 2) as u32;
            let bit = i * 3;
            let word = (level << (bit % 8)) as u16;
            out[layout.weights_at + bit / 8] |= word as u8;
            if bit % 8 > 5 {
                out[layout.weights_at + bit / 8 + 1] |= (word >> 8) as u8;
            }
        }
        if let Some(at) = layout.ankle_at {
            for (i, a) in self.ankle.iter().enumerate() {
                out[at + 2 * i..at + 2 * i + 2].copy_from_slice(&a.to_le_bytes());
            }
        }
        let crc = crc16(&out[..layout.crc_at]);
        out[layout.crc_at..].copy_from_slice(&crc.to_be_bytes());
    }

    /// Decode bytes of either version; any damage gives an error.
    pub fn from_bytes(bytes: &[u8]) -> Result<Genome, DecodeError> {
        if bytes.is_empty() {
            return Err(DecodeError::Empty);
        }
        // Version first: a code from another version may legitimately have another length.
        let layout = Layout::of(bytes[0]).ok_or(DecodeError::Version { got: bytes[0] })?;
        if bytes.len() != layout.bytes() {
            return Err(DecodeError::Length { got: bytes.len(), want: layout.bytes(), unit: "bytes" });
        }
        let crc = u16::from_be_bytes([bytes[layout.crc_at], bytes[layout.crc_at + 1]]);
        if crc16(&bytes[..layout.crc_at]) != crc {
            return Err(DecodeError::Checksum);
        }
        let mut g = Genome::zero();
        if let Some(at) = layout.body_at {
            g.body = BodyKind::from_code(bytes[at] as u32).ok_or(DecodeError::Body { got: bytes[at] })?;
        }
        for (i, r) in g.reals.iter_mut().enumerate() {
            *r = u16::from_le_bytes([bytes[layout.reals_at + 2 * i], bytes[layout.reals_at + 2 * i + 1]]);
        }
        for (i, w) in g.weights.iter_mut().enumerate() {
            let bit = i * 3;
            let lo = bytes[layout.weights_at + bit / 8] as u16;
            let hi = if bit % 8 > 5 { bytes[layout.weights_at + bit / 8 + 1] as u16 } else { 0 };
            let level = (((hi << 8) | lo) >> (bit % 8)) as u8 & 0b111;
            if level > 4 {
                return Err(DecodeError::Weight { index: i, level });
            }
            *w = level as i8 - 2;
        }
        if let Some(at) = layout.ankle_at {
            for (i, a) in g.ankle.iter_mut().enumerate() {
                *a = u16::from_le_bytes([bytes[at + 2 * i], bytes[at + 2 * i + 1]]);
            }
        }
        Ok(g)
    }

    /// The text form (the link's): base64url without padding.
    pub fn to_code(&self) -> String {
        base64url_encode(&self.link_bytes())
    }

    /// Parse the text form; surrounding white space is forgiven, nothing else.
    pub fn from_code(code: &str) -> Result<Genome, DecodeError> {
        let code = code.trim();
        if code.is_empty() {
            return Err(DecodeError::Empty);
        }
        // The text's own length, in characters, once the version (its first byte, in its first
        // four characters) says which length it needs.
        let version = code.get(..4).and_then(|head| base64url_decode(head).ok()).and_then(|b| b.first().copied());
        if let Some(layout) = version.and_then(Layout::of) {
            if code.len() != layout.chars() {
                return Err(DecodeError::Length { got: code.len(), want: layout.chars(), unit: "characters" });
            }
        }
        Genome::from_bytes(&base64url_decode(code)?)
    }
}

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

pub fn base64url_encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
        let n = ((b[0] as u32) << 16) | ((b[1] as u32) << 8) | b[2] as u32;
        let chars = chunk.len() + 1;
        for k in 0..chars {
            out.push(ALPHABET[(n >> (18 - 6 * k)) as usize & 63] as char);
        }
    }
    out
}

/// Strict base64url decoding: no padding, no foreign characters, no stray trailing bits.
pub fn base64url_decode(text: &str) -> Result<Vec<u8>, DecodeError> {
    let text = text.as_bytes();
    if text.len() % 4 == 1 {
        return Err(DecodeError::Length { got: text.len(), want: CODE_CHARS, unit: "characters" });
    }
    let mut out = Vec::with_capacity(text.len() * 3 / 4);
    for (c, chunk) in text.chunks(4).enumerate() {
        let mut n: u32 = 0;
        for (k, &ch) in chunk.iter().enumerate() {
            let v = match ch {
                b'A'..=b'Z' => ch - b'A',
                b'a'..=b'z' => ch - b'a' + 26,
                b'0'..=b'9' => ch - b'0' + 52,
                b'-' => 62,
                b'_' => 63,
                _ => return Err(DecodeError::Character { at: c * 4 + k }),
            };
            n |= (v as u32) << (18 - 6 * k);
        }
        let bytes = chunk.len() - 1;
        let keep = 24 - 8 * bytes as u32;
        if n & ((1u32 << keep) - 1) != 0 && chunk.len() < 4 {
            return Err(DecodeError::Padding);
        }
        for k in 0..bytes {
            out.push((n >> (16 - 8 * k)) as u8);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn random_genomes(n: usize, seed: u64) -> Vec<Genome> {
        (0..n).map(|i| Genome::random(&mut SplitMix64::stream(seed, 0, i as u64))).collect()
    }

    /// Genomes of both bodies, alternating.
    fn both_bodies(n: usize, seed: u64) -> Vec<Genome> {
        (0..n)
            .map(|i| {
                let body = BodyKind::ALL[i % 2];
                Genome::random_for(body, &mut SplitMix64::stream(seed, 0, i as u64))
            })
            .collect()
    }

    #[test]
    fn a_genome_is_small_enough_for_a_link() {
        assert_eq!((PAPER_GENOME_BYTES, PAPER_CODE_CHARS), (90, 120));
        assert_eq!((GENOME_BYTES, CODE_CHARS), (101, 135));
        let [paper, feet] = [0, 1].map(|i| both_bodies(2, 1)[i].clone());
        assert_eq!(paper.to_code().len(), PAPER_CODE_CHARS);
        assert_eq!(feet.to_code().len(), CODE_CHARS);
    }

    #[test]
    fn round_trip_over_ten_thousand_random_genomes() {
        for g in both_bodies(10_000, 7) {
            let code = g.to_code();
            assert_eq!(Genome::from_code(&code).unwrap(), g);
            assert_eq!(Genome::from_bytes(&g.to_bytes()).unwrap(), g);
            assert_eq!(Genome::from_bytes(&g.link_bytes()).unwrap(), g);
        }
        // And the extremes, where weights are all ±2 and reals at their bounds.
        let mut rng = SplitMix64::new(3);
        for _ in 0..1000 {
            let g = Genome::extreme(&mut rng);
            assert_eq!(Genome::from_code(&g.to_code()).unwrap(), g);
        }
    }

    /// A link made before the body with feet (format 3) is the paper's body's genome, and
    /// writing that genome's link again gives the same text: old links replay as they were.
    #[test]
    fn a_link_made_before_the_feet_replays_as_the_papers_body() {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/runs/paper-seed1.json"))
            .expect("the committed paper run");
        let mut seen = 0;
        for (at, _) in text.match_indices("\"code\": \"") {
            let code = &text[at + 9..at + 9 + PAPER_CODE_CHARS];
            let g = Genome::from_code(code).unwrap();
            assert_eq!(g.body, BodyKind::Paper);
            assert_eq!(g.to_code(), code);
            seen += 1;
        }
        assert!(seen >= 5, "{seen}");
        // The paper's body draws its genomes from the same stream as before there were feet.
        let mut a = SplitMix64::new(8);
        let mut b = SplitMix64::new(8);
        let (paper, feet) = (Genome::random(&mut a), Genome::random_for(BodyKind::Feet, &mut b));
        assert_eq!((paper.reals, paper.weights), (feet.reals, feet.weights));
        assert_eq!(paper.ankle, [0; ANKLE_COUNT]);
    }

    #[test]
    fn real_genes_stay_in_bounds_and_set_real_is_nearest() {
        let mut g = both_bodies(2, 2)[1].clone();
        for (i, spec) in REAL_GENES.iter().enumerate() {
            let gene = Gene::ALL[i];
            let v = g.real(gene);
            assert!(v >= spec.min && v <= spec.max, "{} = {v}", spec.name);
            g.set_real(gene, spec.max + 10.0);
            assert_eq!(g.real(gene), spec.max);
            g.set_real(gene, spec.min - 10.0);
            assert_eq!(g.real(gene), spec.min);
        }
        for (i, gene) in [
            AnkleGene::Stiffness,
            AnkleGene::StanceTarget,
            AnkleGene::SwingTarget,
            AnkleGene::PushOff,
            AnkleGene::PushOffHip,
        ]
        .into_iter()
        .enumerate()
        {
            let spec = &ANKLE_GENES[i];
            let v = g.ankle(gene);
            assert!(v >= spec.min && v <= spec.max, "{} = {v}", spec.name);
            g.set_ankle(gene, spec.max + 10.0);
            assert!((g.ankle(gene) - spec.max).abs() < 1e-12);
        }
    }

    /// Damaged inputs of every kind, in both formats: each must give an error, never a panic
    /// and never a genome.
    #[test]
    fn damaged_codes_are_errors_never_panics() {
        let genomes = both_bodies(500, 11);
        let mut rng = SplitMix64::new(99);
        let mut cases = 0;
        for g in &genomes {
            for bytes in [g.to_bytes().to_vec(), g.link_bytes()] {
                let len = bytes.len();
                // Truncated and extended.
                for cut in [0, 1, len / 2, len - 1] {
                    assert!(Genome::from_bytes(&bytes[..cut]).is_err());
                    cases += 1;
                }
                let mut longer = bytes.clone();
                longer.push(rng.next_u64() as u8);
                assert!(Genome::from_bytes(&longer).is_err());
                // Every single bit flipped, one at a time, is caught.
                for bit in 0..len * 8 {
                    let mut b = bytes.clone();
                    b[bit / 8] ^= 1 << (bit % 8);
                    assert!(Genome::from_bytes(&b).is_err(), "bit {bit} of {len} flipped went unnoticed");
                    cases += 1;
                }
                // Wrong version.
                let mut b = bytes.clone();
                b[0] = loop {
                    let v = rng.next_u64() as u8;
                    if v != CODEC_VERSION && v != PAPER_CODEC_VERSION {
                        break v;
                    }
                };
                assert!(matches!(Genome::from_bytes(&b), Err(DecodeError::Version { .. })));
                cases += 2;
            }
            let code = g.to_code();
            let chars = code.len();
            let cut = 1 + rng.below(chars as u32 - 1) as usize;
            assert!(Genome::from_code(&code[..cut]).is_err(), "cut at {cut}");
            assert!(Genome::from_code(&format!("{code}A")).is_err());
            assert!(Genome::from_code(&format!("{code}AAAA")).is_err());
            // A flipped character in the text.
            let at = rng.below(chars as u32) as usize;
            let mut text: Vec<u8> = code.clone().into_bytes();
            text[at] = if text[at] == b'A' { b'B' } else { b'A' };
            assert!(Genome::from_code(std::str::from_utf8(&text).unwrap()).is_err());
            cases += 4;
        }
        // A body sanwalk does not have, with its checksum made right.
        let mut b = both_bodies(2, 4)[1].to_bytes();
        b[1] = 7;
        let crc = crc16(&b[..GENOME_BYTES - 2]);
        b[GENOME_BYTES - 2..].copy_from_slice(&crc.to_be_bytes());
        assert_eq!(Genome::from_bytes(&b), Err(DecodeError::Body { got: 7 }));
        // Random bytes and random text of random lengths.
        for _ in 0..20_000 {
            let n = rng.below(200) as usize;
            let bytes: Vec<u8> = (0..n).map(|_| rng.next_u64() as u8).collect();
            assert!(Genome::from_bytes(&bytes).is_err());
            let text: String = (0..n).map(|_| (32 + rng.below(95) as u8) as char).collect();
            assert!(Genome::from_code(&text).is_err());
            for chars in [PAPER_CODE_CHARS, CODE_CHARS] {
                let b64: String = (0..chars).map(|_| ALPHABET[rng.below(64) as usize] as char).collect();
                assert!(Genome::from_code(&b64).is_err());
            }
            cases += 4;
        }
        // Non-ASCII text must not panic on char boundaries.
        assert!(Genome::from_code("ü".repeat(60).as_str()).is_err());
        assert!(Genome::from_code(&"A".repeat(5_000_000)).is_err());
        assert!(cases > 10_000, "{cases}");
    }

    #[test]
    fn messages_say_what_is_wrong() {
        let g = &random_genomes(1, 5)[0];
        let code = g.to_code();
        let short = Genome::from_code(&code[..60]).unwrap_err().to_string();
        assert!(short.contains("wrong length (60 characters instead of 120)"), "{short}");
        let odd = Genome::from_code(&code[..101]).unwrap_err().to_string();
        assert!(odd.contains("101 characters instead of 120"), "{odd}");
        let long = Genome::from_code(&format!("{code}AAAA")).unwrap_err().to_string();
        assert!(long.contains("124 characters instead of 120"), "{long}");
        let bytes = Genome::from_bytes(&g.to_bytes()[..50]).unwrap_err().to_string();
        assert!(bytes.contains("50 bytes instead of 101"), "{bytes}");
        let feet = Genome::random_for(BodyKind::Feet, &mut SplitMix64::new(5)).to_code();
        let cut = Genome::from_code(&feet[..130]).unwrap_err().to_string();
        assert!(cut.contains("130 characters instead of 135"), "{cut}");
        let bad = Genome::from_code(&format!("{}*{}", &code[..10], &code[11..])).unwrap_err();
        assert_eq!(bad, DecodeError::Character { at: 10 });
        let mut b = g.to_bytes();
        b[0] = 9;
        let other = Genome::from_bytes(&b).unwrap_err().to_string();
        assert!(other.contains("another version") && other.contains("formats 3 and 4"), "{other}");
    }

    #[test]
    fn base64url_matches_rfc4648_vectors() {
        // RFC 4648 section 10 test vectors, without padding.
        let cases = [
            ("", ""),
            ("f", "Zg"),
            ("fo", "Zm8"),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg"),
            ("fooba", "Zm9vYmE"),
            ("foobar", "Zm9vYmFy"),
        ];
        for (plain, coded) in cases {
            assert_eq!(base64url_encode(plain.as_bytes()), coded);
            assert_eq!(base64url_decode(coded).unwrap(), plain.as_bytes());
        }
        assert_eq!(base64url_encode(&[0xfb, 0xff]), "-_8");
        assert!(base64url_decode("Zh").is_err(), "stray bits are rejected");
    }

    #[test]
    fn crc16_matches_its_check_value() {
        assert_eq!(crc16(b"123456789"), 0x29B1);
    }
}
