//! Light sources (chapter 1: point lights; chapter 2 adds rectangles).
//!
//! Units follow the book's appendix "Scene format and units": a point
//! light has a radiant intensity (W/sr), a rectangle light a radiance
//! (W/(m² sr)) emitted from one side.

use crate::math::{Vec2, Vec3A};
use crate::sampling::warps::{RectangleFrame, square_to_rectangle_pdf};
use crate::shapes::Rectangle;

/// An isotropic point light.
///
/// It emits `intensity` (radiant intensity, W/sr per colour channel) in every
/// direction, so the irradiance it gives a surface at distance `r`, facing it
/// at angle θ, is `intensity cos θ / r²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLight {
    /// Where the light is.
    pub position: Vec3A,
    /// Radiant intensity per colour channel, in W/sr.
    pub intensity: Vec3A,
}

// ANCHOR: rectangle_light
/// A one-sided rectangular area light of uniform radiance (chapter 2).
///
/// It emits `radiance` from every point, into the half-space its
/// rectangle's normal `edge_u × edge_v` points to; seen from behind or
/// edge-on it is black. Its radiant intensity is Lambertian,
/// `I(θ) = L A cos θ`, with θ measured from the normal, and its power is
/// `π L A`.
///
/// A *zero-size* light (both edges zero, a `normal` given) is the limit of
/// a rectangle shrunk at constant normal intensity `I₀ = L A`: a point
/// that emits `I₀ cos θ` towards the side its normal points to. It is
/// what a rectangle light becomes when it is small, which an isotropic
/// [`PointLight`] of the same power (`I = π I₀ / 4π = I₀ / 4`) is not.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RectangleLight {
    /// The emitting rectangle; its `normal` is the side that emits.
    pub rectangle: Rectangle,
    /// Emitted radiance per colour channel, in W/(m² sr); zero for a
    /// zero-size light, which has none.
    pub radiance: Vec3A,
    /// Radiant intensity along the normal, `I₀ = L A`, in W/sr.
    pub normal_intensity: Vec3A,
    /// The area `A`, in m²; zero for a zero-size light.
    pub area: f32,
    /// The rectangle's frame for solid-angle sampling, computed once by
    /// [`RectangleLight::new`] rather than at every shading point; a light
    /// whose rectangle changes is built anew with `new`.
    pub frame: RectangleFrame,
    /// What chapter 2 needs of the rectangle at every shading point,
    /// computed once by [`RectangleLight::new`] like the frame.
    pub sampling: RectangleSampling,
}
// ANCHOR_END: rectangle_light

/// Constants of a rectangle light's sampling that depend on the rectangle
/// alone (chapter 2): computed once per light rather than at every shading
/// point that samples it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RectangleSampling {
    /// `1 / A`, area sampling's density per unit area (the light's
    /// `square_to_rectangle_pdf`).
    pub area_pdf: f32,
    /// `1 / |edge_u|²` and `1 / |edge_v|²`: a point's parameters along the
    /// edges are its offset's dot products with them, times these. Both
    /// are infinite for a zero-size light, which is never sampled.
    pub inverse_edge_lengths_squared: Vec2,
}

impl RectangleLight {
    /// The light of `rectangle` with the given radiance, normal intensity
    /// and area (all zero but the intensity for a zero-size light).
    pub fn new(rectangle: Rectangle, radiance: Vec3A, normal_intensity: Vec3A, area: f32) -> Self {
        Self {
            rectangle,
            radiance,
            normal_intensity,
            area,
            frame: RectangleFrame::new(&rectangle),
            sampling: RectangleSampling {
                area_pdf: square_to_rectangle_pdf(&rectangle),
                inverse_edge_lengths_squared: Vec2::new(
                    1.0 / rectangle.edge_u.length_squared(),
                    1.0 / rectangle.edge_v.length_squared(),
                ),
            },
        }
    }

    /// True for a zero-size light, which is sampled as a point.
    pub fn is_point(&self) -> bool {
        self.area == 0.0
    }

    /// The radiance leaving the light's surface towards `direction`
    /// (travelling away from the light): `radiance` on the emitting side,
    /// zero from behind.
    pub fn emitted_towards(&self, direction: Vec3A) -> Vec3A {
        if direction.dot(self.rectangle.normal) > 0.0 {
            self.radiance
        } else {
            Vec3A::ZERO
        }
    }
}

/// How a point on a rectangle light is chosen (chapter 2's
/// `--light-sampling`, or `light_sampling` in the scene's `[render]` table).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum LightSampling {
    /// Uniform over the light's area (the 2005 project's scheme).
    Area,
    /// Uniform over the solid angle the light covers (Ureña et al. 2013).
    // Also `solid-angle`, as command-line words are spelt.
    #[value(alias = "solid-angle")]
    SolidAngle,
    /// At each shading point, solid angle where the light is near enough
    /// for area sampling's weight to vary much across it, area elsewhere,
    /// where the two are about as good and area sampling is cheaper
    /// (chapter 2's `LightSampler::new`).
    #[default]
    Adaptive,
}

impl LightSampling {
    /// Every strategy.
    pub const ALL: [LightSampling; 3] = [
        LightSampling::Area,
        LightSampling::SolidAngle,
        LightSampling::Adaptive,
    ];

    /// The name used on the command line and in scene files.
    pub fn name(self) -> &'static str {
        match self {
            LightSampling::Area => "area",
            LightSampling::SolidAngle => "solid_angle",
            LightSampling::Adaptive => "adaptive",
        }
    }
}
