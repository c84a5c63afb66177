//! Step checks of chapter 3's warps: `cargo test -p rough-reflection --test
//! steps phong_lobe` (or `constrained_region`) checks one warp against its
//! closed-form moments, through the function the tracer calls.

use approx::assert_relative_eq;
use common::math::{Vec2, Vec3A};

use std::f32::consts::PI;

/// Points per side of the midpoint grid.
const GRID: u32 = 256;

/// The mean of `f` over the midpoint grid of the unit square.
fn grid_mean(f: impl Fn(Vec2) -> f64) -> f64 {
    let mut sum = 0.0;
    for j in 0..GRID {
        for i in 0..GRID {
            let u = Vec2::new(
                (i as f32 + 0.5) / GRID as f32,
                (j as f32 + 0.5) / GRID as f32,
            );
            sum += f(u);
        }
    }
    sum / (GRID * GRID) as f64
}

mod phong_lobe {
    use super::*;
    use rough_reflection::phong_lobe::{
        square_to_phong_lobe as warp, square_to_phong_lobe_pdf as pdf,
    };

    #[test]
    fn the_mean_cosine_is_n_plus_1_over_n_plus_2() {
        // Density (n + 1) / (2π) cos^n θ: E[cos θ] = (n + 1) / (n + 2), and
        // the mean direction lies along the axis, whichever way it points.
        let axis = Vec3A::new(1.0, 2.0, -2.0) / 3.0;
        for exponent in [0.0f32, 1.0, 10.0, 100.0] {
            let expected = (exponent as f64 + 1.0) / (exponent as f64 + 2.0);
            let mean_cos = grid_mean(|u| warp(u, axis, exponent).dot(axis) as f64);
            assert_relative_eq!(mean_cos, expected, max_relative = 1e-3);
            let sideways = grid_mean(|u| warp(u, axis, exponent).cross(axis).x as f64);
            assert!(
                sideways.abs() < 1e-3,
                "n = {exponent}: mean off the axis {sideways}"
            );
        }
    }

    #[test]
    fn the_density_is_normalised() {
        // At the pole: (n + 1) / (2π).
        assert_relative_eq!(
            pdf(Vec3A::Z, Vec3A::Z, 10.0),
            11.0 / (2.0 * PI),
            max_relative = 1e-5
        );
    }
}

mod constrained_region {
    use super::*;
    use rough_reflection::constrained_region::square_to_constrained_region as warp;

    #[test]
    fn the_polar_angle_is_linear_in_u() {
        // The 2005 scheme maps u.y linearly onto [0, φ_max]: the polar angle
        // is uniform, so E[cos α] = sin φ_max / φ_max (not the uniform
        // solid-angle value, which is the point of the appendix's section).
        let axis = Vec3A::new(0.0, 1.0, 0.0);
        for polar_angle_max in [0.3f32, 1.0, std::f32::consts::FRAC_PI_2] {
            let expected = (polar_angle_max as f64).sin() / polar_angle_max as f64;
            let mean_cos = grid_mean(|u| warp(u, axis, polar_angle_max).dot(axis) as f64);
            assert_relative_eq!(mean_cos, expected, max_relative = 1e-3);
        }
    }
}
