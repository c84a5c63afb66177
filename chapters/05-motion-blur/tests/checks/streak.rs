//! The streak of a moving sphere against its analytic profile (the
//! course's design, "Analytic checks"): a sphere of radiance 1 (ambient 1,
//! nothing else) moves across a black background, so each pixel is the
//! fraction of the shutter, and of the pixel, during which its rays meet
//! the sphere. That fraction is computed exactly in time (the instants
//! form one interval, `support::MovingSphere::hit_interval`) and on a
//! 16 × 16 grid over the pixel; the render's profile along the motion must
//! match it within 1% of the sphere's radiance, as must the streak's total.

use crate::support::{MovingSphere, expected_image, render, scene_from};
use common::math::Vec3A;
use common::render::RenderSettings;
use common::sampling::SamplerKind;
use motion_blur::{MotionBlur, TimeScheme};

/// The image is 80 × 10 pixels of 2 cm at the sphere's distance (10 m,
/// vertical field of view 2 atan(0.01)); the sphere, 10 cm in radius,
/// moves 60 cm (30 pixels) to the picture's right in the shutter [0, 1].
const SCENE: &str = r#"
[render]
width = 80
height = 10
spp = 1024

[camera]
eye = [0, 0, -10]
look_at = [0, 0, 0]
fov = 1.1459156

[materials.glow]
ambient = 1

[[spheres]]
center = [0.3, 0, 0]
radius = 0.1
material = "glow"
velocity = [-0.6, 0, 0]
"#;

const SPHERE: MovingSphere = MovingSphere {
    center: Vec3A::new(0.3, 0.0, 0.0),
    radius: 0.1,
    velocity: Vec3A::new(-0.6, 0.0, 0.0),
};

/// The largest difference accepted between the rendered and the analytic
/// profile, per column: 1% of the sphere's radiance. With 1024 samples per
/// pixel and 10 rows per column the profile's noise is below that
/// (measured, seed 0: largest column error 0.0022 for sobol, 0.0025 for the
/// shared pattern, 0.0033 for stratified and 0.0088 for independent
/// instants, which are not stratified in time and come closest).
const TOLERANCE: f64 = 0.01;

fn profile(values: &[f64], width: usize) -> Vec<f64> {
    let rows = values.len() / width;
    (0..width)
        .map(|x| (0..rows).map(|y| values[y * width + x]).sum::<f64>() / rows as f64)
        .collect()
}

// ANCHOR: streak_profile
fn check_streak(tracer: &MotionBlur, sampler: SamplerKind) {
    let scene = scene_from(SCENE);
    let settings = RenderSettings {
        sampler,
        ..scene.settings
    };
    let film = render(tracer, &scene, &settings);
    let rendered: Vec<f64> = film.pixels.iter().map(|p| f64::from(p.x)).collect();
    let shutter = scene.camera.shutter;
    let (open, close) = (f64::from(shutter.open), f64::from(shutter.close));
    let expected = expected_image(&scene, &settings, 16, |eye, direction| {
        let (start, end) = SPHERE.hit_interval(eye, direction, open, close);
        (end - start) / (close - open)
    });
    let width = settings.width as usize;
    let (rendered, expected) = (profile(&rendered, width), profile(&expected, width));
    let worst = rendered
        .iter()
        .zip(&expected)
        .map(|(r, e)| (r - e).abs())
        .fold(0.0, f64::max);
    let total = |profile: &[f64]| profile.iter().sum::<f64>();
    let total_error = (total(&rendered) - total(&expected)).abs() / total(&expected);
    let shown = |p: &[f64]| {
        p.iter()
            .map(|v| format!("{v:.3}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    assert!(
        worst <= TOLERANCE && total_error <= TOLERANCE,
        "{sampler}, {:?}: largest column error {worst:.4}, total off by {:.2}%\n\
         rendered {}\nexpected {}",
        tracer.time_scheme,
        100.0 * total_error,
        shown(&rendered),
        shown(&expected)
    );
    println!(
        "{sampler}, {:?}: largest column error {worst:.4}, total off by {:.3}%",
        tracer.time_scheme,
        100.0 * total_error
    );
}
// ANCHOR_END: streak_profile

#[test]
fn the_streak_matches_the_time_average_of_coverage() {
    for sampler in [
        SamplerKind::Stratified,
        SamplerKind::Sobol,
        SamplerKind::Independent,
    ] {
        check_streak(&MotionBlur::default(), sampler);
    }
}

#[test]
fn the_shared_time_pattern_matches_it_too() {
    let tracer = MotionBlur {
        time_scheme: TimeScheme::SharedPattern,
        ..MotionBlur::default()
    };
    check_streak(&tracer, SamplerKind::Stratified);
}

#[test]
fn the_expected_streak_is_a_streak() {
    // A ray through the middle of the path meets the sphere for a chord
    // 2√(r² − y²) of its 60 cm travel; averaged over the ten rows, which
    // span the sphere's diameter, that is (π/4) (20 cm / 60 cm) = 0.26.
    // Far beyond either end of the path it is zero.
    let scene = scene_from(SCENE);
    let expected = expected_image(&scene, &scene.settings, 16, |eye, direction| {
        let (start, end) = SPHERE.hit_interval(eye, direction, 0.0, 1.0);
        end - start
    });
    let middle = profile(&expected, 80);
    let quarter_pi_third = std::f64::consts::FRAC_PI_4 / 3.0;
    assert!(
        (middle[40] - quarter_pi_third).abs() < 0.01,
        "{}",
        middle[40]
    );
    assert!(middle[5] == 0.0 && middle[75] == 0.0);
}
