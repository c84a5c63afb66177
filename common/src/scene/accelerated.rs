//! A scene's bounding volume hierarchy (the "Acceleration" appendix).
//!
//! The hierarchy ([`crate::accel`]) holds the scene's bounded shapes:
//! spheres, rectangles and triangles. Planes are infinite and stay in a
//! loop of their own, as do rectangle lights, which shadow rays pass
//! through. A scene with fewer than [`BVH_THRESHOLD`] bounded shapes builds
//! no hierarchy and keeps chapter 1's loops unchanged. The same choice
//! ([`Scene::set_acceleration`]) gives a scene of spheres and planes alone
//! the loops over those two kinds only.
//!
//! With a hierarchy, the shapes are tested in another order than the loops
//! test them, so a tie (two shapes hit at the very same `t`) is settled
//! explicitly, in favour of the shape the loops would have kept: the first
//! in the order spheres, planes, rectangles, triangles, and within a kind
//! the first in the file. The nearest hit, and so the image, is the same
//! either way. (One tie is out of reach: the watertight triangle test
//! compares `t` with `t_max` before its final division, so the loops may
//! let a later triangle win a tie within one rounding of `t`, which depends
//! on the order of the tests. No test scene shows it.)

use super::{Closest, Scene};
use crate::accel::{BVH_THRESHOLD, Bounds3, Bvh};
use crate::ray::Ray;
use crate::shapes::{RayHit, Shape, ShearedRay};

/// Whether a scene's rays walk a hierarchy or test every shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Acceleration {
    /// A hierarchy when the scene has at least [`BVH_THRESHOLD`] bounded
    /// shapes, the loops otherwise: what a loaded scene uses.
    Auto,
    /// Always a hierarchy (for tests and measurements).
    Hierarchy,
    /// Always the loops (for tests and measurements).
    Linear,
}

/// The hierarchy over `[spheres | rectangles | triangles]`, in that order.
#[derive(Clone, Debug)]
pub(super) struct SceneBvh {
    bvh: Bvh,
    spheres: u32,
    rectangles: u32,
}

impl SceneBvh {
    fn shape(&self, member: u32) -> Closest {
        let (spheres, rectangles) = (self.spheres, self.rectangles);
        if member < spheres {
            Closest::Sphere(member as usize)
        } else if member < spheres + rectangles {
            Closest::Rectangle((member - spheres) as usize)
        } else {
            Closest::Triangle((member - spheres - rectangles) as usize)
        }
    }
}

impl Scene {
    /// Chooses how rays find shapes, building or dropping the hierarchy.
    /// Call it again after changing the shape lists, which neither the
    /// hierarchy nor the choice watches (debug builds check the choice at
    /// every ray). A scene of spheres and planes alone, and no hierarchy,
    /// takes loops over those two kinds only.
    pub fn set_acceleration(&mut self, acceleration: Acceleration) {
        let bounded = self.spheres.len() + self.rectangles.len() + self.triangles.len();
        let wanted = match acceleration {
            Acceleration::Auto => bounded >= BVH_THRESHOLD,
            Acceleration::Hierarchy => true,
            Acceleration::Linear => false,
        };
        self.bvh = wanted.then(|| {
            let bounds: Vec<Bounds3> = (self.spheres.iter().map(|p| p.shape.bounds()))
                .chain(self.rectangles.iter().map(|p| p.shape.bounds()))
                .chain(self.triangles.iter().map(|p| p.shape.bounds()))
                .map(Bounds3::padded)
                .collect();
            SceneBvh {
                bvh: Bvh::build(&bounds),
                spheres: self.spheres.len() as u32,
                rectangles: self.rectangles.len() as u32,
            }
        });
        self.only_spheres_and_planes = !wanted && self.holds_only_spheres_and_planes();
    }

    /// True if the scene holds no shapes but spheres and planes, and no
    /// light a ray can hit.
    fn holds_only_spheres_and_planes(&self) -> bool {
        self.rectangles.is_empty()
            && self.triangles.is_empty()
            && self.moving.is_empty()
            && self.rectangle_lights.is_empty()
    }

    /// False if the rays would skip shapes the scene now holds: lists
    /// changed since [`Scene::set_acceleration`] looked at them.
    pub(super) fn kinds_are_up_to_date(&self) -> bool {
        !self.only_spheres_and_planes || self.holds_only_spheres_and_planes()
    }

    /// The hierarchy the scene's rays walk, if it has one.
    pub fn hierarchy(&self) -> Option<&Bvh> {
        self.bvh.as_ref().map(|b| &b.bvh)
    }

    // ANCHOR: nearest_accelerated
    /// The nearest plane, then the nearest shape in the hierarchy.
    pub(super) fn nearest_accelerated(
        &self,
        bvh: &SceneBvh,
        ray: &Ray,
        best: &mut Option<(RayHit, Closest)>,
        t_max: &mut f32,
    ) {
        super::nearest(&self.planes, ray, best, t_max, Closest::Plane);
        let sheared = (!self.triangles.is_empty()).then(|| ShearedRay::new(ray));
        bvh.bvh.nearest(ray, t_max, |member, t_max| {
            let shape = bvh.shape(member);
            // Just above t_max, so that a tie reaches the comparison below.
            let limit = t_max.next_up();
            let hit = match shape {
                Closest::Sphere(i) => self.spheres[i].shape.intersect(ray, limit),
                Closest::Rectangle(i) => self.rectangles[i].shape.intersect(ray, limit),
                Closest::Triangle(i) => self.triangles[i]
                    .shape
                    .intersect_sheared(sheared.as_ref().expect("triangles"), limit),
                Closest::Plane(_) | Closest::Moving(_) | Closest::Light(_) => {
                    unreachable!("not in the hierarchy")
                }
            }?;
            let nearer = match best {
                None => true,
                Some((old, old_shape)) => (hit.t, shape) < (old.t, *old_shape),
            };
            nearer.then(|| {
                *best = Some((hit, shape));
                hit.t
            })
        });
    }
    // ANCHOR_END: nearest_accelerated

    /// [`Scene::occluded`] with the hierarchy: planes, then the walk, which
    /// stops at the first blocker.
    pub(super) fn occluded_accelerated(&self, bvh: &SceneBvh, ray: &Ray, t_max: f32) -> bool {
        if super::any_hit(&self.planes, ray, t_max) {
            return true;
        }
        let sheared = (!self.triangles.is_empty()).then(|| ShearedRay::new(ray));
        bvh.bvh.any(ray, t_max, |member| match bvh.shape(member) {
            Closest::Sphere(i) => self.spheres[i].shape.intersect(ray, t_max).is_some(),
            Closest::Rectangle(i) => self.rectangles[i].shape.intersect(ray, t_max).is_some(),
            Closest::Triangle(i) => self.triangles[i]
                .shape
                .intersect_sheared(sheared.as_ref().expect("triangles"), t_max)
                .is_some(),
            Closest::Plane(_) | Closest::Moving(_) | Closest::Light(_) => {
                unreachable!("not in the hierarchy")
            }
        })
    }
}
