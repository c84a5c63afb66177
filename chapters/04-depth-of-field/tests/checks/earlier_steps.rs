//! Chapter 4 replaces one step, the camera ray, and keeps every other step
//! of the chapter-3 tracer it is given, with that tracer's own settings:
//! a `DepthOfField` wrapping a chapter-3 tracer with the 2005 project's
//! gloss estimator renders a scene without a lens exactly as that tracer
//! does, and differently from the default one (so the test can fail: a
//! `previous()` that built a fresh default chapter-3 tracer, a mutant
//! cargo-mutants found, would render the default image).

use common::check::snapshot_settings;
use common::material::GlossEstimator;
use common::math::Vec3A;
use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use depth_of_field::DepthOfField;
use rough_reflection::RoughReflection;
use std::path::Path;
use whitted::Tracer;

fn scene() -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/rough-reflection.toml");
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn pixels<T: Tracer>(tracer: &T, scene: &Scene, settings: &RenderSettings) -> Vec<Vec3A> {
    whitted::render_with(tracer, scene, settings, Progress::Quiet)
        .film
        .pixels
}

#[test]
fn a_scene_without_a_lens_keeps_the_given_chapter_3_tracers_steps() {
    let scene = scene();
    assert!(scene.camera.lens.is_none(), "the scene has no lens");
    let settings = RenderSettings {
        width: 24,
        height: 18,
        spp: 4,
        ..snapshot_settings(&scene.settings)
    };
    let seed_estimator = RoughReflection {
        estimator: GlossEstimator::Seed,
        ..RoughReflection::default()
    };
    let chapter_4 = DepthOfField {
        rough_reflection: seed_estimator.clone(),
        ..DepthOfField::default()
    };
    let wrapped = pixels(&chapter_4, &scene, &settings);
    assert!(wrapped == pixels(&seed_estimator, &scene, &settings));
    assert!(wrapped != pixels(&DepthOfField::default(), &scene, &settings));
}
