//! The scene file format, as serde reads it (chapter 1).
//!
//! These types mirror the TOML file one to one; every table refuses unknown
//! fields, and every field that has a sensible default is optional. The
//! book's appendix "Scene format and units" documents each field, and
//! [`super::build`] checks the values and turns them into a [`super::Scene`].
//! Tables are wrapped in [`Spanned`] so that errors can say where they are.
//! Each type says what it expects in the scene format's words (`expecting`,
//! `choice`), so that no message names a Rust type ("expected struct
//! CheckerFields").

pub use super::values::{Color, Interval, Vector};

use super::values::{choice, optional_real, real, three_vertices};
use serde::Deserialize;
use std::collections::BTreeMap;
use toml::Spanned;

/// A whole scene file.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a scene: a TOML file of tables such as `[camera]`"
)]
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
#[serde(
    deny_unknown_fields,
    expecting = "a table of render settings, `[render]`"
)]
pub struct RenderDescription {
    /// Image width in pixels.
    pub width: Option<u32>,
    /// Image height in pixels.
    pub height: Option<u32>,
    /// Samples per pixel.
    pub spp: Option<u32>,
    /// How the samples are placed: `independent`, `stratified` (default),
    /// `fixed_pattern` or `sobol`.
    #[serde(default, deserialize_with = "choice")]
    pub sampler: Option<crate::sampling::SamplerKind>,
    /// Maximum number of reflection and refraction bounces.
    pub max_depth: Option<u32>,
    /// Seed of the per-pixel random number generators.
    pub seed: Option<u64>,
    /// Adaptive sampling (`true`) or every pixel at `spp` (`false`); absent
    /// for the binary's default: uniform in chapter 1, adaptive from
    /// chapter 2 on.
    pub adaptive_spp: Option<bool>,
    /// Chapter 2: `area`, `solid_angle` or `adaptive` (default).
    #[serde(default, deserialize_with = "choice")]
    pub light_sampling: Option<crate::light::LightSampling>,
    /// Chapter 2: shadow rays per visible point and light, a perfect square.
    pub shadow_rays: Option<u32>,
    /// Chapter 2: `random_jitter` (default) or `constant_jitter`.
    #[serde(default, deserialize_with = "choice")]
    pub shadow_jitter: Option<crate::sampling::ShadowJitter>,
    /// Chapter 3: `seed`, `uniform` or `importance` (default).
    #[serde(default, deserialize_with = "choice")]
    pub gloss_estimator: Option<crate::material::GlossEstimator>,
    /// Chapter 3: lobe rays per rough hit, a perfect square; default one
    /// per camera sample.
    pub gloss_rays: Option<u32>,
    /// Chapter 5: distinct instants per pixel, from 1 to `spp`.
    pub time_samples: Option<u32>,
    /// Chapter 5: `decorrelated` (default) or `shared_pattern`.
    #[serde(default, deserialize_with = "choice")]
    pub time_scheme: Option<crate::render::TimeScheme>,
    /// Chapter 4: lens positions per pixel in a fixed pattern, a perfect
    /// square dividing `spp`; absent for lens points from the sampler.
    pub lens_samples: Option<u32>,
    /// Chapter 4: the sampler kind of the lens points, if not `sampler`.
    #[serde(default, deserialize_with = "choice")]
    pub lens_sampler: Option<crate::sampling::SamplerKind>,
}

/// `[camera]`: a pinhole camera.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table of the camera's fields, `[camera]`"
)]
pub struct CameraDescription {
    /// Centre of projection.
    pub eye: Vector,
    /// The point at the centre of the image.
    pub look_at: Vector,
    /// Roughly up; default +y.
    #[serde(default = "Vector::y")]
    pub up: Vector,
    /// Chapter 5: the instants `[open, close]` the shutter is open;
    /// default `[0, 1]`.
    pub shutter: Option<Interval>,
    /// Vertical field of view in degrees.
    #[serde(deserialize_with = "real")]
    pub fov: f32,
    // Chapter 4: the lens. A thin lens if any of its three fields is set,
    // the 2005 project's lens if `screen_lens` is; a pinhole otherwise.
    /// Chapter 4: the thin lens's aperture radius in metres (the half-width
    /// of a square aperture); absent or 0 for a pinhole.
    #[serde(default, deserialize_with = "optional_real")]
    pub aperture_radius: Option<f32>,
    /// Chapter 4: distance in metres from the lens to the plane of focus,
    /// along the view axis; default the distance from `eye` to `look_at`.
    #[serde(default, deserialize_with = "optional_real")]
    pub focus_distance: Option<f32>,
    /// Chapter 4: the aperture's shape, `disk` (default) or `square`.
    #[serde(default, deserialize_with = "choice")]
    pub aperture: Option<crate::camera::ApertureShape>,
    /// Chapter 4: the 2005 project's screen-space lens instead of a thin one.
    pub screen_lens: Option<ScreenLensDescription>,
}

