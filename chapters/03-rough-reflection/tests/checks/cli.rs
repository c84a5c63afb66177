//! The `rough-reflection` binary: its own flags are checked before
//! rendering, it renders chapter 3's scene with every strategy, and
//! chapter 2 refuses a rough scene, naming chapter 3.

use common::cli::check_chapter;
use common::scene::Scene;
use std::path::Path;

const SCENE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../scenes/rough-reflection.toml"
);

fn run(flags: &[&str]) -> (Option<i32>, String) {
    let binary = env!("CARGO_BIN_EXE_rough-reflection");
    common::check::run_tiny_render(binary, Path::new(SCENE), flags)
}

#[test]
fn renders_with_every_strategy() {
    for flags in [
        &[][..],
        &["--gloss-estimator", "uniform"],
        &["--gloss-estimator", "seed", "--gloss-rays", "16"],
        &["--gloss-rays", "4", "--light-sampling", "area"],
    ] {
        let (code, stderr) = run(flags);
        assert_eq!(code, Some(0), "{flags:?}: {stderr}");
        assert!(
            stderr.contains("rough-reflection: 8x6 at 1 spp"),
            "{stderr}"
        );
    }
}

#[test]
fn bad_flags_fail_with_a_clear_message() {
    let (code, stderr) = run(&["--gloss-rays", "15"]);
    assert_eq!(code, Some(1));
    assert!(
        stderr.contains("gloss_rays (--gloss-rays) must be a perfect square"),
        "{stderr}"
    );
    let (code, stderr) = run(&["--gloss-estimator", "cosine"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("importance"), "{stderr}");
}

#[test]
fn chapter_2_refuses_a_rough_scene_and_names_chapter_3() {
    let scene = Scene::load(Path::new(SCENE)).unwrap_or_else(|e| panic!("{e}"));
    let chapter_2 = soft_shadows::CHAPTER;
    let message = check_chapter(chapter_2, &scene).unwrap_err();
    assert!(
        message.contains("rough reflection or refraction")
            && message.contains("chapter 3")
            && message.contains("-p rough-reflection"),
        "{message}"
    );
    let chapter_3 = rough_reflection::CHAPTER;
    assert_eq!(check_chapter(chapter_3, &scene), Ok(()));
}
