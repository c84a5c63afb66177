//! Directions distributed as a normalised Phong lobe `cos^n θ` around an
//! arbitrary axis (chapter 3, the importance estimator's warp).
//!
//! The lobe's density per steradian is `(n + 1) / (2π) cos^n θ` on the
//! hemisphere around the axis. Its polar CDF is `1 - cos^(n+1) θ`, so
//! `cos θ = u₁^(1/(n+1))` and `φ = 2π u₂` sample it exactly, by inverting
//! the marginal CDF as in pbrt-v4, section A.5 (the normalised lobe is
//! Lafortune and Willems', "Using the Modified Phong Reflectance Model for
//! Physically Based Rendering", 1994). Chapter 3 draws the rough mirror and
//! refraction directions of Cook et al. from it; the directions come out
//! in world space through [`Frame::from_normal`].
//!
//! Exponents run from 0 (uniform hemisphere) to 10⁷ (the scene format's
//! limit, a near-perfect mirror), and the naive formulas break at the
//! sharp end. In `f32`, `cos θ` rounds to 1 once `1 - cos θ < 6·10⁻⁸`,
//! which for `n = 10⁷` is most of the lobe; for `n = 10⁴`, where
//! `1 - cos θ` is about 10⁻⁴, `cos θ` keeps only 11 of its bits, and
//! `sin θ = √(1 - cos² θ)` inherits the loss. So the sampler computes
//! `1 - cos θ` directly as `-expm1(ln u₁ / (n + 1))` and `sin² θ` as
//! `(1 - cos θ)(1 + cos θ)`, and the pdf takes `sin² θ` from a cross
//! product and evaluates `cos^n θ` as `exp(n ln(1 - (1 - cos θ)))` with
//! `ln_1p`, so neither loses the digits that matter.

use common::math::{Frame, Vec2, Vec3A};
use common::sampling::warps::{ONE_MINUS_EPSILON, azimuth_fraction};
use std::f32::consts::{FRAC_1_PI, TAU};

// ANCHOR: square_to_phong_lobe
/// The direction that `u` in `[0, 1)²` maps to under the normalised Phong
/// lobe with `exponent` `n ≥ 0` (finite) around the unit vector `axis`:
/// `cos θ = u.x^(1/(n+1))` from the axis, `φ = 2π u.y` about it.
pub fn square_to_phong_lobe(u: Vec2, axis: Vec3A, exponent: f32) -> Vec3A {
    // u.x = 0 gives ln 0 = -∞ and so 1 - cos θ = 1: the horizon, not NaN.
    let one_minus_cos = -libm::expm1f(libm::logf(u.x) / (exponent + 1.0));
    let cos_theta = 1.0 - one_minus_cos;
    let sin_theta = (one_minus_cos * (1.0 + cos_theta)).max(0.0).sqrt();
    let (sin_phi, cos_phi) = libm::sincosf(TAU * u.y);
    let local = Vec3A::new(sin_theta * cos_phi, sin_theta * sin_phi, cos_theta);
    Frame::from_normal(axis).to_world(local)
}
// ANCHOR_END: square_to_phong_lobe

/// The density of [`square_to_phong_lobe`] per steradian at the unit vector
/// `direction`: `(n + 1) / (2π) cos^n θ` where `cos θ = direction · axis ≥ 0`,
/// and zero on the far side of the axis' hemisphere.
pub fn square_to_phong_lobe_pdf(direction: Vec3A, axis: Vec3A, exponent: f32) -> f32 {
    let cos_theta = direction.dot(axis);
    if cos_theta.is_nan() || cos_theta < 0.0 {
        return 0.0;
    }
    let sin_squared = direction.cross(axis).length_squared();
    (exponent + 1.0) * (0.5 * FRAC_1_PI) * cos_power(cos_theta, sin_squared, exponent)
}

/// The `u` that [`square_to_phong_lobe`] maps the unit vector `direction`
/// to: `u.x = cos^(n+1) θ` and `u.y` the azimuth, in the same frame.
pub fn phong_lobe_to_square(direction: Vec3A, axis: Vec3A, exponent: f32) -> Vec2 {
    let local = Frame::from_normal(axis).to_local(direction);
    let cos_theta = local.z;
    let polar = if cos_theta > 0.0 {
        cos_power(
            cos_theta,
            direction.cross(axis).length_squared(),
            exponent + 1.0,
        )
    } else {
        0.0
    };
    Vec2::new(
        polar.min(ONE_MINUS_EPSILON),
        azimuth_fraction(local.x, local.y),
    )
}

