//! Whitted's own steps (chapter 1).
//!
//! A pinhole camera ray; one shadow ray per point light
//! ([`crate::point_lights_radiance`]); the perfect mirror ray and the
//! perfect Snell ray, each traced on through the outermost tracer.

use crate::context::TraceContext;
use crate::point_lights::point_lights_radiance;
use crate::recursion::Outer;
use crate::{Bounce, ShadingPoint, Tracer};
use common::camera::Camera;
use common::material::Material;
use common::math::{Vec2, Vec3A};
use common::ray::Ray;

// ANCHOR: whitted_tracer
/// Whitted's tracer: the first of the chain, defining every step.
#[derive(Clone, Copy, Debug, Default)]
pub struct Whitted;
// ANCHOR_END: whitted_tracer

// ANCHOR: whitted_previous
impl Tracer for Whitted {
    /// Chapter 1 extends no earlier chapter: it defines every step below,
    /// so nothing is ever forwarded to this "previous" tracer.
    type Previous = Whitted;

    fn previous(&self) -> &Whitted {
        self
    }
    // ANCHOR_END: whitted_previous

    // ANCHOR: camera_ray
    /// The pinhole ray through the film sample.
    fn camera_ray(&self, camera: &Camera, film: Vec2, _context: &mut TraceContext) -> Ray {
        camera.generate_ray(film)
    }
    // ANCHOR_END: camera_ray

    // ANCHOR: direct_light
    /// One shadow ray per point light.
    fn direct_light(
        &self,
        point: &ShadingPoint,
        material: &Material,
        context: &mut TraceContext,
    ) -> Vec3A {
        let albedo = material.albedo_at(&context.scene.textures, point.uv);
        point_lights_radiance(point, material, albedo, context)
    }
    // ANCHOR_END: direct_light

    // ANCHOR: reflected
    /// The perfect mirror ray.
    fn reflected<T: Tracer>(
        &self,
        outer: Outer<T>,
        point: &ShadingPoint,
        _material: &Material,
        mirror_direction: Vec3A,
        bounce: Bounce,
        context: &mut TraceContext,
    ) -> Vec3A {
        context.rays.reflection += 1;
        outer.radiance(&point.spawn_ray(mirror_direction), bounce, context)
    }
    // ANCHOR_END: reflected

    // ANCHOR: refracted
    /// The perfect refracted ray.
    fn refracted<T: Tracer>(
        &self,
        outer: Outer<T>,
        point: &ShadingPoint,
        _material: &Material,
        refracted_direction: Vec3A,
        bounce: Bounce,
        context: &mut TraceContext,
    ) -> Vec3A {
        context.rays.refraction += 1;
        outer.radiance(&point.spawn_ray(refracted_direction), bounce, context)
    }
    // ANCHOR_END: refracted
}
