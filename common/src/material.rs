//! Materials in physical units (chapter 1).
//!
//! A material is a sum of lobes, each off by default, so a scene names only
//! what it uses:
//! - diffuse reflection with albedo ρ, the Lambertian BRDF ρ / π;
//! - a Phong specular lobe in its energy-normalised form,
//!   `k_s (n + 2) / (2π) cos^n α`, with α the angle between the mirror
//!   direction of the light and the direction to the viewer (Lafortune and
//!   Willems, "Using the modified Phong reflectance model for physically
//!   based rendering", 1994): its albedo at normal incidence never exceeds
//!   `k_s`;
//! - perfect mirror reflection and refraction, either with Whitted's constant
//!   coefficients or with the exact dielectric Fresnel term;
//! - a roughness exponent for each of the two rays (chapter 3): infinite,
//!   the default, keeps the perfect ray; a finite `n` spreads it over the
//!   normalised lobe `(n + 1) / (2π) cos^n` around the perfect direction;
//! - Whitted's ambient term, a constant added radiance, zero by default
//!   because it is not physical.
//!
//! How a rough lobe is estimated ([`GlossEstimator`]) is chapter 3's
//! choice; its names live here, beside the exponents they apply to, so that
//! a scene's `[render]` table can make it. Chapter 3 says what each does.

use crate::math::{Vec2, Vec3A};
use crate::texture::Texture;

// ANCHOR: gloss_estimator
/// How a rough lobe's directions are chosen and weighted (chapter 3's
/// `--gloss-estimator`, or `gloss_estimator` in the scene's `[render]`
/// table).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum GlossEstimator {
    /// The 2005 project's: the constrained region, weights `cos^n`
    /// normalised by their sum (biased).
    Seed,
    /// Uniform over the hemisphere around the perfect direction, weights
    /// `p_n / p_uniform` (unbiased, noisy for sharp lobes).
    Uniform,
    /// Directions drawn from the lobe `p_n` itself, weights 1 (the default).
    #[default]
    Importance,
}
// ANCHOR_END: gloss_estimator

impl GlossEstimator {
    /// Every estimator, in the order the book compares them.
    pub const ALL: [GlossEstimator; 3] = [
        GlossEstimator::Seed,
        GlossEstimator::Uniform,
        GlossEstimator::Importance,
    ];

    /// The name used on the command line and in scene files.
    pub fn name(self) -> &'static str {
        match self {
            GlossEstimator::Seed => "seed",
            GlossEstimator::Uniform => "uniform",
            GlossEstimator::Importance => "importance",
        }
    }

    /// True when the weighted sum is divided by the sum of the weights
    /// rather than by the number of samples (the 2005 project's ratio).
    pub fn self_normalised(self) -> bool {
        self == GlossEstimator::Seed
    }
}

/// Index of a texture in [`crate::scene::Scene::textures`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureId(pub u32);

/// Index of a material in [`crate::scene::Scene::materials`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MaterialId(pub u32);

/// How the mirror and transmitted rays of a material are weighted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FresnelModel {
    /// Whitted's constant coefficients `mirror` and `transmission`.
    Constant,
    /// The exact Fresnel reflectance `F` of a smooth dielectric: the mirror
    /// ray is weighted by `F`, the transmitted one by `(1 − F) transmission`.
    Dielectric,
}

/// A surface's reflection and transmission.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// Diffuse albedo ρ (the BRDF is ρ / π).
    pub albedo: Vec3A,
    /// A texture that replaces `albedo`, if any.
    pub albedo_texture: Option<TextureId>,
    /// Phong coefficient `k_s`.
    pub specular: Vec3A,
    /// Phong exponent `n`.
    pub exponent: f32,
    /// Weight of the perfect mirror ray (with [`FresnelModel::Constant`]).
    pub mirror: Vec3A,
    /// Weight (or, with Fresnel, tint) of the refracted ray.
    pub transmission: Vec3A,
    /// Roughness exponent of the mirror ray (chapter 3): infinite for a
    /// perfect mirror, else the `n` of the lobe around the mirror direction.
    pub mirror_exponent: f32,
    /// Roughness exponent of the refracted ray (chapter 3): infinite for a
    /// perfect refraction, else the `n` of the lobe around it.
    pub transmission_exponent: f32,
    /// Index of refraction of the inside of the surface.
    pub ior: f32,
    /// How mirror and transmitted rays are weighted.
    pub fresnel: FresnelModel,
    /// Constant radiance added at every hit (Whitted's ambient term).
    pub ambient: Vec3A,
}

impl Default for Material {
    fn default() -> Self {
        Self {
            albedo: Vec3A::ZERO,
            albedo_texture: None,
            specular: Vec3A::ZERO,
            exponent: 1.0,
            mirror: Vec3A::ZERO,
            transmission: Vec3A::ZERO,
            mirror_exponent: f32::INFINITY,
            transmission_exponent: f32::INFINITY,
            ior: 1.5,
            fresnel: FresnelModel::Constant,
            ambient: Vec3A::ZERO,
        }
    }
}

impl Material {
    /// The diffuse albedo at texture coordinates `uv`.
    pub fn albedo_at(&self, textures: &[Texture], uv: Vec2) -> Vec3A {
        match self.albedo_texture {
            Some(TextureId(index)) => textures[index as usize].evaluate(uv),
            None => self.albedo,
        }
    }

    /// True when the material has a diffuse or specular lobe, i.e. when
    /// direct lighting needs to be computed at all.
    pub fn reflects_light_sources(&self) -> bool {
        self.albedo_texture.is_some() || self.albedo != Vec3A::ZERO || self.specular != Vec3A::ZERO
    }

    /// True when the mirror or the refracted ray is rough (chapter 3).
    pub fn is_rough(&self) -> bool {
        self.mirror_exponent.is_finite() || self.transmission_exponent.is_finite()
    }

    /// True when a refracted ray may carry weight.
    pub fn has_transmission(&self) -> bool {
        self.transmission != Vec3A::ZERO
    }
}
