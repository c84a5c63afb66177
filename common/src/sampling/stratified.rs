//! Stratified (jittered) sampling of the unit square and interval (chapter 1).
//!
//! The square is cut into `k × k` cells and each sample is placed at a
//! uniformly random position inside its own cell. Compared with `k²`
//! independent points this leaves no large gaps or clumps, and the error of
//! a pixel's average falls faster than the `1 / √N` of independent samples
//! wherever the integrand is smooth (Mitchell 1996; pbrt-v4, section 8.5).

use super::PixelRng;
use crate::math::Vec2;

// ANCHOR: stratified_2d
/// Sample `index` (of `k²`) of a jittered `k × k` pattern on `[0, 1)²`,
/// cells in row-major order.
pub fn stratified_2d(index: u32, strata_per_axis: u32, rng: &mut PixelRng) -> Vec2 {
    let k = strata_per_axis;
    let (column, row) = column_and_row(index, k);
    let jitter = Vec2::new(rng.uniform(), rng.uniform());
    let point = (Vec2::new(column as f32, row as f32) + jitter) / k as f32;
    Vec2::new(
        keep_in_stratum(point.x, column, k),
        keep_in_stratum(point.y, row, k),
    )
}
// ANCHOR_END: stratified_2d

/// The column and row, `(n mod k, n / k)`, of stratum `n` of a `k × k`
/// grid. An integer division takes tens of cycles, more than the rest of
/// a light sample's arithmetic; for a power of two `k` (4, 16, 64 or 256
/// spp) a mask and a shift give the same two numbers.
#[inline]
pub(crate) fn column_and_row(n: u32, k: u32) -> (u32, u32) {
    if k.is_power_of_two() {
        (n & (k - 1), n >> k.trailing_zeros())
    } else {
        (n % k, n / k)
    }
}

// ANCHOR: stratified_1d
/// A jittered point in stratum `stratum` of `strata` equal intervals of
/// `[0, 1)`: the one-dimensional [`stratified_2d`].
pub fn stratified_1d(stratum: u32, strata: u32, rng: &mut PixelRng) -> f32 {
    // In f64 the jitter keeps all its 24 bits even in stratum 65535.
    let point = ((stratum as f64 + rng.uniform() as f64) / strata as f64) as f32;
    keep_in_stratum(point, stratum, strata)
}
// ANCHOR_END: stratified_1d

