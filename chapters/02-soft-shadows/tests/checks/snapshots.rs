//! Snapshot tests: chapter 2's scenes rendered small (64x48, 4 spp,
//! seed 1) with each strategy and stored under `tests/snapshots/` as a
//! short text (hash of the exact bytes, mean, thumbnail) beside a PNG; a
//! change writes the new and old images and their difference under
//! `target/tmp/snapshot-failures/`. Review changes with `cargo insta review`.

use common::check::snapshot_settings;
use common::render::Progress;
use common::scene::Scene;
use soft_shadows::SoftShadowFlags;
use std::path::Path;

/// Renders `scene_file` with the chapter's `flags` at the snapshot
/// settings and checks it as `name`.
fn snapshot(name: &str, scene_file: &str, flags: &[&str]) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(scene_file);
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let settings = snapshot_settings(&scene.settings);
    let flags: SoftShadowFlags = common::check::parse_flags("soft-shadows", flags);
    let tracer = flags.tracer(&settings).unwrap_or_else(|e| panic!("{e}"));
    let render = whitted::render_with(&tracer, &scene, &settings, Progress::Quiet);
    let header = format!(
        "{scene_file} {flags:?} at {}x{}, {} spp, seed {}",
        settings.width, settings.height, settings.spp, settings.seed,
    );
    common::assert_render_snapshot!(name, header, &render.film);
}

#[test]
fn soft_shadows_solid_angle() {
    snapshot(
        "soft_shadows_solid_angle",
        "soft-shadows.toml",
        &["--light-sampling", "solid_angle"],
    );
}

/// The default: solid angle near the light, area far from it; under the
/// near light, where it mixes the two.
#[test]
fn soft_shadows_near_adaptive() {
    snapshot("soft_shadows_near_adaptive", "soft-shadows-near.toml", &[]);
}

#[test]
fn soft_shadows_area() {
    snapshot(
        "soft_shadows_area",
        "soft-shadows.toml",
        &["--light-sampling", "area"],
    );
}

#[test]
fn seed_random_jitter() {
    snapshot(
        "seed_random_jitter",
        "soft-shadows-seed.toml",
        &[
            "--light-sampling",
            "area",
            "--shadow-rays",
            "16",
            "--shadow-jitter",
            "random_jitter",
        ],
    );
}

#[test]
fn seed_constant_jitter() {
    snapshot(
        "seed_constant_jitter",
        "soft-shadows-seed.toml",
        &[
            "--light-sampling",
            "area",
            "--shadow-rays",
            "16",
            "--shadow-jitter",
            "constant_jitter",
        ],
    );
}

#[test]
fn zero_size_light() {
    snapshot("zero_size_light", "soft-shadows-point.toml", &[]);
}
