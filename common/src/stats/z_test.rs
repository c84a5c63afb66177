//! The per-pixel z-test of a stochastic render against a reference.
//!
//! A correct renderer's pixel mean `x` differs from the converged value `r`
//! only by noise of variance `σ²_x` (estimated from the samples), plus the
//! reference's own `σ²_r`. So `z = (x − r) / √(σ²_x + σ²_r)` is close to a
//! standard normal, and `|z|` beyond a few units flags a real difference.
//! As in Mitsuba 3's render tests, a render passes when nearly every
//! pixel-channel passes: a handful of outliers from a heavy-tailed pixel
//! must not fail a correct implementation, a wrong one fails thousands.

use crate::math::Vec3A;

/// The outcome of a z-test over an image.
#[derive(Clone, Debug, PartialEq)]
pub struct ZTestReport {
    /// Fraction of pixel-channels with `|z|` below the threshold.
    pub pass_rate: f64,
    /// The threshold on `|z|`.
    pub threshold: f64,
    /// The pixel indices with the largest `|z|`, worst first (at most 10).
    pub worst: Vec<(usize, f64)>,
    /// The mean of the signed `z` over the [`TRIMMED_FRACTION`] of
    /// pixel-channels with the smallest `|z|`: near zero, within a few
    /// `1 / √N`, unless the image is biased one way everywhere (a light
    /// 0.5% too bright), which no single pixel shows.
    pub trimmed_mean_z: f64,
    /// The mean of `z²` over the same pixel-channels: near 1 when the
    /// variances are honest; above it when many pixels differ a little (a
    /// camera a fraction of a pixel off, a light moved a centimetre).
    pub trimmed_mean_z_squared: f64,
    /// The number of pixel-channels in the trimmed means.
    pub trimmed_count: usize,
}

/// The standard deviation floor that keeps noise-free pixels (a flat
/// background) from dividing by zero: tiny in absolute terms and relative
/// to the value, far below 8-bit quantisation.
fn sigma_floor(reference: f32) -> f64 {
    1e-5 + 1e-4 * reference.abs() as f64
}

/// The fraction of pixel-channels, those of smallest `|z|`, that the
/// trimmed means average. Leaving out the 1% most extreme keeps a few
/// heavy-tailed pixels (a highlight that one batch caught and the others
/// missed) from dominating a mean of `z²`; the pass rate already bounds
/// how many pixels may be that extreme.
pub const TRIMMED_FRACTION: f64 = 0.99;

/// Runs the test: `image` with per-pixel variance of its mean `variance`,
/// against `reference` with variance `reference_variance`.
pub fn z_test(
    image: &[Vec3A],
    variance: &[Vec3A],
    reference: &[Vec3A],
    reference_variance: &[Vec3A],
    threshold: f64,
) -> ZTestReport {
    let n = image.len();
    assert!(variance.len() == n && reference.len() == n && reference_variance.len() == n);
    let mut passed = 0usize;
    let mut signed_z: Vec<f64> = Vec::with_capacity(3 * n);
    let mut per_pixel: Vec<(usize, f64)> = Vec::with_capacity(n);
    for i in 0..n {
        let mut worst = 0.0f64;
        for c in 0..3 {
            let sigma2 = variance[i][c] as f64
                + reference_variance[i][c] as f64
                + sigma_floor(reference[i][c]).powi(2);
            let signed = (image[i][c] as f64 - reference[i][c] as f64) / sigma2.sqrt();
            signed_z.push(signed);
            let z = signed.abs();
            if z < threshold {
                passed += 1;
            }
            worst = worst.max(z);
        }
        per_pixel.push((i, worst));
    }
    per_pixel.sort_by(|a, b| b.1.total_cmp(&a.1));
    per_pixel.truncate(10);
    signed_z.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
    let kept = &signed_z[..(signed_z.len() as f64 * TRIMMED_FRACTION) as usize];
    ZTestReport {
        pass_rate: passed as f64 / (3 * n).max(1) as f64,
        threshold,
        worst: per_pixel,
        trimmed_mean_z: kept.iter().sum::<f64>() / kept.len().max(1) as f64,
        trimmed_mean_z_squared: kept.iter().map(|z| z * z).sum::<f64>() / kept.len().max(1) as f64,
        trimmed_count: kept.len(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::PixelRng;

    /// Gaussian noise by Box-Muller, for synthetic renders.
    fn gaussian(rng: &mut PixelRng) -> f32 {
        let u1 = 1.0 - rng.uniform();
        let u2 = rng.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f32::consts::TAU * u2).cos()
    }

    #[test]
    fn noise_of_the_stated_size_passes_and_a_bias_fails() {
        let mut rng = PixelRng::for_pixel(1, 2, 3);
        let n = 4000;
        let reference = vec![Vec3A::splat(0.5); n];
        let no_variance = vec![Vec3A::ZERO; n];
        let sigma = 0.01f32;
        let variance = vec![Vec3A::splat(sigma * sigma); n];
        let noisy: Vec<Vec3A> = (0..n)
            .map(|_| {
                Vec3A::new(gaussian(&mut rng), gaussian(&mut rng), gaussian(&mut rng)) * sigma + 0.5
            })
            .collect();
        let report = z_test(&noisy, &variance, &reference, &no_variance, 3.29);
        // Two-sided p = 0.001 per channel: about 0.1% fail.
        assert!(report.pass_rate > 0.997, "{report:?}");
        // 12000 standard normals trimmed to the central 99% (|z| < 2.576):
        // mean within 5 / √11880 = 0.046 of 0, mean square within
        // 5 √(1.6 / 11880) = 0.058 of 1 − 2 · 2.576 φ(2.576) / 0.99 = 0.925.
        assert!(report.trimmed_mean_z.abs() < 0.046, "{report:?}");
        assert!(
            (report.trimmed_mean_z_squared - 0.925).abs() < 0.058,
            "{report:?}"
        );
        // A bias of a fifth of a sigma passes nearly every pixel, but not
        // the mean z (0.2, four times its limit).
        let slightly: Vec<Vec3A> = noisy.iter().map(|p| *p + 0.2 * sigma).collect();
        let report = z_test(&slightly, &variance, &reference, &no_variance, 3.29);
        assert!(
            report.pass_rate > 0.99 && report.trimmed_mean_z > 0.15,
            "{report:?}"
        );
        // A bias of five sigma fails about 96% of the channels.
        let biased: Vec<Vec3A> = noisy.iter().map(|p| *p + 5.0 * sigma).collect();
        let report = z_test(&biased, &variance, &reference, &no_variance, 3.29);
        assert!(report.pass_rate < 0.1, "{report:?}");
    }

    #[test]
    fn flat_identical_pixels_pass_without_variance() {
        let flat = vec![Vec3A::splat(0.25); 10];
        let zero = vec![Vec3A::ZERO; 10];
        assert_eq!(z_test(&flat, &zero, &flat, &zero, 3.0).pass_rate, 1.0);
    }
}
