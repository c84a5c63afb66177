//! `acceleration`: the time per ray against the number of shapes, with the
//! bounding volume hierarchy and without ("Acceleration" appendix).
//!
//! ```text
//! cargo run --release -p tools --bin acceleration              # into target/reports/
//! cargo run --release -p tools --bin acceleration -- --book    # into book/src/reports/
//! ```
//!
//! On one thread, for 10 to 100 000 random spheres filling a tenth of a
//! cube ([`common::check::random_spheres`]), it times nearest-hit queries
//! of rays from outside into the cube, the fastest of seven runs (the least
//! disturbed by whatever else the machine runs), and writes
//! `acceleration.md` (a table), `.csv` and `.svg` (a log-log plot). It
//! also times the camera rays of `scenes/one-weekend.toml` (the cover of
//! Ray Tracing in One Weekend, 487 spheres, through the centres of a
//! 240 × 135 image) both ways, into `acceleration-one-weekend.md`. The
//! divan benchmark `cargo bench -p common --bench acceleration` measures
//! the same thing with more statistics; this tool writes what the book
//! includes.

use clap::Parser;
use common::check::{random_spheres, rays_into_cube};
use common::scene::{Acceleration, Scene};
use plotters::prelude::*;
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

const COUNTS: [usize; 11] = [2, 4, 8, 16, 32, 48, 64, 100, 1_000, 10_000, 100_000];
const RUNS: usize = 7;

/// One count's measurement.
struct Row {
    count: usize,
    nodes: usize,
    build_ms: f64,
    hierarchy_ns: f64,
    linear_ns: f64,
}

/// Nanoseconds per nearest-hit query of `rays` in `scene`, the fastest of
/// [`RUNS`] runs.
fn nanoseconds_per_ray(scene: &Scene, rays: &[common::ray::Ray]) -> f64 {
    (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            let mut hits = 0u32;
            for ray in rays {
                hits += scene.intersect(black_box(ray)).is_some() as u32;
            }
            black_box(hits);
            start.elapsed().as_secs_f64() * 1e9 / rays.len() as f64
        })
        .fold(f64::INFINITY, f64::min)
}

fn measure(count: usize) -> Row {
    // Thousands of different rays, so that the processor's branch
    // predictor cannot learn their sequence (as it can for a few hundred
    // rays repeated, which flatters the hierarchy's branchy walk); fewer
    // for the slowest linear runs.
    let rays = rays_into_cube((20_000_000 / count).clamp(200, 4_000), 2);
    let linear = random_spheres(count, 1, Acceleration::Linear);
    let mut hierarchy = linear.clone();
    let start = Instant::now();
    hierarchy.set_acceleration(Acceleration::Hierarchy);
    let build_ms = start.elapsed().as_secs_f64() * 1e3;
    Row {
        count,
        nodes: hierarchy.hierarchy().map_or(0, |b| b.node_count()),
        build_ms,
        hierarchy_ns: nanoseconds_per_ray(&hierarchy, &rays),
        linear_ns: nanoseconds_per_ray(&linear, &rays),
    }
}

/// The cover scene's camera rays, nearest hits with and without the
/// hierarchy: a markdown table.
fn one_weekend(workspace: &Path) -> Result<String, String> {
    let path = workspace.join("scenes/one-weekend.toml");
    let scene = Scene::load(&path).map_err(|e| e.to_string())?;
    let (width, height) = (240, 135);
    let camera = scene.camera(width, height);
    let rays: Vec<common::ray::Ray> = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .map(|(x, y)| camera.generate_ray(common::math::Vec2::new(x as f32 + 0.5, y as f32 + 0.5)))
        .collect();
    let mut linear = scene.clone();
    linear.set_acceleration(Acceleration::Linear);
    let hierarchy_ns = nanoseconds_per_ray(&scene, &rays);
    let linear_ns = nanoseconds_per_ray(&linear, &rays);
    Ok(format!(
        "<div class=\"report-table\">\n\n\
         | scene | spheres | ns/ray, hierarchy | ns/ray, linear | linear / hierarchy |\n\
         | --- | ---: | ---: | ---: | ---: |\n\
         | one-weekend.toml, camera rays | {} | {hierarchy_ns:.0} | {linear_ns:.0} | {:.1} |\n\n</div>\n",
        scene.spheres.len(),
        linear_ns / hierarchy_ns
    ))
}

fn table(rows: &[Row]) -> String {
    let mut text = String::from(
        "<div class=\"report-table\">\n\n\
         | spheres | nodes | build (ms) | ns/ray, hierarchy | ns/ray, linear | linear / hierarchy |\n\
         | ---: | ---: | ---: | ---: | ---: | ---: |\n",
    );
    for r in rows {
        let _ = writeln!(
            text,
            "| {} | {} | {:.2} | {:.0} | {:.0} | {:.2} |",
            r.count,
            r.nodes,
            r.build_ms,
            r.hierarchy_ns,
            r.linear_ns,
            r.linear_ns / r.hierarchy_ns
        );
    }
    text.push_str("\n</div>\n");
    text
}

fn csv(rows: &[Row]) -> String {
    let mut text = String::from("spheres,nodes,build_ms,hierarchy_ns_per_ray,linear_ns_per_ray\n");
    for r in rows {
        let _ = writeln!(
            text,
            "{},{},{:.4},{:.2},{:.2}",
            r.count, r.nodes, r.build_ms, r.hierarchy_ns, r.linear_ns
        );
    }
    text
}

