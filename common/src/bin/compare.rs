//! `compare`: how far an image is from a reference (sampling appendix).
//!
//! ```text
//! cargo run --release -p common --bin compare -- render.exr reference.exr \
//!     [--variance render.variance.exr] [--threshold 0.02 --metric mre]
//!     [--difference diff.png [--view absolute|relative|log] [--scale 0.05]]
//! ```
//!
//! Prints RMSE, relative MSE, mean relative error and the largest absolute
//! difference; with the render's variance image (written by a chapter
//! binary's `--variance` flag) also the per-pixel z-test pass rate. Writes a
//! false-colour difference image if asked, and prints the scale its colours
//! stand for: by default the image's own largest difference, or a fixed
//! `--scale`, so that two difference images drawn with the same `--scale`
//! can be compared with each other. The relative view divides by the
//! reference (plus the ε of the relative metrics); the log view spreads
//! three decades below the scale, so small errors stay visible beside one
//! bright outlier. With `--threshold`, exits with status 1 when the chosen
//! metric exceeds it, so scripts and readers can check their work; input
//! errors exit with status 2. An image or reference holding a NaN or an
//! infinite pixel (the commonest bug of a ray tracer) is named, pixel and
//! all, and fails the comparison with status 1 whatever the threshold; its
//! pixels sit at the top of the difference image's ramp.

use clap::{Parser, ValueEnum};
use common::cli::outputs::check_tool_output;
use common::image_io::{ImageFormat, read_linear_image, write_linear_image};
use common::math::Vec3A;
use common::printable::{printable_lines, printable_path};
use common::stats::{RELATIVE_EPSILON, false_colour_difference, image_metrics, z_test};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Compare an image with a reference (PNG or EXR, same size).
#[derive(Debug, Parser)]
#[command(
    version,
    long_about = "Compare an image with a reference (PNG or EXR, same size): print RMSE, \
                  relative MSE, mean relative error, the largest difference and, with \
                  --variance, the z-test pass rate; optionally write a false-colour difference \
                  image and fail (exit 1) above a threshold. Input errors exit with status 2."
)]
struct Args {
    /// The image to judge.
    image: PathBuf,
    /// The converged reference.
    reference: PathBuf,
    /// Variance of the image's pixel means (EXR), for the z-test.
    #[arg(long)]
    variance: Option<PathBuf>,
    /// Variance of the reference's pixel means (EXR), if known.
    #[arg(long, requires = "variance")]
    reference_variance: Option<PathBuf>,
    /// Write a false-colour difference image here (black = equal, then blue,
    /// green, yellow, red = the scale or more).
    #[arg(long, value_name = "PNG")]
    difference: Option<PathBuf>,
    /// What the difference image shows per pixel (the largest of its channels).
    #[arg(long, value_enum, default_value_t = View::Absolute, requires = "difference")]
    view: View,
    /// The difference drawn red, fixed: use the same value for two images to
    /// compare their difference images. Default: this image's largest
    /// difference (absolute and log views) or 1, an error of 100% (relative view).
    #[arg(long, requires = "difference",
          value_parser = common::cli::usage::real_number::<f32>)]
    scale: Option<f32>,
    /// Exit with status 1 if the chosen metric is above this value (0 or more).
    #[arg(long, value_parser = common::cli::usage::real_number::<f64>)]
    threshold: Option<f64>,
    /// The metric `--threshold` applies to.
    #[arg(long, value_enum, default_value_t = Metric::Mre)]
    metric: Metric,
    /// The |z| beyond which a pixel-channel fails the z-test (positive).
    #[arg(long, default_value_t = common::check::Z_THRESHOLD,
          value_parser = common::cli::usage::real_number::<f64>)]
    z_threshold: f64,
}

/// What a difference image shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum View {
    /// |image − reference|, linear from 0 to the scale.
    Absolute,
    /// |image − reference| / (reference + ε), linear from 0 to the scale.
    Relative,
    /// |image − reference| on a log scale, from a thousandth of the scale to the scale.
    Log,
}

/// How many decades below the scale the log view shows.
const LOG_DECADES: f32 = 3.0;

/// The per-pixel error a view draws, before scaling: the largest channel.
fn view_error(view: View, image: &[Vec3A], reference: &[Vec3A]) -> Vec<f32> {
    image
        .iter()
        .zip(reference)
        .map(|(x, r)| {
            let difference = (*x - *r).abs();
            // NaN or infinite: beyond any scale, at the ramp's top (a
            // channel's NaN would otherwise drop out of `max_element`).
            if !difference.is_finite() {
                return f32::INFINITY;
            }
            match view {
                View::Absolute | View::Log => difference.max_element(),
                View::Relative => (difference / (r.abs() + RELATIVE_EPSILON)).max_element(),
            }
        })
        .collect()
}

