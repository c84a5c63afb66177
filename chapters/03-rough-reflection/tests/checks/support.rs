//! What several of chapter 3's checks share: reading a scene of `scenes/`,
//! and chapter 1's scene with its mirror and glass made rough lobes.

use common::scene::Scene;
use std::path::Path;

/// The scene `scenes/NAME`, parsed, and its text.
pub fn scene_file(name: &str) -> (Scene, String) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let scene = Scene::parse(&text, &path).unwrap_or_else(|e| panic!("{e}"));
    (scene, text)
}

/// `whitted_text` (chapter 1's `scenes/whitted.toml`, perhaps edited) with
/// every mirror and glass lobe at exponent 10⁶: a few milliradians wide,
/// so that chapter 3 should render what chapter 1 renders of the text.
pub fn with_sharp_lobes(whitted_text: &str) -> Scene {
    let rough_text = whitted_text
        .replace("mirror = 0.85", "mirror = 0.85\nmirror_exponent = 1e6")
        .replace(
            "fresnel = true",
            "fresnel = true\nmirror_exponent = 1e6\ntransmission_exponent = 1e6",
        );
    let rough = Scene::parse(&rough_text, Path::new("whitted-rough.toml"))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(rough.required_chapter(), 3, "the lobes must be rough");
    rough
}
