//! Step checks for the warps of the appendix "Sampling and how we test it":
//! one module per warp, each run on its own with
//! `cargo test -p common --test steps WARP` (for instance
//! `cargo test -p common --test steps disk`).
//!
//! Each check feeds the warp, through the same public function the tracer
//! calls, a midpoint grid of `u ∈ [0, 1)²` and compares an average over
//! the warped points with its closed form: a moment of the density, or the
//! fraction of points in a region whose measure is known. A midpoint grid
//! is deterministic and integrates these smooth functions with an error of
//! order `1 / GRID²`, far below the tolerances, while any wrong density
//! (a missing square root, a swapped angle) moves the averages by percents.
//! The appendix's chi-square tests, in the warps' own unit tests, check the
//! whole density; these name the one step a reader is rewriting.

use approx::assert_relative_eq;
use common::math::{Vec2, Vec3A};
use common::sampling::warps;
use common::shapes::Rectangle;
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

/// 1 where `condition` holds, else 0: the mean of it is a fraction.
fn indicator(condition: bool) -> f64 {
    if condition { 1.0 } else { 0.0 }
}

mod disk {
    use super::*;
    use warps::{
        square_to_uniform_disk_concentric as warp, square_to_uniform_disk_concentric_pdf as pdf,
    };

    #[test]
    fn points_are_uniform_over_the_unit_disk() {
        // Uniform on the disk of radius 1: E[r²] = 1/2, and the disk of
        // radius 1/2 holds a quarter of the points.
        assert!(grid_mean(|u| indicator(warp(u).length() <= 1.0 + 1e-6)) == 1.0);
        assert_relative_eq!(
            grid_mean(|u| warp(u).length_squared() as f64),
            0.5,
            max_relative = 1e-3
        );
        assert_relative_eq!(
            grid_mean(|u| indicator(warp(u).length() < 0.5)),
            0.25,
            max_relative = 1e-2
        );
        // The four quadrants get equal shares.
        assert_relative_eq!(
            grid_mean(|u| indicator(warp(u).x > 0.0 && warp(u).y > 0.0)),
            0.25,
            max_relative = 1e-2
        );
    }

    #[test]
    fn the_density_is_one_over_pi() {
        assert_relative_eq!(pdf(Vec2::new(0.3, -0.2)), 1.0 / PI, max_relative = 1e-6);
    }
}

mod uniform_hemisphere {
    use super::*;
    use warps::{square_to_uniform_hemisphere as warp, square_to_uniform_hemisphere_pdf as pdf};

    #[test]
    fn directions_are_uniform_over_the_upper_hemisphere() {
        // Uniform per steradian: cos θ is uniform on [0, 1], so E[cos θ] = 1/2
        // and E[cos² θ] = 1/3.
        assert!(
            grid_mean(|u| indicator(warp(u).z >= 0.0 && (warp(u).length() - 1.0).abs() < 1e-5))
                == 1.0
        );
        assert_relative_eq!(grid_mean(|u| warp(u).z as f64), 0.5, max_relative = 1e-3);
        assert_relative_eq!(
            grid_mean(|u| (warp(u).z as f64).powi(2)),
            1.0 / 3.0,
            max_relative = 1e-3
        );
        assert_relative_eq!(pdf(Vec3A::Z), 0.5 / PI, max_relative = 1e-6);
    }
}

mod cosine_hemisphere {
    use super::*;
    use warps::{square_to_cosine_hemisphere as warp, square_to_cosine_hemisphere_pdf as pdf};

    #[test]
    fn directions_follow_the_cosine() {
        // Density cos θ / π: E[cos θ] = 2/3 and E[cos² θ] = 1/2 (against
        // 1/2 and 1/3 for uniform directions).
        assert!(
            grid_mean(|u| indicator(warp(u).z >= 0.0 && (warp(u).length() - 1.0).abs() < 1e-5))
                == 1.0
        );
        assert_relative_eq!(
            grid_mean(|u| warp(u).z as f64),
            2.0 / 3.0,
            max_relative = 1e-3
        );
        assert_relative_eq!(
            grid_mean(|u| (warp(u).z as f64).powi(2)),
            0.5,
            max_relative = 1e-3
        );
    }

    #[test]
    fn the_density_is_cos_theta_over_pi() {
        let direction = Vec3A::new(0.6, 0.0, 0.8);
        assert_relative_eq!(pdf(direction), 0.8 / PI, max_relative = 1e-5);
    }
}