/// `screen_lens = { size = .., focal_distance = .. }` in `[camera]`
/// (chapter 4): the 2005 project's lens.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table `screen_lens = { size = .., focal_distance = .. }`"
)]
pub struct ScreenLensDescription {
    /// The lens's side in pixels of the image plane.
    #[serde(deserialize_with = "real")]
    pub size: f32,
    /// Distance from the image plane (one unit in front of the eye) to the
    /// focal plane; the 2005 project's "focal plane = -2.0" is 2.
    #[serde(deserialize_with = "real")]
    pub focal_distance: f32,
}

/// `[materials.NAME]`: every lobe is off unless named.
#[derive(Debug, Default, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table of a material's fields, `[materials.NAME]`"
)]
pub struct MaterialDescription {
    /// Diffuse albedo in [0, 1].
    pub albedo: Option<Color>,
    /// Name of a texture that gives the albedo instead.
    pub albedo_texture: Option<String>,
    /// Phong coefficient `k_s`.
    pub specular: Option<Color>,
    /// Phong exponent `n`.
    #[serde(default, deserialize_with = "optional_real")]
    pub exponent: Option<f32>,
    /// Mirror reflection coefficient.
    pub mirror: Option<Color>,
    /// Transmission coefficient (a tint with `fresnel = true`).
    pub transmission: Option<Color>,
    /// Roughness exponent of the mirror ray (chapter 3); absent or `inf`
    /// for a perfect mirror.
    #[serde(default, deserialize_with = "optional_real")]
    pub mirror_exponent: Option<f32>,
    /// Roughness exponent of the refracted ray (chapter 3); absent or `inf`
    /// for a perfect refraction.
    #[serde(default, deserialize_with = "optional_real")]
    pub transmission_exponent: Option<f32>,
    /// Index of refraction inside the surface.
    #[serde(default, deserialize_with = "optional_real")]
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
#[serde(
    deny_unknown_fields,
    expecting = "a table of one texture, `[textures.NAME]`"
)]
struct TextureKinds {
    checker: Option<CheckerFields>,
    image: Option<ImageFields>,
}

#[derive(Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table `checker = { even = .., odd = .. }`"
)]
struct CheckerFields {
    even: Color,
    odd: Color,
    #[serde(default, deserialize_with = "optional_real")]
    frequency: Option<f32>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table `image = { path = \"..\" }`")]
struct ImageFields {
    path: String,
    #[serde(default, deserialize_with = "optional_real")]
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
#[serde(
    deny_unknown_fields,
    expecting = "a table of a sphere's fields, under `[[spheres]]`"
)]
pub struct SphereDescription {
    /// Centre.
    pub center: Vector,
    /// Radius, positive.
    #[serde(deserialize_with = "real")]
    pub radius: f32,
    /// Material name.
    pub material: String,
    /// Chapter 5: velocity in metres per unit of shutter time; default
    /// zero (at rest).
    pub velocity: Option<Vector>,
}

/// `[[planes]]`
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table of a plane's fields, under `[[planes]]`"
)]
pub struct PlaneDescription {
    /// A point on the plane (origin of its texture coordinates).
    pub point: Vector,
    /// Normal; need not be unit length.
    pub normal: Vector,
    /// Material name.
    pub material: String,
    /// Chapter 5: velocity in metres per unit of shutter time; default
    /// zero (at rest).
    pub velocity: Option<Vector>,
}

/// `[[rectangles]]`
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table of a rectangle's fields, under `[[rectangles]]`"
)]
pub struct RectangleDescription {
    /// The corner at u = v = 0.
    pub corner: Vector,
    /// First edge.
    pub edge_u: Vector,
    /// Second edge, perpendicular to the first.
    pub edge_v: Vector,
    /// Material name.
    pub material: String,
    /// Chapter 5: velocity in metres per unit of shutter time; default
    /// zero (at rest).
    pub velocity: Option<Vector>,
}

/// `[[triangles]]`
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table of a triangle's fields, under `[[triangles]]`"
)]
pub struct TriangleDescription {
    /// The three vertices.
    #[serde(deserialize_with = "three_vertices")]
    pub vertices: [Vector; 3],
    /// Material name.
    pub material: String,
    /// Chapter 5: velocity in metres per unit of shutter time; default
    /// zero (at rest).
    pub velocity: Option<Vector>,
}

/// `[[point_lights]]`
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table of a point light's fields, under `[[point_lights]]`"
)]
pub struct PointLightDescription {
    /// Position.
    pub position: Vector,
    /// Radiant intensity in W/sr (a number or `[r, g, b]`).
    pub intensity: Color,
}

/// `[[rectangle_lights]]` (chapter 2): a one-sided emitter shining towards
/// `edge_u × edge_v`, given by exactly one of `radiance` and `intensity`.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table of a rectangle light's fields, under `[[rectangle_lights]]`"
)]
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
