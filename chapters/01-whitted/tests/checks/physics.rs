//! Chapter 1 against independent truth: closed-form radiance, and
//! invariants any correct Whitted tracer must satisfy.

use common::math::{Vec2, Vec3A};
use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use std::f32::consts::PI;
use std::path::Path;

fn scene_from(text: &str) -> Scene {
    Scene::parse(text, Path::new("inline.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// A diffuse floor under a point light: each pixel's value must equal the
/// pixel average of `L = (ρ / π) I h / d³` (irradiance `I cos θ / d²` with
/// `cos θ = h / d`), computed here on a fine grid, independently of the
/// tracer.
#[test]
fn diffuse_plane_under_a_point_light_matches_the_closed_form() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/tests/diffuse_plane.toml");
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let settings = RenderSettings {
        spp: 64,
        ..scene.settings
    };
    let render = whitted::render(&scene, &settings, Progress::Quiet);
    let camera = scene.camera(settings.width, settings.height);
    let light = scene.point_lights[0];
    let (albedo, height) = (0.5, light.position.y);
    let exact = |film: Vec2| {
        let ray = camera.generate_ray(film);
        let t = -ray.origin.y / ray.direction.y;
        let d = (ray.at(t) - light.position).length();
        albedo / PI * light.intensity.x * height / (d * d * d)
    };
    let grid = 16;
    for y in 0..settings.height {
        for x in 0..settings.width {
            let mut sum = 0.0;
            for j in 0..grid {
                for i in 0..grid {
                    let offset = Vec2::new(
                        (i as f32 + 0.5) / grid as f32,
                        (j as f32 + 0.5) / grid as f32,
                    );
                    sum += exact(Vec2::new(x as f32, y as f32) + offset);
                }
            }
            let expected = sum / (grid * grid) as f32;
            let got = render.film.pixel(x, y).x;
            assert!(
                (got - expected).abs() <= 2e-3 * expected,
                "pixel ({x}, {y}): rendered {got}, closed form {expected}"
            );
        }
    }
    // The centre of the image sees the point right under the light.
    let centre = exact(Vec2::new(16.0, 16.0));
    assert!((centre - albedo / PI * light.intensity.x / (height * height)).abs() < 1e-5);
}

const GLASS_SCENE: &str = r#"
background = [0.3, 0.5, 0.9]
[render]
width = 40
height = 30
spp = 4
[camera]
eye = [0.0, 1.0, -4.0]
look_at = [0.0, 0.5, 0.0]
fov = 45
[materials.floor]
ambient = 0.2
[materials.glass]
transmission = 1.0
ior = IOR
[[planes]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "floor"
"#;

const SPHERE: &str = r#"
[[spheres]]
center = [0.0, 0.8, 0.0]
radius = 0.7
material = "glass"
"#;

/// Glass of index 1 with full transmission bends nothing and reflects
/// nothing: the image is the same as without the sphere. (There is no light
/// source, only ambient floor and background, because Whitted's shadow rays
/// treat glass as opaque.) Glass of index 1.5 must change it, or the
/// comparison proves nothing.
#[test]
fn index_one_glass_is_invisible() {
    let count_differing = |ior: &str| {
        let with_sphere = scene_from(&format!("{}{SPHERE}", GLASS_SCENE.replace("IOR", ior)));
        let mut without = with_sphere.clone();
        without.spheres.clear();
        let settings = with_sphere.settings;
        let a = whitted::render(&with_sphere, &settings, Progress::Quiet).film;
        let b = whitted::render(&without, &settings, Progress::Quiet).film;
        a.pixels
            .iter()
            .zip(&b.pixels)
            .filter(|(pa, pb)| (**pa - **pb).abs().max_element() > 1e-4)
            .count()
    };
    assert_eq!(count_differing("1.0"), 0);
    assert!(count_differing("1.5") > 50);
}

/// Rays leaving glass through a flat interface, at every angle: below the
/// critical angle they refract out, above it they are totally reflected
/// back down. Either way they end in a uniform background, so when the
/// weights of the two rays sum to one (constant coefficients 0.2 + 0.8, or
/// Fresnel's R + T = 1) the radiance is the background's at every angle,
/// just below and just above the critical angle included.
#[test]
fn total_internal_reflection_keeps_the_energy() {
    use common::ray::Ray;
    use whitted::{Whitted, trace_one_ray};
    for material in [
        "mirror = 0.2\ntransmission = 0.8",
        "transmission = 1.0\nfresnel = true",
    ] {
        let scene = scene_from(&format!(
            "background = 0.5\n[camera]\neye = [0, 1, 0]\nlook_at = [0, 0, 1]\nfov = 40\n\
             [materials.glass]\nior = 1.5\n{material}\n\
             [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"glass\"\n"
        ));
        let critical = (1.0f32 / 1.5).asin().to_degrees();
        let mut angles: Vec<f32> = (0..90).map(|a| a as f32).collect();
        angles.extend([critical - 0.01, critical, critical + 0.01, 89.99]);
        for angle in angles {
            let (sin, cos) = angle.to_radians().sin_cos();
            let ray = Ray::new(Vec3A::new(0.0, -1.0, 0.0), Vec3A::new(sin, cos, 0.0));
            let (radiance, _) = trace_one_ray(&Whitted, &scene, &ray, 4);
            assert!(
                (radiance - Vec3A::splat(0.5)).abs().max_element() < 1e-5,
                "{material:?} at {angle} degrees: {radiance:?}"
            );
        }
    }
}

/// A mirror facing the camera shows what is behind the camera; with a
/// constant mirror coefficient k the radiance is k times the background.
#[test]
fn a_mirror_scales_what_it_reflects() {
    let scene = scene_from(
        r#"
background = [0.2, 0.4, 0.8]
[render]
width = 8
height = 8
spp = 1
[camera]
eye = [0.0, 0.0, -2.0]
look_at = [0.0, 0.0, 0.0]
fov = 20
[materials.mirror]
mirror = 0.5
[[rectangles]]
corner = [-5.0, -5.0, 0.0]
edge_u = [10.0, 0.0, 0.0]
edge_v = [0.0, 10.0, 0.0]
material = "mirror"
"#,
    );
    let film = whitted::render(&scene, &scene.settings, Progress::Quiet).film;
    for pixel in &film.pixels {
        assert!(
            (*pixel - Vec3A::new(0.1, 0.2, 0.4)).abs().max_element() < 1e-6,
            "{pixel:?}"
        );
    }
}
