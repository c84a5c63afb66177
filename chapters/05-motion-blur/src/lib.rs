//! Chapter 5: motion blur.
//!
//! Cook, Porter and Carpenter, "Distributed Ray Tracing" (SIGGRAPH 1984):
//! a shutter is open for an interval `[t₀, t₁]`, and a pixel records the
//! average over that interval of the image at each instant,
//!
//! `I = 1 / (t₁ − t₀) ∫ I(t) dt`.
//!
//! So each camera sample takes one more dimension, an instant `t` of the
//! shutter, and every ray of that sample (the camera ray, its shadow rays,
//! its glossy and refracted rays) sees the scene as it is at `t`. A moving
//! shape is then hit where it is at `t` (`common`'s `scene/motion.rs`), and
//! a sphere crossing the image leaves a streak, its shadow a blurred one.
//!
//! [`MotionBlur`] is chapter 4's tracer with one step replaced,
//! [`Tracer::camera_ray`]: it makes the previous chapter's ray and gives it
//! its instant. A scene with nothing moving draws no time dimension and
//! renders exactly as in chapter 4. How the instants are spread over the
//! pixel's samples is the [`TimeScheme`] (`[render] time_scheme`) and the
//! number of distinct instants per pixel ([`MotionBlur::time_samples`]).

mod options;

pub use common::render::TimeScheme;
pub use options::MotionBlurFlags;

use common::camera::Camera;
use common::math::Vec2;
use common::ray::Ray;
use common::render::{Progress, Render, RenderSettings};
use common::sampling::Dimension;
use common::scene::Scene;
use depth_of_field::DepthOfField;
use whitted::{TraceContext, Tracer};

/// Chapter 5's tracer: chapter 4's, with a time for every camera sample.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MotionBlur {
    /// Chapter 4's tracer, whose steps this one keeps.
    pub depth_of_field: DepthOfField,
    /// Distinct instants per pixel, from 1 to spp; `None` for one per
    /// sample.
    pub time_samples: Option<u32>,
    /// How the instants are given to the samples (it picks the sampler of
    /// the time dimension, see [`MotionBlur::settings`]).
    pub time_scheme: TimeScheme,
}

// ANCHOR: motion_blur_tracer
impl Tracer for MotionBlur {
    type Previous = DepthOfField;

    fn previous(&self) -> &DepthOfField {
        &self.depth_of_field
    }

    /// The previous chapter's camera ray, at an instant of the shutter.
    fn camera_ray(&self, camera: &Camera, film: Vec2, context: &mut TraceContext) -> Ray {
        let ray = self.previous().camera_ray(camera, film, context);
        // Nothing moves: no time dimension, and chapter 4's image exactly.
        if context.scene.moving.is_empty() {
            return ray;
        }
        let u = match self.time_samples {
            None => context.sampler.next_1d(Dimension::Time),
            Some(count) => context.sampler.next_1d_of(Dimension::Time, count),
        };
        Ray {
            time: context.scene.camera.shutter.time(u),
            ..ray
        }
    }
}
// ANCHOR_END: motion_blur_tracer

impl MotionBlur {
    // ANCHOR: time_scheme_settings
    /// `settings` with the time dimension's sampler that the scheme asks
    /// for: the shared pattern draws time from the fixed-pattern sampler,
    /// the same in every pixel, whatever samples the other dimensions.
    pub fn settings(&self, settings: &RenderSettings) -> RenderSettings {
        let mut settings = *settings;
        if let Some(kind) = self.time_scheme.time_sampler() {
            settings.sampler_overrides.time = Some(kind);
        }
        settings
    }
    // ANCHOR_END: time_scheme_settings
}

/// Renders `scene` with `tracer` under the settings its time scheme asks for.
pub fn render_with(
    tracer: &MotionBlur,
    scene: &Scene,
    settings: &RenderSettings,
    progress: Progress,
) -> Render {
    whitted::render_with(tracer, scene, &tracer.settings(settings), progress)
}

/// [`render_with`], or a message if the image cannot be allocated (the
/// binary's call).
pub fn try_render_with(
    tracer: &MotionBlur,
    scene: &Scene,
    settings: &RenderSettings,
    progress: Progress,
) -> Result<Render, String> {
    whitted::try_render_with(tracer, scene, &tracer.settings(settings), progress)
}

/// This chapter's binary, as the shared command line names it: its number,
/// its name, and its sampling defaults (`common::render::SamplingDefaults`).
pub const CHAPTER: common::cli::Chapter = common::cli::Chapter {
    number: 5,
    binary: "motion-blur",
    defaults: common::render::SamplingDefaults::SOBOL_ADAPTIVE,
};

/// Renders `scene` with the default [`MotionBlur`] (like the earlier
/// chapters' `render`, with every chapter's defaults, whatever the scene's
/// `[render]` asks).
pub fn render(scene: &Scene, settings: &RenderSettings, progress: Progress) -> Render {
    render_with(&MotionBlur::default(), scene, settings, progress)
}
