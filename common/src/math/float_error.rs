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
    Vec3A::new(
        one_ulp_towards(moved.x, offset.x),
        one_ulp_towards(moved.y, offset.y),
        one_ulp_towards(moved.z, offset.z),
    )
}
// ANCHOR_END: offset_ray_origin

// ANCHOR: one_ulp_towards
/// `value` stepped to the next `f32` up if `offset` is positive, down if it
/// is negative, and left alone if it is zero: `f32::next_up`,
/// `f32::next_down` or nothing, bit for bit.
///
/// Floats of one sign are ordered like their bit patterns, so for a finite
/// non-zero value the next `f32` either way is the neighbouring pattern:
/// one more is one step away from zero, the offset's way when the two have
/// the same sign, and one less is one step towards zero. Choosing between
/// them takes no branch on the offset's sign, which is as often positive
/// as negative and so defeats the branch predictor (`next_up` and
/// `next_down` would each test it, and then zero, infinity and NaN). The
/// rare zero, infinite or NaN value still takes those two.
#[inline]
fn one_ulp_towards(value: f32, offset: f32) -> f32 {
    let bits = value.to_bits();
    // Finite and non-zero: a magnitude whose bits are 1 to f32::MAX's.
    let finite_non_zero = (1..=f32::MAX.to_bits()).contains(&value.abs().to_bits());
    if offset == 0.0 {
        value
    } else if finite_non_zero && !offset.is_nan() {
        let same_sign = (bits ^ offset.to_bits()) >> 31 == 0;
        f32::from_bits(if same_sign { bits + 1 } else { bits - 1 })
    } else if offset > 0.0 {
        value.next_up()
    } else if offset < 0.0 {
        value.next_down()
    } else {
        value
    }
}
// ANCHOR_END: one_ulp_towards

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

    /// The bit trick is `next_up` / `next_down` exactly, on every kind of
    /// float: zeros, subnormals, the ends of the normal range, powers of
    /// two (where the spacing changes), infinities, NaN, and a spread of
    /// ordinary values, with offsets of both signs, zero, infinite and NaN.
    #[test]
    fn one_ulp_towards_is_next_up_or_next_down() {
        let reference = |value: f32, offset: f32| {
            if offset > 0.0 {
                value.next_up()
            } else if offset < 0.0 {
                value.next_down()
            } else {
                value
            }
        };
        let mut values = vec![
            0.0,
            f32::from_bits(1),
            f32::from_bits(0x007f_ffff),
            f32::MIN_POSITIVE,
            f32::EPSILON,
            0.5,
            1.0,
            2.0,
            1e-30,
            1e30,
            f32::MAX,
            f32::INFINITY,
            f32::NAN,
        ];
        values.extend((0..2000).map(|i| f32::from_bits(i * 2_147_483 + 12_345)));
        values.extend((-40..=40).map(|i| i as f32 * 0.37));
        let values: Vec<f32> = values.iter().flat_map(|&v| [v, -v]).collect();
        let offsets = [
            0.0,
            -0.0,
            f32::from_bits(1),
            -f32::from_bits(1),
            1e-3,
            -1e-3,
            f32::MAX,
            -f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        for &value in &values {
            for &offset in &offsets {
                assert_eq!(
                    one_ulp_towards(value, offset).to_bits(),
                    reference(value, offset).to_bits(),
                    "{value:e} ({:#x}) towards {offset:e}",
                    value.to_bits()
                );
            }
        }
    }

    #[test]
    fn zero_error_leaves_the_point_where_it_is() {
        let p = Vec3A::new(1.0, 1.0, 1.0);
        let origin = offset_ray_origin(p, Vec3A::ZERO, Vec3A::Y, Vec3A::Y);
        assert_eq!(origin, p);
    }
}
