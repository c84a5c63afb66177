//! The 2005 project's "constrained region" around the perfect reflection
//! direction (chapter 3, the seed estimator's warp: the baseline that the
//! Phong lobe replaces).
//!
//! Guoning Chen, *A Practice of Distribution Ray Tracing*, CS551 term
//! project, Oregon State University, 2005, made reflections rough by sampling the hemisphere
//! around the mirror direction in its parametric form: azimuth in
//! `[0, 2π]` and polar angle in `[0, φ_max]` (`φ_max = π/2` on that page),
//! with stratified `u` mapped *linearly* onto both angles. (The page calls
//! the azimuth θ and the polar angle φ; the code here says `azimuth` and
//! `polar_angle` to stay clear of both conventions.) Each sample was then
//! weighted by `cos^n` of its polar angle and the weights normalised by
//! their sum.
//!
//! A linear map is uniform in parameter space, not in solid angle: a ring
//! at polar angle `α` has solid angle `2π sin α dα`, but receives as many
//! samples as any other ring. The density per steradian is therefore
//! `1 / (2π φ_max sin α)`, which is infinite at the pole. The samples crowd
//! around the mirror direction, and the self-normalised `cos^n` weighting,
//! which leaves out this density, converges to the lobe `cos^n α / sin α`
//! rather than `cos^n α`: biased towards the mirror direction, and noisy
//! where few samples land; chapter 3 compares it with sampling the lobe itself
//! (`phong_lobe.rs`). The warp is kept so that the comparison runs on the
//! 2005 project's own scheme, with `φ_max` as a parameter.

use common::math::{Frame, Vec2, Vec3A};
use common::sampling::warps::{ONE_MINUS_EPSILON, azimuth_fraction};
use std::f32::consts::{FRAC_1_PI, TAU};

// ANCHOR: square_to_constrained_region
/// The direction that `u` in `[0, 1)²` maps to in the 2005 project's scheme:
/// azimuth `2π u.x` about the unit vector `axis` and polar angle
/// `polar_angle_max · u.y` from it, with `polar_angle_max` in `(0, π]`.
pub fn square_to_constrained_region(u: Vec2, axis: Vec3A, polar_angle_max: f32) -> Vec3A {
    let (sin_azimuth, cos_azimuth) = libm::sincosf(TAU * u.x);
    let (sin_polar, cos_polar) = libm::sincosf(polar_angle_max * u.y);
    let local = Vec3A::new(sin_polar * cos_azimuth, sin_polar * sin_azimuth, cos_polar);
    Frame::from_normal(axis).to_world(local)
}
// ANCHOR_END: square_to_constrained_region

// ANCHOR: constrained_region_pdf
/// The density of [`square_to_constrained_region`] per steradian at the
/// unit vector `direction`: `1 / (2π φ_max sin α)` for a polar angle `α`
/// from `axis` in `(0, φ_max]`, infinite on the axis, zero beyond `φ_max`.
pub fn square_to_constrained_region_pdf(
    direction: Vec3A,
    axis: Vec3A,
    polar_angle_max: f32,
) -> f32 {
    // The sine from the cross product keeps its digits next to the axis,
    // where the density is largest.
    let sin_polar = direction.cross(axis).length();
    let polar = libm::atan2f(sin_polar, direction.dot(axis));
    // A direction sampled at the edge can come back a rounding error beyond
    // it (about 1e-7 radians from the f32 direction), and must not get a
    // zero density.
    if polar > polar_angle_max * (1.0 + 1e-6) + 1e-6 {
        0.0
    } else if sin_polar == 0.0 {
        f32::INFINITY
    } else {
        0.5 * FRAC_1_PI / (polar_angle_max * sin_polar)
    }
}
// ANCHOR_END: constrained_region_pdf

