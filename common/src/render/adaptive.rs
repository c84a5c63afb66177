//! Adaptive sampling: more samples where the image is noisy (`--adaptive-spp`;
//! the "Adaptive sampling" appendix).
//!
//! A uniform render gives every pixel the same `spp`, but the noise is not
//! spread evenly: a pixel of lit floor is almost exact after a few samples,
//! while a pixel on a penumbra or a silhouette is not after hundreds. The
//! mean squared error of the image is the mean of `σ_p² / n_p` over its
//! pixels (`σ_p²` the variance of one sample of pixel `p`, `n_p` its
//! samples); for a fixed total of samples it is smallest when `n_p` grows
//! with `σ_p` (Lagrange). Whitted (1980) already spent extra rays where
//! neighbouring samples disagreed; Lee, Redner and Uselton (1985) chose a
//! pixel's count from its samples' variance, for distributed ray tracing.
//!
//! The render takes two passes. A pilot pass gives every pixel a quarter of
//! the budget. Each pixel's share of the rest then follows the spread of
//! its eight *neighbours*' pilot samples pooled, not of its own: its count
//! is then independent of its own samples, so the pixel's average of all
//! its samples stays unbiased (a pixel whose own pilot decided its count
//! would keep sampling where its first samples happened to spread, and
//! stop where they happened to agree). Noise is smooth across the image,
//! so the neighbours are a good guide, and pooled they measure it even
//! from one pilot sample each (then it is how much neighbouring pixels
//! differ, Whitted's test). The second pass continues a Sobol pixel's
//! sequence, to a total that is a power of two (a complete net), and draws
//! a fresh set, seeded apart, for the other samplers.

use super::{Progress, Render, RenderSettings, progress_bar};
use crate::film::{Film, Moments, PixelAccumulator, SampleRepairs};
use crate::math::{Vec2, Vec3A};
use crate::memory::{self, Refused};
use crate::render::RayCounts;
use crate::sampling::{PixelSampler, derive_seed};
use rayon::prelude::*;
use std::ops::Range;

/// The seed purpose of the second pass's samplers.
const SECOND_PASS_PURPOSE: u64 = 0xada9;

/// Every pixel keeps at least this fraction of the mean spread as its
/// score, so that no pixel whose neighbours all looked flat by chance is
/// left with its pilot alone.
const SCORE_FLOOR: f64 = 0.1;

/// No pixel takes more than this many times the render's spp in its second
/// pass: a few extreme pixels cannot swallow the budget.
const MAX_SHARE: u32 = 16;

/// The pilot a render of 8 spp or more never goes below: from one or two
/// samples per pixel, the neighbours' pooled spread guides the second pass
/// poorly (a perfect square, so valid for every sampler).
const MIN_PILOT: u32 = 4;

/// At most this many rescalings of the shares to make the rounded counts
/// spend the budget, to within one part in `BUDGET_TOLERANCE`; each is one
/// pass over the pixels, and two or three usually suffice.
const BUDGET_FIT_STEPS: usize = 8;
const BUDGET_TOLERANCE: u64 = 500;

