//! `rough-reflection`: renders a scene with chapter 3's tracer.
//!
//! `cargo run --release -p rough-reflection -- scenes/rough-reflection.toml -o rough.png
//! [--gloss-estimator seed|uniform|importance] [--gloss-rays 16]`, plus
//! chapter 2's flags.

use common::cli::main_with_flags;
use rough_reflection::RoughReflectionFlags;
use std::process::ExitCode;

fn main() -> ExitCode {
    let chapter = rough_reflection::CHAPTER;
    main_with_flags(
        chapter,
        |scene, settings, progress, flags: &RoughReflectionFlags| {
            let tracer = flags.tracer(settings)?;
            whitted::try_render_with(&tracer, scene, settings, progress)
        },
    )
}
