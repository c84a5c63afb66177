//! The circle of confusion: a small bright sphere off the plane of focus
//! renders as a disk (or, through a square aperture or the 2005 project's
//! lens, a square) whose size matches the lens's formula within 1 pixel,
//! at several depths on both sides of focus.
//!
//! The sphere emits (Whitted's ambient term) against a black background, so
//! a pixel's value is the fraction of its camera rays that hit it. Every
//! ray from film position `x` through lens point `a` meets depth `z` at
//! `x z + a (z_f − z) / z_f` (the thin lens), so the sphere's image is the
//! aperture scaled by `|z_f − z| / (z z_f)`, convolved with the sphere's own
//! small disk. Two checks follow, each with a 1-pixel tolerance:
//!
//! - the size from the image's second moment: a uniform disk of diameter
//!   `D` has `E[x²] = D²/16`, a square of side `D` has `D²/12`, and the
//!   variances of the sphere's disk and of the pixel's box (1/12) add;
//! - the support: no pixel farther out than the predicted outline (plus
//!   the sphere's radius and 1 pixel) receives anything: for a disk the
//!   corners of its bounding square stay dark, so a square image fails.

use common::camera::{ApertureShape, Lens, ScreenLens, ThinLens};
use common::render::{Progress, RenderSettings};
use common::sampling::SamplerKind;
use common::scene::Scene;
use depth_of_field::{DepthOfField, screen_lens, thin_lens};
use std::path::Path;

const SIZE: u32 = 96;
const FOV: f32 = 30.0;

/// A black scene with one emitting sphere of radius `radius` at `depth`
/// on the view axis, seen by a camera at the origin looking down −z.
fn scene(depth: f32, radius: f32, lens: &str) -> Scene {
    let source = format!(
        "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nfov = {FOV}\n{lens}\n\
         [materials.glow]\nambient = 1\n\
         [[spheres]]\ncenter = [0, 0, {}]\nradius = {radius}\nmaterial = \"glow\"\n",
        -depth
    );
    Scene::parse(&source, Path::new("circle-of-confusion.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// The image's intensity-weighted second moments about its centroid along
/// x and y, in pixels², and the pixels (offsets from the image centre)
/// that received anything.
fn moments(pixels: &[f32]) -> ((f32, f32), Vec<(f32, f32)>) {
    let centre = SIZE as f32 / 2.0;
    let coordinates = |index: usize| {
        let (x, y) = (index as u32 % SIZE, index as u32 / SIZE);
        (x as f32 + 0.5 - centre, y as f32 + 0.5 - centre)
    };
    let total: f64 = pixels.iter().map(|&v| v as f64).sum();
    assert!(total > 0.0, "the sphere is not seen");
    let (mut mean_x, mut mean_y) = (0.0, 0.0);
    for (index, &v) in pixels.iter().enumerate() {
        let (x, y) = coordinates(index);
        mean_x += v as f64 * x as f64 / total;
        mean_y += v as f64 * y as f64 / total;
    }
    let (mut xx, mut yy) = (0.0, 0.0);
    let mut lit = Vec::new();
    for (index, &v) in pixels.iter().enumerate() {
        let (x, y) = coordinates(index);
        xx += v as f64 * (x as f64 - mean_x).powi(2) / total;
        yy += v as f64 * (y as f64 - mean_y).powi(2) / total;
        if v > 0.0 {
            lit.push((x, y));
        }
    }
    ((xx as f32, yy as f32), lit)
}

/// Renders the sphere through `lens` and checks its image against the
/// expected blur `blur` (the disk's diameter or the square's side, pixels).
fn check(depth: f32, lens_toml: &str, shape: ApertureShape, blur: f32) {
    let radius = 0.003 * depth;
    let scene = scene(depth, radius, lens_toml);
    let camera = scene.camera(SIZE, SIZE);
    let settings = RenderSettings {
        width: SIZE,
        height: SIZE,
        spp: 256,
        sampler: SamplerKind::Stratified,
        seed: 5,
        ..RenderSettings::default()
    };
    let render = whitted::render_with(&DepthOfField::default(), &scene, &settings, Progress::Quiet);
    let pixels: Vec<f32> = render.film.pixels.iter().map(|p| p.x).collect();
    let ((xx, yy), lit) = moments(&pixels);
    // The sphere's own disk on the image, and its variance per axis.
    let sphere = 2.0 * radius / (depth * depth - radius * radius).sqrt() / camera.pixel_size();
    let own = sphere * sphere / 16.0 + 1.0 / 12.0;
    let per_unit = match shape {
        ApertureShape::Disk => 16.0,
        ApertureShape::Square => 12.0,
    };
    for (axis, second_moment) in [("x", xx), ("y", yy)] {
        let measured = (per_unit * (second_moment - own).max(0.0)).sqrt();
        println!("{lens_toml:?} depth {depth}: {axis} {measured:.2} px, formula {blur:.2} px");
        assert!(
            (measured - blur).abs() <= 1.0,
            "{lens_toml} at depth {depth}: blur along {axis} {measured:.2} px, formula {blur:.2} px"
        );
    }
    let reach = blur / 2.0 + sphere / 2.0 + 1.0;
    for &(x, y) in &lit {
        let outside = match shape {
            ApertureShape::Disk => (x * x + y * y).sqrt() > reach,
            ApertureShape::Square => x.abs().max(y.abs()) > reach,
        };
        assert!(
            !outside,
            "{lens_toml} at depth {depth}: pixel ({x}, {y}) lit, beyond {reach:.2} px"
        );
    }
}

const FOCUS: f32 = 4.0;
const DEPTHS: [f32; 5] = [2.0, 3.0, 5.5, 8.0, 12.0];

#[test]
fn a_thin_lens_spreads_a_point_over_the_thin_lens_circle() {
    for shape in [ApertureShape::Disk, ApertureShape::Square] {
        let name = match shape {
            ApertureShape::Disk => "disk",
            ApertureShape::Square => "square",
        };
        let toml =
            format!("aperture_radius = 0.15\nfocus_distance = {FOCUS}\naperture = \"{name}\"");
        let lens = ThinLens {
            aperture: shape,
            aperture_radius: 0.15,
            focus_distance: FOCUS,
        };
        for depth in DEPTHS {
            let camera = scene(depth, 0.01, &toml).camera(SIZE, SIZE);
            assert_eq!(
                scene(depth, 0.01, &toml).camera.lens,
                Some(Lens::Thin(lens))
            );
            let blur = thin_lens::circle_of_confusion_pixels(&camera, &lens, depth);
            assert!(blur > 3.0, "{blur}");
            check(depth, &toml, shape, blur);
        }
    }
}

#[test]
fn the_2005_lens_spreads_a_point_over_its_own_square() {
    let lens = ScreenLens {
        size_pixels: 24.0,
        focal_distance: FOCUS - 1.0,
    };
    let toml = format!(
        "screen_lens = {{ size = 24, focal_distance = {} }}",
        FOCUS - 1.0
    );
    for depth in DEPTHS {
        let blur = screen_lens::blur_pixels(&lens, depth);
        check(depth, &toml, ApertureShape::Square, blur);
    }
}
