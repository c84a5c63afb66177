//! Chapter 1's shadow rays in the places where rounding decides: a surface
//! through the light point (near the origin and 30 km from it), a light a
//! millimetre above a floor far from the origin, a light inside a small
//! sphere far away, and a light below the floor it would light.

use common::math::Vec2;
use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use std::path::Path;

fn scene_from(text: &str) -> Scene {
    Scene::parse(text, Path::new("inline.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// A diffuse sphere over a floor, lit by a point light that lies in the
/// floor's plane, everything moved `offset` metres along x and z.
fn sphere_with_a_light_in_the_floor(offset: f32) -> Scene {
    let text = format!(
        r#"
background = 0
[render]
width = 48
height = 36
spp = 4
[camera]
eye = [{x0}, 1.5, {z4}]
look_at = [{x0}, 0.5, {z0}]
fov = 40
[materials.white]
albedo = 0.8
[[spheres]]
center = [{x0}, 0.6, {z0}]
radius = 0.5
material = "white"
[[planes]]
point = [{x0}, 0.0, {z0}]
normal = [0.0, 1.0, 0.0]
material = "white"
[[point_lights]]
position = [{xl}, 0.0, {zl}]
intensity = 10
"#,
        x0 = offset,
        z0 = offset,
        z4 = offset - 4.0,
        xl = offset + 1.7,
        zl = offset - 1.3,
    );
    scene_from(&text)
}

/// The number of pixels of the sphere-over-a-floor scene at `offset` that
/// the floor darkens, and the number the light reaches without the floor.
fn pixels_darkened_by_the_floor(offset: f32) -> (usize, usize) {
    let with_floor = sphere_with_a_light_in_the_floor(offset);
    let mut without_floor = with_floor.clone();
    without_floor.planes.clear();
    let settings = with_floor.settings;
    let a = whitted::render(&with_floor, &settings, Progress::Quiet).film;
    let b = whitted::render(&without_floor, &settings, Progress::Quiet).film;
    let lit = b.pixels.iter().filter(|p| p.x > 0.01).count();
    let speckles = a
        .pixels
        .iter()
        .zip(&b.pixels)
        .filter(|(pa, pb)| (**pa - **pb).abs().max_element() > 1e-6 * pb.max_element())
        .count();
    (speckles, lit)
}

/// A diffuse sphere lit by a point light that lies in the floor's plane.
/// The floor cannot block any of the sphere's light (every segment from the
/// sphere to the light ends on the floor and crosses it nowhere else), and
/// the floor itself is lit at a cosine of zero, so the image with the floor
/// must equal the image without it, pixel for pixel. Before shadow rays
/// stopped short of the light, a few percent of them ended "on" the floor
/// by rounding and left dark speckles on the sphere.
#[test]
fn a_floor_through_the_point_light_blocks_nothing() {
    let (speckles, lit) = pixels_darkened_by_the_floor(0.0);
    assert!(
        lit > 40,
        "the light must reach the sphere: {lit} lit pixels"
    );
    assert_eq!(
        speckles, 0,
        "pixels darkened by the floor the light lies in"
    );
}

/// The same 30 km from the origin, where the floor's hit points carry
/// rounding of millimetres: the occlusion test's margin grows with the
/// light point's coordinates, and must be taken off the ray's length, not
/// added to it (which lets the ray reach the floor the light lies in).
#[test]
fn a_floor_through_the_point_light_blocks_nothing_far_from_the_origin() {
    let (speckles, lit) = pixels_darkened_by_the_floor(3e4);
    assert!(
        lit > 40,
        "the light must reach the sphere: {lit} lit pixels"
    );
    assert_eq!(
        speckles, 0,
        "pixels darkened by the floor the light lies in"
    );
}

/// A point light 1 mm above a floor at `y = 100`. The push of the shadow
/// ray's origin off the floor is about 1e-4 there, a tenth of the height:
/// measured from the pushed origin, `r²` came out 20% too small. Measured
/// from the surface point, each pixel matches the closed form
/// `L = (ρ / π) I h / d³` averaged over the pixel on a fine grid.
#[test]
fn a_light_just_above_a_far_floor_matches_the_closed_form() {
    let scene = scene_from(
        r#"
background = 0
[render]
width = 12
height = 12
spp = 64
[camera]
eye = [0.0, 100.02, -0.01]
look_at = [0.0, 100.0, 0.0]
fov = 4
[materials.floor]
albedo = 0.5
[[planes]]
point = [0.0, 100.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "floor"
[[point_lights]]
position = [0.0, 100.001, 0.0]
intensity = 1e-6
"#,
    );
    let settings = scene.settings;
    let render = whitted::render(&scene, &settings, Progress::Quiet);
    let camera = scene.camera(settings.width, settings.height);
    let light = scene.point_lights[0];
    let floor_y = 100.0f64;
    let height = light.position.y as f64 - floor_y;
    let albedo = 0.5f64;
    // In f64 from the camera ray: the floor point and its distance.
    let exact = |film: Vec2| {
        let ray = camera.generate_ray(film);
        let (origin, direction) = (ray.origin.as_dvec3(), ray.direction.as_dvec3());
        let t = (floor_y - origin.y) / direction.y;
        let d = (origin + t * direction - light.position.as_dvec3()).length();
        albedo / std::f64::consts::PI * light.intensity.x as f64 * height / (d * d * d)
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
            let expected = sum / (grid * grid) as f64;
            let got = render.film.pixel(x, y).x as f64;
            assert!(
                (got - expected).abs() <= 5e-3 * expected,
                "pixel ({x}, {y}): rendered {got}, closed form {expected}"
            );
        }
    }
}

/// A point light at the centre of a sphere of radius 0.05 centred 2000
/// units from the origin, seen from the centre: the inside is lit at normal
/// incidence from distance `r`, so every pixel is `(ρ / π) I / r²`. The
/// origin push there is about 2e-4, 0.4% of the radius, and measuring from
/// it biased the result by 1.1%; what remains is the rounding of the hit
/// point's coordinates near 2000 (0.16% at worst).
#[test]
fn a_light_inside_a_far_small_sphere_matches_the_closed_form() {
    let scene = scene_from(
        r#"
background = 0
[render]
width = 8
height = 8
spp = 4
[camera]
eye = [2000.0, 0.0, 0.0]
look_at = [2001.0, 0.0, 0.0]
fov = 60
[materials.white]
albedo = 0.5
[[spheres]]
center = [2000.0, 0.0, 0.0]
radius = 0.05
material = "white"
[[point_lights]]
position = [2000.0, 0.0, 0.0]
intensity = 3.0
"#,
    );
    let film = whitted::render(&scene, &scene.settings, Progress::Quiet).film;
    let expected = 0.5 / std::f32::consts::PI * 3.0 / (0.05 * 0.05);
    for (index, pixel) in film.pixels.iter().enumerate() {
        assert!(
            (pixel.x - expected).abs() <= 3e-3 * expected,
            "pixel {index}: rendered {}, closed form {expected}",
            pixel.x
        );
    }
}

/// A floor lit by a point light below it receives nothing: its upper side
/// faces away from the light, and nothing but the floor is there to block
/// the light, so only the "light behind the surface" test can make it
/// black. (A tracer that let light through from behind would light it
/// exactly as the light mirrored above it would.)
#[test]
fn a_light_below_the_floor_leaves_it_black() {
    let text = |light_y: f32| {
        format!(
            "background = 0\n[render]\nwidth = 8\nheight = 8\nspp = 1\n\
             [camera]\neye = [0, 2, -2]\nlook_at = [0, 0, 0]\nfov = 30\n\
             [materials.floor]\nalbedo = 0.5\n\
             [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"floor\"\n\
             [[point_lights]]\nposition = [0, {light_y}, 0]\nintensity = 5\n"
        )
    };
    let render = |light_y: f32| {
        let scene = scene_from(&text(light_y));
        let settings: RenderSettings = scene.settings;
        whitted::render(&scene, &settings, Progress::Quiet).film
    };
    let above = render(1.0);
    assert!(above.pixels.iter().all(|p| p.x > 0.0), "lit from above");
    let below = render(-1.0);
    assert!(
        below.pixels.iter().all(|p| p.x == 0.0),
        "a floor lit from below must be black: {:?}",
        below.pixels.iter().map(|p| p.x).fold(0.0, f32::max)
    );
}
