//! Snapshot tests: every chapter-1 scene rendered small (64x48, 4 spp,
//! seed 1) and stored under `tests/snapshots/` as a short text (the hash
//! of the image's exact bytes, its mean and a thumbnail) beside the image
//! as a PNG. Any change to an image fails with the new and old images and
//! their difference written under `target/tmp/snapshot-failures/`, and a
//! text diff to review with `cargo insta review`.

use common::check::snapshot_settings;
use common::render::Progress;
use common::scene::Scene;
use std::path::Path;

/// Renders `scene_file` at the snapshot settings and checks it as `name`.
fn snapshot(name: &str, scene_file: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(scene_file);
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let settings = snapshot_settings(&scene.settings);
    let render = whitted::render(&scene, &settings, Progress::Quiet);
    let header = format!(
        "{scene_file} at {}x{}, {} spp, seed {}, max depth {}",
        settings.width, settings.height, settings.spp, settings.seed, settings.max_depth,
    );
    common::assert_render_snapshot!(name, header, &render.film);
}

#[test]
fn whitted_homage() {
    snapshot("whitted_homage", "whitted.toml");
}

#[test]
fn textured() {
    snapshot("textured", "textured.toml");
}

#[test]
fn diffuse_plane() {
    snapshot("diffuse_plane", "tests/diffuse_plane.toml");
}

#[test]
fn hard_cases() {
    snapshot("hard_cases", "tests/hard_cases.toml");
}
