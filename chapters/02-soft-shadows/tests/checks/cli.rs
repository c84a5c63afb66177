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

/// From chapter 2 on the binary defaults to Sobol points and adaptive spp
/// (`common::render::SamplingDefaults`); each gives way to a flag, and the
/// summary line says what ran.
#[test]
fn the_default_is_sobol_with_adaptive_spp_and_each_part_gives_way() {
    for (flags, sampling) in [
        (&[][..], "(sobol sampler, adaptive spp;"),
        (&["--uniform-spp"], "(sobol sampler;"),
        (
            &["--sampler", "stratified"],
            "(stratified sampler, adaptive spp;",
        ),
        (
            &["--sampler", "stratified", "--uniform-spp"],
            "(stratified sampler;",
        ),
    ] {
        let (code, stderr) = run(flags);
        assert_eq!(code, Some(0), "{flags:?}: {stderr}");
        assert!(stderr.contains(sampling), "{flags:?}: {stderr}");
    }
    let (code, stderr) = run(&["--adaptive-spp", "--uniform-spp"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("cannot be used with"), "{stderr}");
}
