//! `report`: speed against error for every strategy of every chapter.
//!
//! ```text
//! cargo run --release -p tools --bin report              # every chapter, into target/reports/
//! cargo run --release -p tools --bin report -- --chapter 1
//! cargo run --release -p tools --bin report -- --book     # into book/src/reports/
//! ```
//!
//! For each chapter's scene and each strategy × samples per pixel, renders
//! the image `--runs` times with different seeds (median wall time; run it
//! on a quiet machine), counts rays, and measures the RMSE (from the mean
//! squared error over the runs) against a converged reference, rendered once at `--reference-spp` and cached under
//! `target/report-cache/`. Writes `NAME.csv`, `NAME.md` (a table ready to
//! include in the book) and `NAME.svg` (log-log RMSE against time) to
//! `--out`, by default `target/reports/` of the workspace, so a reader's run
//! never overwrites the book's tracked reports. Writing into the book is
//! the explicit `--book`, which `book/render-figures.sh` passes.
//!
//! A chapter may add tables of its own, written beside its report as
//! `NAME-SUFFIX.md` and `.csv`: chapter 3 adds the time each strategy takes
//! to reach a target error (`time_to_error.rs`), the cost against the depth
//! limit (`depth_cost.rs`) and the biases of the 2005 project's estimator
//! where the exact answer is known (`gloss_bias.rs`).

mod chapters;
mod depth_cost;
mod gloss_bias;
mod measure;
mod output;
mod time_to_error;

use clap::Parser;
use common::film::Film;
use common::image_io::{read_linear_image, write_linear_image};
use common::render::RenderSettings;
use common::scene::Scene;
use measure::measure;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Measure error against time for each chapter's strategies.
#[derive(Debug, Parser)]
#[command(
    long_about = "Measure error against time for each chapter's strategies: for each \
                  strategy and samples per pixel, render the chapter's scene --runs times \
                  with different seeds, keep the median wall time, count rays, and measure \
                  the RMSE against a converged reference (cached under target/report-cache/). \
                  Writes NAME.csv, NAME.md and NAME.svg per report, by default into \
                  target/reports/ of the workspace. Timings are only meaningful on a quiet \
                  machine."
)]
struct Args {
    /// Only this chapter (1, 2, ...); default: every chapter.
    #[arg(long, value_parser = common::cli::usage::whole_number::<u32>)]
    chapter: Option<u32>,
    /// Only the report of this name (e.g. chapter-2-soft-shadows-near).
    #[arg(long)]
    name: Option<String>,
    /// Samples per pixel to measure, comma separated.
    #[arg(long, value_delimiter = ',', default_value = "1,4,16,64", value_parser = common::cli::usage::whole_number::<u32>)]
    spp: Vec<u32>,
    /// Image width (default: the chapter's report size).
    #[arg(long, value_parser = common::cli::usage::whole_number::<u32>)]
    width: Option<u32>,
    /// Image height (default: the chapter's report size).
    #[arg(long, value_parser = common::cli::usage::whole_number::<u32>)]
    height: Option<u32>,
    /// Runs per measurement, 1 to 1000; the median time is kept.
    #[arg(long, default_value_t = 3, value_parser = common::cli::usage::whole_number_between(1u32, MAX_RUNS))]
    runs: u32,
    /// Samples per pixel of the converged reference.
    #[arg(long, default_value_t = 4096, value_parser = common::cli::usage::whole_number::<u32>)]
    reference_spp: u32,
    /// Write the reports into this directory instead of target/reports/.
    #[arg(long, value_name = "DIR", conflicts_with = "book")]
    out: Option<PathBuf>,
    /// Write the reports into the book (book/src/reports/), replacing the
    /// tracked ones, as book/render-figures.sh does.
    #[arg(long)]
    book: bool,
}

/// The most runs per measurement: each is a whole render.
const MAX_RUNS: u32 = 1000;

impl Args {
    /// The directory the reports go to: `--out`, the book's with `--book`,
    /// else under `target/`.
    fn out(&self) -> PathBuf {
        match (&self.out, self.book) {
            (Some(folder), _) => folder.clone(),
            (None, true) => workspace_root().join("book/src/reports"),
            (None, false) => workspace_root().join("target/reports"),
        }
    }
}

/// The workspace root, two levels above this package (`tests/tools`).
fn workspace_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest
        .ancestors()
        .nth(2)
        .unwrap_or(manifest)
        .to_path_buf()
}

