//! A binary whose standard error cannot be written (redirected to a full
//! disk, here `/dev/full`) still ends with the status of its own outcome:
//! `eprintln!` panicked there, with status 101, whether the render had
//! worked or not (`common::cli::console`). And help that cannot be written
//! to standard output is a failure, said on standard error: clap's own
//! printing ignored the failed write and exited 0.

use std::fs;
use std::process::{Command, Stdio};

/// The full device, open for writing, or `None` where there is none.
fn full_device() -> Option<fs::File> {
    fs::OpenOptions::new().write(true).open("/dev/full").ok()
}

/// Runs the whitted binary in `dir` with `args` and standard error on
/// `/dev/full`; its exit status, or `None` where there is no such device.
fn status_with_stderr_full(dir: &std::path::Path, args: &[&str]) -> Option<Option<i32>> {
    let full = full_device()?;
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

#[test]
fn help_and_version_that_cannot_be_written_fail_in_words() {
    for flag in ["--help", "-h", "--version"] {
        let Some(full) = full_device() else {
            return; // Not Linux: no full device.
        };
        let output = Command::new(env!("CARGO_BIN_EXE_whitted"))
            .arg(flag)
            .stdout(Stdio::from(full))
            .output()
            .expect("the whitted binary runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{flag}: {stderr}");
        assert_eq!(
            stderr.trim_end(),
            "error: cannot write to standard output: the disk is full",
            "{flag}"
        );
        // Written where it can be, the same flag still succeeds, in full.
        let output = Command::new(env!("CARGO_BIN_EXE_whitted"))
            .arg(flag)
            .output()
            .expect("the whitted binary runs");
        assert_eq!(output.status.code(), Some(0), "{flag}");
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(
            stdout.ends_with('\n') && !stdout.ends_with("\n\n"),
            "{flag}: {stdout:?}"
        );
        assert!(
            stdout.contains(if flag == "--version" {
                "whitted "
            } else {
                "Usage: whitted"
            }),
            "{flag}: {stdout}"
        );
    }
}
