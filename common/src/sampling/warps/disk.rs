//! Area-uniform points on the unit disk by the concentric map (chapter 4).
//!
//! Shirley and Chiu, "A Low Distortion Map Between Disk and Square"
//! (Journal of Graphics Tools 2(3), 1997), in the form of pbrt-v4's
//! `SampleUniformDiskConcentric` (section A.5.1). The obvious polar map
//! `r = √u₁, φ = 2π u₂` also gives uniform points, but it squashes square
//! cells into long thin wedges near the centre; the concentric map sends
//! concentric squares to concentric circles, so a stratified pattern on the
//! square stays a well-spread pattern on the lens. The cosine-weighted
//! hemisphere (`cosine_hemisphere.rs`) is built on it too.
//!
//! pbrt-v4's inverse, `InvertUniformDiskConcentricSample`, is not printed
//! in the book; the one here is derived from the forward map directly (see
//! [`uniform_disk_concentric_to_square`]).

use crate::math::{Vec2, sin_cos_small};
use std::f32::consts::{FRAC_1_PI, FRAC_PI_4};

// ANCHOR: square_to_uniform_disk_concentric
/// The point of the unit disk that `u` in `[0, 1)²` maps to, uniformly by
/// area: the square `[-1, 1]²` is cut into four triangles by its
/// diagonals, and each triangle's lines of constant `max(|x|, |y|)` are
/// bent into arcs of circles.
pub fn square_to_uniform_disk_concentric(u: Vec2) -> Vec2 {
    let offset = 2.0 * u - Vec2::ONE;
    // The centre is the one point where the angle below would be 0 / 0.
    if offset == Vec2::ZERO {
        return Vec2::ZERO;
    }
    // In the left and right triangles the angle is φ = (π/4) y/x; in the
    // top and bottom ones it is π/2 − φ with φ = (π/4) x/y, whose cosine
    // is sin φ and whose sine is cos φ. Either way φ lies in [−π/4, π/4],
    // where two short polynomials give its sine and cosine to an ulp.
    let (radius, (sin, cos)) = if offset.x.abs() > offset.y.abs() {
        (offset.x, sin_cos_small(FRAC_PI_4 * (offset.y / offset.x)))
    } else {
        let (sin, cos) = sin_cos_small(FRAC_PI_4 * (offset.x / offset.y));
        (offset.y, (cos, sin))
    };
    radius * Vec2::new(cos, sin)
}
// ANCHOR_END: square_to_uniform_disk_concentric

/// The density of [`square_to_uniform_disk_concentric`] per unit area:
/// `1 / π` on the disk, zero outside it.
pub fn square_to_uniform_disk_concentric_pdf(point: Vec2) -> f32 {
    if point.length_squared() <= 1.0 {
        FRAC_1_PI
    } else {
        0.0
    }
}

