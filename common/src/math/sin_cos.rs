//! The sine and cosine of a small angle, by two short polynomials
//! (chapter 4, for the concentric map of the lens's disk).
//!
//! libm's `sincosf` takes any angle: it first finds which quarter turn the
//! angle lies in, then converts to `f64` and evaluates its polynomials
//! there. The concentric map (`sampling/warps/disk.rs`) only ever needs
//! angles in `[−π/4, π/4]`, where no reduction is needed and `f32`
//! polynomials of degree 7 and 8 are accurate to within an ulp: Moshier's
//! Cephes `sinf` and `cosf` kernels, the ones Dr.Jit (Mitsuba 3's array
//! library) evaluates too. They skip the reduction, and the conversions to
//! `f64` and back.
//!
//! The error bound is measured, not assumed: the test below checks every
//! 97th `f32` of `[−π/4, π/4]`, of both signs, against `f64`, and fails
//! if either function is more than one ulp out.

// ANCHOR: sin_cos_small
/// `(sin x, cos x)` for `x` in `[−π/4, π/4]`, each within one ulp.
/// Outside that range the error grows quickly: use `libm::sincosf`.
#[inline]
pub fn sin_cos_small(x: f32) -> (f32, f32) {
    // A NaN passes: it gives NaN back, as sincosf does.
    debug_assert!(x.is_nan() || x.abs() <= std::f32::consts::FRAC_PI_4 * 1.000_001);
    let z = x * x;
    let sin = ((-1.951_529_6e-4 * z + 8.332_161e-3) * z - 1.666_665_5e-1) * z * x + x;
    let cos = ((2.443_315_7e-5 * z - 1.388_731_6e-3) * z + 4.166_664_6e-2) * z * z - 0.5 * z + 1.0;
    (sin, cos)
}
// ANCHOR_END: sin_cos_small

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_4;

    /// `value`'s error from `exact`, in units of the last place of the
    /// `f32` nearest to `exact`.
    fn ulps(value: f32, exact: f64) -> f64 {
        let nearest = (exact as f32).abs();
        let ulp = f32::from_bits(nearest.to_bits() + 1) - nearest;
        (value as f64 - exact).abs() / ulp as f64
    }

    #[test]
    fn sine_and_cosine_are_within_an_ulp_on_the_whole_range() {
        let mut worst = (0.0f64, 0.0f64);
        // Every 97th float from 0 to π/4, then π/4 itself, both signs.
        let floats = (0..FRAC_PI_4.to_bits())
            .step_by(97)
            .chain([FRAC_PI_4.to_bits()])
            .map(f32::from_bits);
        for x in floats.flat_map(|x| [x, -x]) {
            let (sin, cos) = sin_cos_small(x);
            let (exact_sin, exact_cos) = ((x as f64).sin(), (x as f64).cos());
            worst.0 = worst.0.max(ulps(sin, exact_sin));
            worst.1 = worst.1.max(ulps(cos, exact_cos));
        }
        assert!(
            worst.0 <= 1.0 && worst.1 <= 1.0,
            "worst errors: sine {:.3} ulp, cosine {:.3} ulp",
            worst.0,
            worst.1
        );
    }
}