/// The converged reference, from the cache or rendered now.
fn reference(
    chapter: &chapters::Chapter,
    scene: &Scene,
    settings: &RenderSettings,
) -> Result<Film, String> {
    let scene_text =
        std::fs::read_to_string(workspace_root().join(chapter.scene)).map_err(|e| e.to_string())?;
    let mut hasher = DefaultHasher::new();
    (
        scene_text,
        chapter.name,
        settings.width,
        settings.height,
        settings.spp,
        settings.seed,
    )
        .hash(&mut hasher);
    let cache = workspace_root().join("target/report-cache");
    let file = format!("{}-{:016x}.exr", chapter.name, hasher.finish());
    let path = cache.join(&file);
    if let Ok((width, height, pixels)) = read_linear_image(&path)
        && (width, height) == (settings.width, settings.height)
    {
        common::tell!("reference: cached {}", path.display());
        let variance = vec![Default::default(); pixels.len()];
        return Ok(Film {
            width,
            height,
            pixels,
            variance,
        });
    }
    // The cache only saves time: a folder it cannot use is said before the
    // reference is rendered (which may take minutes), and the report goes
    // on without it.
    let cached = common::cli::outputs::prepare_tool_folder(&cache, &file);
    if let Err(message) = &cached {
        common::tell!("warning: the reference will not be cached: {message}");
    }
    common::tell!(
        "reference: rendering {} at {} spp ...",
        chapter.scene,
        settings.spp
    );
    let film = (chapter.reference)(scene, settings).film;
    if cached.is_ok()
        && let Err(message) = write_linear_image(&path, film.width, film.height, &film.pixels)
    {
        common::tell!("warning: the reference was not cached: {message}");
    }
    Ok(film)
}

