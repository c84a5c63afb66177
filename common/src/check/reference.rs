//! The tolerant reference test: a render against a stored converged one.
//!
//! The reference is a high sample-count render stored as two linear EXR
//! files, `NAME.exr` (the mean) and `NAME.variance.exr` (the variance of
//! each pixel's mean). Both the render and the reference are made with
//! [`super::render_in_batches`], so their variances are honest for any
//! sampler. A render passes when its mean relative error is small, nearly
//! all pixel-channels pass the z-test of [`crate::stats::z_test`], the
//! mean signed z is near zero (no bias one way over the whole image) and
//! the mean z² is near one (no widespread small differences). On failure the render, the reference and a
//! false-colour difference are written next to the test output, and the
//! message says where.
//!
//! Run a chapter's reference test with the environment variable
//! [`WRITE_REFERENCES_VARIABLE`] set to `1` to (re)generate its references.

use super::batch_means::{BATCHES, render_in_batches};
use crate::film::Film;
use crate::image_io::{read_linear_image, write_linear_image};
use crate::render::RenderSettings;
use crate::stats::{false_colour_difference, image_metrics, z_test};
use std::path::Path;

/// Setting this environment variable to `1` regenerates references.
pub const WRITE_REFERENCES_VARIABLE: &str = "DRT_WRITE_REFERENCES";
/// The largest mean relative error accepted.
pub const MAX_MEAN_RELATIVE_ERROR: f64 = 0.02;
/// The `|z|` beyond which a pixel-channel fails: two-sided p = 0.001 for
/// Student's t with `BATCHES − 1 = 15` degrees of freedom, which is what
/// `z` follows with a batch-means variance (3.29 for a normal).
pub const Z_THRESHOLD: f64 = 4.07;
/// The fraction of pixel-channels that must pass.
pub const MIN_Z_PASS_RATE: f64 = 0.99;
/// The largest trimmed mean `z²` accepted (see
/// [`crate::stats::TRIMMED_FRACTION`]). With honest batch-means variances
/// `z` is close to Student's t with 15 degrees of freedom; trimmed to its
/// central 99% its mean square is 1.044, and over the ~5000
/// pixel-channels of a reference test that mean has a standard error of
/// 0.02 (variance 2.05 per channel, computed by quadrature of the t
/// density). The limit leaves room for pixels whose samples are far from
/// normal.
pub const MAX_MEAN_Z_SQUARED: f64 = 1.25;
/// How many standard errors the trimmed mean signed `z` may be from zero
/// (two-sided p = 1e-5 for a normal mean).
pub const MEAN_Z_SIGMAS: f64 = 4.42;

/// The largest `|mean z|` accepted over `count` trimmed pixel-channels:
/// their mean has a standard error of `√(1.044 / count)`.
pub fn max_mean_z(count: usize) -> f64 {
    MEAN_Z_SIGMAS * (1.044 / count.max(1) as f64).sqrt()
}

fn read(path: &Path, film_size: (u32, u32)) -> Result<Vec<crate::math::Vec3A>, String> {
    let (width, height, pixels) = read_linear_image(path).map_err(|e| {
        format!("{e}\n(generate references with {WRITE_REFERENCES_VARIABLE}=1 and the same test command)")
    })?;
    if (width, height) != film_size {
        return Err(format!(
            "{} is {width}x{height} but the render is {}x{}",
            path.display(),
            film_size.0,
            film_size.1
        ));
    }
    Ok(pixels)
}

/// A chapter's reference test, as its `tests/checks/reference.rs` states it:
/// compares `render` with the reference `name` in the crate's
/// `tests/references` (`crate_dir` is the test's `CARGO_MANIFEST_DIR`),
/// writes failure images under `target_tmp` (its `CARGO_TARGET_TMPDIR`) in
/// `reference-failures-LABEL/`, and prints the report, or panics with it.
pub fn assert_matches_reference(
    crate_dir: &Path,
    target_tmp: &Path,
    name: &str,
    label: &str,
    render: &Film,
    make_reference: impl FnOnce() -> Film,
) {
    let result = check_against_reference(
        name,
        render,
        &crate_dir.join("tests/references"),
        &target_tmp.join(format!("reference-failures-{label}")),
        make_reference,
    );
    match result {
        Ok(report) => println!("{label}: {report}"),
        Err(report) => panic!("{label}: {report}"),
    }
}

