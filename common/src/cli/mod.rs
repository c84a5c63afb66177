//! The command line every chapter's binary shares (chapter 1).
//!
//! `chapter-binary SCENE -o out.png [--spp N] [--sampler KIND] [--seed S]
//! [--width W] [--height H] [--threads T] [--max-depth D] [--quiet]`. Flags override the
//! scene's `[render]` table. Errors, whether in the arguments, the scene or
//! the output, are printed as one clear message and exit with status 1
//! (clap's own usage errors exit with 2).
//!
//! A chapter with flags of its own (chapter 2's `--light-sampling`, say)
//! declares them as a `clap::Args` struct and calls [`main_with_flags`],
//! which parses them after the shared ones ([`ChapterArgs`]). Every
//! chapter's binary refuses a scene that needs a later chapter
//! ([`check_chapter`]), and every output path is checked before the render
//! ([`outputs`]): none may name an input, and each must be a file in a
//! folder that exists.

pub mod console;
pub mod outputs;
mod summary;
pub mod usage;
mod variance;

pub use summary::{Strategy, Summary};

use crate::image_io::write_linear_images;
use crate::render::{Progress, Render, RenderSettings, SamplingDefaults};
use crate::sampling::SamplerKind;
use crate::scene::{Scene, SceneFeature};
use clap::{CommandFactory, FromArgMatches, Parser};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// The most worker threads accepted. Far more than any machine's cores; a
/// much larger count only fails inside the thread library, which cannot
/// give every thread its stack.
pub const MAX_THREADS: usize = 1024;

/// Render a scene file to an image.
#[derive(Debug, Parser)]
#[command(version)]
pub struct RenderArgs {
    /// The scene to render (a TOML file, see the book's appendix "Scene format and units").
    pub scene: PathBuf,
    /// Output image; `.png` is 8-bit sRGB, `.exr` is linear 32-bit float.
    #[arg(short, long, default_value = "out.png")]
    pub output: PathBuf,
    /// Samples per pixel (a perfect square for the stratified and fixed_pattern samplers); overrides the scene.
    #[arg(long, value_parser = usage::setting_number("spp"))]
    pub spp: Option<u32>,
    /// How samples are placed (default: stratified in chapter 1, sobol from chapter 2 on); overrides the scene.
    #[arg(long, value_enum)]
    pub sampler: Option<SamplerKind>,
    /// Seed of the per-pixel random number generators; overrides the scene.
    #[arg(long, value_parser = usage::whole_number::<u64>)]
    pub seed: Option<u64>,
    /// Image width in pixels; overrides the scene.
    #[arg(long, value_parser = usage::setting_number("width"))]
    pub width: Option<u32>,
    /// Image height in pixels; overrides the scene.
    #[arg(long, value_parser = usage::setting_number("height"))]
    pub height: Option<u32>,
    /// Worker threads (default: one per core); the image does not depend on it.
    #[arg(long, value_parser = usage::whole_number::<usize>)]
    pub threads: Option<usize>,
    /// Maximum number of reflection/refraction bounces; overrides the scene.
    #[arg(long, value_parser = usage::setting_number("max_depth"))]
    pub max_depth: Option<u32>,
    /// Print no progress bar and no summary.
    #[arg(short, long)]
    pub quiet: bool,
    /// Add the rays cast, by kind, to the summary line.
    #[arg(long)]
    pub stats: bool,
    /// Also write the variance of each pixel's mean to this linear `.exr`
    /// file (for `compare --variance`); the image is then rendered as 16
    /// independently seeded batches of spp/16 samples, whose spread gives a
    /// variance that is honest for every sampler.
    #[arg(long)]
    pub variance: Option<PathBuf>,
    /// Adaptive sampling: a pilot pass (a quarter of spp per pixel, at least
    /// 4 or half of spp), then the rest of the budget shared out where the
    /// pilot's neighbours were noisy (the book's "Adaptive sampling" appendix); same mean spp. The
    /// default from chapter 2 on, wherever the settings allow it.
    #[arg(long, conflicts_with = "uniform_spp")]
    pub adaptive_spp: bool,
    /// Every pixel takes spp samples: turns off the adaptive sampling that
    /// chapters 2 to 5 do by default.
    #[arg(long)]
    pub uniform_spp: bool,
}

