//! The `depth-of-field` binary: its own flags are checked before
//! rendering, it renders chapter 4's scenes with every lens and estimator,
//! and chapter 3 refuses a lens scene, naming chapter 4.

use common::cli::check_chapter;
use common::scene::Scene;
use std::path::Path;

fn scene_path(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name)
}

fn run(scene: &str, flags: &[&str]) -> (Option<i32>, String) {
    let binary = env!("CARGO_BIN_EXE_depth-of-field");
    common::check::run_tiny_render(binary, &scene_path(scene), flags)
}

#[test]
fn renders_with_every_lens_and_estimator() {
    for (scene, flags) in [
        ("depth-of-field.toml", &[][..]),
        ("depth-of-field.toml", &["--aperture", "square"]),
        ("depth-of-field.toml", &["--lens-sampler", "sobol"]),
        (
            "depth-of-field.toml",
            &["--aperture-radius", "0.3", "--focus-distance", "2"],
        ),
        ("depth-of-field.toml", &["--lens-samples", "1"]),
        ("dof-seed-128.toml", &[]),
        ("dof-seed-160.toml", &["--lens-samples", "1"]),
        ("rough-reflection.toml", &["--aperture-radius", "0.05"]),
    ] {
        let (code, stderr) = run(scene, flags);
        assert_eq!(code, Some(0), "{scene} {flags:?}: {stderr}");
        assert!(stderr.contains("depth-of-field: 8x6 at"), "{stderr}");
    }
}

#[test]
fn bad_flags_fail_with_a_clear_message() {
    let (code, stderr) = run("depth-of-field.toml", &["--lens-samples", "15"]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("perfect square"), "{stderr}");
    let (code, stderr) = run("depth-of-field.toml", &["--lens-samples", "16"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("multiple of lens_samples"), "{stderr}");
    // A fixed lens pattern cycled by sample index needs the same count in
    // every pixel.
    let (code, stderr) = run(
        "depth-of-field.toml",
        &["--lens-samples", "1", "--adaptive-spp"],
    );
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("--adaptive-spp") && stderr.contains("--lens-samples"),
        "{stderr}"
    );
    let (code, stderr) = run("depth-of-field.toml", &["--focus-distance", "-2"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("--focus-distance is a length"), "{stderr}");
    let (code, stderr) = run("depth-of-field.toml", &["--aperture", "round"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("square"), "{stderr}");
}

#[test]
fn chapter_3_refuses_a_lens_scene_and_names_chapter_4() {
    for name in [
        "depth-of-field.toml",
        "dof-seed-128.toml",
        "dof-seed-160.toml",
    ] {
        let scene = Scene::load(&scene_path(name)).unwrap_or_else(|e| panic!("{e}"));
        let chapter_3 = rough_reflection::CHAPTER;
        let message = check_chapter(chapter_3, &scene).unwrap_err();
        assert!(
            message.contains("depth of field")
                && message.contains("chapter 4")
                && message.contains("-p depth-of-field"),
            "{message}"
        );
        let chapter_4 = depth_of_field::CHAPTER;
        assert_eq!(check_chapter(chapter_4, &scene), Ok(()));
    }
}

/// The default adaptive spp gives way to a fixed lens pattern, which needs
/// every pixel at spp, and to a scene that asks for uniform spp; the
/// summary line shows it.
#[test]
fn the_default_adaptive_spp_gives_way_to_a_fixed_lens_pattern() {
    let (code, stderr) = run("depth-of-field.toml", &[]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stderr.contains("(sobol sampler, adaptive spp;"), "{stderr}");
    let (code, stderr) = run("depth-of-field.toml", &["--lens-samples", "1"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stderr.contains("(sobol sampler;"), "{stderr}");
    // The 2005 project's scene names its sampling.
    let (code, stderr) = run("dof-seed-128.toml", &[]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stderr.contains("(stratified sampler;"), "{stderr}");
}
