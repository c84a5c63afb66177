//! The parallel render loop (chapter 1).
//!
//! Rows of the image are rendered in parallel with rayon. Inside a pixel, a
//! [`PixelSampler`] places `spp` camera samples (by default stratified on a
//! `k × k` grid); each sample's film position is handed to the chapter's
//! tracer together with the sampler, from which the tracer draws every
//! further dimension its path needs, and the radiances are averaged on the
//! [`Film`]. Randomness is seeded per pixel, so the image does not depend
//! on the thread count.

mod adaptive;
mod counters;
mod defaults;
mod settings;

pub use adaptive::pilot_spp;
pub use counters::RayCounts;
pub use defaults::SamplingDefaults;
pub use settings::{
    GlossSettings, MAX_DEPTH, MAX_DIMENSION, MAX_GLOSS_RAYS, MAX_LENS_SAMPLES, MAX_PIXELS,
    MAX_SHADOW_RAYS, MAX_SPP, MotionSettings, RenderSettings, SoftShadowSettings, TimeScheme,
    allowed_values, check_lens_samples,
};

use crate::film::{Film, PixelAccumulator, SampleRepairs};
use crate::math::{Vec2, Vec3A};
use crate::sampling::PixelSampler;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

/// A finished render: the film and the rays it took.
#[derive(Clone, Debug)]
pub struct Render {
    /// The image.
    pub film: Film,
    /// Rays cast, by kind.
    pub rays: RayCounts,
    /// Samples the film had to repair to keep every pixel finite (none in
    /// any ordinary scene; see [`SampleRepairs`]).
    pub repairs: SampleRepairs,
    /// Each pixel's number of samples, row-major, where they differ from
    /// pixel to pixel (`--adaptive-spp`); `None` when every pixel took spp.
    pub sample_counts: Option<Vec<u32>>,
}

/// Whether to draw a progress bar on stderr.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Progress {
    /// Draw a bar (only if stderr is a terminal).
    Bar,
    /// Draw nothing.
    Quiet,
}

// ANCHOR: render_loop
/// Renders an image: `radiance` maps a camera sample's film position (in
/// pixels: pixel (x, y) covers `[x, x+1) × [y, y+1)`) to the radiance it
/// sees, drawing the sample's further dimensions from the sampler it is
/// given and counting the rays it casts. For images known to fit in
/// memory (tests, figures): a film that cannot be allocated panics;
/// [`try_render`] says so instead.
pub fn render<F>(settings: &RenderSettings, progress: Progress, radiance: F) -> Render
where
    F: Fn(Vec2, &mut PixelSampler, &mut RayCounts) -> Vec3A + Sync,
{
    try_render(settings, progress, radiance).unwrap_or_else(|message| panic!("{message}"))
}

/// [`render`], or a message if the film cannot be allocated. The film is
/// allocated first, before any work, and each row is rendered straight
/// into it: the render holds one copy of the image, not a copy per row as
/// well while the rows are gathered.
pub fn try_render<F>(
    settings: &RenderSettings,
    progress: Progress,
    radiance: F,
) -> Result<Render, String>
where
    F: Fn(Vec2, &mut PixelSampler, &mut RayCounts) -> Vec3A + Sync,
{
    if settings.adaptive_spp {
        return adaptive::render(settings, progress, radiance);
    }
    let (width, height) = (settings.width, settings.height);
    let mut film = Film::try_black(width, height)?;
    let bar = progress_bar(height as u64, progress);
    let rows = film.pixels.par_chunks_mut(width as usize);
    let variance_rows = film.variance.par_chunks_mut(width as usize);
    let (rays, repairs) = rows
        .zip(variance_rows)
        .enumerate()
        .map(|(y, (means, variances))| {
            let y = y as u32;
            let mut rays = RayCounts::default();
            let mut repairs = SampleRepairs::default();
            // One sampler per row: its buffers are reused for every pixel.
            let mut sampler = PixelSampler::with_overrides(
                settings.sampler,
                settings.sampler_overrides,
                settings.spp,
                settings.seed,
            );
            for (x, (mean, variance)) in (0..width).zip(means.iter_mut().zip(variances)) {
                // ANCHOR: pixel_samples
                sampler.start_pixel(x, y);
                let mut pixel = PixelAccumulator::default();
                let corner = Vec2::new(x as f32, y as f32);
                for index in 0..settings.spp {
                    let film = corner + sampler.start_sample(index);
                    pixel.add(repairs.finite(radiance(film, &mut sampler, &mut rays)));
                }
                (*mean, *variance) = pixel.finish();
                // ANCHOR_END: pixel_samples
            }
            bar.inc(1);
            (rays, repairs)
        })
        // Counts are integers: their sum does not depend on the order.
        .reduce(Default::default, |a, b| (a.0 + b.0, a.1 + b.1));
    bar.finish_and_clear();
    Ok(Render {
        film,
        rays,
        repairs,
        sample_counts: None,
    })
}
// ANCHOR_END: render_loop

