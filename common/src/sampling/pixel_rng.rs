//! One random number generator per pixel (chapter 1).
//!
//! Each pixel's generator is seeded from the scene seed and the pixel's
//! position only, never from the thread that renders it, so an image is
//! bit-identical whatever the number of threads. The generator is PCG32
//! (O'Neill 2014, via `rand_pcg`), whose output stream is fixed by its
//! specification and does not change between crate versions.

use rand::Rng;
use rand_pcg::Pcg32;

/// The random number generator of one pixel.
#[derive(Clone, Debug)]
pub struct PixelRng(Pcg32);

/// SplitMix64's finaliser (Steele, Lea and Flood 2014): scrambles the pixel
/// index and seed so neighbouring pixels get unrelated PCG states.
#[inline]
pub(crate) fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl PixelRng {
    // ANCHOR: pixel_rng
    /// The generator for pixel `(x, y)` of a render seeded with `seed`.
    pub fn for_pixel(seed: u64, x: u32, y: u32) -> Self {
        let pixel = ((y as u64) << 32) | x as u64;
        let state = mix64(seed ^ mix64(pixel));
        let stream = mix64(state.wrapping_add(0x9e37_79b9_7f4a_7c15));
        Self(Pcg32::new(state, stream))
    }
    // ANCHOR_END: pixel_rng

    /// A uniform number in [0, 1): 24 random bits, so every value is an
    /// exactly representable `f32` and 1.0 can never come out.
    pub fn uniform(&mut self) -> f32 {
        (self.0.next_u32() >> 8) as f32 * (1.0 / (1u32 << 24) as f32)
    }

    /// 32 random bits.
    pub fn next_u32(&mut self) -> u32 {
        self.0.next_u32()
    }

    /// 64 random bits: two [`next_u32`](Self::next_u32), the first in the
    /// low half.
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// A uniform integer in `0..bound` (`bound > 0`), without the bias of
    /// `(uniform() * bound) as u32`: Lemire's multiply-and-reject method
    /// ("Fast Random Integer Generation in an Interval", 2019).
    pub fn below(&mut self, bound: u32) -> u32 {
        debug_assert!(bound > 0);
        let mut product = self.0.next_u32() as u64 * bound as u64;
        if (product as u32) < bound {
            // Reject the few low words that would favour some results.
            let threshold = bound.wrapping_neg() % bound;
            while (product as u32) < threshold {
                product = self.0.next_u32() as u64 * bound as u64;
            }
        }
        (product >> 32) as u32
    }
}

/// A seed for one more family of generators, derived from a render's seed:
/// `purpose` names the family (a sample dimension's stream, a fixed
/// pattern, a Sobol scramble), so families never share a stream.
pub(crate) fn derive_seed(seed: u64, purpose: u64) -> u64 {
    mix64(seed ^ mix64(purpose.wrapping_add(0x6a09_e667_f3bc_c909)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_pixel_gives_the_same_stream_and_neighbours_differ() {
        let mut a = PixelRng::for_pixel(7, 10, 20);
        let mut b = PixelRng::for_pixel(7, 10, 20);
        let mut c = PixelRng::for_pixel(7, 11, 20);
        let mut d = PixelRng::for_pixel(8, 10, 20);
        let first: Vec<f32> = (0..8).map(|_| a.uniform()).collect();
        assert_eq!(first, (0..8).map(|_| b.uniform()).collect::<Vec<_>>());
        assert_ne!(first, (0..8).map(|_| c.uniform()).collect::<Vec<_>>());
        assert_ne!(first, (0..8).map(|_| d.uniform()).collect::<Vec<_>>());
    }

    #[test]
    fn below_is_in_range_and_uniform() {
        let mut rng = PixelRng::for_pixel(5, 6, 7);
        let bound = 7;
        let mut counts = [0.0; 7];
        for _ in 0..70_000 {
            let value = rng.below(bound);
            assert!(value < bound);
            counts[value as usize] += 1.0;
        }
        let result = crate::stats::chi_square_test(&counts, &[10_000.0; 7]);
        assert!(result.p_value > 0.01, "{}", result.describe());
        assert_eq!(PixelRng::for_pixel(1, 2, 3).below(1), 0);
    }

    #[test]
    fn values_lie_in_the_unit_interval() {
        let mut rng = PixelRng::for_pixel(0, 0, 0);
        for _ in 0..100_000 {
            let u = rng.uniform();
            assert!((0.0..1.0).contains(&u));
        }
    }

    /// Pins the stream to PCG32's reference definition (`pcg32_srandom_r`
    /// and `pcg32_random_r` of pcg-random.org): if `rand_pcg` or our
    /// seeding ever changed, every snapshot would change, and this test
    /// would say why.
    #[test]
    fn the_stream_matches_the_pcg32_reference() {
        const MULTIPLIER: u64 = 6_364_136_223_846_793_005;
        // Seed 0, pixel 0: state = mix64(0 ^ mix64(0)).
        let seed = mix64(mix64(0));
        let increment = (mix64(seed.wrapping_add(0x9e37_79b9_7f4a_7c15)) << 1) | 1;
        let mut state = increment.wrapping_add(seed);
        state = state.wrapping_mul(MULTIPLIER).wrapping_add(increment);
        let mut rng = PixelRng::for_pixel(0, 0, 0);
        for _ in 0..16 {
            let old = state;
            state = old.wrapping_mul(MULTIPLIER).wrapping_add(increment);
            let output = ((((old >> 18) ^ old) >> 27) as u32).rotate_right((old >> 59) as u32);
            assert_eq!(rng.uniform(), (output >> 8) as f32 / (1u32 << 24) as f32);
        }
    }
}
