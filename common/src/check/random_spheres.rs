//! Random sphere scenes and rays for measuring the hierarchy (the
//! "Acceleration" appendix): `cargo bench -p common --bench acceleration`
//! and the `acceleration` tool time rays through them.

use crate::material::MaterialId;
use crate::math::Vec3A;
use crate::ray::Ray;
use crate::sampling::PixelRng;
use crate::scene::{Acceleration, Primitive, Scene};
use crate::shapes::Sphere;
use std::path::Path;

/// `count` spheres at random in the cube `[-1, 1]³`, filling a tenth of its
/// volume whatever their number (so the radius shrinks as the count grows,
/// and a ray meets a similar scene at every count), with the hierarchy or
/// the loops as `acceleration` asks.
pub fn random_spheres(count: usize, seed: u64, acceleration: Acceleration) -> Scene {
    let source = "[camera]\neye = [0, 0, -4]\nlook_at = [0, 0, 0]\nfov = 40\n\
                  [materials.grey]\nalbedo = 0.5\n";
    let mut scene =
        Scene::parse(source, Path::new("random-spheres.toml")).expect("the base scene is valid");
    // count · 4/3 π r³ = 0.1 · 8
    let radius = (0.6 / (std::f32::consts::PI * count.max(1) as f32)).cbrt();
    let mut rng = PixelRng::for_pixel(seed, 0, 0);
    let mut coordinate = || 2.0 * rng.uniform() - 1.0;
    scene.spheres = (0..count)
        .map(|_| Primitive {
            shape: Sphere::new(Vec3A::new(coordinate(), coordinate(), coordinate()), radius),
            material: MaterialId(0),
        })
        .collect();
    scene.set_acceleration(acceleration);
    scene
}

/// `count` rays from random points 4 m from the centre towards random
/// points of the cube `[-1, 1]³`: most of them hit a sphere.
pub fn rays_into_cube(count: usize, seed: u64) -> Vec<Ray> {
    let mut rng = PixelRng::for_pixel(seed, 1, 0);
    let mut point = |half: f32| {
        Vec3A::new(
            half * (2.0 * rng.uniform() - 1.0),
            half * (2.0 * rng.uniform() - 1.0),
            half * (2.0 * rng.uniform() - 1.0),
        )
    };
    (0..count)
        .map(|_| {
            let origin = loop {
                let p = point(1.0);
                if p.length_squared() > 1e-4 && p.length_squared() <= 1.0 {
                    break 4.0 * p.normalize();
                }
            };
            let target = point(1.0);
            Ray::new(origin, (target - origin).normalize())
        })
        .collect()
}
