//! Seeded randomness, named by algorithm: SplitMix64 (Steele, Lea & Flood 2014).
//! Every individual's stream is derived from (seed, generation, index) alone, so which worker
//! or thread evaluates or breeds it cannot change a run.

const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output finaliser, also used to hash stream coordinates.
#[inline]
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The stream of one individual: (run seed, generation, index in the population).
    pub fn stream(seed: u64, generation: u64, index: u64) -> Self {
        let h = mix(mix(mix(seed ^ GOLDEN).wrapping_add(generation) ^ GOLDEN).wrapping_add(index));
        SplitMix64::new(h)
    }

    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(GOLDEN);
        mix(self.state)
    }

    /// Uniform in [0, 1) with 53 random bits.
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform integer in 0..n (n > 0), by Lemire's multiply-shift (bias < 2^-32 for small n).
    #[inline]
    pub fn below(&mut self, n: u32) -> u32 {
        (((self.next_u64() >> 32) * n as u64) >> 32) as u32
    }

    /// Bernoulli trial with probability p.
    #[inline]
    pub fn chance(&mut self, p: f64) -> bool {
        self.next_f64() < p
    }

    /// Approximately normal (mean 0, sd 1): Irwin–Hall sum of four uniforms, rescaled.
    /// Pure arithmetic, so it needs no transcendental functions to stay bit-identical.
    #[inline]
    pub fn normalish(&mut self) -> f64 {
        let s = self.next_f64() + self.next_f64() + self.next_f64() + self.next_f64();
        (s - 2.0) * 1.732_050_807_568_877_2 // sqrt(12/4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_reference_vector() {
        // First outputs of SplitMix64 seeded with 1234567 (reference implementation by Vigna).
        let mut r = SplitMix64::new(1234567);
        assert_eq!(r.next_u64(), 6457827717110365317);
        assert_eq!(r.next_u64(), 3203168211198807973);
        assert_eq!(r.next_u64(), 9817491932198370423);
    }

    #[test]
    fn streams_differ_by_each_coordinate() {
        let a = SplitMix64::stream(1, 2, 3).next_u64();
        assert_ne!(a, SplitMix64::stream(2, 2, 3).next_u64());
        assert_ne!(a, SplitMix64::stream(1, 3, 3).next_u64());
        assert_ne!(a, SplitMix64::stream(1, 2, 4).next_u64());
        assert_eq!(a, SplitMix64::stream(1, 2, 3).next_u64());
    }

    #[test]
    fn uniform_and_below_stay_in_range() {
        let mut r = SplitMix64::new(9);
        let mut counts = [0u32; 5];
        for _ in 0..50_000 {
            let x = r.next_f64();
            assert!((0.0..1.0).contains(&x));
            counts[r.below(5) as usize] += 1;
        }
        for c in counts {
            assert!((9_000..11_000).contains(&c), "skewed: {counts:?}");
        }
    }
}
