//! The tolerant reference tests of chapter 3 (see `common::check`):
//!
//! - the showcase scene, by importance sampling in both forms at 64 spp,
//!   against one converged 4096-spp reference (the uniform estimator is
//!   unbiased too, but its weights, up to `n + 1`, need far more samples:
//!   the furnace tests check it where it converges);
//! - the limit `n → ∞`: chapter 1's scene with every mirror and glass lobe
//!   at exponent 10⁶, rendered by chapter 3, against chapter 1's own
//!   converged render of the perfect scene.
//!
//! Regenerate the references with
//! `DRT_WRITE_REFERENCES=1 cargo test -p rough-reflection --test checks reference::`.

use crate::support::{scene_file, with_sharp_lobes};
use common::check::{assert_batches_match_reference, reference_test_settings};
use common::render::Progress;
use common::render::RenderSettings;
use common::scene::Scene;
use rough_reflection::{GlossRays, RoughReflection};
use std::path::Path;

fn check(
    name: &str,
    scene: &Scene,
    tracer: &RoughReflection,
    reference: impl FnMut(&RenderSettings) -> common::film::Film,
    label: &str,
) {
    let (mut settings, reference_settings) = reference_test_settings(&scene.settings);
    if let GlossRays::Split { strata_per_axis } = tracer.gloss_rays {
        // k² rays at every rough hit: a k²-th of the camera samples gives
        // each pixel as many first-bounce lobe rays as the one-ray test,
        // and the ray tree below them stays within the same budget, so the
        // test takes seconds rather than most of a minute.
        settings.spp /= strata_per_axis * strata_per_axis;
    }
    assert_batches_match_reference(
        Path::new(env!("CARGO_MANIFEST_DIR")),
        Path::new(env!("CARGO_TARGET_TMPDIR")),
        name,
        label,
        (&settings, &reference_settings),
        |batch| whitted::render_with(tracer, scene, batch, Progress::Quiet).film,
        reference,
    );
}

fn showcase(tracer: &RoughReflection, label: &str) {
    let (scene, _) = scene_file("rough-reflection.toml");
    let reference =
        |batch: &RenderSettings| rough_reflection::render(&scene, batch, Progress::Quiet).film;
    check("rough-reflection", &scene, tracer, reference, label);
}

#[test]
fn importance_sampling_matches_the_reference() {
    showcase(&RoughReflection::default(), "importance");
}

#[test]
fn importance_sampling_split_into_4_rays_matches_the_reference() {
    let tracer = RoughReflection {
        gloss_rays: GlossRays::Split { strata_per_axis: 2 },
        ..RoughReflection::default()
    };
    showcase(&tracer, "importance-4-rays");
}

// ANCHOR: sharp_limit
/// At `n = 10⁶` the lobes are a few milliradians wide: chapter 3's image of
/// chapter 1's scene must match chapter 1's perfect mirror and glass.
#[test]
fn sharp_lobes_converge_to_chapter_1s_mirror_and_glass() {
    let (_, text) = scene_file("whitted.toml");
    // Closer, so that the two spheres fill most of the image.
    let text = text.replace("fov = 38", "fov = 17");
    let perfect =
        Scene::parse(&text, Path::new("whitted-close.toml")).unwrap_or_else(|e| panic!("{e}"));
    let rough = with_sharp_lobes(&text);
    let reference = |batch: &RenderSettings| whitted::render(&perfect, batch, Progress::Quiet).film;
    check(
        "whitted-sharp-limit",
        &rough,
        &RoughReflection::default(),
        reference,
        "sharp-limit",
    );
}
// ANCHOR_END: sharp_limit
