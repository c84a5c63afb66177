//! Tests of every sampler (after pbrt-v4's `samplers_test.cpp`).
//!
//! Every test draws the dimensions of one long path: after the film, the
//! lens and time of the camera ray, then at each of five bounces one light
//! sample for each of two lights and one gloss sample ([`path`]), 18
//! dimensions in all.
//!
//! - consistency: the same seed, pixel and index give the same values;
//! - stratification: one sample per stratum in every dimension, at every
//!   depth (stratified, fixed pattern), and the elementary intervals of
//!   Sobol points;
//! - decorrelation: a sample's stratum in one dimension does not predict
//!   its stratum in another, by a chi-square test of independence that
//!   provably flags correlated dimensions, such as two bounces that shared
//!   one light dimension (as before the dimensions were opened);
//! - uniformity: chi-square goodness of fit of every dimension of every
//!   sampler, in 1D and 2D histograms.
//!
//! Every chi-square test here shares one Šidák-corrected significance level,
//! so that the chance of any false failure among them is 1%. All seeds are
//! fixed, so the tests give the same verdict on every run.

use super::*;
use crate::stats::{chi_square_test, sidak_alpha};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// Bounces and lights of the test path.
const BOUNCES: usize = 5;
const LIGHTS: usize = 2;
/// Dimensions of the test path, the film included.
const DIMENSIONS: usize = 3 + BOUNCES * (LIGHTS + 1);
/// Of which one-dimensional: the time.
const DIMENSIONS_1D: usize = 1;
const DIMENSIONS_2D: usize = DIMENSIONS - DIMENSIONS_1D;

// ANCHOR: chi_square_budget
/// Chi-square goodness-of-fit tests of uniformity: 4 samplers × (one per
/// coordinate in 1D + one per two-dimensional dimension in 2D).
const UNIFORMITY_TESTS: u32 = 4 * ((DIMENSIONS_1D + 3 * DIMENSIONS_2D) as u32);
/// Chi-square tests of independence: every pair of dimensions, for the
/// stratified and the independent sampler.
const DECORRELATION_TESTS: u32 = 2 * (DIMENSIONS * (DIMENSIONS - 1) / 2) as u32;
/// Every chi-square test of this file.
const CHI_SQUARE_TESTS: u32 = UNIFORMITY_TESTS + DECORRELATION_TESTS;

/// The significance level of each test: 1% for the whole family.
fn alpha() -> f64 {
    sidak_alpha(0.01, CHI_SQUARE_TESTS)
}
// ANCHOR_END: chi_square_budget

fn proptest_config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

/// What the test path draws after the film, in order.
fn path() -> Vec<Dimension> {
    let mut path = vec![Dimension::Lens, Dimension::Time];
    for _ in 0..BOUNCES {
        path.extend([Dimension::Light; LIGHTS]);
        path.push(Dimension::Gloss);
    }
    path
}

/// The coordinates of every dimension of one sample, the film first; a 1D
/// dimension has one.
type Sample = Vec<Vec<f32>>;

/// Draws sample `index`'s path from a sampler already at its pixel.
fn draw_path(sampler: &mut PixelSampler, index: u32) -> Sample {
    let film = sampler.start_sample(index);
    let mut sample = vec![film.to_array().to_vec()];
    for purpose in path() {
        sample.push(match purpose {
            Dimension::Time => vec![sampler.next_1d(purpose)],
            _ => sampler.next_2d(purpose).to_array().to_vec(),
        });
    }
    sample
}

/// The samples of pixel `(x, y)`, from a fresh sampler.
fn pixel_samples(kind: SamplerKind, spp: u32, seed: u64, (x, y): (u32, u32)) -> Vec<Sample> {
    let mut sampler = PixelSampler::new(kind, spp, seed);
    sampler.start_pixel(x, y);
    (0..spp)
        .map(|index| draw_path(&mut sampler, index))
        .collect()
}

