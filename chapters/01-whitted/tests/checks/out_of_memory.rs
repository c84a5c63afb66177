//! A buffer larger than the memory the system grants must be refused with
//! a message and status 1, not end in an abort ("memory allocation of
//! 1073741824 bytes failed", SIGABRT). The real `whitted` binary is run
//! under `ulimit -v`, which caps its address space: first the largest
//! film, then every mode of the binary under a sweep of limits, so that
//! each of its buffers that grows with the image (the film, adaptive
//! sampling's sums and counts, `--variance`'s batch means, a decoded
//! texture, the PNG being written) meets the limit in turn.

use std::path::Path;
use std::process::{Command, Output};

/// A scene with a camera only: every pixel is the background.
const CAMERA_ONLY: &str = "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, 1]\nfov = 40\n";

/// 1 GiB of address space: room for the binary and its threads and for a
/// small image, not for the 2 GiB film of an 8192 x 8192 one.
const ADDRESS_SPACE_KIB: u32 = 1 << 20;

/// `whitted` with `arguments` in `dir`, its address space capped at
/// `limit_kib`. glibc's malloc is kept to one arena: each further one
/// reserves 64 MiB of address space when a thread first allocates, which
/// would make the memory left under a limit depend on the threads' timing.
fn run_with_limit(dir: &Path, limit_kib: u32, arguments: &[&str]) -> Output {
    Command::new("sh")
        .args(["-c", "ulimit -v \"$1\" && shift && exec \"$@\"", "sh"])
        .arg(limit_kib.to_string())
        .arg(env!("CARGO_BIN_EXE_whitted"))
        .args(arguments)
        .env("MALLOC_ARENA_MAX", "1")
        .current_dir(dir)
        .output()
        .expect("sh runs")
}

fn run_limited(dir: &Path, side: u32) -> Output {
    let side = side.to_string();
    let arguments = [
        "scene.toml",
        "-o",
        "out.exr",
        "--spp",
        "1",
        "--max-depth",
        "0",
    ];
    let size = ["--quiet", "--width", &side, "--height", &side];
    run_with_limit(
        dir,
        ADDRESS_SPACE_KIB,
        &[&arguments[..], &size[..]].concat(),
    )
}

