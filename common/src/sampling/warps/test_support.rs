//! What the warps' tests share (sampling appendix): the budget of
//! chi-square tests and its Šidák-corrected significance level, fixed
//! seeds for `PixelRng` and proptest, numerical integration, and histogram
//! cells on the sphere around an axis. Public, so that chapter 3 tests its
//! own warps (the Phong lobe, the constrained region) with the same tools,
//! at its own budget ([`assert_fits_at`]). The two tools made of proptest
//! types are macros ([`crate::proptest_config!`], [`crate::test_axes!`]):
//! they expand in the test that uses them, where proptest is a
//! dev-dependency, so the renderer's own build never compiles proptest and
//! `cargo test` never rebuilds `common` with other features than
//! `cargo run` did.
//!
//! The procedure is Mitsuba 3's `ChiSquareTest`: count samples in cells,
//! integrate the pdf over each cell to get the expected counts, and let
//! [`chi_square_test`] pool the cells expecting fewer than five.

use crate::math::{Frame, Vec2, Vec3A};
use crate::sampling::PixelRng;
use crate::stats::{ChiSquareResult, chi_square_test, sidak_alpha};
use std::f64::consts::{PI, TAU};

/// Samples drawn by each chi-square test.
pub const SAMPLES: usize = 200_000;

/// Proptest cases of the area-uniform rectangle's chi-square test.
pub const RECTANGLE_CASES: u32 = 4;
/// Proptest cases of the spherical rectangle's chi-square test.
pub const SPHERICAL_RECTANGLE_CASES: u32 = 16;
/// Fixed hard spherical rectangles (close, grazing, tiny, huge, far).
pub const SPHERICAL_RECTANGLE_HARD: u32 = 6;
/// Proptest cases of the shutter's chi-square test.
pub const SHUTTER_CASES: u32 = 4;

// ANCHOR: chi_square_budget
/// Every chi-square test of common's warps, each proptest case counted as
/// one test: the disk, the uniform and the cosine hemisphere have one each,
/// and one test checks that a deliberately wrong pdf is caught. (Chapter
/// 3's warps have their own budget, in chapter 3's crate.)
pub const CHI_SQUARE_TESTS: u32 = RECTANGLE_CASES
    + 1 // disk
    + 1 // uniform hemisphere
    + 1 // cosine hemisphere
    + SPHERICAL_RECTANGLE_CASES
    + SPHERICAL_RECTANGLE_HARD
    + 1 // spherical rectangle samples tested against the area pdf
    + SHUTTER_CASES;

/// The significance level of each chi-square test, such that a correct
/// implementation fails any of them with probability 1%.
pub fn alpha() -> f64 {
    sidak_alpha(0.01, CHI_SQUARE_TESTS)
}
// ANCHOR_END: chi_square_budget

/// Runs a chi-square test and fails, naming the worst cells, if the
/// samples do not fit.
pub fn assert_fits(observed: &[f64], expected: &[f64], what: &str) -> ChiSquareResult {
    assert_fits_at(observed, expected, what, alpha())
}

/// [`assert_fits`] at the significance level `alpha` of another budget.
pub fn assert_fits_at(
    observed: &[f64],
    expected: &[f64],
    what: &str,
    alpha: f64,
) -> ChiSquareResult {
    let result = chi_square_test(observed, expected);
    assert!(
        result.p_value > alpha,
        "{what}: samples do not follow the pdf (alpha {alpha:.2e}): {}",
        result.describe()
    );
    result
}

/// A proptest configuration with a fixed seed and no failure files, so a
/// run is the same on every machine and the case count is known exactly;
/// shrinking is short because every case draws many samples:
/// `#![proptest_config(common::proptest_config!(cases, seed))]`.
#[macro_export]
macro_rules! proptest_config {
    ($cases:expr, $seed:expr) => {
        ::proptest::test_runner::Config {
            cases: $cases,
            rng_algorithm: ::proptest::test_runner::RngAlgorithm::ChaCha,
            rng_seed: ::proptest::test_runner::RngSeed::Fixed($seed),
            failure_persistence: None,
            max_shrink_iters: 16,
            ..::proptest::test_runner::Config::default()
        }
    };
}

