//! Triangles (chapter 1).
//!
//! The watertight test of Woop, Benthin and Wald, "Watertight Ray/Triangle
//! Intersection" (JCGT 2(1), 2013): the vertices are moved into a frame
//! where the ray runs along +z, and the hit is decided by the signs of three
//! 2D edge functions. Two triangles sharing an edge evaluate that edge's
//! function identically (up to sign), so a ray can never slip through the
//! crack between them, which the classic Möller-Trumbore test allows.

use super::{RayHit, Shape, SurfaceGeometry};
use crate::accel::Bounds3;
use crate::math::{Vec2, Vec3A, gamma};
use crate::ray::Ray;

/// A triangle given by its three vertices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    /// The vertices; the normal is `(v1 − v0) × (v2 − v0)`, normalised.
    pub vertices: [Vec3A; 3],
    /// Unit geometric normal.
    pub normal: Vec3A,
}

impl Triangle {
    /// The triangle with vertices `v0, v1, v2` (not collinear).
    pub fn new(v0: Vec3A, v1: Vec3A, v2: Vec3A) -> Self {
        let normal = (v1 - v0).cross(v2 - v0).normalize();
        Self {
            vertices: [v0, v1, v2],
            normal,
        }
    }

    /// The box around the three vertices (the "Acceleration" appendix).
    pub fn bounds(&self) -> Bounds3 {
        Bounds3::from_points(&self.vertices)
    }
}

/// The 2D edge function `a.x b.y − a.y b.x`, recomputed in `f64` when it is
/// exactly zero in `f32` so that hits on an edge are decided consistently
/// (Woop et al. 2013, section 3, "double precision fallback").
fn edge_function(a: Vec2, b: Vec2) -> f32 {
    let value = a.x * b.y - a.y * b.x;
    if value == 0.0 {
        (a.x as f64 * b.y as f64 - a.y as f64 * b.x as f64) as f32
    } else {
        value
    }
}

// ANCHOR: sheared_ray
/// The per-ray half of the watertight test: the axis permutation and shear
/// that turn the ray into +z. It depends only on the ray, so a scene
/// computes it once and tests every triangle against it.
#[derive(Clone, Copy, Debug)]
pub struct ShearedRay {
    origin: Vec3A,
    /// Axes `[kx, ky, kz]`: the ray's largest component is `kz`.
    axes: [usize; 3],
    /// `(d[kx] / d[kz], d[ky] / d[kz], 1 / d[kz])`.
    shear: [f32; 3],
}

impl ShearedRay {
    /// Prepares `ray` for [`Triangle::intersect_sheared`].
    pub fn new(ray: &Ray) -> Self {
        let d = ray.direction.to_array();
        let kz = ray.direction.abs().max_position();
        let (mut kx, mut ky) = ((kz + 1) % 3, (kz + 2) % 3);
        // Swapping x and y when d[kz] < 0 keeps the triangles' winding.
        if d[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        Self {
            origin: ray.origin,
            axes: [kx, ky, kz],
            shear: [d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]],
        }
    }
}
// ANCHOR_END: sheared_ray

impl Triangle {
    // ANCHOR: triangle_intersect
    /// The watertight test against a prepared ray.
    pub fn intersect_sheared(&self, ray: &ShearedRay, t_max: f32) -> Option<RayHit> {
        let [kx, ky, kz] = ray.axes;
        let [shear_x, shear_y, scale_z] = ray.shear;
        let relative = self.vertices.map(|v| (v - ray.origin).to_array());
        let [a, b, c] =
            relative.map(|v| Vec2::new(v[kx] - shear_x * v[kz], v[ky] - shear_y * v[kz]));
        let u = edge_function(c, b);
        let v = edge_function(a, c);
        let w = edge_function(b, a);
        if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
            return None;
        }
        let determinant = u + v + w;
        if determinant == 0.0 {
            return None;
        }
        let z = relative.map(|v| scale_z * v[kz]);
        let scaled_t = u * z[0] + v * z[1] + w * z[2];
        // Compare t against its bounds before dividing, with the sign of the
        // determinant, as the paper does.
        let in_range = if determinant > 0.0 {
            scaled_t > 0.0 && scaled_t < t_max * determinant
        } else {
            scaled_t < 0.0 && scaled_t > t_max * determinant
        };
        if !in_range {
            return None;
        }
        let inverse = 1.0 / determinant;
        Some(RayHit {
            t: scaled_t * inverse,
            params: Vec2::new(v * inverse, w * inverse),
        })
    }
    // ANCHOR_END: triangle_intersect
}

impl Shape for Triangle {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<RayHit> {
        self.intersect_sheared(&ShearedRay::new(ray), t_max)
    }

