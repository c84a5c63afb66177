//! `compare` checks its whole command line before it prints a figure, as a
//! render does: the difference image may not replace an image it is drawn
//! from, a path it cannot write is refused, and every input is read (a
//! variance of the wrong size or format refused) and every threshold
//! checked first, so that a script never reads half a report.

use common::image_io::write_linear_image;
use common::math::Vec3A;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn folder(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("drt-compare-{tag}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    let pixels = [Vec3A::new(0.2, 0.4, 0.6); 4];
    write_linear_image(&dir.join("image.exr"), 2, 2, &pixels).unwrap();
    write_linear_image(&dir.join("reference.exr"), 2, 2, &[Vec3A::splat(0.5); 4]).unwrap();
    dir
}

fn compare(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_compare"))
        .args(["image.exr", "reference.exr"])
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the compare binary runs")
}

/// Runs `compare` with `args` and checks that it refused them as a usage
/// error (status 2) with `expected` in its message, before printing a
/// single figure.
fn assert_refused(dir: &Path, args: &[&str], expected: &str) {
    let output = compare(dir, args);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(stderr.contains(expected), "{args:?}: {stderr}");
    assert!(
        output.stdout.is_empty(),
        "{args:?}: nothing is printed first"
    );
}

#[test]
fn a_difference_image_may_not_replace_an_input() {
    let dir = folder("input");
    let before = fs::read(dir.join("reference.exr")).unwrap();
    for input in ["reference.exr", "./image.exr"] {
        assert_refused(
            &dir,
            &["--difference", input],
            "one of the images read; writing it would destroy it",
        );
    }
    assert_eq!(fs::read(dir.join("reference.exr")).unwrap(), before);
    let written = compare(&dir, &["--difference", "difference.png"]);
    assert_eq!(written.status.code(), Some(0));
    assert!(dir.join("difference.png").is_file());
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_difference_image_that_cannot_be_written_is_refused_first() {
    let dir = folder("unwritable");
    assert_refused(
        &dir,
        &["--difference", "missing/difference.png"],
        "the folder missing does not exist",
    );
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_inputs_and_thresholds_are_refused_before_any_figure() {
    let dir = folder("inputs");
    write_linear_image(&dir.join("small.exr"), 1, 1, &[Vec3A::ONE]).unwrap();
    write_linear_image(&dir.join("variance.png"), 2, 2, &[Vec3A::ZERO; 4]).unwrap();
    let mut negative = [Vec3A::splat(0.01); 4];
    negative[2].z = -1.0;
    write_linear_image(&dir.join("negative.exr"), 2, 2, &negative).unwrap();
    let mut undefined = [Vec3A::splat(0.01); 4];
    undefined[1].x = f32::NAN;
    write_linear_image(&dir.join("undefined.exr"), 2, 2, &undefined).unwrap();
    for (args, expected) in [
        (
            &["--variance", "small.exr"][..],
            "small.exr is 1x1, but the image is 2x2",
        ),
        (
            &["--variance", "variance.png"],
            "a variance image must be an .exr file",
        ),
        // The z-test would pass or fail such pixels without a word.
        (
            &["--variance", "negative.exr"],
            "--variance negative.exr: a variance is a finite number, 0 or more, but the pixel \
             at x 0, y 1 holds (0.01, 0.01, -1)",
        ),
        (
            &[
                "--variance",
                "image.exr",
                "--reference-variance",
                "undefined.exr",
            ],
            "--reference-variance undefined.exr: a variance is a finite number, 0 or more, but \
             the pixel at x 1, y 0 holds (NaN, 0.01, 0.01)",
        ),
        (
            &["--threshold", "nan"],
            "--threshold must be a number, 0 or more, not NaN",
        ),
        (
            &["--threshold", "-1"],
            "--threshold must be a number, 0 or more, not -1",
        ),
        // Repeated as written, not as 41 digits.
        (
            &["--threshold", "-1e40"],
            "--threshold must be a number, 0 or more, not -1e40",
        ),
        (
            &["--z-threshold", "0"],
            "--z-threshold must be a positive number, not 0",
        ),
        (
            &["--threshold", "abc"],
            "expected a number, such as 0.05 or 2e-3",
        ),
        // A hyphen begins the value of a number flag, not a flag `-i`.
        (
            &["--difference", "d.png", "--scale", "-inf"],
            "--scale must be a positive number, not -inf",
        ),
        (
            &["--threshold", "--quiet"],
            "expected a number, but --quiet is a flag: the value is missing",
        ),
    ] {
        assert_refused(&dir, args, expected);
    }
    fs::remove_dir_all(&dir).unwrap();
}

/// An input whose name gives no format is called an image, not "the
/// output": `compare` reads it.
#[test]
fn an_input_of_unknown_format_is_named_as_an_image() {
    let dir = folder("format");
    let output = Command::new(env!("CARGO_BIN_EXE_compare"))
        .args(["image.exr", "photo.jpg"])
        .current_dir(&dir)
        .output()
        .expect("the compare binary runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("photo.jpg: an image's name must end in .png or .exr"),
        "{stderr}"
    );
    fs::remove_dir_all(&dir).unwrap();
}

/// A NaN or infinite pixel fails the comparison by name, with or without a
/// threshold, and is red in the difference image: `max` dropped the NaN,
/// so it was reported as "max abs. diff. 0.000000", status 0, and black.
#[test]
fn a_pixel_that_is_not_a_number_fails_by_name() {
    let dir = folder("nan");
    let mut pixels = [Vec3A::splat(0.5); 4];
    pixels[3].y = f32::NAN;
    write_linear_image(&dir.join("image.exr"), 2, 2, &pixels).unwrap();
    for args in [
        &[][..],
        &["--threshold", "1e30"],
        &["--difference", "d.exr"],
    ] {
        let output = compare(&dir, args);
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert_eq!(output.status.code(), Some(1), "{args:?}: {stdout}");
        assert!(
            stdout.contains(
                "not finite       1 pixel of the image, the first at x 1, y 1: (0.5, NaN, 0.5)"
            ),
            "{stdout}"
        );
        assert!(stdout.contains("max abs. diff.   NaN"), "{stdout}");
    }
    let (_, _, difference) = common::image_io::read_linear_image(&dir.join("d.exr")).unwrap();
    assert_eq!(
        difference[3],
        difference.iter().copied().fold(Vec3A::ZERO, Vec3A::max)
    );
    assert_ne!(difference[3], Vec3A::ZERO);
    fs::remove_dir_all(&dir).unwrap();
}

/// The report into `/dev/full` ends with a message and status 2; it
/// panicked with status 101 ("failed printing to stdout").
#[test]
fn a_report_that_cannot_be_written_ends_with_a_message_not_a_panic() {
    let Ok(full) = fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // Not Linux: there is no full device to write to.
    };
    let dir = folder("full");
    let output = Command::new(env!("CARGO_BIN_EXE_compare"))
        .args(["image.exr", "reference.exr"])
        .current_dir(&dir)
        .stdout(std::process::Stdio::from(full))
        .output()
        .expect("the compare binary runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert_eq!(
        stderr.trim_end(),
        "error: cannot write to standard output: the disk is full"
    );
    fs::remove_dir_all(&dir).unwrap();
}
