//! `whitted`: renders a scene with chapter 1's Whitted ray tracer.
//!
//! `cargo run --release -p whitted -- scenes/whitted.toml -o whitted.png`

use std::process::ExitCode;

fn main() -> ExitCode {
    let chapter = common::cli::Chapter {
        number: 1,
        binary: "whitted",
        defaults: common::render::SamplingDefaults::STRATIFIED_UNIFORM,
    };
    common::cli::main(chapter, whitted::render)
}
