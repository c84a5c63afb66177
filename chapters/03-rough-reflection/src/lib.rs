//! Chapter 3: rough (glossy) reflection and refraction.
//!
//! Cook, Porter and Carpenter, "Distributed Ray Tracing" (SIGGRAPH 1984):
//! a rough surface reflects not along one mirror direction but over a lobe
//! of directions around it, and what it reflects is an integral over that
//! lobe, estimated by rays through it. [`RoughReflection`] is chapter 2's
//! tracer ([`SoftShadows`]) with two steps replaced, [`Tracer::reflected`]
//! and [`Tracer::refracted`]: a material with a finite `mirror_exponent`
//! (or `transmission_exponent`) `n` returns the radiance averaged over the
//! normalised Phong lobe `p_n(ω) = (n + 1) / (2π) max(0, ω · R)^n` around
//! the perfect direction `R` (or the refracted direction `T`); an infinite
//! exponent forwards to chapter 1's perfect ray, so every earlier scene
//! renders exactly as before.
//!
//! The weights of the two lobes (Fresnel at the perfect direction, and on
//! total internal reflection the transmitted share sent to the mirror
//! lobe) are the recursion's (`whitted`'s `recursion.rs`), taken before the
//! step is called; the step returns the lobe-averaged incident radiance.
//! Directions of a lobe that leave on the wrong side of the surface
//! contribute nothing: that energy is lost, not renormalised.
//!
//! The lobe's directions come from one of three estimators
//! ([`GlossEstimator`], `estimator.rs`), in one of two forms
//! ([`GlossRays`], `splitting.rs`).

#[cfg(test)]
mod chi_square_budget;
pub mod constrained_region;
mod estimator;
mod options;
pub mod phong_lobe;
mod splitting;

pub use estimator::{GlossEstimator, LobeSample, SampleLobe};
pub use options::RoughReflectionFlags;
pub use splitting::{GlossRays, split_bounce};

use common::material::Material;
use common::math::Vec3A;
use common::render::{Progress, Render, RenderSettings};
use common::sampling::{Dimension, stratified_2d};
use common::scene::Scene;
use soft_shadows::SoftShadows;
use whitted::{Bounce, Outer, ShadingPoint, TraceContext, Tracer};

/// Chapter 3's tracer: chapter 2's, with rough mirror and refracted rays.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RoughReflection {
    /// Chapter 2's tracer, whose steps this one keeps.
    pub soft_shadows: SoftShadows,
    /// How a lobe's directions are chosen and weighted.
    pub estimator: GlossEstimator,
    /// How many rays a rough hit traces.
    pub gloss_rays: GlossRays,
}

/// The side of the surface a lobe's directions must leave on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    /// The side the ray came from (the mirror lobe).
    Reflected,
    /// The far side (the refracted lobe).
    Transmitted,
}

// ANCHOR: rough_reflection_tracer
impl Tracer for RoughReflection {
    type Previous = SoftShadows;

    fn previous(&self) -> &SoftShadows {
        &self.soft_shadows
    }

    /// The mirror lobe; a perfect mirror as in chapter 1.
    fn reflected<T: Tracer>(
        &self,
        outer: Outer<T>,
        point: &ShadingPoint,
        material: &Material,
        mirror_direction: Vec3A,
        bounce: Bounce,
        context: &mut TraceContext,
    ) -> Vec3A {
        let exponent = material.mirror_exponent;
        if exponent.is_infinite() {
            return self.previous().reflected(
                outer,
                point,
                material,
                mirror_direction,
                bounce,
                context,
            );
        }
        let lobe = Lobe {
            axis: mirror_direction,
            exponent,
            side: Side::Reflected,
        };
        self.lobe_radiance(outer, point, &lobe, bounce, context)
    }

    /// The refracted lobe; a perfect refraction as in chapter 1.
    fn refracted<T: Tracer>(
        &self,
        outer: Outer<T>,
        point: &ShadingPoint,
        material: &Material,
        refracted_direction: Vec3A,
        bounce: Bounce,
        context: &mut TraceContext,
    ) -> Vec3A {
        let exponent = material.transmission_exponent;
        if exponent.is_infinite() {
            return self.previous().refracted(
                outer,
                point,
                material,
                refracted_direction,
                bounce,
                context,
            );
        }
        let lobe = Lobe {
            axis: refracted_direction,
            exponent,
            side: Side::Transmitted,
        };
        self.lobe_radiance(outer, point, &lobe, bounce, context)
    }
}
// ANCHOR_END: rough_reflection_tracer

/// A rough lobe at a shading point.
struct Lobe {
    /// The perfect direction, `R` or `T`.
    axis: Vec3A,
    /// Its exponent `n`, finite.
    exponent: f32,
    /// Where its directions must leave.
    side: Side,
}

