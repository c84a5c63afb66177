//! Chapter 5's hard cases: a shape faster than its own size per shutter,
//! a sphere moving towards the camera and through the eye, a sphere
//! moving through a light, and a shutter of zero length.

use crate::support::{MovingSphere, expected_image, render, scene_from};
use common::math::Vec3A;
use common::render::RenderSettings;
use motion_blur::MotionBlur;

/// A glowing sphere (radiance 1: ambient 1, nothing else) over black,
/// seen by the `[camera]` lines `camera` with the extra `[camera]` line
/// `shutter`; `sphere` is the body of its `[[spheres]]` table.
fn glow_scene(camera: &str, sphere: &str, shutter: &str) -> String {
    format!(
        "[render]\nwidth = 32\nheight = 8\nspp = 1024\n\
         [camera]\n{camera}\n{shutter}\n\
         [materials.glow]\nambient = 1\n\
         [[spheres]]\n{sphere}\nmaterial = \"glow\"\n"
    )
}

fn largest_difference(rendered: &[f64], expected: &[f64]) -> f64 {
    rendered
        .iter()
        .zip(expected)
        .map(|(r, e)| (r - e).abs())
        .fold(0.0, f64::max)
}

fn red(film: &common::film::Film) -> Vec<f64> {
    film.pixels.iter().map(|p| f64::from(p.x)).collect()
}

/// A 2 cm sphere crossing 25 times its diameter in the shutter: each
/// pixel of its path sees it for a few percent of the time, a faint, even
/// streak. The band it sweeps in (film, time) is thin and slanted, which
/// stratifying the film and the time apart does little for, so the noise
/// is bounded as for independent samples: each pixel within five standard
/// deviations of a Bernoulli mean, `√(e (1 − e) / spp)`, and the streak's
/// total within four of the total's.
#[test]
fn a_sphere_faster_than_its_size_leaves_a_faint_even_streak() {
    let sphere = MovingSphere {
        center: Vec3A::new(0.25, 0.0, 0.0),
        radius: 0.01,
        velocity: Vec3A::new(-0.5, 0.0, 0.0),
    };
    let text = glow_scene(
        "eye = [0, 0, -10]\nlook_at = [0, 0, 0]\nfov = 0.4583662",
        "center = [0.25, 0, 0]\nradius = 0.01\nvelocity = [-0.5, 0, 0]",
        "",
    );
    let scene = scene_from(&text);
    let settings = scene.settings;
    let rendered = red(&render(&MotionBlur::default(), &scene, &settings));
    let expected = expected_image(&scene, &settings, 16, |eye, direction| {
        let (start, end) = sphere.hit_interval(eye, direction, 0.0, 1.0);
        end - start
    });
    let spp = f64::from(settings.spp);
    let variance = |e: f64| e * (1.0 - e) / spp;
    let outliers: Vec<(usize, f64, f64)> = rendered
        .iter()
        .zip(&expected)
        .enumerate()
        .filter(|(_, (r, e))| (*r - *e).abs() > 5.0 * variance(**e).sqrt() + 1e-4)
        .map(|(i, (r, e))| (i, *r, *e))
        .collect();
    let (sum_r, sum_e) = (rendered.iter().sum::<f64>(), expected.iter().sum::<f64>());
    let sigma_total = expected.iter().map(|&e| variance(e)).sum::<f64>().sqrt();
    let longest = expected.iter().cloned().fold(0.0, f64::max);
    assert!(
        sum_e > 1.0 && longest < 0.1,
        "not a faint streak: {sum_e}, {longest}"
    );
    assert!(
        outliers.is_empty(),
        "pixels (index, rendered, expected): {outliers:?}"
    );
    assert!(
        (sum_r - sum_e).abs() < 4.0 * sigma_total,
        "total {sum_r:.4} against {sum_e:.4} (σ {sigma_total:.4})"
    );
}

