//! The procedural checkerboard (chapter 1), the floor of Whitted's 1980 image.

use crate::math::{Vec2, Vec3A};

/// Squares of two colours, `frequency` squares per unit of u and of v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checker {
    /// Colour of the squares where `floor(u f) + floor(v f)` is even.
    pub even: Vec3A,
    /// Colour of the other squares.
    pub odd: Vec3A,
    /// Squares per unit of texture coordinate.
    pub frequency: f32,
}

impl Checker {
    /// The checker's colour at `uv`.
    pub fn evaluate(&self, uv: Vec2) -> Vec3A {
        let scaled = uv * self.frequency;
        // Each coordinate on its own: `max_element` would drop a NaN.
        let even = if scaled.x.abs() < SMALL_CELLS && scaled.y.abs() < SMALL_CELLS {
            // The usual case, in integers: the cells' numbers fit an i32
            // and their sum is exact in f32 too, so the parity below is
            // the sum's last bit. (f32::floor is a call to libm's floorf
            // on x86-64 without SSE4.1, and this took three of them.)
            (floor_to_i32(scaled.x) + floor_to_i32(scaled.y)) & 1 == 0
        } else {
            // The sum of the cells' numbers is even when its half has no
            // fractional part, on both sides of zero (planes extend both
            // ways). This is `rem_euclid(2.0) < 1.0` without the costly
            // fmodf, and like it puts an infinite or NaN sum on the odd
            // colour (a NaN fails the comparisons above and comes here).
            let cell = scaled.floor();
            let half = 0.5 * (cell.x + cell.y);
            half - half.floor() == 0.0
        };
        if even { self.even } else { self.odd }
    }
}

/// Below this magnitude (2²²) the cells' numbers and their sum are exact
/// integers in `f32` and in `i32` alike.
const SMALL_CELLS: f32 = (1 << 22) as f32;

/// `x.floor() as i32` for `|x| < 2³¹` without calling floorf: truncation
/// rounds towards zero, which is one too high for a negative non-integer.
#[inline]
fn floor_to_i32(x: f32) -> i32 {
    let truncated = x as i32;
    truncated - (x < truncated as f32) as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbouring_cells_alternate_on_both_sides_of_zero() {
        let checker = Checker {
            even: Vec3A::ONE,
            odd: Vec3A::ZERO,
            frequency: 2.0,
        };
        assert_eq!(checker.evaluate(Vec2::new(0.1, 0.1)), Vec3A::ONE);
        assert_eq!(checker.evaluate(Vec2::new(0.6, 0.1)), Vec3A::ZERO);
        assert_eq!(checker.evaluate(Vec2::new(-0.1, 0.1)), Vec3A::ZERO);
        assert_eq!(checker.evaluate(Vec2::new(-0.1, -0.1)), Vec3A::ONE);
    }

    /// The integer parity is the floating-point one exactly, on both sides
    /// of zero, at cell boundaries (integers, and the floats just below and
    /// above them), up to the edge of its range, where the other takes
    /// over, and beyond, at infinity and NaN.
    #[test]
    fn the_integer_parity_is_the_floating_point_one() {
        let checker = Checker {
            even: Vec3A::ONE,
            odd: Vec3A::ZERO,
            frequency: 1.0,
        };
        let float_parity = |u: f32, v: f32| {
            let cell = Vec2::new(u, v).floor();
            let half = 0.5 * (cell.x + cell.y);
            if half - half.floor() == 0.0 {
                checker.even
            } else {
                checker.odd
            }
        };
        let mut coordinates = vec![
            0.0,
            0.5,
            1e-30,
            0.999_999_94,
            4_194_303.5,
            f32::INFINITY,
            f32::NAN,
        ];
        for n in (0..50).chain([1 << 20, (1 << 22) - 1, 1 << 22, (1 << 22) + 1, 1 << 23]) {
            let n = n as f32;
            coordinates.extend([n, n.next_up(), n.next_down(), n + 0.25, n + 0.75]);
        }
        coordinates.extend((0..1000).map(|i| i as f32 * 4_194.3));
        let coordinates: Vec<f32> = coordinates.iter().flat_map(|&c| [c, -c]).collect();
        for &u in &coordinates {
            for &v in &coordinates {
                let uv = Vec2::new(u, v);
                assert_eq!(checker.evaluate(uv), float_parity(u, v), "{u}, {v}");
            }
        }
        // With a frequency the products are what is floored.
        let checker = Checker {
            frequency: 2.5,
            ..checker
        };
        for &u in &coordinates[..200] {
            let uv = Vec2::new(u, 0.3 * u);
            let cell = (uv * 2.5).floor();
            let half = 0.5 * (cell.x + cell.y);
            let expected = if half - half.floor() == 0.0 {
                checker.even
            } else {
                checker.odd
            };
            assert_eq!(checker.evaluate(uv), expected, "{uv}");
        }
    }

    /// The same colour as the parity by `rem_euclid`, its first form, on
    /// cells near zero, far out, beyond f32's integers and at infinity.
    #[test]
    fn the_parity_is_that_of_rem_euclid() {
        let checker = Checker {
            even: Vec3A::ONE,
            odd: Vec3A::ZERO,
            frequency: 1.0,
        };
        let coordinates = (-40..=40).map(|i| i as f32 * 0.37).chain([
            1e6 + 0.5,
            -3e7,
            1.5e7 + 1.0,
            3e38,
            f32::INFINITY,
            f32::NAN,
        ]);
        let coordinates: Vec<f32> = coordinates.collect();
        for &u in &coordinates {
            for &v in &coordinates {
                let cell = Vec2::new(u, v).floor();
                let even = (cell.x + cell.y).rem_euclid(2.0) < 1.0;
                let expected = if even { checker.even } else { checker.odd };
                assert_eq!(checker.evaluate(Vec2::new(u, v)), expected, "{u}, {v}");
            }
        }
    }
}