/// `floor(t · n)` in exact arithmetic (an `f32` times an integer below
/// 2^17 is exact in `f64`).
fn exact_floor(t: f32, n: u32) -> u32 {
    (t as f64 * n as f64).floor() as u32
}

/// The stratum of coordinates `c` among `spp = k²` strata: the row-major
/// cell of the `k × k` grid in 2D, the interval in 1D.
fn stratum(c: &[f32], spp: u32) -> u32 {
    if c.len() == 2 {
        let k = spp.isqrt();
        exact_floor(c[1], k) * k + exact_floor(c[0], k)
    } else {
        exact_floor(c[0], spp)
    }
}

// ---------------------------------------------------------------------------
// Consistency.

proptest! {
    #![proptest_config(proptest_config(48, 0x5a17))]

    /// pbrt's consistency test: a pixel's samples generated twice are the
    /// same, also by a sampler that has just done another pixel (the render
    /// loop reuses one per row) and whose tracer drew numbers meanwhile.
    #[test]
    fn the_same_seed_pixel_and_index_give_the_same_values(
        kind in prop::sample::select(SamplerKind::ALL.to_vec()),
        k in 1u32..6,
        seed in any::<u64>(),
        pixel in (0u32..16_384, 0u32..16_384),
        other in (0u32..16_384, 0u32..16_384),
    ) {
        let spp = k * k;
        let first = pixel_samples(kind, spp, seed, pixel);
        let mut reused = PixelSampler::new(kind, spp, seed);
        reused.start_pixel(other.0, other.1);
        for index in 0..spp {
            draw_path(&mut reused, index);
            reused.tracer_rng().uniform();
        }
        reused.start_pixel(pixel.0, pixel.1);
        let mut again = Vec::new();
        for index in 0..spp {
            again.push(draw_path(&mut reused, index));
            reused.tracer_rng().uniform();
        }
        prop_assert_eq!(&first, &again);
    }
}

#[test]
fn pixels_and_seeds_differ_except_in_the_fixed_pattern() {
    for kind in SamplerKind::ALL {
        let here = pixel_samples(kind, 16, 3, (10, 20));
        let next = pixel_samples(kind, 16, 3, (11, 20));
        let reseeded = pixel_samples(kind, 16, 4, (10, 20));
        if kind == SamplerKind::FixedPattern {
            assert_eq!(here, next, "the fixed pattern is the same in every pixel");
        } else {
            assert_ne!(here, next, "{kind}");
        }
        assert_ne!(here, reseeded, "{kind}");
    }
}

/// Two bounces, or two lights, never share their numbers: every dimension
/// of the path differs from every other in every sample (a collision of two
/// 24-bit coordinates is possible but, with these seeds, does not happen).
#[test]
fn no_two_dimensions_of_a_path_share_their_numbers() {
    for kind in SamplerKind::ALL {
        for sample in pixel_samples(kind, 16, 11, (3, 4)) {
            for a in 0..DIMENSIONS {
                for b in a + 1..DIMENSIONS {
                    assert_ne!(sample[a], sample[b], "{kind}: dimensions {a} and {b}");
                }
            }
        }
    }
}

/// Chapter 1's images depend on this: the default sampler's film samples
/// are `stratified_2d(i, k, rng)` in order, from the pixel's own generator
/// and nothing else, whatever else the path draws.
#[test]
fn stratified_film_samples_are_chapter_1s() {
    for k in [1, 2, 4, 7] {
        let (seed, x, y) = (1, 30, 17);
        let mut sampler = PixelSampler::new(SamplerKind::Stratified, k * k, seed);
        sampler.start_pixel(x, y);
        let mut rng = PixelRng::for_pixel(seed, x, y);
        for index in 0..k * k {
            let expected = crate::sampling::stratified_2d(index, k, &mut rng);
            assert_eq!(draw_path(&mut sampler, index)[0], expected.to_array());
            sampler.tracer_rng().uniform();
        }
    }
}

