//! The tolerant reference tests of chapter 4 (see `common::check`):
//!
//! - the showcase scene, with lens points from the sampler, against a
//!   converged 4096-spp reference; and, leniently, with the 2005 project's
//!   16 fixed lens positions per pixel (see that test);
//! - the plane of focus: a textured wall on the plane of focus, filling
//!   the view, is as sharp through a wide lens as through the pinhole
//!   (chapter 1's render is the reference). The wall is diffuse, so what it
//!   sends towards every point of the lens is the same.
//!
//! Regenerate the references with
//! `DRT_WRITE_REFERENCES=1 cargo test -p depth-of-field --test checks reference::`.

use common::camera::{ApertureShape, Lens, ScreenLens, ThinLens};
use common::check::{
    BATCHES, assert_batches_match_reference, assert_matches_reference, reference_test_settings,
    render_in_batches,
};
use common::render::Progress;
use common::render::RenderSettings;
use common::scene::Scene;
use depth_of_field::{DepthOfField, LensSamples};
use std::path::Path;

fn scene_file(name: &str) -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name);
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn check(
    name: &str,
    scene: &Scene,
    tracer: &DepthOfField,
    reference: impl FnMut(&RenderSettings) -> common::film::Film,
    label: &str,
) {
    let (settings, reference_settings) = reference_test_settings(&scene.settings);
    assert_batches_match_reference(
        Path::new(env!("CARGO_MANIFEST_DIR")),
        Path::new(env!("CARGO_TARGET_TMPDIR")),
        name,
        label,
        (&settings, &reference_settings),
        |batch| whitted::render_with(tracer, scene, batch, Progress::Quiet).film,
        reference,
    );
}

fn showcase(tracer: &DepthOfField, label: &str) {
    let scene = scene_file("depth-of-field.toml");
    let reference =
        |batch: &RenderSettings| depth_of_field::render(&scene, batch, Progress::Quiet).film;
    check("depth-of-field", &scene, tracer, reference, label);
}

#[test]
fn lens_points_from_the_sampler_match_the_reference() {
    showcase(&DepthOfField::default(), "sampler");
}

/// The 2005 project's 16 fixed lens positions against the thin-lens
/// reference, rendered at once rather than in batches, with the film's
/// per-sample variance, which overstates the error of a patterned
/// estimate: this test is lenient. Batches cannot help here: at 16 spp a
/// batch pairs each lens position with one film stratum, the same in every
/// pixel, and its image moves away from the thin lens's (mean relative
/// error 0.030 and trimmed mean z² 7.7 in 16 batches at the time of
/// writing, against 0.013 at once: pass this test's tracer to
/// `assert_batches_match_reference` to see it), so the fixed pattern's
/// image depends on spp. That is a limit of the 2005 scheme this test does not settle.
#[test]
fn sixteen_fixed_lens_positions_roughly_match_the_reference() {
    let tracer = DepthOfField {
        lens_samples: LensSamples::Pattern { strata_per_axis: 4 },
        ..DepthOfField::default()
    };
    let scene = scene_file("depth-of-field.toml");
    let (settings, _) = reference_test_settings(&scene.settings);
    let render = whitted::render_with(&tracer, &scene, &settings, Progress::Quiet);
    assert_matches_reference(
        Path::new(env!("CARGO_MANIFEST_DIR")),
        Path::new(env!("CARGO_TARGET_TMPDIR")),
        "depth-of-field",
        "16-lens-positions",
        &render.film,
        // The showcase's reference, as its own test writes it.
        || {
            let (_, reference_settings) = reference_test_settings(&scene.settings);
            render_in_batches(&reference_settings, BATCHES, |batch| {
                depth_of_field::render(&scene, batch, Progress::Quiet).film
            })
        },
    );
}

// ANCHOR: plane_of_focus
/// A checkered wall 4 m away, facing the camera: on the plane of focus of
/// a lens of 25 cm radius, it must match chapter 1's pinhole render.
#[test]
fn the_plane_of_focus_is_as_sharp_as_the_pinhole() {
    let wall = "[textures.checks]\n\
        checker = { even = [0.9, 0.85, 0.8], odd = [0.1, 0.15, 0.3], frequency = 4.0 }\n\
        [materials.wall]\nalbedo_texture = \"checks\"\n\
        [[rectangles]]\ncorner = [-10, -10, -4]\nedge_u = [20, 0, 0]\nedge_v = [0, 20, 0]\n\
        material = \"wall\"\n\
        [[point_lights]]\nposition = [1, 2, 0]\nintensity = 20\n\
        [camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -4]\nfov = 50\n";
    let pinhole = Scene::parse(wall, Path::new("wall.toml")).unwrap_or_else(|e| panic!("{e}"));
    let with_lens = Scene::parse(
        &format!("{wall}aperture_radius = 0.25\nfocus_distance = 4\n"),
        Path::new("wall-lens.toml"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(with_lens.required_chapter(), 4, "the lens must be open");
    let reference = |batch: &RenderSettings| whitted::render(&pinhole, batch, Progress::Quiet).film;
    check(
        "plane-of-focus",
        &with_lens,
        &DepthOfField::default(),
        reference,
        "plane-of-focus",
    );
}
// ANCHOR_END: plane_of_focus

// ANCHOR: screen_lens_equivalence
/// The 2005 project's lens, `s` wide on the image plane and focused
/// `z_f − 1` beyond it, sends the rays of a film position along the same
/// lines as a square thin lens of half-width `s z_f / (2 (z_f − 1))` at the
/// eye focused at `z_f`, only starting them on the image plane: with
/// nothing nearer than the image plane, the two images agree.
#[test]
fn the_2005_lens_is_a_square_thin_lens_whose_rays_start_on_the_image_plane() {
    let mut screen = scene_file("dof-seed-128.toml");
    let (settings, _) = reference_test_settings(&screen.settings);
    // 128 pixels of the scene's 240-pixel-high image: the same size on the
    // image plane at the test's height.
    let size_pixels = 128.0 * settings.height as f32 / 240.0;
    let focal_distance = 2.0;
    screen.camera.lens = Some(Lens::Screen(ScreenLens {
        size_pixels,
        focal_distance,
    }));
    let camera = screen.camera(settings.width, settings.height);
    let side = size_pixels * camera.pixel_size();
    let focus = 1.0 + focal_distance;
    let mut thin = screen.clone();
    thin.camera.lens = Some(Lens::Thin(ThinLens {
        aperture: ApertureShape::Square,
        aperture_radius: side * focus / (2.0 * (focus - 1.0)),
        focus_distance: focus,
    }));
    let reference =
        |batch: &RenderSettings| depth_of_field::render(&thin, batch, Progress::Quiet).film;
    check(
        "screen-lens-as-thin-lens",
        &screen,
        &DepthOfField::default(),
        reference,
        "screen-lens",
    );
}
// ANCHOR_END: screen_lens_equivalence
