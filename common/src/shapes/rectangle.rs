//! Rectangles (chapter 1; chapter 2's area lights are rectangles too).
//!
//! A rectangle is a corner and two perpendicular edge vectors. Its normal is
//! `edge_u × edge_v`: the order of the edges sets which side a one-sided
//! area light shines from, the orientation pitfall chapter 2 warns about.

use super::{RayHit, Shape, SurfaceGeometry};
use crate::accel::Bounds3;
use crate::math::{Vec2, Vec3A, gamma};
use crate::ray::Ray;

/// The rectangle `corner + u edge_u + v edge_v`, `u, v ∈ [0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rectangle {
    /// The corner at `u = v = 0`.
    pub corner: Vec3A,
    /// The edge along which `u` grows.
    pub edge_u: Vec3A,
    /// The edge along which `v` grows; perpendicular to `edge_u`.
    pub edge_v: Vec3A,
    /// Unit normal `edge_u × edge_v / |edge_u × edge_v|`.
    pub normal: Vec3A,
}

impl Rectangle {
    /// The rectangle spanned by two perpendicular, non-zero edges at `corner`.
    pub fn new(corner: Vec3A, edge_u: Vec3A, edge_v: Vec3A) -> Self {
        let normal = edge_u.cross(edge_v).normalize();
        Self {
            corner,
            edge_u,
            edge_v,
            normal,
        }
    }

    /// The rectangle's area.
    pub fn area(&self) -> f32 {
        self.edge_u.cross(self.edge_v).length()
    }

    /// The box around the rectangle's four corners (the "Acceleration"
    /// appendix).
    pub fn bounds(&self) -> Bounds3 {
        let (c, u, v) = (self.corner, self.edge_u, self.edge_v);
        Bounds3::from_points(&[c, c + u, c + v, c + u + v])
    }
}

impl Shape for Rectangle {
    // ANCHOR: rectangle_intersect
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<RayHit> {
        let denominator = ray.direction.dot(self.normal);
        let t = (self.corner - ray.origin).dot(self.normal) / denominator;
        if !(t > 0.0 && t < t_max) {
            return None;
        }
        let offset = ray.at(t) - self.corner;
        let u = offset.dot(self.edge_u) / self.edge_u.length_squared();
        let v = offset.dot(self.edge_v) / self.edge_v.length_squared();
        ((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)).then_some(RayHit {
            t,
            params: Vec2::new(u, v),
        })
    }
    // ANCHOR_END: rectangle_intersect

    fn surface(&self, _ray: &Ray, hit: RayHit) -> SurfaceGeometry {
        // Rebuilding the point from (u, v) puts it on the rectangle's plane
        // up to the rounding of two products and two sums.
        let (u, v) = (hit.params.x, hit.params.y);
        let along_u = u * self.edge_u;
        let along_v = v * self.edge_v;
        let point = self.corner + along_u + along_v;
        let error = gamma(5) * (self.corner.abs() + along_u.abs() + along_v.abs());
        SurfaceGeometry {
            point,
            error,
            normal: self.normal,
        }
    }

    fn uv(&self, _geometry: &SurfaceGeometry, hit: RayHit) -> Vec2 {
        hit.params
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::test_support::{assert_no_self_hit, assert_within_bound_of_plane};
    use approx::assert_relative_eq;

    fn unit_square() -> Rectangle {
        Rectangle::new(Vec3A::ZERO, Vec3A::X, Vec3A::Z)
    }

    #[test]
    fn normal_follows_the_edge_order() {
        assert_relative_eq!(unit_square().normal.y, -1.0);
        let flipped = Rectangle::new(Vec3A::ZERO, Vec3A::Z, Vec3A::X);
        assert_relative_eq!(flipped.normal.y, 1.0);
        assert_relative_eq!(unit_square().area(), 1.0);
    }

    #[test]
    fn hits_inside_and_misses_outside() {
        let square = unit_square();
        let inside = Ray::new(Vec3A::new(0.25, 1.0, 0.75), -Vec3A::Y);
        let hit = square.intersect(&inside, f32::INFINITY).unwrap();
        assert_relative_eq!(hit.params, Vec2::new(0.25, 0.75));
        let outside = Ray::new(Vec3A::new(1.25, 1.0, 0.5), -Vec3A::Y);
        assert!(square.intersect(&outside, f32::INFINITY).is_none());
    }

    #[test]
    fn spawned_rays_do_not_rehit() {
        let square = Rectangle::new(
            Vec3A::new(1e3, 2.0, -1e3),
            Vec3A::new(0.0, 0.0, 1e-2),
            Vec3A::new(1e-2, 0.0, 0.0),
        );
        let ray = Ray::new(Vec3A::new(1e3 + 5e-3, 10.0, -1e3 + 5e-3), -Vec3A::Y);
        let hit = square.intersect(&ray, f32::INFINITY).unwrap();
        let geometry = square.surface(&ray, hit);
        assert_no_self_hit(&square, &geometry, geometry.normal);
        assert_no_self_hit(&square, &geometry, -geometry.normal);
    }

    /// Tilted rectangles where each term of the error bound dominates in
    /// turn: one 3e4 from the origin with edges of a few units (the
    /// corner's term), one at the origin with edges of 1e3 (the edges'
    /// terms). The bound holds (each hit point lies within it of the true
    /// plane, measured in f64), it is tight (under 64 ulps of the largest
    /// coordinate involved), and rays spawned from it never hit the
    /// rectangle again.
    #[test]
    fn the_error_bound_holds_whichever_term_dominates() {
        let tilt = |edge_u: Vec3A, length: f32| {
            edge_u.cross(Vec3A::new(0.2, -1.0, 0.7)).normalize() * length
        };
        let far_u = Vec3A::new(3.0, 1.0, 0.5);
        let near_u = Vec3A::new(900.0, 300.0, 150.0);
        for (corner, edge_u, edge_v) in [
            (Vec3A::new(1.0e4, 2.0e4, -3.0e4), far_u, tilt(far_u, 2.5)),
            (Vec3A::new(0.01, -0.02, 0.03), near_u, tilt(near_u, 800.0)),
        ] {
            let rectangle = Rectangle::new(corner, edge_u, edge_v);
            let n = rectangle.normal.as_dvec3();
            let scale = corner
                .abs()
                .max_element()
                .max((edge_u.abs() + edge_v.abs()).max_element());
            for i in 0..8 {
                for j in 0..8 {
                    let target =
                        corner + (i as f32 + 0.5) / 8.0 * edge_u + (j as f32 + 0.37) / 8.0 * edge_v;
                    let origin = target + Vec3A::new(-7.0, 11.0, 5.0) * (scale / 1e3);
                    let ray = Ray::new(origin, (target - origin).normalize());
                    let hit = rectangle.intersect(&ray, f32::INFINITY).expect("hits");
                    let geometry = rectangle.surface(&ray, hit);
                    assert_within_bound_of_plane(&geometry, corner, n);
                    let ulp = scale as f64 * f32::EPSILON as f64;
                    assert!(
                        geometry.error.max_element() as f64 <= 64.0 * ulp,
                        "{:?}",
                        geometry.error
                    );
                    let side = if ray.direction.dot(rectangle.normal) < 0.0 {
                        1.0
                    } else {
                        -1.0
                    };
                    assert_no_self_hit(&rectangle, &geometry, side * rectangle.normal);
                }
            }
        }
    }
}