/// A dimension's purpose picks only its kind: with no override, a light
/// sample and a gloss sample drawn at the same place are the same numbers;
/// an override changes that dimension's kind and nothing else.
#[test]
fn purposes_choose_the_kind_not_the_numbers() {
    let spp = 16;
    let draw = |overrides: SamplerOverrides, purposes: [Dimension; 3]| {
        let mut sampler = PixelSampler::with_overrides(SamplerKind::Stratified, overrides, spp, 5);
        sampler.start_pixel(9, 2);
        let mut values = Vec::new();
        for index in 0..spp {
            sampler.start_sample(index);
            values.push(purposes.map(|purpose| sampler.next_2d(purpose)));
        }
        values
    };
    let none = SamplerOverrides::NONE;
    let mixed = [Dimension::Light, Dimension::Gloss, Dimension::Lens];
    let lights = [Dimension::Light; 3];
    assert_eq!(draw(none, mixed), draw(none, lights));

    let sobol_gloss = SamplerOverrides {
        gloss: Some(SamplerKind::Sobol),
        ..none
    };
    let (plain, overridden) = (draw(none, mixed), draw(sobol_gloss, mixed));
    let mut sobol = PixelSampler::new(SamplerKind::Sobol, spp, 5);
    sobol.start_pixel(9, 2);
    for index in 0..spp as usize {
        assert_eq!(plain[index][0], overridden[index][0]);
        assert_eq!(plain[index][2], overridden[index][2]);
        // The gloss dimension (number 2) is now the Sobol sampler's.
        sobol.start_sample(index as u32);
        sobol.next_2d(Dimension::Light);
        assert_eq!(overridden[index][1], sobol.next_2d(Dimension::Gloss));
    }
}

/// The 2005 project's time scheme: one time pattern shared by all pixels,
/// with the other dimensions stratified per pixel.
#[test]
fn a_fixed_time_pattern_is_shared_by_all_pixels_and_nothing_else_is() {
    let overrides = SamplerOverrides {
        time: Some(SamplerKind::FixedPattern),
        ..SamplerOverrides::NONE
    };
    let pixel = |x, y| {
        let mut sampler = PixelSampler::with_overrides(SamplerKind::Stratified, overrides, 16, 8);
        sampler.start_pixel(x, y);
        (0..16)
            .map(|index| {
                let film = sampler.start_sample(index);
                let lens = sampler.next_2d(Dimension::Lens);
                (film, lens, sampler.next_1d(Dimension::Time))
            })
            .collect::<Vec<_>>()
    };
    let (a, b) = (pixel(1, 2), pixel(40, 7));
    for (sa, sb) in a.iter().zip(&b) {
        assert_eq!(sa.2, sb.2, "the time pattern is shared");
        assert_ne!(sa.0, sb.0);
        assert_ne!(sa.1, sb.1);
    }
}

// ---------------------------------------------------------------------------
// Stratification.

