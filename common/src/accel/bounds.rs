//! Axis-aligned bounding boxes and the ray-box slab test (the
//! "Acceleration" appendix).
//!
//! A box is the product of three intervals, and a ray is inside it for the
//! intersection of three parameter intervals, one per pair of parallel
//! faces: Kay and Kajiya's slab test, written as pbrt-v4 section 6.1.2
//! ("Ray-Bounds Intersections") does, with its rounding guard so that a box
//! the ray touches is never missed.

use crate::math::Vec3A;
#[cfg(doc)]
use crate::math::gamma;

/// An axis-aligned box `[min, max]`; the empty box has `min > max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds3 {
    /// The corner with the smallest coordinates.
    pub min: Vec3A,
    /// The corner with the largest coordinates.
    pub max: Vec3A,
}

impl Bounds3 {
    /// The box that contains nothing, the identity of [`Bounds3::union`].
    pub const EMPTY: Self = Self {
        min: Vec3A::splat(f32::INFINITY),
        max: Vec3A::splat(f32::NEG_INFINITY),
    };

    /// The smallest box holding every point in `points`.
    pub fn from_points(points: &[Vec3A]) -> Self {
        points.iter().fold(Self::EMPTY, |b, &p| b.union_point(p))
    }

    /// The smallest box holding both boxes.
    pub fn union(self, other: Self) -> Self {
        Self {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The smallest box holding this box and `point`.
    pub fn union_point(self, point: Vec3A) -> Self {
        Self {
            min: self.min.min(point),
            max: self.max.max(point),
        }
    }

    /// This box grown on every side by a margin that covers the rounding of
    /// the shapes' own hit computations: a hundred float ulps of its
    /// largest coordinate and of its extent. A hit the shape reports is
    /// then always inside the box, which keeps the hierarchy's answers
    /// equal to the linear loop's.
    pub fn padded(self) -> Self {
        let scale =
            self.min.abs().max(self.max.abs()).max_element() + (self.max - self.min).max_element();
        let margin = Vec3A::splat(100.0 * f32::EPSILON * scale);
        Self {
            min: self.min - margin,
            max: self.max + margin,
        }
    }

    /// The box's centre.
    pub fn centroid(&self) -> Vec3A {
        0.5 * (self.min + self.max)
    }

    /// The surface area, the probability weight of the surface area
    /// heuristic; zero for the empty box.
    pub fn surface_area(&self) -> f32 {
        let d = (self.max - self.min).max(Vec3A::ZERO);
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }

    // ANCHOR: slab_test
    /// Where a ray enters this box, if it meets it with `t <= t_max`: the
    /// slab test, all three axes at once, with the ray's reciprocal
    /// direction precomputed once per ray ([`RaySlabs`]).
    pub fn entry(&self, ray: &RaySlabs, t_max: f32) -> Option<f32> {
        // The parameters at which the ray crosses each pair of faces.
        let t_min_faces = (self.min - ray.origin) * ray.inverse_direction;
        let t_max_faces = (self.max - ray.origin) * ray.inverse_direction;
        let t_enter = t_min_faces.min(t_max_faces).max_element().max(0.0);
        // pbrt-v4 (6.1.2): widen the far end by the rounding error of the
        // subtraction and the product, so a touching box is not missed.
        let t_exit = (t_min_faces.max(t_max_faces) * GROW)
            .min_element()
            .min(t_max);
        (t_enter <= t_exit).then_some(t_enter)
    }
    // ANCHOR_END: slab_test
}

/// `1 + 2 γ(3)`, pbrt-v4's factor for the far end of a slab
/// ([`gamma`] written out, as a constant).
const GROW: f32 = 1.0 + 2.0 * (1.5 * f32::EPSILON) / (1.0 - 1.5 * f32::EPSILON);

/// The per-ray half of the slab test, computed once per ray.
#[derive(Clone, Copy, Debug)]
pub struct RaySlabs {
    /// The ray's origin.
    pub origin: Vec3A,
    /// `1 / direction`, the largest finite value (with the sign of the
    /// zero) along an axis the ray does not move on.
    pub inverse_direction: Vec3A,
}

impl RaySlabs {
    /// True if the ray travels towards smaller coordinates along `axis`.
    pub fn negative(&self, axis: usize) -> bool {
        self.inverse_direction[axis] < 0.0
    }
}

impl RaySlabs {
    /// Prepares `ray` for [`Bounds3::entry`].
    pub fn new(ray: &crate::ray::Ray) -> Self {
        // A direction component of zero would give an infinite reciprocal,
        // and 0 × ∞ = NaN for a ray in the plane of a face; the largest
        // finite value instead gives 0 there and a huge parameter
        // elsewhere, which is the right answer.
        let inverse_direction = ray
            .direction
            .recip()
            .clamp(Vec3A::splat(-f32::MAX), Vec3A::splat(f32::MAX));
        Self {
            origin: ray.origin,
            inverse_direction,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ray::Ray;

    fn unit_box() -> Bounds3 {
        Bounds3::from_points(&[Vec3A::ZERO, Vec3A::ONE])
    }

    #[test]
    fn a_ray_through_the_box_enters_at_its_near_face() {
        let ray = Ray::new(Vec3A::new(0.5, 0.5, -2.0), Vec3A::Z);
        let t = unit_box().entry(&RaySlabs::new(&ray), f32::INFINITY);
        assert_eq!(t, Some(2.0));
    }

    #[test]
    fn a_ray_beside_the_box_or_short_of_it_misses() {
        let beside = Ray::new(Vec3A::new(1.5, 0.5, -2.0), Vec3A::Z);
        assert_eq!(
            unit_box().entry(&RaySlabs::new(&beside), f32::INFINITY),
            None
        );
        let short = Ray::new(Vec3A::new(0.5, 0.5, -2.0), Vec3A::Z);
        assert_eq!(unit_box().entry(&RaySlabs::new(&short), 1.9), None);
        let away = Ray::new(Vec3A::new(0.5, 0.5, -2.0), -Vec3A::Z);
        assert_eq!(unit_box().entry(&RaySlabs::new(&away), f32::INFINITY), None);
    }

    #[test]
    fn a_ray_from_inside_enters_at_zero() {
        let ray = Ray::new(Vec3A::splat(0.5), Vec3A::X);
        assert_eq!(unit_box().entry(&RaySlabs::new(&ray), 10.0), Some(0.0));
    }

    #[test]
    fn a_ray_in_the_plane_of_a_face_or_through_a_flat_box_still_meets_it() {
        // Origin on the plane x = 0 of a face, moving parallel to it: 0 × ∞.
        let in_face = Ray::new(Vec3A::new(0.0, 0.5, -1.0), Vec3A::Z);
        assert!(unit_box().entry(&RaySlabs::new(&in_face), 5.0).is_some());
        // A box of zero thickness, as a flat triangle's is.
        let flat = Bounds3::from_points(&[Vec3A::ZERO, Vec3A::new(1.0, 1.0, 0.0)]);
        let through = Ray::new(Vec3A::new(0.5, 0.5, -1.0), Vec3A::Z);
        assert_eq!(flat.entry(&RaySlabs::new(&through), 5.0), Some(1.0));
    }

    #[test]
    fn surface_area_of_a_box_and_of_nothing() {
        let b = Bounds3::from_points(&[Vec3A::ZERO, Vec3A::new(1.0, 2.0, 3.0)]);
        assert_eq!(b.surface_area(), 22.0);
        assert_eq!(Bounds3::EMPTY.surface_area(), 0.0);
    }
}
