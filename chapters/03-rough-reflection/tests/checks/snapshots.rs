//! Snapshot tests: chapter 3's scenes rendered small (64x48, 4 spp,
//! seed 1) with each estimator and form, stored under `tests/snapshots/` as
//! a short text (hash of the exact bytes, mean, thumbnail) beside a PNG; a
//! change writes the new and old images and their difference under
//! `target/tmp/snapshot-failures/`. Review changes with `cargo insta review`.

use common::check::snapshot_settings;
use common::render::Progress;
use common::scene::Scene;
use rough_reflection::RoughReflectionFlags;
use std::path::Path;

/// Renders `scene_file` with the chapter's `flags` at the snapshot
/// settings and checks it as `name`.
fn snapshot(name: &str, scene_file: &str, flags: &[&str]) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(scene_file);
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let settings = snapshot_settings(&scene.settings);
    let flags: RoughReflectionFlags = common::check::parse_flags("rough-reflection", flags);
    let tracer = flags.tracer(&settings).unwrap_or_else(|e| panic!("{e}"));
    let render = whitted::render_with(&tracer, &scene, &settings, Progress::Quiet);
    let header = format!(
        "{scene_file} {flags:?} at {}x{}, {} spp, seed {}",
        settings.width, settings.height, settings.spp, settings.seed,
    );
    common::assert_render_snapshot!(name, header, &render.film);
}

#[test]
fn rough_reflection_importance() {
    snapshot("rough_reflection_importance", "rough-reflection.toml", &[]);
}

#[test]
fn rough_reflection_uniform() {
    snapshot(
        "rough_reflection_uniform",
        "rough-reflection.toml",
        &["--gloss-estimator", "uniform"],
    );
}

#[test]
fn rough_reflection_seed_16_rays() {
    snapshot(
        "rough_reflection_seed_16_rays",
        "rough-reflection.toml",
        &["--gloss-estimator", "seed", "--gloss-rays", "16"],
    );
}

#[test]
fn rough_reflection_importance_4_rays() {
    snapshot(
        "rough_reflection_importance_4_rays",
        "rough-reflection.toml",
        &["--gloss-rays", "4"],
    );
}
