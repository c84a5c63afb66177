//! The sRGB transfer function (IEC 61966-2-1), exactly, not as gamma 2.2.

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

/// Encodes a linear value to an 8-bit sRGB code, rounding to nearest.
pub fn linear_to_srgb8(linear: f32) -> u8 {
    (linear_to_srgb(linear) * 255.0 + 0.5) as u8
}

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
