//! The tolerant reference test of chapter 2: each strategy and estimator,
//! at 256 spp, compared statistically with one converged 4096-spp
//! reference of the chapter's scene (see `common::check`), all rendered in
//! independently seeded batches so that the variances are honest. They
//! must all converge to the same image, and small changes to the scene
//! must fail; regenerate the reference with
//! `DRT_WRITE_REFERENCES=1 cargo test -p soft-shadows --test checks reference::`.

use common::check::{BATCHES, check_against_reference, reference_test_settings, render_in_batches};
use common::film::Film;
use common::light::RectangleLight;
use common::render::{Progress, RenderSettings};
use common::sampling::{SamplerKind, ShadowJitter, ShadowPattern};
use common::scene::Scene;
use soft_shadows::{Estimator, LightSampling, SoftShadows};
use std::path::Path;

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn load_scene() -> Scene {
    Scene::load(&manifest().join("../../scenes/soft-shadows.toml"))
        .unwrap_or_else(|e| panic!("{e}"))
}

fn render_batched(tracer: &SoftShadows, scene: &Scene, settings: &RenderSettings) -> Film {
    render_in_batches(settings, BATCHES, |batch| {
        whitted::render_with(tracer, scene, batch, Progress::Quiet).film
    })
}

fn compare(tracer: &SoftShadows, scene: &Scene, label: &str) -> Result<String, String> {
    compare_with(tracer, scene, label, |settings| settings)
}

fn compare_with(
    tracer: &SoftShadows,
    scene: &Scene,
    label: &str,
    adapt: impl Fn(RenderSettings) -> RenderSettings,
) -> Result<String, String> {
    let (settings, reference_settings) = reference_test_settings(&scene.settings);
    let settings = adapt(settings);
    let render = render_batched(tracer, scene, &settings);
    check_against_reference(
        "soft-shadows",
        &render,
        &manifest().join("tests/references"),
        &Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("reference-failures-{label}")),
        || render_batched(&solid_angle(), scene, &reference_settings),
    )
}

fn check(tracer: &SoftShadows, label: &str) {
    match compare(tracer, &load_scene(), label) {
        Ok(report) => println!("{label}: {report}"),
        Err(report) => panic!("{label}: {report}"),
    }
}

/// Solid-angle sampling alone, the estimator with the least noise per
/// sample, which the small changes below are checked with.
fn solid_angle() -> SoftShadows {
    SoftShadows {
        light_sampling: LightSampling::SolidAngle,
        estimator: Estimator::CameraSample,
    }
}

#[test]
fn solid_angle_sampling_matches_the_reference() {
    check(&solid_angle(), "solid-angle");
}

/// The default, adaptive light sampling (under this scene's light it
/// samples by area nearly everywhere).
#[test]
fn the_default_matches_the_reference() {
    check(&SoftShadows::default(), "default");
}

/// Adaptive sampling (`--adaptive-spp`, common's `render::adaptive`): each
/// batch of 16 samples per pixel is a pilot of 4 and 12 more per pixel on
/// average, shared by the pilot's neighbours' noise. Its pixel averages
/// must be as unbiased as the uniform render's.
/// With Sobol points the second pass continues the pilot's sequence.
#[test]
fn adaptive_sampling_matches_the_reference() {
    for sampler in [SamplerKind::Stratified, SamplerKind::Sobol] {
        let label = format!("adaptive-{sampler}");
        let adaptive = |settings| RenderSettings {
            adaptive_spp: true,
            sampler,
            ..settings
        };
        match compare_with(&SoftShadows::default(), &load_scene(), &label, adaptive) {
            Ok(report) => println!("{label}: {report}"),
            Err(report) => panic!("{label}: {report}"),
        }
    }
}

#[test]
fn area_sampling_matches_the_reference() {
    let tracer = SoftShadows {
        light_sampling: LightSampling::Area,
        estimator: Estimator::CameraSample,
    };
    check(&tracer, "area");
}

#[test]
fn the_seeds_random_jitter_matches_the_reference() {
    let pattern = ShadowPattern::new(ShadowJitter::RandomJitter, 4, 7);
    let tracer = SoftShadows {
        light_sampling: LightSampling::Area,
        estimator: Estimator::ShadowRays(pattern),
    };
    check(&tracer, "random-jitter");
}

/// Small changes to the scene that a learner's slip could make, each of
/// which the reference test must reject: the area light 0.5% too bright, a
/// sphere radius 1% off, the light moved by 1 cm, a field of view 0.05°
/// off. The unchanged scene passes (the tests above). Rendered by
/// solid-angle sampling: by area, whose estimates are noisier at points
/// near the light, the light moved by 1 cm passes (measured: trimmed mean
/// z -0.003, z-test pass rate 0.998).
#[test]
fn small_scene_changes_fail_the_check() {
    let scene = load_scene();
    let mut mutants: Vec<(&str, Scene)> = Vec::new();
    let mut brighter = scene.clone();
    brighter.rectangle_lights[0].radiance *= 1.005;
    brighter.rectangle_lights[0].normal_intensity *= 1.005;
    mutants.push(("light radiance +0.5%", brighter));
    let mut larger = scene.clone();
    // The largest sphere, the green one (radius 0.8, about 6 pixels).
    larger.spheres[1].shape.radius *= 1.01;
    mutants.push(("sphere radius +1%", larger));
    let mut moved = scene.clone();
    let light = moved.rectangle_lights[0];
    let mut rectangle = light.rectangle;
    rectangle.corner.x += 0.01;
    // Through `new`, which derives the light's sampling frame again.
    moved.rectangle_lights[0] = RectangleLight::new(
        rectangle,
        light.radiance,
        light.normal_intensity,
        light.area,
    );
    mutants.push(("light moved 1 cm", moved));
    let mut wider = scene.clone();
    wider.camera.fov_degrees += 0.05;
    mutants.push(("fov +0.05 degrees", wider));
    for (label, mutant) in &mutants {
        match compare(&solid_angle(), mutant, "mutant") {
            Ok(report) => panic!("{label} passed the reference test: {report}"),
            Err(report) => println!("{label} rejected: {report}"),
        }
    }
}