// ANCHOR: adaptive_counts
/// The second pass's samples for each pixel, from the pilot's samples
/// (`pilot[p]`, row-major, `width` per row): the budget of `total` samples
/// is shared in proportion to each pixel's score, the spread of all its
/// eight neighbours' pilot samples pooled (plus a floor), and each share
/// is rounded to a count the sampler accepts (`valid`, from a share to a
/// count). The shares are then scaled until the rounded counts spend the
/// budget, since a coarse rounding (to powers of two) can move their sum.
/// The work is done in `shares`, whose counts are returned.
fn second_pass_counts(
    pilot: &[PixelAccumulator],
    width: usize,
    total: u64,
    valid: impl Fn(f64) -> u32 + Sync,
    shares: Shares,
) -> Vec<u32> {
    let Shares {
        mut weights,
        mut counts,
    } = shares;
    let height = pilot.len() / width.max(1);
    // First each pixel's score, in `weights`.
    weights.par_iter_mut().enumerate().for_each(|(p, score)| {
        let (x, y) = ((p % width) as isize, (p / width) as isize);
        let mut around = Moments::default();
        for (dx, dy) in NEIGHBOURS {
            let (nx, ny) = (x + dx, y + dy);
            if nx >= 0 && ny >= 0 && (nx as usize) < width && (ny as usize) < height {
                around += pilot[ny as usize * width + nx as usize].moments();
            }
        }
        *score = around.spread();
    });
    let mean = weights.iter().sum::<f64>() / weights.len().max(1) as f64;
    // All spreads zero (a flat image): the budget evenly.
    let floor = if mean > 0.0 { SCORE_FLOOR * mean } else { 1.0 };
    weights.par_iter_mut().for_each(|score| *score += floor);
    let spent_at =
        |scale: f64| -> u64 { weights.par_iter().map(|w| valid(scale * w) as u64).sum() };
    let miss = |spent: u64| spent.abs_diff(total);
    let mut scale = total as f64 / weights.iter().sum::<f64>();
    let mut spent = spent_at(scale);
    let (mut best_scale, mut best_spent) = (scale, spent);
    for _ in 0..BUDGET_FIT_STEPS {
        if spent == 0 || miss(best_spent) <= total / BUDGET_TOLERANCE {
            break;
        }
        scale *= total as f64 / spent as f64;
        spent = spent_at(scale);
        if miss(spent) < miss(best_spent) {
            (best_scale, best_spent) = (scale, spent);
        }
    }
    (counts.par_iter_mut().zip(&weights)).for_each(|(count, w)| *count = valid(best_scale * w));
    counts
}

/// The second pass's buffers, one entry per pixel: the weights its shares
/// follow and the counts they round to. They are asked for with the film,
/// before the pilot, so that a render that cannot have them is refused
/// before its first sample.
struct Shares {
    weights: Vec<f64>,
    counts: Vec<u32>,
}

impl Shares {
    fn try_new(pixels: usize) -> Result<Self, Refused> {
        Ok(Self {
            weights: memory::try_filled(pixels, 0.0)?,
            counts: memory::try_filled(pixels, 0)?,
        })
    }
}
// ANCHOR_END: adaptive_counts

/// The eight neighbours of a pixel, not the pixel itself.
const NEIGHBOURS: [(isize, isize); 8] = [
    (-1, -1),
    (0, -1),
    (1, -1),
    (-1, 0),
    (1, 0),
    (-1, 1),
    (0, 1),
    (1, 1),
];

// ANCHOR: count_rounding
/// How a pixel's second-pass count is rounded, so that the sampler accepts
/// it and its points stay well spread.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Rounding {
    /// A perfect square, for the samplers that tile the pixel: the second
    /// pass is a fresh `k × k` pattern.
    Square,
    /// For a Sobol sequence that the second pass continues, a count that
    /// makes the pixel's total a power of two (the nearest, by ratio):
    /// only then are its points a complete (0, m, 2)-net, and a net cut
    /// short is stratified worse.
    PowerOfTwoTotal,
    /// Any count, for independent samples.
    Any,
}

impl Rounding {
    fn of(settings: &RenderSettings) -> Self {
        if settings.needs_square_spp() {
            Rounding::Square
        } else if extends_its_sequence(settings) {
            Rounding::PowerOfTwoTotal
        } else {
            Rounding::Any
        }
    }

    /// The count nearest to `share`, at most `max`, for a pixel whose pilot
    /// took `pilot` samples.
    fn count(self, pilot: u32, share: f64, max: u32) -> u32 {
        // `max` and `min` rather than `clamp`, which keeps a NaN.
        let share = share.max(0.0).min(max as f64);
        match self {
            Rounding::Square => {
                let mut k = share.sqrt().round() as u32;
                if k * k > max {
                    k -= 1;
                }
                k * k
            }
            Rounding::PowerOfTwoTotal => {
                // Of the powers of two below and above the total, the nearer
                // by ratio: the one above once total / below >= 2 below / total.
                let total = pilot as f64 + share;
                let below = 1u32 << (total as u32).ilog2();
                let above_is_nearer = total * total >= 2.0 * below as f64 * below as f64;
                let nearest = if above_is_nearer { 2 * below } else { below };
                let largest = 1u32 << (pilot + max).ilog2();
                nearest.min(largest).saturating_sub(pilot)
            }
            Rounding::Any => share.round() as u32,
        }
    }
}
// ANCHOR_END: count_rounding