impl RenderArgs {
    /// The scene's settings with this command line's overrides applied.
    pub fn settings(&self, scene: &Scene) -> Result<RenderSettings, String> {
        let base = scene.settings;
        let settings = RenderSettings {
            width: self.width.unwrap_or(base.width),
            height: self.height.unwrap_or(base.height),
            spp: self.spp.unwrap_or(base.spp),
            sampler: self.sampler.unwrap_or(base.sampler),
            max_depth: self.max_depth.unwrap_or(base.max_depth),
            seed: self.seed.unwrap_or(base.seed),
            adaptive_spp: self.requested_adaptive_spp().unwrap_or(base.adaptive_spp),
            ..base
        };
        settings
            .check()
            .map_err(|message| format!("invalid render settings: {message}"))?;
        Ok(settings)
    }

    /// What the command line says about adaptive sampling: `Some(true)`
    /// for `--adaptive-spp`, `Some(false)` for `--uniform-spp`, `None` to
    /// leave it to the chapter's defaults.
    pub fn requested_adaptive_spp(&self) -> Option<bool> {
        match (self.adaptive_spp, self.uniform_spp) {
            (true, _) => Some(true),
            (_, true) => Some(false),
            (false, false) => None,
        }
    }
}

/// A chapter's renderer: the scene, the final settings and whether to show
/// progress in, the render out.
pub type RenderFn = fn(&Scene, &RenderSettings, Progress) -> Render;

/// Which chapter a binary belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Chapter {
    /// The chapter's number, 1 to 5.
    pub number: u32,
    /// Its binary's name, as printed in messages and the summary.
    pub binary: &'static str,
    /// Its sampler and sample counts when the scene and the command line
    /// leave them open.
    pub defaults: SamplingDefaults,
}

/// The flags of a chapter that adds none.
#[derive(Clone, Copy, Debug, Default, clap::Args)]
pub struct NoFlags {}

impl Strategy for NoFlags {
    fn strategy(&self, _settings: &RenderSettings) -> Option<String> {
        None
    }
}

// Not a doc comment: clap would print it at the top of `--help`, which
// gets the chapter's own description instead (see `main_with_flags`).
// The shared flags followed by a chapter's own.
#[allow(missing_docs)]
#[derive(Debug, Parser)]
#[command(version)]
pub struct ChapterArgs<F: clap::Args> {
    /// The flags every chapter has.
    #[command(flatten)]
    pub render: RenderArgs,
    /// The chapter's own.
    #[command(flatten)]
    pub chapter: F,
}

/// Parses the command line and runs `render`, which says so if the image
/// cannot be allocated; the whole of a chapter's `main` for a chapter
/// without flags of its own.
pub fn main<R>(chapter: Chapter, render: R) -> ExitCode
where
    R: Fn(&Scene, &RenderSettings, Progress) -> Result<Render, String> + Sync,
{
    main_with_flags(chapter, |scene, settings, progress, _: &NoFlags| {
        render(scene, settings, progress)
    })
}

/// Parses the shared flags and the chapter's flags `F`, then runs
/// `render`, which may refuse the chapter's flags with a message before it
/// renders anything.
pub fn main_with_flags<F, R>(chapter: Chapter, render: R) -> ExitCode
where
    F: clap::Args + Strategy + Sync,
    R: Fn(&Scene, &RenderSettings, Progress, &F) -> Result<Render, String> + Sync,
{
    let about = format!(
        "Render a scene file to an image with chapter {}'s ray tracer.",
        chapter.number
    );
    let matches = usage::matched(
        ChapterArgs::<F>::command()
            .name(chapter.binary)
            .about(about.clone())
            .long_about(about),
    );
    let args = ChapterArgs::<F>::from_arg_matches(&matches).unwrap_or_else(|e| usage::exit_with(e));
    let flags = &args.chapter;
    let result = run(chapter, &args.render, flags, |scene, settings, progress| {
        render(scene, settings, progress, flags)
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            // Whatever the message echoes (a path, a name), no control
            // character reaches the terminal.
            crate::tell!("error: {}", crate::printable::printable_lines(&message));
            ExitCode::FAILURE
        }
    }
}

/// Refuses a scene that needs a later chapter than `chapter`, naming that
/// chapter and its binary.
pub fn check_chapter(chapter: Chapter, scene: &Scene) -> Result<(), String> {
    match scene.feature_beyond(chapter.number) {
        None => Ok(()),
        Some(feature) => Err(chapter_refusal(chapter, feature)),
    }
}

