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
use common::math::Vec3A;
use common::ray::Ray;

// ANCHOR: shadow_ray
/// A shadow ray from a shading point towards a point on a light.
#[derive(Clone, Copy, Debug)]
pub struct ShadowRay {
    /// The ray, from just off the surface, with a unit direction.
    pub ray: Ray,
    /// Distance from the ray's origin to the light point.
    pub distance: f32,
    /// Cosine between the shading normal and the direction, positive.
    pub cos_theta: f32,
}

impl ShadowRay {
    /// The shadow ray towards `target`, or `None` if the target lies behind
    /// the surface or exactly on it, where it gives no light.
    pub fn towards(point: &ShadingPoint, target: Vec3A) -> Option<Self> {
        let (ray, distance) = point.geometry.spawn_ray_to(target, point.time);
        let cos_theta = point.normal.dot(ray.direction);
        (cos_theta > 0.0 && distance > 0.0).then_some(Self {
            ray,
            distance,
            cos_theta,
        })
    }

    /// Casts the ray (counting it): true if nothing blocks it.
    pub fn unblocked(&self, context: &mut TraceContext) -> bool {
        context.rays.shadow += 1;
        !context.scene.occluded(&self.ray, self.distance)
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