    fn surface(&self, _ray: &Ray, hit: RayHit) -> SurfaceGeometry {
        let (b1, b2) = (hit.params.x, hit.params.y);
        let b0 = 1.0 - b1 - b2;
        let [p0, p1, p2] = self.vertices;
        let (w0, w1, w2) = (b0 * p0, b1 * p1, b2 * p2);
        let point = w0 + w1 + w2;
        // pbrt-v4, section 6.8.5: gamma(7) of the barycentric sum's terms.
        let error = gamma(7) * (w0.abs() + w1.abs() + w2.abs());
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
    use rand::Rng;
    use rand_pcg::Pcg32;

    #[test]
    fn hits_with_barycentrics_and_misses_outside() {
        let triangle = Triangle::new(Vec3A::ZERO, Vec3A::X, Vec3A::Y);
        let ray = Ray::new(Vec3A::new(0.25, 0.5, 1.0), -Vec3A::Z);
        let hit = triangle.intersect(&ray, f32::INFINITY).unwrap();
        assert_relative_eq!(hit.t, 1.0);
        assert_relative_eq!(hit.params, Vec2::new(0.25, 0.5));
        let miss = Ray::new(Vec3A::new(0.75, 0.5, 1.0), -Vec3A::Z);
        assert!(triangle.intersect(&miss, f32::INFINITY).is_none());
        // From behind, too: the test does not cull back faces.
        let behind = Ray::new(Vec3A::new(0.25, 0.25, -1.0), Vec3A::Z);
        assert!(triangle.intersect(&behind, f32::INFINITY).is_some());
        assert!(triangle.intersect(&behind, 0.5).is_none());
    }

    #[test]
    fn spawned_rays_do_not_rehit() {
        let triangle = Triangle::new(
            Vec3A::new(1e3, 0.0, 0.0),
            Vec3A::new(1e3 + 1e-1, 0.0, 0.0),
            Vec3A::new(1e3, 1e-1, 1e-2),
        );
        let target = (triangle.vertices[0] + triangle.vertices[1] + triangle.vertices[2]) / 3.0;
        let origin = target + Vec3A::new(0.0, -0.3, 1.0);
        let ray = Ray::new(origin, (target - origin).normalize());
        let hit = triangle.intersect(&ray, f32::INFINITY).unwrap();
        let geometry = triangle.surface(&ray, hit);
        assert_no_self_hit(&triangle, &geometry, geometry.normal);
        assert_no_self_hit(&triangle, &geometry, -geometry.normal);
    }

    // ANCHOR: watertight_test
    /// Rays aimed at points on the shared diagonal of a quad split into two
    /// triangles must hit at least one of them: none may slip through.
    #[test]
    fn triangles_sharing_an_edge_are_watertight() {
        let mut rng = Pcg32::new(0x5eed, 7);
        let mut unit = || (rng.next_u32() >> 8) as f32 / (1u32 << 24) as f32;
        for _ in 0..200 {
            let corners: Vec<Vec3A> = (0..4)
                .map(|_| Vec3A::new(unit() * 4.0 - 2.0, unit() * 4.0 - 2.0, unit() * 0.5))
                .collect();
            let (a, b, c, d) = (corners[0], corners[1], corners[2], corners[3]);
            let first = Triangle::new(a, b, c);
            let second = Triangle::new(a, c, d);
            let origin = Vec3A::new(unit() - 0.5, unit() - 0.5, 10.0);
            let mut slipped = 0;
            for _ in 0..500 {
                let on_edge = a + (c - a) * unit();
                let ray = Ray::new(origin, (on_edge - origin).normalize());
                // A ray through the edge of a fold may see both triangles
                // edge-on; it must still hit one unless the quad is seen
                // from the side (skip those: the edge is a silhouette).
                let first_faces = first.normal.dot(ray.direction).signum();
                let second_faces = second.normal.dot(ray.direction).signum();
                if first_faces != second_faces {
                    continue;
                }
                let hit_first = first.intersect(&ray, f32::INFINITY).is_some();
                let hit_second = second.intersect(&ray, f32::INFINITY).is_some();
                if !hit_first && !hit_second {
                    slipped += 1;
                }
            }
            assert_eq!(slipped, 0, "rays slipped between {first:?} and {second:?}");
        }
    }
    // ANCHOR_END: watertight_test

    /// A ray starting exactly on the triangle, in either direction, does
    /// not hit it at `t = 0` (`t > 0` is not `t ≥ 0`, for either sign of
    /// the determinant).
    #[test]
    fn a_ray_starting_on_the_triangle_does_not_hit_its_start() {
        // Both windings, so that each sign of the determinant is met
        // whichever way the ray points.
        for triangle in [
            Triangle::new(Vec3A::ZERO, Vec3A::X, Vec3A::Y),
            Triangle::new(Vec3A::ZERO, Vec3A::Y, Vec3A::X),
        ] {
            for direction in [Vec3A::Z, -Vec3A::Z, Vec3A::new(0.3, -0.2, 1.0).normalize()] {
                let ray = Ray::new(Vec3A::new(0.25, 0.25, 0.0), direction);
                assert_eq!(
                    triangle.intersect(&ray, f32::INFINITY),
                    None,
                    "{direction:?}, {:?}",
                    triangle.vertices
                );
            }
        }
    }

    /// A ray through the exact midpoint of each edge hits, from the front
    /// and from the back: on an edge one edge function is zero and the
    /// others share a sign, negative from the back. Rejecting that case
    /// would open a crack between two triangles sharing the edge.
    #[test]
    fn edges_are_hit_from_both_sides() {
        let triangle = Triangle::new(
            Vec3A::ZERO,
            Vec3A::new(2.0, 0.0, 0.0),
            Vec3A::new(0.0, 2.0, 0.0),
        );
        for midpoint in [
            Vec3A::new(1.0, 0.0, 0.0),
            Vec3A::new(1.0, 1.0, 0.0),
            Vec3A::new(0.0, 1.0, 0.0),
        ] {
            for side in [1.0f32, -1.0] {
                let ray = Ray::new(
                    midpoint + Vec3A::new(0.0, 0.0, side),
                    Vec3A::new(0.0, 0.0, -side),
                );
                let hit = triangle.intersect(&ray, f32::INFINITY);
                assert_eq!(
                    hit.map(|h| h.t),
                    Some(1.0),
                    "through {midpoint:?} from z = {side}"
                );
            }
        }
    }

    /// `ShearedRay::new` picks the direction's largest axis as z, swaps x
    /// and y when that component is negative (keeping the winding), and
    /// shears the other two onto it.
    #[test]
    fn the_sheared_ray_maps_the_direction_onto_plus_z() {
        let direction = Vec3A::new(0.3, -0.9, 0.2).normalize();
        let sheared = ShearedRay::new(&Ray::new(Vec3A::ONE, direction));
        let d = direction.to_array();
        assert_eq!(
            sheared.axes,
            [0, 2, 1],
            "z = y (largest), and x, y swapped since d.y < 0"
        );
        let [kx, ky, kz] = sheared.axes;
        assert_eq!(sheared.shear, [d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]]);
        // The sheared direction is (0, 0, 1): d[kx] − shear_x d[kz] = 0, …
        assert!((d[kx] - sheared.shear[0] * d[kz]).abs() < 1e-7);
        assert!((d[ky] - sheared.shear[1] * d[kz]).abs() < 1e-7);
        assert!((sheared.shear[2] * d[kz] - 1.0).abs() < 1e-7);
        let positive = ShearedRay::new(&Ray::new(
            Vec3A::ZERO,
            Vec3A::new(0.1, 0.2, 0.9).normalize(),
        ));
        assert_eq!(positive.axes, [0, 1, 2]);
    }

