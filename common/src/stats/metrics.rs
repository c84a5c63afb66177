//! Error metrics of an image against a reference.
//!
//! All are averages over pixel-channels. The relative ones divide by the
//! reference plus a small offset `ε = 0.01` so that black pixels do not
//! dominate (the convention of Rousselle et al. and of most denoising
//! papers for relative MSE).

use crate::math::Vec3A;

/// The offset in the denominators of the relative metrics.
pub const RELATIVE_EPSILON: f32 = 0.01;

/// How far an image is from a reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageMetrics {
    /// Root mean squared error.
    pub rmse: f64,
    /// Mean of `(x − r)² / (r² + ε)`.
    pub relative_mse: f64,
    /// Mean of `|x − r| / (|r| + ε)`.
    pub mean_relative_error: f64,
    /// Largest `|x − r|` over all pixel-channels.
    pub max_abs_difference: f64,
}

/// The metrics of `image` against `reference` (same length).
pub fn image_metrics(image: &[Vec3A], reference: &[Vec3A]) -> ImageMetrics {
    assert_eq!(
        image.len(),
        reference.len(),
        "images must have the same size"
    );
    let (mut squared, mut relative_squared, mut relative, mut max) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for (x, r) in image.iter().zip(reference) {
        for (x, r) in x.to_array().into_iter().zip(r.to_array()) {
            let (x, r) = (x as f64, r as f64);
            let difference = (x - r).abs();
            let epsilon = RELATIVE_EPSILON as f64;
            squared += difference * difference;
            relative_squared += difference * difference / (r * r + epsilon);
            relative += difference / (r.abs() + epsilon);
            // f64::max would drop a NaN; a NaN pixel makes the largest
            // difference NaN, as it makes the sums.
            max = if difference.is_nan() || max.is_nan() {
                f64::NAN
            } else {
                max.max(difference)
            };
        }
    }
    let count = (image.len() * 3).max(1) as f64;
    ImageMetrics {
        rmse: (squared / count).sqrt(),
        relative_mse: relative_squared / count,
        mean_relative_error: relative / count,
        max_abs_difference: max,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn known_differences() {
        let reference = vec![Vec3A::splat(1.0), Vec3A::splat(0.0)];
        let image = vec![Vec3A::splat(1.1), Vec3A::splat(0.1)];
        let metrics = image_metrics(&image, &reference);
        assert_relative_eq!(metrics.rmse, 0.1, epsilon = 1e-6);
        assert_relative_eq!(metrics.max_abs_difference, 0.1, epsilon = 1e-6);
        let expected = (0.1 / 1.01 + 0.1 / 0.01) / 2.0;
        assert_relative_eq!(metrics.mean_relative_error, expected, epsilon = 1e-5);
        assert_eq!(image_metrics(&reference, &reference).rmse, 0.0);
    }

    #[test]
    fn a_pixel_that_is_not_a_number_is_not_hidden() {
        let reference = vec![Vec3A::splat(0.5); 3];
        let mut image = reference.clone();
        image[1].x = f32::NAN;
        let metrics = image_metrics(&image, &reference);
        assert!(metrics.rmse.is_nan() && metrics.max_abs_difference.is_nan());
        image[1].x = f32::INFINITY;
        assert_eq!(
            image_metrics(&image, &reference).max_abs_difference,
            f64::INFINITY
        );
    }
}
