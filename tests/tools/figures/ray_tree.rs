//! `ray-tree`: what the cut-offs of the ray tree save on the Whitted scene
//! (chapter 1, "The recursion").
//!
//! ```text
//! cargo run --release -p tools --bin ray-tree             # into target/ray-tree/
//! cargo run --release -p tools --bin ray-tree -- --book   # into the book
//! ```
//!
//! Renders `scenes/whitted.toml` at its own settings twice over: with the
//! course's limits (`RayTreeLimits::new`: depth, throughput cut-off and
//! budget) and with Whitted's own (`RayTreeLimits::depth_only`), the two
//! alternating `--runs` times (median wall time of each). Writes a markdown
//! table of the rays each cast, by kind, their time and rate, and how far
//! apart the two images are (`ray-tree.md`). The rays and the images are
//! deterministic; the times belong to a quiet machine.

use clap::Parser;
use common::render::{Progress, Render};
use common::scene::Scene;
use common::stats::{image_metrics, median};
use std::path::{Path, PathBuf};
use std::time::Instant;
use whitted::{RayTreeLimits, Whitted};

const SCENE: &str = "scenes/whitted.toml";

#[derive(Debug, Parser)]
#[command(
    long_about = "Render the Whitted scene with the course's ray-tree limits and with \
                  Whitted's depth limit alone, alternating, and write a table of the rays, \
                  the time and the difference between the two images (ray-tree.md). By \
                  default into target/ray-tree/ of the workspace."
)]
struct Args {
    /// Renders of each kind; the median time is kept.
    #[arg(long, default_value_t = 5, value_parser = common::cli::usage::whole_number_between(1u32, 100))]
    runs: u32,
    /// Write the table into the book (book/src/generated/), as
    /// book/render-figures.sh does.
    #[arg(long)]
    book: bool,
}

/// One kind of limits: its renders' image and rays (the same every run)
/// and the median of their times.
struct Measured {
    render: Render,
    seconds: f64,
}

/// The table: one row per kind of limits, then the images' difference.
fn table(course: &Measured, whitted: &Measured, runs: u32, threads: usize) -> String {
    let row = |name: &str, m: &Measured| {
        let rays = &m.render.rays;
        let millions = |count: u64| format!("{:.2} M", count as f64 / 1e6);
        format!(
            "| {name} | {} | {} | {} | {} | {:.3} s | {:.2} |\n",
            millions(rays.shadow),
            millions(rays.reflection),
            millions(rays.refraction),
            millions(rays.total()),
            m.seconds,
            rays.total() as f64 / m.seconds / 1e6
        )
    };
    let apart = image_metrics(&course.render.film.pixels, &whitted.render.film.pixels);
    let (rmse, largest) = (apart.rmse, apart.max_abs_difference);
    let saved = 1.0 - course.render.rays.total() as f64 / whitted.render.rays.total() as f64;
    let faster = whitted.seconds / course.seconds;
    format!(
        "| limits | shadow | reflection | refraction | all rays | time | Mrays/s |\n\
         | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n\
         {}{}\n\
         The course's limits stop at the depth limit, below a throughput of 1e-5 and at \
         the ray budget; Whitted's at the depth limit only. `{SCENE}` at its own \
         settings, {:.2} M camera rays, on {threads} threads; time: median of {runs} \
         alternating renders of each. The course's limits cast {:.0}% fewer rays \
         and take {faster:.2}x less time; the two images differ by an RMSE of {rmse:.1e}, \
         at most {largest:.1e} in any pixel. Reproduce: \
         `cargo run --release -p tools --bin ray-tree`.\n",
        row("course", course),
        row("Whitted's", whitted),
        course.render.rays.camera as f64 / 1e6,
        100.0 * saved,
    )
}

fn run(args: &Args) -> Result<(), String> {
    // This package, `tests/tools`, sits two levels below the workspace root.
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let workspace = manifest.ancestors().nth(2).unwrap_or(manifest);
    let folder: PathBuf = if args.book {
        workspace.join("book/src/generated")
    } else {
        workspace.join("target/ray-tree")
    };
    common::cli::outputs::prepare_tool_folder(&folder, "ray-tree.md")?;
    let scene = Scene::load(&workspace.join(SCENE)).map_err(|e| e.to_string())?;
    let settings = scene.settings;
    settings.check()?;
    let render = |limits: RayTreeLimits| {
        let start = Instant::now();
        let render =
            whitted::render_with_limits(&Whitted, &scene, &settings, limits, Progress::Quiet);
        (render, start.elapsed().as_secs_f64())
    };
    let kinds = [
        RayTreeLimits::new(settings.max_depth),
        RayTreeLimits::depth_only(settings.max_depth),
    ];
    let mut times = [Vec::new(), Vec::new()];
    let mut renders = [None, None];
    for _ in 0..args.runs {
        for (kind, limits) in kinds.iter().enumerate() {
            let (render, seconds) = render(*limits);
            times[kind].push(seconds);
            renders[kind] = Some(render);
        }
    }
    let [course, whitted] = [0, 1].map(|kind| Measured {
        render: renders[kind].take().expect("at least one run"),
        seconds: median(&mut times[kind]),
    });
    let text = table(&course, &whitted, args.runs, rayon::current_num_threads());
    print!("{text}");
    let path = folder.join("ray-tree.md");
    common::image_io::write_atomically(&path, text.as_bytes())?;
    common::tell!("wrote {}", path.display());
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run(&common::cli::usage::parsed::<Args>()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(message) => {
            common::tell!("error: {message}");
            std::process::ExitCode::FAILURE
        }
    }
}
