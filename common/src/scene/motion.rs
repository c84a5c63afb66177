//! Moving shapes and the shutter (chapter 5).
//!
//! Cook, Porter and Carpenter ("Distributed Ray Tracing", 1984) blur
//! motion by giving every ray an instant of the interval the shutter is
//! open, so that a pixel averages the scene over that interval. A moving
//! shape here moves linearly: at time `t` it is where it rests, displaced
//! by `t v` for its velocity `v` (metres per unit of shutter time).
//!
//! Rather than move the shape, a ray at time `t` is moved the other way:
//! the ray from `o` meets the displaced shape where the ray from `o − t v`
//! meets the shape at rest, at the same parameter. So every shape kind
//! moves with no new intersection code, and the static shapes' arrays (and
//! the triangles' per-ray shear) never see time: moving shapes sit in a
//! short list of their own, [`super::Scene::moving`], tested after the
//! static ones (pbrt-v4 does the same with its animated transforms,
//! section 3.10, moving the ray into the shape's frame).

use super::Primitive;
use crate::math::{Vec2, Vec3A, gamma};
use crate::ray::Ray;
use crate::sampling::warps::interval_to_shutter;
use crate::shapes::{Plane, RayHit, Rectangle, Shape, Sphere, SurfaceGeometry, Triangle};

/// The interval the shutter is open, `[camera] shutter = [open, close]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shutter {
    /// The instant the shutter opens.
    pub open: f32,
    /// The instant it closes, not before `open`; equal for an instant.
    pub close: f32,
}

impl Default for Shutter {
    /// `[0, 1]`: a velocity is then the displacement over the exposure.
    fn default() -> Self {
        Self {
            open: 0.0,
            close: 1.0,
        }
    }
}

impl Shutter {
    /// The instant that `u` in `[0, 1)` maps to, uniformly over the interval.
    pub fn time(&self, u: f32) -> f32 {
        interval_to_shutter(u, self.open, self.close)
    }
}

/// Any shape of the scene format, for the few that move.
#[derive(Clone, Debug, PartialEq)]
pub enum AnyShape {
    /// A sphere.
    Sphere(Sphere),
    /// An infinite plane.
    Plane(Plane),
    /// A rectangle.
    Rectangle(Rectangle),
    /// A triangle.
    Triangle(Triangle),
}

impl AnyShape {
    fn as_shape(&self) -> &dyn Shape {
        match self {
            AnyShape::Sphere(sphere) => sphere,
            AnyShape::Plane(plane) => plane,
            AnyShape::Rectangle(rectangle) => rectangle,
            AnyShape::Triangle(triangle) => triangle,
        }
    }
}

/// A shape in linear motion: at time `t` it is `shape` displaced by
/// `t * velocity`.
#[derive(Clone, Debug, PartialEq)]
pub struct Moving {
    /// The shape where it is at time zero.
    pub shape: AnyShape,
    /// Its velocity, in metres per unit of shutter time; never zero (a
    /// shape with zero velocity is built as a static one).
    pub velocity: Vec3A,
}

impl Moving {
    // ANCHOR: moving_intersect
    /// `ray` moved into the frame in which the shape rests: its origin
    /// displaced by minus the shape's displacement at the ray's time.
    pub fn ray_at_rest(&self, ray: &Ray) -> Ray {
        Ray {
            origin: ray.origin - ray.time * self.velocity,
            ..*ray
        }
    }

    /// The nearest hit with `0 < t < t_max` at the ray's time.
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<RayHit> {
        self.shape
            .as_shape()
            .intersect(&self.ray_at_rest(ray), t_max)
    }
    // ANCHOR_END: moving_intersect

    /// The surface at a hit of [`Moving::intersect`], in the world, and its
    /// texture coordinates if `textured` (zero otherwise), which are those
    /// of the shape at rest, so a texture moves with its shape.
    pub fn surface(&self, ray: &Ray, hit: RayHit, textured: bool) -> (SurfaceGeometry, Vec2) {
        let at_rest = self.ray_at_rest(ray);
        let shape = self.shape.as_shape();
        let local = shape.surface(&at_rest, hit);
        let uv = if textured {
            shape.uv(&local, hit)
        } else {
            Vec2::ZERO
        };
        let displacement = ray.time * self.velocity;
        let point = local.point + displacement;
        // Moving the ray's origin and the hit point back each round once,
        // and the displacement's product once: the point's bound grows by
        // those roundings (pbrt-v4's error of a transformed point, 6.8.6).
        let error = local.error
            + gamma(2) * (at_rest.origin.abs() + displacement.abs())
            + gamma(1) * point.abs();
        let geometry = SurfaceGeometry {
            point,
            error,
            normal: local.normal,
        };
        (geometry, uv)
    }
}

