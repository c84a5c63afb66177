//! Chapter 2's light sampling against Lambert's closed form for the
//! irradiance from a rectangle: the formula itself checked in its limits,
//! each strategy's estimator mean within a Sidak-corrected number of
//! standard errors over random configurations, and the hard cases.

use crate::support::{lambert_irradiance, mean_and_standard_error, sidak_critical_z};
use common::light::RectangleLight;
use common::math::{Vec2, Vec3A};
use common::sampling::PixelRng;
use common::shapes::Rectangle;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};
use soft_shadows::{LightSampler, LightSampling};
use std::f64::consts::PI;

/// Random configurations, each compared for every strategy.
const CASES: u32 = 64;
/// The proptest's comparisons: every strategy in every configuration.
const COMPARISONS: usize = LightSampling::ALL.len() * CASES as usize;
/// Light samples per estimate.
const SAMPLES: usize = 20_000;
/// Family-wise significance of the proptest's comparisons.
const ALPHA: f64 = 0.01;

fn light(corner: Vec3A, edge_u: Vec3A, edge_v: Vec3A, radiance: f32) -> RectangleLight {
    let rectangle = Rectangle::new(corner, edge_u, edge_v);
    let area = rectangle.area();
    RectangleLight::new(
        rectangle,
        Vec3A::splat(radiance),
        Vec3A::splat(radiance * area),
        area,
    )
}

/// A light of `width × height` in the plane y = 0 facing down (−y).
fn facing_down(width: f32, height: f32, radiance: f32) -> RectangleLight {
    // edge_u × edge_v = z × x = +y would face up; x × z = −y faces down.
    light(
        Vec3A::new(-width / 2.0, 0.0, -height / 2.0),
        Vec3A::new(width, 0.0, 0.0),
        Vec3A::new(0.0, 0.0, height),
        radiance,
    )
}

/// `SAMPLES` single-sample irradiance estimates `L cos θ / p_ω` (the
/// tracer's integrand without the BRDF and the shadow ray), from
/// independent uniform numbers.
fn estimates(
    light: &RectangleLight,
    strategy: LightSampling,
    reference: Vec3A,
    normal: Vec3A,
    seed: u64,
) -> Vec<f64> {
    let Some(sampler) = LightSampler::new(light, strategy, reference) else {
        return vec![0.0; SAMPLES];
    };
    let mut rng = PixelRng::for_pixel(seed, 0, 0);
    (0..SAMPLES)
        .map(|_| {
            let u = Vec2::new(rng.uniform(), rng.uniform());
            let Some(sample) = sampler.sample(u) else {
                return 0.0;
            };
            assert!(sample.inverse_pdf.is_finite() && sample.inverse_pdf > 0.0);
            assert!(sample.point.is_finite());
            let direction = (sample.point - reference).normalize();
            let cos_theta = normal.dot(direction).max(0.0);
            let value = light.radiance.x * cos_theta * sample.inverse_pdf;
            assert!(value.is_finite(), "{sample:?}");
            value as f64
        })
        .collect()
}

/// Whether the estimates' mean agrees with `exact` within `z` standard
/// errors, plus 1e-4 relative for `f32` rounding of the estimator.
fn agrees(values: &[f64], exact: f64, z: f64) -> Result<(), String> {
    let (mean, standard_error) = mean_and_standard_error(values);
    let tolerance = z * standard_error + 1e-4 * exact.abs() + 1e-12;
    if (mean - exact).abs() <= tolerance {
        Ok(())
    } else {
        Err(format!(
            "mean {mean:e} vs exact {exact:e}: {:.2} standard errors of {standard_error:e} (limit {z:.2})",
            (mean - exact).abs() / standard_error
        ))
    }
}

#[test]
fn lambert_formula_limits() {
    // Under the centre of a huge light, E -> π L (the whole hemisphere).
    let huge = facing_down(1e5, 1e5, 2.0);
    let e = lambert_irradiance(&huge, Vec3A::new(0.0, -1.0, 0.0), Vec3A::Y);
    assert!((e - 2.0 * PI).abs() < 1e-4, "{e}");
    // A small light at distance d: L A cos θ cos θ' / d².
    let small = light(
        Vec3A::ZERO,
        Vec3A::new(1e-3, 0.0, 0.0),
        Vec3A::new(0.0, 1e-3, 0.0),
        3.0,
    );
    // It faces +z; the point is at 45 degrees in front, its normal tilted.
    let reference = Vec3A::new(2.0, 0.0, 2.0);
    let normal = Vec3A::new(-1.0, 0.0, 0.0);
    let d2 = 8.0f64;
    let (cos_light, cos_surface) = (0.5f64.sqrt(), 0.5f64.sqrt());
    let expected = 3.0 * 1e-6 * cos_light * cos_surface / d2;
    let e = lambert_irradiance(&small, reference, normal);
    assert!((e / expected - 1.0).abs() < 1e-3, "{e} vs {expected}");
    // From behind, nothing; turning the surface away, nothing.
    assert_eq!(lambert_irradiance(&small, -reference, normal), 0.0);
    assert_eq!(lambert_irradiance(&small, reference, -normal), 0.0);
    // A light straddling the horizon: the clipped half of a symmetric light.
    let e_half = lambert_irradiance(&huge, Vec3A::new(0.0, -1.0, 0.0), Vec3A::X);
    assert!((e_half - 2.0 * PI / 2.0).abs() < 1e-3, "{e_half}");
}

