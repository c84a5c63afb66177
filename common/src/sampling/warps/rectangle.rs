//! Area-uniform points on a rectangle (chapter 2).
//!
//! The simplest way to sample a rectangular area light, and the one Cook,
//! Porter and Carpenter's soft shadows start from: `(u, v)` is used as the
//! rectangle's own parameters, `corner + u edge_u + v edge_v`. Because the
//! map is affine its density is constant, one over the area (pbrt-v4
//! samples a bilinear patch that is a rectangle the same way, when it does
//! not sample its solid angle). Seen from a point, this density per unit *area* becomes a
//! density per unit solid angle of `d² / (A cos θ)`, which is large near
//! grazing and far away; `spherical_rectangle.rs` samples the solid angle
//! instead.

use crate::math::{Vec2, Vec3A};
use crate::shapes::Rectangle;

// ANCHOR: square_to_rectangle
/// The point of `rectangle` with parameters `u` in `[0, 1)²`.
pub fn square_to_rectangle(u: Vec2, rectangle: &Rectangle) -> Vec3A {
    rectangle.corner + u.x * rectangle.edge_u + u.y * rectangle.edge_v
}

/// The density of [`square_to_rectangle`] per unit area, on the rectangle:
/// one over its area (infinite for a degenerate rectangle).
pub fn square_to_rectangle_pdf(rectangle: &Rectangle) -> f32 {
    1.0 / rectangle.area()
}
// ANCHOR_END: square_to_rectangle

