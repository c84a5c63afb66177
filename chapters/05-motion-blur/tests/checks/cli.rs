//! The `motion-blur` binary: its own flags are checked before rendering,
//! it renders chapter 5's scenes with each time scheme, and chapter 4
//! refuses a moving scene, naming chapter 5.

use common::cli::check_chapter;
use common::scene::Scene;
use std::path::Path;

fn scene(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name)
}

fn run(scene_name: &str, flags: &[&str]) -> (Option<i32>, String) {
    let binary = env!("CARGO_BIN_EXE_motion-blur");
    common::check::run_tiny_render(binary, &scene(scene_name), flags)
}

#[test]
fn renders_with_every_time_scheme() {
    for flags in [
        &[][..],
        &["--time-scheme", "shared_pattern"],
        &["--time-scheme", "decorrelated", "--time-samples", "1"],
        &["--sampler", "sobol", "--light-sampling", "area"],
    ] {
        let (code, stderr) = run("motion-soft-shadows.toml", flags);
        assert_eq!(code, Some(0), "{flags:?}: {stderr}");
        assert!(stderr.contains("motion-blur: 8x6 at 1 spp"), "{stderr}");
    }
}

#[test]
fn bad_flags_fail_with_a_clear_message() {
    let (code, stderr) = run("motion-seed.toml", &["--time-samples", "2"]);
    assert_eq!(code, Some(1));
    assert!(
        stderr.contains("--time-samples") && stderr.contains("got 2"),
        "{stderr}"
    );
    let (code, stderr) = run("motion-seed.toml", &["--time-scheme", "random"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("shared_pattern"), "{stderr}");
}

#[test]
fn chapter_4_refuses_a_moving_scene_and_names_chapter_5() {
    let scene = Scene::load(&scene("motion-seed.toml")).unwrap_or_else(|e| panic!("{e}"));
    let chapter_4 = depth_of_field::CHAPTER;
    let message = check_chapter(chapter_4, &scene).unwrap_err();
    assert!(
        message.contains("motion blur")
            && message.contains("chapter 5")
            && message.contains("-p motion-blur"),
        "{message}"
    );
    let chapter_5 = motion_blur::CHAPTER;
    assert_eq!(check_chapter(chapter_5, &scene), Ok(()));
}
