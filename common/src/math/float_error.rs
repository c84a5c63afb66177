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
/// onto it, to the side `direction` points to, and then stepped at least
/// one representable `f32` further away on each axis the offset moves, so
/// that the rounding of the addition cannot undo the offset.
#[inline]
pub fn offset_ray_origin(p: Vec3A, error: Vec3A, normal: Vec3A, direction: Vec3A) -> Vec3A {
    let distance = normal.abs().dot(error);
    let mut offset = distance * normal;
    if direction.dot(normal) < 0.0 {
        offset = -offset;
    }
    let moved = p + offset;
    step_past_rounding(moved, offset)
}
// ANCHOR_END: offset_ray_origin

// ANCHOR: step_past_rounding
/// `moved` stepped, on each axis, at least one and at most two
/// representable `f32`s further the way `offset` points, and left alone
/// on an axis where `offset` is zero.
///
/// The step is `|moved| ε` (with `ε = 2⁻²³`, `f32::EPSILON`). A float of
/// magnitude in `[2ᵉ, 2ᵉ⁺¹)` has neighbours `2ᵉ ε` apart, so `|moved| ε`
/// is at least that spacing and less than twice it. The product is exact
/// (a multiplication by a power of two) unless it falls below the normal
/// range, and there it rounds to a multiple of the smallest subnormal,
/// which the spacing also is, so it stays between one and two spacings.
/// Adding it therefore lands one or two neighbours away, whichever way it
/// rounds. `f32::next_up` and
/// `next_down` would step exactly one, but one axis at a time, each with a
/// branch on a sign that is as often positive as negative; this is four
/// vector operations for all three axes at once. The `min` keeps an
/// infinite coordinate's step finite, so that stepping it back towards
/// zero gives infinity, not `∞ − ∞`. A zero or subnormal `moved` gets no
/// step or a tiny one, and needs none: a sum whose result is zero or
/// subnormal is exact.
#[inline]
fn step_past_rounding(moved: Vec3A, offset: Vec3A) -> Vec3A {
    let step = (moved.abs() * f32::EPSILON)
        .min(Vec3A::splat(f32::MAX))
        .copysign(offset);
    Vec3A::select(offset.cmpeq(Vec3A::ZERO), moved, moved + step)
}
// ANCHOR_END: step_past_rounding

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

    /// Every kind of coordinate: zeros, subnormals, the ends of the normal
    /// range, powers of two (where the spacing changes), infinities, NaN,
    /// and a spread of ordinary values, each with both signs.
    fn coordinates() -> Vec<f32> {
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
        values.iter().flat_map(|&v| [v, -v]).collect()
    }

    /// How many representable `f32`s lie from `from` to `to` (both
    /// finite, neither NaN), counted with sign: floats of one sign are
    /// ordered like their bit patterns.
    fn steps_between(from: f32, to: f32) -> i64 {
        let key = |x: f32| {
            let bits = i64::from(x.to_bits() & 0x7fff_ffff);
            if x.is_sign_negative() { -bits } else { bits }
        };
        key(to) - key(from)
    }

    /// The step goes one or two representable floats the offset's way from
    /// every normal coordinate, goes at most two from a zero or a
    /// subnormal (which need none: a sum whose result is zero or subnormal
    /// is exact, so there is no rounding to undo), keeps infinities and NaN
    /// as they are, and does nothing where the offset is zero. NaN offsets are left out: a NaN offset
    /// makes `moved` NaN, which is then kept.
    #[test]
    fn the_step_is_one_or_two_floats_the_offsets_way() {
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
        ];
        for value in coordinates() {
            for offset in offsets {
                let stepped = step_past_rounding(Vec3A::splat(value), Vec3A::splat(offset)).x;
                let context = format!("{value:e} ({:#x}) towards {offset:e}", value.to_bits());
                if value.is_nan() {
                    assert!(stepped.is_nan(), "{context}");
                } else if offset == 0.0 || value.is_infinite() {
                    assert_eq!(stepped.to_bits(), value.to_bits(), "{context}");
                } else if value.abs() < f32::MIN_POSITIVE {
                    // Zero or subnormal: no step is needed, and the step
                    // rounds to nothing or to the spacing there.
                    let steps = steps_between(value, stepped) * offset.signum() as i64;
                    assert!((0..=2).contains(&steps), "{context}: {steps} steps");
                } else if stepped.is_infinite() {
                    // Stepping up from f32::MAX overflows, as next_up does.
                    assert_eq!(value.abs(), f32::MAX, "{context}");
                } else {
                    let steps = steps_between(value, stepped) * offset.signum() as i64;
                    assert!((1..=2).contains(&steps), "{context}: {steps} steps");
                }
            }
        }
    }

    /// What the step is for: however the addition `p + offset` rounds, the
    /// origin lies at least the full offset away from `p` on every axis,
    /// measured exactly (in f64, where the difference of two `f32`s is
    /// exact).
    #[test]
    fn the_origin_is_never_short_of_the_exact_offset() {
        let finite: Vec<f32> = coordinates()
            .into_iter()
            .filter(|v| v.is_finite() && v.abs() < 1e30)
            .collect();
        for &p in &finite {
            for &offset in &[1e-7_f32, 3.3e-5, 0.01, 0.7, 1.1e3, 5e7] {
                for offset in [offset * p.abs().max(1e-20), offset] {
                    for offset in [offset, -offset] {
                        let moved = Vec3A::splat(p) + Vec3A::splat(offset);
                        let origin = step_past_rounding(moved, Vec3A::splat(offset)).x;
                        let travelled =
                            (f64::from(origin) - f64::from(p)) * f64::from(offset.signum());
                        assert!(
                            travelled >= f64::from(offset.abs()),
                            "p = {p:e}, offset {offset:e}: origin {origin:e} is only {travelled:e} away"
                        );
                    }
                }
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