/// A fresh folder for the test `name`, holding the camera-only scene as
/// `scene.toml`.
fn folder_with_scene(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("whitted-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("scene.toml"), CAMERA_ONLY).unwrap();
    dir
}

#[test]
fn a_film_the_system_will_not_grant_is_refused_with_a_message() {
    let dir = folder_with_scene("out-of-memory");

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

/// A scene whose floor is textured by `floor.png`.
const TEXTURED: &str = "[camera]\neye = [0, 1, -3]\nlook_at = [0, 0, 0]\nfov = 40\n\
    [textures.floor]\nimage = { path = \"floor.png\" }\n\
    [materials.floor]\nalbedo_texture = \"floor\"\n\
    [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"floor\"\n\
    [[point_lights]]\nposition = [0, 3, 0]\nintensity = 10\n";

/// Whether `output` is an acceptable end under a memory limit: success, or
/// status 1 with a reason on its first line: a buffer named and refused,
/// the last few kilobytes refused (`common::memory`'s allocator), or no
/// memory left for the worker threads.
fn ended_cleanly(output: &Output) -> Result<(), String> {
    let stderr = String::from_utf8_lossy(&output.stderr);
    let first_line = stderr.lines().next().unwrap_or("");
    let reasons = [
        "cannot allocate ",
        "out of memory: ",
        "cannot start worker threads",
    ];
    match output.status.code() {
        Some(0) => Ok(()),
        Some(1)
            if first_line.starts_with("error: ")
                && reasons.iter().any(|reason| first_line.contains(reason)) =>
        {
            Ok(())
        }
        _ => Err(format!("status {:?}: {stderr}", output.status)),
    }
}

/// The largest limit of the sweep, well above what any of its renders
/// needs.
const MAX_SWEEP_MIB: u32 = 256;

#[test]
fn no_buffer_that_grows_with_the_image_aborts_under_any_limit() {
    let dir = folder_with_scene("memory-sweep");
    std::fs::write(dir.join("textured.toml"), TEXTURED).unwrap();
    // A 2048 x 2048 texture: 12 MiB decoded.
    let side = 2048;
    let texels: Vec<u8> = (0..side * side)
        .flat_map(|i| [(i % 251) as u8, 90, 30])
        .collect();
    let mut png = Vec::new();
    common::image_io::png::encode_rgb8_png(&mut png, side, side, &texels).unwrap();
    std::fs::write(dir.join("floor.png"), png).unwrap();

    // At 1024 x 512: the film takes 16 MiB, adaptive sampling 34 MiB more,
    // --variance's means and image 40 MiB more, each batch its film; a
    // copy of the image for its PNG would take 1.5 MiB (and is caught).
    let image = [
        "--max-depth",
        "0",
        "--quiet",
        "--width",
        "1024",
        "--height",
        "512",
    ];
    let texture = ["--quiet", "--width", "64", "--height", "64"];
    let modes: [&[&str]; 4] = [
        &[&image, &["scene.toml", "-o", "out.png", "--spp", "1"][..]].concat(),
        &[
            &image,
            &[
                "scene.toml",
                "-o",
                "out.png",
                "--spp",
                "4",
                "--adaptive-spp",
            ][..],
        ]
        .concat(),
        &[
            &image,
            &[
                "scene.toml",
                "-o",
                "out.exr",
                "--spp",
                "16",
                "--variance",
                "v.exr",
            ][..],
        ]
        .concat(),
        &[
            &texture,
            &["textured.toml", "-o", "out.png", "--spp", "1"][..],
        ]
        .concat(),
    ];
    // Below some limit the program cannot even start (Rust's runtime
    // aborts setting up the main thread's stack guard): the floor is the
    // least limit under which a 4 x 4 render succeeds.
    let tiny = [
        "scene.toml",
        "-o",
        "out.png",
        "--quiet",
        "--width",
        "4",
        "--height",
        "4",
    ];
    let floor_mib = (4..=MAX_SWEEP_MIB)
        .step_by(2)
        .find(|&limit| run_with_limit(&dir, limit << 10, &tiny).status.success())
        .expect("a 4 x 4 render runs under some limit");
    std::fs::remove_file(dir.join("out.png")).unwrap();
    let mut failures = Vec::new();
    let mut rendered = [0; 4];
    for (mode, arguments) in modes.iter().enumerate() {
        // Every MiB from the floor, below what any of these renders
        // needs, until the mode has rendered twice (with one malloc arena,
        // more memory than a render needs stays enough).
        for limit_mib in floor_mib..=MAX_SWEEP_MIB {
            if rendered[mode] == 2 {
                break;
            }
            let output = run_with_limit(&dir, limit_mib << 10, arguments);
            if let Err(message) = ended_cleanly(&output) {
                failures.push(format!("{arguments:?} under {limit_mib} MiB: {message}"));
            }
            if output.status.success() {
                rendered[mode] += 1;
            }
            // Nothing is left behind but the inputs, whatever the end.
            for entry in std::fs::read_dir(&dir).unwrap() {
                let name = entry.unwrap().file_name().into_string().unwrap();
                if output.status.success() && name.starts_with("out.") || name == "v.exr" {
                    std::fs::remove_file(dir.join(&name)).unwrap();
                } else if !["scene.toml", "textured.toml", "floor.png"].contains(&name.as_str()) {
                    failures.push(format!("{arguments:?} under {limit_mib} MiB left {name}"));
                    std::fs::remove_file(dir.join(&name)).unwrap();
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The sweep reached limits every mode renders under (it starts below
    // all of them).
    for (arguments, count) in modes.iter().zip(rendered) {
        assert_eq!(
            count, 2,
            "{arguments:?} did not render under {MAX_SWEEP_MIB} MiB"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
