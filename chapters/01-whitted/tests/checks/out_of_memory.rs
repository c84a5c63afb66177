//! A film larger than the memory the system grants must be refused with a
//! message and status 1, before the render, not end in an abort ("memory
//! allocation of 1073741824 bytes failed", SIGABRT). The real `whitted`
//! binary is run under `ulimit -v`, which caps its address space.

use std::path::Path;
use std::process::{Command, Output};

/// A scene with a camera only: every pixel is the background.
const CAMERA_ONLY: &str = "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, 1]\nfov = 40\n";

/// 1 GiB of address space: room for the binary and its threads and for a
/// small image, not for the 2 GiB film of an 8192 x 8192 one.
const ADDRESS_SPACE_KIB: u32 = 1 << 20;

fn run_limited(dir: &Path, side: u32) -> Output {
    Command::new("sh")
        .args(["-c", "ulimit -v \"$1\" && shift && exec \"$@\"", "sh"])
        .arg(ADDRESS_SPACE_KIB.to_string())
        .arg(env!("CARGO_BIN_EXE_whitted"))
        .arg("scene.toml")
        .args(["-o", "out.exr", "--spp", "1", "--max-depth", "0", "--quiet"])
        .args(["--width", &side.to_string(), "--height", &side.to_string()])
        .current_dir(dir)
        .output()
        .expect("sh runs")
}

#[test]
fn a_film_the_system_will_not_grant_is_refused_with_a_message() {
    let dir = std::env::temp_dir().join(format!("whitted-out-of-memory-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("scene.toml"), CAMERA_ONLY).unwrap();

    // Under the same limit a small image renders: the limit alone is not
    // what fails below.
    let small = run_limited(&dir, 256);
    assert_eq!(
        small.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&small.stderr)
    );
    std::fs::remove_file(dir.join("out.exr")).unwrap();

    let large = run_limited(&dir, 8192);
    let stderr = String::from_utf8_lossy(&large.stderr);
    assert_eq!(large.status.code(), Some(1), "{stderr}");
    assert!(
        stderr
            .starts_with("error: cannot allocate the film of 8192x8192 pixels: it takes 2048 MiB"),
        "{stderr}"
    );
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        1,
        "a file was left"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
