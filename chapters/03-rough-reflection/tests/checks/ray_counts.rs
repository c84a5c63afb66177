//! The rough lobes count the rays they cast, as chapter 1's perfect mirror
//! and glass do: the summary line's Mrays/s and the report's ray counts
//! rest on them. At exponent 10⁶ every lobe is a few milliradians wide, so
//! chapter 3 casts one reflected ray where chapter 1 casts its mirror ray
//! and one refracted ray where chapter 1 refracts, except for the few lobe
//! directions near a silhouette that leave on the wrong side of the surface
//! (no ray), and the tree below them. The counts must agree to 1%; a lobe
//! that cast its rays without counting them would report none.

use crate::support::{scene_file, with_sharp_lobes};
use common::check::snapshot_settings;
use common::render::{Progress, RenderSettings};
use rough_reflection::RoughReflection;

#[test]
fn sharp_lobes_count_as_many_rays_as_chapter_1s_mirror_and_glass() {
    let (perfect, text) = scene_file("whitted.toml");
    let rough = with_sharp_lobes(&text);
    let settings = RenderSettings {
        width: 64,
        height: 48,
        spp: 4,
        ..snapshot_settings(&perfect.settings)
    };
    let chapter_1 = whitted::render(&perfect, &settings, Progress::Quiet).rays;
    let chapter_3 = whitted::render_with(
        &RoughReflection::default(),
        &rough,
        &settings,
        Progress::Quiet,
    )
    .rays;
    for (kind, perfect, rough) in [
        ("reflection", chapter_1.reflection, chapter_3.reflection),
        ("refraction", chapter_1.refraction, chapter_3.refraction),
    ] {
        assert!(perfect > 1000, "the scene must cast {kind} rays: {perfect}");
        let relative = (rough as f64 - perfect as f64).abs() / perfect as f64;
        assert!(
            relative < 0.01,
            "{kind} rays: chapter 3 {rough}, chapter 1 {perfect}"
        );
    }
}
