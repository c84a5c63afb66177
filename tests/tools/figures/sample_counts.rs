//! `sample-counts`: where adaptive sampling puts its samples (the
//! "Adaptive sampling" appendix).
//!
//! ```text
//! cargo run --release -p tools --bin sample-counts             # into target/sample-counts/
//! cargo run --release -p tools --bin sample-counts -- --book   # into the book
//! ```
//!
//! Renders chapter 2's scene (`scenes/soft-shadows.toml`, 320x240) with
//! `--adaptive-spp` at a mean of 64 samples per pixel, and writes each
//! pixel's count as a grey image, white for the most (`adaptive-counts.png`),
//! beside a short text of how the counts are spread
//! (`adaptive-counts.txt`). The counts depend only on the scene and the
//! seed, so the picture and the text change only when the code does.

use clap::Parser;
use common::image_io::write_linear_image;
use common::math::Vec3A;
use common::render::{Progress, RenderSettings, pilot_spp};
use common::scene::Scene;
use std::path::{Path, PathBuf};

const SCENE: &str = "scenes/soft-shadows.toml";
const SPP: u32 = 64;

#[derive(Debug, Parser)]
#[command(
    long_about = "Render chapter 2's scene with adaptive samples per pixel and write \
                        each pixel's number of samples as a grey image (adaptive-counts.png) \
                        and a summary of their spread (adaptive-counts.txt). By default into \
                        target/sample-counts/ of the workspace."
)]
struct Args {
    /// Write the image and the text into the book (book/src/images/ and
    /// book/src/generated/), as book/render-figures.sh does.
    #[arg(long)]
    book: bool,
}

/// The counts' spread in words: the range, and the share of all samples
/// that the most-sampled tenth of the pixels took.
fn summary(counts: &[u32], pilot_note: &str) -> String {
    let mut sorted = counts.to_vec();
    sorted.sort_unstable_by(|a, b| b.cmp(a));
    let total: u64 = sorted.iter().map(|&n| n as u64).sum();
    let tenth: u64 = sorted[..sorted.len().div_ceil(10)]
        .iter()
        .map(|&n| n as u64)
        .sum();
    let (least, most) = (sorted[sorted.len() - 1], sorted[0]);
    format!(
        "`{SCENE}` at 320x240 with `--adaptive-spp --spp {SPP}` (stratified sampler): \
         {:.1} samples per pixel on average, from {least} to {most}; the tenth of the \
         pixels with the most samples took {:.0}% of them. {pilot_note}\n",
        total as f64 / counts.len() as f64,
        100.0 * tenth as f64 / total as f64,
    )
}

fn run(book: bool) -> Result<(), String> {
    // This package, `tests/tools`, sits two levels below the workspace root.
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let workspace = manifest.ancestors().nth(2).unwrap_or(manifest);
    let (images, texts): (PathBuf, PathBuf) = if book {
        (
            workspace.join("book/src/images"),
            workspace.join("book/src/generated"),
        )
    } else {
        let folder = workspace.join("target/sample-counts");
        (folder.clone(), folder)
    };
    for folder in [&images, &texts] {
        common::cli::outputs::prepare_tool_folder(folder, "adaptive-counts.txt")?;
    }
    let scene = Scene::load(&workspace.join(SCENE)).map_err(|e| e.to_string())?;
    let settings = RenderSettings {
        width: 320,
        height: 240,
        spp: SPP,
        adaptive_spp: true,
        ..scene.settings
    };
    settings.check()?;
    let render = soft_shadows::render(&scene, &settings, Progress::Quiet);
    let counts = render
        .sample_counts
        .ok_or("the adaptive render reported no sample counts")?;
    let most = counts.iter().copied().max().unwrap_or(1).max(1) as f32;
    let grey: Vec<Vec3A> = counts
        .iter()
        .map(|&n| Vec3A::splat(n as f32 / most))
        .collect();
    let image = images.join("adaptive-counts.png");
    write_linear_image(&image, settings.width, settings.height, &grey)?;
    common::say!("wrote {}", image.display());
    let note = format!("Every pixel's pilot took {} of them.", pilot_spp(&settings));
    let text = texts.join("adaptive-counts.txt");
    common::image_io::write_atomically(&text, summary(&counts, &note).as_bytes())?;
    common::say!("wrote {}", text.display());
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run(common::cli::usage::parsed::<Args>().book) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(message) => {
            common::tell!("error: {message}");
            std::process::ExitCode::FAILURE
        }
    }
}
