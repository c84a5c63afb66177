//! Owen-scrambled Sobol points, scrambled per pixel (pbrt-v4 section 8.7,
//! `PaddedSobolSampler`; Burley, "Practical Hash-based Owen Scrambling",
//! JCGT 2020, through the `sobol_burley` crate).
//!
//! The first `2^m` points of the Sobol sequence in its first two dimensions
//! form a (0, m, 2)-net: every box `[i/2^a, (i+1)/2^a) × [j/2^b, (j+1)/2^b)`
//! with `a + b = m` holds exactly one point. That is stratification in every
//! aspect ratio at once, not only in `k × k` squares, and it holds for any
//! power of two, not only for squares. Owen scrambling randomly permutes the
//! binary digits in a nested way that keeps the net property and makes
//! every point uniformly distributed.
//!
//! Every dimension of a path uses the first two Sobol dimensions with a
//! scramble *and* index shuffle of its own, chosen by the dimension's key
//! (a hash of the seed, the pixel and the dimension's number). This is
//! Burley's "padding": every 2D dimension is a (0, m, 2)-net, and the
//! independent shuffles decorrelate the dimensions from one another, which
//! the higher Sobol dimensions would not do as well (their pairs are not
//! (0, m, 2)-nets). Any spp from 1 to 65536 works; powers of two are best,
//! since only they complete the net.

use crate::math::Vec2;

// ANCHOR: sobol_strategy
/// Sample `index` of the 2D dimension whose key is `key`.
pub(super) fn sample_2d(key: u64, index: u32) -> Vec2 {
    // Sobol dimensions 0 and 1; `sample_4d` computes them (and 2 and 3)
    // in one call, a third faster than two calls of `sample`.
    let [x, y, _, _] = sobol_burley::sample_4d(index, 0, key as u32);
    Vec2::new(x, y)
}

/// Sample `index` of a 1D dimension.
pub(super) fn sample_1d(key: u64, index: u32) -> f32 {
    sobol_burley::sample(index, 0, key as u32)
}
// ANCHOR_END: sobol_strategy
