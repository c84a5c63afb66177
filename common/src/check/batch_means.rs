//! An honest per-pixel variance for any sampler: batch means (chapter 1's
//! reference tests; every chapter's, and `--variance`, use it).
//!
//! The variance a film keeps is the sample variance of a pixel's samples
//! divided by their count. That is the variance of the mean only if the
//! samples are independent. Stratified and Sobol samples are not, by
//! design: their mean is far more accurate than independent samples'
//! (measured: the independent-sample formula overstated the error 10 to
//! 1000 times, rms z of 0.05 to 0.17), so a z-test built on it lets real
//! bias through.
//!
//! Batch means (e.g. Law and Kelton, "Simulation Modeling and Analysis",
//! §9.5.3) instead renders the pixel's samples as `B` batches with
//! independent seeds. Each batch's mean is one independent estimate of the
//! pixel, made by whatever sampler the settings name, so the sample
//! variance of the `B` batch means over `B` is an unbiased estimate of the
//! variance of their average, the image that is tested. With `B` batches
//! `z` follows Student's t with `B − 1` degrees of freedom rather than a
//! normal; [`BATCHES`] = 16 keeps its tails close to the normal's.

use crate::film::Film;
use crate::math::Vec3A;
use crate::memory;
use crate::render::RenderSettings;
use glam::DVec3;

/// The number of independently seeded batches per image.
pub const BATCHES: u32 = 16;

/// The seed of batch `batch` of a render seeded `seed`: distinct for every
/// batch and seed, and unrelated to seeds the user might pick (a SplitMix64
/// finaliser of the pair).
pub fn batch_seed(seed: u64, batch: u32) -> u64 {
    let mut z = seed
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(u64::from(batch) + 1);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Renders `settings` as `batches` batches of `settings.spp / batches`
/// samples per pixel (at least one), each with its own [`batch_seed`], by
/// calling `render_batch` with each batch's settings. Returns the average
/// of the batch images, with the variance of that average estimated from
/// the spread of the batch means: honest for any sampler.
///
/// A chapter's test can use it in a few lines:
/// `render_in_batches(&settings, BATCHES, |batch| render(&scene, batch, Progress::Quiet).film)`.
pub fn render_in_batches(
    settings: &RenderSettings,
    batches: u32,
    mut render_batch: impl FnMut(&RenderSettings) -> Film,
) -> Film {
    try_render_in_batches(settings, batches, |batch| Ok(render_batch(batch)))
        .unwrap_or_else(|message| panic!("{message}"))
}

/// [`render_in_batches`] for a batch render that can fail (a chapter
/// refusing its flags, a film the system will not grant), returning its
/// first failure; `--variance` renders this way. The running means and
/// the image they end in are asked for before the first batch, so that a
/// render that cannot have their memory is refused before any work.
pub fn try_render_in_batches(
    settings: &RenderSettings,
    batches: u32,
    mut render_batch: impl FnMut(&RenderSettings) -> Result<Film, String>,
) -> Result<Film, String> {
    assert!(batches >= 2, "batch means need at least two batches");
    let (width, height) = (settings.width, settings.height);
    let count = width as usize * height as usize;
    let refused = |_| {
        let bytes = count as u64 * (2 * std::mem::size_of::<DVec3>()) as u64;
        memory::refusal(
            &format!("the batch means of {width}x{height} pixels"),
            bytes,
        )
    };
    let mut mean = memory::try_filled(count, DVec3::ZERO).map_err(refused)?;
    let mut squared_deviations = memory::try_filled(count, DVec3::ZERO).map_err(refused)?;
    let mut image = Film::try_black(width, height)?;
    for batch in 0..batches {
        let batch_settings = RenderSettings {
            spp: (settings.spp / batches).max(1),
            seed: batch_seed(settings.seed, batch),
            ..*settings
        };
        let film = render_batch(&batch_settings)?;
        assert_eq!(
            (film.width, film.height),
            (width, height),
            "every batch has the render's size"
        );
        // Welford's update, per pixel, in f64 (as in `film`).
        let count = f64::from(batch + 1);
        for ((m, s), pixel) in mean
            .iter_mut()
            .zip(&mut squared_deviations)
            .zip(&film.pixels)
        {
            let value = pixel.as_dvec3();
            let delta = value - *m;
            *m += delta / count;
            *s += delta * (value - *m);
        }
    }
    let b = f64::from(batches);
    // Saturate where the mean is finite, as the film does.
    let saturate = |v: f64, m: f64| {
        if m.is_finite() {
            v.min(f32::MAX as f64)
        } else {
            v
        }
    };
    let pixels = image.pixels.iter_mut().zip(&mut image.variance);
    for ((pixel, variance), (m, s)) in pixels.zip(mean.iter().zip(&squared_deviations)) {
        *pixel = Vec3A::from(m.as_vec3());
        let v = *s / (b - 1.0) / b;
        *variance = Vec3A::new(
            saturate(v.x, m.x) as f32,
            saturate(v.y, m.y) as f32,
            saturate(v.z, m.z) as f32,
        );
    }
    Ok(image)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::PixelRng;

    /// Batches whose pixels are `value + noise` with a known spread: the
    /// image is the batches' average and its variance is the spread of the
    /// batch means over `B`, here `σ² / B` on average. A pixel-by-pixel
    /// average of the variance over many pixels pins it to within a few
    /// percent (4000 pixels, 15 degrees of freedom each: relative standard
    /// error 1.8%; the bound is five of those).
    #[test]
    fn the_variance_is_that_of_the_batch_average() {
        let settings = RenderSettings {
            width: 100,
            height: 40,
            spp: 32,
            seed: 3,
            ..RenderSettings::default()
        };
        let sigma = 0.1f64;
        let mut seeds = Vec::new();
        let film = render_in_batches(&settings, BATCHES, |batch| {
            assert_eq!(batch.spp, 2, "32 samples in 16 batches");
            seeds.push(batch.seed);
            let mut rng = PixelRng::for_pixel(batch.seed, 0, 0);
            let pixels = (0..batch.width * batch.height)
                .map(|_| {
                    // A uniform of variance 1/12, scaled to sigma.
                    let noise = (rng.uniform() as f64 - 0.5) * (12.0f64).sqrt() * sigma;
                    Vec3A::splat((1.0 + noise) as f32)
                })
                .collect();
            Film {
                width: batch.width,
                height: batch.height,
                variance: vec![Vec3A::ZERO; (batch.width * batch.height) as usize],
                pixels,
            }
        });
        seeds.sort_unstable();
        seeds.dedup();
        assert_eq!(
            seeds.len(),
            BATCHES as usize,
            "every batch has its own seed"
        );
        let n = film.pixels.len() as f64;
        let mean_variance = film.variance.iter().map(|v| v.x as f64).sum::<f64>() / n;
        let expected = sigma * sigma / f64::from(BATCHES);
        assert!(
            (mean_variance / expected - 1.0).abs() < 0.09,
            "mean variance {mean_variance}, expected {expected}"
        );
        let mean = film.pixels.iter().map(|p| p.x as f64).sum::<f64>() / n;
        assert!((mean - 1.0).abs() < 1e-3, "mean {mean}");
    }

    #[test]
    fn batch_seeds_differ_from_the_seed_and_each_other() {
        let seeds: Vec<u64> = (0..4).map(|b| batch_seed(7, b)).collect();
        assert!(!seeds.contains(&7));
        assert!(seeds.windows(2).all(|w| w[0] != w[1]));
        assert_ne!(batch_seed(7, 0), batch_seed(8, 0));
    }
}
