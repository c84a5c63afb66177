//! The Whitted recursion, written once for every chapter (chapter 1).
//!
//! Turner Whitted, "An Improved Illumination Model for Shaded Display"
//! (CACM 23(6), 1980): the radiance along a ray is what the surface it hits
//! emits, plus the light it reflects straight from the light sources, plus
//! what arrives along the mirror and the refracted directions, each traced
//! recursively. [`Outer::radiance`] is that sentence; the four steps it
//! calls are the outermost tracer's ([`crate::Tracer`]).

use crate::context::TraceContext;
use crate::{Bounce, ShadingPoint, Tracer};
use common::material::{FresnelModel, Material};
use common::math::Vec3A;
use common::optics::{fresnel_dielectric, reflect, refract};
use common::ray::Ray;

/// How much of the mirror and of the refracted ray a hit sees.
struct SpecularSplit {
    mirror: Vec3A,
    transmitted: Vec3A,
    refracted_direction: Option<Vec3A>,
}

/// Mirror and transmitted weights at `point`; on total internal reflection
/// the transmitted share goes to the mirror ray, as energy must.
fn specular_split(material: &Material, point: &ShadingPoint) -> SpecularSplit {
    if !material.has_transmission() {
        let mirror = match material.fresnel {
            FresnelModel::Constant => material.mirror,
            FresnelModel::Dielectric => Vec3A::splat(fresnel_dielectric(
                point.to_viewer.dot(point.normal),
                1.0 / material.ior,
            )),
        };
        return SpecularSplit {
            mirror,
            transmitted: Vec3A::ZERO,
            refracted_direction: None,
        };
    }
    // ANCHOR: specular_split
    // eta = n_incident / n_transmitted: entering goes from air into the material.
    let eta = if point.entering {
        1.0 / material.ior
    } else {
        material.ior
    };
    let refracted_direction = refract(point.incident, point.normal, eta);
    let (mirror, transmitted) = match (material.fresnel, refracted_direction) {
        (FresnelModel::Constant, Some(_)) => (material.mirror, material.transmission),
        (FresnelModel::Constant, None) => (material.mirror + material.transmission, Vec3A::ZERO),
        (FresnelModel::Dielectric, _) => {
            let reflectance = fresnel_dielectric(point.to_viewer.dot(point.normal), eta);
            (
                Vec3A::splat(reflectance),
                (1.0 - reflectance) * material.transmission,
            )
        }
    };
    // ANCHOR_END: specular_split
    SpecularSplit {
        mirror,
        transmitted,
        refracted_direction,
    }
}

// ANCHOR: outer
/// The outermost tracer of a render, through which every bounce re-enters
/// the recursion. Only [`crate::render_with`] (and the crate's test entry
/// [`crate::trace_one_ray`]) make one.
pub struct Outer<'a, T>(&'a T);

impl<T> Clone for Outer<'_, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for Outer<'_, T> {}
// ANCHOR_END: outer

impl<'a, T: Tracer> Outer<'a, T> {
    /// `tracer` as the outermost tracer of a render.
    pub(crate) fn new(tracer: &'a T) -> Self {
        Self(tracer)
    }

    // ANCHOR: radiance
    /// The recursion: radiance arriving along `ray`, a ray `bounce` deep.
    pub fn radiance(self, ray: &Ray, bounce: Bounce, context: &mut TraceContext) -> Vec3A {
        let Some(hit) = context.scene.intersect(ray) else {
            return context.scene.background;
        };
        let tracer = self.0;
        let material = context.scene.material(hit.material);
        let point = ShadingPoint::new(ray, &hit);
        // Emission is zero except on a light (chapter 2).
        let mut radiance = hit.emitted + material.ambient;
        if material.reflects_light_sources() {
            radiance += tracer.direct_light(&point, material, context);
        }
        let split = specular_split(material, &point);
        let limits = context.limits;
        let [mirror, refracted] = bounce.branches([split.mirror, split.transmitted], &limits);
        if let Some(next) = mirror {
            let mirror_direction = reflect(point.incident, point.normal);
            radiance += split.mirror
                * tracer.reflected(self, &point, material, mirror_direction, next, context);
        }
        if let (Some(next), Some(direction)) = (refracted, split.refracted_direction) {
            radiance += split.transmitted
                * tracer.refracted(self, &point, material, direction, next, context);
        }
        radiance
    }
    // ANCHOR_END: radiance
}
