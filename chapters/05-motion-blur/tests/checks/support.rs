//! What chapter 5's tests share: scenes from text or from `scenes/`, a
//! render with chapter 5's tracer, and the exact coverage of a moving
//! sphere by a camera ray, from which the streak tests build their
//! expected images.

#![allow(dead_code)]

use common::film::Film;
use common::math::{Vec2, Vec3A};
use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use motion_blur::MotionBlur;
use std::path::Path;

/// A scene from TOML text.
pub fn scene_from(text: &str) -> Scene {
    Scene::parse(text, Path::new("test.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// A scene of `scenes/`, and its text.
pub fn scene_file(name: &str) -> (Scene, String) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let scene = Scene::parse(&text, &path).unwrap_or_else(|e| panic!("{e}"));
    (scene, text)
}

/// `scene` rendered by `tracer` at `settings`; fails if any sample needed
/// the film's repair (no scene of these tests is too bright for `f32`, so
/// a repaired sample would be the tracer's bug, which the repair hides
/// from the pixels).
pub fn render(tracer: &MotionBlur, scene: &Scene, settings: &RenderSettings) -> Film {
    let render = motion_blur::render_with(tracer, scene, settings, Progress::Quiet);
    assert!(render.repairs.none(), "{:?}", render.repairs);
    render.film
}

/// A sphere in linear motion.
#[derive(Clone, Copy, Debug)]
pub struct MovingSphere {
    /// Centre at time zero.
    pub center: Vec3A,
    /// Radius.
    pub radius: f32,
    /// Velocity per unit time.
    pub velocity: Vec3A,
}

impl MovingSphere {
    /// The instants in `[open, close]` at which the half-line from `eye`
    /// along the unit `direction` meets the sphere, as one interval (its
    /// length is zero if it never does). The line's distance to the
    /// centre `c + t v` is `|w₀ + t w₁|`, with `w` the parts of `c − eye`
    /// and `v` across the line: the line meets the sphere while that
    /// quadratic in `t` is below `r²`. The half-line also needs the far
    /// side of the sphere ahead of the eye, which the callers' scenes
    /// guarantee or check (see [`MovingSphere::ahead_of`]).
    pub fn hit_interval(&self, eye: Vec3A, direction: Vec3A, open: f64, close: f64) -> (f64, f64) {
        let d = direction.as_dvec3().normalize();
        let (w0, w1) = ((self.center - eye).as_dvec3(), self.velocity.as_dvec3());
        // Their parts across the line.
        let (w0, w1) = (w0 - w0.dot(d) * d, w1 - w1.dot(d) * d);
        let r2 = f64::from(self.radius).powi(2);
        let (a, b, c) = (w1.dot(w1), 2.0 * w0.dot(w1), w0.dot(w0) - r2);
        let (low, high) = if a == 0.0 {
            if c < 0.0 { (open, close) } else { (open, open) }
        } else {
            let discriminant = b * b - 4.0 * a * c;
            if discriminant <= 0.0 {
                (open, open)
            } else {
                let root = discriminant.sqrt();
                ((-b - root) / (2.0 * a), (-b + root) / (2.0 * a))
            }
        };
        let (low, high) = (low.clamp(open, close), high.clamp(open, close));
        (low, high.max(low))
    }

    /// True if at time `t` the half-line from `eye` along `direction`
    /// meets the sphere (the whole line may meet it behind the eye).
    pub fn ahead_of(&self, eye: Vec3A, direction: Vec3A, t: f64) -> bool {
        let d = direction.as_dvec3().normalize();
        let to_centre = (self.center.as_dvec3() + t * self.velocity.as_dvec3()) - eye.as_dvec3();
        let along = to_centre.dot(d);
        let distance2 = to_centre.length_squared() - along * along;
        let r2 = f64::from(self.radius).powi(2);
        distance2 < r2 && along + (r2 - distance2).sqrt() > 0.0
    }
}

/// The expected image of a sphere of radiance 1 over black: each pixel's
/// time-averaged coverage, `coverage(eye, direction)`, averaged over
/// `k × k` film points at the centres of a regular grid in the pixel.
pub fn expected_image(
    scene: &Scene,
    settings: &RenderSettings,
    k: u32,
    coverage: impl Fn(Vec3A, Vec3A) -> f64,
) -> Vec<f64> {
    let camera = scene.camera(settings.width, settings.height);
    let mut image = Vec::with_capacity((settings.width * settings.height) as usize);
    for y in 0..settings.height {
        for x in 0..settings.width {
            let mut sum = 0.0;
            for j in 0..k {
                for i in 0..k {
                    let film = Vec2::new(
                        x as f32 + (i as f32 + 0.5) / k as f32,
                        y as f32 + (j as f32 + 0.5) / k as f32,
                    );
                    let ray = camera.generate_ray(film);
                    sum += coverage(ray.origin, ray.direction);
                }
            }
            image.push(sum / f64::from(k * k));
        }
    }
    image
}
