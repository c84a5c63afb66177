//! Every check of chapter 1 but its step checks (`tests/steps.rs`), as one
//! test binary with a module per concern.
//!
//! One binary, not one per file, because each test binary links the
//! renderer and compiles its generic render loop again for the tracers it
//! renders with, and because cargo runs test binaries one after another
//! where one binary runs its tests side by side: the README's test command
//! is the faster for it. Run one file's tests with its name as the filter:
//!
//! ```text
//! cargo test -p whitted --test checks reference::
//! ```

#[macro_use]
mod harness;

mod bad_input;
mod bad_input_limits;
mod chain;
mod full_streams;
mod interrupted_write;
mod materials;
mod out_of_memory;
mod physics;
mod point_light_direction;
mod ray_counts;
mod reference;
mod shadow_rays;
mod snapshots;