/// The position on the colour ramp, in [0, 1], of one pixel's error.
fn ramp_position(view: View, error: f32, scale: f32) -> f32 {
    let t = match view {
        View::Absolute | View::Relative => error / scale,
        // log10 through libm, as every transcendental of the project.
        View::Log if error > 0.0 => 1.0 + (libm::log10f(error) - libm::log10f(scale)) / LOG_DECADES,
        View::Log => 0.0,
    };
    t.clamp(0.0, 1.0)
}

/// The metrics `--threshold` can apply to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Metric {
    /// Root mean squared error.
    Rmse,
    /// Relative mean squared error.
    RelMse,
    /// Mean relative error.
    Mre,
    /// 1 − the z-test pass rate (needs --variance).
    ZFail,
}

impl Metric {
    /// The metric's name as the output prints it.
    fn label(self) -> &'static str {
        match self {
            Metric::Rmse => "RMSE",
            Metric::RelMse => "relative MSE",
            Metric::Mre => "mean relative error",
            Metric::ZFail => "z-test failure rate",
        }
    }
}

fn read(path: &Path, size: Option<(u32, u32)>) -> Result<(u32, u32, Vec<Vec3A>), String> {
    let (width, height, pixels) = read_linear_image(path)?;
    if let Some(expected) = size
        && expected != (width, height)
    {
        return Err(format!(
            "{} is {width}x{height}, but the image is {}x{}",
            common::printable::shortened_path(path),
            expected.0,
            expected.1
        ));
    }
    Ok((width, height, pixels))
}

/// A variance image (`flag`'s), refused if any of its values is negative,
/// NaN or infinite: no variance is, and the z-test would quietly pass or
/// fail such a pixel (a chapter's `--variance` writes none).
fn read_variance(flag: &str, path: &Path, size: Option<(u32, u32)>) -> Result<Vec<Vec3A>, String> {
    let (width, _, variance) = read(path, size)?;
    let valid = |v: &Vec3A| v.is_finite() && v.cmpge(Vec3A::ZERO).all();
    if let Some(first) = variance.iter().position(|v| !valid(v)) {
        return Err(format!(
            "{flag} {}: a variance is a finite number, 0 or more, but the pixel at x {}, y {} \
             holds {}",
            common::printable::shortened_path(path),
            first % width as usize,
            first / width as usize,
            described(variance[first])
        ));
    }
    Ok(variance)
}

