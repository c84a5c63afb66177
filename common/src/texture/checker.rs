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
        let cell = (uv * self.frequency).floor();
        // The sum of the cells' numbers is even when its half has no
        // fractional part, on both sides of zero (planes extend both
        // ways). This is `rem_euclid(2.0) < 1.0` without the costly fmodf,
        // and like it puts an infinite or NaN sum on the odd colour.
        let half = 0.5 * (cell.x + cell.y);
        if half - half.floor() == 0.0 {
            self.even
        } else {
            self.odd
        }
    }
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
