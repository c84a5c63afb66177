//! Infinite planes (chapter 1).
//!
//! A plane is a point on it and a unit normal. Its texture coordinates are
//! distances, in scene units, along two tangents of a [`Frame`], so a
//! checkerboard's frequency is "checks per unit length".

use super::{RayHit, Shape, SurfaceGeometry};
use crate::math::{Frame, Vec2, Vec3A, gamma};
use crate::ray::Ray;

/// The infinite plane through `point` with unit normal `frame.normal`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// A point on the plane; the origin of its texture coordinates.
    pub point: Vec3A,
    /// Tangents (the uv axes) and the unit normal.
    pub frame: Frame,
}

impl Plane {
    /// The plane through `point` with the (unit) normal `normal`.
    pub fn new(point: Vec3A, normal: Vec3A) -> Self {
        Self {
            point,
            frame: Frame::from_normal(normal),
        }
    }
}

impl Shape for Plane {
    // ANCHOR: plane_intersect
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<RayHit> {
        let denominator = ray.direction.dot(self.frame.normal);
        // Parallel rays (denominator 0) give t = ±inf or NaN and are rejected.
        let t = (self.point - ray.origin).dot(self.frame.normal) / denominator;
        (t > 0.0 && t < t_max).then_some(RayHit {
            t,
            params: Vec2::ZERO,
        })
    }
    // ANCHOR_END: plane_intersect

    fn surface(&self, ray: &Ray, hit: RayHit) -> SurfaceGeometry {
        // Project the hit onto the plane; what remains is the rounding of
        // the projection itself, a few ulps of the coordinates involved.
        let approximate = ray.at(hit.t);
        let offset = approximate - self.point;
        let in_plane = offset - offset.dot(self.frame.normal) * self.frame.normal;
        let point = self.point + in_plane;
        let error = gamma(7) * (point.abs() + self.point.abs() + in_plane.abs());
        SurfaceGeometry {
            point,
            error,
            normal: self.frame.normal,
        }
    }

    fn uv(&self, geometry: &SurfaceGeometry, _hit: RayHit) -> Vec2 {
        let offset = geometry.point - self.point;
        Vec2::new(
            offset.dot(self.frame.tangent),
            offset.dot(self.frame.bitangent),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::test_support::{assert_no_self_hit, assert_within_bound_of_plane};
    use approx::assert_relative_eq;

    #[test]
    fn hits_from_both_sides_and_misses_parallel_rays() {
        let plane = Plane::new(Vec3A::ZERO, Vec3A::Y);
        let down = Ray::new(Vec3A::new(0.0, 2.0, 0.0), -Vec3A::Y);
        assert_relative_eq!(plane.intersect(&down, f32::INFINITY).unwrap().t, 2.0);
        let up = Ray::new(Vec3A::new(0.0, -3.0, 0.0), Vec3A::Y);
        assert_relative_eq!(plane.intersect(&up, f32::INFINITY).unwrap().t, 3.0);
        let parallel = Ray::new(Vec3A::new(0.0, 1.0, 0.0), Vec3A::X);
        assert!(plane.intersect(&parallel, f32::INFINITY).is_none());
        let in_plane = Ray::new(Vec3A::ZERO, Vec3A::X);
        assert!(plane.intersect(&in_plane, f32::INFINITY).is_none());
    }

    #[test]
    fn grazing_and_far_hits_do_not_rehit() {
        let plane = Plane::new(Vec3A::new(0.0, -1.0, 0.0), Vec3A::new(0.0, 1.0, 0.0));
        for (origin, direction) in [
            (
                Vec3A::new(0.0, 1.0, 0.0),
                Vec3A::new(0.0, -1.0, 1.0).normalize(),
            ),
            (
                Vec3A::new(0.0, 1.0, 0.0),
                Vec3A::new(0.0, -1e-3, 1.0).normalize(),
            ),
            (
                Vec3A::new(3e3, 5.0, -2e3),
                Vec3A::new(1.0, -1e-2, 1.0).normalize(),
            ),
        ] {
            let ray = Ray::new(origin, direction);
            let hit = plane.intersect(&ray, f32::INFINITY).unwrap();
            let geometry = plane.surface(&ray, hit);
            assert_no_self_hit(&plane, &geometry, geometry.normal);
            assert_no_self_hit(&plane, &geometry, -geometry.normal);
        }
    }

    /// A tilted plane whose point is 3·10⁴ from the origin, hit both near
    /// that point and near the origin, where the hit is the point plus an
    /// in-plane offset of nearly the same size (the sum cancels, and its
    /// rounding is that of the large terms). The bound holds there (each
    /// hit lies within it of the true plane, measured in f64) and is tight
    /// (under 64 ulps of the largest coordinate involved).
    #[test]
    fn the_error_bound_holds_near_and_far_from_the_planes_point() {
        let point = Vec3A::new(1.0e4, 2.0e4, -3.0e4);
        let plane = Plane::new(point, Vec3A::new(0.2, 1.0, 0.7).normalize());
        let n = plane.frame.normal.as_dvec3();
        let (along_u, along_v) = (plane.frame.tangent, plane.frame.bitangent);
        // The plane's point nearest the origin.
        let nearest_origin = point.dot(plane.frame.normal) * plane.frame.normal;
        let ulp = point.abs().max_element() as f64 * f32::EPSILON as f64;
        for base in [point, nearest_origin] {
            for i in 0..8 {
                for j in 0..8 {
                    let target = base + (i as f32 - 3.5) * along_u + (j as f32 - 3.3) * along_v;
                    let origin = target + Vec3A::new(-7.0, 11.0, 5.0);
                    let ray = Ray::new(origin, (target - origin).normalize());
                    let hit = plane.intersect(&ray, f32::INFINITY).expect("hits");
                    let geometry = plane.surface(&ray, hit);
                    assert_within_bound_of_plane(&geometry, point, n);
                    // ... and it is the point the ray hit, not another one
                    // of the plane.
                    let miss = (geometry.point - target).length() as f64;
                    assert!(miss <= 64.0 * ulp, "{} against {target}", geometry.point);
                    assert!(
                        geometry.error.max_element() as f64 <= 64.0 * ulp,
                        "{:?}",
                        geometry.error
                    );
                }
            }
        }
    }

    /// A plane near the origin hit by rays from 10⁴ away: there the ray's
    /// own hit point, `origin + t d`, is off the plane by the rounding of
    /// `t` and of the far origin, about a millimetre, far more than the
    /// hit's coordinates explain. Projecting it onto the plane removes
    /// that: the surface point lies within its bound (a few ulps of the
    /// plane's own coordinates) of the true plane.
    #[test]
    fn a_hit_from_far_away_is_projected_onto_the_plane() {
        let point = Vec3A::new(0.3, -0.2, 0.1);
        let plane = Plane::new(point, Vec3A::new(0.2, 1.0, 0.7).normalize());
        let n = plane.frame.normal.as_dvec3();
        let (along_u, along_v) = (plane.frame.tangent, plane.frame.bitangent);
        for i in 0..8 {
            for j in 0..8 {
                let target = point + (i as f32 - 3.5) * along_u + (j as f32 - 3.3) * along_v;
                let origin = target + Vec3A::new(-0.3, 1.0, 0.4).normalize() * 1e4;
                let ray = Ray::new(origin, (target - origin).normalize());
                let hit = plane.intersect(&ray, f32::INFINITY).expect("hits");
                let geometry = plane.surface(&ray, hit);
                assert_within_bound_of_plane(&geometry, point, n);
                assert!(geometry.error.max_element() < 1e-5, "{:?}", geometry.error);
            }
        }
    }
}
