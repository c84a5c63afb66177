//! `soft-shadows`: renders a scene with chapter 2's tracer.
//!
//! `cargo run --release -p soft-shadows -- scenes/soft-shadows.toml -o soft.png
//! [--light-sampling area|solid_angle|adaptive] [--shadow-rays 16 [--shadow-jitter random_jitter|constant_jitter]]`

use common::cli::main_with_flags;
use soft_shadows::SoftShadowFlags;
use std::process::ExitCode;

fn main() -> ExitCode {
    let chapter = soft_shadows::CHAPTER;
    main_with_flags(
        chapter,
        |scene, settings, progress, flags: &SoftShadowFlags| {
            let tracer = flags.tracer(settings)?;
            whitted::try_render_with(&tracer, scene, settings, progress)
        },
    )
}
