//! A binary whose standard error cannot be written (redirected to a full
//! disk, here `/dev/full`) still ends with the status of its own outcome:
//! `eprintln!` panicked there, with status 101, whether the render had
//! worked or not (`common::cli::console`).

use std::fs;
use std::process::{Command, Stdio};

/// Runs the whitted binary in `dir` with `args` and standard error on
/// `/dev/full`; its exit status, or `None` where there is no such device.
fn status_with_stderr_full(dir: &std::path::Path, args: &[&str]) -> Option<Option<i32>> {
    let full = fs::OpenOptions::new().write(true).open("/dev/full").ok()?;
    let status = Command::new(env!("CARGO_BIN_EXE_whitted"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::from(full))
        .status()
        .expect("the whitted binary runs");
    Some(status.code())
}

#[test]
fn a_full_standard_error_changes_no_exit_status() {
    let dir = std::env::temp_dir().join(format!("whitted-full-stderr-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    fs::write(dir.join("scene.toml"), valid!()).unwrap();
    // A refusal: status 1, as with a terminal.
    let Some(refused) = status_with_stderr_full(&dir, &["missing.toml"]) else {
        return; // Not Linux: no full device.
    };
    assert_eq!(refused, Some(1));
    // A render: status 0, its summary line lost, its image written.
    let rendered = status_with_stderr_full(&dir, &["scene.toml", "-o", "out.png", "--spp", "1"]);
    assert_eq!(rendered, Some(Some(0)));
    assert!(dir.join("out.png").is_file());
    fs::remove_dir_all(&dir).unwrap();
}
