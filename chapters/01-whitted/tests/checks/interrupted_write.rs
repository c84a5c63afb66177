//! A signal during the write of the image must not leave the half-written
//! temporary file behind: the real `whitted` binary writes a 1024 x 1024
//! EXR (about a third of a second of writing in the test build), and is
//! sent SIGTERM or SIGINT as soon as its temporary file holds any bytes.
//! It must exit with 128 plus the signal's number, and leave the folder
//! as it was: no temporary, no image.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// A scene with a camera only: every pixel is the background, so the
/// render is quick and the write is most of the run.
const CAMERA_ONLY: &str = "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, 1]\nfov = 40\n";

/// How long one attempt may wait for the temporary file to appear.
const PATIENCE: Duration = Duration::from_secs(60);

/// The first temporary file in `dir` that holds bytes: the image being
/// written, not the empty file `check_outputs` makes and removes.
fn written_temporary(dir: &Path) -> Option<PathBuf> {
    fs::read_dir(dir)
        .ok()?
        .filter_map(Result::ok)
        .find_map(|entry| {
            let name = entry.file_name();
            let size = entry.metadata().map_or(0, |m| m.len());
            (name.to_string_lossy().ends_with(".tmp") && size > 0).then(|| entry.path())
        })
}

/// The binary, started by `sh` with the signals in `ignored` (names `trap`
/// knows, such as `HUP`) set to be ignored, as `nohup` starts a program,
/// and with SIGINT and SIGTERM at their defaults. A test run started as a
/// background job (`cargo test &`, or a script's `( ... ) &`) has SIGINT
/// ignored, which every child inherits and the binary rightly keeps
/// (`common::image_io::temporary`); then no Ctrl-C could reach it. A shell
/// cannot undo a signal ignored on entry, so GNU `env --default-signal`
/// does.
fn start(dir: &Path, side: u32, ignored: &str) -> Child {
    let with_defaults = "exec env --default-signal=INT,TERM \"$0\" \"$@\"";
    Command::new("sh")
        .arg("-c")
        .arg(if ignored.is_empty() {
            with_defaults.to_string()
        } else {
            format!("trap '' {ignored}; {with_defaults}")
        })
        .arg(env!("CARGO_BIN_EXE_whitted"))
        .arg(dir.join("scene.toml"))
        .args(["-o", "out.exr", "--spp", "1", "--max-depth", "0", "--quiet"])
        .args(["--width", &side.to_string(), "--height", &side.to_string()])
        .current_dir(dir)
        .stderr(Stdio::null())
        .spawn()
        .expect("the whitted binary runs")
}

/// Sends `signal` (a name `kill` knows) to the binary mid-write, the
/// binary having been started with the signals in `ignored` ignored; the
/// status it exited with, and the folder's files after.
fn interrupt_write(name: &str, signal: &str, ignored: &str) -> (Option<i32>, Vec<String>) {
    let dir = std::env::temp_dir().join(format!("whitted-interrupt-{}-{name}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    fs::write(dir.join("scene.toml"), CAMERA_ONLY).unwrap();
    // Should the write ever end before it is seen, a larger image takes
    // longer; in practice the first attempt sees it.
    let mut finished_first = 0;
    for side in [1024, 2048, 4096] {
        let mut child = start(&dir, side, ignored);
        let start = Instant::now();
        let mut seen = false;
        while child.try_wait().unwrap().is_none() && start.elapsed() < PATIENCE {
            if written_temporary(&dir).is_some() {
                let sent = Command::new("kill")
                    .args([&format!("-{signal}"), &child.id().to_string()])
                    .status()
                    .expect("kill runs");
                assert!(sent.success());
                seen = true;
                break;
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        if !seen {
            let _ = child.kill();
            let _ = child.wait();
            let _ = fs::remove_file(dir.join("out.exr"));
            continue;
        }
        let status = child.wait().unwrap();
        let mut files: Vec<String> = fs::read_dir(&dir)
            .unwrap()
            .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        files.sort();
        // Should the write end before the signal comes (`kill` is slow to
        // start on a busy machine), the image is finished and renamed
        // whole, and the signal did not test the write. A larger image
        // gives it longer. (A binary that ignored the signal would finish
        // every time, and fail below.)
        if ignored.is_empty() && files.iter().any(|file| file == "out.exr") {
            fs::remove_file(dir.join("out.exr")).unwrap();
            finished_first += 1;
            continue;
        }
        fs::remove_dir_all(&dir).unwrap();
        return (status.code(), files);
    }
    assert_eq!(
        finished_first, 0,
        "the image was finished before the signal came at every size"
    );
    panic!("the temporary file was never seen while the image was written");
}

#[test]
fn sigterm_during_the_write_removes_the_temporary_file() {
    let (code, files) = interrupt_write("term", "TERM", "");
    assert_eq!(files, ["scene.toml"], "left behind");
    assert_eq!(code, Some(143));
}

#[test]
fn ctrl_c_during_the_write_removes_the_temporary_file() {
    let (code, files) = interrupt_write("int", "INT", "");
    assert_eq!(files, ["scene.toml"], "left behind");
    assert_eq!(code, Some(130));
}

/// Under `nohup` (SIGHUP ignored), a hang-up during the write must not end
/// the render: the image is finished and renamed into place.
#[test]
fn a_hang_up_that_nohup_ignores_does_not_end_the_write() {
    let (code, files) = interrupt_write("nohup", "HUP", "HUP");
    assert_eq!(
        files,
        ["out.exr", "scene.toml"],
        "the image, and nothing else"
    );
    assert_eq!(code, Some(0));
}
