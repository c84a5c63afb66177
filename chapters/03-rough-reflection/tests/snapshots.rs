//! Snapshot tests: chapter 3's scenes rendered small (64x48, 4 spp,
//! seed 1) with each estimator and form, stored as text under
//! `tests/snapshots/`; review changes with `cargo insta review`.

use common::check::{snapshot_settings, snapshot_text};
use common::render::Progress;
use common::scene::Scene;
use rough_reflection::RoughReflectionFlags;
use std::path::Path;

fn snapshot(scene_file: &str, flags: &[&str]) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(scene_file);
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let settings = snapshot_settings(&scene.settings);
    let flags = parse(flags);
    let tracer = flags
        .tracer(settings.seed)
        .unwrap_or_else(|e| panic!("{e}"));
    let render = whitted::render_with(&tracer, &scene, &settings, Progress::Quiet);
    format!(
        "{scene_file} {flags:?} at {}x{}, {} spp, seed {}\n{}",
        settings.width,
        settings.height,
        settings.spp,
        settings.seed,
        snapshot_text(&render.film)
    )
}

fn parse(flags: &[&str]) -> RoughReflectionFlags {
    use clap::{Args, FromArgMatches};
    let command = RoughReflectionFlags::augment_args(clap::Command::new("rough-reflection"));
    let matches = command
        .try_get_matches_from(std::iter::once("rough-reflection").chain(flags.iter().copied()))
        .unwrap_or_else(|e| panic!("{e}"));
    RoughReflectionFlags::from_arg_matches(&matches).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn rough_reflection_importance() {
    insta::assert_snapshot!(snapshot("rough-reflection.toml", &[]));
}

#[test]
fn rough_reflection_uniform() {
    insta::assert_snapshot!(snapshot(
        "rough-reflection.toml",
        &["--gloss-estimator", "uniform"]
    ));
}

#[test]
fn rough_reflection_seed_16_rays() {
    insta::assert_snapshot!(snapshot(
        "rough-reflection.toml",
        &["--gloss-estimator", "seed", "--gloss-rays", "16"]
    ));
}

#[test]
fn rough_reflection_importance_4_rays() {
    insta::assert_snapshot!(snapshot("rough-reflection.toml", &["--gloss-rays", "4"]));
}
