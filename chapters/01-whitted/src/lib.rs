//! Chapter 1: Whitted ray tracing, anti-aliased by stratified supersampling.
//!
//! Turner Whitted, "An Improved Illumination Model for Shaded Display"
//! (CACM 23(6), 1980): from each camera ray's hit, shadow rays to the point
//! lights give direct lighting, and one mirror ray and one refracted ray are
//! traced recursively. The files read top down: what every step is given
//! ([`TraceContext`], `context.rs`), the steps ([`Tracer`], `tracer.rs`),
//! Whitted's own steps ([`Whitted`], `whitted.rs`) and the recursion that
//! calls them ([`Outer::radiance`], `recursion.rs`). Each later chapter's
//! tracer wraps the previous one and replaces the steps its effect changes.
//! Anti-aliasing, the first integral of the course, comes from the render
//! loop: `k × k` stratified samples over each pixel's area.

mod bounce;
mod context;
mod phong;
mod point_lights;
mod recursion;
mod shading_point;
mod shadow_ray;
mod tracer;
mod whitted;

pub use bounce::{Bounce, MAX_SECONDARY_RAYS, MIN_THROUGHPUT, RayTreeLimits};
pub use context::TraceContext;
pub use phong::phong_brdf;
pub use point_lights::{point_light_radiance, point_lights_radiance};
pub use recursion::Outer;
pub use shading_point::ShadingPoint;
pub use shadow_ray::ShadowRay;
pub use tracer::Tracer;
pub use whitted::Whitted;

use common::math::Vec3A;
use common::ray::Ray;
use common::render::{Progress, RayCounts, Render, RenderSettings};
use common::sampling::{PixelSampler, SamplerKind};
use common::scene::Scene;

/// This chapter's binary, as the shared command line names it: its number,
/// its name, and its sampling defaults (`common::render::SamplingDefaults`).
pub const CHAPTER: common::cli::Chapter = common::cli::Chapter {
    number: 1,
    binary: "whitted",
    defaults: common::render::SamplingDefaults::STRATIFIED_UNIFORM,
};

/// Renders `scene` with [`Whitted`].
pub fn render(scene: &Scene, settings: &RenderSettings, progress: Progress) -> Render {
    render_with(&Whitted, scene, settings, progress)
}

// ANCHOR: render_with
/// Renders `scene` with any tracer: the render loop samples the pixels; for
/// each camera sample the tracer makes the camera ray, and the recursion
/// traces it, re-entering through this outermost tracer at every bounce.
pub fn render_with<T: Tracer>(
    tracer: &T,
    scene: &Scene,
    settings: &RenderSettings,
    progress: Progress,
) -> Render {
    let limits = RayTreeLimits::new(settings.max_depth);
    render_with_limits(tracer, scene, settings, limits, progress)
}
// ANCHOR_END: render_with

/// [`render_with`], or a message if the image cannot be allocated: what the
/// binaries call, since their image size comes from the user.
pub fn try_render_with<T: Tracer>(
    tracer: &T,
    scene: &Scene,
    settings: &RenderSettings,
    progress: Progress,
) -> Result<Render, String> {
    let limits = RayTreeLimits::new(settings.max_depth);
    try_render_with_limits(tracer, scene, settings, limits, progress)
}

/// [`render_with`], with other limits of the ray tree (to measure what the
/// course's limits change).
pub fn render_with_limits<T: Tracer>(
    tracer: &T,
    scene: &Scene,
    settings: &RenderSettings,
    limits: RayTreeLimits,
    progress: Progress,
) -> Render {
    try_render_with_limits(tracer, scene, settings, limits, progress)
        .unwrap_or_else(|message| panic!("{message}"))
}

// ANCHOR: render_with_limits
/// The render of [`render_with_limits`], or a message if the image cannot
/// be allocated.
fn try_render_with_limits<T: Tracer>(
    tracer: &T,
    scene: &Scene,
    settings: &RenderSettings,
    limits: RayTreeLimits,
    progress: Progress,
) -> Result<Render, String> {
    let camera = scene.camera(settings.width, settings.height);
    let outer = Outer::new(tracer);
    common::render::try_render(settings, progress, |film, sampler, rays| {
        let mut context = TraceContext::new(scene, limits, sampler, rays);
        context.rays.camera += 1;
        let ray = tracer.camera_ray(&camera, film, &mut context);
        outer.radiance(&ray, Bounce::camera(&limits), &mut context)
    })
}
// ANCHOR_END: render_with_limits

/// The radiance `tracer` finds along one `ray`, as the first camera sample
/// of pixel (0, 0) of an independent-sampler render seeded with 0 would,
/// and the rays it cast: for tests that trace a single ray.
pub fn trace_one_ray<T: Tracer>(
    tracer: &T,
    scene: &Scene,
    ray: &Ray,
    max_depth: u32,
) -> (Vec3A, RayCounts) {
    let mut sampler = PixelSampler::new(SamplerKind::Independent, 1, 0);
    sampler.start_pixel(0, 0);
    sampler.start_sample(0);
    let mut rays = RayCounts::default();
    let limits = RayTreeLimits::new(max_depth);
    let mut context = TraceContext::new(scene, limits, &mut sampler, &mut rays);
    let radiance = Outer::new(tracer).radiance(ray, Bounce::camera(&limits), &mut context);
    (radiance, rays)
}
