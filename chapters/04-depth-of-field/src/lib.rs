//! Chapter 4: depth of field.
//!
//! Cook, Porter and Carpenter, "Distributed Ray Tracing" (SIGGRAPH 1984),
//! section "Depth of field": a real camera sees through a lens of finite
//! aperture, and only points on one plane, the plane of focus, are sharp;
//! a point off it is spread over a circle of confusion. A pixel's value is
//! then an integral over the lens as well as over the pixel, estimated by
//! camera rays that start at points of the lens and pass through the point
//! of the plane of focus that the pinhole ray of the film sample meets.
//! [`DepthOfField`] is chapter 3's tracer ([`RoughReflection`]) with one
//! step replaced, [`Tracer::camera_ray`]; a scene without a lens, or with
//! a zero aperture, forwards to chapter 1's pinhole and draws no lens
//! dimension, so every earlier scene renders exactly as before.

mod lens_choice;
mod options;
pub mod screen_lens;
pub mod thin_lens;

pub use lens_choice::{LensOverride, LensSamples};
pub use options::DepthOfFieldFlags;

use common::camera::{Camera, Lens};
use common::math::Vec2;
use common::ray::Ray;
use common::render::{Progress, Render, RenderSettings};
use common::scene::Scene;
use rough_reflection::RoughReflection;
use whitted::{TraceContext, Tracer};

/// Chapter 4's tracer: chapter 3's, with camera rays through a lens.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DepthOfField {
    /// Chapter 3's tracer, whose steps this one keeps.
    pub rough_reflection: RoughReflection,
    /// Where the points on the lens come from.
    pub lens_samples: LensSamples,
    /// The command line's changes to the scene's lens.
    pub lens_override: LensOverride,
}

// ANCHOR: depth_of_field_tracer
impl Tracer for DepthOfField {
    type Previous = RoughReflection;

    fn previous(&self) -> &RoughReflection {
        &self.rough_reflection
    }

    /// The camera ray through the lens; the pinhole ray without one.
    fn camera_ray(&self, camera: &Camera, film: Vec2, context: &mut TraceContext) -> Ray {
        let lens = match self.lens_override.lens(&context.scene.camera) {
            // No aperture: chapter 1's ray, and no lens dimension drawn.
            None => return self.previous().camera_ray(camera, film, context),
            Some(lens) if lens.is_pinhole() => {
                return self.previous().camera_ray(camera, film, context);
            }
            Some(lens) => lens,
        };
        let u = self.lens_samples.lens_point(context.sampler);
        match lens {
            Lens::Thin(thin) => thin_lens::thin_lens_ray(camera, &thin, film, u),
            Lens::Screen(screen) => screen_lens::screen_lens_ray(camera, &screen, film, u),
        }
    }
}
// ANCHOR_END: depth_of_field_tracer

/// This chapter's binary, as the shared command line names it: its number,
/// its name, and its sampling defaults (`common::render::SamplingDefaults`).
pub const CHAPTER: common::cli::Chapter = common::cli::Chapter {
    number: 4,
    binary: "depth-of-field",
    defaults: common::render::SamplingDefaults::SOBOL_ADAPTIVE,
};

/// Renders `scene` with the default [`DepthOfField`]: lens points from the
/// sampler's lens dimension (and, like the earlier chapters' `render`, the
/// defaults of every earlier chapter, whatever the scene's `[render]` asks).
pub fn render(scene: &Scene, settings: &RenderSettings, progress: Progress) -> Render {
    whitted::render_with(&DepthOfField::default(), scene, settings, progress)
}
