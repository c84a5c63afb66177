//! Floating-point error bounds and robust ray spawning (chapter 1).
//!
//! A hit point computed in floating point lies a little off the true surface.
//! A secondary ray started exactly there may hit the same surface again
//! ("shadow acne"), and a fixed epsilon such as `0.001` fails for tiny or far
//! away objects. Instead every shape reports a conservative bound on the
//! error of its hit point and the ray origin is pushed just past it, along
//! the normal, to the side the new ray leaves on. This follows pbrt-v4,
//! sections 6.8.4 ("Bounding intersection point error") and 6.8.6
//! ("Robust spawned ray origins").

use glam::Vec3A;

/// The bound `n ε / (1 − n ε)` on the relative error of `n` chained
/// floating-point operations, where `ε` is half the machine epsilon
/// (Higham, "Accuracy and Stability of Numerical Algorithms", 2002, §3.1).
pub fn gamma(n: u32) -> f32 {
    let n_epsilon = n as f32 * (f32::EPSILON * 0.5);
    n_epsilon / (1.0 - n_epsilon)
}

// ANCHOR: offset_ray_origin
/// The origin for a ray leaving the point `p` (with absolute error at most
/// `error` per axis) on the surface with normal `normal`, towards `direction`.
///
/// The origin is moved along the normal by the projection of the error box
/// onto it, to the side `direction` points to, and then rounded one ulp
/// further away so that the rounding of the addition cannot undo the offset.
#[inline]
pub fn offset_ray_origin(p: Vec3A, error: Vec3A, normal: Vec3A, direction: Vec3A) -> Vec3A {
    let distance = normal.abs().dot(error);
    let mut offset = distance * normal;
    if direction.dot(normal) < 0.0 {
        offset = -offset;
    }
    let moved = p + offset;
    let round_away = |value: f32, offset: f32| {
        if offset > 0.0 {
            value.next_up()
        } else if offset < 0.0 {
            value.next_down()
        } else {
            value
        }
    };
    Vec3A::new(
        round_away(moved.x, offset.x),
        round_away(moved.y, offset.y),
        round_away(moved.z, offset.z),
    )
}
// ANCHOR_END: offset_ray_origin

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_grows_with_the_number_of_operations() {
        assert!(gamma(1) > f32::EPSILON * 0.5);
        assert!(gamma(5) > 5.0 * f32::EPSILON * 0.5);
        assert!(gamma(5) < gamma(7));
    }

    #[test]
    fn offset_moves_to_the_side_of_the_direction() {
        let p = Vec3A::new(1.0, 2.0, 3.0);
        let error = Vec3A::splat(1e-3);
        let normal = Vec3A::Y;
        let up = offset_ray_origin(p, error, normal, Vec3A::new(0.3, 1.0, 0.0));
        let down = offset_ray_origin(p, error, normal, Vec3A::new(0.3, -1.0, 0.0));
        assert!(up.y > p.y + 1e-3);
        assert!(down.y < p.y - 1e-3);
        assert_eq!(up.x, p.x);
    }

    #[test]
    fn zero_error_leaves_the_point_where_it_is() {
        let p = Vec3A::new(1.0, 1.0, 1.0);
        let origin = offset_ray_origin(p, Vec3A::ZERO, Vec3A::Y, Vec3A::Y);
        assert_eq!(origin, p);
    }
}
