//! The `soft-shadows` binary: its own flags are checked before rendering,
//! and it renders chapter 2's scene.

use std::process::Command;

fn run(flags: &[&str]) -> (Option<i32>, String) {
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenes/soft-shadows.toml"
    );
    let out = std::env::temp_dir().join(format!("soft-shadows-cli-{}.png", std::process::id()));
    let output = Command::new(env!("CARGO_BIN_EXE_soft-shadows"))
        .args([
            scene,
            "-o",
            out.to_str().unwrap(),
            "--width",
            "8",
            "--height",
            "6",
            "--spp",
            "1",
        ])
        .args(flags)
        .output()
        .expect("the binary runs");
    let _ = std::fs::remove_file(&out);
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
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
