//! Chapter 3 replaces two steps, the mirror and the refracted ray, and keeps
//! every other step of the chapter-2 tracer it is given, with that tracer's
//! own settings: a `RoughReflection` wrapping a chapter-2 tracer with the
//! 2005 project's 16 shadow rays per point renders a scene without rough
//! lobes exactly as that tracer does, and differently from the default one.
//! So the test can fail: a `previous()` that built a fresh default chapter-2
//! tracer, a mutant cargo-mutants found, renders the default image.

use common::check::snapshot_settings;
use common::math::Vec3A;
use common::render::{Progress, RenderSettings};
use common::sampling::{ShadowJitter, ShadowPattern};
use common::scene::Scene;
use rough_reflection::RoughReflection;
use soft_shadows::{Estimator, SoftShadows};
use std::path::Path;
use whitted::Tracer;

fn scene() -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/soft-shadows.toml");
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn pixels<T: Tracer>(tracer: &T, scene: &Scene, settings: &RenderSettings) -> Vec<Vec3A> {
    whitted::render_with(tracer, scene, settings, Progress::Quiet)
        .film
        .pixels
}

#[test]
fn a_scene_without_rough_lobes_keeps_the_given_chapter_2_tracers_steps() {
    let scene = scene();
    assert_eq!(scene.required_chapter(), 2, "the scene has no rough lobes");
    let settings = RenderSettings {
        width: 24,
        height: 18,
        spp: 4,
        ..snapshot_settings(&scene.settings)
    };
    let sixteen_shadow_rays = SoftShadows {
        estimator: Estimator::ShadowRays(ShadowPattern::new(ShadowJitter::RandomJitter, 4, 7)),
        ..SoftShadows::default()
    };
    let chapter_3 = RoughReflection {
        soft_shadows: sixteen_shadow_rays.clone(),
        ..RoughReflection::default()
    };
    let wrapped = pixels(&chapter_3, &scene, &settings);
    assert!(wrapped == pixels(&sixteen_shadow_rays, &scene, &settings));
    assert!(wrapped != pixels(&RoughReflection::default(), &scene, &settings));
}
