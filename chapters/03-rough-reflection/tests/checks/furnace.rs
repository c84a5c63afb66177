//! Furnace tests of chapter 3 (the reader's "check your work"): under a
//! uniform background of radiance `L_b`, a rough mirror of weight `k_r`
//! returns `k_r L_b` times the fraction of its lobe `p_n` that lies above
//! the surface, and a rough dielectric interface returns
//! `F L_b frac_R + (1 - F) L_b frac_T`: what the lobes lose below (or
//! above) the surface is lost, never renormalised. The fractions are
//! computed here by numerical quadrature in `f64`, independently of the
//! renderer's warps.
//!
//! Each case renders one pixel through a camera of a thousandth of a
//! degree, so every camera ray meets the surface at the same angle, with
//! the independent sampler, whose per-pixel variance estimate is honest.
//! A case passes when its error is within the Šidák-corrected critical
//! `|z|` of the pixel's standard error (family-wise significance 1%),
//! plus 1e-5 for rounding.

use common::optics::fresnel_dielectric;
use common::render::{Progress, Render, RenderSettings};
use common::sampling::SamplerKind;
use common::scene::Scene;
use rough_reflection::{GlossEstimator, GlossRays, RoughReflection};
use statrs::distribution::{ContinuousCDF, Normal};
use std::f64::consts::{FRAC_PI_2, PI};
use std::path::Path;

/// The background radiance and the mirror weight of every case.
const BACKGROUND: f64 = 0.5;
const MIRROR: f64 = 0.8;

/// Samples of each case's pixel.
const SPP: u32 = 1 << 14;

/// The exponents and the angles of the perfect direction from the normal,
/// in degrees, that the issue asks for.
const EXPONENTS: [f32; 7] = [0.0, 1.0, 10.0, 100.0, 1e3, 1e4, 1e6];
const ANGLES: [f64; 6] = [0.0, 30.0, 60.0, 80.0, 89.0, 89.9];

/// Every z-test of this file: the importance estimator's mirror cases, the
/// uniform estimator's (exponents up to 100), the splitting form's (three
/// angles, four exponents) and the glass cases (five exponents, three angles).
const Z_TESTS: usize = 7 * 6 + 4 * 6 + 4 * 3 + 5 * 3;

fn critical_z() -> f64 {
    let each = 1.0 - (1.0 - 0.01f64).powf(1.0 / Z_TESTS as f64);
    Normal::standard().inverse_cdf(1.0 - each / 2.0)
}

// ANCHOR: fraction_above
/// The fraction of the normalised lobe `cos^n` around an axis at `theta`
/// from the normal that lies above the surface, by the midpoint rule in the
/// polar angle `α` from the axis: `∫ (n + 1) cos^n α sin α g(α) dα`, with
/// `g(α)` the fraction of the circle of directions at `α` that lies above,
/// in closed form.
fn fraction_above(exponent: f64, theta: f64) -> f64 {
    // Beyond this angle the lobe holds less than 1e-12 of its mass.
    let one_minus_cos = -((1e-12f64).ln() / (exponent + 1.0)).exp_m1();
    let end = (2.0 * (0.5 * one_minus_cos).sqrt().asin()).min(FRAC_PI_2);
    let steps = 20_000;
    let width = end / steps as f64;
    let (sin_theta, cos_theta) = theta.sin_cos();
    let mut sum = 0.0;
    for step in 0..steps {
        let alpha = (step as f64 + 0.5) * width;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        // Above where cos α cos θ + sin α sin θ cos φ > 0.
        let above = if sin_alpha * sin_theta == 0.0 {
            if cos_alpha * cos_theta > 0.0 {
                1.0
            } else {
                0.0
            }
        } else {
            let threshold = -cos_alpha * cos_theta / (sin_alpha * sin_theta);
            threshold.clamp(-1.0, 1.0).acos() / PI
        };
        sum += (exponent + 1.0) * cos_alpha.powf(exponent) * sin_alpha * above;
    }
    sum * width
}
// ANCHOR_END: fraction_above

/// A scene of one infinite plane `y = 0` of `material` under (and over)
/// a uniform background, seen at `theta` degrees from its normal.
fn furnace(material: &str, theta_degrees: f64) -> Scene {
    let (sin, cos) = theta_degrees.to_radians().sin_cos();
    let source = format!(
        "background = {BACKGROUND}\n\
         [camera]\neye = [0, {}, {}]\nlook_at = [0, 0, 0]\nup = [1, 0, 0]\nfov = 0.001\n\
         [materials.m]\n{material}\n\
         [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"m\"\n",
        2.0 * cos,
        -2.0 * sin
    );
    Scene::parse(&source, Path::new("furnace.toml")).unwrap_or_else(|e| panic!("{e}"))
}

fn render_pixel(tracer: &RoughReflection, scene: &Scene, max_depth: u32) -> (f64, f64) {
    let settings = RenderSettings {
        width: 1,
        height: 1,
        spp: SPP,
        sampler: SamplerKind::Independent,
        max_depth,
        seed: 11,
        ..RenderSettings::default()
    };
    let render: Render = whitted::render_with(tracer, scene, &settings, Progress::Quiet);
    let (pixel, variance) = (render.film.pixels[0], render.film.variance[0]);
    assert!(
        pixel.is_finite() && variance.is_finite(),
        "{pixel} {variance}"
    );
    (pixel.x as f64, variance.x as f64)
}

