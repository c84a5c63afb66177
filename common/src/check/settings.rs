//! The render settings of the checks, defined once for every chapter's
//! tests so that all chapters snapshot and compare alike.

use crate::render::RenderSettings;

/// A snapshot render: 64x48, 4 spp, seed 1; the scene's depth and sampler.
pub fn snapshot_settings(scene: &RenderSettings) -> RenderSettings {
    RenderSettings {
        width: 64,
        height: 48,
        spp: 4,
        seed: 1,
        ..*scene
    }
}

/// A reference test's render (48x36, 256 spp, seed 7) and the converged
/// reference it is compared with (4096 spp, an unrelated seed, so the two
/// share no random numbers). Both are rendered in
/// [`super::BATCHES`] = 16 batches (see [`super::render_in_batches`]):
/// 256 spp keeps 16 samples, a 4x4 stratification, in each batch, so that
/// batching costs little of the stratified estimate's accuracy and the
/// batch means are close to normal.
pub fn reference_test_settings(scene: &RenderSettings) -> (RenderSettings, RenderSettings) {
    let render = RenderSettings {
        width: 48,
        height: 36,
        spp: 256,
        seed: 7,
        ..*scene
    };
    let reference = RenderSettings {
        spp: 4096,
        seed: 1_000_003,
        ..render
    };
    (render, reference)
}