mod uniform_rectangle {
    use super::*;
    use warps::{square_to_rectangle as warp, square_to_rectangle_pdf as pdf};

    #[test]
    fn points_are_uniform_over_the_rectangle() {
        let rectangle = Rectangle::new(
            Vec3A::new(1.0, 2.0, 3.0),
            Vec3A::new(2.0, 0.0, 0.0),
            Vec3A::new(0.0, 0.0, 0.25),
        );
        // Uniform: the mean point is the centre (2, 2, 3.125), every point is
        // in the rectangle's plane, and the half x < 2 holds half of them.
        let mean_x = grid_mean(|u| warp(u, &rectangle).x as f64);
        let mean_z = grid_mean(|u| warp(u, &rectangle).z as f64);
        assert_relative_eq!(mean_x, 2.0, max_relative = 1e-5);
        assert_relative_eq!(mean_z, 3.125, max_relative = 1e-5);
        assert!(grid_mean(|u| indicator((warp(u, &rectangle).y - 2.0).abs() < 1e-6)) == 1.0);
        assert_relative_eq!(
            grid_mean(|u| indicator(warp(u, &rectangle).x < 1.5)),
            0.25,
            max_relative = 1e-2
        );
        // Density 1 / area = 1 / 0.5.
        assert_relative_eq!(pdf(&rectangle), 2.0, max_relative = 1e-6);
    }
}

mod spherical_rectangle {
    use super::*;
    use warps::SphericalRectangle;

    /// A square of side `2 half_side` in the plane y = `height`, centred
    /// above the origin and facing down.
    fn square_above(half_side: f32, height: f32) -> Rectangle {
        Rectangle::new(
            Vec3A::new(-half_side, height, -half_side),
            Vec3A::new(2.0 * half_side, 0.0, 0.0),
            Vec3A::new(0.0, 0.0, 2.0 * half_side),
        )
    }

    #[test]
    fn the_solid_angle_of_a_square() {
        // Seen from a point on its axis at distance d, a square of half side
        // a subtends Ω = 4 asin(a² / (a² + d²)).
        for (half_side, height) in [(0.5f32, 1.0f32), (1.0, 0.2), (0.1, 3.0)] {
            let spherical = SphericalRectangle::new(Vec3A::ZERO, &square_above(half_side, height))
                .expect("the origin sees the square");
            let (a, d) = (half_side as f64, height as f64);
            let expected = 4.0 * (a * a / (a * a + d * d)).asin();
            assert_relative_eq!(
                spherical.solid_angle() as f64,
                expected,
                max_relative = 1e-4
            );
        }
    }

    #[test]
    fn samples_give_the_irradiance_of_a_square() {
        // Uniform by solid angle, E[cos θ] Ω is the irradiance of a light of
        // unit radiance, in closed form for the point under the square's
        // centre: 4 X / √(1 + X²) atan(X / √(1 + X²)), X = a / d (four times
        // the corner view factor of a parallel rectangle, times π).
        for (half_side, height) in [(0.5f32, 1.0f32), (1.0, 0.2)] {
            let rectangle = square_above(half_side, height);
            let spherical = SphericalRectangle::new(Vec3A::ZERO, &rectangle)
                .expect("the origin sees the square");
            let omega = spherical.solid_angle() as f64;
            let estimate = grid_mean(|u| {
                let point = spherical.sample(u).point;
                assert!(
                    (point.y - height).abs() < 1e-4 * height.max(1.0),
                    "{point} is off the square's plane"
                );
                point.normalize().y as f64 * omega
            });
            let x = half_side as f64 / height as f64;
            let root = (1.0 + x * x).sqrt();
            let expected = 4.0 * x / root * (x / root).atan();
            assert_relative_eq!(estimate, expected, max_relative = 2e-3);
            // Uniform by solid angle: the four quarters of the square, of
            // equal solid angle, get equal shares.
            let quarter = grid_mean(|u| {
                let point = spherical.sample(u).point;
                indicator(point.x > 0.0 && point.z > 0.0)
            });
            assert_relative_eq!(quarter, 0.25, max_relative = 1e-2);
            assert_relative_eq!(
                spherical.sample(Vec2::splat(0.3)).pdf as f64,
                1.0 / omega,
                max_relative = 1e-4
            );
        }
    }
}