fn run(args: &Args) -> Result<bool, String> {
    // Checked before reading anything: a missing input must not cost a
    // whole comparison first.
    if args.metric == Metric::ZFail && args.variance.is_none() {
        return Err("--metric z-fail needs --variance (the image's variance EXR)".into());
    }
    if let Some(scale) = args.scale
        && !(scale.is_finite() && scale > 0.0)
    {
        return Err(format!(
            "--scale must be a positive number, not {}",
            common::printable::number(scale)
        ));
    }
    // A NaN threshold would fail every comparison, a negative one too.
    if let Some(threshold) = args.threshold
        && !(threshold.is_finite() && threshold >= 0.0)
    {
        return Err(format!(
            "--threshold must be a number, 0 or more, not {}",
            common::printable::number(threshold)
        ));
    }
    if !(args.z_threshold.is_finite() && args.z_threshold > 0.0) {
        return Err(format!(
            "--z-threshold must be a positive number, not {}",
            common::printable::number(args.z_threshold)
        ));
    }
    // A variance is a linear quantity: a PNG's 8-bit sRGB cannot hold it.
    for (flag, path) in [
        ("--variance", &args.variance),
        ("--reference-variance", &args.reference_variance),
    ] {
        if let Some(path) = path
            && ImageFormat::from_path(path)? != ImageFormat::Exr
        {
            return Err(format!(
                "{flag} {}: a variance image must be an .exr file",
                common::printable::shortened_path(path)
            ));
        }
    }
    // The difference image, too, is checked before the comparison, and
    // may not replace an image it is drawn from.
    if let Some(path) = &args.difference {
        let inputs = [Some(&args.image), Some(&args.reference)]
            .into_iter()
            .chain([args.variance.as_ref(), args.reference_variance.as_ref()])
            .flatten()
            .map(PathBuf::as_path)
            .collect::<Vec<_>>();
        check_tool_output("--difference", path, &inputs)?;
    }
    // Every input is read before anything is printed, so that an input
    // of the wrong size ends the run with an error, not half a report.
    let (width, height, image) = read(&args.image, None)?;
    let size = Some((width, height));
    let (_, _, reference) = read(&args.reference, size)?;
    let variances = match &args.variance {
        Some(path) => {
            let variance = read_variance("--variance", path, size)?;
            let reference_variance = match &args.reference_variance {
                Some(path) => read_variance("--reference-variance", path, size)?,
                None => vec![Vec3A::ZERO; image.len()],
            };
            Some((variance, reference_variance))
        }
        None => None,
    };
    let metrics = image_metrics(&image, &reference);
    common::say!("image            {}", printable_path(&args.image));
    common::say!("reference        {}", printable_path(&args.reference));
    common::say!("RMSE             {:.6}", metrics.rmse);
    common::say!("relative mse     {:.6}", metrics.relative_mse);
    common::say!("mean rel. error  {:.6}", metrics.mean_relative_error);
    common::say!("max abs. diff.   {:.6}", metrics.max_abs_difference);
    // A render should hold no NaN or infinite pixel: one that does fails
    // the comparison, whatever its metrics and threshold say.
    let mut all_finite = true;
    for (what, pixels) in [("the image", &image), ("the reference", &reference)] {
        if let Some((count, first)) = non_finite(pixels) {
            all_finite = false;
            let (x, y) = (first % width as usize, first / width as usize);
            common::say!(
                "not finite       {count} pixel{} of {what}, the first at x {x}, y {y}: {}",
                if count == 1 { "" } else { "s" },
                described(pixels[first])
            );
        }
    }
    let mut z_fail = None;
    if let Some((variance, reference_variance)) = &variances {
        let report = z_test(
            &image,
            variance,
            &reference,
            reference_variance,
            args.z_threshold,
        );
        common::say!(
            "z-test pass rate {:.4} (|z| < {})",
            report.pass_rate,
            args.z_threshold
        );
        z_fail = Some(1.0 - report.pass_rate);
    }
    if let Some(path) = &args.difference {
        let errors = view_error(args.view, &image, &reference);
        let own_scale = match args.view {
            View::Relative => 1.0,
            View::Absolute | View::Log => errors
                .iter()
                .filter(|e| e.is_finite())
                .fold(0.0f32, |m, &e| m.max(e)),
        };
        let scale = args.scale.unwrap_or(own_scale).max(1e-6);
        // The colour ramp of `false_colour_difference`, fed each pixel's
        // ramp position as a difference against black at scale 1.
        let positions: Vec<Vec3A> = errors
            .iter()
            .map(|&e| Vec3A::splat(ramp_position(args.view, e, scale)))
            .collect();
        let black = vec![Vec3A::ZERO; positions.len()];
        write_linear_image(
            path,
            width,
            height,
            &false_colour_difference(&positions, &black, 1.0),
        )?;
        let range = match args.view {
            View::Absolute => format!("absolute difference, black = 0, red = {scale:.6}"),
            View::Relative => format!(
                "relative difference |image - reference| / (reference + {RELATIVE_EPSILON}), \
                 black = 0, red = {scale:.6}"
            ),
            View::Log => format!(
                "absolute difference on a log scale, black <= {:.3e}, red = {scale:.6}",
                scale / libm::powf(10.0, LOG_DECADES)
            ),
        };
        let fixed = match (args.scale, args.view) {
            (Some(_), _) => "fixed by --scale",
            (None, View::Relative) => "the default, an error of 100%; --scale changes it",
            (None, _) => "this image's own largest; pass --scale to share one between images",
        };
        common::say!("difference       {}", printable_path(path));
        common::say!("  colours        {range} ({fixed})");
    }
    let Some(threshold) = args.threshold else {
        return Ok(all_finite);
    };
    let value = match args.metric {
        Metric::Rmse => metrics.rmse,
        Metric::RelMse => metrics.relative_mse,
        Metric::Mre => metrics.mean_relative_error,
        Metric::ZFail => z_fail.ok_or("--metric z-fail needs --variance")?,
    };
    let pass = value <= threshold;
    common::say!(
        "{} = {value:.6} {} threshold {}",
        args.metric.label(),
        if pass { "<=" } else { ">" },
        common::printable::number(threshold)
    );
    Ok(pass && all_finite)
}

/// How many of `pixels` have a NaN or infinite channel, and the index of
/// the first; `None` if every one is finite.
fn non_finite(pixels: &[Vec3A]) -> Option<(usize, usize)> {
    let first = pixels.iter().position(|p| !p.is_finite())?;
    let count = pixels[first..].iter().filter(|p| !p.is_finite()).count();
    Some((count, first))
}

/// A pixel with a non-finite channel, as a message shows it: `(NaN, 0.5, 0.5)`.
fn described(pixel: Vec3A) -> String {
    let [r, g, b] = pixel.to_array().map(common::printable::number);
    format!("({r}, {g}, {b})")
}

fn main() -> ExitCode {
    // A report that cannot be written is an error of use, not a failed
    // comparison (status 1).
    common::cli::console::set_failure_status(2);
    let args = common::cli::usage::parsed::<Args>();
    match run(&args) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(message) => {
            common::tell!("error: {}", printable_lines(&message));
            ExitCode::from(2)
        }
    }
}