fn progress_bar(rows: u64, progress: Progress) -> ProgressBar {
    if progress == Progress::Quiet {
        return ProgressBar::hidden();
    }
    // indicatif draws nothing when stderr is not a terminal. No ETA: rows
    // of sky cost almost nothing and rows of glass a great deal, so time per
    // row so far says little about the rows left. The line fits in 60
    // columns (30 for the bar, at most 26 for "16384/16384 rows, 00:00:00").
    let bar = ProgressBar::with_draw_target(Some(rows), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template("{bar:30} {pos}/{len} rows, {elapsed}") {
        bar.set_style(style);
    }
    bar
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::{Dimension, SamplerKind};

    fn settings(sampler: SamplerKind) -> RenderSettings {
        RenderSettings {
            width: 24,
            height: 16,
            spp: 4,
            sampler,
            seed: 3,
            ..RenderSettings::default()
        }
    }

    /// The film position, a few more dimensions and the tracer's own draws,
    /// in one colour.
    fn fingerprint(film: Vec2, sampler: &mut PixelSampler, _: &mut RayCounts) -> Vec3A {
        let light = sampler.next_2d(Dimension::Light);
        let gloss = sampler.next_2d(Dimension::Gloss);
        let time = sampler.next_1d(Dimension::Time);
        Vec3A::new(
            film.x + 3.0 * film.y + light.x,
            light.y + gloss.x + 5.0 * gloss.y,
            7.0 * time + sampler.tracer_rng().uniform(),
        )
    }

    #[test]
    fn every_sampler_gives_the_same_image_on_any_number_of_threads() {
        for (sampler, adaptive) in SamplerKind::ALL
            .into_iter()
            .flat_map(|s| [(s, false), (s, true)])
        {
            let settings = RenderSettings {
                adaptive_spp: adaptive,
                spp: 16,
                ..settings(sampler)
            };
            let on_threads = |threads| {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .expect("thread pool");
                pool.install(|| render(&settings, Progress::Quiet, fingerprint))
            };
            assert_eq!(
                on_threads(1).film,
                on_threads(3).film,
                "{sampler}, adaptive {adaptive}"
            );
        }
    }

    #[test]
    fn film_positions_lie_in_their_pixel() {
        for (sampler, adaptive) in SamplerKind::ALL
            .into_iter()
            .flat_map(|s| [(s, false), (s, true)])
        {
            let settings = RenderSettings {
                adaptive_spp: adaptive,
                ..settings(sampler)
            };
            let film = render(&settings, Progress::Quiet, |film, _, _| {
                Vec3A::new(film.x, film.y, 0.0)
            })
            .film;
            for y in 0..film.height {
                for x in 0..film.width {
                    // The mean film position of a pixel's samples lies inside it.
                    let mean = film.pixel(x, y);
                    assert!(mean.x > x as f32 && mean.x < (x + 1) as f32, "{sampler}");
                    assert!(mean.y > y as f32 && mean.y < (y + 1) as f32, "{sampler}");
                }
            }
        }
    }
}