proptest! {
    #![proptest_config(proptest_config(32, 0x57a7))]

    /// Exactly one sample per stratum, in every dimension of the path, at
    /// every depth, and in every pixel.
    #[test]
    fn each_stratum_of_every_dimension_gets_one_sample(
        kind in prop::sample::select(vec![SamplerKind::Stratified, SamplerKind::FixedPattern]),
        k in 1u32..=12,
        seed in any::<u64>(),
        pixel in (0u32..16_384, 0u32..16_384),
    ) {
        let spp = k * k;
        let samples = pixel_samples(kind, spp, seed, pixel);
        for dimension in 0..DIMENSIONS {
            let mut count = vec![0u32; spp as usize];
            for sample in &samples {
                count[stratum(&sample[dimension], spp) as usize] += 1;
            }
            prop_assert!(count.iter().all(|&c| c == 1), "{}: {:?}", dimension, count);
        }
    }

    /// Owen-scrambled Sobol points of `2^m` samples form a (0, m, 2)-net in
    /// every 2D dimension: each of the `2^m` boxes of size `2^-a × 2^-b`,
    /// for every `a + b = m`, holds exactly one point; and in time each of
    /// the `2^m` intervals holds one.
    #[test]
    fn sobol_points_fill_every_elementary_interval(
        m in 0u32..=10,
        seed in any::<u64>(),
        pixel in (0u32..16_384, 0u32..16_384),
    ) {
        let spp = 1 << m;
        let samples = pixel_samples(SamplerKind::Sobol, spp, seed, pixel);
        for dimension in 0..DIMENSIONS {
            let is_2d = samples[0][dimension].len() == 2;
            let shapes: Vec<(u32, u32)> = if is_2d {
                (0..=m).map(|a| (a, m - a)).collect()
            } else {
                vec![(m, 0)]
            };
            for (a, b) in shapes {
                let mut count = vec![0u32; spp as usize];
                for sample in &samples {
                    let c = &sample[dimension];
                    let column = exact_floor(c[0], 1 << a);
                    let row = if is_2d { exact_floor(c[1], 1 << b) } else { 0 };
                    count[(row << a | column) as usize] += 1;
                }
                prop_assert!(
                    count.iter().all(|&n| n == 1),
                    "{}, boxes 2^-{} x 2^-{}: {:?}", dimension, a, b, count
                );
            }
        }
    }
}

#[test]
fn stratification_holds_at_the_largest_spp() {
    let spp = crate::render::MAX_SPP;
    for kind in [SamplerKind::Stratified, SamplerKind::FixedPattern] {
        let samples = pixel_samples(kind, spp, 2, (7, 8));
        for dimension in 0..DIMENSIONS {
            let mut count = vec![0u32; spp as usize];
            for sample in &samples {
                count[stratum(&sample[dimension], spp) as usize] += 1;
            }
            assert!(count.iter().all(|&c| c == 1), "{kind}, {dimension}");
        }
    }
}

