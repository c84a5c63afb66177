//! Hard cases of the rough lobes: where an estimator's every weight is zero.
//!
//! The 2005 project's estimator weights each direction of its hemisphere by
//! `cos^n` of its angle to the mirror direction. At `n = 10⁶` that weight
//! underflows to exactly 0 a hundredth of a radian off the axis, so in the
//! splitting form all k² directions of a rough hit usually have weight 0,
//! and the self-normalised ratio is `0 / 0`. The lobe must then return
//! black (the estimator's failure for sharp lobes: it has no direction near
//! the axis to weigh), never NaN.

use crate::support::scene_file;
use common::check::snapshot_settings;
use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use rough_reflection::{GlossEstimator, GlossRays, RoughReflection};
use std::path::Path;

#[test]
fn the_2005_estimator_split_at_a_sharp_lobe_gives_black_not_nan() {
    let (_, text) = scene_file("whitted.toml");
    let sharp = text.replace("mirror = 0.85", "mirror = 0.85\nmirror_exponent = 1e6");
    let scene =
        Scene::parse(&sharp, Path::new("whitted-sharp.toml")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.required_chapter(), 3, "the mirror must be rough");
    let settings = RenderSettings {
        width: 32,
        height: 24,
        spp: 1,
        ..snapshot_settings(&scene.settings)
    };
    let tracer = RoughReflection {
        estimator: GlossEstimator::Seed,
        gloss_rays: GlossRays::Split { strata_per_axis: 2 },
        ..RoughReflection::default()
    };
    let render = whitted::render_with(&tracer, &scene, &settings, Progress::Quiet);
    // The film repairs a non-finite sample, so the samples are checked too.
    assert!(render.repairs.none(), "{:?}", render.repairs);
    let film = render.film;
    let not_finite = film.pixels.iter().filter(|p| !p.is_finite()).count();
    assert_eq!(
        not_finite,
        0,
        "{not_finite} of {} pixels are not finite",
        film.pixels.len()
    );
}
