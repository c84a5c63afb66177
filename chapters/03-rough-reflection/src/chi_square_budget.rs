//! The budget of chapter 3's chi-square tests (chapter 3): how many there
//! are, and the Šidák-corrected significance level of each, so that correct
//! warps fail any of them with probability 1% in all (as common's warps,
//! `common::sampling::warps::test_support`).

use common::sampling::warps::test_support::assert_fits_at;
use common::stats::{ChiSquareResult, sidak_alpha};

/// Proptest cases of the normalised Phong lobe's chi-square test.
pub const PHONG_CASES: u32 = 16;
/// Fixed extreme Phong lobes (exponents 0 and 1e4, axes at the poles).
pub const PHONG_EXTREMES: u32 = 4;
/// Proptest cases of the constrained region's chi-square test.
pub const CONSTRAINED_REGION_CASES: u32 = 8;

// ANCHOR: chi_square_budget
/// Every chi-square test of chapter 3's warps, each proptest case counted
/// as one, and the one that checks that a deliberately wrong pdf is caught.
pub const CHI_SQUARE_TESTS: u32 = PHONG_CASES
    + PHONG_EXTREMES
    + 1 // Phong samples tested against the wrong pdf
    + CONSTRAINED_REGION_CASES;

/// The significance level of each chi-square test.
pub fn alpha() -> f64 {
    sidak_alpha(0.01, CHI_SQUARE_TESTS)
}
// ANCHOR_END: chi_square_budget

/// Fails, naming the worst cells, if the samples do not fit their pdf.
pub fn assert_fits(observed: &[f64], expected: &[f64], what: &str) -> ChiSquareResult {
    assert_fits_at(observed, expected, what, alpha())
}