/// The parameters `(u, v)` of a point of `rectangle`: the inverse of
/// [`square_to_rectangle`]. A point off the rectangle is projected onto its
/// plane, and its parameters then lie outside `[0, 1]`.
pub fn rectangle_to_square(point: Vec3A, rectangle: &Rectangle) -> Vec2 {
    // The edges are perpendicular, so each parameter is one projection.
    let offset = point - rectangle.corner;
    Vec2::new(
        offset.dot(rectangle.edge_u) / rectangle.edge_u.length_squared(),
        offset.dot(rectangle.edge_v) / rectangle.edge_v.length_squared(),
    )
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{
        RECTANGLE_CASES, SAMPLES, assert_fits, midpoint_2d, seed_from, uniform_2d,
    };
    use super::*;
    use crate::math::Frame;
    use crate::sampling::PixelRng;
    use proptest::prelude::*;

    const CELLS: usize = 16;

    /// A rectangle with edges of the given lengths, turned to face `axis`
    /// and rotated by `angle` about it.
    fn oriented(corner: Vec3A, axis: Vec3A, angle: f32, width: f32, height: f32) -> Rectangle {
        let frame = Frame::from_normal(axis);
        let (sin, cos) = angle.sin_cos();
        let edge_u = width * (cos * frame.tangent + sin * frame.bitangent);
        let edge_v = height * (-sin * frame.tangent + cos * frame.bitangent);
        Rectangle::new(corner, edge_u, edge_v)
    }

    /// Rectangles with edges from 0.01 to 100, facing anywhere, their
    /// corner within 10 of the origin. (Much farther out, f32 points
    /// cannot resolve the histogram's cells on a small rectangle.)
    fn rectangles() -> impl Strategy<Value = Rectangle> {
        (
            prop::array::uniform3(-10.0f32..10.0),
            prop::array::uniform3(-1.0f32..1.0),
            0.0f32..std::f32::consts::TAU,
            -2.0f32..2.0,
            -2.0f32..2.0,
        )
            .prop_map(|(corner, axis, angle, log_width, log_height)| {
                let axis = Vec3A::from(axis);
                let axis = if axis.length() > 1e-3 {
                    axis.normalize()
                } else {
                    Vec3A::Z
                };
                oriented(
                    Vec3A::from(corner),
                    axis,
                    angle,
                    10f32.powf(log_width),
                    10f32.powf(log_height),
                )
            })
    }

    proptest! {
        #![proptest_config(crate::proptest_config!(RECTANGLE_CASES, 1))]

        /// Samples fall uniformly over the rectangle's area: cells in its
        /// (u, v) parameters, one more for samples off the rectangle.
        #[test]
        fn samples_follow_the_area_pdf(rectangle in rectangles()) {
            let seed = seed_from(&[rectangle.corner.x, rectangle.edge_u.x, rectangle.edge_v.y]);
            let mut rng = PixelRng::for_pixel(seed, 0, 0);
            let mut observed = vec![0.0; CELLS * CELLS + 1];
            for _ in 0..SAMPLES {
                let point = square_to_rectangle(uniform_2d(&mut rng), &rectangle);
                // Rounding may put a parameter a hair outside [0, 1).
                let params = rectangle_to_square(point, &rectangle);
                let cell = if (-1e-3..1.0 + 1e-3).contains(&params.x) && (-1e-3..1.0 + 1e-3).contains(&params.y) {
                    let i = ((params.x.clamp(0.0, 1.0) * CELLS as f32) as usize).min(CELLS - 1);
                    let j = ((params.y.clamp(0.0, 1.0) * CELLS as f32) as usize).min(CELLS - 1);
                    j * CELLS + i
                } else {
                    CELLS * CELLS
                };
                observed[cell] += 1.0;
            }
            // Expected: the area pdf times each cell's area, |edge_u × edge_v| du dv.
            let area_element = rectangle.edge_u.cross(rectangle.edge_v).length() as f64;
            let pdf = square_to_rectangle_pdf(&rectangle) as f64;
            let step = 1.0 / CELLS as f64;
            let mut expected: Vec<f64> = (0..CELLS * CELLS)
                .map(|cell| {
                    let (i, j) = ((cell % CELLS) as f64, (cell / CELLS) as f64);
                    let integral = midpoint_2d(|_, _| pdf * area_element, (i * step, (i + 1.0) * step), (j * step, (j + 1.0) * step), 2);
                    SAMPLES as f64 * integral
                })
                .collect();
            expected.push(0.0);
            assert_fits(&observed, &expected, "area-uniform rectangle");
        }

        #[test]
        fn round_trips(rectangle in rectangles(), u in 0.0f32..1.0, v in 0.0f32..1.0) {
            let point = square_to_rectangle(Vec2::new(u, v), &rectangle);
            let back = rectangle_to_square(point, &rectangle);
            // The parameters are recovered to the rounding of the corner's
            // coordinates, relative to the edge lengths.
            let tolerance = 1e-5 * (1.0 + rectangle.corner.abs().max_element() / rectangle.edge_u.length().min(rectangle.edge_v.length()));
            prop_assert!((back - Vec2::new(u, v)).abs().max_element() < tolerance, "{u} {v} -> {back}");
            let again = square_to_rectangle(back, &rectangle);
            prop_assert!((again - point).length() < 1e-5 * (1.0 + point.length()));
        }
    }

    #[test]
    fn the_pdf_integrates_to_one() {
        let rectangle = oriented(
            Vec3A::new(1.0, 2.0, 3.0),
            Vec3A::new(0.3, -0.5, 0.8).normalize(),
            0.7,
            2.5,
            0.4,
        );
        let area_element = rectangle.edge_u.cross(rectangle.edge_v).length() as f64;
        let integral = midpoint_2d(
            |_, _| square_to_rectangle_pdf(&rectangle) as f64 * area_element,
            (0.0, 1.0),
            (0.0, 1.0),
            8,
        );
        assert!((integral - 1.0).abs() < 1e-5, "{integral}");
    }

    #[test]
    fn hard_inputs_give_finite_points() {
        let rectangle = oriented(Vec3A::splat(1e3), Vec3A::Z, 0.0, 1e-4, 1e3);
        for u in [0.0, 0.5, 1.0 - f32::EPSILON / 2.0] {
            for v in [0.0, 0.5, 1.0 - f32::EPSILON / 2.0] {
                let point = square_to_rectangle(Vec2::new(u, v), &rectangle);
                assert!(point.is_finite());
                assert!(rectangle_to_square(point, &rectangle).is_finite());
            }
        }
        assert!(square_to_rectangle_pdf(&rectangle).is_finite());
    }
}
