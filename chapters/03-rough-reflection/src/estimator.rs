//! The three estimators of the lobe integral (chapter 3).
//!
//! A rough mirror reflects `k_r ∫ L_i(ω) p_n(ω) dω`, with the normalised
//! Phong lobe `p_n(ω) = (n + 1) / (2π) max(0, ω · R)^n` around the perfect
//! direction `R` (Cook, Porter and Carpenter, "Distributed Ray Tracing",
//! SIGGRAPH 1984, with the lobe normalised as Lafortune and Willems, 1994).
//! Each estimator maps a point `u` of `[0, 1)²` to a direction and a weight
//! ([`LobeSample`]); the tracer (`lib.rs`) traces the direction and sums
//! the weighted radiance:
//!
//! - [`GlossEstimator::Importance`] draws directions from `p_n` itself, so
//!   every weight is exactly 1: `L̂ = L_i(ω)`.
//! - [`GlossEstimator::Uniform`] draws directions uniformly over the
//!   hemisphere around `R` (density `1 / (2π)`) and weights each by
//!   `p_n / p_uniform = (n + 1) cos^n`: unbiased, but the weights of a sharp
//!   lobe are mostly zero and rarely huge.
//! - [`GlossEstimator::Seed`] is the 2005 project's (Guoning Chen, *A
//!   Practice of Distribution Ray Tracing*, CS551 term project, Oregon State
//!   University, 2005): directions over its "constrained region", azimuth
//!   in `[0, 2π]` and polar angle in `[0, π/2]` mapped linearly from a 4x4
//!   stratified pattern, each colour weighted by `cos^n` of its angle to `R`,
//!   the sum divided by the sum of the weights (self-normalised, its
//!   equation 2).

use crate::constrained_region::square_to_constrained_region;
use crate::phong_lobe::{square_to_phong_lobe, square_to_phong_lobe_pdf};
pub use common::material::GlossEstimator;
use common::math::{Frame, Vec2, Vec3A};
use common::sampling::warps::square_to_uniform_hemisphere;
use std::f32::consts::{FRAC_PI_2, TAU};

/// One direction of a lobe and its weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LobeSample {
    /// A unit direction.
    pub direction: Vec3A,
    /// What its incident radiance is multiplied by.
    pub weight: f32,
}

/// What each [`GlossEstimator`] does. The names live in `common`, so that
/// a scene's `[render]` table can choose one; what they mean is this
/// chapter's.
pub trait SampleLobe {
    /// The direction `u` maps to in the lobe of exponent `exponent` around
    /// the unit vector `axis`, with its weight.
    fn sample(self, u: Vec2, axis: Vec3A, exponent: f32) -> LobeSample;
}

impl SampleLobe for GlossEstimator {
    // ANCHOR: sample
    fn sample(self, u: Vec2, axis: Vec3A, exponent: f32) -> LobeSample {
        match self {
            GlossEstimator::Importance => LobeSample {
                direction: square_to_phong_lobe(u, axis, exponent),
                weight: 1.0,
            },
            GlossEstimator::Uniform => {
                let local = square_to_uniform_hemisphere(u);
                let direction = Frame::from_normal(axis).to_world(local);
                let uniform_pdf = 1.0 / TAU;
                LobeSample {
                    direction,
                    weight: square_to_phong_lobe_pdf(direction, axis, exponent) / uniform_pdf,
                }
            }
            GlossEstimator::Seed => {
                let direction = square_to_constrained_region(u, axis, FRAC_PI_2);
                LobeSample {
                    direction,
                    weight: cos_power(direction, axis, exponent),
                }
            }
        }
    }
    // ANCHOR_END: sample
}

