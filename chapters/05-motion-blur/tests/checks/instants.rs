//! A motion-blurred render is the average of the scene at instants of the
//! shutter (the shutter integral, sampled the other way round): each of
//! [`INSTANTS`] batches renders the scene frozen at one uniformly random
//! instant (a zero-length shutter there), so their average is an unbiased
//! estimate of the blurred image with an honest batch-means variance.
//! (With 16 instants, as many as the blurred render's batches, a pixel
//! the sphere covers at one instant of 16 has a badly estimated variance,
//! and the reference's own noise alone gave mean relative errors of 2.4
//! to 2.9%; 64 instants halve that noise.) Chapter 5's
//! blurred render must agree with it under the tolerant test of the
//! reference tests (`common::check`): mean relative error, per-pixel
//! z-test, mean z and mean z².

use crate::support::{render, scene_file};
use common::check::{
    BATCHES, MAX_MEAN_RELATIVE_ERROR, MAX_MEAN_Z_SQUARED, MIN_Z_PASS_RATE, Z_THRESHOLD, max_mean_z,
    render_in_batches,
};
use common::render::RenderSettings;
use common::sampling::PixelRng;
use common::scene::{Scene, Shutter};
use common::stats::{image_metrics, z_test};
use motion_blur::{MotionBlur, TimeScheme};

/// Instants averaged for the reference, one per batch.
const INSTANTS: u32 = 64;

/// `scene` frozen at one instant, uniform over its shutter, chosen by the
/// batch's seed.
fn at_random_instant(scene: &Scene, seed: u64) -> Scene {
    let shutter = scene.camera.shutter;
    // Computed here, not by `Shutter::time`, which the tested render uses.
    let u = PixelRng::for_pixel(seed, 0, 0).uniform();
    let instant = shutter.open + u * (shutter.close - shutter.open);
    let mut frozen = scene.clone();
    frozen.camera.shutter = Shutter {
        open: instant,
        close: instant,
    };
    frozen
}

// ANCHOR: average_of_instants
fn check_against_instants(scene_name: &str, tracer: &MotionBlur, instants_spp: u32) {
    let (scene, _) = scene_file(scene_name);
    let blurred_settings = RenderSettings {
        width: 48,
        height: 36,
        spp: 256,
        seed: 7,
        ..scene.settings
    };
    let blurred = render_in_batches(&blurred_settings, BATCHES, |batch| {
        render(tracer, &scene, batch)
    });
    // Each instant's render has many samples, so that most of the spread
    // between batches is the spread between instants.
    let instants_settings = RenderSettings {
        spp: instants_spp * INSTANTS,
        seed: 1_000_003,
        ..blurred_settings
    };
    let instants = render_in_batches(&instants_settings, INSTANTS, |batch| {
        let frozen = at_random_instant(&scene, batch.seed);
        render(&MotionBlur::default(), &frozen, batch)
    });
    let metrics = image_metrics(&blurred.pixels, &instants.pixels);
    let z = z_test(
        &blurred.pixels,
        &blurred.variance,
        &instants.pixels,
        &instants.variance,
        Z_THRESHOLD,
    );
    let report = format!(
        "{scene_name}, {:?}: mean relative error {:.4}, z pass rate {:.4}, trimmed mean z {:.3} \
         (limit ±{:.3}), trimmed mean z² {:.3}",
        tracer.time_scheme,
        metrics.mean_relative_error,
        z.pass_rate,
        z.trimmed_mean_z,
        max_mean_z(z.trimmed_count),
        z.trimmed_mean_z_squared
    );
    assert!(
        metrics.mean_relative_error <= MAX_MEAN_RELATIVE_ERROR
            && z.pass_rate >= MIN_Z_PASS_RATE
            && z.trimmed_mean_z.abs() <= max_mean_z(z.trimmed_count)
            && z.trimmed_mean_z_squared <= MAX_MEAN_Z_SQUARED,
        "{report}"
    );
    println!("{report}");
}
// ANCHOR_END: average_of_instants

#[test]
fn the_blurred_sphere_is_the_average_of_its_instants() {
    check_against_instants("motion-seed.toml", &MotionBlur::default(), 16);
}

#[test]
fn the_blurred_shadow_is_the_average_of_its_instants() {
    check_against_instants("motion-soft-shadows.toml", &MotionBlur::default(), 16);
}

#[test]
fn the_shared_pattern_is_the_average_of_its_instants() {
    let tracer = MotionBlur {
        time_scheme: TimeScheme::SharedPattern,
        ..MotionBlur::default()
    };
    check_against_instants("motion-seed-two-spheres.toml", &tracer, 16);
}
