//! Spheres (chapter 1).
//!
//! The intersection follows Haines, Günther and Akenine-Möller, "Precision
//! Improvements for Ray/Sphere Intersection" (Ray Tracing Gems, chapter 7,
//! 2019): the discriminant is computed from the distance between the centre
//! and the ray's closest approach, which avoids the catastrophic
//! cancellation of `b² − 4ac` for small or distant spheres, and the two
//! roots come from the stable pair `c / q` and `q`.

use super::{RayHit, Shape, SurfaceGeometry};
use crate::accel::Bounds3;
use crate::math::{Vec2, Vec3A, gamma};
use crate::ray::Ray;
use std::f32::consts::{PI, TAU};

/// A sphere given by its centre and radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    /// Centre of the sphere.
    pub center: Vec3A,
    /// Radius, strictly positive.
    pub radius: f32,
}

impl Sphere {
    /// The sphere with the given centre and (positive) radius.
    pub fn new(center: Vec3A, radius: f32) -> Self {
        Self { center, radius }
    }

    /// The box around the sphere (the "Acceleration" appendix).
    pub fn bounds(&self) -> Bounds3 {
        let half = Vec3A::splat(self.radius);
        Bounds3::from_points(&[self.center - half, self.center + half])
    }
}

impl Shape for Sphere {
    // ANCHOR: sphere_intersect
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<RayHit> {
        // With a unit direction the quadratic is t² − 2 b t + c = 0.
        let f = ray.origin - self.center;
        let b = -f.dot(ray.direction);
        let r2 = self.radius * self.radius;
        // Haines et al., eq. 7.5: r² − |f + b d|², the squared distance
        // from the closest approach to the sphere's rim, free of cancellation.
        let closest = f + b * ray.direction;
        let discriminant = r2 - closest.length_squared();
        if discriminant < 0.0 {
            return None;
        }
        let c = f.length_squared() - r2;
        // From outside (c > 0), moving away from the centre (b < 0), both
        // roots are behind the origin: q below is negative and c / q too.
        // Said first, it saves the square root and the division.
        if c > 0.0 && b < 0.0 {
            return None;
        }
        let q = b + discriminant.sqrt().copysign(b);
        let (t0, t1) = {
            let (near, far) = (c / q, q);
            if near <= far {
                (near, far)
            } else {
                (far, near)
            }
        };
        // Comparisons with NaN (from 0 / 0 when tangent at the origin) fail,
        // so such roots are never reported.
        let t = if t0 > 0.0 { t0 } else { t1 };
        (t > 0.0 && t < t_max).then_some(RayHit {
            t,
            params: Vec2::ZERO,
        })
    }
    // ANCHOR_END: sphere_intersect

    // ANCHOR: sphere_surface
    fn surface(&self, ray: &Ray, hit: RayHit) -> SurfaceGeometry {
        // Project the hit back onto the sphere: the projected point is off the
        // surface by at most gamma(5) of its offset from the centre (pbrt-v4,
        // section 6.8.5), whatever the error of `t`.
        let approximate = ray.at(hit.t) - self.center;
        let local = approximate * (self.radius / approximate.length());
        let point = self.center + local;
        let error = gamma(5) * local.abs() + gamma(1) * point.abs();
        let normal = local / self.radius;
        SurfaceGeometry {
            point,
            error,
            normal,
        }
    }
    // ANCHOR_END: sphere_surface

