//! Tests of the genome and its codec: round trips, old links, damaged codes, the base64url
//! and CRC vectors.

use super::codec::ALPHABET;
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