/// A sphere flying along the view axis from 3 m ahead, through the eye, to
/// 3 m behind it. While the eye is inside it, every ray starts inside and
/// meets its far side; once it is behind, no ray does. The expected
/// image counts, at 2048 instants, whether the half-line meets the sphere.
#[test]
fn a_sphere_moving_through_the_eye_is_seen_from_inside_then_not_at_all() {
    let sphere = MovingSphere {
        center: Vec3A::new(0.0, 0.0, 3.0),
        radius: 0.5,
        velocity: Vec3A::new(0.0, 0.0, -6.0),
    };
    let text = glow_scene(
        "eye = [0, 0, 0]\nlook_at = [0, 0, 1]\nfov = 60",
        "center = [0, 0, 3]\nradius = 0.5\nvelocity = [0, 0, -6]",
        "",
    );
    let scene = scene_from(&text);
    let settings = RenderSettings {
        spp: 256,
        ..scene.settings
    };
    let film = render(&MotionBlur::default(), &scene, &settings);
    assert!(film.pixels.iter().all(|p| p.is_finite()));
    let rendered = red(&film);
    let instants = 2048;
    let expected = expected_image(&scene, &settings, 4, |eye, direction| {
        let hits = (0..instants)
            .filter(|&i| sphere.ahead_of(eye, direction, (i as f64 + 0.5) / instants as f64))
            .count();
        hits as f64 / instants as f64
    });
    // Every ray is inside the sphere for 1/6 of the shutter (1 m of 6).
    assert!(
        expected.iter().all(|&e| e >= 1.0 / 6.0 - 1e-3),
        "{expected:?}"
    );
    let worst = largest_difference(&rendered, &expected);
    assert!(worst < 0.03, "largest pixel error {worst:.4}");
}

/// A sphere rising through a rectangle light: camera rays see the light in
/// front of the sphere or the sphere in front of the light, and shadow
/// rays pass through the light. The image stays finite and matches the
/// average of its instants, the sphere frozen at each of 64 instants.
#[test]
fn a_sphere_moving_through_a_light_is_the_average_of_its_instants() {
    let text = "
        [render]\nwidth = 24\nheight = 18\nspp = 64\n
        [camera]\neye = [0, 1, -4]\nlook_at = [0, 1, 0]\nfov = 50\n
        [materials.white]\nalbedo = 0.7\n
        [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"white\"\n
        [[spheres]]\ncenter = [0, 0.6, 0]\nradius = 0.4\nmaterial = \"white\"\n
        velocity = [0, 1.6, 0]\n
        [[rectangle_lights]]\ncorner = [-0.6, 1.4, -0.6]\nedge_u = [1.2, 0, 0]\n
        edge_v = [0, 0, 1.2]\nradiance = 5\n";
    let scene = scene_from(text);
    let film = render(&MotionBlur::default(), &scene, &scene.settings);
    assert!(film.pixels.iter().all(|p| p.is_finite()));
    let instants = 64;
    let mut average = vec![Vec3A::ZERO; film.pixels.len()];
    for i in 0..instants {
        let instant = (i as f32 + 0.5) / instants as f32;
        let mut frozen = scene.clone();
        frozen.camera.shutter = common::scene::Shutter {
            open: instant,
            close: instant,
        };
        let settings = RenderSettings {
            seed: 100 + i,
            ..scene.settings
        };
        let frame = render(&MotionBlur::default(), &frozen, &settings);
        for (sum, pixel) in average.iter_mut().zip(&frame.pixels) {
            *sum += *pixel / instants as f32;
        }
    }
    let metrics = common::stats::image_metrics(&film.pixels, &average);
    assert!(
        metrics.mean_relative_error < 0.03,
        "mean relative error {:.4}",
        metrics.mean_relative_error
    );
}

/// A zero-length shutter is an instant: the image is the scene with the
/// sphere where it is at that instant, up to the rounding of moving the
/// ray instead of the sphere (a few grazing samples may flip).
#[test]
fn a_zero_length_shutter_freezes_the_scene_at_its_instant() {
    let camera = "eye = [0, 0, -10]\nlook_at = [0, 0, 0]\nfov = 2";
    let moving = scene_from(&glow_scene(
        camera,
        "center = [0.3, 0, 0]\nradius = 0.1\nvelocity = [-0.6, 0, 0]",
        "shutter = [0.25, 0.25]",
    ));
    let frozen = scene_from(&glow_scene(
        camera,
        "center = [0.15, 0, 0]\nradius = 0.1",
        "",
    ));
    assert_eq!(frozen.moving.len(), 0);
    let settings = RenderSettings {
        spp: 16,
        ..moving.settings
    };
    let (a, b) = (
        render(&MotionBlur::default(), &moving, &settings),
        render(&MotionBlur::default(), &frozen, &settings),
    );
    let differing = a
        .pixels
        .iter()
        .zip(&b.pixels)
        .filter(|(x, y)| (**x - **y).abs().max_element() > 1.0 / 16.0 + 1e-6)
        .count();
    let metrics = common::stats::image_metrics(&a.pixels, &b.pixels);
    assert_eq!(differing, 0, "a pixel differs by more than one sample");
    assert!(metrics.rmse < 1e-3, "RMSE {}", metrics.rmse);
}
