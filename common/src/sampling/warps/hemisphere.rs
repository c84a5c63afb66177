//! Uniform directions on the hemisphere around +z (chapter 3).
//!
//! pbrt-v4, section A.5.2 (`SampleUniformHemisphere`): the solid angle
//! element is `dω = d(cos θ) dφ`, so a uniform `cos θ` and a uniform `φ`
//! give uniform directions, with density `1 / (2π)` per steradian. Chapter
//! 3 uses it as the reference that importance sampling improves on.

use super::ONE_MINUS_EPSILON;
use crate::math::{Vec2, Vec3A};
use std::f32::consts::{FRAC_1_PI, TAU};

// ANCHOR: square_to_uniform_hemisphere
/// The direction on the hemisphere `z ≥ 0` that `u` in `[0, 1)²` maps to:
/// `cos θ = u.x`, `φ = 2π u.y`.
pub fn square_to_uniform_hemisphere(u: Vec2) -> Vec3A {
    let cos_theta = u.x;
    // (1 - c)(1 + c) rather than 1 - c², which cancels near the pole.
    let sin_theta = ((1.0 - cos_theta) * (1.0 + cos_theta)).max(0.0).sqrt();
    let (sin_phi, cos_phi) = libm::sincosf(TAU * u.y);
    Vec3A::new(sin_theta * cos_phi, sin_theta * sin_phi, cos_theta)
}
// ANCHOR_END: square_to_uniform_hemisphere

/// The density of [`square_to_uniform_hemisphere`] per steradian: `1 / (2π)`
/// for `z ≥ 0`, zero below the horizon.
pub fn square_to_uniform_hemisphere_pdf(direction: Vec3A) -> f32 {
    if direction.z >= 0.0 {
        0.5 * FRAC_1_PI
    } else {
        0.0
    }
}

/// The `u` that [`square_to_uniform_hemisphere`] maps the unit vector
/// `direction` to.
pub fn uniform_hemisphere_to_square(direction: Vec3A) -> Vec2 {
    Vec2::new(
        direction.z.clamp(0.0, ONE_MINUS_EPSILON),
        azimuth_fraction(direction.x, direction.y),
    )
}

/// The azimuth of `(x, y)` as a fraction of a turn, in `[0, 1)`: the inverse
/// of `φ = 2π u` shared by the warps that are uniform in azimuth.
pub fn azimuth_fraction(x: f32, y: f32) -> f32 {
    let fraction = libm::atan2f(y, x) * (0.5 * FRAC_1_PI);
    // atan2 is in [-π, π]; a tiny negative angle plus one rounds to one.
    let wrapped = if fraction < 0.0 {
        fraction + 1.0
    } else {
        fraction + 0.0
    };
    wrapped.min(ONE_MINUS_EPSILON)
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{
        DirectionCells, SAMPLES, assert_fits, periodic_distance, uniform_2d,
    };
    use super::*;
    use crate::sampling::PixelRng;
    use proptest::prelude::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn samples_follow_the_pdf() {
        let cells = DirectionCells::new(Vec3A::Z, FRAC_PI_2, FRAC_PI_2, 16, 16);
        let mut rng = PixelRng::for_pixel(3, 0, 0);
        let observed = cells
            .histogram((0..SAMPLES).map(|_| square_to_uniform_hemisphere(uniform_2d(&mut rng))));
        let expected = cells.expected(square_to_uniform_hemisphere_pdf, SAMPLES);
        assert_fits(&observed, &expected, "uniform hemisphere");
    }

    #[test]
    fn the_pdf_integrates_to_one() {
        let cells = DirectionCells::new(Vec3A::Z, FRAC_PI_2, FRAC_PI_2, 64, 8);
        let integral: f64 = cells
            .expected(square_to_uniform_hemisphere_pdf, 1)
            .iter()
            .sum();
        assert!((integral - 1.0).abs() < 1e-4, "{integral}");
    }

    proptest! {
        #![proptest_config(crate::proptest_config!(256, 3))]

        #[test]
        fn round_trips(u in 0.0f32..1.0, v in 0.0f32..1.0) {
            let u = Vec2::new(u, v);
            let direction = square_to_uniform_hemisphere(u);
            prop_assert!((direction.length() - 1.0).abs() < 1e-6);
            let back = uniform_hemisphere_to_square(direction);
            prop_assert!((back.x - u.x).abs() < 1e-6 && periodic_distance(back.y, u.y) < 1e-6, "{u} -> {back}");
            let again = square_to_uniform_hemisphere(back);
            prop_assert!((again - direction).length() < 1e-5);
        }
    }

    #[test]
    fn hard_inputs_stay_finite() {
        let nearly_one = 1.0 - f32::EPSILON / 2.0;
        for u in [
            Vec2::ZERO,
            Vec2::new(nearly_one, 0.0),
            Vec2::new(0.0, nearly_one),
            Vec2::splat(nearly_one),
        ] {
            let direction = square_to_uniform_hemisphere(u);
            assert!(
                direction.is_finite() && direction.z >= 0.0,
                "{u} -> {direction}"
            );
            let back = uniform_hemisphere_to_square(direction);
            assert!(
                (0.0..1.0).contains(&back.x) && (0.0..1.0).contains(&back.y),
                "{back}"
            );
        }
        assert_eq!(
            uniform_hemisphere_to_square(Vec3A::Z),
            Vec2::new(ONE_MINUS_EPSILON, 0.0)
        );
        assert_eq!(square_to_uniform_hemisphere_pdf(-Vec3A::Z), 0.0);
        assert!(azimuth_fraction(1.0, -1e-30) < 1.0);
        assert_eq!(azimuth_fraction(1.0, -0.0), 0.0);
    }
}
