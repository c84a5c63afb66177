//! Snapshot tests: chapter 4's scenes rendered small (64x48, seed 1, 4 spp
//! or 16 for the 2005 project's 16 lens positions) with each lens and
//! estimator, stored under `tests/snapshots/` as a short text (hash of the
//! exact bytes, mean, thumbnail) beside a PNG; a change writes the new and
//! old images and their difference under `target/tmp/snapshot-failures/`.
//! Review changes with `cargo insta review`.

use common::check::snapshot_settings;
use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use depth_of_field::DepthOfFieldFlags;
use std::path::Path;

/// Renders `scene_file` with the chapter's `flags` at the snapshot
/// settings (at `spp` samples per pixel) and checks it as `name`.
fn snapshot(name: &str, scene_file: &str, spp: u32, flags: &[&str]) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(scene_file);
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let settings = RenderSettings {
        spp,
        ..snapshot_settings(&scene.settings)
    };
    let flags: DepthOfFieldFlags = common::check::parse_flags("depth-of-field", flags);
    let settings = flags.settings(&settings).unwrap_or_else(|e| panic!("{e}"));
    let tracer = flags.tracer(&settings).unwrap_or_else(|e| panic!("{e}"));
    let render = whitted::render_with(&tracer, &scene, &settings, Progress::Quiet);
    let header = format!(
        "{scene_file} {flags:?} at {}x{}, {} spp, seed {}",
        settings.width, settings.height, settings.spp, settings.seed,
    );
    common::assert_render_snapshot!(name, header, &render.film);
}

#[test]
fn thin_lens_disk() {
    snapshot("thin_lens_disk", "depth-of-field.toml", 4, &[]);
}

#[test]
fn thin_lens_square() {
    snapshot(
        "thin_lens_square",
        "depth-of-field.toml",
        4,
        &["--aperture", "square"],
    );
}

#[test]
fn thin_lens_sobol_lens_points() {
    snapshot(
        "thin_lens_sobol_lens_points",
        "depth-of-field.toml",
        4,
        &["--lens-sampler", "sobol"],
    );
}

#[test]
fn thin_lens_16_lens_positions() {
    snapshot(
        "thin_lens_16_lens_positions",
        "depth-of-field.toml",
        16,
        &["--lens-samples", "16"],
    );
}

#[test]
fn screen_lens_128_16_lens_positions() {
    snapshot(
        "screen_lens_128_16_lens_positions",
        "dof-seed-128.toml",
        16,
        &["--lens-samples", "16"],
    );
}

#[test]
fn screen_lens_160_16_lens_positions() {
    snapshot(
        "screen_lens_160_16_lens_positions",
        "dof-seed-160.toml",
        16,
        &["--lens-samples", "16"],
    );
}