impl RoughReflection {
    // ANCHOR: lobe_radiance
    /// The incident radiance averaged over `lobe`, estimated by this
    /// tracer's estimator in its form, for rays that will be `bounce` deep.
    fn lobe_radiance<T: Tracer>(
        &self,
        outer: Outer<T>,
        point: &ShadingPoint,
        lobe: &Lobe,
        bounce: Bounce,
        context: &mut TraceContext,
    ) -> Vec3A {
        let estimator = self.estimator;
        let strata_per_axis = match self.gloss_rays {
            // Cook's form: one ray, from this bounce's own gloss dimension.
            GlossRays::CameraSample => {
                let u = context.sampler.next_2d(Dimension::Gloss);
                let sample = estimator.sample(u, lobe.axis, lobe.exponent);
                return one_ray(outer, point, lobe, sample, estimator, bounce, context);
            }
            GlossRays::Split { strata_per_axis } => strata_per_axis,
        };
        let rays = strata_per_axis * strata_per_axis;
        let Some(children) = split_bounce(bounce, rays) else {
            // The ray tree's budget cannot pay for k² rays: one ray, from a
            // cell chosen at random, keeps the estimate unbiased.
            let rng = context.sampler.tracer_rng();
            let cell = rng.below(rays);
            let u = stratified_2d(cell, strata_per_axis, rng);
            let sample = estimator.sample(u, lobe.axis, lobe.exponent);
            return one_ray(outer, point, lobe, sample, estimator, bounce, context);
        };
        // The splitting form: k x k stratified directions, each traced.
        let (mut sum, mut weights) = (Vec3A::ZERO, 0.0);
        for (cell, child) in (0..rays).zip(children) {
            let u = stratified_2d(cell, strata_per_axis, context.sampler.tracer_rng());
            let sample = estimator.sample(u, lobe.axis, lobe.exponent);
            if sample.weight > 0.0 {
                sum += sample.weight * trace(outer, point, lobe, sample.direction, child, context);
                weights += sample.weight;
            }
        }
        if !estimator.self_normalised() {
            sum / rays as f32
        } else if weights > 0.0 {
            sum / weights
        } else {
            Vec3A::ZERO
        }
    }
    // ANCHOR_END: lobe_radiance
}

/// The estimate of one lobe sample: its weight times its radiance, or for
/// the self-normalised estimator the ratio `w L / w`, which is `L`; zero,
/// with no ray cast, where the weight is zero (for the ratio, `0 / 0`: a
/// `cos^n` that underflowed far from the axis).
fn one_ray<T: Tracer>(
    outer: Outer<T>,
    point: &ShadingPoint,
    lobe: &Lobe,
    sample: LobeSample,
    estimator: GlossEstimator,
    bounce: Bounce,
    context: &mut TraceContext,
) -> Vec3A {
    if sample.weight <= 0.0 {
        return Vec3A::ZERO;
    }
    let radiance = trace(outer, point, lobe, sample.direction, bounce, context);
    if estimator.self_normalised() {
        radiance
    } else {
        sample.weight * radiance
    }
}

// ANCHOR: trace
/// Radiance arriving at `point` from `direction`, traced through `outer`;
/// zero, with no ray cast, for a direction on the wrong side of the
/// surface: the lobe's energy there is lost.
fn trace<T: Tracer>(
    outer: Outer<T>,
    point: &ShadingPoint,
    lobe: &Lobe,
    direction: Vec3A,
    bounce: Bounce,
    context: &mut TraceContext,
) -> Vec3A {
    let height = direction.dot(point.normal);
    match lobe.side {
        Side::Reflected if height > 0.0 => context.rays.reflection += 1,
        Side::Transmitted if height < 0.0 => context.rays.refraction += 1,
        _ => return Vec3A::ZERO,
    }
    outer.radiance(&point.spawn_ray(direction), bounce, context)
}
// ANCHOR_END: trace

/// This chapter's binary, as the shared command line names it: its number,
/// its name, and its sampling defaults (`common::render::SamplingDefaults`).
pub const CHAPTER: common::cli::Chapter = common::cli::Chapter {
    number: 3,
    binary: "rough-reflection",
    defaults: common::render::SamplingDefaults::SOBOL_ADAPTIVE,
};

/// Renders `scene` with the default [`RoughReflection`]: importance
/// sampling of the lobe, one ray per camera sample.
pub fn render(scene: &Scene, settings: &RenderSettings, progress: Progress) -> Render {
    whitted::render_with(&RoughReflection::default(), scene, settings, progress)
}