/// True if every dimension's points are a function of the sample index
/// alone, whatever the pixel's count: Sobol, and the independent kind
/// beside it (the render's own kind also gives the film).
fn extends_its_sequence(settings: &RenderSettings) -> bool {
    use crate::sampling::SamplerKind::{Independent, Sobol};
    settings.sampler == Sobol
        && settings
            .sampler_overrides
            .kinds()
            .all(|kind| matches!(kind, Sobol | Independent))
}

/// The pilot's samples per pixel under `--adaptive-spp`: a quarter of
/// `spp`, as a valid count, but at least [`MIN_PILOT`] or half of `spp`,
/// whichever is less (and at least one).
pub fn pilot_spp(settings: &RenderSettings) -> u32 {
    let quarter = if settings.needs_square_spp() {
        (settings.strata_per_axis() / 2).pow(2)
    } else {
        settings.spp / 4
    };
    let floor = MIN_PILOT.min(settings.spp / 2).max(1);
    let floor = if settings.needs_square_spp() {
        floor.isqrt().pow(2)
    } else {
        floor
    };
    quarter.max(floor)
}

// ANCHOR: adaptive_render
/// [`super::try_render`] with adaptive sampling: a pilot pass, then the
/// rest of the budget where the pilot's neighbours were noisy.
pub(super) fn render<F>(
    settings: &RenderSettings,
    progress: Progress,
    radiance: F,
) -> Result<Render, String>
where
    F: Fn(Vec2, &mut PixelSampler, &mut RayCounts) -> Vec3A + Sync,
{
    let (width, height) = (settings.width as usize, settings.height as usize);
    // The film and the accumulators first, so that a render that cannot
    // have the memory is refused before any work.
    let mut film = Film::try_black(settings.width, settings.height)?;
    let buffers = memory::try_filled(width * height, PixelAccumulator::default())
        .and_then(|pixels| Ok((pixels, Shares::try_new(width * height)?)));
    let (mut pixels, shares) = buffers.map_err(|_| {
        let per_pixel = std::mem::size_of::<PixelAccumulator>()
            + std::mem::size_of::<f64>()
            + std::mem::size_of::<u32>();
        memory::refusal(
            &format!("adaptive sampling's sums and counts for {width}x{height} pixels"),
            (width * height * per_pixel) as u64,
        )
    })?;
    let bar = progress_bar(2 * height as u64, progress);
    let pilot = pilot_spp(settings);
    let (mut rays, mut repairs) = add_samples(
        settings,
        settings.seed,
        &mut pixels,
        |_| 0..pilot,
        &bar,
        &radiance,
    );

    let budget = (settings.spp - pilot) as u64 * (width * height) as u64;
    let max_count = (MAX_SHARE * settings.spp).min(super::MAX_SPP - pilot);
    let rounding = Rounding::of(settings);
    let mut counts = second_pass_counts(
        &pixels,
        width,
        budget,
        |share| rounding.count(pilot, share, max_count),
        shares,
    );
    // Sobol points do not depend on the pixel's sample count, so the second
    // pass continues the pilot's sequence: a pixel's samples are then the
    // first points of one scrambled sequence, as well spread as a uniform
    // render's. The stratified grid of one count is not part of another's,
    // so the other samplers draw a fresh set, seeded apart.
    let (seed, first) = if extends_its_sequence(settings) {
        (settings.seed, pilot)
    } else {
        (derive_seed(settings.seed, SECOND_PASS_PURPOSE), 0)
    };
    let (second_rays, second_repairs) = add_samples(
        settings,
        seed,
        &mut pixels,
        |p| first..first + counts[p],
        &bar,
        &radiance,
    );
    rays += second_rays;
    repairs += second_repairs;
    bar.finish_and_clear();

    for ((mean, variance), pixel) in film.pixels.iter_mut().zip(&mut film.variance).zip(&pixels) {
        (*mean, *variance) = pixel.finish();
    }
    // Each pixel's total, pilot included, in place of its second pass's.
    counts.iter_mut().for_each(|count| *count += pilot);
    Ok(Render {
        film,
        rays,
        repairs,
        sample_counts: Some(counts),
    })
}
// ANCHOR_END: adaptive_render

