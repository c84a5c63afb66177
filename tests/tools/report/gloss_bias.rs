//! The two biases of the 2005 project's gloss estimator, measured where
//! the exact answer is known (chapter 3's report).
//!
//! A uniform furnace cannot show them: the self-normalised ratio
//! `Σ wᵢ L / Σ wᵢ` of a constant `L` is `L` whatever the weights. So the
//! lobe looks at a sky whose radiance is the cosine of the angle `α` from
//! the lobe's axis `R` (with `R` the surface normal, so no direction is
//! lost below the surface). The lobe integral is then exact:
//! `∫ p_n(ω) cos α dω = (n + 1) / (n + 2)`.
//!
//! - **Ratio bias**: the estimator with `N` directions is a ratio of two
//!   sums, and the mean of a ratio is not the ratio of the means. Its mean
//!   over many independent trials (the chapter's own `GlossEstimator::Seed`
//!   and `stratified_2d`) against `N`, and the limit as `N` grows.
//! - **Region bias**: that limit is not the lobe integral. With directions
//!   linear in the polar angle over `[0, φ_max]`, the ratio converges to
//!   `∫₀^φ_max cos^(n+1) α dα / ∫₀^φ_max cos^n α dα` (the azimuth cancels),
//!   computed here by quadrature for the 2005 project's `φ_max = π/2` and
//!   for narrower regions, which also cut off the lobe of a small `n`.

use common::math::Vec3A;
use common::sampling::{PixelRng, stratified_2d};
use rough_reflection::{GlossEstimator, SampleLobe};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, FRAC_PI_8};
use std::fmt::Write as _;

/// The lobe integral of the cosine sky, exactly.
fn exact(exponent: f64) -> f64 {
    (exponent + 1.0) / (exponent + 2.0)
}

/// The limit of the self-normalised estimator over `[0, polar_max]`, by
/// the midpoint rule in f64 (the integrands are smooth; 2¹⁸ steps resolve
/// a lobe of width `1/√n` down to `n = 10⁶`).
fn region_limit(exponent: f64, polar_max: f64) -> f64 {
    const STEPS: u32 = 1 << 18;
    let step = polar_max / f64::from(STEPS);
    let (mut weighted, mut weights) = (0.0, 0.0);
    for i in 0..STEPS {
        let cos = ((f64::from(i) + 0.5) * step).cos();
        let weight = cos.powf(exponent);
        weighted += weight * cos;
        weights += weight;
    }
    weighted / weights
}

/// The mean and standard error, over `trials` independent trials, of the
/// seed estimator with `strata_per_axis²` stratified directions, as the
/// splitting form computes it at one rough hit.
fn ratio_mean(exponent: f32, strata_per_axis: u32, trials: u32) -> (f64, f64) {
    let mut rng = PixelRng::for_pixel(0x5eed, strata_per_axis, exponent.to_bits());
    let (mut sum, mut sum_squares) = (0.0, 0.0);
    for _ in 0..trials {
        let (mut weighted, mut weights) = (0.0f64, 0.0f64);
        for cell in 0..strata_per_axis * strata_per_axis {
            let u = stratified_2d(cell, strata_per_axis, &mut rng);
            let sample = GlossEstimator::Seed.sample(u, Vec3A::Z, exponent);
            let radiance = f64::from(sample.direction.z.max(0.0));
            weighted += f64::from(sample.weight) * radiance;
            weights += f64::from(sample.weight);
        }
        // As the tracer does: no weight at all gives black.
        let estimate = if weights > 0.0 {
            weighted / weights
        } else {
            0.0
        };
        sum += estimate;
        sum_squares += estimate * estimate;
    }
    let n = f64::from(trials);
    let mean = sum / n;
    let variance = (sum_squares / n - mean * mean).max(0.0) / (n - 1.0);
    (mean, variance.sqrt())
}

/// Exponents of the ratio-bias table.
const RATIO_EXPONENTS: [f32; 4] = [1.0, 10.0, 100.0, 1000.0];
/// `k` of the `k × k` directions of the ratio-bias table.
const STRATA_PER_AXIS: [u32; 5] = [1, 2, 4, 8, 16];
/// Directions drawn per table cell, shared out among its trials.
const DIRECTIONS_PER_CELL: u32 = 1 << 20;

