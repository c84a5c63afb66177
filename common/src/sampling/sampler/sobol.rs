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
//!
//! Since only those two dimensions are ever used, their points come from a
//! closed form, looked up per byte of the index, rather than from the
//! crate's table of direction numbers (see [`first_two_sobol_dimensions`]);
//! the scrambles are the crate's own, and a test checks every point
//! against `sobol_burley::sample_4d`.

use crate::math::Vec2;
use sobol_burley::parts::{hash, owen_scramble_rev, u32_to_f32_norm};

// ANCHOR: sobol_strategy
/// Sample `index` of the 2D dimension whose scrambles are `scrambles`,
/// given the index with its bits mirrored: the crate's
/// `sample_4d(index, 0, key)` in its first two coordinates.
pub(super) fn sample_2d(scrambles: &SobolScrambles, index_reversed: u32) -> Vec2 {
    let [first, second] = first_two_sobol_dimensions(shuffled_index(scrambles, index_reversed));
    let first = owen_scramble_rev(first, scrambles.coordinates[0]);
    let second = owen_scramble_rev(second, scrambles.coordinates[1]);
    // Both coordinates mirrored back by one 64-bit reversal rather than two
    // of 32 bits (x86-64 has no instruction for either, and a 64-bit one
    // costs about what a 32-bit one does): `first`'s bits land, mirrored,
    // in the high word, `second`'s in the low one.
    let both = ((u64::from(second) << 32) | u64::from(first)).reverse_bits();
    Vec2::new(
        u32_to_f32_norm((both >> 32) as u32),
        u32_to_f32_norm(both as u32),
    )
}

/// Sample `index` of a 1D dimension, given its index mirrored: the crate's
/// `sample(index, 0, key)`.
pub(super) fn sample_1d(scrambles: &SobolScrambles, index_reversed: u32) -> f32 {
    let [first, _] = first_two_sobol_dimensions(shuffled_index(scrambles, index_reversed));
    scrambled(first, scrambles.coordinates[0])
}

/// The three hashes a dimension's points draw from its key: Burley's index
/// shuffle, which gives each key a statistically independent sequence, and
/// each coordinate's Owen scramble. They depend on the key alone, so a
/// pixel computes them once per dimension rather than once per sample.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct SobolScrambles {
    index: u32,
    coordinates: [u32; 2],
}

impl SobolScrambles {
    /// The scrambles `sobol_burley` derives from the seed `key as u32`.
    pub(super) fn new(key: u64) -> Self {
        let seed = key as u32;
        let coordinate_seed = seed.wrapping_mul(SCRAMBLE_MULTIPLIER);
        Self {
            index: hash(seed ^ INDEX_SALT),
            coordinates: DIMENSION_SALTS.map(|salt| hash(coordinate_seed ^ salt)),
        }
    }
}
// ANCHOR_END: sobol_strategy

// The constants with which `sobol_burley` 0.5 derives its hashes from the
// seed (its `sample` and `sample_4d`); the test below fails if they drift.
const INDEX_SALT: u32 = 0x79c6_8e4a;
const SCRAMBLE_MULTIPLIER: u32 = 0x9c8f_2d3b;
const DIMENSION_SALTS: [u32; 2] = [0x912f_69ba, 0x174f_18ab];

/// The sample index, bit-reversed and Owen-scrambled by the dimension's
/// index scramble: Burley's shuffle.
#[inline]
fn shuffled_index(scrambles: &SobolScrambles, index_reversed: u32) -> u32 {
    debug_assert!(index_reversed & 0xffff == 0, "the index is below 2^16");
    owen_scramble_rev(index_reversed, scrambles.index)
}

/// A point's bit-reversed Owen scramble, undone and made a float in [0, 1).
#[inline]
fn scrambled(sobol_reversed: u32, scramble: u32) -> f32 {
    u32_to_f32_norm(owen_scramble_rev(sobol_reversed, scramble).reverse_bits())
}

