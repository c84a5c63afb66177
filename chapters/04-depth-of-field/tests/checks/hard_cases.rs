//! Hard cases of the lens: a zero aperture is chapter 1's pinhole to the
//! byte, with no lens dimension drawn; focus distances from a millimetre to
//! 10⁹ m, an aperture larger than the scene, an object between the lens
//! and the plane of focus and a 170° field of view give finite,
//! non-negative images that behave as the thin-lens formula says.

use common::camera::{ApertureShape, Lens, ScreenLens, ThinLens};
use common::math::Vec2;
use common::render::{Progress, Render, RenderSettings};
use common::scene::Scene;
use depth_of_field::thin_lens::thin_lens_ray;
use depth_of_field::{DepthOfField, LensOverride, LensSamples};
use std::path::Path;

fn scene(name: &str) -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name);
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn settings(scene: &Scene) -> RenderSettings {
    RenderSettings {
        width: 32,
        height: 24,
        spp: 16,
        seed: 3,
        ..scene.settings
    }
}

fn render(tracer: &DepthOfField, scene: &Scene) -> Render {
    whitted::render_with(tracer, scene, &settings(scene), Progress::Quiet)
}

fn thin(radius: f32, focus: f32) -> Option<Lens> {
    Some(Lens::Thin(ThinLens {
        aperture: ApertureShape::Disk,
        aperture_radius: radius,
        focus_distance: focus,
    }))
}

fn assert_finite(render: &Render, what: &str) {
    // The film repairs a non-finite sample, so the samples are checked too.
    assert!(render.repairs.none(), "{what}: {:?}", render.repairs);
    for pixel in &render.film.pixels {
        assert!(
            pixel.is_finite() && pixel.min_element() >= 0.0,
            "{what}: {pixel:?}"
        );
    }
}

#[test]
fn a_zero_aperture_is_the_pinhole_to_the_byte() {
    let mut scene = scene("rough-reflection.toml");
    let pinhole = rough_reflection::render(&scene, &settings(&scene), Progress::Quiet);
    for lens in [
        thin(0.0, 3.0),
        Some(Lens::Screen(ScreenLens {
            size_pixels: 0.0,
            focal_distance: 2.0,
        })),
    ] {
        scene.camera.lens = lens;
        assert_eq!(
            scene.required_chapter(),
            3,
            "a closed lens needs no chapter 4"
        );
        for lens_samples in [
            LensSamples::Sampler,
            LensSamples::Pattern { strata_per_axis: 4 },
        ] {
            let tracer = DepthOfField {
                lens_samples,
                ..DepthOfField::default()
            };
            let closed = render(&tracer, &scene);
            // The same bytes and rays: had a lens dimension been drawn, the
            // gloss and light samples after it would have moved.
            assert!(
                closed.film == pinhole.film && closed.rays == pinhole.rays,
                "{lens:?}"
            );
        }
    }
    // And --aperture-radius 0 over an open lens.
    scene.camera.lens = thin(0.2, 3.0);
    let tracer = DepthOfField {
        lens_override: LensOverride {
            aperture_radius: Some(0.0),
            ..LensOverride::default()
        },
        ..DepthOfField::default()
    };
    assert!(render(&tracer, &scene).film == pinhole.film);
    // An open lens does change the image, so the comparison can fail.
    assert!(render(&DepthOfField::default(), &scene).film != pinhole.film);
}

#[test]
fn extreme_focus_distances_and_apertures_stay_finite() {
    let mut scene = scene("depth-of-field.toml");
    for (radius, focus, what) in [
        (0.1, 1e-3, "focus 1 mm ahead"),
        (0.1, 1e9, "focus at 10⁹ m"),
        (50.0, 4.5, "aperture far larger than the scene"),
        (1e-7, 4.5, "aperture of 0.1 µm"),
    ] {
        scene.camera.lens = thin(radius, focus);
        assert_finite(&render(&DepthOfField::default(), &scene), what);
    }
}