    /// The hit point from the barycentric coordinates lies within its error
    /// bound of the triangle's plane (measured in f64), and the bound is
    /// tight (under 64 ulps of the largest coordinate), for a triangle at
    /// the origin and one 3·10⁴ from it.
    #[test]
    fn the_hit_point_lies_within_its_error_bound_of_the_plane() {
        for offset in [Vec3A::ZERO, Vec3A::new(1.0e4, 2.0e4, -3.0e4)] {
            let [v0, v1, v2] = [
                Vec3A::new(0.0, 0.0, 0.0),
                Vec3A::new(3.0, 1.0, 0.5),
                Vec3A::new(-0.5, 2.0, 1.5),
            ]
            .map(|v| v + offset);
            let triangle = Triangle::new(v0, v1, v2);
            let n = (v1.as_dvec3() - v0.as_dvec3())
                .cross(v2.as_dvec3() - v0.as_dvec3())
                .normalize();
            let scale = v0.abs().max(v1.abs()).max(v2.abs()).max_element().max(1.0);
            let ulp = scale as f64 * f32::EPSILON as f64;
            for i in 1..8 {
                for j in 1..(8 - i) {
                    let (b1, b2) = (i as f32 / 8.0, j as f32 / 8.0 + 0.01);
                    let target = v0 + b1 * (v1 - v0) + b2 * (v2 - v0);
                    let origin = target + Vec3A::new(-1.0, 2.0, 3.0);
                    let ray = Ray::new(origin, (target - origin).normalize());
                    let hit = triangle.intersect(&ray, f32::INFINITY).expect("hits");
                    let geometry = triangle.surface(&ray, hit);
                    assert_within_bound_of_plane(&geometry, v0, n);
                    assert!(
                        (geometry.point - target).length() <= 1e-5 * (scale + 1.0),
                        "{} against {target}",
                        geometry.point
                    );
                    assert!(
                        geometry.error.max_element() as f64 <= 64.0 * ulp,
                        "{:?}",
                        geometry.error
                    );
                }
            }
        }
    }
}
