//! The tolerant reference test of chapter 1: renders at 64 spp compared,
//! statistically, with converged 4096-spp references stored in
//! `tests/references/` (see `common::check`). Any correct Whitted tracer
//! passes, whatever its sampling details; regenerate the references with
//! `DRT_WRITE_REFERENCES=1 cargo test -p whitted --test reference`.

use common::check::{check_against_reference, reference_test_settings};
use common::render::Progress;
use common::scene::Scene;
use std::path::Path;

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn load_scene(scene_file: &str) -> Scene {
    Scene::load(&manifest().join("../../scenes").join(scene_file)).unwrap_or_else(|e| panic!("{e}"))
}

fn check(scene_file: &str, name: &str) {
    let manifest = manifest();
    let scene = load_scene(scene_file);
    let (settings, reference_settings) = reference_test_settings(&scene.settings);
    let render = whitted::render(&scene, &settings, Progress::Quiet);
    let result = check_against_reference(
        name,
        &render.film,
        &manifest.join("tests/references"),
        &Path::new(env!("CARGO_TARGET_TMPDIR")).join("reference-failures"),
        || whitted::render(&scene, &reference_settings, Progress::Quiet).film,
    );
    match result {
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
    use common::math::Vec3A;
    use whitted::{ShadingPoint, TraceContext, Tracer, Whitted};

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

    let manifest = manifest();
    let scene = load_scene("whitted.toml");
    let render = whitted::render_with(
        &TooBright,
        &scene,
        &reference_test_settings(&scene.settings).0,
        Progress::Quiet,
    );
    let result = check_against_reference(
        "whitted",
        &render.film,
        &manifest.join("tests/references"),
        &Path::new(env!("CARGO_TARGET_TMPDIR")).join("reference-failures-expected"),
        || unreachable!("references are only written by the tests above"),
    );
    let report = result.expect_err("a 5% brighter image must fail");
    assert!(report.contains("z-test pass rate"), "{report}");
}