// ANCHOR: keep_in_stratum
/// Clamps `point` into `[stratum / strata, (stratum + 1) / strata)`, exactly.
///
/// `(stratum + ξ) / strata` is rounded twice in `f32`, and with `ξ` just
/// below 1 it can round up onto the next stratum's edge: for the last
/// stratum, onto 1.0 and the next pixel. Rare for small `k` (a few in 2^24
/// draws) but once every few pixels at `k = 256`, it would break "one
/// sample per stratum". Points already inside are returned unchanged.
#[inline]
pub(crate) fn keep_in_stratum(point: f32, stratum: u32, strata: u32) -> f32 {
    // f32 × u32 is exact in f64, so these comparisons are exact.
    let n = strata as f64;
    let scaled = point as f64 * n;
    // The common case, decided without a division.
    if scaled >= stratum as f64 && scaled < (stratum + 1) as f64 {
        return point;
    }
    let mut first = (stratum as f64 / n) as f32;
    if (first as f64) * n < stratum as f64 {
        first = first.next_up();
    }
    let mut last = ((stratum + 1) as f64 / n) as f32;
    if (last as f64) * n >= (stratum + 1) as f64 {
        last = last.next_down();
    }
    point.clamp(first, last)
}
// ANCHOR_END: keep_in_stratum

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn column_and_row_are_the_remainder_and_the_quotient() {
        for k in 1..=20 {
            for n in (0..k * k).chain([u32::MAX - 1, u32::MAX]) {
                assert_eq!(column_and_row(n, k), (n % k, n / k), "n {n}, k {k}");
            }
        }
    }

    #[test]
    fn each_cell_gets_exactly_one_sample() {
        for k in [1, 2, 3, 4, 7, 16] {
            let mut rng = PixelRng::for_pixel(3, 1, 2);
            let mut seen = vec![0; (k * k) as usize];
            for index in 0..k * k {
                let p = stratified_2d(index, k, &mut rng);
                assert!((0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y));
                let cell = (p.y * k as f32) as u32 * k + (p.x * k as f32) as u32;
                seen[cell as usize] += 1;
            }
            assert!(seen.iter().all(|&n| n == 1), "k = {k}: {seen:?}");
        }
    }

    /// The stratum of `t` among `strata`, in exact arithmetic.
    fn exact_stratum(t: f32, strata: u32) -> u32 {
        (t as f64 * strata as f64).floor() as u32
    }

    #[test]
    fn points_stay_in_their_stratum_even_when_rounding_pushes_them_out() {
        // The largest jitter below 1: (k - 1 + ξ) / k rounds to 1 in f32.
        let xi = 1.0 - f32::EPSILON / 2.0;
        for strata in [3u32, 7, 10, 255, 256, 1000, 65_535, 65_536] {
            for stratum in [0, 1, strata / 2, strata - 1] {
                let naive = (stratum as f32 + xi) / strata as f32;
                let kept = keep_in_stratum(naive, stratum, strata);
                assert_eq!(
                    exact_stratum(kept, strata),
                    stratum,
                    "{stratum} of {strata}"
                );
                let low = keep_in_stratum(stratum as f32 / strata as f32, stratum, strata);
                assert_eq!(exact_stratum(low, strata), stratum, "{stratum} of {strata}");
            }
        }
        // At k = 256 the formula alone spills once every few pixels, and
        // once in this one.
        let k = 256;
        let mut rng = PixelRng::for_pixel(1, 6, 3);
        let mut spilled = 0;
        for index in 0..k * k {
            let mut naive_rng = rng.clone();
            let (x, y) = (naive_rng.uniform(), naive_rng.uniform());
            let naive_x = ((index % k) as f32 + x) / k as f32;
            let naive_y = ((index / k) as f32 + y) / k as f32;
            spilled += (exact_stratum(naive_x, k) != index % k) as u32;
            spilled += (exact_stratum(naive_y, k) != index / k) as u32;
            let p = stratified_2d(index, k, &mut rng);
            assert_eq!(exact_stratum(p.x, k), index % k);
            assert_eq!(exact_stratum(p.y, k), index / k);
        }
        assert!(
            spilled > 0,
            "the test should include points that rounding pushes out"
        );
        let mut rng = PixelRng::for_pixel(1, 2, 3);
        for stratum in 0..65_536 {
            assert_eq!(
                exact_stratum(stratified_1d(stratum, 65_536, &mut rng), 65_536),
                stratum
            );
        }
    }

    #[test]
    fn points_inside_their_stratum_are_unchanged() {
        // Chapter 1's images depend on it: the clamp only moves spilled points.
        let mut rng = PixelRng::for_pixel(0, 5, 5);
        for k in [1, 2, 3, 4, 5] {
            for index in 0..k * k {
                let before = rng.clone();
                let p = stratified_2d(index, k, &mut rng);
                let mut again = before;
                let cell = Vec2::new((index % k) as f32, (index / k) as f32);
                let jitter = Vec2::new(again.uniform(), again.uniform());
                let naive = ((cell + jitter) / k as f32).min(Vec2::splat(1.0 - f32::EPSILON / 2.0));
                assert_eq!(p, naive);
            }
        }
    }

    #[test]
    fn each_interval_gets_exactly_one_sample() {
        for n in [1, 2, 3, 16, 100] {
            let mut rng = PixelRng::for_pixel(4, 5, 6);
            let mut seen = vec![0; n as usize];
            for stratum in 0..n {
                let t = stratified_1d(stratum, n, &mut rng);
                assert!((0.0..1.0).contains(&t));
                seen[(t * n as f32) as usize] += 1;
            }
            assert!(seen.iter().all(|&count| count == 1), "n = {n}: {seen:?}");
        }
    }

    /// The smallest f32 in stratum `stratum` of `strata`, found by walking
    /// ulps from a nearby value (independent of `keep_in_stratum`).
    fn smallest_in(stratum: u32, strata: u32) -> f32 {
        let n = strata as f64;
        let mut x = (stratum as f64 / n) as f32;
        while x > 0.0 && x as f64 * n >= stratum as f64 {
            x = x.next_down();
        }
        while (x as f64 * n) < stratum as f64 {
            x = x.next_up();
        }
        x
    }

    /// The largest f32 in stratum `stratum` of `strata`, likewise.
    fn largest_in(stratum: u32, strata: u32) -> f32 {
        let n = strata as f64;
        let mut x = ((stratum + 1) as f64 / n) as f32;
        while (x as f64 * n) < (stratum + 1) as f64 {
            x = x.next_up();
        }
        while x as f64 * n >= (stratum + 1) as f64 {
            x = x.next_down();
        }
        x
    }

    /// The rare branch: a point outside its stratum is moved exactly onto
    /// the stratum's nearest representable end, the smallest f32 inside
    /// for a point below and the largest for a point above, with strata
    /// whose edges are exact in f32 (powers of two) and whose edges are
    /// not.
    #[test]
    fn spilled_points_land_exactly_on_the_stratum_ends() {
        for strata in [3u32, 7, 10, 256, 1000, 65_535, 65_536] {
            for stratum in [0, 1, strata / 2, strata - 1] {
                let (low, high) = (smallest_in(stratum, strata), largest_in(stratum, strata));
                assert_eq!(
                    keep_in_stratum(-1.0, stratum, strata),
                    low,
                    "{stratum} of {strata}"
                );
                assert_eq!(keep_in_stratum(low.next_down(), stratum, strata), low);
                assert_eq!(
                    keep_in_stratum(2.0, stratum, strata),
                    high,
                    "{stratum} of {strata}"
                );
                assert_eq!(keep_in_stratum(high.next_up(), stratum, strata), high);
            }
        }
    }
}
