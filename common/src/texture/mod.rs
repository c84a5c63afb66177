//! Textures: colours that vary over a surface (chapter 1).
//!
//! A texture maps a surface's uv coordinates to a linear RGB value. Scenes
//! use textures for diffuse albedo.

mod cache;
mod checker;
mod image_texture;

pub use cache::{MAX_TEXTURE_TEXELS, TextureCache};
pub use checker::Checker;
pub use image_texture::{ImageTexture, MAX_TEXTURE_SIZE, Texels, TextureLoadError};

use crate::math::{Vec2, Vec3A};

/// One of the texture kinds a scene can use.
#[derive(Clone, Debug)]
pub enum Texture {
    /// A procedural two-colour checkerboard.
    Checker(Checker),
    /// A bitmap, bilinearly filtered and repeated.
    Image(ImageTexture),
}

impl Texture {
    /// The texture's linear RGB value at `uv`.
    pub fn evaluate(&self, uv: Vec2) -> Vec3A {
        match self {
            Texture::Checker(checker) => checker.evaluate(uv),
            Texture::Image(image) => image.evaluate(uv),
        }
    }
}
