//! The energy-normalised Phong BRDF (chapter 1).
//!
//! `f(wo, wi) = ρ / π + k_s (n + 2) / (2π) cos^n α`, with α the angle
//! between the viewer direction `wo` and the mirror image of the light
//! direction `wi`. The factor `(n + 2) / (2π)` makes the specular lobe
//! reflect exactly `k_s` of the light arriving along the normal, for every
//! exponent `n` (Lafortune and Willems 1994), so a larger exponent gives a
//! sharper highlight, not a darker one. The power comes from libm so that
//! renders are bit-identical across platforms.
//! `1 − cos α` is computed as `|r − v|² / 2`, which keeps sharp lobes
//! (exponents up to 1e7) accurate; see [`phong_brdf`].

use common::math::Vec3A;
use common::optics::reflect;
use std::f32::consts::{FRAC_1_PI, PI};

// ANCHOR: phong_brdf
/// The BRDF value for light arriving from `to_light` and leaving towards
/// `to_viewer`, both unit vectors on the side of the unit `normal`.
pub fn phong_brdf(
    albedo: Vec3A,
    specular: Vec3A,
    exponent: f32,
    normal: Vec3A,
    to_light: Vec3A,
    to_viewer: Vec3A,
) -> Vec3A {
    let diffuse = albedo * FRAC_1_PI;
    if specular == Vec3A::ZERO {
        return diffuse;
    }
    let mirrored_light = reflect(-to_light, normal);
    // 1 − cos α = |r − v|² / 2 for unit r and v. Taken from the dot product
    // instead, it would carry the dot's rounding of about 1e-7, which is
    // the whole of 1 − cos α inside a lobe of exponent 1e7 (+18% energy
    // there, +2.4% at 1e6). Then cos^n α = exp(n ln(1 − x)), with log1p
    // accurate for the tiny x of a sharp lobe.
    let one_minus_cos_alpha = 0.5 * (mirrored_light - to_viewer).length_squared();
    // Outside the lobe's hemisphere (cos α ≤ 0): skip the (costly) power.
    if one_minus_cos_alpha >= 1.0 {
        return diffuse;
    }
    // Far outside a sharp lobe the power is exactly zero: ln(1 − x) < −x,
    // so n x > 104 makes the exponent below −104, where libm's expf
    // returns 0 (its results are subnormal down to −103.97 and zero
    // beyond). Skipping both functions there changes no bit of the result.
    if exponent * one_minus_cos_alpha > 104.0 {
        return diffuse;
    }
    let power = libm::expf(exponent * libm::log1pf(-one_minus_cos_alpha));
    let lobe = (exponent + 2.0) / (2.0 * PI) * power;
    diffuse + specular * lobe
}
// ANCHOR_END: phong_brdf

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Reflected fraction of light arriving along the normal, by midpoint
    /// quadrature over the outgoing directions within `θ_max` of the
    /// normal, where `θ_max` is 12 lobe widths `1 / √n` (cos^n θ is below
    /// e^-70 beyond) or the whole hemisphere, whichever is smaller.
    fn albedo_at_normal_incidence(exponent: f32) -> f32 {
        let (steps_theta, steps_phi) = (4000, 8);
        let theta_max = (12.0 / (exponent as f64 + 1.0).sqrt()).min(std::f64::consts::FRAC_PI_2);
        let mut total = 0.0f64;
        for i in 0..steps_theta {
            let theta = (i as f64 + 0.5) / steps_theta as f64 * theta_max;
            for j in 0..steps_phi {
                let phi = (j as f64 + 0.5) / steps_phi as f64 * std::f64::consts::TAU;
                let out = Vec3A::new(
                    (theta.sin() * phi.cos()) as f32,
                    (theta.sin() * phi.sin()) as f32,
                    theta.cos() as f32,
                );
                let f =
                    phong_brdf(Vec3A::ZERO, Vec3A::ONE, exponent, Vec3A::Z, Vec3A::Z, out).x as f64;
                let solid_angle = theta.sin()
                    * (theta_max / steps_theta as f64)
                    * (std::f64::consts::TAU / steps_phi as f64);
                total += f * theta.cos() * solid_angle;
            }
        }
        total as f32
    }

    #[test]
    fn the_specular_lobe_reflects_exactly_ks_at_normal_incidence() {
        // Analytically ∫ (n+2)/(2π) cos^(n+1) θ dω = 1 for every n, up to
        // the 1e7 the scene format allows.
        for exponent in [0.0, 1.0, 10.0, 100.0, 1000.0, 1e6, 1e7] {
            assert_relative_eq!(
                albedo_at_normal_incidence(exponent),
                1.0,
                max_relative = 2e-3
            );
        }
    }

    #[test]
    fn the_diffuse_part_is_albedo_over_pi() {
        let f = phong_brdf(
            Vec3A::splat(0.5),
            Vec3A::ZERO,
            10.0,
            Vec3A::Z,
            Vec3A::Z,
            Vec3A::X,
        );
        assert_relative_eq!(f.x, 0.5 / PI);
    }

    #[test]
    fn huge_exponents_stay_finite() {
        for exponent in [1e4, 1e6, 1e7] {
            for to_viewer in [Vec3A::Z, Vec3A::new(1e-4, 0.0, 1.0).normalize(), Vec3A::X] {
                let f = phong_brdf(
                    Vec3A::ZERO,
                    Vec3A::ONE,
                    exponent,
                    Vec3A::Z,
                    Vec3A::Z,
                    to_viewer,
                );
                assert!(f.is_finite() && f.x >= 0.0, "n = {exponent}: {f:?}");
            }
        }
    }

    /// The skip of the power where it is zero changes no bit: against the
    /// power computed everywhere, with no diffuse part to hide a small
    /// lobe, over exponents 1 to 1e7 and angles out to 90 degrees.
    #[test]
    fn skipping_the_zero_power_changes_no_bit() {
        for exponent in [1.0, 10.0, 100.0, 400.0, 1e4, 1e6, 1e7] {
            for step in 0..20_000 {
                let angle = step as f32 / 20_000.0 * std::f32::consts::FRAC_PI_2;
                let to_viewer = Vec3A::new(angle.sin(), 0.0, angle.cos());
                let f = phong_brdf(
                    Vec3A::ZERO,
                    Vec3A::ONE,
                    exponent,
                    Vec3A::Z,
                    Vec3A::Z,
                    to_viewer,
                );
                let x = 0.5 * (Vec3A::Z - to_viewer).length_squared();
                let full = if x >= 1.0 {
                    0.0
                } else {
                    let power = libm::expf(exponent * libm::log1pf(-x));
                    (exponent + 2.0) / (2.0 * PI) * power
                };
                assert_eq!(f.x.to_bits(), full.to_bits(), "n = {exponent}, x = {x}");
            }
        }
    }
}
