//! The genome's binary codec and the text of its share link [paper 4]: versioned bytes with a
//! CRC, as base64url without padding. Real genes travel as their 16-bit levels, so a genome and
//! its decoded link are the same genome bit for bit.
//!
//! Version 4, the wire and the body with feet's link:
//!   byte 0            version (4)
//!   byte 1            body (`BodyKind`: 0 the paper's, 1 with feet)
//!   bytes 2..44       21 real genes, u16 little-endian each
//!   bytes 44..89      120 weights, 3 bits each (w + 2, in 0..=4), little-endian bit order
//!   bytes 89..99      5 ankle genes, u16 little-endian each
//!   bytes 99..101     CRC-16/CCITT-FALSE of bytes 0..99, big-endian
//! 101 bytes; as base64url without padding, 135 characters.
//! Version 3, the paper's body (what every link made before the body with feet holds, and what
//! a paper's-body genome's link still is, so those links and their text stay as they were):
//!   byte 0 version (3), bytes 1..43 the reals, 43..88 the weights, 88..90 the CRC: 90 bytes,
//!   120 characters.
//! Versions 1 and 2 had version 3's layout, but their genomes walked the model before the
//! compliant swing knee (1), and before the terminal-swing extension and the pelvis balanced by
//! the hips (2): they are refused by name rather than replayed as another walk.

use super::{Genome, ANKLE_COUNT, FREE_WEIGHTS, REAL_COUNT};
use crate::body::BodyKind;
use std::fmt;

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

pub(super) const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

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
