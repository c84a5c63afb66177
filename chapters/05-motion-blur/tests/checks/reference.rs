//! The tolerant reference tests of chapter 5 (see `common::check`): the
//! moving sphere under a rectangle light and the closing scene, rendered
//! at 256 spp in 16 batches, against one converged 4096-spp reference each
//! (the shared pattern against the decorrelated scheme's: both are
//! unbiased).
//!
//! Regenerate the references with
//! `DRT_WRITE_REFERENCES=1 cargo test -p motion-blur --test checks reference::`.

use crate::support::scene_file;
use common::check::{assert_batches_match_reference, reference_test_settings};
use common::render::Progress;
use motion_blur::{MotionBlur, TimeScheme};
use std::path::Path;

fn check(scene_name: &str, reference_name: &str, tracer: &MotionBlur, label: &str) {
    let (scene, _) = scene_file(scene_name);
    let (settings, reference_settings) = reference_test_settings(&scene.settings);
    assert_batches_match_reference(
        Path::new(env!("CARGO_MANIFEST_DIR")),
        Path::new(env!("CARGO_TARGET_TMPDIR")),
        reference_name,
        label,
        (&settings, &reference_settings),
        |batch| motion_blur::render_with(tracer, &scene, batch, Progress::Quiet).film,
        |batch| motion_blur::render(&scene, batch, Progress::Quiet).film,
    );
}

#[test]
fn the_blurred_soft_shadow_matches_the_reference() {
    check(
        "motion-soft-shadows.toml",
        "motion-soft-shadows",
        &MotionBlur::default(),
        "decorrelated",
    );
}

#[test]
fn the_shared_pattern_matches_the_same_reference() {
    let tracer = MotionBlur {
        time_scheme: TimeScheme::SharedPattern,
        ..MotionBlur::default()
    };
    check(
        "motion-soft-shadows.toml",
        "motion-soft-shadows",
        &tracer,
        "shared-pattern",
    );
}

#[test]
fn the_closing_scene_matches_the_reference() {
    check("closing.toml", "closing", &MotionBlur::default(), "closing");
}
