//! A scene without motion renders byte for byte as in chapter 4: the
//! chapter draws no time dimension for it, and a shape whose velocity is
//! zero is built as a static shape. Chapter 5 keeps the chapter-4 tracer
//! it is given, with its own lens.

use crate::support::{render, scene_file, scene_from};
use common::check::snapshot_settings;
use common::render::{Progress, RenderSettings};
use motion_blur::{MotionBlur, TimeScheme};

fn chapter_4(scene: &common::scene::Scene, settings: &RenderSettings) -> Vec<common::math::Vec3A> {
    whitted::render_with(
        &depth_of_field::DepthOfField::default(),
        scene,
        settings,
        Progress::Quiet,
    )
    .film
    .pixels
}

#[test]
fn every_earlier_scene_renders_exactly_as_in_chapter_4() {
    for name in [
        "whitted.toml",
        "soft-shadows.toml",
        "rough-reflection.toml",
        "showcase.toml",
    ] {
        let (scene, _) = scene_file(name);
        assert!(scene.moving.is_empty(), "{name}");
        let settings = snapshot_settings(&scene.settings);
        for scheme in [TimeScheme::Decorrelated, TimeScheme::SharedPattern] {
            let tracer = MotionBlur {
                time_scheme: scheme,
                ..MotionBlur::default()
            };
            let pixels = render(&tracer, &scene, &settings).pixels;
            assert!(pixels == chapter_4(&scene, &settings), "{name}, {scheme:?}");
        }
    }
}

#[test]
fn zero_velocity_is_byte_identical_to_no_velocity() {
    let (_, text) = scene_file("motion-seed.toml");
    let still = text.replace("velocity = [-1.6, 0.0, 0.0]", "velocity = [0.0, 0.0, 0.0]");
    assert_ne!(still, text, "the scene's velocity has moved");
    let without = text.replace("velocity = [-1.6, 0.0, 0.0]\n", "");
    let (still, without) = (scene_from(&still), scene_from(&without));
    assert!(still.moving.is_empty());
    let settings = snapshot_settings(&still.settings);
    let a = render(&MotionBlur::default(), &still, &settings).pixels;
    let b = render(&MotionBlur::default(), &without, &settings).pixels;
    assert!(a == b);
    assert!(a == chapter_4(&without, &settings));
}

#[test]
fn a_still_scene_keeps_the_given_chapter_4_tracers_lens() {
    // A chapter-4 tracer with a lens the scene does not have: chapter 5
    // must render with it, not with a default chapter-4 tracer (a
    // `previous()` that built a fresh one, a mutant cargo-mutants found,
    // renders the pinhole image).
    let (scene, _) = scene_file("whitted.toml");
    assert!(scene.moving.is_empty() && scene.camera.lens.is_none());
    let settings = RenderSettings {
        width: 24,
        height: 18,
        ..snapshot_settings(&scene.settings)
    };
    let with_a_lens = depth_of_field::DepthOfField {
        lens_override: depth_of_field::LensOverride {
            aperture_radius: Some(0.2),
            ..depth_of_field::LensOverride::default()
        },
        ..depth_of_field::DepthOfField::default()
    };
    let tracer = MotionBlur {
        depth_of_field: with_a_lens.clone(),
        ..MotionBlur::default()
    };
    let pixels = render(&tracer, &scene, &settings).pixels;
    let chapter_4_with_a_lens =
        whitted::render_with(&with_a_lens, &scene, &settings, Progress::Quiet)
            .film
            .pixels;
    assert!(pixels == chapter_4_with_a_lens);
    assert!(pixels != chapter_4(&scene, &settings));
}
