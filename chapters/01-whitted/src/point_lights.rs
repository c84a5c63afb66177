//! Direct light from point lights: one shadow ray each (chapter 1).
//!
//! Whitted (1980): a light contributes if the shadow ray towards it
//! reaches it unblocked; then the surface reflects `f_r I cos θ / r²`
//! towards the viewer. Chapter 2 calls the same function for the point
//! lights of a scene that also has area lights, and for a zero-size
//! rectangle light, a point whose intensity depends on direction.

use crate::context::TraceContext;
use crate::shading_point::ShadingPoint;
use crate::shadow_ray::ShadowRay;
use common::material::Material;
use common::math::Vec3A;

// ANCHOR: point_light
/// Radiance reflected towards the viewer from a point light at `position`
/// whose intensity towards the shading point is given by `intensity`, a
/// function of the unit direction from the light to the point (constant
/// for an isotropic light). `albedo` is the material's at the point.
pub fn point_light_radiance(
    point: &ShadingPoint,
    material: &Material,
    albedo: Vec3A,
    position: Vec3A,
    intensity: impl FnOnce(Vec3A) -> Vec3A,
    context: &mut TraceContext,
) -> Vec3A {
    let Some(shadow) = ShadowRay::towards(point, position) else {
        return Vec3A::ZERO;
    };
    let intensity = intensity(-shadow.ray.direction);
    if intensity == Vec3A::ZERO || !shadow.unblocked(context) {
        return Vec3A::ZERO;
    }
    let irradiance = intensity * (shadow.cos_theta / (shadow.distance * shadow.distance));
    shadow.brdf(point, material, albedo) * irradiance
}
// ANCHOR_END: point_light

// ANCHOR: point_lights
/// Radiance reflected towards the viewer from every point light of the
/// scene: Whitted's direct light.
pub fn point_lights_radiance(
    point: &ShadingPoint,
    material: &Material,
    albedo: Vec3A,
    context: &mut TraceContext,
) -> Vec3A {
    let mut radiance = Vec3A::ZERO;
    for light in &context.scene.point_lights {
        radiance += point_light_radiance(
            point,
            material,
            albedo,
            light.position,
            |_| light.intensity,
            context,
        );
    }
    radiance
}
// ANCHOR_END: point_lights