/// A `PixelRng` seed made from a test case's parameters, so each case has
/// its own stream and a rerun of the same case draws the same samples.
pub fn seed_from(parameters: &[f32]) -> u64 {
    parameters.iter().fold(0x5eed_0f7a_b1e5, |hash, value| {
        (hash ^ u64::from(value.to_bits()))
            .wrapping_mul(0x9e37_79b9_7f4a_7c15)
            .rotate_left(29)
    })
}

/// The distance between two values of a periodic coordinate in `[0, 1)`,
/// such as an azimuth as a fraction of a turn.
pub fn periodic_distance(a: f32, b: f32) -> f32 {
    let difference = (a - b).abs();
    difference.min(1.0 - difference)
}

/// A proptest strategy for axes anywhere on the sphere, a tenth of them
/// within 10⁻⁷ to 10⁻² of a pole, where the frame construction changes
/// branch: `fn samples_follow_the_pdf(axis in common::test_axes!())`.
#[macro_export]
macro_rules! test_axes {
    () => {{
        use ::proptest::prelude::*;
        use $crate::math::Vec3A;
        use ::std::f32::consts::TAU;
        prop_oneof![
            8 => (-1.0f32..1.0, 0.0f32..TAU).prop_map(|(z, phi)| {
                let r = ((1.0 - z) * (1.0 + z)).sqrt();
                Vec3A::new(r * phi.cos(), r * phi.sin(), z).normalize()
            }),
            1 => (2.0f32..7.0, any::<bool>(), 0.0f32..TAU).prop_map(|(digits, up, phi)| {
                let r = 10f32.powf(-digits);
                let z = if up { 1.0 } else { -1.0 };
                Vec3A::new(r * phi.cos(), r * phi.sin(), z).normalize()
            }),
            1 => prop::sample::select(vec![Vec3A::Z, -Vec3A::Z, Vec3A::X, -Vec3A::Y]),
        ]
    }};
}

/// Two uniform numbers in `[0, 1)`.
pub fn uniform_2d(rng: &mut PixelRng) -> Vec2 {
    Vec2::new(rng.uniform(), rng.uniform())
}

/// The midpoint rule with `steps × steps` points over `[x0, x1] × [y0, y1]`.
/// It never evaluates the edges, where a pdf may jump to zero.
pub fn midpoint_2d(
    f: impl Fn(f64, f64) -> f64,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    steps: usize,
) -> f64 {
    let (dx, dy) = ((x1 - x0) / steps as f64, (y1 - y0) / steps as f64);
    let mut sum = 0.0;
    for i in 0..steps {
        for j in 0..steps {
            sum += f(x0 + (i as f64 + 0.5) * dx, y0 + (j as f64 + 0.5) * dy);
        }
    }
    sum * dx * dy
}

/// The unit vector with spherical coordinates `(polar, azimuth)` in `frame`.
pub fn direction_in(frame: &Frame, polar: f64, azimuth: f64) -> Vec3A {
    let (sin_polar, cos_polar) = polar.sin_cos();
    let local = Vec3A::new(
        (sin_polar * azimuth.cos()) as f32,
        (sin_polar * azimuth.sin()) as f32,
        cos_polar as f32,
    );
    frame.to_world(local)
}

/// Histogram cells on the sphere: bands of polar angle around an axis, each
/// cut into equal ranges of azimuth.
pub struct DirectionCells {
    frame: Frame,
    polar_edges: Vec<f64>,
    azimuth_cells: usize,
    support_end: f64,
}

