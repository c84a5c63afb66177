//! Scenes whose every value is a finite `f32` but whose radiance is not:
//! values that add or multiply past `f32::MAX`. Each chapter's render must
//! still give finite pixels, by saturating such samples, and count them
//! (`common::film::SampleRepairs`), so that the binary can warn.
//!
//! The three kinds the bad-input hunt found: two radiances that sum past
//! the range, a strong point light close to a surface (`I cos θ / r²`),
//! and a Phong highlight whose normalisation `(n + 2) / 2π` lifts a strong
//! light past it.

use crate::every_scene::CHAPTERS;
use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use std::path::Path;

/// A background and an ambient term of 3e38 each, seen in a mirror: 6e38.
const SUMMED: &str = "
background = 3e38
[camera]
eye = [0, 0, -5]
look_at = [0, 0, 0]
fov = 40
[materials.m]
mirror = 1
ambient = 3e38
[[spheres]]
center = [0, 0, 0]
radius = 1
material = \"m\"
";

/// A light of 2e37 W/sr 5 cm above a white floor: an irradiance of 8e39.
const NEAR_LIGHT: &str = "
[camera]
eye = [0, 0.5, 0]
look_at = [0, 0, 0]
up = [0, 0, 1]
fov = 40
[materials.m]
albedo = 1
[[planes]]
point = [0, 0, 0]
normal = [0, 1, 0]
material = \"m\"
[[point_lights]]
position = [0, 0.05, 0]
intensity = 2e37
";

/// A light of 1e37 W/sr 1.4 m away, in the highlight of exponent 1000.
const HIGHLIGHT: &str = "
[camera]
eye = [0, 1, -1]
look_at = [0, 0, 0]
fov = 30
[materials.m]
specular = 1
exponent = 1000
[[planes]]
point = [0, 0, 0]
normal = [0, 1, 0]
material = \"m\"
[[point_lights]]
position = [0, 1, 1]
intensity = 1e37
";

#[test]
fn radiance_past_f32s_range_is_saturated_and_counted_by_every_chapter() {
    for (name, text) in [
        ("summed", SUMMED),
        ("near light", NEAR_LIGHT),
        ("highlight", HIGHLIGHT),
    ] {
        let scene = Scene::parse(text, Path::new("too-bright.toml"))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let settings = RenderSettings {
            width: 32,
            height: 24,
            spp: 16,
            ..scene.settings
        };
        for (chapter, render) in CHAPTERS {
            let render = render(&scene, &settings, Progress::Quiet);
            let label = format!("{name}, chapter {chapter}");
            let film = &render.film;
            assert!(
                film.pixels
                    .iter()
                    .chain(&film.variance)
                    .all(|p| p.is_finite()),
                "{label}: a pixel or its variance is not finite"
            );
            assert!(
                render.repairs.saturated > 0,
                "{label}: no sample overflowed, so the scene no longer tests the repair"
            );
            assert_eq!(render.repairs.undefined, 0, "{label}: NaN samples");
            // A saturated sample counts as f32::MAX, so its pixel's mean is
            // at least that over the samples per pixel.
            let floor = f32::MAX / settings.spp as f32;
            assert!(
                film.pixels.iter().any(|p| p.max_element() >= floor),
                "{label}: no pixel holds a saturated sample's share"
            );
        }
    }
}
