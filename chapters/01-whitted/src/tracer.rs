//! The tracer's steps, and how chapters chain them (chapter 1).
//!
//! The recursion is written once, in [`Outer::radiance`] (`recursion.rs`).
//! It calls four steps, the methods of [`Tracer`]:
//!
//! | step | Whitted (chapter 1) | replaced in |
//! | --- | --- | --- |
//! | [`Tracer::camera_ray`] | pinhole ray through the film sample | chapter 4 (the lens), chapter 5 (the time) |
//! | [`Tracer::direct_light`] | one shadow ray per point light | chapter 2, soft shadows |
//! | [`Tracer::reflected`] | the mirror ray | chapter 3, rough reflection |
//! | [`Tracer::refracted`] | the Snell ray | chapter 3, rough refraction |
//!
//! Each chapter's tracer wraps the previous chapter's ([`Tracer::Previous`])
//! and replaces only the steps its effect changes; every other step is
//! forwarded to the previous chapter by the trait's default methods, so a
//! chapter's `impl Tracer` is the list of what it changes, and nothing else.
//!
//! The two recursive steps receive the [`Outer`] tracer: the outermost one
//! of the render. They trace their new ray through `outer.radiance`, so the
//! recursion always re-enters through the outermost tracer, and chapter 5's
//! steps apply at every depth even inside a step chapter 3 wrote. Only
//! [`crate::render_with`] can make an `Outer`, so a step cannot recurse
//! through an inner tracer by mistake: it would not compile.

use crate::context::TraceContext;
use crate::recursion::Outer;
use crate::{Bounce, ShadingPoint};
use common::camera::Camera;
use common::material::Material;
use common::math::{Vec2, Vec3A};
use common::ray::Ray;

// ANCHOR: tracer
/// A ray tracer, as the steps of the Whitted recursion.
pub trait Tracer: Sync {
    /// The tracer this one extends: its steps are this one's unless
    /// replaced. (Chapter 1's [`crate::Whitted`] extends nothing and
    /// defines every step; it names itself here.)
    type Previous: Tracer;

    /// The previous chapter's tracer.
    fn previous(&self) -> &Self::Previous;

    /// Step 1: the camera ray of a camera sample at film position `film`
    /// (in pixels), drawing any further camera dimension (lens, time) from
    /// `context.sampler`.
    fn camera_ray(&self, camera: &Camera, film: Vec2, context: &mut TraceContext) -> Ray {
        self.previous().camera_ray(camera, film, context)
    }

    /// Step 2: light arriving straight from the light sources at `point`
    /// and reflected towards the viewer.
    fn direct_light(
        &self,
        point: &ShadingPoint,
        material: &Material,
        context: &mut TraceContext,
    ) -> Vec3A {
        self.previous().direct_light(point, material, context)
    }

    /// Step 3: radiance arriving along the mirror direction at `point`, for
    /// a ray that will be `bounce` deep; traced through `outer`.
    fn reflected<T: Tracer>(
        &self,
        outer: Outer<T>,
        point: &ShadingPoint,
        material: &Material,
        mirror_direction: Vec3A,
        bounce: Bounce,
        context: &mut TraceContext,
    ) -> Vec3A {
        self.previous()
            .reflected(outer, point, material, mirror_direction, bounce, context)
    }

    /// Step 4: radiance arriving along the refracted direction at `point`,
    /// for a ray that will be `bounce` deep; traced through `outer`.
    fn refracted<T: Tracer>(
        &self,
        outer: Outer<T>,
        point: &ShadingPoint,
        material: &Material,
        refracted_direction: Vec3A,
        bounce: Bounce,
        context: &mut TraceContext,
    ) -> Vec3A {
        self.previous()
            .refracted(outer, point, material, refracted_direction, bounce, context)
    }
}
// ANCHOR_END: tracer