// ANCHOR: first_two_sobol_dimensions
/// Sobol dimensions 0 and 1 of the point whose bit-reversed index is
/// `index_reversed`, in bit-reversed form (bit `j` is the point's binary
/// digit `j + 1` after the point), from the top 16 bits of the index.
///
/// A Sobol coordinate is a matrix times the index's bits over GF(2). For
/// dimension 0 the matrix is the identity: the coordinate is the index
/// with its bits mirrored (van der Corput). For dimension 1 it is Pascal's
/// triangle mod 2: digit `j` is the XOR of the index bits `k` with
/// `binomial(k, j)` odd, which by Lucas's theorem are the `k` whose binary
/// form contains `j`'s. Such a sum over supersets takes one step per bit
/// of `j` (4 for 16 bits), each XOR-ing in the bits `2^b` places above.
const fn first_two_sobol_dimensions_computed(index_reversed: u32) -> [u32; 2] {
    // Bit k is the index's bit k: the crate uses the top 16 bits only.
    let first = (index_reversed & 0xffff_0000).reverse_bits();
    let mut second = first;
    second ^= (second >> 1) & 0x5555_5555;
    second ^= (second >> 2) & 0x3333_3333;
    second ^= (second >> 4) & 0x0f0f_0f0f;
    second ^= (second >> 8) & 0x00ff_00ff;
    [first, second]
}

/// [`first_two_sobol_dimensions_computed`], looked up: the same two
/// coordinates in two table reads and an XOR, where computing them takes
/// a byte swap and three rounds of shifts and masks to mirror the index
/// (x86-64 has no instruction for it), then the four steps of the sum.
///
/// Both coordinates are linear in the index's bits (a matrix times them),
/// so those of an index are the XOR of those of its two bytes alone.
#[inline]
fn first_two_sobol_dimensions(index_reversed: u32) -> [u32; 2] {
    let [high_byte, low_byte] = &SOBOL_BY_BYTE;
    let both = high_byte[(index_reversed >> 24) as usize]
        ^ low_byte[(index_reversed >> 16 & 0xff) as usize];
    [both as u32, (both >> 32) as u32]
}

/// Both coordinates of every value of each of the mirrored index's two
/// bytes taken alone (`[0]` for its bits 24 to 31, `[1]` for bits 16 to
/// 23), dimension 0 in the low half of each entry and dimension 1 in the
/// high half. Computed once, by the compiler: 4 KiB, small beside a
/// core's first-level data cache (32 KiB on the machine the course is
/// measured on).
static SOBOL_BY_BYTE: [[u64; 256]; 2] = {
    let mut table = [[0; 256]; 2];
    let mut value = 0;
    while value < 256 {
        let mut byte = 0;
        while byte < 2 {
            let shift = 24 - 8 * byte as u32;
            let [first, second] = first_two_sobol_dimensions_computed((value as u32) << shift);
            table[byte][value] = first as u64 | (second as u64) << 32;
            byte += 1;
        }
        value += 1;
    }
    table
};
// ANCHOR_END: first_two_sobol_dimensions

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_are_the_crates_own_bit_for_bit() {
        // Every index of the largest spp, for keys that exercise all bits.
        let keys = [
            0u64,
            1,
            2,
            0xdead_beef,
            u32::MAX as u64,
            0x1234_5678_9abc_def0,
        ];
        for key in keys {
            for index in 0..1 << 16 {
                let [x, y, _, _] = sobol_burley::sample_4d(index, 0, key as u32);
                let scrambles = SobolScrambles::new(key);
                let point = sample_2d(&scrambles, index.reverse_bits());
                assert_eq!(
                    (point.x.to_bits(), point.y.to_bits()),
                    (x.to_bits(), y.to_bits()),
                    "key {key:#x}, index {index}"
                );
                let single = sobol_burley::sample(index, 0, key as u32);
                assert_eq!(
                    sample_1d(&scrambles, index.reverse_bits()).to_bits(),
                    single.to_bits()
                );
            }
        }
    }

    #[test]
    fn the_table_gives_what_the_closed_form_computes() {
        for index in 0..1u32 << 16 {
            let reversed = index.reverse_bits();
            assert_eq!(
                first_two_sobol_dimensions(reversed),
                first_two_sobol_dimensions_computed(reversed),
                "index {index}"
            );
        }
    }

    #[test]
    fn the_second_dimension_is_pascals_triangle_mod_2() {
        // Index 2^k alone: digit j of its coordinate is binomial(k, j) mod 2.
        for k in 0..16u32 {
            let [first, second] = first_two_sobol_dimensions((1u32 << k).reverse_bits());
            assert_eq!(first, 1 << k);
            let expected = (0..=k)
                .filter(|&j| (j & k) == j)
                .fold(0u32, |bits, j| bits | 1 << j);
            assert_eq!(second, expected, "k = {k}");
        }
    }
}
