//! `depth-of-field`: renders a scene with chapter 4's tracer.
//!
//! `cargo run --release -p depth-of-field -- scenes/depth-of-field.toml -o dof.png
//! [--aperture-radius 0.1] [--focus-distance 4] [--aperture disk|square]
//! [--lens-samples 16] [--lens-sampler sobol]`, plus chapter 3's and
//! chapter 2's flags.

use common::cli::main_with_flags;
use depth_of_field::DepthOfFieldFlags;
use std::process::ExitCode;

fn main() -> ExitCode {
    let chapter = depth_of_field::CHAPTER;
    main_with_flags(
        chapter,
        |scene, settings, progress, flags: &DepthOfFieldFlags| {
            let tracer = flags.tracer(settings)?;
            whitted::try_render_with(&tracer, scene, settings, progress)
        },
    )
}
