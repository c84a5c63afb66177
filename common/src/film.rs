//! The film: the image being formed, in linear RGB (chapter 1).
//!
//! Each pixel is the plain average of its samples (a box filter the size of
//! the pixel). The film also keeps the variance of that average, estimated
//! from the samples, which the statistical reference tests need.
//!
//! Every sample passes through [`SampleRepairs::finite`] on its way in, so
//! that no pixel of any render is infinite or NaN (not a number), whatever
//! the scene: see there for why a sample can need it.

use crate::math::Vec3A;
use crate::memory;
use glam::DVec3;

// ANCHOR: sample_repairs
/// Counts of the samples the film could not average as they came, and
/// repairs them.
///
/// Every input a scene may hold is a finite `f32`, but finite values can
/// still multiply or add to more than `f32` holds (about 3.4e38): a point
/// light of 1e37 W/sr five centimetres above a floor gives an irradiance
/// of 4e39, and a background and an ambient term of 3e38 each sum to 6e38.
/// The radiance is then +∞, and `∞ − ∞` in the pixel's running mean makes
/// the whole pixel NaN. No bound on each input can rule that out, since
/// the geometry (`1/r²`, a lobe's `(n + 2)/2π`) multiplies them. So the
/// film repairs the sample instead, at the one place every sample passes:
///
/// - a channel above `f32::MAX` (+∞) is **saturated** to `f32::MAX`: its
///   true value was at least that, so the pixel stays as bright as `f32`
///   can say;
/// - a NaN or −∞ channel (from `0 · ∞` or `∞ − ∞` on the way, or from a
///   bug) has no value to keep, and is counted as **undefined** and made
///   black, as pbrt-v4 does with such samples.
///
/// The counts are not hidden: the binary warns when either is non-zero,
/// and the tests of ordinary and hard scenes check that both are zero, so
/// a repair never hides an estimator's bug.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SampleRepairs {
    /// Samples with a channel beyond `f32`'s range, saturated to `f32::MAX`.
    pub saturated: u64,
    /// Samples with a NaN or −∞ channel, made black there.
    pub undefined: u64,
}

impl SampleRepairs {
    /// `radiance`, repaired if it must be, and counted if it was.
    #[inline]
    pub fn finite(&mut self, radiance: Vec3A) -> Vec3A {
        if radiance.is_finite() {
            return radiance;
        }
        self.repair(radiance)
    }

    /// The rare path of [`SampleRepairs::finite`], kept out of line.
    #[cold]
    #[inline(never)]
    fn repair(&mut self, radiance: Vec3A) -> Vec3A {
        let undefined = |c: f32| c.is_nan() || c == f32::NEG_INFINITY;
        let channels = radiance.to_array();
        if channels.into_iter().any(undefined) {
            self.undefined += 1;
        } else {
            self.saturated += 1;
        }
        // Finite channels are kept as they are.
        Vec3A::from(channels.map(|c| if undefined(c) { 0.0 } else { c.min(f32::MAX) }))
    }

    /// True if no sample needed a repair.
    pub fn none(&self) -> bool {
        *self == Self::default()
    }
}

impl std::ops::AddAssign for SampleRepairs {
    fn add_assign(&mut self, other: Self) {
        self.saturated += other.saturated;
        self.undefined += other.undefined;
    }
}

impl std::ops::Add for SampleRepairs {
    type Output = Self;
    fn add(mut self, other: Self) -> Self {
        self += other;
        self
    }
}
// ANCHOR_END: sample_repairs

/// Running mean and sum of squared deviations of one pixel's samples
/// (Welford's method, Knuth TAOCP vol. 2, §4.2.2), in `f64`: thousands of
/// samples add up without losing the small ones, and the variance is not
/// the difference of two large sums. Any f32 radiance squared fits in f64.
#[derive(Clone, Copy, Debug, Default)]
pub struct PixelAccumulator {
    mean: DVec3,
    squared_deviations: DVec3,
    count: u32,
}

impl PixelAccumulator {
    /// Adds one sample's radiance.
    pub fn add(&mut self, radiance: Vec3A) {
        let value = DVec3::from(radiance.to_array().map(f64::from));
        self.count += 1;
        let delta = value - self.mean;
        self.mean += delta / self.count as f64;
        self.squared_deviations += delta * (value - self.mean);
    }

