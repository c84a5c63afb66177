//! The sRGB transfer function (IEC 61966-2-1), exactly, not as gamma 2.2
//! (chapter 1).
//!
//! Encoding to 8 bits is a search in a table of the 255 linear values at
//! which the code steps up, built once from the transfer function itself:
//! a `powf` per channel cost more than the PNG's compression did.

use glam::Vec3A;
use std::sync::LazyLock;

/// Encodes a linear value in [0, 1] (values outside are clamped) to sRGB.
pub fn linear_to_srgb(linear: f32) -> f32 {
    let v = if linear.is_nan() {
        0.0
    } else {
        linear.clamp(0.0, 1.0)
    };
    if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * libm::powf(v, 1.0 / 2.4) - 0.055
    }
}

// ANCHOR: linear_to_srgb8
/// Encodes a linear value to an 8-bit sRGB code, rounding to nearest: the
/// number of code boundaries at or below it. The same code as
/// [`linear_to_srgb8_exact`] for every `f32` (NaN and negatives give 0,
/// values above 1 give 255), since that encoding never decreases as its
/// input grows, at a seventh of its cost (eight comparisons, not a `powf`).
pub fn linear_to_srgb8(linear: f32) -> u8 {
    ENCODE_BOUNDARIES.partition_point(|&boundary| boundary <= linear) as u8
}

/// The 8-bit code of `linear` by the transfer function itself, rounded to
/// nearest.
pub fn linear_to_srgb8_exact(linear: f32) -> u8 {
    (linear_to_srgb(linear) * 255.0 + 0.5) as u8
}

/// For each code 1 to 255, the smallest `f32` that
/// [`linear_to_srgb8_exact`] encodes to that code or above.
static ENCODE_BOUNDARIES: LazyLock<[f32; 255]> =
    LazyLock::new(|| std::array::from_fn(|i| smallest_encoding_to(i as u8 + 1)));

/// The smallest `f32` that encodes to `code` or above, by bisection on the
/// bit patterns of the floats in `[0, 1]`, which order as the floats do.
fn smallest_encoding_to(code: u8) -> f32 {
    // Invariant: low encodes below `code`, high to it or above (0 encodes
    // to 0, and 1 to 255).
    let (mut low, mut high) = (0u32, 1.0f32.to_bits());
    while high - low > 1 {
        let middle = low + (high - low) / 2;
        if linear_to_srgb8_exact(f32::from_bits(middle)) >= code {
            high = middle;
        } else {
            low = middle;
        }
    }
    f32::from_bits(high)
}
// ANCHOR_END: linear_to_srgb8

static DECODE_TABLE: LazyLock<[f32; 256]> = LazyLock::new(|| {
    std::array::from_fn(|code| {
        let v = code as f32 / 255.0;
        if v <= 0.040_45 {
            v / 12.92
        } else {
            libm::powf((v + 0.055) / 1.055, 2.4)
        }
    })
});

/// Decodes an 8-bit sRGB code to a linear value in [0, 1].
pub fn srgb_to_linear(code: u8) -> f32 {
    DECODE_TABLE[code as usize]
}

/// Decodes a pixel's three 8-bit sRGB codes to linear RGB.
pub fn srgb8_to_linear_rgb([r, g, b]: [u8; 3]) -> Vec3A {
    Vec3A::new(srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b))
}

/// Decodes rows of 8-bit sRGB pixels (`rgb` per pixel) to linear RGB.
pub fn srgb8_pixels_to_linear(rgb: &[u8]) -> Vec<Vec3A> {
    rgb.chunks_exact(3)
        .map(|p| srgb8_to_linear_rgb([p[0], p[1], p[2]]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_code_round_trips() {
        for code in 0..=255u8 {
            assert_eq!(linear_to_srgb8(srgb_to_linear(code)), code);
        }
    }

    /// Every `stride`-th float from -2 to 2 (default 4096: about 520 000 of
    /// them); `SRGB_STRIDE=1` checks all 2.1e9 of them, in about a minute at
    /// `--release`:
    /// `SRGB_STRIDE=1 cargo test --release -p common --lib srgb`.
    #[test]
    fn the_table_encodes_every_float_as_the_transfer_function_does() {
        let stride: u32 = std::env::var("SRGB_STRIDE")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(4096);
        let agree = |x: f32| linear_to_srgb8(x) == linear_to_srgb8_exact(x);
        // Positive floats up to 2, then negative ones down to -2.
        let positive = (0..=2.0f32.to_bits()).step_by(stride as usize);
        let negative = positive.clone().map(|bits| bits | 0x8000_0000);
        for bits in positive.chain(negative) {
            let x = f32::from_bits(bits);
            assert!(agree(x), "{x:e}");
        }
        // Where the codes step, every float within 1000 of the boundary.
        for &boundary in ENCODE_BOUNDARIES.iter() {
            let bits = boundary.to_bits();
            for near in bits - 1000..=bits + 1000 {
                let x = f32::from_bits(near);
                assert!(agree(x), "{x:e} near the boundary {boundary:e}");
            }
        }
        for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, f32::MAX, -0.0] {
            assert!(agree(x), "{x}");
        }
    }

    #[test]
    fn known_values_and_clamping() {
        assert_eq!(linear_to_srgb8(0.0), 0);
        assert_eq!(linear_to_srgb8(1.0), 255);
        assert_eq!(linear_to_srgb8(7.5), 255);
        assert_eq!(linear_to_srgb8(-1.0), 0);
        // Code 128 is sRGB 0.50196, linear ((0.50196 + 0.055) / 1.055)^2.4.
        assert_eq!(linear_to_srgb8(0.2159), 128);
        assert_eq!(linear_to_srgb8(0.2140), 127);
        // The linear segment near black.
        assert!((linear_to_srgb(0.001) - 0.012_92).abs() < 1e-6);
    }
}
