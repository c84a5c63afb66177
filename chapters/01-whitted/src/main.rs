//! `whitted`: renders a scene with chapter 1's Whitted ray tracer.
//!
//! `cargo run --release -p whitted -- scenes/whitted.toml -o whitted.png`

use std::process::ExitCode;

fn main() -> ExitCode {
    let chapter = whitted::CHAPTER;
    common::cli::main(chapter, |scene, settings, progress| {
        whitted::try_render_with(&whitted::Whitted, scene, settings, progress)
    })
}
