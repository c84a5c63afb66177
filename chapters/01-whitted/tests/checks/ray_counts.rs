//! The ray counts a render reports (its summary line and the README's
//! speed table use them), in scenes where every count is known exactly,
//! and the shading point's orientation.

use common::math::Vec3A;
use common::ray::Ray;
use common::render::{Progress, RayCounts};
use common::scene::Scene;
use std::path::Path;
use whitted::ShadingPoint;

fn scene_from(text: &str) -> Scene {
    Scene::parse(text, Path::new("inline.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// A 6x5 image at 4 spp looking straight down at a plane of `material`
/// (it fills the view), lit by `lights`.
fn counts(material: &str, lights: &str) -> RayCounts {
    let scene = scene_from(&format!(
        "background = 0.5\n[render]\nwidth = 6\nheight = 5\nspp = 4\nmax_depth = 3\n\
         [camera]\neye = [0, 1, 0]\nlook_at = [0, 0, 0]\nup = [0, 0, 1]\nfov = 30\n\
         [materials.m]\n{material}\n\
         [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"m\"\n{lights}"
    ));
    whitted::render(&scene, &scene.settings, Progress::Quiet).rays
}

const CAMERA_RAYS: u64 = 6 * 5 * 4;

/// A diffuse floor under two point lights: one camera ray per sample and
/// one shadow ray per light per hit; no reflection, no refraction.
#[test]
fn shadow_rays_are_one_per_light_per_hit() {
    let lights = "[[point_lights]]\nposition = [0, 2, 0]\nintensity = 1\n\
                  [[point_lights]]\nposition = [1, 3, 1]\nintensity = 2\n";
    let rays = counts("albedo = 0.5", lights);
    assert_eq!(
        rays,
        RayCounts {
            camera: CAMERA_RAYS,
            shadow: 2 * CAMERA_RAYS,
            reflection: 0,
            refraction: 0,
        }
    );
}

/// A black mirror: each camera ray gives one reflected ray, which escapes.
#[test]
fn a_mirror_casts_one_reflected_ray_per_hit() {
    let rays = counts("albedo = 0\nmirror = 0.5", "");
    assert_eq!(
        rays,
        RayCounts {
            camera: CAMERA_RAYS,
            shadow: 0,
            reflection: CAMERA_RAYS,
            refraction: 0,
        }
    );
}

/// Clear glass with constant coefficients and no mirror share: each camera
/// ray gives one refracted ray, which escapes below the plane.
#[test]
fn glass_casts_one_refracted_ray_per_hit() {
    let rays = counts("albedo = 0\ntransmission = 1\nior = 1.5", "");
    assert_eq!(
        rays,
        RayCounts {
            camera: CAMERA_RAYS,
            shadow: 0,
            reflection: 0,
            refraction: CAMERA_RAYS,
        }
    );
}

/// `ShadingPoint::new` turns the normal towards the ray and records which
/// side the ray came from: from outside a sphere it is entering and the
/// normal is the outward one; from inside it is leaving and the normal
/// points inwards, against the outward normal, towards the ray.
#[test]
fn the_shading_normal_faces_the_ray() {
    let scene = scene_from(
        "[camera]\neye = [0, 0, -5]\nlook_at = [0, 0, 0]\nfov = 30\n[materials.m]\nalbedo = 1\n\
         [[spheres]]\ncenter = [0, 0, 0]\nradius = 1\nmaterial = \"m\"\n",
    );
    let outside = Ray::new(Vec3A::new(0.0, 0.0, -3.0), Vec3A::Z);
    let hit = scene.intersect(&outside).expect("hits the sphere");
    let point = ShadingPoint::new(&outside, &hit);
    assert!(point.entering);
    assert!((point.normal - Vec3A::NEG_Z).abs().max_element() < 1e-6);
    assert_eq!(point.normal, hit.geometry.normal);
    assert_eq!(point.to_viewer, -outside.direction);
    assert_eq!(point.incident, outside.direction);

    let inside = Ray::new(Vec3A::ZERO, Vec3A::Z);
    let hit = scene
        .intersect(&inside)
        .expect("hits the sphere from inside");
    let point = ShadingPoint::new(&inside, &hit);
    assert!(!point.entering);
    assert!((point.normal - Vec3A::NEG_Z).abs().max_element() < 1e-6);
    assert_eq!(point.normal, -hit.geometry.normal);
}