/// `cos^power θ` for `cos θ` in `[0, 1]` given with its `sin² θ`. Away from
/// the axis `powf` is accurate; near it `1 - cos θ = sin² θ / (1 + cos θ)`
/// keeps the digits that `cos θ` itself has rounded away, and
/// `exp(power · ln_1p(-(1 - cos θ)))` uses them.
fn cos_power(cos_theta: f32, sin_squared: f32, power: f32) -> f32 {
    if cos_theta < 0.5 {
        libm::powf(cos_theta, power)
    } else {
        let one_minus_cos = sin_squared / (1.0 + cos_theta);
        libm::expf(power * libm::log1pf(-one_minus_cos))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chi_square_budget::{PHONG_CASES, PHONG_EXTREMES, alpha, assert_fits};
    use common::sampling::PixelRng;
    use common::sampling::warps::test_support::{
        DirectionCells, SAMPLES, periodic_distance, phong_polar_cut, seed_from, uniform_2d,
    };
    use common::stats::chi_square_test;
    use proptest::prelude::*;
    use std::f64::consts::FRAC_PI_2;

    /// Exponents from 0 to 10⁴, spread evenly in their logarithm.
    fn exponents() -> impl Strategy<Value = f32> {
        prop_oneof![
            1 => Just(0.0f32),
            1 => Just(1e4f32),
            6 => (-2.0f32..4.0).prop_map(|digits| 10f32.powf(digits)),
        ]
    }

    /// Cells that resolve the lobe: equal polar bands out to where the
    /// lobe keeps 1/1000 of its mass, then widening bands to the horizon.
    fn lobe_cells(axis: Vec3A, exponent: f32) -> DirectionCells {
        let cut = phong_polar_cut(exponent as f64, 1e-3);
        DirectionCells::new(axis, FRAC_PI_2, cut, 24, 12)
    }

    fn check_lobe(axis: Vec3A, exponent: f32, seed: u64) {
        let cells = lobe_cells(axis, exponent);
        let mut rng = PixelRng::for_pixel(seed, 5, 0);
        let observed = cells.histogram(
            (0..SAMPLES).map(|_| square_to_phong_lobe(uniform_2d(&mut rng), axis, exponent)),
        );
        let expected = cells.expected(
            |direction| square_to_phong_lobe_pdf(direction, axis, exponent),
            SAMPLES,
        );
        assert_fits(
            &observed,
            &expected,
            &format!("Phong lobe n = {exponent} around {axis}"),
        );
    }

    proptest! {
        #![proptest_config(common::proptest_config!(PHONG_CASES, 5))]

        #[test]
        fn samples_follow_the_pdf(axis in common::test_axes!(), exponent in exponents()) {
            check_lobe(axis, exponent, seed_from(&[axis.x, axis.y, axis.z, exponent]));
        }
    }

    #[test]
    fn extreme_lobes_follow_the_pdf() {
        let near_pole = Vec3A::new(1e-7, -1e-7, -1.0).normalize();
        let cases = [
            (Vec3A::Z, 0.0),
            (-Vec3A::Z, 1e4),
            (near_pole, 1e4),
            (Vec3A::X, 1.0),
        ];
        assert_eq!(cases.len() as u32, PHONG_EXTREMES);
        for (index, (axis, exponent)) in cases.into_iter().enumerate() {
            check_lobe(axis, exponent, 100 + index as u64);
        }
    }

    // ANCHOR: phong_wrong_pdf
    /// The test has the power to see an exponent off by one: samples of
    /// `cos^n` against the normalised `cos^(n+1)` pdf fail.
    #[test]
    fn a_wrong_pdf_is_caught() {
        let (axis, exponent) = (Vec3A::new(0.2, 0.9, -0.3).normalize(), 10.0);
        let cells = lobe_cells(axis, exponent);
        let mut rng = PixelRng::for_pixel(6, 0, 0);
        let observed = cells.histogram(
            (0..SAMPLES).map(|_| square_to_phong_lobe(uniform_2d(&mut rng), axis, exponent)),
        );
        let wrong = cells.expected(
            |direction| square_to_phong_lobe_pdf(direction, axis, exponent + 1.0),
            SAMPLES,
        );
        let result = chi_square_test(&observed, &wrong);
        assert!(
            result.p_value < alpha(),
            "a wrong pdf passed: {}",
            result.describe()
        );
    }
    // ANCHOR_END: phong_wrong_pdf

    #[test]
    fn the_pdf_integrates_to_one() {
        for exponent in [0.0, 1.0, 30.0, 1e3, 1e4, 1e6] {
            let axis = Vec3A::new(-0.6, 0.0, 0.8);
            let cells = DirectionCells::new(
                axis,
                FRAC_PI_2,
                phong_polar_cut(exponent as f64, 1e-6),
                64,
                4,
            );
            let integral: f64 = cells
                .expected(
                    |direction| square_to_phong_lobe_pdf(direction, axis, exponent),
                    1,
                )
                .iter()
                .sum();
            // f32 directions limit the accuracy of the sharpest lobes.
            let tolerance = if exponent > 1e5 { 1e-2 } else { 1e-3 };
            assert!(
                (integral - 1.0).abs() < tolerance,
                "n = {exponent}: {integral}"
            );
        }
    }

    proptest! {
        #![proptest_config(common::proptest_config!(256, 7))]

        #[test]
        fn round_trips(axis in common::test_axes!(), exponent in exponents(), u in 0.0f32..1.0, v in 0.0f32..1.0) {
            let u = Vec2::new(u, v);
            let direction = square_to_phong_lobe(u, axis, exponent);
            prop_assert!((direction.length() - 1.0).abs() < 1e-5);
            let back = phong_lobe_to_square(direction, axis, exponent);
            // u.x = cos^(n+1) θ amplifies the f32 rounding of the direction
            // (about 1e-7 in sin θ) by the lobe's sharpness.
            let sharpness = (exponent + 1.0).sqrt();
            prop_assert!((back.x - u.x).abs() < 1e-5 * sharpness, "{u} -> {back}");
            // The azimuth is lost at the axis itself.
            if u.x < 1.0 - 1e-3 {
                prop_assert!(periodic_distance(back.y, u.y) < 2e-4, "{u} -> {back}");
            }
            let again = square_to_phong_lobe(back, axis, exponent);
            prop_assert!((again - direction).length() < 1e-5, "{direction} -> {back} -> {again}");
        }
    }

    #[test]
    fn hard_inputs_stay_finite() {
        let nearly_one = 1.0 - f32::EPSILON / 2.0;
        let axes = [
            Vec3A::Z,
            -Vec3A::Z,
            Vec3A::new(0.0, 1e-8, -1.0).normalize(),
            Vec3A::new(1e-8, 0.0, 1.0),
        ];
        for axis in axes {
            for exponent in [0.0, 1.0, 1e4, 1e6, 1e7] {
                for ux in [0.0, f32::MIN_POSITIVE, 1e-30, 0.5, nearly_one] {
                    for uy in [0.0, nearly_one] {
                        let direction = square_to_phong_lobe(Vec2::new(ux, uy), axis, exponent);
                        assert!(
                            direction.is_finite(),
                            "n = {exponent}, u = ({ux}, {uy}): {direction}"
                        );
                        assert!((direction.length() - 1.0).abs() < 1e-5);
                        assert!(direction.dot(axis) >= -1e-6);
                        let pdf = square_to_phong_lobe_pdf(direction, axis, exponent);
                        assert!(pdf.is_finite() && pdf >= 0.0, "n = {exponent}: pdf {pdf}");
                        let back = phong_lobe_to_square(direction, axis, exponent);
                        assert!(
                            (0.0..1.0).contains(&back.x) && (0.0..1.0).contains(&back.y),
                            "{back}"
                        );
                    }
                }
            }
        }
        // The sharpest lobe still has a width: u.x = 1/2 must leave the axis.
        let direction = square_to_phong_lobe(Vec2::new(0.5, 0.0), Vec3A::Z, 1e7);
        assert!(direction.x > 1e-4, "{direction}");
        let pdf = square_to_phong_lobe_pdf(direction, Vec3A::Z, 1e7);
        let exact = (1e7 + 1.0) / std::f64::consts::TAU * 0.5f64.powf(1e7 / (1e7 + 1.0));
        assert!((pdf as f64 / exact - 1.0).abs() < 1e-2, "{pdf} vs {exact}");
        assert_eq!(square_to_phong_lobe_pdf(-Vec3A::Z, Vec3A::Z, 0.0), 0.0);
        assert_eq!(
            square_to_phong_lobe_pdf(Vec3A::X, Vec3A::Z, 0.0),
            0.5 * FRAC_1_PI
        );
    }
}
