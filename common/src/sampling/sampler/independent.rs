//! Independent uniform samples (chapter 1's baseline; pbrt-v4 section 8.4,
//! `IndependentSampler`).
//!
//! Every coordinate is a fresh uniform random number. Nothing keeps the
//! samples apart, so they clump and leave gaps, and the error of a pixel
//! falls as `1 / √N` whatever the integrand: the yardstick every other
//! strategy is measured against. It takes any number of samples. (The film
//! dimension is drawn in `mod.rs`, from the pixel's own generator.)

use super::hashed_uniforms;
use crate::math::Vec2;

// ANCHOR: independent_strategy
/// Sample `index` of the 2D dimension whose key is `key`: a hash of the two,
/// which is as good as a fresh random number and needs no stored state.
pub(super) fn sample_2d(key: u64, index: u32) -> Vec2 {
    hashed_uniforms(key, index)
}

/// Sample `index` of a 1D dimension.
pub(super) fn sample_1d(key: u64, index: u32) -> f32 {
    hashed_uniforms(key, index).x
}
// ANCHOR_END: independent_strategy
