//! The `soft-shadows` binary: its own flags are checked before rendering,
//! and it renders chapter 2's scene.

use std::path::Path;

fn run(flags: &[&str]) -> (Option<i32>, String) {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/soft-shadows.toml");
    common::check::run_tiny_render(env!("CARGO_BIN_EXE_soft-shadows"), &scene, flags)
}

#[test]
fn renders_with_every_strategy() {
    for flags in [
        &[][..],
        &["--light-sampling", "area"],
        &["--shadow-rays", "16", "--shadow-jitter", "constant_jitter"],
    ] {
        let (code, stderr) = run(flags);
        assert_eq!(code, Some(0), "{flags:?}: {stderr}");
        assert!(stderr.contains("soft-shadows: 8x6 at 1 spp"), "{stderr}");
    }
}

#[test]
fn bad_flags_fail_with_a_clear_message() {
    let (code, stderr) = run(&["--shadow-rays", "15"]);
    assert_eq!(code, Some(1));
    assert!(
        stderr.contains("shadow_rays (--shadow-rays) must be a perfect square"),
        "{stderr}"
    );
    let (code, stderr) = run(&["--shadow-jitter", "constant_jitter"]);
    assert_eq!(code, Some(1));
    assert!(
        stderr.contains("shadow_jitter (--shadow-jitter) needs shadow_rays (--shadow-rays)"),
        "{stderr}"
    );
    let (code, stderr) = run(&["--light-sampling", "cosine"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("solid_angle"), "{stderr}");
}