#[test]
fn the_hashed_permutation_is_a_permutation_for_every_length() {
    for length in [1, 2, 3, 4, 5, 16, 17, 100, 255, 256, 1000, 65_536] {
        for key in [0, 1, 0xdead_beef, u32::MAX] {
            let mut seen = vec![false; length as usize];
            for index in 0..length {
                let element = stratified::permutation_element(index, length, key);
                assert!(!seen[element as usize], "length {length}, key {key}");
                seen[element as usize] = true;
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Decorrelation.

/// Pixels pooled in the decorrelation tests, and their samples (k = 4).
const DECORRELATION_PIXELS: u32 = 4096;
const DECORRELATION_SPP: u32 = 16;

/// The samples of every pixel of the decorrelation tests.
fn decorrelation_samples(kind: SamplerKind, seed: u64) -> Vec<Sample> {
    (0..DECORRELATION_PIXELS)
        .flat_map(|pixel| pixel_samples(kind, DECORRELATION_SPP, seed, (pixel % 64, pixel / 64)))
        .collect()
}

/// The contingency table of (stratum in `a`, stratum in `b`) over
/// `samples`: `spp × spp` counts, row `a`.
fn contingency_table(samples: &[Sample], a: usize, b: usize) -> Vec<f64> {
    let n = DECORRELATION_SPP;
    let mut table = vec![0.0; (n * n) as usize];
    for sample in samples {
        table[(stratum(&sample[a], n) * n + stratum(&sample[b], n)) as usize] += 1.0;
    }
    table
}

/// The p-value of the hypothesis that two dimensions' strata are paired at
/// random, for samplers whose every pixel puts exactly one sample in each
/// stratum of each dimension.
///
/// Each pixel then adds a permutation matrix `P` to the `n × n` table. If
/// the pairing is a uniformly random permutation, the entries of `P` have
/// mean `1/n` and covariance `H ⊗ H / (n − 1)` with `H = I − J/n`, a
/// projection of rank `(n − 1)²` scaled by `1/(n − 1)`. By the central
/// limit theorem, Pearson's `X² = Σ (T − N/n)² / (N/n)` of the table of `N`
/// pixels is then `n/(n − 1)` times a chi-square variable with `(n − 1)²`
/// degrees of freedom, larger than for the textbook test of independence
/// (whose margins are random), so the statistic is scaled back first.
/// Checked by simulation: over 300 seeds the scaled statistic of the
/// stratified sampler had mean 224 and variance 480 (expected 225 and 450,
/// the latter ± 40) and fell below p = 0.05 in 5.7% of them.
///
/// Sobol points are not tested this way: their pairing is a nested
/// (Owen) permutation, not a uniform one, and the same simulation gives a
/// variance of about 620, so this null distribution does not hold for them.
// ANCHOR: permutation_independence
fn permutation_independence_p_value(table: &[f64]) -> (f64, f64) {
    let n = DECORRELATION_SPP as f64;
    let expected = vec![DECORRELATION_PIXELS as f64 / n; table.len()];
    let statistic = chi_square_test(table, &expected).statistic * (n - 1.0) / n;
    let distribution = ChiSquared::new((n - 1.0) * (n - 1.0)).expect("positive degrees of freedom");
    (statistic, 1.0 - distribution.cdf(statistic))
}
// ANCHOR_END: permutation_independence

/// Every pair of distinct dimensions of the path.
fn dimension_pairs() -> Vec<(usize, usize)> {
    (0..DIMENSIONS)
        .flat_map(|a| (a + 1..DIMENSIONS).map(move |b| (a, b)))
        .collect()
}

#[test]
fn stratified_dimensions_are_decorrelated() {
    let samples = decorrelation_samples(SamplerKind::Stratified, 77);
    let mut tests = 0;
    for (a, b) in dimension_pairs() {
        let (statistic, p) = permutation_independence_p_value(&contingency_table(&samples, a, b));
        assert!(
            p > alpha(),
            "dimensions {a} and {b} look correlated: scaled X² = {statistic:.1} on 225 degrees of freedom, p = {p:.2e}"
        );
        tests += 1;
    }
    assert_eq!(tests * 2, DECORRELATION_TESTS);
}

/// The test above can fail: two bounces that read one light dimension (as
/// every bounce did before the dimensions were opened) are flagged, and so
/// is the fixed pattern, whose pairing of strata is the same in every pixel.
#[test]
fn correlated_dimensions_are_flagged() {
    let samples = decorrelation_samples(SamplerKind::Stratified, 77);
    // The first light of bounce 1 is dimension 3; of bounce 2, dimension 6.
    // A shared dimension is a dimension paired with itself.
    let (_, p) = permutation_independence_p_value(&contingency_table(&samples, 3, 3));
    assert!(
        p < alpha(),
        "a shared light dimension went unnoticed: p = {p}"
    );

    let fixed = decorrelation_samples(SamplerKind::FixedPattern, 77);
    for (a, b) in dimension_pairs() {
        let (statistic, p) = permutation_independence_p_value(&contingency_table(&fixed, a, b));
        assert!(
            p < alpha(),
            "fixed pattern {a}/{b}: X² = {statistic:.1}, p = {p}"
        );
    }
}

/// Independent samples have random margins: the table of all `N · spp`
/// samples is multinomial, and a plain chi-square test of uniformity over
/// its `n²` cells is the test of independence (and of joint uniformity).
#[test]
fn independent_dimensions_are_independent() {
    let n = DECORRELATION_SPP;
    let samples = decorrelation_samples(SamplerKind::Independent, 78);
    let expected = vec![(DECORRELATION_PIXELS * n) as f64 / (n * n) as f64; (n * n) as usize];
    let mut tests = 0;
    for (a, b) in dimension_pairs() {
        let result = chi_square_test(&contingency_table(&samples, a, b), &expected);
        assert!(result.p_value > alpha(), "{a}/{b}: {}", result.describe());
        tests += 1;
    }
    assert_eq!(tests * 2, DECORRELATION_TESTS);
}

// ---------------------------------------------------------------------------
// Uniformity.

/// Values per histogram: 102 400.
const UNIFORMITY_SETS: u32 = 6400;
const UNIFORMITY_SPP: u32 = 16;
const BINS_1D: usize = 100;
const BINS_2D: usize = 32;

/// Chi-square goodness of fit to the uniform distribution of every
/// coordinate (1D histograms of 100 bins) and every 2D dimension (32 × 32
/// bins) of every sampler, at every depth of the path, 102 400 values each.
///
/// The values are pooled over 6400 pixels of 16 samples; the fixed pattern,
/// the same in every pixel, is pooled over 6400 render seeds instead,
/// since its randomness is in the seed. Stratified values fill the bins
/// more evenly than independent ones, so for them the test is conservative:
/// it can only fail for a real bias.
#[test]
fn every_dimension_of_every_sampler_is_uniform() {
    let mut tests = 0;
    for kind in SamplerKind::ALL {
        let mut samples = Vec::with_capacity((UNIFORMITY_SETS * UNIFORMITY_SPP) as usize);
        for set in 0..UNIFORMITY_SETS {
            let (seed, pixel) = match kind {
                SamplerKind::FixedPattern => (set as u64, (0, 0)),
                _ => (5, (set % 80, set / 80)),
            };
            samples.extend(pixel_samples(kind, UNIFORMITY_SPP, seed, pixel));
        }
        let total = samples.len() as f64;
        for dimension in 0..DIMENSIONS {
            let axes = samples[0][dimension].len();
            for axis in 0..axes {
                let mut histogram = vec![0.0; BINS_1D];
                for sample in &samples {
                    let t = sample[dimension][axis];
                    assert!((0.0..1.0).contains(&t), "{kind}, {dimension}: {t}");
                    histogram[exact_floor(t, BINS_1D as u32) as usize] += 1.0;
                }
                let expected = vec![total / BINS_1D as f64; BINS_1D];
                let result = chi_square_test(&histogram, &expected);
                assert!(
                    result.p_value > alpha(),
                    "{kind}, dimension {dimension} axis {axis}: {}",
                    result.describe()
                );
                tests += 1;
            }
            if axes == 2 {
                let mut histogram = vec![0.0; BINS_2D * BINS_2D];
                for sample in &samples {
                    let c = &sample[dimension];
                    let (column, row) = (
                        exact_floor(c[0], BINS_2D as u32),
                        exact_floor(c[1], BINS_2D as u32),
                    );
                    histogram[row as usize * BINS_2D + column as usize] += 1.0;
                }
                let expected = vec![total / (BINS_2D * BINS_2D) as f64; BINS_2D * BINS_2D];
                let result = chi_square_test(&histogram, &expected);
                assert!(
                    result.p_value > alpha(),
                    "{kind}, dimension {dimension} in 2D: {}",
                    result.describe()
                );
                tests += 1;
            }
        }
    }
    assert_eq!(tests, UNIFORMITY_TESTS);
}

#[test]
fn a_sampler_told_another_spp_is_a_new_sampler_of_that_spp() {
    for kind in SamplerKind::ALL {
        let mut reused = PixelSampler::new(kind, 64, 9);
        for spp in [4, 16, 9, 1] {
            reused.set_spp(spp);
            let mut fresh = PixelSampler::new(kind, spp, 9);
            for sampler in [&mut reused, &mut fresh] {
                sampler.start_pixel(5, 3);
            }
            for index in 0..spp {
                let draws = |sampler: &mut PixelSampler| {
                    let film = sampler.start_sample(index);
                    (
                        film,
                        sampler.next_2d(Dimension::Light),
                        sampler.next_1d(Dimension::Time),
                    )
                };
                assert_eq!(draws(&mut reused), draws(&mut fresh), "{kind}, spp {spp}");
            }
        }
    }
}
