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
//!
//! The two estimates differ only by their weight: area sampling's
//! `1 / p_ω = A cos θ_light / d² = A |z| / d³` (`z` the distance to the
//! light's plane) changes from point to point of the light, solid-angle
//! sampling's `Ω` does not. Where the light is far for its size, that
//! weight hardly changes, the two are about equally noisy and area sampling
//! is the cheaper (it needs no set-up). The default, adaptive, therefore
//! decides at every shading point from the ratio of the distances to the
//! light's farthest and nearest points, which bounds the weight's spread
//! (`(d_far / d_near)³`): solid angle above [`ADAPTIVE_DISTANCE_RATIO`],
//! area below. Each shading point uses one unbiased estimator, so the
//! image is unbiased whichever it picks.

pub use common::light::LightSampling;
use common::light::RectangleLight;
use common::math::{Vec2, Vec3A};
use common::sampling::warps::{RectangleFrame, SphericalRectangle, square_to_rectangle};
use common::shapes::Rectangle;

// ANCHOR: adaptive_threshold
/// Adaptive light sampling samples by solid angle where the light's
/// farthest point is more than this many times as far as its nearest, so
/// that area sampling's weight would vary by more than this ratio cubed
/// (8) across the light. Chosen by comparing the efficiency
/// `1 / (MSE · time)` of ratios from 1.1 to 5 on chapter 2's three scenes
/// (the book's "Area or solid angle" page): below 2 the far lights take
/// solid angle where it does not pay, above it the near light takes area
/// where it does not. That sweep was a one-off; the chapter-2 report's row
/// "adaptive (default)", beside the pure strategies' rows, shows on every
/// run where 2 lands.
pub const ADAPTIVE_DISTANCE_RATIO: f32 = 2.0;
// ANCHOR_END: adaptive_threshold

// ANCHOR: distance_ratio
/// The squares of the distances from `reference` to the nearest and the
/// farthest point of `light`'s rectangle: the nearest is the reference's
/// projection clamped to the rectangle, the farthest the corner opposite
/// the quadrant the projection falls in. Area sampling's weight `|z| / d³`
/// is largest at the one and smallest at the other.
pub fn nearest_and_farthest_squared(light: &RectangleLight, reference: Vec3A) -> (f32, f32) {
    let rectangle = &light.rectangle;
    let offset = reference - rectangle.corner;
    // The projection's parameters along the (perpendicular) edges, with
    // the edges' inverse squared lengths computed once per light.
    let inverse = light.sampling.inverse_edge_lengths_squared;
    let u = offset.dot(rectangle.edge_u) * inverse.x;
    let v = offset.dot(rectangle.edge_v) * inverse.y;
    let nearest = rectangle.edge_u * u.clamp(0.0, 1.0) + rectangle.edge_v * v.clamp(0.0, 1.0);
    let far_u = if u < 0.5 { 1.0 } else { 0.0 };
    let far_v = if v < 0.5 { 1.0 } else { 0.0 };
    let farthest = rectangle.edge_u * far_u + rectangle.edge_v * far_v;
    (
        (offset - nearest).length_squared(),
        (offset - farthest).length_squared(),
    )
}
// ANCHOR_END: distance_ratio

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
        let by_solid_angle = match strategy {
            LightSampling::Area => false,
            LightSampling::SolidAngle => true,
            LightSampling::Adaptive => {
                let (nearest, farthest) = nearest_and_farthest_squared(light, reference);
                farthest > ADAPTIVE_DISTANCE_RATIO * ADAPTIVE_DISTANCE_RATIO * nearest
            }
        };
        if by_solid_angle {
            // The light's frame was computed once, when the scene was built.
            SphericalRectangle::from_frame(reference, &light.frame).map(LightSampler::SolidAngle)
        } else {
            Some(LightSampler::Area {
                rectangle,
                reference,
                // 1 / A, computed once per light.
                area_pdf: light.sampling.area_pdf,
            })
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