/// Which of a row's times a curve shows.
type Column = fn(&Row) -> f64;

fn plot(rows: &[Row], path: &Path) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    if rows.is_empty() {
        return Err(fail(&"there is no measurement to plot"));
    }
    tools::svg::draw_svg(path, (640, 420), |root| {
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let (low, high) = rows.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), r| {
            (
                l.min(r.hierarchy_ns.min(r.linear_ns)),
                h.max(r.hierarchy_ns.max(r.linear_ns)),
            )
        });
        let most = rows.last().map_or(10.0, |r| r.count as f64);
        let mut chart = ChartBuilder::on(root)
            .caption(
                "nearest hit, one thread: time per ray against spheres",
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(
                (1.5..most * 1.5).log_scale(),
                (low / 1.5..high * 1.5).log_scale(),
            )
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .x_desc("spheres")
            .y_desc("ns per ray")
            .draw()
            .map_err(|e| fail(&e))?;
        let series: [(&str, RGBColor, Column); 2] = [
            ("hierarchy", RGBColor(31, 119, 180), |r| r.hierarchy_ns),
            ("linear loops", RGBColor(214, 39, 40), |r| r.linear_ns),
        ];
        for (name, colour, value) in series {
            let points: Vec<(f64, f64)> = rows.iter().map(|r| (r.count as f64, value(r))).collect();
            chart
                .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                .map_err(|e| fail(&e))?
                .label(name)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(3))
                });
            chart
                .draw_series(points.iter().map(|&p| Circle::new(p, 4, colour.filled())))
                .map_err(|e| fail(&e))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(|e| fail(&e))?;
        Ok(())
    })
}

#[derive(Debug, Parser)]
#[command(
    long_about = "Time nearest-hit queries against the number of random spheres, with the \
                  bounding volume hierarchy and with the linear loops, on one thread; write \
                  acceleration.md, .csv and .svg into target/reports/ of the workspace."
)]
struct Args {
    /// Write into this directory instead of target/reports/.
    #[arg(long, value_name = "DIR", conflicts_with = "book")]
    out: Option<PathBuf>,
    /// Write into the book (book/src/reports/).
    #[arg(long)]
    book: bool,
    /// Measure only up to this many spheres (the linear loop at 100 000
    /// takes a while).
    #[arg(long, default_value_t = 100_000, value_parser = common::cli::usage::whole_number::<usize>)]
    max_spheres: usize,
}

fn main() -> std::process::ExitCode {
    let args = common::cli::usage::parsed::<Args>();
    // With no count measured there is no curve: its axes would span zero to
    // infinity, and plotters ran out of memory placing their ticks.
    if args.max_spheres < COUNTS[0] {
        common::tell!(
            "error: --max-spheres must be at least {}, the fewest spheres measured, got {}",
            COUNTS[0],
            args.max_spheres
        );
        return std::process::ExitCode::FAILURE;
    }
    // This package, `tests/tools`, sits two levels below the workspace root.
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let workspace = manifest.ancestors().nth(2).unwrap_or(manifest);
    let folder = match (args.out, args.book) {
        (Some(folder), _) => folder,
        (None, true) => workspace.join("book/src/reports"),
        (None, false) => workspace.join("target/reports"),
    };
    if let Err(message) = common::cli::outputs::prepare_tool_folder(&folder, "acceleration.svg") {
        common::tell!("error: {message}");
        return std::process::ExitCode::FAILURE;
    }
    let rows: Vec<Row> = COUNTS
        .iter()
        .filter(|&&count| count <= args.max_spheres)
        .map(|&count| {
            let row = measure(count);
            common::tell!(
                "{count} spheres: {:.0} ns/ray with the hierarchy, {:.0} without",
                row.hierarchy_ns,
                row.linear_ns
            );
            row
        })
        .collect();
    let cover = match one_weekend(workspace) {
        Ok(text) => text,
        Err(message) => {
            common::tell!("error: {message}");
            return std::process::ExitCode::FAILURE;
        }
    };
    let outputs = [
        ("acceleration.md", table(&rows)),
        ("acceleration.csv", csv(&rows)),
        ("acceleration-one-weekend.md", cover),
    ];
    for (name, text) in outputs {
        let path = folder.join(name);
        // Atomically, as every output of the course: never half a table.
        if let Err(message) = common::image_io::write_atomically(&path, text.as_bytes()) {
            common::tell!("error: {message}");
            return std::process::ExitCode::FAILURE;
        }
        common::say!("wrote {}", path.display());
    }
    let path = folder.join("acceleration.svg");
    if let Err(message) = plot(&rows, &path) {
        common::tell!("error: {message}");
        return std::process::ExitCode::FAILURE;
    }
    common::say!("wrote {}", path.display());
    std::process::ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_rows_is_an_error_not_a_plot() {
        let path = std::env::temp_dir().join(format!("acceleration-{}.svg", std::process::id()));
        let message = plot(&[], &path).unwrap_err();
        assert!(
            message.ends_with("there is no measurement to plot"),
            "{message}"
        );
        assert!(!path.exists());
    }
}
