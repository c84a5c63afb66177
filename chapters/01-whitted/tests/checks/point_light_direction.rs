//! `point_light_radiance` asks a light whose intensity depends on
//! direction (chapter 2's zero-size rectangle light) for its intensity
//! along the direction from the light to the shading point, not the
//! reverse: a spotlight aimed straight down lights the floor below it, and
//! the same light aimed straight up does not. Chapter 1's own lights are
//! isotropic, so no render of chapter 1 can see the direction (cargo-mutants
//! found that dropping its sign went unnoticed).

use common::math::{Vec2, Vec3A};
use common::ray::Ray;
use common::render::RayCounts;
use common::sampling::{PixelSampler, SamplerKind};
use common::scene::Scene;
use std::path::Path;
use whitted::{RayTreeLimits, ShadingPoint, TraceContext, point_light_radiance};

/// The radiance the floor point below a light 2 m up reflects towards the
/// camera, for a light whose intensity is 1 along `aim` (within 30°) and
/// zero elsewhere.
fn floor_radiance_under_a_light_aimed(aim: Vec3A) -> Vec3A {
    let scene = Scene::parse(
        "[camera]\neye = [0, 1, 0.5]\nlook_at = [0, 0, 0]\nfov = 30\n\
         [materials.floor]\nalbedo = 1\n\
         [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"floor\"\n",
        Path::new("inline.toml"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let ray = Ray::new(
        Vec3A::new(0.0, 1.0, 0.5),
        Vec3A::new(0.0, -1.0, -0.5).normalize(),
    );
    let hit = scene.intersect(&ray).expect("the ray hits the floor");
    let point = ShadingPoint::new(&ray, &hit);
    let material = scene.material(hit.material);
    let albedo = material.albedo_at(&scene.textures, Vec2::ZERO);
    let mut sampler = PixelSampler::new(SamplerKind::Independent, 1, 1);
    sampler.start_pixel(0, 0);
    sampler.start_sample(0);
    let mut rays = RayCounts::default();
    let mut context = TraceContext::new(&scene, RayTreeLimits::new(4), &mut sampler, &mut rays);
    let spot = |direction: Vec3A| {
        if direction.dot(aim) > 0.866 {
            Vec3A::ONE
        } else {
            Vec3A::ZERO
        }
    };
    let light = hit.geometry.point + Vec3A::new(0.0, 2.0, 0.0);
    point_light_radiance(&point, material, albedo, light, spot, &mut context)
}

#[test]
fn a_light_is_asked_for_its_intensity_towards_the_point() {
    let down = floor_radiance_under_a_light_aimed(Vec3A::NEG_Y);
    let up = floor_radiance_under_a_light_aimed(Vec3A::Y);
    // Lambertian floor of albedo 1, I = 1 from 2 m straight above: 1/(4π).
    let expected = 1.0 / (4.0 * std::f32::consts::PI);
    assert!(
        (down - Vec3A::splat(expected)).abs().max_element() < 1e-4,
        "{down}"
    );
    assert_eq!(up, Vec3A::ZERO);
}
