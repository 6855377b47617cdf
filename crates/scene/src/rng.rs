//! A small, fast, reproducible random number generator (SplitMix64, Steele et al. 2014) shared by
//! every stage, so that jittered lattices, emitters and the renderer's sampler give the same numbers
//! on every machine and for every thread count. Streams are derived from a seed and a key (a pixel,
//! a particle), never from shared state.

/// SplitMix64: 64 bits of state, passes BigCrush, trivially seekable by key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rng {
    state: u64,
}

impl Rng {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Rng { state: seed }
    }

    /// An independent stream for `key` under `seed` (e.g. one per pixel or per particle).
    pub fn stream(seed: u64, key: u64) -> Self {
        let mut r = Rng::new(seed ^ mix(key.wrapping_add(0x9E37_79B9_7F4A_7C15)));
        r.next_u64();
        r
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.state)
    }

    /// Uniform in [0, 1) with 24 bits of precision.
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
    }

    /// Uniform in [lo, hi).
    pub fn range_f32(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next_f32()
    }
}

/// The SplitMix64 finaliser: a bijective 64-bit hash.
pub fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_reference_splitmix64() {
        // The first outputs of Vigna's reference splitmix64.c for seed 1234567 (the values other
        // implementations test against, e.g. rand_xoshiro's SplitMix64).
        let mut r = Rng::new(1234567);
        let got: Vec<u64> = (0..5).map(|_| r.next_u64()).collect();
        assert_eq!(
            got,
            [
                6457827717110365317,
                3203168211198807973,
                9817491932198370423,
                4593380528125082431,
                16408922859458223821
            ]
        );
    }

    #[test]
    fn floats_are_uniform_and_neighbouring_streams_uncorrelated() {
        // χ² over 16 equal bins of 160 000 draws: 15 degrees of freedom, 99.9 % quantile 37.7.
        let mut r = Rng::stream(1, 2);
        let n = 160_000;
        let mut bins = [0u32; 16];
        for _ in 0..n {
            bins[(r.next_f32() * 16.0) as usize] += 1;
        }
        let expected = n as f64 / 16.0;
        let chi2: f64 = bins
            .iter()
            .map(|&b| (b as f64 - expected).powi(2) / expected)
            .sum();
        assert!(chi2 < 37.7, "chi² {chi2} over {bins:?}");
        // Streams of neighbouring keys (adjacent pixels) are uncorrelated: the mean product of
        // their draws is 1/4 within 4 standard errors (σ of a product ≈ 0.18, over 40 000 keys).
        let keys = 40_000u64;
        let mean_product: f64 = (0..keys)
            .map(|k| {
                let a = Rng::stream(9, k).next_f32() as f64;
                let b = Rng::stream(9, k + 1).next_f32() as f64;
                a * b
            })
            .sum::<f64>()
            / keys as f64;
        assert!(
            (mean_product - 0.25).abs() < 4.0 * 0.18 / (keys as f64).sqrt(),
            "mean product {mean_product}"
        );
        // Different seeds and keys start different streams.
        assert_ne!(Rng::stream(1, 2).next_u64(), Rng::stream(1, 3).next_u64());
        assert_ne!(Rng::stream(1, 2).next_u64(), Rng::stream(2, 2).next_u64());
    }

    #[test]
    fn unit_interval_is_half_open() {
        let mut r = Rng::new(0);
        for _ in 0..10_000 {
            let x = r.next_f32();
            assert!((0.0..1.0).contains(&x));
        }
    }
}
