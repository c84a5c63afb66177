//! `point-sets`: pictures of where each sampler puts its points (sampling
//! appendix).
//!
//! ```text
//! cargo run --release -p tools --bin point-sets              # into target/point-sets/
//! cargo run --release -p tools --bin point-sets -- --out DIR
//! cargo run --release -p tools --bin point-sets -- --book    # into the book's images
//! ```
//!
//! Writes, for each sampler, the 16 film samples of one pixel and the light
//! dimension of the same samples, pairing them as a tracer would, to
//! `SAMPLER.svg`. Four pixels are drawn side by side so the picture shows
//! what changes from pixel to pixel, and what does not (the fixed pattern
//! of the 2005 term project). The default output is under `target/`, so a
//! reader's run never touches tracked files; `book/render-figures.sh`
//! passes `--book`.

use clap::Parser;
use common::math::Vec2;
use common::sampling::{Dimension, PixelSampler, SamplerKind};
use plotters::prelude::*;
use std::path::{Path, PathBuf};

const SPP: u32 = 16;
const PIXELS: u32 = 4;

fn draw(kind: SamplerKind, path: &Path) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    tools::svg::draw_svg(path, (180 * PIXELS, 200), |root| {
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let root = root
            .titled(
                &format!("{} sampler, {SPP} spp, {PIXELS} pixels", kind.name()),
                ("sans-serif", 16),
            )
            .map_err(|e| fail(&e))?;
        let panels = root.split_evenly((1, PIXELS as usize));
        let mut sampler = PixelSampler::new(kind, SPP, 1);
        for (x, panel) in panels.iter().enumerate() {
            let mut chart = ChartBuilder::on(panel)
                .margin(8)
                .build_cartesian_2d(0f32..1f32, 0f32..1f32)
                .map_err(|e| fail(&e))?;
            let k = (SPP as f32).sqrt();
            // The strata, faintly.
            let grid = (1..k as u32).flat_map(|i| {
                let t = i as f32 / k;
                [vec![(t, 0.0), (t, 1.0)], vec![(0.0, t), (1.0, t)]]
            });
            chart
                .draw_series(grid.map(|line| PathElement::new(line, BLACK.mix(0.15))))
                .map_err(|e| fail(&e))?;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(0.0, 0.0), (1.0, 1.0)],
                    BLACK.stroke_width(1),
                )))
                .map_err(|e| fail(&e))?;
            sampler.start_pixel(x as u32, 0);
            // Each sample's film position and its first light sample.
            let points: Vec<(Vec2, Vec2)> = (0..SPP)
                .map(|i| (sampler.start_sample(i), sampler.next_2d(Dimension::Light)))
                .collect();
            // Film positions in blue, the same samples' light positions in red.
            chart
                .draw_series(
                    points
                        .iter()
                        .map(|p| Circle::new((p.0.x, p.0.y), 3, BLUE.filled())),
                )
                .map_err(|e| fail(&e))?;
            chart
                .draw_series(
                    points
                        .iter()
                        .map(|p| TriangleMarker::new((p.1.x, p.1.y), 4, RED.filled())),
                )
                .map_err(|e| fail(&e))?;
        }
        Ok(())
    })
}

/// Draw where each sampler puts one pixel's film and light samples, as SVG.
#[derive(Debug, Parser)]
#[command(
    long_about = "Draw where each sampler puts the 16 film samples (blue dots) and light \
                  samples (red triangles) of four neighbouring pixels: one SVG per sampler, \
                  named SAMPLER.svg. By default into target/point-sets/ of the workspace."
)]
struct Args {
    /// Write the pictures into this directory instead of target/point-sets/.
    #[arg(long, value_name = "DIR", conflicts_with = "book")]
    out: Option<PathBuf>,
    /// Write the pictures into the book (book/src/images/point-sets/), as
    /// book/render-figures.sh does.
    #[arg(long)]
    book: bool,
}

fn main() -> std::process::ExitCode {
    let args = common::cli::usage::parsed::<Args>();
    // This package, `tests/tools`, sits two levels below the workspace root.
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let workspace = manifest.ancestors().nth(2).unwrap_or(manifest);
    let folder = match (args.out, args.book) {
        (Some(folder), _) => folder,
        (None, true) => workspace.join("book/src/images/point-sets"),
        (None, false) => workspace.join("target/point-sets"),
    };
    if let Err(message) = common::cli::outputs::prepare_tool_folder(&folder, "independent.svg") {
        common::tell!("error: {message}");
        return std::process::ExitCode::FAILURE;
    }
    for kind in SamplerKind::ALL {
        let path = folder.join(format!("{}.svg", kind.name()));
        if let Err(message) = draw(kind, &path) {
            common::tell!("error: {message}");
            return std::process::ExitCode::FAILURE;
        }
        common::say!("wrote {}", path.display());
    }
    std::process::ExitCode::SUCCESS
}