/// The `u` that [`square_to_constrained_region`] maps the unit vector
/// `direction` to: its azimuth as a fraction of a turn and its polar angle
/// as a fraction of `polar_angle_max`.
pub fn constrained_region_to_square(direction: Vec3A, axis: Vec3A, polar_angle_max: f32) -> Vec2 {
    let local = Frame::from_normal(axis).to_local(direction);
    let polar = libm::atan2f(direction.cross(axis).length(), local.z);
    Vec2::new(
        azimuth_fraction(local.x, local.y),
        (polar / polar_angle_max).clamp(0.0, ONE_MINUS_EPSILON),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chi_square_budget::{CONSTRAINED_REGION_CASES, assert_fits};
    use common::sampling::PixelRng;
    use common::sampling::warps::test_support::{
        DirectionCells, SAMPLES, periodic_distance, seed_from, uniform_2d,
    };
    use proptest::prelude::*;
    use std::f32::consts::{FRAC_PI_2, PI};

    fn polar_angle_maxima() -> impl Strategy<Value = f32> {
        prop_oneof![1 => Just(FRAC_PI_2), 1 => Just(PI), 4 => 0.05f32..PI]
    }

    proptest! {
        #![proptest_config(common::proptest_config!(CONSTRAINED_REGION_CASES, 8))]

        /// Cells in (polar angle, azimuth): the integrand `pdf · sin α` is
        /// bounded although the pdf is not, so the test sees the crowding
        /// at the pole without having to integrate a singularity.
        #[test]
        fn samples_follow_the_pdf(axis in common::test_axes!(), polar_angle_max in polar_angle_maxima()) {
            let max = polar_angle_max as f64;
            let cells = DirectionCells::new(axis, max, max, 16, 16);
            let mut rng = PixelRng::for_pixel(seed_from(&[axis.x, axis.y, axis.z, polar_angle_max]), 8, 0);
            let observed = cells.histogram(
                (0..SAMPLES).map(|_| square_to_constrained_region(uniform_2d(&mut rng), axis, polar_angle_max)),
            );
            let expected =
                cells.expected(|direction| square_to_constrained_region_pdf(direction, axis, polar_angle_max), SAMPLES);
            assert_fits(&observed, &expected, &format!("constrained region φ_max = {polar_angle_max} around {axis}"));
        }
    }

    #[test]
    fn the_pdf_integrates_to_one() {
        for polar_angle_max in [0.1, FRAC_PI_2, PI] {
            let axis = Vec3A::new(0.0, -0.6, 0.8);
            let max = polar_angle_max as f64;
            let cells = DirectionCells::new(axis, max, max, 64, 4);
            let integral: f64 = cells
                .expected(
                    |direction| square_to_constrained_region_pdf(direction, axis, polar_angle_max),
                    1,
                )
                .iter()
                .sum();
            assert!(
                (integral - 1.0).abs() < 1e-3,
                "φ_max = {polar_angle_max}: {integral}"
            );
        }
    }

    /// Half of the samples lie within `φ_max / 2` of the axis, a cone that
    /// holds far less than half of the region's solid angle.
    #[test]
    fn samples_crowd_the_pole() {
        let axis = Vec3A::Z;
        let cone = 2.0 * PI * (1.0 - (FRAC_PI_2 / 2.0).cos());
        let region = 2.0 * PI;
        assert!(cone / region < 0.3);
        let direction = square_to_constrained_region(Vec2::new(0.3, 0.5), axis, FRAC_PI_2);
        assert!((direction.z - (FRAC_PI_2 / 2.0).cos()).abs() < 1e-6);
        assert_eq!(
            square_to_constrained_region_pdf(axis, axis, FRAC_PI_2),
            f32::INFINITY
        );
    }

    proptest! {
        #![proptest_config(common::proptest_config!(256, 9))]

        #[test]
        fn round_trips(axis in common::test_axes!(), polar_angle_max in polar_angle_maxima(), u in 0.0f32..1.0, v in 0.0f32..1.0) {
            let u = Vec2::new(u, v);
            let direction = square_to_constrained_region(u, axis, polar_angle_max);
            let back = constrained_region_to_square(direction, axis, polar_angle_max);
            prop_assert!((back.y - u.y).abs() < 1e-5 / polar_angle_max, "{u} -> {back}");
            // The azimuth is lost at the pole.
            if u.y * polar_angle_max > 1e-3 {
                prop_assert!(periodic_distance(back.x, u.x) < 1e-3, "{u} -> {back}");
            }
            let again = square_to_constrained_region(back, axis, polar_angle_max);
            prop_assert!((again - direction).length() < 1e-5);
        }
    }

    #[test]
    fn hard_inputs_stay_finite_or_infinite_where_documented() {
        let nearly_one = 1.0 - f32::EPSILON / 2.0;
        for axis in [Vec3A::Z, -Vec3A::Z, Vec3A::new(1e-8, 0.0, -1.0)] {
            for polar_angle_max in [1e-3, FRAC_PI_2, PI] {
                for u in [
                    Vec2::ZERO,
                    Vec2::new(0.0, nearly_one),
                    Vec2::splat(nearly_one),
                    Vec2::new(0.5, 1e-7),
                ] {
                    let direction = square_to_constrained_region(u, axis, polar_angle_max);
                    assert!(direction.is_finite(), "{direction}");
                    let pdf = square_to_constrained_region_pdf(direction, axis, polar_angle_max);
                    assert!(!pdf.is_nan() && pdf > 0.0, "{u}: {pdf}");
                    let back = constrained_region_to_square(direction, axis, polar_angle_max);
                    assert!(
                        (0.0..1.0).contains(&back.x) && (0.0..1.0).contains(&back.y),
                        "{back}"
                    );
                }
            }
        }
    }
}
