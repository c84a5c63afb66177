//! Statistics for comparing renders (chapter 1).
//!
//! Error metrics between an image and a reference ([`metrics`]), the
//! per-pixel z-test that accepts any correct stochastic render
//! ([`z_test`]), and a false-colour picture of where two images differ
//! ([`false_colour`]), Pearson's chi-square test of sample
//! distributions ([`chi_square`]), and the median the measuring tools keep
//! of their timings ([`median`]). The reference tests and the measuring tools use them.

mod chi_square;
mod false_colour;
mod median;
mod metrics;
mod z_test;

pub use chi_square::{
    ChiSquareResult, MIN_EXPECTED_COUNT, POOLED_CELL, chi_square_test, sidak_alpha,
};
pub use false_colour::false_colour_difference;
pub use median::median;
pub use metrics::{ImageMetrics, RELATIVE_EPSILON, image_metrics};
pub use z_test::{TRIMMED_FRACTION, ZTestReport, z_test};