/// Files a built shape among the static ones, or, if it has a non-zero
/// velocity, among the moving ones: zero velocity is static, so a scene
/// whose shapes all rest is the scene without motion, byte for byte.
pub fn place<S>(
    primitive: Primitive<S>,
    velocity: Vec3A,
    statics: &mut Vec<Primitive<S>>,
    moving: &mut Vec<Primitive<Moving>>,
    kind: fn(S) -> AnyShape,
) {
    if velocity == Vec3A::ZERO {
        statics.push(primitive);
    } else {
        moving.push(Primitive {
            shape: Moving {
                shape: kind(primitive.shape),
                velocity,
            },
            material: primitive.material,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(origin: Vec3A, direction: Vec3A, time: f32) -> Ray {
        Ray {
            origin,
            direction,
            time,
        }
    }

    #[test]
    fn the_shutters_instants_span_its_interval() {
        // The shutter's map is the warp's, from open at u = 0 to close as
        // u tends to 1, linearly between (a constant instant would freeze
        // every moving shape).
        let shutter = Shutter {
            open: 0.25,
            close: 2.25,
        };
        assert_eq!(shutter.time(0.0), 0.25);
        assert_eq!(shutter.time(0.5), 1.25);
        assert!((shutter.time(0.999_999) - 2.25).abs() < 1e-5);
        assert_eq!(Shutter::default().time(0.5), 0.5);
    }

    #[test]
    fn a_moving_sphere_is_hit_where_it_is_at_the_rays_time() {
        let moving = Moving {
            shape: AnyShape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)),
            velocity: Vec3A::new(4.0, 0.0, 0.0),
        };
        let down = Vec3A::new(0.0, 0.0, -1.0);
        // At time 0.5 the sphere is centred on x = 2.
        let through_centre = ray(Vec3A::new(2.0, 0.0, 5.0), down, 0.5);
        let hit = moving.intersect(&through_centre, f32::INFINITY).unwrap();
        assert!((hit.t - 4.0).abs() < 1e-5, "{hit:?}");
        let (geometry, _) = moving.surface(&through_centre, hit, false);
        assert!(
            (geometry.point - Vec3A::new(2.0, 0.0, 1.0))
                .abs()
                .max_element()
                < 1e-5
        );
        assert!((geometry.normal - Vec3A::Z).abs().max_element() < 1e-5);
        // The point's error bound covers the moves' roundings and no more:
        // a few ulps of coordinates below 10, not a bound so loose that
        // the spawned rays would start far off the surface.
        assert!(geometry.error.max_element() < 1e-5, "{:?}", geometry.error);
        // The same ray at time 0 passes one unit beside the sphere's edge.
        let early = Ray {
            time: 0.0,
            ..through_centre
        };
        assert!(moving.intersect(&early, f32::INFINITY).is_none());
    }

    #[test]
    fn every_shape_kind_moves() {
        let down = Vec3A::new(0.0, 0.0, -1.0);
        let shapes = [
            AnyShape::Sphere(Sphere::new(Vec3A::ZERO, 0.5)),
            AnyShape::Plane(Plane::new(Vec3A::ZERO, Vec3A::Z)),
            AnyShape::Rectangle(Rectangle::new(
                Vec3A::new(-0.5, -0.5, 0.0),
                Vec3A::X,
                Vec3A::Y,
            )),
            AnyShape::Triangle(Triangle::new(
                Vec3A::new(-0.5, -0.5, 0.0),
                Vec3A::new(0.5, -0.5, 0.0),
                Vec3A::new(0.0, 0.5, 0.0),
            )),
        ];
        for shape in shapes {
            // Moving away from the camera at 2 m per unit time.
            let moving = Moving {
                shape,
                velocity: Vec3A::new(0.0, 0.0, -2.0),
            };
            let probe = ray(Vec3A::new(0.0, 0.0, 5.0), down, 0.75);
            let hit = moving.intersect(&probe, f32::INFINITY).unwrap();
            let front = if matches!(moving.shape, AnyShape::Sphere(_)) {
                0.5
            } else {
                0.0
            };
            let expected = 5.0 + 1.5 - front;
            assert!((hit.t - expected).abs() < 1e-5, "{moving:?}: {hit:?}");
            let (geometry, _) = moving.surface(&probe, hit, true);
            assert!((geometry.point.z - (front - 1.5)).abs() <= geometry.error.z + 1e-6);
        }
    }

    #[test]
    fn zero_velocity_is_filed_as_static() {
        let primitive = Primitive {
            shape: Sphere::new(Vec3A::ZERO, 1.0),
            material: crate::material::MaterialId(0),
        };
        let (mut statics, mut moving) = (Vec::new(), Vec::new());
        place(
            primitive.clone(),
            Vec3A::ZERO,
            &mut statics,
            &mut moving,
            AnyShape::Sphere,
        );
        assert_eq!((statics.len(), moving.len()), (1, 0));
        place(
            primitive,
            Vec3A::X,
            &mut statics,
            &mut moving,
            AnyShape::Sphere,
        );
        assert_eq!((statics.len(), moving.len()), (1, 1));
    }
}