#[test]
fn a_focus_at_a_great_distance_blurs_near_things_as_a_lens_focused_at_infinity() {
    // The rays of a film position are then parallel to its pinhole ray:
    // they meet at infinity.
    let camera = scene("depth-of-field.toml").camera(32, 24);
    let lens = ThinLens {
        aperture: ApertureShape::Disk,
        aperture_radius: 0.1,
        focus_distance: 1e9,
    };
    let film = Vec2::new(3.5, 20.25);
    let pinhole = camera.generate_ray(film).direction;
    for u in [Vec2::new(0.1, 0.2), Vec2::new(0.9, 0.6)] {
        let ray = thin_lens_ray(&camera, &lens, film, u);
        assert!(
            ray.direction.dot(pinhole) > 1.0 - 1e-6,
            "{:?}",
            ray.direction
        );
        assert!((ray.origin - camera.eye).length() > 0.0);
    }
}

#[test]
fn an_object_between_the_lens_and_the_plane_of_focus_blurs_and_keeps_its_light() {
    // A glowing sphere 0.5 m ahead, the plane of focus 10 m away: its
    // image spreads over a circle some 10 pixels wide (its brightest pixel
    // dims) but its total light stays.
    let text = "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nfov = 60\n\
                [materials.glow]\nambient = 1\n\
                [[spheres]]\ncenter = [0, 0, -0.5]\nradius = 0.01\nmaterial = \"glow\"\n";
    let mut scene = Scene::parse(text, Path::new("near.toml")).unwrap_or_else(|e| panic!("{e}"));
    let settings = RenderSettings {
        width: 64,
        height: 64,
        spp: 256,
        ..RenderSettings::default()
    };
    let sharp = whitted::render(&scene, &settings, Progress::Quiet).film;
    scene.camera.lens = thin(0.05, 10.0);
    let blurred =
        whitted::render_with(&DepthOfField::default(), &scene, &settings, Progress::Quiet).film;
    let total = |film: &common::film::Film| film.pixels.iter().map(|p| p.x as f64).sum::<f64>();
    let peak = |film: &common::film::Film| film.pixels.iter().map(|p| p.x).fold(0.0, f32::max);
    assert!(
        peak(&blurred) < 0.2 * peak(&sharp),
        "{} {}",
        peak(&blurred),
        peak(&sharp)
    );
    let (a, b) = (total(&sharp), total(&blurred));
    assert!(
        (a - b).abs() < 0.05 * a,
        "total light {a} sharp, {b} blurred"
    );
}

#[test]
fn a_wide_field_of_view_keeps_every_ray_through_its_focus_point() {
    let text = "[camera]\neye = [1, 2, 3]\nlook_at = [1, 2, 0]\nfov = 170\n\
                focus_distance = 2\naperture_radius = 0.3\n";
    let scene = Scene::parse(text, Path::new("wide.toml")).unwrap_or_else(|e| panic!("{e}"));
    let Some(Lens::Thin(lens)) = scene.camera.lens else {
        panic!("a thin lens")
    };
    let camera = scene.camera(200, 100);
    for film in [
        Vec2::ZERO,
        Vec2::new(200.0, 100.0),
        Vec2::new(0.0, 50.0),
        Vec2::new(100.0, 50.0),
    ] {
        let pinhole = camera.generate_ray(film);
        // The plane of focus lies 2 m along the view axis, at the corners too.
        let target = pinhole.at(2.0 / pinhole.direction.dot(camera.forward));
        assert!((target - camera.eye).dot(camera.forward) - 2.0 < 1e-4);
        for u in [Vec2::new(0.0, 0.0), Vec2::new(0.99, 0.5)] {
            let ray = thin_lens_ray(&camera, &lens, film, u);
            let t = (target - ray.origin).dot(ray.direction);
            let miss = (ray.at(t) - target).length();
            assert!(
                miss < 1e-4 * (target - camera.eye).length(),
                "{film:?} {u:?}: {miss}"
            );
            assert!(ray.direction.is_finite());
        }
    }
}