impl DirectionCells {
    /// Cells for a pdf that lives within `support_end` of `axis`: `bands`
    /// equal bands up to `polar_cut`, where the pdf's mass is concentrated,
    /// then bands growing by half each to `support_end`, then one band
    /// from there to the opposite pole to catch samples outside the support.
    pub fn new(
        axis: Vec3A,
        support_end: f64,
        polar_cut: f64,
        bands: usize,
        azimuth_cells: usize,
    ) -> Self {
        let polar_cut = polar_cut.min(support_end);
        let width = polar_cut / bands as f64;
        let mut polar_edges: Vec<f64> = (0..=bands).map(|band| band as f64 * width).collect();
        let mut step = width * 1.5;
        let mut edge = polar_cut;
        while support_end - edge > 1e-9 {
            edge = (edge + step).min(support_end);
            if support_end - edge < 0.25 * step {
                edge = support_end;
            }
            polar_edges.push(edge);
            step *= 1.5;
        }
        if support_end < PI {
            polar_edges.push(PI);
        }
        Self {
            frame: Frame::from_normal(axis),
            polar_edges,
            azimuth_cells,
            support_end,
        }
    }

    /// The number of cells.
    pub fn len(&self) -> usize {
        (self.polar_edges.len() - 1) * self.azimuth_cells
    }

    /// True if there are no cells (never, for cells made by [`Self::new`]).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The cell of a direction. Directions a rounding error outside the
    /// support are counted just inside it.
    pub fn index(&self, direction: Vec3A) -> usize {
        let local = self.frame.to_local(direction);
        let (x, y, z) = (local.x as f64, local.y as f64, local.z as f64);
        let mut polar = x.hypot(y).atan2(z);
        if polar >= self.support_end && polar < self.support_end + 1e-5 {
            polar = self.support_end * (1.0 - 1e-12);
        }
        let band = self
            .polar_edges
            .partition_point(|&edge| edge <= polar)
            .clamp(1, self.polar_edges.len() - 1)
            - 1;
        let azimuth = y.atan2(x).rem_euclid(TAU);
        let sector =
            ((azimuth / TAU * self.azimuth_cells as f64) as usize).min(self.azimuth_cells - 1);
        band * self.azimuth_cells + sector
    }

    /// Counts the directions in each cell.
    pub fn histogram(&self, directions: impl Iterator<Item = Vec3A>) -> Vec<f64> {
        let mut counts = vec![0.0; self.len()];
        for direction in directions {
            counts[self.index(direction)] += 1.0;
        }
        counts
    }

    /// `samples` times the integral of a solid-angle pdf over each cell,
    /// by the midpoint rule in (polar angle, azimuth) with the Jacobian
    /// `sin(polar)`, which keeps the integrand bounded even where the pdf
    /// is not (the constrained region's pole).
    pub fn expected(&self, pdf: impl Fn(Vec3A) -> f32, samples: usize) -> Vec<f64> {
        let sector = TAU / self.azimuth_cells as f64;
        let mut expected = Vec::with_capacity(self.len());
        for band in self.polar_edges.windows(2) {
            for cell in 0..self.azimuth_cells {
                let azimuths = (cell as f64 * sector, (cell + 1) as f64 * sector);
                let integral = midpoint_2d(
                    |polar, azimuth| {
                        pdf(direction_in(&self.frame, polar, azimuth)) as f64 * polar.sin()
                    },
                    (band[0], band[1]),
                    azimuths,
                    8,
                );
                expected.push(samples as f64 * integral);
            }
        }
        expected
    }
}

/// Where the `1 - mass` most central part of a `cos^exponent` lobe ends:
/// the polar angle beyond which the lobe holds `mass` of its samples.
pub fn phong_polar_cut(exponent: f64, mass: f64) -> f64 {
    // cos(cut)^(n + 1) = mass; 1 - cos(cut) without cancellation.
    let one_minus_cos = -(mass.ln() / (exponent + 1.0)).exp_m1();
    2.0 * (0.5 * one_minus_cos).sqrt().asin()
}
