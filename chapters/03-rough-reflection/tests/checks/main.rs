//! Every check of chapter 3 but its step checks (`tests/steps.rs`), as one
//! test binary with a module per concern.
//!
//! One binary, not one per file, because each test binary links the
//! renderer and compiles its generic render loop again for the tracers it
//! renders with, and because cargo runs test binaries one after another
//! where one binary runs its tests side by side: the README's test command
//! is the faster for it. Run one file's tests with its name as the filter:
//!
//! ```text
//! cargo test -p rough-reflection --test checks reference::
//! ```

mod cli;
mod earlier_steps;
mod furnace;
mod hard_cases;
mod ray_counts;
mod reference;
mod snapshots;
mod support;
