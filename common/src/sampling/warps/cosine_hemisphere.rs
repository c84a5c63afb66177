//! Cosine-weighted directions on the hemisphere around +z (chapter 3).
//!
//! Malley's method (pbrt-v4, section A.5.3, `SampleCosineHemisphere`):
//! points uniform on the unit disk, lifted straight up onto the hemisphere,
//! have density `cos θ / π` per steradian, because projecting the
//! hemisphere down onto the disk multiplies solid angle by `cos θ`. The disk
//! points come from the concentric map (`disk.rs`), so stratification on
//! the square survives. This is the ideal importance sampling for a
//! Lambertian surface, and the `n = 1` Phong lobe around the normal.

use super::disk::{square_to_uniform_disk_concentric, uniform_disk_concentric_to_square};
use crate::math::{Vec2, Vec3A};
use std::f32::consts::FRAC_1_PI;

// ANCHOR: square_to_cosine_hemisphere
/// The direction on the hemisphere `z ≥ 0` that `u` in `[0, 1)²` maps to,
/// with density proportional to `cos θ`.
pub fn square_to_cosine_hemisphere(u: Vec2) -> Vec3A {
    let disk = square_to_uniform_disk_concentric(u);
    // max(0): rounding can put the disk point a hair outside the circle.
    let z = (1.0 - disk.length_squared()).max(0.0).sqrt();
    Vec3A::new(disk.x, disk.y, z)
}
// ANCHOR_END: square_to_cosine_hemisphere

/// The density of [`square_to_cosine_hemisphere`] per steradian:
/// `cos θ / π` above the horizon, zero below it.
pub fn square_to_cosine_hemisphere_pdf(direction: Vec3A) -> f32 {
    direction.z.max(0.0) * FRAC_1_PI
}

/// The `u` that [`square_to_cosine_hemisphere`] maps the unit vector
/// `direction` to: drop it onto the disk and invert the concentric map.
pub fn cosine_hemisphere_to_square(direction: Vec3A) -> Vec2 {
    uniform_disk_concentric_to_square(Vec2::new(direction.x, direction.y))
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{DirectionCells, SAMPLES, assert_fits, uniform_2d};
    use super::*;
    use crate::sampling::PixelRng;
    use proptest::prelude::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn samples_follow_the_pdf() {
        let cells = DirectionCells::new(Vec3A::Z, FRAC_PI_2, FRAC_PI_2, 16, 16);
        let mut rng = PixelRng::for_pixel(4, 0, 0);
        let observed = cells
            .histogram((0..SAMPLES).map(|_| square_to_cosine_hemisphere(uniform_2d(&mut rng))));
        let expected = cells.expected(square_to_cosine_hemisphere_pdf, SAMPLES);
        assert_fits(&observed, &expected, "cosine hemisphere");
    }

    #[test]
    fn the_pdf_integrates_to_one() {
        let cells = DirectionCells::new(Vec3A::Z, FRAC_PI_2, FRAC_PI_2, 64, 8);
        let integral: f64 = cells
            .expected(square_to_cosine_hemisphere_pdf, 1)
            .iter()
            .sum();
        assert!((integral - 1.0).abs() < 1e-4, "{integral}");
    }

    proptest! {
        #![proptest_config(crate::proptest_config!(256, 4))]

        #[test]
        fn round_trips(u in 0.0f32..1.0, v in 0.0f32..1.0) {
            let u = Vec2::new(u, v);
            let direction = square_to_cosine_hemisphere(u);
            prop_assert!((direction.length() - 1.0).abs() < 1e-6);
            let back = cosine_hemisphere_to_square(direction);
            prop_assert!((back - u).abs().max_element() < 1e-5, "{u} -> {direction} -> {back}");
            let again = square_to_cosine_hemisphere(back);
            prop_assert!((again - direction).length() < 1e-5);
        }
    }

    #[test]
    fn hard_inputs_stay_finite() {
        let nearly_one = 1.0 - f32::EPSILON / 2.0;
        for u in [0.0, 0.5, nearly_one] {
            for v in [0.0, 0.5, nearly_one] {
                let direction = square_to_cosine_hemisphere(Vec2::new(u, v));
                assert!(direction.is_finite() && direction.z >= 0.0, "{direction}");
                assert!(square_to_cosine_hemisphere_pdf(direction).is_finite());
                assert!(cosine_hemisphere_to_square(direction).is_finite());
            }
        }
        assert_eq!(square_to_cosine_hemisphere(Vec2::splat(0.5)), Vec3A::Z);
        assert_eq!(square_to_cosine_hemisphere_pdf(-Vec3A::Z), 0.0);
    }
}
