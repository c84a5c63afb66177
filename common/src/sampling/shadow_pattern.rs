//! The light samples of one shadow test, as the 2005 project took them
//! (chapter 2).
//!
//! The 2005 project (Guoning Chen, *A Practice of Distribution Ray
//! Tracing*, CS551 term project, Oregon State University, 2005) casts 16 shadow rays from every visible point towards a
//! rectangular light, one through each cell of a `4 × 4` grid on the light,
//! and compares two ways of jittering them: a fresh jitter for every shadow
//! test, and one jitter, fixed for the whole render, reused by every shadow
//! test. The second turns noise into a visible pattern of `k²` overlapping
//! hard shadows; the first turns it back into noise. (The course's own
//! chapter 2 instead takes one light sample per camera sample from the
//! sampler's light dimension; this module reproduces the project's schemes for
//! comparison.)

use super::pixel_rng::derive_seed;
use super::{PixelRng, stratified_2d};
use crate::math::Vec2;

/// Seed purpose of the constant jitter (see [`derive_seed`]).
const CONSTANT_JITTER_PURPOSE: u64 = 0x400;

/// How the cells of a shadow test are jittered.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum ShadowJitter {
    /// A fresh jitter in every cell of every shadow test.
    #[default]
    // Also `random-jitter`, as command-line words are spelt.
    #[value(alias = "random-jitter")]
    RandomJitter,
    /// The same jitter for every shadow test, fixed by the render seed.
    // Also `constant-jitter`, as command-line words are spelt.
    #[value(alias = "constant-jitter")]
    ConstantJitter,
}

impl ShadowJitter {
    /// The name used on the command line and in scene files.
    pub fn name(self) -> &'static str {
        match self {
            ShadowJitter::RandomJitter => "random_jitter",
            ShadowJitter::ConstantJitter => "constant_jitter",
        }
    }
}

// ANCHOR: shadow_pattern
/// The `k × k` points on the light, in `[0, 1)²`, of one shadow test.
#[derive(Clone, Debug, PartialEq)]
pub struct ShadowPattern {
    jitter: ShadowJitter,
    strata_per_axis: u32,
    /// The constant jitter's points, drawn once (empty for random jitter).
    constant_points: Vec<Vec2>,
}

impl ShadowPattern {
    /// A pattern of `strata_per_axis²` cells for a render seeded with `seed`.
    pub fn new(jitter: ShadowJitter, strata_per_axis: u32, seed: u64) -> Self {
        assert!(
            strata_per_axis > 0,
            "a shadow pattern needs at least one cell"
        );
        let constant_points = match jitter {
            ShadowJitter::RandomJitter => Vec::new(),
            ShadowJitter::ConstantJitter => {
                let seed = derive_seed(seed, CONSTANT_JITTER_PURPOSE);
                let mut rng = PixelRng::for_pixel(seed, 0, 0);
                (0..strata_per_axis * strata_per_axis)
                    .map(|cell| stratified_2d(cell, strata_per_axis, &mut rng))
                    .collect()
            }
        };
        Self {
            jitter,
            strata_per_axis,
            constant_points,
        }
    }

    /// The number of cells, and so of shadow rays per test: `k²`.
    pub fn cells(&self) -> u32 {
        self.strata_per_axis * self.strata_per_axis
    }

    /// The point of `cell` (`0..cells()`, row-major): for random jitter drawn
    /// now from `rng` (two numbers, x then y), for constant jitter the
    /// render's fixed point, leaving `rng` untouched.
    pub fn point(&self, cell: u32, rng: &mut PixelRng) -> Vec2 {
        match self.jitter {
            ShadowJitter::RandomJitter => stratified_2d(cell, self.strata_per_axis, rng),
            ShadowJitter::ConstantJitter => self.constant_points[cell as usize],
        }
    }
}
// ANCHOR_END: shadow_pattern

#[cfg(test)]
mod tests {
    use super::*;

    fn points(pattern: &ShadowPattern, rng: &mut PixelRng) -> Vec<Vec2> {
        (0..pattern.cells())
            .map(|cell| pattern.point(cell, rng))
            .collect()
    }

    #[test]
    fn each_cell_of_a_test_gets_one_point() {
        for jitter in [ShadowJitter::RandomJitter, ShadowJitter::ConstantJitter] {
            for k in [1, 3, 4] {
                let pattern = ShadowPattern::new(jitter, k, 11);
                let mut rng = PixelRng::for_pixel(11, 2, 3);
                let mut seen = vec![0; (k * k) as usize];
                for (cell, p) in points(&pattern, &mut rng).into_iter().enumerate() {
                    assert!((0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y));
                    let found = (p.y * k as f32) as u32 * k + (p.x * k as f32) as u32;
                    assert_eq!(found, cell as u32, "{jitter:?}, k = {k}");
                    seen[cell] += 1;
                }
                assert!(seen.iter().all(|&n| n == 1));
            }
        }
    }

    #[test]
    fn random_jitter_changes_between_tests_and_constant_jitter_does_not() {
        let mut rng = PixelRng::for_pixel(5, 0, 0);
        let random = ShadowPattern::new(ShadowJitter::RandomJitter, 4, 5);
        assert_ne!(points(&random, &mut rng), points(&random, &mut rng));

        let constant = ShadowPattern::new(ShadowJitter::ConstantJitter, 4, 5);
        let before = rng.clone().uniform();
        let first = points(&constant, &mut rng);
        assert_eq!(first, points(&constant, &mut rng));
        assert_eq!(
            rng.uniform(),
            before,
            "constant jitter must not draw from the pixel's generator"
        );
        // Fixed by the seed: the same seed gives the same pattern, another seed another.
        assert_eq!(
            ShadowPattern::new(ShadowJitter::ConstantJitter, 4, 5),
            constant
        );
        assert_ne!(
            ShadowPattern::new(ShadowJitter::ConstantJitter, 4, 6),
            constant
        );
    }

    #[test]
    fn random_jitter_draws_like_stratified_2d() {
        let pattern = ShadowPattern::new(ShadowJitter::RandomJitter, 4, 0);
        let mut a = PixelRng::for_pixel(1, 2, 3);
        let mut b = a.clone();
        for cell in 0..16 {
            assert_eq!(pattern.point(cell, &mut a), stratified_2d(cell, 4, &mut b));
        }
    }
}
