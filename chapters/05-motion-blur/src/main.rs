//! `motion-blur`: renders a scene with chapter 5's tracer.
//!
//! `cargo run --release -p motion-blur -- scenes/closing.toml -o closing.png
//! [--time-scheme decorrelated|shared_pattern] [--time-samples N]`, plus the
//! earlier chapters' flags.

use common::cli::main_with_flags;
use motion_blur::MotionBlurFlags;
use std::process::ExitCode;

fn main() -> ExitCode {
    let chapter = motion_blur::CHAPTER;
    main_with_flags(
        chapter,
        |scene, settings, progress, flags: &MotionBlurFlags| {
            let tracer = flags.tracer(settings)?;
            motion_blur::try_render_with(&tracer, scene, settings, progress)
        },
    )
}
