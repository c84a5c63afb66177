//! A scene of spheres and planes alone takes a short path through
//! `Scene::intersect` and `Scene::occluded` (chapter 1): it must find what
//! the loops over every kind find, and a scene whose lists changed under
//! it must not go unnoticed.

use super::Primitive;
use crate::check::{random_spheres, rays_into_cube};
use crate::math::Vec3A;
use crate::ray::Ray;
use crate::scene::Acceleration;
use crate::shapes::{Plane, Rectangle};

/// A scene of spheres and planes alone takes the short path of
/// `Scene::intersect` and `Scene::occluded`; it must find what the loops
/// over every kind find, bit for bit, on rays that hit and miss 60 spheres
/// and a plane, for shadow rays of four lengths.
#[test]
fn spheres_and_planes_alone_find_what_the_loops_over_every_kind_find() {
    let mut short = random_spheres(60, 11, Acceleration::Linear);
    short.planes.push(Primitive {
        shape: Plane::new(Vec3A::new(0.0, -0.5, 0.0), Vec3A::Y),
        material: short.spheres[0].material,
    });
    short.set_acceleration(Acceleration::Linear);
    assert!(short.only_spheres_and_planes);
    let mut general = short.clone();
    general.only_spheres_and_planes = false;
    let rays = rays_into_cube(4000, 12);
    let mut hits = 0;
    for (i, ray) in rays.iter().enumerate() {
        let found = short.intersect(ray);
        assert_eq!(found, general.intersect(ray), "ray {i}");
        hits += found.is_some() as usize;
        let t_max = [0.5, 3.0, 4.5, f32::INFINITY][i % 4];
        assert_eq!(
            short.occluded(ray, t_max),
            general.occluded(ray, t_max),
            "ray {i}"
        );
    }
    assert!(
        hits > 2000 && hits < rays.len(),
        "{hits} of {} rays hit",
        rays.len()
    );
}

/// A shape added after the scene chose its path, without choosing again,
/// would be skipped by every ray: debug builds (the tests') say so.
#[cfg(debug_assertions)]
#[test]
#[should_panic(expected = "call it again after changing them")]
fn a_shape_added_without_choosing_the_path_again_is_caught() {
    let mut scene = random_spheres(3, 1, Acceleration::Linear);
    scene.rectangles.push(Primitive {
        shape: Rectangle::new(Vec3A::ZERO, Vec3A::X, Vec3A::Z),
        material: scene.spheres[0].material,
    });
    scene.intersect(&Ray::new(Vec3A::new(0.0, 1.0, 0.0), -Vec3A::Y));
}