fn config() -> Config {
    Config {
        cases: CASES,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(2),
        failure_persistence: None,
        max_shrink_iters: 0,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config())]

    /// Random lights (edges 0.01 to 10), points in front of them at heights
    /// from 1e-2 to 10 light sizes (very near to far), beside the light or
    /// over it, and normals in any direction (so the light may be grazing,
    /// straddle the horizon or be below it). Each strategy's mean of
    /// 20 000 estimates must lie within z standard errors of Lambert's
    /// formula, z Sidak-corrected for 3 x 64 comparisons at a family-wise
    /// alpha of 0.01 (z = 4.04).
    #[test]
    fn each_strategy_is_unbiased(
        log_width in -2.0f32..1.0,
        log_height in -2.0f32..1.0,
        offset in prop::array::uniform2(-2.0f32..3.0),
        log_distance in -2.0f32..1.0,
        normal in prop::array::uniform3(-1.0f32..1.0),
        radiance in 0.1f32..10.0,
    ) {
        let (width, height) = (10f32.powf(log_width), 10f32.powf(log_height));
        let light = facing_down(width, height, radiance);
        let size = width.max(height);
        let reference = Vec3A::new(
            (offset[0] - 0.5) * width,
            -10f32.powf(log_distance) * size,
            (offset[1] - 0.5) * height,
        );
        let normal = Vec3A::from(normal);
        prop_assume!(normal.length() > 1e-2);
        let normal = normal.normalize();
        let exact = lambert_irradiance(&light, reference, normal);
        let z = sidak_critical_z(ALPHA, COMPARISONS);
        for (index, strategy) in LightSampling::ALL.into_iter().enumerate() {
            let seed = 1000 + index as u64 + (reference.x.to_bits() as u64) * 7;
            let values = estimates(&light, strategy, reference, normal, seed);
            prop_assert!(agrees(&values, exact, z).is_ok(), "{strategy:?}: {}", agrees(&values, exact, z).unwrap_err());
        }
    }
}

#[test]
fn the_sidak_correction_is_as_stated() {
    let z = sidak_critical_z(ALPHA, COMPARISONS);
    assert!((z - 4.04).abs() < 0.01, "{z}");
}

/// The hard cases, each at a fixed seed; z for 3 strategies x 5 comparisons.
#[test]
fn hard_cases() {
    let z = sidak_critical_z(ALPHA, LightSampling::ALL.len() * 5);
    for strategy in LightSampling::ALL {
        let unit = facing_down(1.0, 1.0, 1.0);
        // In the light's plane, beside it or inside it: no light, no NaN.
        for reference in [Vec3A::new(2.0, 0.0, 0.0), Vec3A::new(0.1, 0.0, 0.2)] {
            assert!(LightSampler::new(&unit, strategy, reference).is_none());
            assert_eq!(lambert_irradiance(&unit, reference, Vec3A::Y), 0.0);
        }
        // Behind the light: none.
        assert!(LightSampler::new(&unit, strategy, Vec3A::new(0.0, 1.0, 0.0)).is_none());
        // A light of 1e-4 at distance 1, and of 1e3 at distance 1.
        let cases = [
            (facing_down(1e-4, 1e-4, 5.0), Vec3A::new(0.3, -1.0, 0.2)),
            (facing_down(1e3, 1e3, 5.0), Vec3A::new(0.3, -1.0, 0.2)),
            // Very near: 1e-3 below a unit light's centre.
            (unit, Vec3A::new(0.0, -1e-3, 0.0)),
            // Very far: a unit light 1e4 away.
            (unit, Vec3A::new(30.0, -1e4, 0.0)),
            // Beside its plane: 1e-3 below it, beyond an edge.
            (unit, Vec3A::new(0.9, -1e-3, 0.0)),
        ];
        for (index, (light, reference)) in cases.into_iter().enumerate() {
            // The point beside the plane faces the light's edge.
            let normal = if index == 4 {
                Vec3A::new(-1.0, 0.3, 0.0).normalize()
            } else {
                Vec3A::new(0.2, 1.0, -0.1).normalize()
            };
            let exact = lambert_irradiance(&light, reference, normal);
            assert!(exact > 0.0);
            let values = estimates(&light, strategy, reference, normal, 77 + index as u64);
            if strategy == LightSampling::Area && area_sampling_cannot(index) {
                // Finite (checked in `estimates`), not biased high, and at
                // least half of what the part of the light the samples do
                // resolve gives (see `resolved_irradiance`): an estimator
                // that returned zero, or lost the light's far parts, would
                // fail. (Measured at these seeds: the means are 85 and 857
                // times that bound, the exact values 617 times.)
                let (mean, standard_error) = mean_and_standard_error(&values);
                assert!(
                    mean <= exact + z * standard_error,
                    "{strategy:?}, case {index}: {mean:e} above {exact:e}"
                );
                let resolved = resolved_irradiance(&light, reference, normal);
                assert!(
                    resolved > 0.0 && mean >= 0.5 * resolved,
                    "{strategy:?}, case {index}: {mean:e} below half of {resolved:e}"
                );
                continue;
            }
            if let Err(message) = agrees(&values, exact, z) {
                panic!("{strategy:?}, case {index}: {message}");
            }
        }
    }
}