/// The `u` that [`square_to_uniform_disk_concentric`] maps to `point`.
///
/// In the left and right triangles the forward map gives the point
/// `r (cos t, sin t)` with `r = x'` and `t = (π/4) y'/x'` (`x', y'` in
/// `[-1, 1]`), so `atan(y / x) = t` for either sign of `r`; in the top and
/// bottom ones `atan(x / y) = (π/4) x'/y'` the same way. Using the ratio
/// of the smaller coordinate to the larger avoids pbrt's case split on the
/// quadrant of `atan2`.
pub fn uniform_disk_concentric_to_square(point: Vec2) -> Vec2 {
    let radius = point.length();
    if radius == 0.0 {
        return Vec2::splat(0.5);
    }
    let offset = if point.x.abs() >= point.y.abs() {
        let signed_radius = radius.copysign(point.x);
        Vec2::new(
            signed_radius,
            signed_radius * (point.y / point.x).atan() / FRAC_PI_4,
        )
    } else {
        let signed_radius = radius.copysign(point.y);
        Vec2::new(
            signed_radius * (point.x / point.y).atan() / FRAC_PI_4,
            signed_radius,
        )
    };
    (offset + Vec2::ONE) / 2.0
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{SAMPLES, assert_fits, midpoint_2d, uniform_2d};
    use super::*;
    use crate::sampling::PixelRng;
    use proptest::prelude::*;
    use std::f64::consts::TAU;

    const RINGS: usize = 16;
    const SECTORS: usize = 16;

    /// Cells in polar coordinates `(r, φ)`, where the integrand `pdf · r`
    /// is smooth, with one more ring outside the disk for stray samples.
    fn cell_of(point: Vec2) -> usize {
        let radius = point.length() as f64;
        let ring = if radius < 1.0 {
            (radius * RINGS as f64) as usize
        } else {
            RINGS
        };
        let azimuth = (point.y as f64).atan2(point.x as f64).rem_euclid(TAU);
        let sector = ((azimuth / TAU * SECTORS as f64) as usize).min(SECTORS - 1);
        ring * SECTORS + sector
    }

    #[test]
    fn samples_follow_the_pdf() {
        let mut rng = PixelRng::for_pixel(2, 0, 0);
        let mut observed = vec![0.0; (RINGS + 1) * SECTORS];
        for _ in 0..SAMPLES {
            observed[cell_of(square_to_uniform_disk_concentric(uniform_2d(&mut rng)))] += 1.0;
        }
        let expected: Vec<f64> = (0..(RINGS + 1) * SECTORS)
            .map(|cell| {
                let (ring, sector) = ((cell / SECTORS) as f64, (cell % SECTORS) as f64);
                let radii = if ring < RINGS as f64 {
                    (ring / RINGS as f64, (ring + 1.0) / RINGS as f64)
                } else {
                    (1.0, 1.5)
                };
                let azimuths = (
                    sector * TAU / SECTORS as f64,
                    (sector + 1.0) * TAU / SECTORS as f64,
                );
                let integrand = |radius: f64, azimuth: f64| {
                    let point = Vec2::new(
                        (radius * azimuth.cos()) as f32,
                        (radius * azimuth.sin()) as f32,
                    );
                    square_to_uniform_disk_concentric_pdf(point) as f64 * radius
                };
                SAMPLES as f64 * midpoint_2d(integrand, radii, azimuths, 4)
            })
            .collect();
        assert_fits(&observed, &expected, "concentric disk");
    }

    #[test]
    fn the_pdf_integrates_to_one() {
        let integral = midpoint_2d(
            |x, y| square_to_uniform_disk_concentric_pdf(Vec2::new(x as f32, y as f32)) as f64,
            (-1.0, 1.0),
            (-1.0, 1.0),
            2000,
        );
        assert!((integral - 1.0).abs() < 1e-3, "{integral}");
    }

    proptest! {
        #![proptest_config(crate::proptest_config!(256, 2))]

        #[test]
        fn round_trips(u in 0.0f32..1.0, v in 0.0f32..1.0) {
            let u = Vec2::new(u, v);
            let point = square_to_uniform_disk_concentric(u);
            prop_assert!(point.length() <= 1.0 + 1e-6);
            let back = uniform_disk_concentric_to_square(point);
            prop_assert!((back - u).abs().max_element() < 1e-5, "{u} -> {point} -> {back}");
            let again = square_to_uniform_disk_concentric(back);
            prop_assert!((again - point).length() < 1e-5, "{point} -> {back} -> {again}");
        }
    }

    #[test]
    fn the_inverse_handles_the_diagonals_centre_and_rim() {
        let nearly_one = 1.0 - f32::EPSILON / 2.0;
        for u in [0.0, 0.25, 0.5, 0.75, nearly_one] {
            for v in [0.0, 0.25, 0.5, 0.75, nearly_one] {
                let u = Vec2::new(u, v);
                let point = square_to_uniform_disk_concentric(u);
                assert!(
                    point.is_finite() && point.length() <= 1.0 + 1e-6,
                    "{u} -> {point}"
                );
                let back = uniform_disk_concentric_to_square(point);
                assert!(
                    (back - u).abs().max_element() < 1e-5,
                    "{u} -> {point} -> {back}"
                );
            }
        }
        assert_eq!(
            uniform_disk_concentric_to_square(Vec2::ZERO),
            Vec2::splat(0.5)
        );
        assert!(uniform_disk_concentric_to_square(Vec2::new(-0.0, 1e-30)).is_finite());
    }
}