    fn uv(&self, geometry: &SurfaceGeometry, _hit: RayHit) -> Vec2 {
        // Spherical coordinates around +y: u runs once around, v from the
        // top pole (0) to the bottom one (1).
        let normal = geometry.normal;
        let phi = libm::atan2f(normal.z, normal.x);
        let u = if phi < 0.0 { phi + TAU } else { phi } / TAU;
        let v = libm::acosf(normal.y.clamp(-1.0, 1.0)) / PI;
        Vec2::new(u, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::test_support::assert_no_self_hit;
    use approx::assert_relative_eq;

    fn hit_geometry(sphere: &Sphere, ray: &Ray) -> SurfaceGeometry {
        let hit = sphere
            .intersect(ray, f32::INFINITY)
            .expect("the ray should hit");
        sphere.surface(ray, hit)
    }

    fn hit_uv(sphere: &Sphere, ray: &Ray) -> Vec2 {
        let hit = sphere
            .intersect(ray, f32::INFINITY)
            .expect("the ray should hit");
        sphere.uv(&sphere.surface(ray, hit), hit)
    }

    #[test]
    fn a_ray_through_the_centre_hits_the_near_side() {
        let sphere = Sphere::new(Vec3A::new(0.0, 0.0, 5.0), 1.0);
        let ray = Ray::new(Vec3A::ZERO, Vec3A::Z);
        let hit = sphere.intersect(&ray, f32::INFINITY).unwrap();
        assert_relative_eq!(hit.t, 4.0);
        let geometry = sphere.surface(&ray, hit);
        assert_relative_eq!(geometry.normal.z, -1.0);
    }

    #[test]
    fn a_ray_from_inside_hits_the_far_side_once() {
        let sphere = Sphere::new(Vec3A::new(1.0, 2.0, 3.0), 2.0);
        let ray = Ray::new(sphere.center, Vec3A::new(0.0, 0.6, 0.8));
        let hit = sphere.intersect(&ray, f32::INFINITY).unwrap();
        assert_relative_eq!(hit.t, 2.0, max_relative = 1e-6);
        let geometry = sphere.surface(&ray, hit);
        // The ray leaves through the outward normal: it must not hit again.
        assert_no_self_hit(&sphere, &geometry, geometry.normal);
    }

    #[test]
    fn t_max_and_spheres_behind_the_origin_are_respected() {
        let sphere = Sphere::new(Vec3A::new(0.0, 0.0, 5.0), 1.0);
        assert!(
            sphere
                .intersect(&Ray::new(Vec3A::ZERO, Vec3A::Z), 3.9)
                .is_none()
        );
        assert!(
            sphere
                .intersect(&Ray::new(Vec3A::ZERO, -Vec3A::Z), f32::INFINITY)
                .is_none()
        );
    }

    #[test]
    fn tangent_and_grazing_rays() {
        let sphere = Sphere::new(Vec3A::ZERO, 1.0);
        // Exactly tangent: touches at one point (double root) or misses by
        // rounding; either is acceptable, a NaN or a far hit is not.
        let tangent = Ray::new(Vec3A::new(-10.0, 1.0, 0.0), Vec3A::X);
        if let Some(hit) = sphere.intersect(&tangent, f32::INFINITY) {
            assert_relative_eq!(hit.t, 10.0, max_relative = 1e-3);
        }
        // Just outside: a clean miss.
        let outside = Ray::new(Vec3A::new(-10.0, 1.0 + 1e-5, 0.0), Vec3A::X);
        assert!(sphere.intersect(&outside, f32::INFINITY).is_none());
        // Just inside: a hit close to the tangent point with a sane normal.
        let grazing = Ray::new(Vec3A::new(-10.0, 1.0 - 1e-4, 0.0), Vec3A::X);
        let geometry = hit_geometry(&sphere, &grazing);
        assert!(geometry.normal.y > 0.99 && geometry.normal.is_finite());
        assert_relative_eq!(geometry.point.length(), 1.0, max_relative = 1e-6);
    }

    #[test]
    fn spawned_rays_do_not_rehit_tiny_and_far_spheres() {
        for (center, radius) in [
            (Vec3A::ZERO, 1.0),
            (Vec3A::ZERO, 1e-3),
            (Vec3A::new(1e4, 0.0, 0.0), 1.0),
            (Vec3A::new(1e4, -1e4, 1e4), 1e-3),
            (Vec3A::new(0.0, 0.0, 1e4), 1e3),
        ] {
            let sphere = Sphere::new(center, radius);
            // Rays arriving from several directions, from far away.
            for direction in [Vec3A::X, -Vec3A::Y, Vec3A::new(1.0, 2.0, -3.0).normalize()] {
                let aim = center + Vec3A::new(0.3, -0.2, 0.1) * radius;
                let origin = aim - direction * (10.0 * radius + 1.0);
                let ray = Ray::new(origin, direction);
                let Some(hit) = sphere.intersect(&ray, f32::INFINITY) else {
                    panic!("ray {ray:?} should hit sphere at {center} radius {radius}");
                };
                let geometry = sphere.surface(&ray, hit);
                assert!(
                    (geometry.point - center).length()
                        <= radius * 1.0001 + geometry.error.max_element(),
                    "hit point off the sphere"
                );
                assert_no_self_hit(&sphere, &geometry, geometry.normal);
            }
        }
    }

    #[test]
    fn uv_covers_the_unit_square() {
        let sphere = Sphere::new(Vec3A::ZERO, 1.0);
        let top = hit_uv(&sphere, &Ray::new(Vec3A::new(0.0, 5.0, 0.0), -Vec3A::Y));
        assert!(top.y < 1e-3);
        let side = hit_uv(&sphere, &Ray::new(Vec3A::new(0.0, 0.0, -5.0), Vec3A::Z));
        assert_relative_eq!(side.y, 0.5, epsilon = 1e-4);
        assert_relative_eq!(side.x, 0.75, epsilon = 1e-4);
    }

    /// The intersection as first written, without the early return for
    /// a sphere behind the origin.
    fn intersect_in_full(sphere: &Sphere, ray: &Ray, t_max: f32) -> Option<RayHit> {
        let f = ray.origin - sphere.center;
        let b = -f.dot(ray.direction);
        let r2 = sphere.radius * sphere.radius;
        let closest = f + b * ray.direction;
        let discriminant = r2 - closest.length_squared();
        if discriminant < 0.0 {
            return None;
        }
        let c = f.length_squared() - r2;
        let q = b + discriminant.sqrt().copysign(b);
        let (near, far) = (c / q, q);
        let (t0, t1) = if near <= far {
            (near, far)
        } else {
            (far, near)
        };
        let t = if t0 > 0.0 { t0 } else { t1 };
        (t > 0.0 && t < t_max).then_some(RayHit {
            t,
            params: Vec2::ZERO,
        })
    }

    /// The early return for a sphere behind the origin changes no hit:
    /// rays from outside, inside, on and tangent to spheres small, large
    /// and far away, in directions towards, across and away from them,
    /// with and without a limit, including the edge cases b = 0 (moving
    /// across the centre's direction) and c = 0 (starting on the sphere).
    #[test]
    fn the_early_return_changes_no_hit() {
        let mut rng = crate::sampling::PixelRng::for_pixel(11, 3, 5);
        let mut random_unit = || {
            let z = 2.0 * rng.uniform() - 1.0;
            let phi = std::f32::consts::TAU * rng.uniform();
            let r = (1.0 - z * z).max(0.0).sqrt();
            Vec3A::new(r * phi.cos(), r * phi.sin(), z)
        };
        let spheres = [
            Sphere::new(Vec3A::ZERO, 1.0),
            Sphere::new(Vec3A::new(1e4, -1e4, 1e4), 1e-3),
            Sphere::new(Vec3A::new(0.0, 0.0, 1e4), 1e3),
            Sphere::new(Vec3A::new(-0.8, 1.0, 1.6), 1.0),
        ];
        let mut tested = 0;
        for sphere in spheres {
            let r = sphere.radius;
            for _ in 0..20_000 {
                // Origins at 0 to 3 radii from the centre, and exactly on it.
                let distance = [0.0, 0.5, 1.0, 1.0 + 1e-6, 2.0, 3.0][tested % 6] * r;
                let origin = sphere.center + distance * random_unit();
                let mut directions = vec![random_unit()];
                let to_centre = (sphere.center - origin).normalize_or_zero();
                if to_centre != Vec3A::ZERO {
                    // Straight away from the centre, and across it (b = 0).
                    directions.push(-to_centre);
                    directions.push(to_centre.any_orthonormal_vector());
                }
                for direction in directions {
                    let ray = Ray::new(origin, direction);
                    for t_max in [f32::INFINITY, r, 1e-3 * r] {
                        assert_eq!(
                            sphere.intersect(&ray, t_max),
                            intersect_in_full(&sphere, &ray, t_max),
                            "{sphere:?}, {ray:?}, t_max {t_max}"
                        );
                        tested += 1;
                    }
                }
            }
        }
        assert!(tested > 200_000);
    }

    /// A ray starting exactly on the sphere: pointing out, the root at
    /// `t = 0` is the surface it leaves and is no hit; pointing in, the hit
    /// is the far side at `t = 2r`, not the start. (So `t > 0` must not be
    /// `t ≥ 0`, in either place.)
    #[test]
    fn a_ray_starting_on_the_sphere_does_not_hit_its_start() {
        let sphere = Sphere::new(Vec3A::ZERO, 1.0);
        let out = Ray::new(Vec3A::X, Vec3A::X);
        assert_eq!(sphere.intersect(&out, f32::INFINITY), None);
        let inwards = Ray::new(-Vec3A::X, Vec3A::X);
        let hit = sphere
            .intersect(&inwards, f32::INFINITY)
            .expect("the far side");
        assert_eq!(hit.t, 2.0);
    }
}
