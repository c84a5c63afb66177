//! Renders are reproducible: the same scene, seed and settings give the same
//! bytes whatever the number of threads, for every chapter, every sampler
//! and every chapter's strategies, because every pixel seeds its own
//! numbers from its position (common::sampling::PixelSampler).

use common::image_io::{ImageFormat, encode_linear_image};
use common::render::{Progress, Render, RenderSettings, SamplingDefaults};
use common::sampling::{SamplerKind, ShadowJitter, ShadowPattern};
use common::scene::Scene;
use depth_of_field::{DepthOfField, LensSamples};
use motion_blur::{MotionBlur, TimeScheme};
use rough_reflection::{GlossEstimator, GlossRays, RoughReflection};
use soft_shadows::{Estimator, LightSampling, SoftShadows};
use std::path::Path;

fn scene(name: &str) -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenes")
        .join(name);
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn on_threads(threads: usize, render: impl Fn() -> Render + Send) -> Render {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    pool.install(render)
}

fn exr_bytes(render: &Render) -> Vec<u8> {
    let film = &render.film;
    encode_linear_image(film.width, film.height, &film.pixels, ImageFormat::Exr).expect("encoding")
}

/// Every strategy chapter 2's flags can ask for.
fn soft_shadow_tracers() -> Vec<SoftShadows> {
    let mut tracers = Vec::new();
    for light_sampling in LightSampling::ALL {
        for estimator in [
            Estimator::CameraSample,
            Estimator::ShadowRays(ShadowPattern::new(ShadowJitter::RandomJitter, 2, 9)),
            Estimator::ShadowRays(ShadowPattern::new(ShadowJitter::ConstantJitter, 2, 9)),
        ] {
            tracers.push(SoftShadows {
                light_sampling,
                estimator,
            });
        }
    }
    tracers
}

/// Every strategy chapter 3's flags add: each estimator, in Cook's form
/// and split into 2 x 2 rays per rough hit.
fn rough_reflection_tracers() -> Vec<RoughReflection> {
    let mut tracers = Vec::new();
    for estimator in GlossEstimator::ALL {
        for gloss_rays in [
            GlossRays::CameraSample,
            GlossRays::Split { strata_per_axis: 2 },
        ] {
            tracers.push(RoughReflection {
                estimator,
                gloss_rays,
                ..RoughReflection::default()
            });
        }
    }
    tracers
}

