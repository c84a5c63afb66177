//! The scene file format, as serde reads it (chapter 1).
//!
//! These types mirror the TOML file one to one; every table refuses unknown
//! fields, and every field that has a sensible default is optional. The
//! book's appendix "Scene format and units" documents each field, and
//! [`super::build`] checks the values and turns them into a [`super::Scene`].
//! Tables are wrapped in [`Spanned`] so that errors can say where they are.

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use std::collections::BTreeMap;
use std::fmt;
use std::marker::PhantomData;
use toml::Spanned;

/// A whole scene file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Radiance of rays that leave the scene, in W/(m² sr); default black.
    #[serde(default)]
    pub background: Option<Spanned<Color>>,
    /// Default render settings (command-line flags override them).
    #[serde(default)]
    pub render: Option<Spanned<RenderDescription>>,
    /// The camera.
    pub camera: Spanned<CameraDescription>,
    /// Named materials.
    #[serde(default)]
    pub materials: BTreeMap<String, Spanned<MaterialDescription>>,
    /// Named textures.
    #[serde(default)]
    pub textures: BTreeMap<String, Spanned<TextureDescription>>,
    /// Spheres.
    #[serde(default)]
    pub spheres: Vec<Spanned<SphereDescription>>,
    /// Infinite planes.
    #[serde(default)]
    pub planes: Vec<Spanned<PlaneDescription>>,
    /// Rectangles.
    #[serde(default)]
    pub rectangles: Vec<Spanned<RectangleDescription>>,
    /// Triangles.
    #[serde(default)]
    pub triangles: Vec<Spanned<TriangleDescription>>,
    /// Point lights.
    #[serde(default)]
    pub point_lights: Vec<Spanned<PointLightDescription>>,
    /// Rectangular area lights (chapter 2).
    #[serde(default)]
    pub rectangle_lights: Vec<Spanned<RectangleLightDescription>>,
}

/// `[render]`: image size and sampling defaults.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderDescription {
    /// Image width in pixels.
    pub width: Option<u32>,
    /// Image height in pixels.
    pub height: Option<u32>,
    /// Samples per pixel.
    pub spp: Option<u32>,
    /// How the samples are placed: `independent`, `stratified` (default),
    /// `fixed_pattern` or `sobol`.
    pub sampler: Option<crate::sampling::SamplerKind>,
    /// Maximum number of reflection and refraction bounces.
    pub max_depth: Option<u32>,
    /// Seed of the per-pixel random number generators.
    pub seed: Option<u64>,
}

/// `[camera]`: a pinhole camera.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraDescription {
    /// Centre of projection.
    pub eye: Vector,
    /// The point at the centre of the image.
    pub look_at: Vector,
    /// Roughly up; default +y.
    #[serde(default = "Vector::y")]
    pub up: Vector,
    /// Vertical field of view in degrees.
    pub fov: f32,
}

/// `[materials.NAME]`: every lobe is off unless named.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialDescription {
    /// Diffuse albedo in [0, 1].
    pub albedo: Option<Color>,
    /// Name of a texture that gives the albedo instead.
    pub albedo_texture: Option<String>,
    /// Phong coefficient `k_s`.
    pub specular: Option<Color>,
    /// Phong exponent `n`.
    pub exponent: Option<f32>,
    /// Mirror reflection coefficient.
    pub mirror: Option<Color>,
    /// Transmission coefficient (a tint with `fresnel = true`).
    pub transmission: Option<Color>,
    /// Roughness exponent of the mirror ray (chapter 3); absent or `inf`
    /// for a perfect mirror.
    pub mirror_exponent: Option<f32>,
    /// Roughness exponent of the refracted ray (chapter 3); absent or `inf`
    /// for a perfect refraction.
    pub transmission_exponent: Option<f32>,
    /// Index of refraction inside the surface.
    pub ior: Option<f32>,
    /// Use the exact dielectric Fresnel term instead of constant coefficients.
    pub fresnel: Option<bool>,
    /// Whitted's ambient term: radiance added at every hit.
    pub ambient: Option<Color>,
}

/// `[textures.NAME]`: one key naming the kind.
#[derive(Debug, Deserialize)]
#[serde(try_from = "TextureKinds")]
pub enum TextureDescription {
    /// `checker = { even = .., odd = .., frequency = .. }`
    Checker {
        /// Colour of the even squares.
        even: Color,
        /// Colour of the odd squares.
        odd: Color,
        /// Squares per unit of texture coordinate (default 1).
        frequency: Option<f32>,
    },
    /// `image = { path = "textures/x.png", frequency = .. }`
    Image {
        /// PNG file, relative to the scene file.
        path: String,
        /// Repetitions per unit of texture coordinate (default 1).
        frequency: Option<f32>,
    },
}