/// Lambert's formula for a tiny light agrees with the small-source
/// approximation `L A cos θ cos θ_light / d²`.
#[test]
fn a_tiny_light_matches_the_small_source_formula() {
    let small = facing_down(1e-4, 1e-4, 5.0);
    let reference = Vec3A::new(0.3, -1.0, 0.2);
    let d = reference.length() as f64;
    let exact = 5.0 * 1e-8 * (1.0 / d) * (normal_dot(reference) / d) / (d * d);
    let lambert = lambert_irradiance(&small, reference, Vec3A::new(0.2, 1.0, -0.1).normalize());
    assert!((lambert / exact - 1.0).abs() < 1e-3, "{lambert} vs {exact}");
}

/// The hard cases whose mean area sampling cannot estimate from 20 000
/// samples: under the 1e3 light at distance 1, and 1e-3 under the unit
/// light, nearly all the irradiance comes from a patch of the light of
/// relative area about 1e-6, which no sample hits, while the samples
/// elsewhere make the standard error look small. Unbiased but with a huge,
/// skewed variance: the reason for solid-angle sampling.
fn area_sampling_cannot(case: usize) -> bool {
    matches!(case, 1 | 2)
}

/// The irradiance from the light without a square patch around the foot
/// of the perpendicular from `reference`, 20 sample spacings `√(A / N)`
/// wide. Outside it the integrand varies slowly on the scale of the
/// samples (its relative standard error from `SAMPLES` uniform samples is
/// about 1 / (patch radius in spacings) = 10%), so their mean is at least
/// this, less noise, plus whatever the few samples inside the patch add.
fn resolved_irradiance(light: &RectangleLight, reference: Vec3A, normal: Vec3A) -> f64 {
    let rectangle = light.rectangle;
    let side = 20.0 * (light.area / SAMPLES as f32).sqrt();
    let (low, high) = (
        rectangle.corner,
        rectangle.corner + rectangle.edge_u + rectangle.edge_v,
    );
    let clamp = |value: f32, a: f32, b: f32| value.clamp(a.min(b), a.max(b));
    let (x0, x1) = (
        clamp(reference.x - side / 2.0, low.x, high.x),
        clamp(reference.x + side / 2.0, low.x, high.x),
    );
    let (z0, z1) = (
        clamp(reference.z - side / 2.0, low.z, high.z),
        clamp(reference.z + side / 2.0, low.z, high.z),
    );
    let patch = self::light(
        Vec3A::new(x0, rectangle.corner.y, z0),
        Vec3A::new(x1 - x0, 0.0, 0.0),
        Vec3A::new(0.0, 0.0, z1 - z0),
        light.radiance.x,
    );
    lambert_irradiance(light, reference, normal) - lambert_irradiance(&patch, reference, normal)
}

/// `n · (−reference)` for the hard cases' normal.
fn normal_dot(reference: Vec3A) -> f64 {
    Vec3A::new(0.2, 1.0, -0.1).normalize().dot(-reference) as f64
}

/// Extreme sample numbers never give NaN or infinity.
#[test]
fn extreme_sample_numbers_stay_finite() {
    let ends = [0.0, 1e-7, 0.5, 1.0 - f32::EPSILON / 2.0];
    for light in [facing_down(1e-4, 1e3, 1.0), facing_down(1e3, 1e-4, 1.0)] {
        for reference in [
            Vec3A::new(0.0, -1e-4, 0.0),
            Vec3A::new(1e3, -1.0, 0.0),
            Vec3A::new(0.0, -1e5, 0.0),
        ] {
            for strategy in LightSampling::ALL {
                let Some(sampler) = LightSampler::new(&light, strategy, reference) else {
                    continue;
                };
                for x in ends {
                    for y in ends {
                        if let Some(sample) = sampler.sample(Vec2::new(x, y)) {
                            assert!(sample.point.is_finite() && sample.inverse_pdf.is_finite());
                        }
                    }
                }
            }
        }
    }
}
