//! A scene without motion renders byte for byte as in chapter 4: the
//! chapter draws no time dimension for it, and a shape whose velocity is
//! zero is built as a static shape.

mod support;

use common::check::snapshot_settings;
use common::render::{Progress, RenderSettings};
use motion_blur::{MotionBlur, TimeScheme};
use support::{render, scene_file, scene_from};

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
