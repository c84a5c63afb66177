//! Times uniform over the shutter interval (chapter 5).
//!
//! Cook, Porter and Carpenter blur motion by giving each ray its own
//! instant while the shutter is open, so a pixel averages the scene over
//! `[open, close]`. A uniform instant, `t = open + u (close - open)`, has
//! density `1 / (close - open)` (pbrt-v4's `CameraBase::SampleTime` is the
//! same linear interpolation). A shutter of zero length is a pinhole in time: every
//! `u` gives `open`, with no division by zero.

// ANCHOR: interval_to_shutter
/// The instant in `[open, close]` that `u` in `[0, 1)` maps to.
pub fn interval_to_shutter(u: f32, open: f32, close: f32) -> f32 {
    // min: u just below 1 may round the product up past the closing time.
    (open + u * (close - open)).min(close.max(open))
}
// ANCHOR_END: interval_to_shutter

/// The density of [`interval_to_shutter`] per unit time, `1 / (close - open)`.
///
/// For a zero-length shutter the distribution is a Dirac delta at `open`;
/// as for pbrt-v4's delta distributions the function then returns 1, the
/// value that makes `f(t) / pdf` the right estimate of the (instantaneous)
/// image, instead of an infinity.
pub fn interval_to_shutter_pdf(open: f32, close: f32) -> f32 {
    if close > open {
        1.0 / (close - open)
    } else {
        1.0
    }
}

/// The `u` that [`interval_to_shutter`] maps the instant `time` to,
/// clamped to `[0, 1)`; zero for a zero-length shutter.
pub fn shutter_to_interval(time: f32, open: f32, close: f32) -> f32 {
    if close > open {
        ((time - open) / (close - open)).clamp(0.0, super::ONE_MINUS_EPSILON)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{SAMPLES, SHUTTER_CASES, assert_fits, seed_from};
    use super::*;
    use crate::sampling::PixelRng;
    use proptest::prelude::*;

    const CELLS: usize = 64;

    /// Shutters from ten milliseconds to ten seconds long, opening within
    /// a second of time zero. (Far from zero a short shutter holds few
    /// distinct `f32` instants, and the histogram would see their spacing.)
    fn shutters() -> impl Strategy<Value = (f32, f32)> {
        (-1.0f32..1.0, -2.0f32..1.0).prop_map(|(open, digits)| (open, open + 10f32.powf(digits)))
    }

    proptest! {
        #![proptest_config(crate::proptest_config!(SHUTTER_CASES, 10))]

        /// Cells of equal length over the shutter, and one on each side of
        /// it for stray instants.
        #[test]
        fn samples_follow_the_pdf((open, close) in shutters()) {
            let mut rng = PixelRng::for_pixel(seed_from(&[open, close]), 10, 0);
            let length = (close - open) as f64;
            let mut observed = vec![0.0; CELLS + 2];
            for _ in 0..SAMPLES {
                let time = interval_to_shutter(rng.uniform(), open, close);
                let position = (time - open) as f64 / length;
                let cell = if time < open {
                    0
                } else if time > close {
                    CELLS + 1
                } else {
                    1 + ((position * CELLS as f64) as usize).min(CELLS - 1)
                };
                observed[cell] += 1.0;
            }
            // The pdf is constant: each cell holds pdf times its length.
            let pdf = interval_to_shutter_pdf(open, close) as f64;
            let mut expected = vec![0.0; CELLS + 2];
            for cell in expected.iter_mut().skip(1).take(CELLS) {
                *cell = SAMPLES as f64 * pdf * length / CELLS as f64;
            }
            assert_fits(&observed, &expected, &format!("shutter [{open}, {close}]"));
        }

        #[test]
        fn round_trips((open, close) in shutters(), u in 0.0f32..1.0) {
            let time = interval_to_shutter(u, open, close);
            prop_assert!((open..=close).contains(&time));
            let back = shutter_to_interval(time, open, close);
            // The instant is rounded to the precision of `open`.
            let tolerance = 1e-5 + 2.0 * f32::EPSILON * open.abs().max(close.abs()) / (close - open);
            prop_assert!((back - u).abs() < tolerance, "{u} -> {time} -> {back}");
            prop_assert!((interval_to_shutter(back, open, close) - time).abs() <= 4.0 * f32::EPSILON * close.abs().max(1.0));
        }
    }

    #[test]
    fn the_pdf_integrates_to_one() {
        for (open, close) in [(0.0, 1.0), (10.0, 10.001), (-1.0, 1.0)] {
            let integral = interval_to_shutter_pdf(open, close) * (close - open);
            assert!((integral - 1.0).abs() < 1e-4, "{integral}");
        }
    }

    #[test]
    fn a_zero_length_shutter_is_an_instant() {
        let nearly_one = 1.0 - f32::EPSILON / 2.0;
        for u in [0.0, 0.5, nearly_one] {
            assert_eq!(interval_to_shutter(u, 2.5, 2.5), 2.5);
        }
        assert_eq!(interval_to_shutter_pdf(2.5, 2.5), 1.0);
        assert_eq!(shutter_to_interval(2.5, 2.5, 2.5), 0.0);
        assert_eq!(interval_to_shutter(nearly_one, 0.0, 1.0), nearly_one);
        assert!(interval_to_shutter(nearly_one, 1e7, 1e7 + 1.0) <= 1e7 + 1.0);
    }
}
