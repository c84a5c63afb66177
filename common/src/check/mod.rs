//! Checking a render: snapshots and statistical reference tests
//! (chapter 1; every chapter's tests use them).
//!
//! - [`snapshot_text`] turns a small render into a short text for an insta
//!   snapshot (a hash of its exact bytes, its mean and a thumbnail), the
//!   regression guard reviewed with `cargo insta review`; [`check_snapshot`]
//!   writes the new and old images and their difference when it changes.
//! - [`check_against_reference`] compares a render with a stored converged
//!   reference statistically, so that any correct implementation passes,
//!   not only ours bit for bit, using the honest per-pixel variance of
//!   [`render_in_batches`] (batch means).
//! - [`run_tiny_render`] and [`parse_flags`] drive a chapter's binary and
//!   its own flags.
//! - [`random_spheres`] and [`rays_into_cube`] are the scenes and rays the
//!   hierarchy is measured on (the "Acceleration" appendix).

mod batch_means;
mod chapter_binary;
mod random_spheres;
mod reference;
mod settings;
mod snapshot;

pub use batch_means::{BATCHES, batch_seed, render_in_batches, try_render_in_batches};
pub use chapter_binary::{parse_flags, run_tiny_render, try_parse_flags};
pub use random_spheres::{random_spheres, rays_into_cube};
pub use reference::{
    MAX_MEAN_RELATIVE_ERROR, MAX_MEAN_Z_SQUARED, MEAN_Z_SIGMAS, MIN_Z_PASS_RATE,
    WRITE_REFERENCES_VARIABLE, Z_THRESHOLD, assert_batches_match_reference,
    assert_matches_reference, check_against_reference, max_mean_z,
};
pub use settings::{reference_test_settings, snapshot_settings};
pub use snapshot::{check_snapshot, snapshot_text};
