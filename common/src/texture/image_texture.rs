//! Bitmap textures loaded from PNG files (chapter 1).
//!
//! A file is decoded once, into 8-bit sRGB texels that every texture
//! naming it shares ([`super::TextureCache`]); lookups decode the four
//! texels they filter through a 256-entry table, which keeps a texture at 3
//! bytes per texel instead of the 16 of a linear `Vec3A`. Lookups repeat
//! the image in both directions and interpolate bilinearly between texel
//! centres.

use crate::image_io::srgb8_to_linear_rgb;
use crate::math::{Vec2, Vec3A};
use std::fmt;
use std::sync::Arc;

/// The largest width or height of a texture, in texels.
pub const MAX_TEXTURE_SIZE: u32 = 8192;

/// The decoded texels of one image file: 8-bit sRGB, row by row from the
/// top, three bytes each.
#[derive(Debug, PartialEq)]
pub struct Texels {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// `width × height × 3` bytes of sRGB red, green and blue.
    pub srgb: Vec<u8>,
}

/// A texture image: shared texels and how often they repeat.
#[derive(Clone, Debug)]
pub struct ImageTexture {
    texels: Arc<Texels>,
    /// Repetitions of the image per unit of texture coordinate.
    frequency: f32,
}

/// Why a texture could not be loaded.
#[derive(Debug)]
pub struct TextureLoadError(pub String);

impl fmt::Display for TextureLoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// The fractional part of `value`, and 0 where `value` is not finite (a
/// texture coordinate that overflowed), so that no lookup gives NaN.
fn repeat(value: f32) -> f32 {
    if value.is_finite() {
        // Clamped: for values just below an integer, the subtraction can
        // round up to exactly 1.
        (value - value.floor()).min(1.0 - f32::EPSILON / 2.0)
    } else {
        0.0
    }
}

impl ImageTexture {
    /// A texture repeating `texels` `frequency` times per unit of texture
    /// coordinate.
    pub fn new(texels: Arc<Texels>, frequency: f32) -> Self {
        Self { texels, frequency }
    }

    /// A texture from 8-bit sRGB texels, row by row from the top (for tests).
    pub fn from_srgb(width: u32, height: u32, srgb: Vec<u8>, frequency: f32) -> Self {
        assert_eq!(srgb.len(), (width * height * 3) as usize);
        Self::new(
            Arc::new(Texels {
                width,
                height,
                srgb,
            }),
            frequency,
        )
    }

    fn texel(&self, x: i64, y: i64) -> Vec3A {
        let texels = &self.texels;
        let x = x.rem_euclid(texels.width as i64) as usize;
        let y = y.rem_euclid(texels.height as i64) as usize;
        let start = 3 * (y * texels.width as usize + x);
        let rgb = &texels.srgb[start..start + 3];
        srgb8_to_linear_rgb([rgb[0], rgb[1], rgb[2]])
    }

    /// The bilinearly filtered colour at `uv`; v = 0 is the image's top row.
    pub fn evaluate(&self, uv: Vec2) -> Vec3A {
        let repeated = uv * self.frequency;
        let x = repeat(repeated.x) * self.texels.width as f32 - 0.5;
        let y = repeat(repeated.y) * self.texels.height as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let top = self.texel(x0, y0).lerp(self.texel(x0 + 1, y0), fx);
        let bottom = self.texel(x0, y0 + 1).lerp(self.texel(x0 + 1, y0 + 1), fx);
        top.lerp(bottom, fy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn texel_centres_are_exact_and_between_them_is_interpolated() {
        let texture = ImageTexture::from_srgb(2, 1, vec![0, 0, 0, 255, 255, 255], 1.0);
        assert_relative_eq!(texture.evaluate(Vec2::new(0.25, 0.5)), Vec3A::ZERO);
        assert_relative_eq!(texture.evaluate(Vec2::new(0.75, 0.5)), Vec3A::ONE);
        assert_relative_eq!(texture.evaluate(Vec2::new(0.5, 0.5)), Vec3A::splat(0.5));
        // Wrapping: u = 0 lies halfway between the last and first texels.
        assert_relative_eq!(texture.evaluate(Vec2::new(0.0, 0.5)), Vec3A::splat(0.5));
        assert!(texture.evaluate(Vec2::new(-7.3, 1e6)).is_finite());
    }

    #[test]
    fn coordinates_that_overflow_give_finite_colours() {
        let texture = ImageTexture::from_srgb(2, 1, vec![0, 0, 0, 255, 255, 255], 1e6);
        for uv in [
            Vec2::new(1e35, -1e35),
            Vec2::new(f32::MAX, 0.3),
            Vec2::new(f32::INFINITY, f32::NAN),
            Vec2::new(-0.0, -1e-30),
        ] {
            let colour = texture.evaluate(uv);
            assert!(
                colour.is_finite() && colour.max_element() <= 1.0,
                "{uv}: {colour}"
            );
        }
    }
}
