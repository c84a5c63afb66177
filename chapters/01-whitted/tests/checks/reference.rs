//! The tolerant reference test of chapter 1: renders at 256 spp compared,
//! statistically, with converged 4096-spp references stored in
//! `tests/references/` (see `common::check`). Any correct Whitted tracer
//! passes, whatever its sampling details; regenerate the references with
//! `DRT_WRITE_REFERENCES=1 cargo test -p whitted --test checks reference::`.

use common::check::{BATCHES, check_against_reference, reference_test_settings, render_in_batches};
use common::film::Film;
use common::math::Vec3A;
use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use common::stats::TRIMMED_FRACTION;
use std::path::Path;
use whitted::Tracer;

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn load_scene(scene_file: &str) -> Scene {
    Scene::load(&manifest().join("../../scenes").join(scene_file)).unwrap_or_else(|e| panic!("{e}"))
}

/// `settings` rendered by `tracer` in independently seeded batches, so
/// that the film's variance is honest for any sampler.
fn render_batched(tracer: &impl Tracer, scene: &Scene, settings: &RenderSettings) -> Film {
    render_in_batches(settings, BATCHES, |batch| {
        whitted::render_with(tracer, scene, batch, Progress::Quiet).film
    })
}

/// Compares `scene` rendered by `tracer` with the reference `name`.
fn compare(
    tracer: &impl Tracer,
    scene: &Scene,
    name: &str,
    failures: &str,
) -> Result<String, String> {
    let (settings, reference_settings) = reference_test_settings(&scene.settings);
    let render = render_batched(tracer, scene, &settings);
    check_against_reference(
        name,
        &render,
        &manifest().join("tests/references"),
        &Path::new(env!("CARGO_TARGET_TMPDIR")).join(failures),
        || render_batched(&whitted::Whitted, scene, &reference_settings),
    )
}

fn check(scene_file: &str, name: &str) {
    match compare(
        &whitted::Whitted,
        &load_scene(scene_file),
        name,
        "reference-failures",
    ) {
        Ok(report) => println!("{report}"),
        Err(report) => panic!("{report}"),
    }
}

#[test]
fn whitted_homage_matches_its_reference() {
    check("whitted.toml", "whitted");
}

#[test]
fn textured_scene_matches_its_reference() {
    check("textured.toml", "textured");
}

#[test]
fn hard_cases_match_their_reference() {
    check("tests/hard_cases.toml", "hard_cases");
}

/// The check must be able to fail: a tracer whose direct light is only 5%
/// too bright (the size of a typical normalisation slip) is rejected.
#[test]
fn a_five_percent_error_fails_the_check() {
    use common::material::Material;
    use whitted::{ShadingPoint, TraceContext, Whitted};

    struct TooBright;
    impl Tracer for TooBright {
        type Previous = Whitted;
        fn previous(&self) -> &Whitted {
            &Whitted
        }
        fn direct_light(
            &self,
            point: &ShadingPoint,
            material: &Material,
            context: &mut TraceContext,
        ) -> Vec3A {
            Whitted.direct_light(point, material, context) * 1.05
        }
    }

    let scene = load_scene("whitted.toml");
    let report = compare(&TooBright, &scene, "whitted", "reference-failures-expected")
        .expect_err("a 5% brighter image must fail");
    assert!(report.contains("z-test pass rate"), "{report}");
}

/// Small changes to the scene that a learner's slip could make, each of
/// which the reference test must reject: a light 0.5% too bright, a sphere
/// radius 1% off, a light moved by 1 cm, a field of view 0.05° off. The
/// unchanged scene passes (`whitted_homage_matches_its_reference`).
#[test]
fn small_scene_changes_fail_the_check() {
    let scene = load_scene("whitted.toml");
    let mut mutants: Vec<(&str, Scene)> = Vec::new();
    let mut brighter = scene.clone();
    brighter.point_lights[0].intensity *= 1.005;
    mutants.push(("light intensity +0.5%", brighter));
    let mut larger = scene.clone();
    larger.spheres[0].shape.radius *= 1.01;
    mutants.push(("sphere radius +1%", larger));
    let mut moved = scene.clone();
    moved.point_lights[0].position.x += 0.01;
    mutants.push(("light moved 1 cm", moved));
    let mut wider = scene.clone();
    wider.camera.fov_degrees += 0.05;
    mutants.push(("fov +0.05 degrees", wider));
    for (label, mutant) in &mutants {
        match compare(
            &whitted::Whitted,
            mutant,
            "whitted",
            "reference-failures-expected",
        ) {
            Ok(report) => panic!("{label} passed the reference test: {report}"),
            Err(report) => println!("{label} rejected: {report}"),
        }
    }
}

/// The trimmed mean `z²` over the pixel-channels that are noisy in both
/// images (flat background has no variance and would dilute it).
fn noisy_trimmed_mean_z_squared(
    film: &Film,
    reference: &[Vec3A],
    reference_variance: &[Vec3A],
) -> f64 {
    let mut z_squared = Vec::new();
    for i in 0..reference.len() {
        for c in 0..3 {
            let (v, vr) = (film.variance[i][c] as f64, reference_variance[i][c] as f64);
            if v > 0.0 && vr > 0.0 {
                let difference = film.pixels[i][c] as f64 - reference[i][c] as f64;
                z_squared.push(difference * difference / (v + vr));
            }
        }
    }
    z_squared.sort_by(f64::total_cmp);
    let kept = &z_squared[..(z_squared.len() as f64 * TRIMMED_FRACTION) as usize];
    kept.iter().sum::<f64>() / kept.len() as f64
}

/// The batch-means variance is honest for every sampler: over the noisy
/// pixel-channels, the trimmed mean `z²` of a 256-spp render against the
/// reference is close to the 1.044 of Student's t with 15 degrees of
/// freedom (central 99%), for independent, stratified and Sobol samples
/// alike. The variance of one render's own samples is shown beside it: for
/// stratified and Sobol samples it overstates the error, and its mean `z²`
/// falls far below 1. Print the numbers with
/// `cargo test -p whitted --test checks reference::the_batch_variance_is_honest -- --nocapture`.
#[test]
fn the_batch_variance_is_honest_for_every_sampler() {
    use common::image_io::read_linear_image;
    use common::sampling::SamplerKind;
    let scene = load_scene("whitted.toml");
    let references = manifest().join("tests/references");
    let read = |file: &str| {
        read_linear_image(&references.join(file))
            .expect("reference")
            .2
    };
    let (reference, reference_variance) = (read("whitted.exr"), read("whitted.variance.exr"));
    for sampler in [
        SamplerKind::Independent,
        SamplerKind::Stratified,
        SamplerKind::Sobol,
    ] {
        let settings = RenderSettings {
            sampler,
            ..reference_test_settings(&scene.settings).0
        };
        let batched = render_batched(&whitted::Whitted, &scene, &settings);
        let honest = noisy_trimmed_mean_z_squared(&batched, &reference, &reference_variance);
        let single = whitted::render(&scene, &settings, Progress::Quiet).film;
        let naive = noisy_trimmed_mean_z_squared(&single, &reference, &reference_variance);
        println!(
            "{sampler:?}: trimmed rms z {:.3} with batch means, {:.3} with the samples' own variance",
            honest.sqrt(),
            naive.sqrt()
        );
        assert!(
            (0.85..1.25).contains(&honest),
            "{sampler:?}: mean z² {honest} with batch means"
        );
    }
}