    /// The count, sum and sum of squares of the samples so far: moments
    /// that add up over pixels, so that adaptive sampling
    /// (`render::adaptive`) can pool the samples of several pixels.
    pub fn moments(&self) -> Moments {
        let n = self.count as f64;
        Moments {
            count: n,
            sum: self.mean * n,
            sum_of_squares: self.squared_deviations + self.mean * self.mean * n,
        }
    }

    /// The mean and the estimated variance of the mean (zero for one sample).
    ///
    /// The variance of a mean of radiances near 1e20 exceeds the largest
    /// f32; where the mean itself is finite, the variance saturates at
    /// `f32::MAX` instead of becoming infinite, so the variance image is
    /// finite wherever the image is.
    pub fn finish(&self) -> (Vec3A, Vec3A) {
        let n = self.count.max(1) as f64;
        let variance_of_mean = if self.count > 1 {
            (self.squared_deviations / (n - 1.0)).max(DVec3::ZERO) / n
        } else {
            DVec3::ZERO
        };
        let mean = Vec3A::from(self.mean.as_vec3());
        let saturate = |variance: f64, mean: f32| {
            if mean.is_finite() {
                variance.min(f32::MAX as f64) as f32
            } else {
                variance as f32
            }
        };
        let variance = Vec3A::new(
            saturate(variance_of_mean.x, mean.x),
            saturate(variance_of_mean.y, mean.y),
            saturate(variance_of_mean.z, mean.z),
        );
        (mean, variance)
    }
}

/// The count, sum and sum of squares of a set of samples, per channel
/// ([`PixelAccumulator::moments`]); two sets together have the sums of
/// theirs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Moments {
    /// How many samples.
    pub count: f64,
    /// Their sum.
    pub sum: DVec3,
    /// The sum of their squares.
    pub sum_of_squares: DVec3,
}

impl std::ops::AddAssign for Moments {
    fn add_assign(&mut self, other: Self) {
        self.count += other.count;
        self.sum += other.sum;
        self.sum_of_squares += other.sum_of_squares;
    }
}

impl Moments {
    /// The sample standard deviation of the noisiest channel (zero below
    /// two samples): how spread out these samples are. From the sums the
    /// difference `Σx² − (Σx)²/n` can cancel, which only matters for a
    /// spread far below the values; it is clamped at zero.
    pub fn spread(&self) -> f64 {
        if self.count < 2.0 {
            return 0.0;
        }
        let deviations = self.sum_of_squares - self.sum * self.sum / self.count;
        let variance = deviations.max_element() / (self.count - 1.0);
        if variance.is_finite() {
            variance.max(0.0).sqrt()
        } else {
            0.0
        }
    }
}

/// A rendered image: per-pixel mean radiance and variance of the mean.
#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Mean radiance per pixel, row-major from the top-left.
    pub pixels: Vec<Vec3A>,
    /// Estimated variance of each pixel's mean.
    pub variance: Vec<Vec3A>,
}

impl Film {
    /// A black image of zero variance.
    pub fn black(width: u32, height: u32) -> Self {
        let pixels = vec![Vec3A::ZERO; width as usize * height as usize];
        Self {
            width,
            height,
            variance: pixels.clone(),
            pixels,
        }
    }

    /// [`Film::black`], or a message if memory for it cannot be had. The
    /// largest film the limits allow, 8192 x 8192, takes 2 GiB: where the
    /// address space is limited (`ulimit -v`), asking for it can fail, and
    /// a failed `vec!` aborts the program rather than saying so.
    pub fn try_black(width: u32, height: u32) -> Result<Self, String> {
        let count = width as usize * height as usize;
        // The message gives what the film takes in all, means and variances.
        let refused = |_| {
            let bytes = 2 * count as u64 * std::mem::size_of::<Vec3A>() as u64;
            memory::refusal(&format!("the film of {width}x{height} pixels"), bytes)
        };
        let pixels = memory::try_filled(count, Vec3A::ZERO).map_err(refused)?;
        let variance = memory::try_filled(count, Vec3A::ZERO).map_err(refused)?;
        Ok(Self {
            width,
            height,
            pixels,
            variance,
        })
    }

    /// The pixel at column `x`, row `y`.
    pub fn pixel(&self, x: u32, y: u32) -> Vec3A {
        self.pixels[(y * self.width + x) as usize]
    }

