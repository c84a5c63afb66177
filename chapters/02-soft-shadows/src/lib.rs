//! Chapter 2: soft shadows from rectangular area lights.
//!
//! Cook, Porter and Carpenter, "Distributed Ray Tracing" (SIGGRAPH 1984):
//! a light with an area casts a penumbra, and the direct light a point
//! receives is an integral over the light, estimated by shadow rays to
//! points on it. [`SoftShadows`] is chapter 1's [`Tracer`] with one step
//! replaced, [`Tracer::direct_light`]: point lights exactly as in chapter 1
//! ([`whitted::point_lights_radiance`]), then each rectangle light by one of
//! two estimators ([`Estimator`]) and one of two ways to choose its points
//! ([`LightSampling`], in [`light_sampler`]). Each light sample is a sample
//! dimension of its own: one per rectangle light at every shading point, so
//! a second bounce or a second light never reuses the first's numbers.

pub mod light_sampler;
mod options;

pub use light_sampler::{LightSample, LightSampler, LightSampling};
pub use options::SoftShadowFlags;

use common::light::RectangleLight;
use common::material::Material;
use common::math::{Vec2, Vec3A};
use common::render::{Progress, Render, RenderSettings};
use common::sampling::{Dimension, ShadowPattern};
use common::scene::Scene;
use whitted::{
    ShadingPoint, ShadowRay, TraceContext, Tracer, Whitted, point_light_radiance,
    point_lights_radiance,
};

// ANCHOR: estimator
/// How many light samples a visible point takes, and where their numbers
/// come from.
#[derive(Clone, Debug, PartialEq)]
pub enum Estimator {
    /// One light sample per camera sample, from a light dimension of the
    /// sampler (one per light and bounce), so stratified across the pixel's
    /// samples (Cook 1984): the default.
    CameraSample,
    /// `k²` shadow rays per visible point and light, one per cell of a
    /// `k × k` grid on the light, averaged (the 2005 project's 16), jittered
    /// per shadow test or once for the whole render.
    ShadowRays(ShadowPattern),
}
// ANCHOR_END: estimator

/// Chapter 2's tracer: Whitted's, with direct light from area lights.
#[derive(Clone, Debug, PartialEq)]
pub struct SoftShadows {
    /// How points on the lights are chosen.
    pub light_sampling: LightSampling,
    /// How many, and from which numbers.
    pub estimator: Estimator,
}

impl Default for SoftShadows {
    /// Adaptive light sampling (solid angle near a light, area far from
    /// it), one light sample per camera sample.
    fn default() -> Self {
        Self {
            light_sampling: LightSampling::Adaptive,
            estimator: Estimator::CameraSample,
        }
    }
}

// ANCHOR: soft_shadows_tracer
impl Tracer for SoftShadows {
    type Previous = Whitted;

    fn previous(&self) -> &Whitted {
        &Whitted
    }
    // ANCHOR_END: soft_shadows_tracer

    // ANCHOR: direct_light
    /// Point lights as in chapter 1, plus every rectangle light.
    fn direct_light(
        &self,
        point: &ShadingPoint,
        material: &Material,
        context: &mut TraceContext,
    ) -> Vec3A {
        let scene = context.scene;
        let albedo = material.albedo_at(&scene.textures, point.uv);
        // Most of this chapter's scenes have area lights only: no call then.
        let mut radiance = if scene.point_lights.is_empty() {
            Vec3A::ZERO
        } else {
            point_lights_radiance(point, material, albedo, context)
        };
        for light in &scene.rectangle_lights {
            radiance += self.rectangle_light(point, material, albedo, light, context);
        }
        radiance
    }
    // ANCHOR_END: direct_light
}

impl SoftShadows {
    // ANCHOR: rectangle_light
    /// Radiance reflected towards the viewer from one rectangle light.
    pub fn rectangle_light(
        &self,
        point: &ShadingPoint,
        material: &Material,
        albedo: Vec3A,
        light: &RectangleLight,
        context: &mut TraceContext,
    ) -> Vec3A {
        if light.is_point() {
            // The zero-size limit: a point emitting I₀ cos θ_light.
            let (normal, intensity) = (light.rectangle.normal, light.normal_intensity);
            let towards = |direction: Vec3A| intensity * direction.dot(normal).max(0.0);
            return point_light_radiance(
                point,
                material,
                albedo,
                light.rectangle.corner,
                towards,
                context,
            );
        }
        let sampler = LightSampler::new(light, self.light_sampling, point.geometry.point);
        let shade = |u: Vec2, context: &mut TraceContext| match &sampler {
            Some(sampler) => {
                light_sample_radiance(point, material, albedo, light.radiance, sampler, u, context)
            }
            // Behind the light, or in its plane: no light arrives.
            None => Vec3A::ZERO,
        };
        match &self.estimator {
            // The light's own dimension, drawn even where the point is not
            // lit, so that a path's dimensions come in the same order in
            // every sample of the pixel.
            Estimator::CameraSample => {
                let u = context.sampler.next_2d(Dimension::Light);
                shade(u, context)
            }
            Estimator::ShadowRays(_) if sampler.is_none() => Vec3A::ZERO,
            Estimator::ShadowRays(pattern) => {
                let mut sum = Vec3A::ZERO;
                for cell in 0..pattern.cells() {
                    let u = pattern.point(cell, context.sampler.tracer_rng());
                    sum += shade(u, context);
                }
                sum / pattern.cells() as f32
            }
        }
    }
    // ANCHOR_END: rectangle_light
}

// ANCHOR: light_sample_radiance
/// One light sample's estimate `f_r L cos θ / p_ω`, zero if the shadow ray
/// is blocked or the point faces away.
fn light_sample_radiance(
    point: &ShadingPoint,
    material: &Material,
    albedo: Vec3A,
    radiance: Vec3A,
    sampler: &LightSampler,
    u: Vec2,
    context: &mut TraceContext,
) -> Vec3A {
    let Some(sample) = sampler.sample(u) else {
        return Vec3A::ZERO;
    };
    let Some(shadow) = ShadowRay::towards(point, sample.point) else {
        return Vec3A::ZERO;
    };
    if !shadow.unblocked(context) {
        return Vec3A::ZERO;
    }
    shadow.brdf(point, material, albedo) * radiance * (shadow.cos_theta * sample.inverse_pdf)
}
// ANCHOR_END: light_sample_radiance

/// This chapter's binary, as the shared command line names it: its number,
/// its name, and its sampling defaults (`common::render::SamplingDefaults`).
pub const CHAPTER: common::cli::Chapter = common::cli::Chapter {
    number: 2,
    binary: "soft-shadows",
    defaults: common::render::SamplingDefaults::SOBOL_ADAPTIVE,
};

/// Renders `scene` with the default [`SoftShadows`].
pub fn render(scene: &Scene, settings: &RenderSettings, progress: Progress) -> Render {
    whitted::render_with(&SoftShadows::default(), scene, settings, progress)
}