/// A `[textures.NAME]` table as written. Read as a struct rather than as
/// serde's externally tagged enum, whose errors for a table with no kind or
/// two ("wanted exactly 1 element, more than 1 element") say nothing of
/// textures.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TextureKinds {
    checker: Option<CheckerFields>,
    image: Option<ImageFields>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CheckerFields {
    even: Color,
    odd: Color,
    frequency: Option<f32>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ImageFields {
    path: String,
    frequency: Option<f32>,
}

impl TryFrom<TextureKinds> for TextureDescription {
    type Error = String;

    fn try_from(kinds: TextureKinds) -> Result<Self, String> {
        match (kinds.checker, kinds.image) {
            (
                Some(CheckerFields {
                    even,
                    odd,
                    frequency,
                }),
                None,
            ) => Ok(Self::Checker {
                even,
                odd,
                frequency,
            }),
            (None, Some(ImageFields { path, frequency })) => Ok(Self::Image { path, frequency }),
            (None, None) => Err("a texture needs one key naming its kind: \
                                 `checker = { even = .., odd = .. }` or `image = { path = \"..\" }`"
                .into()),
            (Some(_), Some(_)) => {
                Err("a texture has exactly one kind: set `checker` or `image`, not both".into())
            }
        }
    }
}

/// `[[spheres]]`
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SphereDescription {
    /// Centre.
    pub center: Vector,
    /// Radius, positive.
    pub radius: f32,
    /// Material name.
    pub material: String,
}

/// `[[planes]]`
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneDescription {
    /// A point on the plane (origin of its texture coordinates).
    pub point: Vector,
    /// Normal; need not be unit length.
    pub normal: Vector,
    /// Material name.
    pub material: String,
}

/// `[[rectangles]]`
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RectangleDescription {
    /// The corner at u = v = 0.
    pub corner: Vector,
    /// First edge.
    pub edge_u: Vector,
    /// Second edge, perpendicular to the first.
    pub edge_v: Vector,
    /// Material name.
    pub material: String,
}

/// `[[triangles]]`
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TriangleDescription {
    /// The three vertices.
    #[serde(deserialize_with = "three_vertices")]
    pub vertices: [Vector; 3],
    /// Material name.
    pub material: String,
}

/// `[[point_lights]]`
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointLightDescription {
    /// Position.
    pub position: Vector,
    /// Radiant intensity in W/sr (a number or `[r, g, b]`).
    pub intensity: Color,
}

/// `[[rectangle_lights]]` (chapter 2): a one-sided emitter shining towards
/// `edge_u × edge_v`, given by exactly one of `radiance` and `intensity`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RectangleLightDescription {
    /// The corner at u = v = 0.
    pub corner: Vector,
    /// First edge.
    pub edge_u: Vector,
    /// Second edge, perpendicular to the first.
    pub edge_v: Vector,
    /// Emitted radiance in W/(m² sr) (a number or `[r, g, b]`).
    pub radiance: Option<Color>,
    /// Radiant intensity along the normal in W/sr, `L A`: the light's
    /// brightness whatever its size (required for a zero-size light).
    pub intensity: Option<Color>,
    /// The emitting side of a zero-size light (both edges zero), which has
    /// no `edge_u × edge_v`; refused otherwise.
    pub normal: Option<Vector>,
}

/// A point or direction, written `[x, y, z]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vector(pub [f32; 3]);

impl<'de> Deserialize<'de> for Vector {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        exactly_three(deserializer, "an array [x, y, z] of three numbers").map(Self)
    }
}

/// Reads `vertices = [a, b, c]`.
fn three_vertices<'de, D: Deserializer<'de>>(deserializer: D) -> Result<[Vector; 3], D::Error> {
    exactly_three(deserializer, "an array of three vertices [x, y, z]")
}

/// Reads an array of exactly three elements. serde's own `[T; 3]` stops
/// after the third element and the toml crate ignores the rest, so
/// `[1, 2, 3, 4]` would pass silently; here it is an error that counts
/// them.
fn exactly_three<'de, D, T>(deserializer: D, expected: &'static str) -> Result<[T; 3], D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    struct ThreeVisitor<T> {
        expected: &'static str,
        element: PhantomData<T>,
    }
    impl<'de, T: Deserialize<'de>> Visitor<'de> for ThreeVisitor<T> {
        type Value = [T; 3];
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str(self.expected)
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[T; 3], A::Error> {
            let mut next = |index| {
                seq.next_element()?
                    .ok_or_else(|| de::Error::invalid_length(index, &self))
            };
            let elements = [next(0)?, next(1)?, next(2)?];
            let mut length = 3;
            while seq.next_element::<de::IgnoredAny>()?.is_some() {
                length += 1;
            }
            if length > 3 {
                return Err(de::Error::invalid_length(length, &self));
            }
            Ok(elements)
        }
    }
    deserializer.deserialize_seq(ThreeVisitor {
        expected,
        element: PhantomData,
    })
}

impl From<[f32; 3]> for Vector {
    fn from(value: [f32; 3]) -> Self {
        Self(value)
    }
}

impl Vector {
    fn y() -> Self {
        Self([0.0, 1.0, 0.0])
    }
}

/// A colour, written `[r, g, b]` or as one number for grey.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Color(pub [f32; 3]);

impl<'de> Deserialize<'de> for Color {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ColorVisitor;
        impl<'de> Visitor<'de> for ColorVisitor {
            type Value = Color;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or an array [r, g, b] of three numbers")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Color, E> {
                Ok(Color([v as f32; 3]))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Color, E> {
                Ok(Color([v as f32; 3]))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Color, E> {
                Ok(Color([v as f32; 3]))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Color, A::Error> {
                let mut rgb = [0.0; 3];
                for (i, channel) in rgb.iter_mut().enumerate() {
                    *channel = seq
                        .next_element()?
                        .ok_or_else(|| de::Error::invalid_length(i, &self))?;
                }
                if seq.next_element::<f32>()?.is_some() {
                    return Err(de::Error::invalid_length(4, &self));
                }
                Ok(Color(rgb))
            }
        }
        deserializer.deserialize_any(ColorVisitor)
    }
}
