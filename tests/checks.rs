//! The cross-chapter checks, as one test binary with a module per concern:
//! every scene renders finite with every chapter that can draw it, the same
//! scene and seed give the same bytes on 1 and 2 threads, the BVH changes no
//! byte, the fuzzed scene loader never panics, and radiance beyond `f32`'s
//! range leaves every pixel finite.
//!
//! One binary, not one per file, because each test binary links all five
//! chapters' renderers, and because cargo runs test binaries one after
//! another where one binary runs its tests side by side. Run one file's
//! tests with its name as the filter:
//!
//! ```text
//! cargo test -p reference-tests --test checks fuzz_scenes::
//! ```

mod acceleration;
mod determinism;
mod every_scene;
mod fuzz_scenes;
mod too_bright;
