//! `--variance`: the render as independently seeded batches (chapter 1;
//! the batch-means method of `common::check::batch_means`).
//!
//! The variance of a pixel's own samples overstates the error of a
//! stratified or Sobol estimate many times over, so a z-test built on it
//! would let real bias through. The spread of the means of 16 independently
//! seeded batches is honest for every sampler.

use crate::check::{BATCHES, try_render_in_batches};
use crate::film::SampleRepairs;
use crate::render::{Progress, RayCounts, Render, RenderSettings};
use crate::scene::Scene;

/// With `--variance`, the render is [`BATCHES`] batches: each must be a
/// valid render of `spp / BATCHES` samples.
pub(super) fn check_batches(settings: &RenderSettings) -> Result<(), String> {
    let batch = RenderSettings {
        spp: settings.spp / BATCHES,
        ..*settings
    };
    if !settings.spp.is_multiple_of(BATCHES) {
        return Err(format!(
            "--variance renders {BATCHES} independently seeded batches, so spp must be a \
             multiple of {BATCHES}, got {}",
            settings.spp
        ));
    }
    batch.check().map_err(|message| {
        format!(
            "--variance renders {BATCHES} batches of spp/{BATCHES} = {} samples each: {message}",
            batch.spp
        )
    })
}

/// The render as [`BATCHES`] independently seeded batches, with the
/// batch-means variance (`common::check::batch_means`) and every batch's
/// rays.
pub(super) fn render_batched<R>(
    scene: &Scene,
    settings: &RenderSettings,
    render: &R,
) -> Result<Render, String>
where
    R: Fn(&Scene, &RenderSettings, Progress) -> Result<Render, String>,
{
    let mut rays = RayCounts::default();
    let mut repairs = SampleRepairs::default();
    // The first batch's failure (the chapter refusing its flags, a film
    // the system will not grant) ends the render with its message.
    let film = try_render_in_batches(settings, BATCHES, |batch| {
        let render = render(scene, batch, Progress::Quiet)?;
        rays += render.rays;
        repairs += render.repairs;
        Ok(render.film)
    })?;
    Ok(Render {
        film,
        rays,
        repairs,
        sample_counts: None,
    })
}
