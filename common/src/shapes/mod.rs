//! The shapes a scene is built from (chapter 1).
//!
//! Each shape answers two questions, in two steps so that the expensive
//! second one is asked only of the closest hit:
//! [`Shape::intersect`] finds the ray parameter of the nearest hit, and
//! [`Shape::surface`] turns that hit into a point with an error bound, a
//! geometric normal, and [`Shape::uv`] gives texture coordinates, asked
//! only of hits on textured materials because for a sphere they cost two
//! inverse trigonometric functions.

mod plane;
mod rectangle;
mod sphere;
mod triangle;

pub use plane::Plane;
pub use rectangle::Rectangle;
pub use sphere::Sphere;
pub use triangle::{ShearedRay, Triangle};

use crate::math::{Vec2, Vec3A, offset_ray_origin};
use crate::ray::Ray;

/// Where along a ray a shape was hit, with whatever the shape needs to
/// reconstruct the point accurately later (barycentrics, edge parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayHit {
    /// Ray parameter of the hit, in `(0, t_max)`.
    pub t: f32,
    /// Shape-specific surface parameters of the hit.
    pub params: Vec2,
}

/// The local geometry of a surface at a hit point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceGeometry {
    /// The hit point.
    pub point: Vec3A,
    /// Bound on the absolute error of `point`, per axis.
    pub error: Vec3A,
    /// Unit geometric normal, in the shape's own orientation (outward for a
    /// sphere, `e1 x e2` for a rectangle), not flipped towards the ray.
    pub normal: Vec3A,
}

impl SurfaceGeometry {
    // ANCHOR: spawn_ray
    /// A ray leaving this surface along the unit vector `direction`, starting
    /// just past the point's error bound so it cannot hit the surface again.
    pub fn spawn_ray(&self, direction: Vec3A, time: f32) -> Ray {
        let origin = offset_ray_origin(self.point, self.error, self.normal, direction);
        Ray {
            origin,
            direction,
            time,
        }
    }
    // ANCHOR_END: spawn_ray

    /// A ray from this surface towards `target` and the distance to it.
    pub fn spawn_ray_to(&self, target: Vec3A, time: f32) -> (Ray, f32) {
        let towards = target - self.point;
        let origin = offset_ray_origin(self.point, self.error, self.normal, towards);
        let to_target = target - origin;
        let distance = to_target.length();
        (
            Ray {
                origin,
                direction: to_target / distance,
                time,
            },
            distance,
        )
    }
}

// ANCHOR: shape_trait
/// A geometric shape a ray can hit.
pub trait Shape {
    /// The nearest hit with `0 < t < t_max`, if any.
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<RayHit>;

    /// The surface geometry at a hit returned by [`Shape::intersect`].
    fn surface(&self, ray: &Ray, hit: RayHit) -> SurfaceGeometry;

    /// Texture coordinates of a hit, given its surface geometry.
    fn uv(&self, geometry: &SurfaceGeometry, hit: RayHit) -> Vec2;
}
// ANCHOR_END: shape_trait

#[cfg(test)]
pub(crate) mod test_support {
    //! Helpers shared by the shapes' hard-case tests.
    use super::*;

    /// Asserts that `geometry.point` lies within its error bound of the
    /// plane through `on_plane` with unit normal `normal`, the distance
    /// measured in f64: the bound's component along the normal,
    /// `|n| · error`, must cover the point's rounding off the plane.
    pub fn assert_within_bound_of_plane(
        geometry: &SurfaceGeometry,
        on_plane: Vec3A,
        normal: glam::DVec3,
    ) {
        let distance = (geometry.point.as_dvec3() - on_plane.as_dvec3())
            .dot(normal)
            .abs();
        let bound = normal.abs().dot(geometry.error.as_dvec3());
        assert!(
            distance <= bound,
            "{}: off the plane by {distance}, bound {bound}",
            geometry.point
        );
    }

    /// Spawns rays from `geometry` in many directions on the side of
    /// `normal_side` and asserts that none of them hits `shape` again.
    pub fn assert_no_self_hit(shape: &impl Shape, geometry: &SurfaceGeometry, normal_side: Vec3A) {
        let frame = crate::math::Frame::from_normal(normal_side);
        for i in 0..64 {
            for j in 1..16 {
                let phi = i as f32 / 64.0 * std::f32::consts::TAU;
                // From near-grazing (j = 1) to straight out along the normal.
                let cos_theta = (j as f32 / 16.0).powi(2);
                let sin_theta = (1.0 - cos_theta * cos_theta).sqrt();
                let local = Vec3A::new(sin_theta * phi.cos(), sin_theta * phi.sin(), cos_theta);
                let direction = frame.to_world(local).normalize();
                let ray = geometry.spawn_ray(direction, 0.0);
                assert!(
                    shape.intersect(&ray, f32::INFINITY).is_none(),
                    "spawned ray {ray:?} hit its own surface again"
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A shadow ray leaves on the side of its target: the offset follows
    /// the direction from the surface point to the target (not from the
    /// world's origin, which agrees only for a point at the origin), and
    /// the ray aims at the target from where it starts.
    #[test]
    fn a_ray_towards_a_target_leaves_on_the_targets_side() {
        let geometry = SurfaceGeometry {
            point: Vec3A::new(0.0, 10.0, 0.0),
            error: Vec3A::splat(1e-5),
            normal: Vec3A::Y,
        };
        for target in [Vec3A::new(1.0, 5.0, 0.0), Vec3A::new(-1.0, 14.0, 2.0)] {
            let (ray, distance) = geometry.spawn_ray_to(target, 0.0);
            let side = (target - geometry.point).dot(geometry.normal).signum();
            assert!(
                (ray.origin - geometry.point).dot(geometry.normal) * side > 0.0,
                "{ray:?}"
            );
            assert!(
                (ray.at(distance) - target).abs().max_element() < 1e-5,
                "{ray:?}"
            );
        }
    }
}