    /// True if every channel of every pixel is a finite number.
    pub fn is_finite(&self) -> bool {
        self.pixels.iter().all(|p| p.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// The check the chapters' "no NaN or inf pixel" tests rest on: true
    /// for a finite image, false once any channel of any pixel is not.
    #[test]
    fn a_film_is_finite_until_one_channel_is_not() {
        let mut film = Film {
            width: 2,
            height: 1,
            pixels: vec![Vec3A::new(0.5, 1e30, 0.0), Vec3A::ZERO],
            variance: vec![Vec3A::ZERO; 2],
        };
        assert!(film.is_finite());
        film.pixels[1].y = f32::NAN;
        assert!(!film.is_finite());
        film.pixels[1].y = f32::INFINITY;
        assert!(!film.is_finite());
    }

    #[test]
    fn finite_samples_pass_untouched_and_others_are_repaired_and_counted() {
        let mut repairs = SampleRepairs::default();
        let ordinary = Vec3A::new(0.5, 1e30, f32::MAX);
        assert_eq!(repairs.finite(ordinary), ordinary);
        assert!(repairs.none());
        let overflowed = repairs.finite(Vec3A::new(f32::INFINITY, 2.0, f32::INFINITY));
        assert_eq!(overflowed, Vec3A::new(f32::MAX, 2.0, f32::MAX));
        assert_eq!((repairs.saturated, repairs.undefined), (1, 0));
        // A NaN channel is undefined even beside an infinite one.
        let undefined = repairs.finite(Vec3A::new(f32::NAN, f32::INFINITY, 3.0));
        assert_eq!(undefined, Vec3A::new(0.0, f32::MAX, 3.0));
        let negative = repairs.finite(Vec3A::new(1.0, f32::NEG_INFINITY, 0.0));
        assert_eq!(negative, Vec3A::new(1.0, 0.0, 0.0));
        assert_eq!((repairs.saturated, repairs.undefined), (1, 2));
        assert!(!repairs.none());
    }

    #[test]
    fn saturated_samples_average_to_a_finite_pixel() {
        // Without the repair, the second +inf sample gives inf - inf = NaN.
        let mut repairs = SampleRepairs::default();
        let mut pixel = PixelAccumulator::default();
        for value in [f32::INFINITY, f32::INFINITY, 1.0, 0.0] {
            pixel.add(repairs.finite(Vec3A::splat(value)));
        }
        let (mean, variance) = pixel.finish();
        assert!(
            mean.is_finite() && variance.is_finite(),
            "{mean} {variance}"
        );
        assert_relative_eq!(mean.x, f32::MAX / 2.0, max_relative = 1e-6);
        assert_eq!(repairs.saturated, 2);
    }

    #[test]
    fn mean_and_variance_of_the_mean() {
        let mut pixel = PixelAccumulator::default();
        for value in [1.0, 2.0, 3.0, 4.0] {
            pixel.add(Vec3A::splat(value));
        }
        let (mean, variance) = pixel.finish();
        assert_relative_eq!(mean.x, 2.5);
        // Sample variance 5/3, divided by n = 4.
        assert_relative_eq!(variance.x, 5.0 / 12.0, epsilon = 1e-6);
    }

    /// Samples near f32's largest values: the mean is finite, and the
    /// variance of the mean (about 1e76 here) saturates instead of becoming
    /// infinite. Radiances around 1e20 already overflowed the f32
    /// variance before.
    #[test]
    fn the_variance_is_finite_wherever_the_mean_is() {
        for scale in [1e20f32, 1e30, 1e38] {
            let mut pixel = PixelAccumulator::default();
            for value in [1.0, 3.0, 0.5, 3.0] {
                pixel.add(Vec3A::splat(value * scale));
            }
            let (mean, variance) = pixel.finish();
            assert!(mean.is_finite(), "mean {mean:?} at {scale}");
            assert!(variance.is_finite(), "variance {variance:?} at {scale}");
            assert!(variance.x > 0.0, "variance {variance:?} at {scale}");
        }
        // A moderate scale keeps its exact value: sample variance 5.1875 / 3,
        // divided by n = 4, times 1e15².
        let mut pixel = PixelAccumulator::default();
        for value in [1.0, 3.0, 0.5, 3.0] {
            pixel.add(Vec3A::splat(value * 1e15));
        }
        assert_relative_eq!(
            pixel.finish().1.x,
            5.1875 / 12.0 * 1e30,
            max_relative = 1e-6
        );
    }
}
