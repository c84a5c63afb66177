//! Every scene in `scenes/` loads and renders with every chapter without a
//! single NaN, infinite or negative pixel, and every chapter renders an
//! earlier chapter's scene exactly as that chapter does: the same bytes and
//! the same rays. A chapter is skipped, not failed, for a scene that needs
//! a later chapter (its binary refuses those, see
//! `common::cli::check_chapter`).

use common::cli::RenderFn;
use common::render::{Progress, Render, RenderSettings};
use common::scene::Scene;
use std::path::{Path, PathBuf};

/// Every `.toml` file under `scenes/`.
fn scene_files() -> Vec<PathBuf> {
    let mut pending = vec![Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes")];
    let mut files = Vec::new();
    while let Some(folder) = pending.pop() {
        for entry in std::fs::read_dir(&folder).expect("scenes folder") {
            let path = entry.expect("folder entry").path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|e| e == "toml") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

#[test]
fn every_scene_renders_finite_non_negative_pixels_with_every_chapter() {
    let files = scene_files();
    assert!(
        files.len() >= 3,
        "expected the course's scenes, found {files:?}"
    );
    for path in files {
        let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let settings = small(&scene, 4);
        let mut rendered = 0;
        for (chapter, render) in CHAPTERS {
            if scene.required_chapter() > chapter {
                continue;
            }
            rendered += 1;
            let render = render(&scene, &settings, Progress::Quiet);
            let label = format!("{} with chapter {chapter}", path.display());
            assert_finite_non_negative(&render, &label);
        }
        assert!(rendered > 0, "{}: no chapter renders it", path.display());
    }
}

/// The scene's settings at 40x30 and `spp` samples per pixel: small
/// enough to render every scene with every chapter in a few seconds.
fn small(scene: &Scene, spp: u32) -> RenderSettings {
    RenderSettings {
        width: 40,
        height: 30,
        spp,
        ..scene.settings
    }
}

/// Fails, naming `label` and the pixel, unless every pixel of `render` is
/// finite and non-negative, and no sample needed the film's repair (which
/// keeps pixels finite whatever the tracer returns, so it is the samples
/// that must be checked).
fn assert_finite_non_negative(render: &Render, label: &str) {
    assert!(
        render.repairs.none(),
        "{label}: samples repaired: {:?}",
        render.repairs
    );
    let width = render.film.width;
    for (index, pixel) in render.film.pixels.iter().enumerate() {
        let (x, y) = (index as u32 % width, index as u32 / width);
        assert!(
            pixel.is_finite() && pixel.min_element() >= 0.0,
            "{label}: pixel ({x}, {y}) is {pixel:?}"
        );
    }
}

/// The same with adaptive samples per pixel (`--adaptive-spp`), by the last
/// chapter, which renders every scene: at 16 spp the pilot has 4 samples,
/// so the second pass follows the pilot's spreads, and those must stay
/// finite whatever the scene (huge radiances, lights touching surfaces).
#[test]
fn every_scene_renders_finite_non_negative_pixels_with_adaptive_spp() {
    for path in scene_files() {
        let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let settings = RenderSettings {
            adaptive_spp: true,
            ..small(&scene, 16)
        };
        let render = motion_blur::render(&scene, &settings, Progress::Quiet);
        assert_finite_non_negative(&render, &format!("{} with --adaptive-spp", path.display()));
        let samples = render.rays.camera as f64 / (settings.width * settings.height) as f64;
        assert!(
            (samples - 16.0).abs() < 16.0 * 0.25,
            "{}: {samples} samples per pixel on average",
            path.display()
        );
    }
}

/// Each chapter's default render, by chapter number.
pub(crate) const CHAPTERS: [(u32, RenderFn); 5] = [
    (1, whitted::render),
    (2, soft_shadows::render),
    (3, rough_reflection::render),
    (4, depth_of_field::render),
    (5, motion_blur::render),
];

#[test]
fn every_chapter_renders_an_earlier_chapters_scene_as_that_chapter_does() {
    for path in scene_files() {
        let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let settings = small(&scene, 4);
        let renders: Vec<(u32, Render)> = CHAPTERS
            .iter()
            .filter(|(chapter, _)| *chapter >= scene.required_chapter())
            .map(|(chapter, render)| (*chapter, render(&scene, &settings, Progress::Quiet)))
            .collect();
        let (first, reference) = &renders[0];
        for (chapter, render) in &renders[1..] {
            assert!(
                render.film == reference.film && render.rays == reference.rays,
                "{}: chapter {chapter} renders it differently from chapter {first}",
                path.display()
            );
        }
    }
}