/// `cos^n` of the angle between `direction` and `axis`: the lobe's density
/// without its normalisation, computed through the density so that it
/// keeps its digits next to the axis.
fn cos_power(direction: Vec3A, axis: Vec3A, exponent: f32) -> f32 {
    square_to_phong_lobe_pdf(direction, axis, exponent) * (TAU / (exponent + 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::sampling::PixelRng;

    /// `∫ weight · f` over the lobe by each estimator with `samples`
    /// random `u`, for a smooth test function `f` of the direction.
    fn estimate(estimator: GlossEstimator, axis: Vec3A, exponent: f32, samples: u32) -> f64 {
        let f = |d: Vec3A| 1.0 + 0.5 * d.x as f64 - 0.25 * d.y as f64;
        let mut rng = PixelRng::for_pixel(42, 1, 2);
        let (mut sum, mut weights) = (0.0, 0.0);
        for _ in 0..samples {
            let u = Vec2::new(rng.uniform(), rng.uniform());
            let sample = estimator.sample(u, axis, exponent);
            sum += sample.weight as f64 * f(sample.direction);
            weights += sample.weight as f64;
        }
        if estimator.self_normalised() {
            sum / weights
        } else {
            sum / samples as f64
        }
    }

    #[test]
    fn the_unbiased_estimators_agree_and_the_seeds_is_pulled_towards_the_axis() {
        // For f linear in the direction, the lobe's mean is f at the lobe's
        // mean direction, (n + 1) / (n + 2) R for the normalised cos^n lobe.
        let axis = Vec3A::new(0.6, 0.0, 0.8);
        let exponent = 3.0;
        let mean = (exponent + 1.0) / (exponent + 2.0);
        let exact = 1.0 + 0.5 * 0.6 * mean as f64;
        let importance = estimate(GlossEstimator::Importance, axis, exponent, 400_000);
        let uniform = estimate(GlossEstimator::Uniform, axis, exponent, 400_000);
        // Standard errors are below 2e-4 and 6e-4: these are 5 sigma or more.
        assert!((importance - exact).abs() < 1e-3, "{importance} vs {exact}");
        assert!((uniform - exact).abs() < 3e-3, "{uniform} vs {exact}");
        // The constrained region crowds the axis: its mean direction is
        // closer to R than the lobe's, a bias no sample count removes.
        let seed = estimate(GlossEstimator::Seed, axis, exponent, 400_000);
        assert!(seed - exact > 0.01, "{seed} vs {exact}");
    }

    #[test]
    fn the_seeds_weight_is_cos_to_the_n() {
        // The 2005 project weighs each direction by cos^n of its angle to
        // the axis (one on the axis itself), which its sum then
        // normalises; a weight off by a constant factor would pass every
        // render (the factor cancels) and mislead any other use of it.
        let axis = Vec3A::new(0.0, 0.6, 0.8);
        for exponent in [1.0, 3.0, 40.0] {
            for u in [
                Vec2::new(0.1, 0.2),
                Vec2::new(0.6, 0.3),
                Vec2::new(0.9, 0.05),
            ] {
                let sample = GlossEstimator::Seed.sample(u, axis, exponent);
                let expected = libm::powf(sample.direction.dot(axis), exponent);
                assert!(
                    (sample.weight - expected).abs() <= 1e-4 * expected.max(1e-3),
                    "n = {exponent}, u = {u}: {} vs {expected}",
                    sample.weight
                );
            }
        }
    }

    #[test]
    fn weights_stay_finite_for_every_exponent() {
        for exponent in [0.0, 1.0, 1e4, 1e7] {
            for estimator in GlossEstimator::ALL {
                for u in [Vec2::ZERO, Vec2::new(0.5, 0.5), Vec2::splat(0.999_999)] {
                    let sample = estimator.sample(u, Vec3A::Z, exponent);
                    assert!(sample.direction.is_finite(), "{estimator:?} n = {exponent}");
                    assert!(
                        sample.weight.is_finite() && sample.weight >= 0.0,
                        "{estimator:?} n = {exponent}: {}",
                        sample.weight
                    );
                }
            }
        }
    }
}
