//! Chapter 2's shadow rays where rounding decides, a rectangle light flush
//! with the ceiling it is set in, and where a light reaches no point.

use common::render::Progress;
use common::sampling::{ShadowJitter, ShadowPattern};
use common::scene::Scene;
use soft_shadows::{Estimator, LightSampling, SoftShadows};
use std::path::Path;

fn scene_from(text: &str) -> Scene {
    Scene::parse(text, Path::new("inline.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// Renders `with` and `without` (the same scene but for the surface the
/// light is set in) by every light-sampling strategy, and checks that the
/// light reaches more than `min_lit` pixels and that the surface darkens
/// none of them.
fn assert_the_surface_blocks_nothing(with: &Scene, without: &Scene, min_lit: usize) {
    let settings = with.settings;
    for light_sampling in LightSampling::ALL {
        let tracer = SoftShadows {
            light_sampling,
            ..SoftShadows::default()
        };
        let a = whitted::render_with(&tracer, with, &settings, Progress::Quiet).film;
        let b = whitted::render_with(&tracer, without, &settings, Progress::Quiet).film;
        let lit = b.pixels.iter().filter(|p| p.x > 0.01).count();
        assert!(
            lit > min_lit,
            "{light_sampling:?}: the light must reach the scene: {lit} lit pixels"
        );
        let speckles = a
            .pixels
            .iter()
            .zip(&b.pixels)
            .filter(|(pa, pb)| (**pa - **pb).abs().max_element() > 1e-6 * pb.max_element())
            .count();
        assert_eq!(
            speckles, 0,
            "{light_sampling:?}: pixels darkened by the surface the light is set in"
        );
    }
}

/// A rectangle light set flush into a ceiling plane, over a floor and a
/// sphere. Every light sample lies on the ceiling, so each shadow ray ends
/// exactly on it; the ceiling is lit at a cosine of zero and must block
/// nothing, so the image with the ceiling equals the image without it,
/// pixel for pixel, for both sampling strategies. Before shadow rays
/// stopped short of the light, rounding let the ceiling block a share of
/// them: dark speckles and lost energy. (The camera looks down and sees
/// neither the ceiling nor the light, whose camera-ray hits on the shared
/// plane are another matter.)
#[test]
fn a_ceiling_flush_with_the_light_blocks_nothing() {
    let text = r#"
background = 0
[render]
width = 40
height = 30
spp = 4
[camera]
eye = [0.0, 1.0, -4.0]
look_at = [0.0, 0.0, 0.0]
fov = 40
[materials.white]
albedo = 0.8
[[planes]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "white"
[[planes]]
point = [0.0, 2.0, 0.0]
normal = [0.0, -1.0, 0.0]
material = "white"
[[spheres]]
center = [0.5, 0.4, 0.5]
radius = 0.4
material = "white"
[[rectangle_lights]]
corner = [-0.75, 2.0, -0.5]
edge_u = [1.5, 0.0, 0.0]
edge_v = [0.0, 0.0, 1.0]
radiance = 5
"#;
    let with_ceiling = scene_from(text);
    let mut without_ceiling = with_ceiling.clone();
    without_ceiling.planes.truncate(1);
    assert_the_surface_blocks_nothing(&with_ceiling, &without_ceiling, 300);
}

/// A light that reaches no point changes nothing: with a second rectangle
/// light under the floor, facing down, away from every point of the scene,
/// the 2005 project's 16 shadow rays per point give the same image, byte
/// for byte, as without it. `rectangle_light` skips such a light before
/// its pattern draws anything, so the lights after it get the same random
/// numbers; a light that spent its 16 draws on zeros would leave the
/// expectation alone but change every later draw, and so the image.
#[test]
fn a_light_facing_away_from_every_point_changes_no_pixel() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/soft-shadows.toml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let facing_away = "[[rectangle_lights]]\ncorner = [-1.0, -5.0, -1.0]\n\
                       edge_u = [2.0, 0.0, 0.0]\nedge_v = [0.0, 0.0, 2.0]\nradiance = 10\n\n";
    let first_light = text
        .find("[[rectangle_lights]]")
        .expect("the scene has a light");
    let with_it = format!(
        "{}{facing_away}{}",
        &text[..first_light],
        &text[first_light..]
    );
    let (alone, with_it) = (scene_from(&text), scene_from(&with_it));
    assert_eq!(
        with_it.rectangle_lights.len(),
        alone.rectangle_lights.len() + 1
    );
    let settings = common::render::RenderSettings {
        width: 32,
        height: 24,
        spp: 4,
        ..alone.settings
    };
    let tracer = SoftShadows {
        estimator: Estimator::ShadowRays(ShadowPattern::new(ShadowJitter::RandomJitter, 4, 3)),
        ..SoftShadows::default()
    };
    let render = |scene: &Scene| whitted::render_with(&tracer, scene, &settings, Progress::Quiet);
    let (alone, with_it) = (render(&alone), render(&with_it));
    assert!(
        alone.film.pixels == with_it.film.pixels,
        "the light facing away changed the image"
    );
    assert_eq!(alone.rays, with_it.rays);
}

/// A tilted rectangle light set flush into a tilted ceiling 30 km from the
/// origin, over a sphere. There a light sample `corner + u e_u + v e_v`
/// carries rounding of a few millimetres (an ulp of 3·10⁴ is 2 mm), enough
/// to put it off the wall's plane by more than the relative margin of
/// [`whitted::SHADOW_EPSILON`] leaves at 3 m. The occlusion test stops short
/// by that rounding too, so the ceiling blocks nothing: the sphere is the
/// same with the ceiling as without, pixel for pixel. (The camera sees
/// neither the ceiling nor the light.)
#[test]
fn a_tilted_light_flush_with_a_far_ceiling_blocks_nothing() {
    let text = r#"
background = 0
[render]
width = 48
height = 36
spp = 4
[camera]
eye = [30000.0, 1.5, 29996.0]
look_at = [30000.0, 0.5, 30000.0]
fov = 25
[materials.white]
albedo = 0.8
[[spheres]]
center = [30000.0, 0.5, 30000.0]
radius = 0.5
material = "white"
[[planes]]
point = [29999.5, 3.0, 29999.0]
normal = [0.0, -1.0, 0.3]
material = "white"
[[rectangle_lights]]
corner = [29999.5, 3.0, 29999.0]
edge_u = [1.0, 0.0, 0.0]
edge_v = [0.0, 0.21, 0.7]
radiance = 5
"#;
    let with_ceiling = scene_from(text);
    let mut without_ceiling = with_ceiling.clone();
    without_ceiling.planes.clear();
    assert_the_surface_blocks_nothing(&with_ceiling, &without_ceiling, 100);
}
