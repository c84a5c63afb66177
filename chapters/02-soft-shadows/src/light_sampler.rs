//! Points on a rectangle light, seen from one shading point (chapter 2).
//!
//! Direct light from a light of radiance `L` is the integral over the
//! directions `ω` it covers, `∫ f_r L cos θ dω`. A sample is a point on the
//! light with the density `p_ω` of its direction, and the estimate is
//! `f_r L cos θ / p_ω`. Two ways to pick the point:
//!
//! - area sampling (Cook, Porter and Carpenter 1984; the 2005 project):
//!   uniform on the rectangle, density `1 / A` per unit area, which is
//!   `p_ω = d² / (A cos θ_light)` per steradian (pbrt-v4, section 4.2.3);
//! - solid-angle sampling: uniform over the spherical rectangle the light
//!   covers, `p_ω = 1 / Ω` (Ureña, Fajardo and King 2013, in
//!   `common::sampling::warps::SphericalRectangle`).
//!
//! A sampler returns `1 / p_ω`, which stays finite (it goes to zero) where
//! `p_ω` would overflow: at grazing angles and for far lights.

pub use common::light::LightSampling;
use common::light::RectangleLight;
use common::math::{Vec2, Vec3A};
use common::sampling::warps::{
    RectangleFrame, SphericalRectangle, square_to_rectangle, square_to_rectangle_pdf,
};
use common::shapes::Rectangle;

/// A point on the light and the inverse of its direction's density.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSample {
    /// The point on the light.
    pub point: Vec3A,
    /// `1 / p_ω`, in steradians: positive and finite.
    pub inverse_pdf: f32,
}

// ANCHOR: light_sampler
/// A rectangle light prepared for sampling from one reference point.
#[derive(Clone, Copy, Debug)]
pub enum LightSampler {
    /// Uniform by area.
    Area {
        /// The light's rectangle.
        rectangle: Rectangle,
        /// The shading point.
        reference: Vec3A,
        /// `1 / A`, the density per unit area.
        area_pdf: f32,
    },
    /// Uniform by solid angle.
    SolidAngle(SphericalRectangle),
}

impl LightSampler {
    /// `light` as seen from `reference` by `strategy`; `None` if the point
    /// is behind the light or in its plane (it receives nothing), or the
    /// light has no area (a zero-size light is a point, not sampled).
    pub fn new(light: &RectangleLight, strategy: LightSampling, reference: Vec3A) -> Option<Self> {
        let rectangle = light.rectangle;
        debug_assert_eq!(
            light.frame,
            RectangleFrame::new(&rectangle),
            "a light's rectangle changed without RectangleLight::new"
        );
        let in_front = (reference - rectangle.corner).dot(rectangle.normal) > 0.0;
        if light.is_point() || !in_front {
            return None;
        }
        match strategy {
            LightSampling::Area => Some(LightSampler::Area {
                rectangle,
                reference,
                area_pdf: square_to_rectangle_pdf(&rectangle),
            }),
            // The light's frame was computed once, when the scene was built.
            LightSampling::SolidAngle => SphericalRectangle::from_frame(reference, &light.frame)
                .map(LightSampler::SolidAngle),
        }
    }

    /// The point `u ∈ [0, 1)²` maps to, or `None` where it contributes
    /// nothing (edge-on, or a density that does not fit `f32`).
    pub fn sample(&self, u: Vec2) -> Option<LightSample> {
        let (point, inverse_pdf) = match self {
            LightSampler::Area {
                rectangle,
                reference,
                area_pdf,
            } => {
                let point = square_to_rectangle(u, rectangle);
                let to_reference = *reference - point;
                let distance_squared = to_reference.length_squared();
                let cos_light = rectangle.normal.dot(to_reference) / distance_squared.sqrt();
                // p_ω = p_A d² / cos θ_light.
                (point, cos_light / (area_pdf * distance_squared))
            }
            LightSampler::SolidAngle(spherical) => {
                let sample = spherical.sample(u);
                (sample.point, 1.0 / sample.pdf)
            }
        };
        (inverse_pdf > 0.0 && inverse_pdf.is_finite()).then_some(LightSample { point, inverse_pdf })
    }
}
// ANCHOR_END: light_sampler
