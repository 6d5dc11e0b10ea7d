//! The genome [paper 4]: the real parameters of the controller and the free integer weights
//! of the mirror-symmetric network, and the body it drives. Its binary codec and the link's
//! text are `genome/codec.rs`.
//!
//! Real parameters are stored as 16-bit levels across documented bounds, so a genome and its
//! decoded link are the same genome bit for bit: nothing is rounded on the way through a URL.

use crate::body::BodyKind;
use crate::rng::SplitMix64;

mod codec;

pub use codec::{
    base64url_decode, base64url_encode, crc16, DecodeError, CODEC_VERSION, CODE_CHARS, GENOME_BYTES,
    PAPER_CODEC_VERSION, PAPER_CODE_CHARS, PAPER_GENOME_BYTES,
};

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

#[cfg(test)]
mod tests;
