//! Stratified samples with per-pixel, per-dimension permutations (chapters
//! 1 to 5; pbrt-v4 section 8.5, `StratifiedSampler`; Cook, Porter and
//! Carpenter 1984), and the fixed pattern of the 2005 project.
//!
//! Each 2D dimension is cut into `k × k` strata and each 1D dimension into
//! `spp = k²` intervals; every stratum gets exactly one of the pixel's
//! samples, jittered afresh. The film gives sample `i` stratum `i`, as
//! chapter 1 does. If every dimension did the same, sample 0 would always
//! take the top-left film cell *and* the top-left corner of the light *and*
//! of the lens: the dimensions would be correlated, and the errors of the
//! strata would add up instead of cancelling. So each further dimension
//! gives sample `i` stratum `π(i)`, where `π` is a random permutation of
//! `0..spp` chosen by the dimension's key (a hash of the seed, the pixel
//! and the dimension's number). Cook's paper did the same with precomputed
//! look-up tables; we compute `π(i)` on demand with Kensler's hashed
//! permutation, as pbrt-v4 does, so no table is stored however many
//! dimensions a path draws.
//!
//! The fixed pattern (`SamplerKind::FixedPattern`) is these same points with
//! a key that ignores the pixel: every pixel gets the same pattern. Each
//! pixel is as well stratified as with the stratified kind, but the error is
//! the same in neighbouring pixels, so it shows as a regular pattern
//! (aliasing) rather than as noise. The book compares the two; the
//! decorrelation test in `tests.rs` shows the statistic that flags it.

use super::hashed_uniforms;
use crate::math::Vec2;
use crate::sampling::{column_and_row, keep_in_stratum};

// ANCHOR: stratified_strategy
/// Sample `index` of a 2D dimension of `k × k` strata whose key is `key`.
pub(super) fn sample_2d(key: u64, index: u32, strata_per_axis: u32) -> Vec2 {
    let k = strata_per_axis;
    let stratum = permutation_element(index, k * k, key as u32);
    let (column, row) = column_and_row(stratum, k);
    let jitter = hashed_uniforms(key, index);
    let point = (Vec2::new(column as f32, row as f32) + jitter) / k as f32;
    Vec2::new(
        keep_in_stratum(point.x, column, k),
        keep_in_stratum(point.y, row, k),
    )
}

/// Sample `index` of a 1D dimension of `spp` intervals whose key is `key`.
pub(super) fn sample_1d(key: u64, index: u32, spp: u32) -> f32 {
    let stratum = permutation_element(index, spp, key as u32);
    let jitter = hashed_uniforms(key, index).x;
    // In f64 the jitter keeps all its 24 bits even in stratum 65535.
    let point = ((stratum as f64 + jitter as f64) / spp as f64) as f32;
    keep_in_stratum(point, stratum, spp)
}
// ANCHOR_END: stratified_strategy

// ANCHOR: permutation_element
/// Element `index` of a pseudo-random permutation of `0..length` chosen by
/// `key` (Kensler, "Correlated Multi-Jittered Sampling", Pixar technical
/// memo 13-01, 2013; pbrt-v4's `PermutationElement`).
///
/// An invertible hash scrambles `index` within the smallest power of two
/// that holds `length`; values that land outside `0..length` are hashed
/// again ("cycle walking"), so distinct indices always give distinct
/// elements, and each key gives its own permutation.
#[inline]
pub(super) fn permutation_element(index: u32, length: u32, key: u32) -> u32 {
    debug_assert!(index < length);
    // All ones up to the highest bit of length - 1.
    let mask = match length {
        1 => 0,
        _ => u32::MAX >> (length - 1).leading_zeros(),
    };
    let (mut i, p) = (index, key);
    loop {
        // Each step below is invertible on the `mask` bits (xor with a
        // constant, multiplication by an odd number, xor with a right
        // shift of the masked value), so this is a bijection of 0..=mask.
        i ^= p;
        i = i.wrapping_mul(0xe170_893d);
        i ^= p >> 16;
        i ^= (i & mask) >> 4;
        i ^= p >> 8;
        i = i.wrapping_mul(0x0929_eb3f);
        i ^= p >> 23;
        i ^= (i & mask) >> 1;
        i = i.wrapping_mul(1 | p >> 27);
        i = i.wrapping_mul(0x6935_fa69);
        i ^= (i & mask) >> 11;
        i = i.wrapping_mul(0x74dc_b303);
        i ^= (i & mask) >> 2;
        i = i.wrapping_mul(0x9e50_1cc3);
        i ^= (i & mask) >> 2;
        i = i.wrapping_mul(0xc860_a3df);
        i &= mask;
        i ^= i >> 5;
        if i < length {
            break;
        }
    }
    // `(i + p) mod length`; for a power of two, the usual spp, the mask
    // gives the same value without an integer division.
    if length.is_power_of_two() {
        i.wrapping_add(p) & (length - 1)
    } else {
        ((i as u64 + p as u64) % length as u64) as u32
    }
}
// ANCHOR_END: permutation_element
