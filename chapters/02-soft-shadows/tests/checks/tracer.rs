//! Chapter 2's tracer as a whole: it leaves point-light scenes exactly as
//! chapter 1 renders them, its zero-size light is the cosine-weighted point
//! light it must be, and through the full `direct_light` step every
//! estimator converges to Lambert's formula.

use crate::support::lambert_irradiance;
use common::math::Vec3A;
use common::ray::Ray;
use common::render::{Progress, RenderSettings};
use common::sampling::{PixelSampler, SamplerKind, ShadowJitter, ShadowPattern};
use common::scene::Scene;
use soft_shadows::{Estimator, LightSampling, SoftShadows};
use std::path::Path;
use whitted::{RayTreeLimits, ShadingPoint, TraceContext, Tracer, Whitted, trace_one_ray};

fn scene_from(text: &str) -> Scene {
    Scene::parse(text, Path::new("inline.toml")).unwrap_or_else(|e| panic!("{e}"))
}

fn scene_file(name: &str) -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name);
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A white diffuse floor (albedo 1, so radiance = E / π) lit by the
/// light tables `lights` (TOML).
fn floor_lit_by(lights: &str) -> Scene {
    scene_from(&format!(
        "[camera]\neye = [0, 1, -5]\nlook_at = [0, 0, 0]\nfov = 40\n\
         [materials.white]\nalbedo = 1\n\
         [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"white\"\n\
         {lights}\n"
    ))
}

/// The floor under one rectangle light, whose fields are `light`.
fn floor_under(light: &str) -> Scene {
    floor_lit_by(&format!("[[rectangle_lights]]\n{light}"))
}

/// `direct_light` at the floor point below `(x, z)`, seen from just above
/// (below the lights), for the sampler's current camera sample.
fn direct_light_at(
    tracer: &impl Tracer,
    scene: &Scene,
    x: f32,
    z: f32,
    sampler: &mut PixelSampler,
) -> Vec3A {
    let ray = Ray::new(Vec3A::new(x, 1.0, z), Vec3A::NEG_Y);
    let hit = scene.intersect(&ray).expect("the floor");
    let point = ShadingPoint::new(&ray, &hit);
    let mut rays = Default::default();
    let mut context = TraceContext::new(scene, RayTreeLimits::new(0), sampler, &mut rays);
    tracer.direct_light(&point, scene.material(hit.material), &mut context)
}

/// A sampler of `spp` stratified samples, at the first pixel.
fn stratified_sampler(spp: u32, seed: u64) -> PixelSampler {
    let mut sampler = PixelSampler::new(SamplerKind::Stratified, spp, seed);
    sampler.start_pixel(0, 0);
    sampler
}

#[test]
fn a_point_light_scene_renders_exactly_as_in_chapter_1() {
    let scene = scene_file("whitted.toml");
    let settings = RenderSettings {
        width: 64,
        height: 48,
        spp: 4,
        seed: 1,
        ..scene.settings
    };
    let chapter_1 = whitted::render(&scene, &settings, Progress::Quiet);
    let chapter_2 = soft_shadows::render(&scene, &settings, Progress::Quiet);
    assert_eq!(chapter_1.film, chapter_2.film);
    assert_eq!(
        chapter_1.rays, chapter_2.rays,
        "one shadow ray per point light"
    );
}

/// A zero-size light of normal intensity I₀ is, at every point, chapter
/// 1's point light of intensity I₀ cos θ_light: exactly the same radiance.
#[test]
fn a_zero_size_light_is_a_cosine_weighted_point_light() {
    let zero_size = floor_under(
        "corner = [0.3, 2, 0.1]\nedge_u = [0, 0, 0]\nedge_v = [0, 0, 0]\n\
         normal = [0.6, -0.8, 0]\nintensity = 7",
    );
    let normal = Vec3A::new(0.6, -0.8, 0.0);
    let mut sampler = stratified_sampler(1, 0);
    for (x, z) in [(0.0, 0.0), (2.0, -1.0), (-3.0, 0.5), (5.0, 5.0)] {
        let to_point = (Vec3A::new(x, 0.0, z) - Vec3A::new(0.3, 2.0, 0.1)).normalize();
        // Chapter 1's point light, of the intensity the zero-size light
        // sends towards this point (`{:?}` prints an f32 that parses back
        // to the same f32).
        let intensity = 7.0 * to_point.dot(normal).max(0.0);
        let point_light = floor_lit_by(&format!(
            "[[point_lights]]\nposition = [0.3, 2, 0.1]\nintensity = {intensity:?}"
        ));
        assert_eq!(
            point_light.point_lights[0].intensity,
            Vec3A::splat(intensity)
        );
        sampler.start_sample(0);
        let ours = direct_light_at(&SoftShadows::default(), &zero_size, x, z, &mut sampler);
        let whitted = direct_light_at(&Whitted, &point_light, x, z, &mut sampler);
        assert_eq!(ours, whitted, "at ({x}, {z})");
        assert!(ours.is_finite());
    }
}

