//! Shared by chapter 2's tests: Lambert's closed form for the irradiance
//! from a polygon, and the significance level of the statistical checks.

#![allow(dead_code)]

use common::light::RectangleLight;
use common::math::Vec3A;
use glam::DVec3;
use statrs::distribution::{ContinuousCDF, Normal};

// ANCHOR: lambert_irradiance
/// Irradiance at `reference` (unit surface normal `normal`) from a
/// one-sided rectangle light of radiance `radiance`, unoccluded, by
/// Lambert's polygon formula (Lambert 1760; Arvo, "Applications of
/// Irradiance Tensors", SIGGRAPH 1995, eq. 7):
///
/// `E = (L / 2) Σ_i Θ_i  n · unit(v_(i+1) × v_i)`,
///
/// with `v_i` the corners relative to the point in the order corner,
/// `+edge_u`, `+edge_u+edge_v`, `+edge_v`, and `Θ_i` the angle between
/// `v_i` and `v_(i+1)`. That order runs counter-clockwise about the light's
/// normal `edge_u × edge_v`; seen from a point in front of the light it runs
/// clockwise, hence `v_(i+1) × v_i` (each such cross product points from the
/// point towards the light's side of the edge's great circle). The polygon
/// is first clipped to the point's upper hemisphere `n · v ≥ 0`, where the
/// cosine factor is positive, and the light gives nothing from behind.
pub fn lambert_irradiance(light: &RectangleLight, reference: Vec3A, normal: Vec3A) -> f64 {
    let rectangle = light.rectangle;
    let x = reference.as_dvec3();
    let n = normal.as_dvec3();
    let corner = rectangle.corner.as_dvec3();
    let (u, v) = (rectangle.edge_u.as_dvec3(), rectangle.edge_v.as_dvec3());
    if (x - corner).dot(rectangle.normal.as_dvec3()) <= 0.0 {
        return 0.0;
    }
    let polygon = [corner, corner + u, corner + u + v, corner + v].map(|p| p - x);
    let clipped = clip_to_hemisphere(&polygon, n);
    let mut sum = 0.0;
    for i in 0..clipped.len() {
        let (a, b) = (clipped[i], clipped[(i + 1) % clipped.len()]);
        let cross = b.cross(a);
        let length = cross.length();
        if length > 0.0 {
            let angle = length.atan2(a.dot(b));
            sum += angle * n.dot(cross / length);
        }
    }
    light.radiance.x as f64 * sum / 2.0
}
// ANCHOR_END: lambert_irradiance

/// Sutherland-Hodgman clipping of a polygon to `n · v ≥ 0`.
fn clip_to_hemisphere(polygon: &[DVec3], n: DVec3) -> Vec<DVec3> {
    let mut out = Vec::new();
    for i in 0..polygon.len() {
        let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
        let (da, db) = (n.dot(a), n.dot(b));
        if da >= 0.0 {
            out.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            out.push(a + (b - a) * (da / (da - db)));
        }
    }
    if out.len() < 3 { Vec::new() } else { out }
}

/// The two-sided critical |z| for `comparisons` tests at family-wise
/// significance `alpha`, Sidak-corrected: each test at
/// `1 - (1 - alpha)^(1 / comparisons)`.
pub fn sidak_critical_z(alpha: f64, comparisons: usize) -> f64 {
    let each = 1.0 - (1.0 - alpha).powf(1.0 / comparisons as f64);
    Normal::standard().inverse_cdf(1.0 - each / 2.0)
}

/// Mean and standard error of the mean of `values`.
pub fn mean_and_standard_error(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt())
}