/// [`assert_matches_reference`] for images made in [`BATCHES`] independently
/// seeded batches, render and reference alike, so that both variances are
/// honest for any sampler ([`render_in_batches`]): `render_batch` renders
/// one batch of the test's `settings`, `reference_batch` one batch of the
/// reference's (only called when the references are being written).
pub fn assert_batches_match_reference(
    crate_dir: &Path,
    target_tmp: &Path,
    name: &str,
    label: &str,
    (settings, reference_settings): (&RenderSettings, &RenderSettings),
    render_batch: impl FnMut(&RenderSettings) -> Film,
    reference_batch: impl FnMut(&RenderSettings) -> Film,
) {
    let render = render_in_batches(settings, BATCHES, render_batch);
    assert_matches_reference(crate_dir, target_tmp, name, label, &render, || {
        render_in_batches(reference_settings, BATCHES, reference_batch)
    });
}

/// Compares `render` with the reference `NAME` in `references`, writing
/// diagnostic images to `failures/NAME/` on failure. With
/// [`WRITE_REFERENCES_VARIABLE`] set, writes `make_reference()` as the new
/// reference instead. Returns a one-line report.
pub fn check_against_reference(
    name: &str,
    render: &Film,
    references: &Path,
    failures: &Path,
    make_reference: impl FnOnce() -> Film,
) -> Result<String, String> {
    let mean_path = references.join(format!("{name}.exr"));
    let variance_path = references.join(format!("{name}.variance.exr"));
    if std::env::var(WRITE_REFERENCES_VARIABLE).is_ok_and(|v| v == "1") {
        let reference = make_reference();
        std::fs::create_dir_all(references).map_err(|e| e.to_string())?;
        write_linear_image(
            &mean_path,
            reference.width,
            reference.height,
            &reference.pixels,
        )?;
        write_linear_image(
            &variance_path,
            reference.width,
            reference.height,
            &reference.variance,
        )?;
        return Ok(format!("wrote {}", mean_path.display()));
    }
    let size = (render.width, render.height);
    let reference = read(&mean_path, size)?;
    let reference_variance = read(&variance_path, size)?;
    let metrics = image_metrics(&render.pixels, &reference);
    let z = z_test(
        &render.pixels,
        &render.variance,
        &reference,
        &reference_variance,
        Z_THRESHOLD,
    );
    let mean_z_limit = max_mean_z(z.trimmed_count);
    let report = format!(
        "{name}: mean relative error {:.4} (limit {MAX_MEAN_RELATIVE_ERROR}), RMSE {:.5}, \
         z-test pass rate {:.4} at |z| < {Z_THRESHOLD} (need {MIN_Z_PASS_RATE}), \
         trimmed mean z {:.4} (limit ±{mean_z_limit:.4}), trimmed mean z² {:.3} (limit {MAX_MEAN_Z_SQUARED})",
        metrics.mean_relative_error,
        metrics.rmse,
        z.pass_rate,
        z.trimmed_mean_z,
        z.trimmed_mean_z_squared
    );
    if metrics.mean_relative_error <= MAX_MEAN_RELATIVE_ERROR
        && z.pass_rate >= MIN_Z_PASS_RATE
        && z.trimmed_mean_z.abs() <= mean_z_limit
        && z.trimmed_mean_z_squared <= MAX_MEAN_Z_SQUARED
    {
        return Ok(report);
    }
    let folder = failures.join(name);
    std::fs::create_dir_all(&folder).map_err(|e| e.to_string())?;
    let (width, height) = size;
    write_linear_image(&folder.join("render.png"), width, height, &render.pixels)?;
    write_linear_image(&folder.join("render.exr"), width, height, &render.pixels)?;
    write_linear_image(&folder.join("reference.png"), width, height, &reference)?;
    let scale = (metrics.max_abs_difference as f32).max(1e-6);
    let difference = false_colour_difference(&render.pixels, &reference, scale);
    write_linear_image(&folder.join("difference.png"), width, height, &difference)?;
    let worst: Vec<String> = z
        .worst
        .iter()
        .take(5)
        .map(|&(i, zv)| format!("({}, {}) |z| = {zv:.1}", i as u32 % width, i as u32 / width))
        .collect();
    Err(format!(
        "{report}\nworst pixels: {}\nwrote the render, the reference and a false-colour difference \
         (black = equal, red = the largest difference, {scale:.4}) to {}",
        worst.join(", "),
        folder.display()
    ))
}
