//! `--variance`: the render as independently seeded batches (chapter 1;
//! the batch-means method of `common::check::batch_means`).
//!
//! The variance of a pixel's own samples overstates the error of a
//! stratified or Sobol estimate many times over, so a z-test built on it
//! would let real bias through. The spread of the means of 16 independently
//! seeded batches is honest for every sampler.

use crate::check::{BATCHES, render_in_batches};
use crate::film::{Film, SampleRepairs};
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
    let mut refused = None;
    let film = render_in_batches(settings, BATCHES, |batch| {
        match render(scene, batch, Progress::Quiet) {
            Ok(render) => {
                rays += render.rays;
                repairs += render.repairs;
                render.film
            }
            Err(message) => {
                // The chapter refused its flags: no batch renders, and the
                // message is returned below.
                refused.get_or_insert(message);
                Film::black(batch.width, batch.height)
            }
        }
    });
    match refused {
        Some(message) => Err(message),
        None => Ok(Render {
            film,
            rays,
            repairs,
            sample_counts: None,
        }),
    }
}