/// The ratio bias against the number of directions, as markdown and CSV.
pub fn ratio_bias_table() -> (String, String) {
    let mut markdown = String::from("<div class=\"report-table\">\n\n| directions N");
    let mut csv = String::from("directions,exponent,mean,standard_error,exact,bias\n");
    for n in RATIO_EXPONENTS {
        let _ = write!(markdown, " | n = {n}");
    }
    markdown.push_str(" |\n| ---");
    markdown.push_str(&" | ---:".repeat(RATIO_EXPONENTS.len()));
    markdown.push_str(" |\n");
    for k in STRATA_PER_AXIS {
        let directions = k * k;
        let _ = write!(markdown, "| {directions}");
        for n in RATIO_EXPONENTS {
            let trials = DIRECTIONS_PER_CELL / directions;
            let (mean, error) = ratio_mean(n, k, trials);
            let bias = mean - exact(f64::from(n));
            let _ = write!(markdown, " | {bias:+.4} ± {error:.4}");
            let _ = writeln!(
                csv,
                "{directions},{n},{mean:.6},{error:.6},{:.6},{bias:.6}",
                exact(f64::from(n))
            );
        }
        markdown.push_str(" |\n");
    }
    markdown.push_str("| N → ∞ (quadrature)");
    for n in RATIO_EXPONENTS {
        let n = f64::from(n);
        let bias = region_limit(n, FRAC_PI_2) - exact(n);
        let _ = write!(markdown, " | {bias:+.4}");
        let _ = writeln!(
            csv,
            "inf,{n},{:.6},0,{:.6},{bias:.6}",
            exact(n) + bias,
            exact(n)
        );
    }
    markdown.push_str(" |\n\n</div>\n");
    (markdown, csv)
}

/// Exponents of the region-bias table.
const REGION_EXPONENTS: [f64; 9] = [0.0, 1.0, 2.0, 5.0, 10.0, 25.0, 100.0, 1e3, 1e4];
/// The regions' polar extents: the 2005 project's and two narrower ones.
const REGIONS: [(&str, f64); 3] = [("π/2", FRAC_PI_2), ("π/4", FRAC_PI_4), ("π/8", FRAC_PI_8)];

/// The region bias against the exponent, as markdown and CSV.
pub fn region_bias_table() -> (String, String) {
    let mut markdown = String::from("<div class=\"report-table\">\n\n| n | lobe integral");
    let mut csv = String::from("exponent,polar_max,exact,limit,bias\n");
    for (name, _) in REGIONS {
        let _ = write!(markdown, " | bias, φ_max = {name}");
    }
    markdown.push_str(" |\n| ---");
    markdown.push_str(&" | ---:".repeat(REGIONS.len() + 1));
    markdown.push_str(" |\n");
    for n in REGION_EXPONENTS {
        let _ = write!(markdown, "| {n} | {:.4}", exact(n));
        for (_, polar_max) in REGIONS {
            let limit = region_limit(n, polar_max);
            let bias = limit - exact(n);
            let _ = write!(markdown, " | {bias:+.4}");
            let _ = writeln!(
                csv,
                "{n},{polar_max:.6},{:.6},{limit:.6},{bias:.6}",
                exact(n)
            );
        }
        markdown.push_str(" |\n");
    }
    markdown.push_str("\n</div>\n");
    (markdown, csv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_quadrature_has_the_closed_forms_it_should() {
        // n = 0 over [0, π/2]: the mean of cos α, 2/π; n = 1: the Wallis
        // ratio (π/4) / 1.
        assert!((region_limit(0.0, FRAC_PI_2) - 2.0 / std::f64::consts::PI).abs() < 1e-9);
        assert!((region_limit(1.0, FRAC_PI_2) - std::f64::consts::FRAC_PI_4).abs() < 1e-9);
    }

    #[test]
    fn one_direction_is_the_unweighted_mean_and_many_reach_the_quadrature_limit() {
        // With N = 1 the weight cancels: the mean of cos α for α uniform in
        // [0, π/2], 2/π (for n = 1, whose weight never underflows f32; at
        // n = 100 the directions beyond about 66° get a zero weight, and
        // black). Its standard error is about 1.2e-3 here, so the bound is
        // 4 standard errors.
        let (one, _) = ratio_mean(1.0, 1, 1 << 16);
        assert!((one - 2.0 / std::f64::consts::PI).abs() < 5e-3, "{one}");
        let (many, error) = ratio_mean(10.0, 16, 1 << 10);
        let limit = region_limit(10.0, FRAC_PI_2);
        assert!(
            (many - limit).abs() < 5.0 * error + 1e-4,
            "{many} vs {limit}"
        );
    }
}
