//! Images are the same with the bounding volume hierarchy as without it
//! ("Acceleration" appendix): every scene in `scenes/`, rendered by the
//! latest chapter its effects need, gives the same bytes and the same ray
//! counts with `Acceleration::Hierarchy` as with `Acceleration::Linear`.
//! The scenes of chapters 1 to 3 have a handful of shapes and keep the
//! loops by default, so their snapshots do not change; this test forces
//! the hierarchy on them. The cover of Ray Tracing in One Weekend, with
//! 487 spheres, is the one scene that builds a hierarchy by default.

use common::image_io::{ImageFormat, encode_linear_image};
use common::render::{Progress, Render, RenderSettings};
use common::scene::{Acceleration, Scene};
use std::path::Path;

fn render(scene: &Scene, settings: &RenderSettings) -> Render {
    match scene.required_chapter() {
        1 => whitted::render(scene, settings, Progress::Quiet),
        2 => whitted::render_with(
            &soft_shadows::SoftShadows::default(),
            scene,
            settings,
            Progress::Quiet,
        ),
        _ => whitted::render_with(
            &rough_reflection::RoughReflection::default(),
            scene,
            settings,
            Progress::Quiet,
        ),
    }
}

fn exr_bytes(render: &Render) -> Vec<u8> {
    let film = &render.film;
    encode_linear_image(film.width, film.height, &film.pixels, ImageFormat::Exr).expect("encoding")
}

#[test]
fn every_scene_renders_the_same_bytes_with_and_without_the_hierarchy() {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes");
    let mut paths: Vec<_> = std::fs::read_dir(&folder)
        .expect("the scenes folder")
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    assert!(
        paths.len() > 10,
        "too few scenes found in {}",
        folder.display()
    );
    for path in paths {
        let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        if scene.required_chapter() > 3 {
            continue; // a later chapter's scene; its own tests render it
        }
        let settings = RenderSettings {
            width: 40,
            height: 30,
            spp: 4,
            ..scene.settings
        };
        let mut linear = scene.clone();
        linear.set_acceleration(Acceleration::Linear);
        let mut accelerated = scene;
        accelerated.set_acceleration(Acceleration::Hierarchy);
        let (a, b) = (render(&linear, &settings), render(&accelerated, &settings));
        assert!(
            exr_bytes(&a) == exr_bytes(&b) && a.rays == b.rays,
            "{}: the hierarchy changes the image",
            path.display()
        );
    }
}

#[test]
fn the_one_weekend_cover_builds_a_hierarchy_and_the_small_scenes_do_not() {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes");
    let cover = Scene::load(&folder.join("one-weekend.toml")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(cover.spheres.len(), 487);
    assert!(cover.hierarchy().is_some());
    let whitted = Scene::load(&folder.join("whitted.toml")).unwrap_or_else(|e| panic!("{e}"));
    assert!(whitted.hierarchy().is_none());
}