/// Adds the samples `indices(p)` of each pixel `p` to its accumulator,
/// from samplers seeded by `seed`, rows in parallel; returns the rays they
/// cast and the samples the film repaired.
fn add_samples<F>(
    settings: &RenderSettings,
    seed: u64,
    pixels: &mut [PixelAccumulator],
    indices: impl Fn(usize) -> Range<u32> + Sync,
    bar: &indicatif::ProgressBar,
    radiance: &F,
) -> (RayCounts, SampleRepairs)
where
    F: Fn(Vec2, &mut PixelSampler, &mut RayCounts) -> Vec3A + Sync,
{
    let width = settings.width as usize;
    pixels
        .par_chunks_mut(width)
        .enumerate()
        .map(|(y, row)| {
            let mut rays = RayCounts::default();
            let mut repairs = SampleRepairs::default();
            // One sampler per row, told each pixel's count.
            let mut sampler = PixelSampler::with_overrides(
                settings.sampler,
                settings.sampler_overrides,
                settings.spp,
                seed,
            );
            let sampler = &mut sampler;
            for (x, pixel) in row.iter_mut().enumerate() {
                let indices = indices(y * width + x);
                if indices.is_empty() {
                    continue;
                }
                if sampler.spp() != indices.end {
                    sampler.set_spp(indices.end);
                }
                sampler.start_pixel(x as u32, y as u32);
                let corner = Vec2::new(x as f32, y as f32);
                for index in indices {
                    let film = corner + sampler.start_sample(index);
                    pixel.add(repairs.finite(radiance(film, sampler, &mut rays)));
                }
            }
            bar.inc(1);
            (rays, repairs)
        })
        .reduce(Default::default, |a, b| (a.0 + b.0, a.1 + b.1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::SamplerKind;

    /// [`second_pass_counts`] with buffers of the pilot's size.
    fn counts_for(
        pilot: &[PixelAccumulator],
        width: usize,
        total: u64,
        valid: impl Fn(f64) -> u32 + Sync,
    ) -> Vec<u32> {
        let shares = Shares::try_new(pilot.len()).expect("a few pixels' buffers");
        second_pass_counts(pilot, width, total, valid, shares)
    }

    /// A share rounded to the nearest count.
    fn rounded(share: f64) -> u32 {
        share.round() as u32
    }

    /// A pixel whose pilot samples are `samples`.
    fn pixel(samples: &[f32]) -> PixelAccumulator {
        let mut pixel = PixelAccumulator::default();
        for &value in samples {
            pixel.add(Vec3A::splat(value));
        }
        pixel
    }

    #[test]
    fn a_pixels_count_does_not_depend_on_its_own_samples() {
        let mut pilot = vec![pixel(&[1.0, 1.1]); 5 * 4];
        let before = counts_for(&pilot, 5, 1000, rounded);
        // Pixel (2, 1) becomes very noisy: its neighbours get more, it does not.
        let centre = 5 + 2;
        pilot[centre] = pixel(&[0.0, 9.0]);
        let after = counts_for(&pilot, 5, 1000, rounded);
        let neighbours = [1, 2, 3, 6, 8, 11, 12, 13];
        for p in neighbours {
            assert!(
                after[p] > before[p],
                "neighbour {p}: {} -> {}",
                before[p],
                after[p]
            );
        }
        assert!(
            after[centre] <= before[centre],
            "{} -> {}",
            before[centre],
            after[centre]
        );
    }

    #[test]
    fn one_pilot_sample_per_pixel_is_enough_where_neighbours_differ() {
        // An edge down the middle of single-sample pilots: the pixels beside
        // it, whose neighbours disagree, get the budget.
        let pilot: Vec<PixelAccumulator> = (0..8 * 6)
            .map(|p| pixel(&[if p % 8 < 4 { 0.0 } else { 1.0 }]))
            .collect();
        let counts = counts_for(&pilot, 8, 8 * 6 * 4, rounded);
        for row in counts.chunks(8) {
            assert!(row[3] > 4 * row[0] && row[4] > 4 * row[7], "{row:?}");
        }
    }

    #[test]
    fn the_budget_is_shared_and_rounded_to_valid_counts() {
        let pilot: Vec<PixelAccumulator> = (0..64).map(|p| pixel(&[0.0, (p % 7) as f32])).collect();
        let square = |share| Rounding::Square.count(0, share, 1000);
        let counts = counts_for(&pilot, 8, 64 * 48, square);
        assert!(counts.iter().all(|&n| n.isqrt().pow(2) == n));
        let total: u32 = counts.iter().sum();
        // Rounding to squares would move the total; the shares are scaled
        // until it spends the budget (64 x 48 = 3072) closely.
        assert!((3000..=3150).contains(&total), "total {total}");
        // So does rounding each pixel's total to a power of two, coarser.
        let power_of_two = |share| Rounding::PowerOfTwoTotal.count(4, share, 1000);
        let counts = counts_for(&pilot, 8, 64 * 48, power_of_two);
        assert!(counts.iter().all(|&n| (n + 4).is_power_of_two()));
        let total: u32 = counts.iter().sum();
        assert!((2900..=3250).contains(&total), "total {total}");
        // A flat image shares the budget evenly.
        let flat = counts_for(&[pixel(&[0.5, 0.5]); 64], 8, 64 * 48, rounded);
        assert!(flat.iter().all(|&n| n == 48), "{flat:?}");
    }

    #[test]
    fn the_shares_are_scaled_until_coarse_rounding_spends_the_budget() {
        // A smooth spread of scores over 16 x 16 pixels, whose shares round
        // (to powers of two, or to squares) to totals up to 29% off the
        // budget: the fit brings each within 3% (on an image this small one
        // pixel's step from 8 to 16 samples is 0.6% of the budget).
        let pilot: Vec<PixelAccumulator> = (0..256)
            .map(|p| pixel(&[0.0, 1.0 + (p % 16 + p / 16) as f32 / 8.0]))
            .collect();
        for per_pixel in [3u64, 5, 12, 20, 28, 60] {
            let budget = 256 * per_pixel;
            for (name, rounding, pilot_spp) in [
                ("power of two", Rounding::PowerOfTwoTotal, 4),
                ("square", Rounding::Square, 0),
            ] {
                let counts = counts_for(&pilot, 16, budget, |share| {
                    rounding.count(pilot_spp, share, 1000)
                });
                let spent: u64 = counts.iter().map(|&n| n as u64).sum();
                assert!(
                    spent.abs_diff(budget) * 100 <= 3 * budget,
                    "{name}, {per_pixel} per pixel: spent {spent} of {budget}"
                );
            }
        }
    }

    #[test]
    fn the_mean_count_is_the_render_s_spp() {
        use crate::render::{Progress, RenderSettings, render};
        use crate::sampling::SamplerKind;
        for sampler in [SamplerKind::Stratified, SamplerKind::Sobol] {
            let settings = RenderSettings {
                width: 32,
                height: 24,
                spp: 64,
                sampler,
                adaptive_spp: true,
                ..RenderSettings::default()
            };
            // Noisy only on a diagonal band: the budget goes there.
            let rendered = render(&settings, Progress::Quiet, |film, sampler, rays| {
                rays.camera += 1;
                let near_band = (film.x - film.y - 4.0).abs() < 2.0;
                let noise = if near_band {
                    sampler.tracer_rng().uniform()
                } else {
                    0.5
                };
                Vec3A::splat(noise)
            });
            let pixels = (settings.width * settings.height) as f64;
            let mean = rendered.rays.camera as f64 / pixels;
            assert!(
                (mean - 64.0).abs() < 64.0 * 0.05,
                "{sampler}: mean spp {mean}"
            );
            // The counts the render reports are the samples it took, and
            // the band's pixels took more than the flat ones.
            let counts = rendered
                .sample_counts
                .expect("adaptive renders report their counts");
            let total: u64 = counts.iter().map(|&n| n as u64).sum();
            assert_eq!(total, rendered.rays.camera);
            let (band, flat) = (counts[6 * 32 + 10], counts[20 * 32 + 2]);
            assert!(band > 4 * flat, "{sampler}: band {band}, flat {flat}");
        }
    }

    #[test]
    fn no_pixel_takes_more_than_the_cap() {
        let mut pilot = vec![pixel(&[0.0, 0.0]); 9];
        pilot[0] = pixel(&[0.0, 1.0]);
        for sampler in [
            SamplerKind::Stratified,
            SamplerKind::Sobol,
            SamplerKind::Independent,
        ] {
            let settings = RenderSettings {
                sampler,
                ..RenderSettings::default()
            };
            let rounding = Rounding::of(&settings);
            let counts = counts_for(&pilot, 3, 1_000_000, |share| rounding.count(4, share, 100));
            assert!(counts.iter().all(|&n| n <= 100), "{sampler}: {counts:?}");
        }
    }

    #[test]
    fn the_pilot_is_a_quarter_but_at_least_four_or_half() {
        let pilot = |sampler, spp| {
            pilot_spp(&RenderSettings {
                sampler,
                spp,
                ..RenderSettings::default()
            })
        };
        let sobol = [
            (1, 1),
            (2, 1),
            (3, 1),
            (4, 2),
            (8, 4),
            (16, 4),
            (20, 5),
            (64, 16),
        ];
        for (spp, expected) in sobol {
            assert_eq!(pilot(SamplerKind::Sobol, spp), expected, "sobol, spp {spp}");
        }
        let stratified = [(1, 1), (4, 1), (9, 4), (16, 4), (36, 9), (256, 64)];
        for (spp, expected) in stratified {
            assert_eq!(
                pilot(SamplerKind::Stratified, spp),
                expected,
                "stratified, spp {spp}"
            );
        }
    }

    #[test]
    fn valid_counts_are_squares_or_complete_sobol_nets() {
        let rounding = |sampler| {
            Rounding::of(&RenderSettings {
                sampler,
                ..RenderSettings::default()
            })
        };
        let (stratified, sobol) = (
            rounding(SamplerKind::Stratified),
            rounding(SamplerKind::Sobol),
        );
        assert_eq!(rounding(SamplerKind::Independent), Rounding::Any);
        for share in [
            0.0,
            0.4,
            1.0,
            2.5,
            7.0,
            11.9,
            12.1,
            40.0,
            1e6,
            -3.0,
            f64::NAN,
            f64::INFINITY,
        ] {
            let square = stratified.count(4, share, 400);
            assert_eq!(square.isqrt().pow(2), square, "share {share}");
            // The pixel's total (its pilot of 4 included) is a power of two.
            let count = sobol.count(4, share, 400);
            assert!(
                (4 + count).is_power_of_two() && count <= 400,
                "share {share}: {count}"
            );
        }
        // Nearest by ratio: 4 + 7 = 11 is nearer 8 than 16 that way
        // (11 / 8 < 16 / 11), 4 + 20 = 24 nearer 32 than 16.
        assert_eq!(sobol.count(4, 7.0, 400), 4);
        assert_eq!(sobol.count(4, 20.0, 400), 28);
        // A pilot that is not a power of two (spp 20 or 48): the total is
        // completed to a net, or left at the pilot where that is nearer.
        assert_eq!(sobol.count(12, 0.0, 400), 4);
        assert_eq!(sobol.count(5, 0.0, 400), 0);
        assert_eq!(sobol.count(5, 1.0, 400), 3);
    }
}
