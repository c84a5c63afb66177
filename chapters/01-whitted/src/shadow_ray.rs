//! The shadow test every light shares (chapter 1; chapter 2's area lights
//! use it for each light sample).
//!
//! From a shading point towards a point on a light: the direction, the
//! distance, the cosine at the surface, and whether anything blocks the
//! way. Split in two steps so that a caller can skip the (counted) ray
//! when the light sends nothing that way.

use crate::context::TraceContext;
use crate::shading_point::ShadingPoint;
use common::material::Material;
use common::math::{Vec3A, gamma};
use common::ray::Ray;

// ANCHOR: shadow_ray
/// A shadow ray from a shading point towards a point on a light.
///
/// Two things are measured from two different places. The light's
/// geometry (direction, distance, cosine) is measured from the surface
/// point itself, since that is the point being lit. The occlusion test
/// starts from the origin pushed past the point's error bound, which is
/// only there so the ray cannot hit the surface it leaves; far from the
/// scene's origin that push is much larger than the rounding it guards
/// against, and measuring `r²` from it would be a bias.
#[derive(Clone, Copy, Debug)]
pub struct ShadowRay {
    /// Origin: pushed off the surface, where the occlusion test starts.
    /// Direction: the unit direction from the surface point to the light
    /// point, along which light arrives.
    pub ray: Ray,
    /// Distance from the surface point to the light point.
    pub distance: f32,
    /// Cosine between the shading normal and the direction, positive.
    pub cos_theta: f32,
    /// The ray the occlusion test casts, from the pushed-off origin
    /// straight at the light point.
    occlusion: Ray,
    /// Where the occlusion test stops: just short of the light point.
    occlusion_t_max: f32,
}

/// The fraction of the distance to a light point that an occlusion test
/// leaves out at its far end (pbrt-v4's `ShadowEpsilon`, section 6.8.6).
/// A surface through the light point (a point light lying in a floor, a
/// rectangle light flush with a ceiling) is then not hit at the end of the
/// ray, where rounding alone would decide whether it blocks.
pub const SHADOW_EPSILON: f32 = 1e-4;

impl ShadowRay {
    /// The shadow ray towards `target`, or `None` if the target lies behind
    /// the surface or exactly on it, where it gives no light.
    pub fn towards(point: &ShadingPoint, target: Vec3A) -> Option<Self> {
        let to_target = target - point.geometry.point;
        let distance = to_target.length();
        let direction = to_target / distance;
        let cos_theta = point.normal.dot(direction);
        // Both must hold; a NaN (target on the point) fails both.
        if !(cos_theta > 0.0 && distance > 0.0) {
            return None;
        }
        let (occlusion, occlusion_distance) = point.geometry.spawn_ray_to(target, point.time);
        // The light point itself carries rounding of a few ulps of its
        // coordinates (a rectangle sample is `corner + u e_u + v e_v`), so
        // stop that much short too, besides the relative margin.
        let target_error = gamma(4) * target.abs().dot(occlusion.direction.abs());
        let occlusion_t_max = occlusion_distance * (1.0 - SHADOW_EPSILON) - target_error;
        Some(Self {
            ray: Ray {
                origin: occlusion.origin,
                direction,
                time: point.time,
            },
            distance,
            cos_theta,
            occlusion,
            occlusion_t_max,
        })
    }

    /// Casts the ray (counting it): true if nothing blocks it.
    pub fn unblocked(&self, context: &mut TraceContext) -> bool {
        context.rays.shadow += 1;
        !context
            .scene
            .occluded(&self.occlusion, self.occlusion_t_max)
    }

    /// The material's BRDF for light arriving along this ray and leaving
    /// towards the viewer; `albedo` is the material's at the point.
    pub fn brdf(&self, point: &ShadingPoint, material: &Material, albedo: Vec3A) -> Vec3A {
        crate::phong::phong_brdf(
            albedo,
            material.specular,
            material.exponent,
            point.normal,
            self.ray.direction,
            point.to_viewer,
        )
    }
}
// ANCHOR_END: shadow_ray