/// Every strategy of every chapter that can render the scene in `file`,
/// with every sampler, on one thread and on two: the same bytes and rays.
/// One test per scene, so that the test harness runs them side by side.
fn one_and_two_threads_agree(name: &str, file: &str) {
    let scene = scene(file);
    for sampler in SamplerKind::ALL {
        let settings = RenderSettings {
            width: 48,
            height: 36,
            spp: 4,
            sampler,
            seed: 1234,
            // Chapter 3's split estimator casts 4 rays at every rough hit,
            // so its cost grows as 4 to the power of the depth: depth 4
            // still takes every kind of path through the recursion (rough
            // mirror to rough glass and out), in a third of the time of
            // rough-reflection.toml's 6 (2.2 s against 6.5 s, by libtest's
            // `-Z unstable-options --report-time`).
            max_depth: scene.settings.max_depth.min(4),
            ..scene.settings
        };
        let mut renders: Vec<(String, Box<dyn Fn() -> Render + Send + Sync + '_>)> = Vec::new();
        if scene.required_chapter() <= 1 {
            renders.push((
                "whitted".into(),
                Box::new(|| whitted::render(&scene, &settings, Progress::Quiet)),
            ));
        }
        if scene.required_chapter() <= 2 {
            for tracer in soft_shadow_tracers() {
                let label = format!("soft-shadows {tracer:?}");
                let (scene, settings) = (&scene, &settings);
                renders.push((
                    label,
                    Box::new(move || {
                        whitted::render_with(&tracer, scene, settings, Progress::Quiet)
                    }),
                ));
            }
        }
        // Chapter 3's strategies differ only where a lobe is rough.
        let rough = scene.required_chapter() == 3;
        for tracer in rough_reflection_tracers().into_iter().filter(|_| rough) {
            let label = format!("rough-reflection {tracer:?}");
            let (scene, settings) = (&scene, &settings);
            renders.push((
                label,
                Box::new(move || whitted::render_with(&tracer, scene, settings, Progress::Quiet)),
            ));
        }
        // Chapter 4's differ only through a lens: from the sampler, and
        // the fixed pattern of 4 positions per pixel.
        let lens = scene.required_chapter() == 4;
        for lens_samples in [
            LensSamples::Sampler,
            LensSamples::Pattern { strata_per_axis: 2 },
        ]
        .into_iter()
        .filter(|_| lens)
        {
            let tracer = DepthOfField {
                lens_samples,
                ..DepthOfField::default()
            };
            let label = format!("depth-of-field {lens_samples:?}");
            let (scene, settings) = (&scene, &settings);
            renders.push((
                label,
                Box::new(move || whitted::render_with(&tracer, scene, settings, Progress::Quiet)),
            ));
        }
        // Chapter 5's differ only where something moves: each time
        // scheme, and one instant per pixel.
        let moving = scene.required_chapter() == 5;
        for (time_scheme, time_samples) in [
            (TimeScheme::Decorrelated, None),
            (TimeScheme::SharedPattern, None),
            (TimeScheme::Decorrelated, Some(1)),
        ]
        .into_iter()
        .filter(|_| moving)
        {
            let tracer = MotionBlur {
                time_scheme,
                time_samples,
                ..MotionBlur::default()
            };
            let label = format!("motion-blur {time_scheme:?} {time_samples:?}");
            let (scene, settings) = (&scene, &settings);
            renders.push((
                label,
                Box::new(move || {
                    motion_blur::render_with(&tracer, scene, settings, Progress::Quiet)
                }),
            ));
        }
        for (label, render) in &renders {
            let one = on_threads(1, render);
            let two = on_threads(2, render);
            assert!(
                exr_bytes(&one) == exr_bytes(&two) && one.rays == two.rays,
                "{name} with {label}, {sampler}: 1 and 2 threads differ"
            );
        }
    }
}

/// The binaries' default from chapter 2 on, Sobol points with adaptive spp,
/// on the scene in `file` (chapter 5's tracer renders every chapter's scene
/// as that chapter does): its pilot and second pass give the same bytes
/// and rays on one thread and on two, at a power of two and at a square.
fn the_default_adaptive_render_agrees_on_one_and_two_threads(file: &str) {
    let scene = scene(file);
    let defaults = SamplingDefaults::SOBOL_ADAPTIVE;
    for spp in [8, 9] {
        let settings = RenderSettings {
            width: 48,
            height: 36,
            spp,
            sampler: defaults.sampler,
            seed: 1234,
            max_depth: scene.settings.max_depth.min(4),
            ..scene.settings
        };
        let settings = defaults.apply(settings, None);
        assert!(settings.adaptive_spp, "{file}");
        let render = || motion_blur::render(&scene, &settings, Progress::Quiet);
        let (one, two) = (on_threads(1, render), on_threads(2, render));
        assert!(
            exr_bytes(&one) == exr_bytes(&two) && one.rays == two.rays,
            "{file}, Sobol adaptive at {spp} spp: 1 and 2 threads differ"
        );
    }
}

#[test]
fn the_default_adaptive_render_gives_identical_bytes_on_one_and_two_threads() {
    for file in [
        "whitted.toml",
        "soft-shadows.toml",
        "rough-reflection.toml",
        "depth-of-field.toml",
        "motion-soft-shadows.toml",
    ] {
        the_default_adaptive_render_agrees_on_one_and_two_threads(file);
    }
}

#[test]
fn one_and_two_threads_give_identical_bytes_for_whitted() {
    one_and_two_threads_agree("whitted", "whitted.toml");
}

#[test]
fn one_and_two_threads_give_identical_bytes_for_soft_shadows() {
    one_and_two_threads_agree("soft", "soft-shadows.toml");
}

#[test]
fn one_and_two_threads_give_identical_bytes_for_rough_reflection() {
    one_and_two_threads_agree("rough", "rough-reflection.toml");
}

#[test]
fn one_and_two_threads_give_identical_bytes_for_the_thin_lens() {
    one_and_two_threads_agree("lens", "depth-of-field.toml");
}

#[test]
fn one_and_two_threads_give_identical_bytes_for_the_screen_lens() {
    one_and_two_threads_agree("screen lens", "dof-seed-128.toml");
}

#[test]
fn one_and_two_threads_give_identical_bytes_for_motion_blur() {
    one_and_two_threads_agree("motion", "motion-soft-shadows.toml");
}

#[test]
fn a_different_seed_changes_the_image() {
    // Otherwise the test above would prove nothing.
    let scene = scene("soft-shadows.toml");
    let settings = RenderSettings {
        width: 48,
        height: 36,
        spp: 4,
        seed: 1234,
        ..scene.settings
    };
    let render = |seed| {
        soft_shadows::render(
            &scene,
            &RenderSettings { seed, ..settings },
            Progress::Quiet,
        )
    };
    assert_ne!(render(1234).film.pixels, render(4321).film.pixels);
}