fn report(chapter: &chapters::Chapter, args: &Args) -> Result<(), String> {
    let scene = Scene::load(&workspace_root().join(chapter.scene)).map_err(|e| e.to_string())?;
    let (width, height) = (
        args.width.unwrap_or(chapter.size.0),
        args.height.unwrap_or(chapter.size.1),
    );
    let base = RenderSettings {
        width,
        height,
        seed: 1,
        ..scene.settings
    };
    let reference_settings = RenderSettings {
        spp: args.reference_spp,
        seed: 0x00c0_ffee,
        ..base
    };
    // Checked before the reference, which may take minutes: an image too
    // large to allocate would otherwise end in a panic inside the render,
    // and an spp out of range was skipped, strategy by strategy.
    base.check()
        .map_err(|message| format!("invalid report settings: {message}"))?;
    reference_settings
        .check()
        .map_err(|message| format!("--reference-spp {}: {message}", args.reference_spp))?;
    for &spp in &args.spp {
        RenderSettings { spp, ..base }
            .check()
            .map_err(|message| format!("--spp {spp}: {message}"))?;
    }
    let out = args.out();
    common::cli::outputs::prepare_tool_folder(&out, &format!("{}.md", chapter.name))?;
    let reference = reference(chapter, &scene, &reference_settings)?;
    let mut rows = Vec::new();
    for strategy in (chapter.strategies)() {
        for &spp in &args.spp {
            let settings = RenderSettings { spp, ..base };
            if let Err(message) = (strategy.accepts)(&settings) {
                common::tell!("skip {} at {spp} spp: {message}", strategy.strategy.name);
                continue;
            }
            let runs = args.runs as usize;
            let row = measure(&strategy.strategy, &scene, &settings, runs, &reference);
            common::tell!(
                "{:>14} {:>5} spp: {:.3} s, RMSE {:.5}, efficiency {:.3e}",
                row.strategy,
                row.spp,
                row.seconds,
                row.rmse,
                row.efficiency
            );
            rows.push(row);
        }
    }
    let threads = rayon::current_num_threads();
    let how = format!(
        "{} at {}x{}, {threads} threads; time: median of {} runs with different seeds, RMSE: \
         from their mean squared error; reference: {} spp. \
         Reproduce: `cargo run --release -p tools --bin report -- --chapter {}`.",
        chapter.scene, width, height, args.runs, args.reference_spp, chapter.number
    );
    let write = |extension: &str, text: String| {
        common::image_io::write_atomically(
            &out.join(format!("{}.{extension}", chapter.name)),
            text.as_bytes(),
        )
    };
    write("csv", output::csv(&rows))?;
    write("md", output::markdown(&rows, chapter.title, &how))?;
    output::plot(
        &rows,
        chapter.title,
        &out.join(format!("{}.svg", chapter.name)),
    )?;
    common::tell!("wrote {}/{}.{{csv,md,svg}}", out.display(), chapter.name);
    let input = chapters::ExtraInput {
        scene: &scene,
        settings: &base,
        rows: &rows,
        runs: args.runs as usize,
        how: &how,
    };
    for extra in (chapter.extras)(&input)? {
        let name = format!("{}-{}", chapter.name, extra.suffix);
        let write = |extension: &str, text: &str| {
            common::image_io::write_atomically(
                &out.join(format!("{name}.{extension}")),
                text.as_bytes(),
            )
        };
        write("md", &extra.markdown)?;
        write("csv", &extra.csv)?;
        common::tell!("wrote {}/{name}.{{csv,md}}", out.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args = common::cli::usage::parsed::<Args>();
    let chapters = chapters::all();
    let selected: Vec<_> = chapters
        .iter()
        .filter(|c| args.chapter.is_none_or(|n| n == c.number))
        .filter(|c| args.name.as_deref().is_none_or(|name| name == c.name))
        .collect();
    if selected.is_empty() {
        let known: Vec<String> = chapters
            .iter()
            .map(|c| format!("{} (chapter {})", c.name, c.number))
            .collect();
        common::tell!(
            "error: no report matches; the reports are: {}",
            known.join(", ")
        );
        return ExitCode::from(2);
    }
    for chapter in selected {
        if let Err(message) = report(chapter, &args) {
            common::tell!("error: {message}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An image too large to allocate is refused before the reference is
    /// rendered (it panicked inside the render, after a "rendering"
    /// line), and a report of no runs is refused by the parser.
    #[test]
    fn absurd_settings_are_refused_before_any_render() {
        let chapters = chapters::all();
        let whitted = chapters.iter().find(|c| c.number == 1).expect("chapter 1");
        let args = Args::try_parse_from(["report", "--width", "99999999"]).unwrap();
        let message = report(whitted, &args).unwrap_err();
        assert!(
            message.contains("width must be between 1 and 16384 pixels, got 99999999"),
            "{message}"
        );
        let args = Args::try_parse_from(["report", "--reference-spp", "0"]).unwrap();
        let message = report(whitted, &args).unwrap_err();
        assert!(
            message.starts_with("--reference-spp 0: spp must be between"),
            "{message}"
        );
        assert!(Args::try_parse_from(["report", "--runs", "0"]).is_err());
        // The parser's type is the field's: reading it does not panic.
        let args = Args::try_parse_from(["report", "--runs", "2"]).unwrap();
        assert_eq!(args.runs, 2);
        let word = Args::try_parse_from(["report", "--runs", "x"]).unwrap_err();
        assert!(
            word.to_string().contains("expected a whole number"),
            "{word}"
        );
        // Every spp measured is checked, not skipped strategy by strategy.
        let args = Args::try_parse_from(["report", "--spp", "4,0"]).unwrap();
        let message = report(whitted, &args).unwrap_err();
        assert!(
            message.contains("--spp 0: spp must be between 1 and 65536, got 0"),
            "{message}"
        );
    }

    /// A report folder that cannot be made is refused, with its path and
    /// why, before the reference is read or rendered; it was found after
    /// the whole measurement, as "Not a directory (os error 20)".
    #[test]
    fn an_unusable_report_folder_is_refused_first() {
        let file = std::env::temp_dir().join(format!("report-out-{}", std::process::id()));
        std::fs::write(&file, "a file, not a folder").unwrap();
        let inside = file.join("reports");
        let chapters = chapters::all();
        let whitted = chapters.iter().find(|c| c.number == 1).expect("chapter 1");
        let out = inside.to_str().unwrap();
        let args = Args::try_parse_from(["report", "--out", out]).unwrap();
        let message = report(whitted, &args).unwrap_err();
        assert!(
            message.starts_with("cannot create the folder")
                && message.contains("a part of the path is a file, not a folder"),
            "{message}"
        );
        let args = Args::try_parse_from(["report", "--out", file.to_str().unwrap()]).unwrap();
        let message = report(whitted, &args).unwrap_err();
        assert!(message.ends_with("it is a file, not a folder"), "{message}");
        std::fs::remove_file(&file).unwrap();
    }
}