/// Fails unless `mean` is within the critical `|z|` of `expected`. The
/// standard error is the pixel's own estimate, but never less than that of
/// a sample that is `scale` or 0 with the expected mean: the importance
/// estimator's in the mirror furnace, whose sample variance is 0 when a
/// lobe that loses 1e-5 of its mass happens to lose no sample.
fn assert_close(what: &str, (mean, variance): (f64, f64), expected: f64, scale: f64) {
    let p = (expected / scale).clamp(0.0, 1.0);
    let bernoulli = scale * scale * p * (1.0 - p) / SPP as f64;
    let tolerance = critical_z() * variance.max(bernoulli).sqrt() + 1e-5;
    assert!(
        (mean - expected).abs() <= tolerance,
        "{what}: rendered {mean:.6}, expected {expected:.6} (tolerance {tolerance:.2e})"
    );
}

fn tracer(estimator: GlossEstimator, gloss_rays: GlossRays) -> RoughReflection {
    RoughReflection {
        estimator,
        gloss_rays,
        ..RoughReflection::default()
    }
}

// ANCHOR: rough_mirror_furnace
#[test]
fn a_rough_mirror_returns_the_fraction_of_its_lobe_above_the_surface() {
    let importance = tracer(GlossEstimator::Importance, GlossRays::CameraSample);
    let uniform = tracer(GlossEstimator::Uniform, GlossRays::CameraSample);
    for exponent in EXPONENTS {
        for theta in ANGLES {
            let scene = furnace(
                &format!("mirror = {MIRROR}\nmirror_exponent = {exponent}"),
                theta,
            );
            let fraction = fraction_above(exponent as f64, theta.to_radians());
            let expected = MIRROR * BACKGROUND * fraction;
            let what = format!("n = {exponent}, R at {theta}°");
            assert_close(
                &what,
                render_pixel(&importance, &scene, 1),
                expected,
                MIRROR * BACKGROUND,
            );
            if exponent <= 100.0 {
                let what = format!("uniform, {what}");
                assert_close(
                    &what,
                    render_pixel(&uniform, &scene, 1),
                    expected,
                    MIRROR * BACKGROUND,
                );
            }
        }
    }
}
// ANCHOR_END: rough_mirror_furnace

#[test]
fn the_splitting_form_returns_the_same_fraction() {
    let split = tracer(
        GlossEstimator::Importance,
        GlossRays::Split { strata_per_axis: 4 },
    );
    for exponent in [0.0f32, 10.0, 1e3, 1e6] {
        for theta in [0.0, 60.0, 89.9] {
            let scene = furnace(
                &format!("mirror = {MIRROR}\nmirror_exponent = {exponent}"),
                theta,
            );
            let expected =
                MIRROR * BACKGROUND * fraction_above(exponent as f64, theta.to_radians());
            let what = format!("16 rays, n = {exponent}, R at {theta}°");
            assert_close(
                &what,
                render_pixel(&split, &scene, 1),
                expected,
                MIRROR * BACKGROUND,
            );
        }
    }
}

// ANCHOR: rough_glass_furnace
/// A rough dielectric interface: the reflected share `F` (Fresnel at the
/// perfect direction) loses what its lobe has below the surface, the
/// transmitted share `1 - F` what the lobe around `T` has above it.
#[test]
fn rough_glass_conserves_energy_up_to_the_lost_fractions() {
    let ior = 1.5f64;
    let importance = RoughReflection::default();
    for exponent in [0.0f32, 1.0, 10.0, 1e3, 1e6] {
        for theta in [0.0f64, 45.0, 85.0] {
            let material = format!(
                "transmission = 1\nfresnel = true\nior = {ior}\n\
                 mirror_exponent = {exponent}\ntransmission_exponent = {exponent}"
            );
            let scene = furnace(&material, theta);
            let theta = theta.to_radians();
            let reflectance = fresnel_dielectric(theta.cos() as f32, (1.0 / ior) as f32) as f64;
            let refracted = (theta.sin() / ior).asin();
            let expected = BACKGROUND
                * (reflectance * fraction_above(exponent as f64, theta)
                    + (1.0 - reflectance) * fraction_above(exponent as f64, refracted));
            let what = format!("glass n = {exponent}, at {:.0}°", theta.to_degrees());
            let rendered = render_pixel(&importance, &scene, 1);
            assert_close(&what, rendered, expected, BACKGROUND);
            assert!(
                rendered.0 <= BACKGROUND * (1.0 + 1e-5),
                "{what}: {rendered:?}"
            );
        }
    }
}
// ANCHOR_END: rough_glass_furnace

#[test]
fn the_quadrature_knows_its_closed_forms() {
    // R on the normal: the whole lobe is above.
    for exponent in [0.0, 1.0, 1e6] {
        assert!((fraction_above(exponent, 0.0) - 1.0).abs() < 1e-6);
    }
    // n = 0, the uniform hemisphere around R at θ: 1 - θ / π of it is
    // above (the lune between the two great circles).
    for theta in [0.3f64, 1.0, 1.5] {
        let exact = 1.0 - theta / PI;
        assert!((fraction_above(0.0, theta) - exact).abs() < 1e-6, "{theta}");
    }
    // n = 1 with R in the surface: the cosine lobe split in half.
    assert!((fraction_above(1.0, FRAC_PI_2) - 0.5).abs() < 1e-6);
}

#[test]
fn no_nan_for_the_sharpest_lobes_nor_at_grazing_angles() {
    for estimator in GlossEstimator::ALL {
        let tracer = tracer(estimator, GlossRays::CameraSample);
        for exponent in [0.0, 1e6, 1e7] {
            for theta in [89.99, 89.999] {
                let scene = furnace(&format!("mirror = 1\nmirror_exponent = {exponent}"), theta);
                let (pixel, _) = render_pixel(&tracer, &scene, 1);
                assert!(
                    (0.0..=BACKGROUND * 1.001).contains(&pixel)
                        || estimator == GlossEstimator::Uniform,
                    "{estimator:?} n = {exponent} at {theta}°: {pixel}"
                );
            }
        }
    }
}