/// A shrinking light of fixed intensity converges to the zero-size one:
/// a 1 mm light's render is within 0.1% of the zero-size light's.
#[test]
fn a_tiny_light_renders_like_the_zero_size_light() {
    let render = |light: &str| {
        let scene = floor_under(light);
        let settings = RenderSettings {
            width: 32,
            height: 24,
            spp: 4,
            seed: 3,
            ..scene.settings
        };
        soft_shadows::render(&scene, &settings, Progress::Quiet).film
    };
    let point = render(
        "corner = [0, 2, 0]\nedge_u = [0, 0, 0]\nedge_v = [0, 0, 0]\nnormal = [0, -1, 0]\nintensity = 7",
    );
    let tiny = render(
        "corner = [-5e-4, 2, -5e-4]\nedge_u = [1e-3, 0, 0]\nedge_v = [0, 0, 1e-3]\nintensity = 7",
    );
    for (a, b) in point.pixels.iter().zip(&tiny.pixels) {
        assert!(a.is_finite() && b.is_finite());
        assert!(
            (*a - *b).abs().max_element() <= 1e-3 * a.max_element() + 1e-7,
            "{a} vs {b}"
        );
    }
}

/// Through the whole `direct_light` step, each estimator and strategy
/// averages to Lambert's irradiance over π at a few floor points, within
/// 1% (4096 light samples each; the statistics are in irradiance.rs).
#[test]
fn every_estimator_converges_to_the_closed_form() {
    let scene =
        floor_under("corner = [-1, 2, -0.5]\nedge_u = [2, 0, 0]\nedge_v = [0, 0, 1]\nradiance = 3");
    let light = scene.rectangle_lights[0];
    // Each estimator with its tolerance. The constant jitter's estimate is
    // the same at every call: a fixed 16-point quadrature, accurate here to
    // about 1%, so it gets 3%; the others average 4096 fresh samples.
    let estimators = [
        (Estimator::CameraSample, 0.01),
        (
            Estimator::ShadowRays(ShadowPattern::new(ShadowJitter::RandomJitter, 4, 1)),
            0.01,
        ),
        (
            Estimator::ShadowRays(ShadowPattern::new(ShadowJitter::ConstantJitter, 4, 1)),
            0.03,
        ),
    ];
    for light_sampling in LightSampling::ALL {
        for (estimator, limit) in estimators.clone() {
            let tracer = SoftShadows {
                light_sampling,
                estimator: estimator.clone(),
            };
            for (x, z) in [(0.0, 0.0), (1.5, 0.3), (-2.5, -2.0)] {
                let exact = lambert_irradiance(&light, Vec3A::new(x, 0.0, z), Vec3A::Y)
                    / std::f64::consts::PI;
                let spp = 64 * 64;
                let mut sampler = stratified_sampler(spp, 5);
                let mut sum = 0.0f64;
                for index in 0..spp {
                    sampler.start_sample(index);
                    sum += direct_light_at(&tracer, &scene, x, z, &mut sampler).x as f64;
                }
                let mean = sum / spp as f64;
                assert!(
                    (mean / exact - 1.0).abs() < limit,
                    "{light_sampling:?} {estimator:?} at ({x}, {z}): {mean} vs {exact}"
                );
            }
        }
    }
}

/// Camera rays see a light's radiance from its front and black from
/// behind; shadow rays pass through lights.
#[test]
fn lights_are_seen_from_the_front_only_and_cast_no_shadow() {
    let scene = floor_under(
        "corner = [-1, 2, -1]\nedge_u = [2, 0, 0]\nedge_v = [0, 0, 2]\nradiance = [1, 2, 3]",
    );
    let from_below = Ray::new(Vec3A::new(0.2, 1.0, 0.3), Vec3A::Y);
    assert_eq!(
        trace_one_ray(&Whitted, &scene, &from_below, 2).0,
        Vec3A::new(1.0, 2.0, 3.0)
    );
    let from_above = Ray::new(Vec3A::new(0.2, 3.0, 0.3), Vec3A::NEG_Y);
    assert_eq!(
        trace_one_ray(&Whitted, &scene, &from_above, 2).0,
        Vec3A::ZERO
    );
    let through = Ray::new(Vec3A::new(0.2, 3.0, 0.3), Vec3A::NEG_Y);
    assert!(!scene.occluded(&through, 2.5), "the light is no occluder");
}