/// Why `chapter` cannot render a scene with `feature`, and which binary can.
fn chapter_refusal(chapter: Chapter, feature: SceneFeature) -> String {
    format!(
        "the scene has {feature}, an effect of chapter {number}, which chapter {this} \
         (`{binary}`) cannot render; render it with chapter {number}'s binary: \
         cargo run --release -p {later} -- SCENE",
        number = feature.chapter(),
        this = chapter.number,
        binary = chapter.binary,
        later = feature.binary(),
    )
}

/// The settings a render runs with, checked. In order of precedence: the
/// command line (`args`, and the chapter's own `flags`), then the scene's
/// `[render]` table, and last the chapter's sampling `defaults` for
/// whatever those leave open.
pub fn final_settings(
    args: &RenderArgs,
    scene: &Scene,
    flags: &impl Strategy,
    defaults: SamplingDefaults,
) -> Result<RenderSettings, String> {
    let settings = flags.adjust_settings(&args.settings(scene)?)?;
    let settings = defaults.apply(
        settings,
        args.requested_adaptive_spp().or(scene.adaptive_spp),
    );
    settings
        .check()
        .map_err(|message| format!("invalid render settings: {message}"))?;
    Ok(settings)
}

/// Loads, renders and writes as `args` say, printing the summary line.
/// The chapter's own `flags` adjust the settings and name the strategy;
/// whatever the scene, the command line and the flags leave open comes
/// from the chapter's sampling defaults. `render` may refuse with a
/// message.
pub fn run<R>(
    chapter: Chapter,
    args: &RenderArgs,
    flags: &impl Strategy,
    render: R,
) -> Result<(), String>
where
    R: Fn(&Scene, &RenderSettings, Progress) -> Result<Render, String> + Sync,
{
    // Check everything that can be checked before spending time rendering.
    outputs::check_outputs(&args.output, args.variance.as_deref(), &[&args.scene])?;
    let source = Scene::read_source(&args.scene).map_err(|e| e.to_string())?;
    let scene = Scene::parse_with_sampler(&source, &args.scene, chapter.defaults.sampler)
        .map_err(|e| e.to_string())?;
    // A scene of a later chapter is refused at the key that makes it one.
    if let Some(feature) = scene.feature_beyond(chapter.number) {
        let message = chapter_refusal(chapter, feature);
        return Err(feature
            .error_at_first_use(&args.scene, &source, message)
            .to_string());
    }
    let textures: Vec<&std::path::Path> = scene.texture_files.iter().map(|p| p.as_path()).collect();
    outputs::check_outputs(&args.output, args.variance.as_deref(), &textures)?;
    let settings = final_settings(args, &scene, flags, chapter.defaults)?;
    if args.variance.is_some() {
        variance::check_batches(&settings)?;
    }
    if let Some(threads) = args.threads
        && !(1..=MAX_THREADS).contains(&threads)
    {
        return Err(format!(
            "--threads must be between 1 and {MAX_THREADS}, got {threads}"
        ));
    }
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(threads) = args.threads {
        pool = pool.num_threads(threads);
    }
    let pool = pool
        .build()
        .map_err(|e| format!("cannot start worker threads: {e}"))?;
    let threads = pool.current_num_threads();
    let progress = if args.quiet || !std::io::stderr().is_terminal() {
        Progress::Quiet
    } else {
        Progress::Bar
    };

    let start = Instant::now();
    let result = pool.install(|| match args.variance {
        None => render(&scene, &settings, progress),
        Some(_) => variance::render_batched(&scene, &settings, &render),
    })?;
    let elapsed = start.elapsed();

    let film = &result.film;
    // The image and its variance are written together, all or none.
    let mut images = vec![(args.output.as_path(), film.pixels.as_slice())];
    if let Some(path) = &args.variance {
        images.push((path.as_path(), film.variance.as_slice()));
    }
    write_linear_images(film.width, film.height, &images)?;
    // Said even with --quiet: the image holds values the scene did not.
    for warning in summary::repair_warnings(&result, &settings) {
        crate::tell!("{warning}");
    }
    if !args.quiet {
        let strategy = flags.strategy(&settings);
        let line = Summary {
            chapter: chapter.binary,
            settings: &settings,
            strategy: strategy.as_deref(),
            threads,
            elapsed,
            render: &result,
            output: &args.output,
        };
        crate::tell!("{}", line.line(args.stats));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    const SCENE: &str = r#"
[render]
sampler = "sobol"
spp = 8

[camera]
eye = [0.0, 0.0, 0.0]
look_at = [0.0, 0.0, -1.0]
fov = 40.0
"#;

    fn args(flags: &[&str]) -> RenderArgs {
        let command_line = ["chapter", "scene.toml"].iter().chain(flags);
        RenderArgs::try_parse_from(command_line).expect("valid arguments")
    }

    #[test]
    fn the_sampler_comes_from_the_scene_unless_the_command_line_names_one() {
        let scene = Scene::parse(SCENE, Path::new("scene.toml")).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(scene.settings.sampler, SamplerKind::Sobol);
        assert_eq!(
            args(&[]).settings(&scene).unwrap().sampler,
            SamplerKind::Sobol
        );
        let independent = args(&["--sampler", "independent"])
            .settings(&scene)
            .unwrap();
        assert_eq!(independent.sampler, SamplerKind::Independent);
        // 8 spp suits sobol but not a k x k grid.
        let message = args(&["--sampler", "fixed_pattern"])
            .settings(&scene)
            .unwrap_err();
        assert!(message.contains("perfect square"), "{message}");

        let plain = SCENE
            .replace("sampler = \"sobol\"\n", "")
            .replace("spp = 8", "spp = 9");
        let scene = Scene::parse(&plain, Path::new("scene.toml")).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(scene.settings.sampler, SamplerKind::Stratified);
    }

    /// The settings `run` would render with, for a chapter with `defaults`
    /// and no flags of its own.
    fn resolved(
        text: &str,
        defaults: SamplingDefaults,
        flags: &[&str],
    ) -> Result<RenderSettings, String> {
        let scene = Scene::parse_with_sampler(text, Path::new("scene.toml"), defaults.sampler)
            .map_err(|e| e.to_string())?;
        final_settings(&args(flags), &scene, &NoFlags {}, defaults)
    }

    #[test]
    fn from_chapter_2_on_a_scene_that_says_nothing_gets_sobol_and_adaptive_spp() {
        let plain = SCENE.replace("sampler = \"sobol\"\n", "");
        let later = SamplingDefaults::SOBOL_ADAPTIVE;
        let settings = resolved(&plain, later, &[]).unwrap();
        assert_eq!(settings.sampler, SamplerKind::Sobol);
        assert!(settings.adaptive_spp);
        // Chapter 1 keeps what it teaches, and refuses 8 spp for its
        // stratified sampler at the line of `spp`.
        let message = resolved(&plain, SamplingDefaults::STRATIFIED_UNIFORM, &[]).unwrap_err();
        assert!(
            message.contains("scene.toml:3:") && message.contains("perfect square"),
            "{message}"
        );

        // Each default gives way: to the command line, and to the scene.
        let uniform = resolved(&plain, later, &["--uniform-spp"]).unwrap();
        assert!(!uniform.adaptive_spp);
        let named = plain.replace(
            "spp = 8",
            "spp = 9\nsampler = \"stratified\"\nadaptive_spp = false",
        );
        let settings = resolved(&named, later, &[]).unwrap();
        assert_eq!(settings.sampler, SamplerKind::Stratified);
        assert!(!settings.adaptive_spp);
        assert!(
            resolved(&named, later, &["--adaptive-spp"])
                .unwrap()
                .adaptive_spp
        );
        // Asking for both is a usage error.
        assert!(
            RenderArgs::try_parse_from(["chapter", "s.toml", "--adaptive-spp", "--uniform-spp"])
                .is_err()
        );
    }

    #[test]
    fn unknown_sampler_names_are_refused_with_the_known_ones() {
        let scene = SCENE.replace("sobol", "halton");
        let message = Scene::parse(&scene, Path::new("scene.toml"))
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("halton") && message.contains("fixed_pattern"),
            "{message}"
        );
        let error = RenderArgs::try_parse_from(["chapter", "scene.toml", "--sampler", "halton"])
            .unwrap_err()
            .to_string();
        assert!(error.contains("fixed_pattern"), "{error}");
    }
}
