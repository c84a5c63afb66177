//! Snapshot tests: chapter 5's scenes rendered small (64x48, 4 spp,
//! seed 1) with each time scheme, stored under `tests/snapshots/` as a
//! short text (hash of the exact bytes, mean, thumbnail) beside a PNG; a
//! change writes the new and old images and their difference under
//! `target/tmp/snapshot-failures/`. Review changes with `cargo insta review`.

use common::check::snapshot_settings;
use common::render::Progress;
use common::scene::Scene;
use motion_blur::MotionBlurFlags;
use std::path::Path;

/// Renders `scene_file` with the chapter's `flags` at the snapshot
/// settings and checks it as `name`.
fn snapshot(name: &str, scene_file: &str, flags: &[&str]) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(scene_file);
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let flags: MotionBlurFlags = common::check::parse_flags("motion-blur", flags);
    let settings = flags
        .settings(&snapshot_settings(&scene.settings))
        .unwrap_or_else(|e| panic!("{e}"));
    let tracer = flags.tracer(&settings).unwrap_or_else(|e| panic!("{e}"));
    let render = motion_blur::render_with(&tracer, &scene, &settings, Progress::Quiet);
    let header = format!(
        "{scene_file} {flags:?} at {}x{}, {} spp, seed {}",
        settings.width, settings.height, settings.spp, settings.seed,
    );
    common::assert_render_snapshot!(name, header, &render.film);
}

#[test]
fn motion_seed_shared_pattern() {
    snapshot("motion_seed_shared_pattern", "motion-seed.toml", &[]);
}

#[test]
fn motion_seed_decorrelated() {
    snapshot(
        "motion_seed_decorrelated",
        "motion-seed.toml",
        &["--time-scheme", "decorrelated"],
    );
}

#[test]
fn motion_seed_two_spheres() {
    snapshot(
        "motion_seed_two_spheres",
        "motion-seed-two-spheres.toml",
        &[],
    );
}

#[test]
fn motion_soft_shadows() {
    snapshot("motion_soft_shadows", "motion-soft-shadows.toml", &[]);
}

#[test]
fn motion_soft_shadows_one_instant_per_pixel() {
    snapshot(
        "motion_soft_shadows_one_instant_per_pixel",
        "motion-soft-shadows.toml",
        &["--time-samples", "1"],
    );
}

#[test]
fn closing_scene() {
    snapshot("closing", "closing.toml", &[]);
}
