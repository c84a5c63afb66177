//! Uniform sampling of the solid angle a rectangle subtends (chapter 2).
//!
//! Ureña, Fajardo and King, "An Area-Preserving Parametrization for
//! Spherical Rectangles" (EGSR 2013), following pbrt-v4's
//! `SampleSphericalRectangle` and `InvertSphericalRectangleSample`
//! (`util/sampling.cpp`). Seen from a point, a rectangle covers a
//! spherical quadrilateral; the first sample coordinate picks the
//! sub-rectangle `[x0, xu]` whose solid angle is that fraction of the
//! whole, the second picks a height along the chosen line, uniformly in
//! the sine of its elevation. Every direction to the rectangle is then
//! equally likely, with density `1 / Ω` per steradian, so a soft shadow
//! from a large or near light has none of the noise that area sampling
//! (`rectangle.rs`, density `d² / (A cos θ)` per steradian) gets near and
//! at grazing angles.
//!
//! Its trigonometry goes through the `libm` crate, not the platform's C
//! library, so that renders are bit-identical across platforms.
//!
//! The formulas lose digits in `f32` wherever the quadrilateral is tiny or
//! thin, so the set-up and the warp run in `f64`, with four changes from
//! pbrt-v4 that keep them accurate in the hard cases the tests cover:
//!
//! - the solid angle comes from Van Oosterom and Strackee's formula for
//!   two triangles ("The Solid Angle of a Plane Triangle", IEEE Trans.
//!   Biomedical Engineering 30(2), 1983), whose numerator for a rectangle
//!   is exactly `|z0| · width · height`, instead of the sum of four
//!   angles minus 2π, which cancels to nothing for a far or tiny light;
//! - `xu` is computed from `fu² - (1 - b0²)` with `1 - b0²` written as
//!   `z0² / (z0² + y0²)`, and `yv` from `1 - h²` written as sums of
//!   positive terms, instead of `1 - cu²` and `1 - hv²`, which cancel for
//!   a point close to the light's plane;
//! - the edge that plays `x` and the direction of `y` are chosen so that
//!   the condition number of `xu`, `1 + max(x²) / (z0² + y0²)`, is at
//!   most 2 (one of the two choices of edge always achieves that);
//! - the inverse takes `u0` as the solid angle of the sub-rectangle
//!   `[x0, xu]` over the whole, and `u1` from the linear map of `h`,
//!   rather than pbrt-v4's two-root formula.
//!
//! The set-up runs once per shading point, so its cost counts as much as
//! the warp's: the solid angle's two triangles and the angle offset's two
//! corner angles each take one `atan2` of a product of complex numbers
//! (the argument of a product is the sum of the arguments) rather than one
//! per angle, and the sines `b0`, `b1` divide by a plain square root, as
//! squares of `f32`-sized coordinates cannot overflow `f64`.
//!
//! Where even `f64` would not do, for a solid angle below 10⁻⁶ sr (a tiny
//! or far light), the sampler falls back to area sampling and returns that
//! method's own density per steradian, `d² / (A cos θ)`: the estimate
//! stays unbiased, and for so small a light the two densities nearly agree
//! anyway. A reference point in the rectangle's plane sees no solid angle,
//! and [`SphericalRectangle::new`] returns `None`.

use crate::math::{Vec2, Vec3A};
use crate::shapes::Rectangle;
use glam::DVec3;

/// Below this solid angle (in steradians) area sampling takes over. The
/// first coordinate's angle `u0 Ω - (g2 + g3)` then spans so little of its
/// cosine's range that `f64` rounding shows in `u` (about `10⁻¹⁶ / Ω`, and
/// more for a thin quadrilateral); above it the round-trip test finds `u`
/// reproduced to better than 10⁻⁶.
const MIN_SOLID_ANGLE: f64 = 1e-6;

/// How the samples are drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Method {
    /// Ureña et al.'s uniform solid-angle parametrisation.
    SolidAngle,
    /// Area-uniform points, for lights whose solid angle is too small for
    /// the above.
    Area,
}

/// The rectangle in the sampler's local frame, seen from the origin:
/// `[x0, x1] × [y0, y1]` in the plane `z = z0 < 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LocalRectangle {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    z0: f64,
}

impl LocalRectangle {
    /// The solid angle of the part `[x0, x_end]` of the rectangle, as two
    /// triangles by Van Oosterom and Strackee's formula.
    fn solid_angle_up_to(&self, x_end: f64) -> f64 {
        let &Self { x0, y0, y1, z0, .. } = self;
        // For a planar quadrilateral the triple product of each triangle
        // is exactly the distance to the plane times the area.
        let triple_product = -z0 * (x_end - x0) * (y1 - y0);
        let v00 = DVec3::new(x0, y0, z0);
        let v10 = DVec3::new(x_end, y0, z0);
        let v11 = DVec3::new(x_end, y1, z0);
        let v01 = DVec3::new(x0, y1, z0);
        let first = triangle_denominator(v00, v10, v11);
        let second = triangle_denominator(v00, v11, v01);
        // Each triangle's half angle is the argument of the complex number
        // `denominator + i triple_product`; the sum of the two, half the
        // quadrilateral's solid angle (below π), is the argument of their
        // product: one arctangent instead of two.
        let t = triple_product;
        2.0 * libm::atan2(t * (first + second), first * second - t * t)
    }

    /// The solid angle of the whole rectangle.
    fn solid_angle(&self) -> f64 {
        self.solid_angle_up_to(self.x1)
    }

    /// How much the map from the first sample coordinate to `xu` amplifies
    /// rounding: `1 + max(x²) / (z0² + y0²)`, from `xu`'s denominator
    /// `fu² - (1 - b0²) = z0² / xu²` with `fu² = 1 - b0² + z0² / xu²`.
    fn condition(&self) -> f64 {
        let x = self.x0.abs().max(self.x1.abs());
        1.0 + x * x / (self.z0 * self.z0 + self.y0 * self.y0)
    }
}

/// The denominator of the half-angle formula `tan(Ω/2) = [a b c] / (|a||b||c|
/// + (a·b)|c| + (a·c)|b| + (b·c)|a|)` (Van Oosterom and Strackee 1983).
fn triangle_denominator(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la
}

/// The angle between two vectors of any length, accurate near 0 and π.
#[cfg(test)]
fn angle_between(a: DVec3, b: DVec3) -> f64 {
    libm::atan2(a.cross(b).length(), a.dot(b))
}

/// The sum of the angle between `a` and `b` and the angle between `c` and
/// `d`, in `[0, 2π)`: each angle is the argument of `cos + i sin` (up to a
/// positive factor, `a·b + i |a × b|`), and the sum the argument of the
/// product, so one arctangent does for both.
fn sum_of_angles(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> f64 {
    let (cos_1, sin_1) = (a.dot(b), a.cross(b).length());
    let (cos_2, sin_2) = (c.dot(d), c.cross(d).length());
    let angle = libm::atan2(sin_1 * cos_2 + cos_1 * sin_2, cos_1 * cos_2 - sin_1 * sin_2);
    // atan2 gives (-π, π]; a sum above π comes back 2π too low.
    if angle < 0.0 {
        angle + std::f64::consts::TAU
    } else {
        angle
    }
}

/// The geometry of a rectangle seen from a point, before any sampling
/// constants: which edge is the local `x` axis and which way `y` runs.
#[derive(Clone, Copy, Debug, PartialEq)]
struct View {
    local: LocalRectangle,
    /// The lengths of `edge_u` and of `edge_v` (its part perpendicular
    /// to `edge_u`).
    width: f64,
    height: f64,
    /// Whether local `x` runs along `edge_v` rather than `edge_u`.
    swapped: bool,
    /// Whether local `y` runs against its edge.
    mirrored: bool,
}

// ANCHOR: rectangle_frame
/// What the set-up needs of the rectangle alone, whatever point it is seen
/// from: its edges as an orthonormal frame in `f64` and their lengths. A
/// light computes it once ([`RectangleFrame::new`]), and
/// [`SphericalRectangle::from_frame`] then does only the work that depends
/// on the shading point, instead of normalising the same edges again at
/// every point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RectangleFrame {
    rectangle: Rectangle,
    corner: DVec3,
    axis_u: DVec3,
    axis_v: DVec3,
    normal: DVec3,
    /// The lengths of `edge_u` and of `edge_v` (its part perpendicular
    /// to `edge_u`).
    width: f64,
    height: f64,
}

impl RectangleFrame {
    /// The frame of `rectangle`; a degenerate rectangle gets zero axes,
    /// and no view of it is ever made.
    pub fn new(rectangle: &Rectangle) -> Self {
        let edge_u = rectangle.edge_u.as_dvec3();
        let edge_v = rectangle.edge_v.as_dvec3();
        let width = edge_u.length();
        let axis_u = edge_u / width;
        // f32 edges are perpendicular only up to rounding.
        let perpendicular = edge_v - axis_u * edge_v.dot(axis_u);
        let height = perpendicular.length();
        let axis_v = perpendicular / height;
        let normal = axis_u.cross(axis_v);
        let usable = width > 0.0 && height > 0.0 && normal.is_finite();
        let usable_or_zero = |value: DVec3| if usable { value } else { DVec3::ZERO };
        Self {
            rectangle: *rectangle,
            corner: rectangle.corner.as_dvec3(),
            axis_u: usable_or_zero(axis_u),
            axis_v: usable_or_zero(axis_v),
            normal: usable_or_zero(normal),
            width: if usable { width } else { 0.0 },
            height: if usable { height } else { 0.0 },
        }
    }
}
// ANCHOR_END: rectangle_frame

impl View {
    /// The view of the rectangle of `frame` from `reference`, or `None` if
    /// the point is in the rectangle's plane or anything is degenerate or
    /// not finite.
    fn new(reference: Vec3A, frame: &RectangleFrame) -> Option<Self> {
        let &RectangleFrame {
            corner,
            axis_u,
            axis_v,
            normal,
            width,
            height,
            ..
        } = frame;
        let offset = corner - reference.as_dvec3();
        let (along_u, along_v) = (offset.dot(axis_u), offset.dot(axis_v));
        // The side of the plane does not matter: the local z points from
        // the plane to the reference, so the plane is at z0 < 0.
        let z0 = -offset.dot(normal).abs();
        if !(width > 0.0
            && height > 0.0
            && z0 < 0.0
            && (along_u + along_v).is_finite()
            && z0.is_finite())
        {
            return None;
        }
        // Either edge may play x; y then runs the way that puts its far
        // edge at y0, which is what the conditioning depends on.
        let candidate =
            |x_start: f64, x_length: f64, y_start: f64, y_length: f64, swapped: bool| {
                let (y0, y1) = (y_start, y_start + y_length);
                let mirrored = y1.abs() > y0.abs();
                let (y0, y1) = if mirrored { (-y1, -y0) } else { (y0, y1) };
                let local = LocalRectangle {
                    x0: x_start,
                    x1: x_start + x_length,
                    y0,
                    y1,
                    z0,
                };
                Self {
                    local,
                    width,
                    height,
                    swapped,
                    mirrored,
                }
            };
        let along_edge_u = candidate(along_u, width, along_v, height, false);
        let along_edge_v = candidate(along_v, height, along_u, width, true);
        Some(
            if along_edge_v.local.condition() < along_edge_u.local.condition() {
                along_edge_v
            } else {
                along_edge_u
            },
        )
    }

    /// Local coordinates `(x, y)` of the rectangle's point with parameters
    /// `(u, v)`.
    fn local_from_params(&self, u: f64, v: f64) -> (f64, f64) {
        let (along_x, along_y) = if self.swapped {
            (v * self.height, u * self.width)
        } else {
            (u * self.width, v * self.height)
        };
        let y = if self.mirrored {
            self.local.y1 - along_y
        } else {
            self.local.y0 + along_y
        };
        (self.local.x0 + along_x, y)
    }

    /// The rectangle's parameters `(u, v)` of the point at local `(x, y)`.
    fn params_from_local(&self, x: f64, y: f64) -> (f64, f64) {
        let along_x = x - self.local.x0;
        let along_y = if self.mirrored {
            self.local.y1 - y
        } else {
            y - self.local.y0
        };
        if self.swapped {
            (along_y / self.width, along_x / self.height)
        } else {
            (along_x / self.width, along_y / self.height)
        }
    }
}

/// The sine of the elevation of the point `(x, y, z0)` seen from the
/// origin along `y`, `h = y / √(d² + y²)` with `d² = x² + z0²`, together
/// with `1 - h` and `1 + h`, each computed without cancellation.
#[derive(Clone, Copy, Debug)]
struct Elevation {
    h: f64,
    one_minus_h: f64,
    one_plus_h: f64,
}

impl Elevation {
    fn new(y: f64, distance_squared: f64) -> Self {
        let r = (distance_squared + y * y).sqrt();
        let h = y / r;
        // 1 - h = d² / (r (r + y)) and 1 + h = d² / (r (r - y)).
        if y > 0.0 {
            Self {
                h,
                one_minus_h: distance_squared / (r * (r + y)),
                one_plus_h: 1.0 + h,
            }
        } else {
            Self {
                h,
                one_minus_h: 1.0 - h,
                one_plus_h: distance_squared / (r * (r - y)),
            }
        }
    }

    /// `self.h - lower.h`, from whichever pair of terms does not cancel.
    fn above(&self, lower: &Self) -> f64 {
        if lower.h >= 0.0 {
            lower.one_minus_h - self.one_minus_h
        } else if self.h <= 0.0 {
            self.one_plus_h - lower.one_plus_h
        } else {
            self.h - lower.h
        }
    }
}

/// A point sampled on a [`SphericalRectangle`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalRectangleSample {
    /// The point on the rectangle.
    pub point: Vec3A,
    /// The point's parameters `(u, v)` on the rectangle, as in
    /// [`Rectangle`]'s `corner + u edge_u + v edge_v`.
    pub params: Vec2,
    /// The density of the direction to `point` per steradian: `1 / Ω`, or
    /// `d² / (A cos θ)` where the sampler falls back to area sampling.
    pub pdf: f32,
}

/// A rectangle seen from a reference point, ready to be sampled uniformly
/// by solid angle. Build it once per shading point and draw any number of
/// samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalRectangle {
    rectangle: Rectangle,
    reference: DVec3,
    view: View,
    /// `n0.z` and `n2.z` of Ureña et al.: the z components of the unit
    /// normals of the planes through the origin and the edges `y = y0`
    /// and `y = y1`.
    b0: f64,
    b1: f64,
    /// `1 - b0²`, computed as `z0² / (z0² + y0²)`.
    one_minus_b0_squared: f64,
    /// `g2 + g3`, the interior angles at the corners on the edge `x = x0`:
    /// the first coordinate's angle runs from `-(g2 + g3)` over `Ω`.
    angle_offset: f64,
    solid_angle: f64,
    method: Method,
}

impl SphericalRectangle {
    // ANCHOR: spherical_rectangle_new
    /// The rectangle as seen from `reference`, from either side of it; `None`
    /// if the point is in the rectangle's plane (no solid angle), so close
    /// to it that the density would overflow `f32`, or if the rectangle is
    /// degenerate or anything is not finite.
    pub fn new(reference: Vec3A, rectangle: &Rectangle) -> Option<Self> {
        Self::from_frame(reference, &RectangleFrame::new(rectangle))
    }

    /// [`SphericalRectangle::new`] for a rectangle whose frame was computed
    /// once beforehand: the same result, without the per-rectangle work.
    pub fn from_frame(reference: Vec3A, frame: &RectangleFrame) -> Option<Self> {
        let view = View::new(reference, frame)?;
        let local = view.local;
        let solid_angle = local.solid_angle();
        if !(solid_angle > 0.0 && ((1.0 / solid_angle) as f32).is_finite()) {
            return None;
        }
        let method = if solid_angle >= MIN_SOLID_ANGLE {
            Method::SolidAngle
        } else {
            // The largest area-sampling density, at the farthest corner,
            // must be a finite f32.
            let farthest = libm::hypot(
                libm::hypot(
                    local.x0.abs().max(local.x1.abs()),
                    local.y0.abs().max(local.y1.abs()),
                ),
                local.z0,
            );
            let largest_pdf =
                farthest * farthest * farthest / (view.width * view.height * -local.z0);
            if !(largest_pdf as f32).is_finite() {
                return None;
            }
            Method::Area
        };
        let LocalRectangle { x0, y0, y1, z0, .. } = local;
        // Normals of the planes through the origin and the edges y = y0,
        // y = y1 and x = x0, n_i = v_i × v_(i+1) up to a positive factor
        // (pbrt-v4 normalises them; the angles and b0, b1 need no unit
        // vectors). n1, on the edge x = x1, is not needed.
        let n0 = DVec3::new(0.0, z0, -y0);
        let n2 = DVec3::new(0.0, -z0, y1);
        let n3 = DVec3::new(z0, 0.0, -x0);
        let angle_offset = sum_of_angles(-n2, n3, -n3, n0);
        Some(Self {
            rectangle: frame.rectangle,
            reference: reference.as_dvec3(),
            view,
            // Squares of f32-sized numbers cannot overflow f64: no need
            // for hypot's scaling.
            b0: -y0 / (y0 * y0 + z0 * z0).sqrt(),
            b1: y1 / (y1 * y1 + z0 * z0).sqrt(),
            one_minus_b0_squared: z0 * z0 / (z0 * z0 + y0 * y0),
            angle_offset,
            solid_angle,
            method,
        })
    }
    // ANCHOR_END: spherical_rectangle_new

    /// The solid angle the rectangle subtends, in steradians.
    pub fn solid_angle(&self) -> f32 {
        self.solid_angle as f32
    }

    // ANCHOR: spherical_rectangle_sample
    /// The point of the rectangle that `u` in `[0, 1)²` maps to, uniform in
    /// the solid angle seen from the reference point.
    pub fn sample(&self, u: Vec2) -> SphericalRectangleSample {
        let (u0, u1) = (u.x as f64, u.y as f64);
        let params = match self.method {
            Method::Area => Vec2::new(u.x, u.y),
            Method::SolidAngle => {
                let (x, y) = self.warp(u0, u1);
                let (u, v) = self.view.params_from_local(x, y);
                Vec2::new(u as f32, v as f32).clamp(Vec2::ZERO, Vec2::ONE)
            }
        };
        let point = self.rectangle.corner
            + params.x * self.rectangle.edge_u
            + params.y * self.rectangle.edge_v;
        SphericalRectangleSample {
            point,
            params,
            pdf: self.pdf(point),
        }
    }
    // ANCHOR_END: spherical_rectangle_sample

    /// Ureña et al.'s map from `(u0, u1)` to local `(xu, yv)`.
    fn warp(&self, u0: f64, u1: f64) -> (f64, f64) {
        let LocalRectangle { x0, x1, y0, y1, z0 } = self.view.local;
        // The sub-rectangle [x0, xu] has solid angle u0 Ω; its fourth
        // interior angle is then the angle au below (pbrt-v4's form of
        // Ureña et al.'s au = u0 Ω + k, shifted by 2π).
        let au = u0 * self.solid_angle - self.angle_offset;
        let (sin_au, cos_au) = libm::sincos(au);
        let fu = (cos_au * self.b0 - self.b1) / sin_au;
        // xu = -cu z0 / √(1 - cu²) with cu = ±1/√(fu² + b0²), rewritten so
        // that 1 - cu² never has to be formed: |xu| = |z0| / √(fu² - (1 - b0²)).
        let xu = if fu.is_nan() {
            x0
        } else {
            (-z0 / (fu * fu - self.one_minus_b0_squared).max(0.0).sqrt()).copysign(fu)
        };
        let xu = xu.clamp(x0, x1);
        // yv has sine of elevation hv, linear in u1 between those of the
        // rectangle's edges at xu.
        let distance_squared = xu * xu + z0 * z0;
        let low = Elevation::new(y0, distance_squared);
        let high = Elevation::new(y1, distance_squared);
        let range = high.above(&low);
        let hv = low.h + u1 * range;
        let one_minus_hv = high.one_minus_h + (1.0 - u1) * range;
        let one_plus_hv = low.one_plus_h + u1 * range;
        let yv = hv * distance_squared.sqrt() / (one_minus_hv * one_plus_hv).sqrt();
        let yv = if yv.is_nan() { y0 } else { yv.clamp(y0, y1) };
        (xu, yv)
    }

    /// The density per steradian with which [`SphericalRectangle::sample`]
    /// draws the direction to `point`, a point of the rectangle.
    pub fn pdf(&self, point: Vec3A) -> f32 {
        match self.method {
            Method::SolidAngle => (1.0 / self.solid_angle) as f32,
            Method::Area => {
                // d² / (A cos θ) with cos θ = |z0| / d.
                let distance = (point.as_dvec3() - self.reference).length();
                let area = self.view.width * self.view.height;
                (distance * distance * distance / (area * -self.view.local.z0)) as f32
            }
        }
    }

    /// The `u` that [`SphericalRectangle::sample`] maps to `point`, a point
    /// of the rectangle (points off it are clamped to its edges).
    pub fn invert(&self, point: Vec3A) -> Vec2 {
        let offset = (point - self.rectangle.corner).as_dvec3();
        let edge_u = self.rectangle.edge_u.as_dvec3();
        let edge_v = self.rectangle.edge_v.as_dvec3();
        let u = offset.dot(edge_u) / edge_u.length_squared();
        let v = offset.dot(edge_v) / edge_v.length_squared();
        let (u0, u1) = self.invert_params(u.clamp(0.0, 1.0), v.clamp(0.0, 1.0));
        Vec2::new(u0 as f32, u1 as f32).clamp(Vec2::ZERO, Vec2::splat(super::ONE_MINUS_EPSILON))
    }

    /// The sample `(u0, u1)` of the rectangle's point with parameters `(u, v)`.
    fn invert_params(&self, u: f64, v: f64) -> (f64, f64) {
        if self.method == Method::Area {
            return (u, v);
        }
        let local = self.view.local;
        let (xu, yv) = self.view.local_from_params(u, v);
        let (xu, yv) = (xu.clamp(local.x0, local.x1), yv.clamp(local.y0, local.y1));
        // The first coordinate is the fraction of the solid angle left of xu.
        let u0 = local.solid_angle_up_to(xu) / self.solid_angle;
        // The second is linear in the sine of the elevation.
        let distance_squared = xu * xu + local.z0 * local.z0;
        let low = Elevation::new(local.y0, distance_squared);
        let high = Elevation::new(local.y1, distance_squared);
        let u1 = Elevation::new(yv, distance_squared).above(&low) / high.above(&low);
        (u0, u1)
    }

    /// Whether this rectangle is sampled by area rather than by solid angle
    /// (see the module notes), for tests and statistics.
    pub fn samples_by_area(&self) -> bool {
        self.method == Method::Area
    }
}

/// The solid angle `rectangle` subtends from `reference`, in steradians;
/// zero from a point in its plane.
pub fn rectangle_solid_angle(reference: Vec3A, rectangle: &Rectangle) -> f32 {
    View::new(reference, &RectangleFrame::new(rectangle))
        .map_or(0.0, |view| view.local.solid_angle() as f32)
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{
        SAMPLES, SPHERICAL_RECTANGLE_CASES, SPHERICAL_RECTANGLE_HARD, alpha, assert_fits,
        midpoint_2d, seed_from, uniform_2d,
    };
    use super::*;
    use crate::math::Frame;
    use crate::sampling::PixelRng;
    use crate::stats::chi_square_test;
    use proptest::prelude::*;
    use std::f32::consts::TAU;

    /// A rectangle and the point it is seen from.
    #[derive(Clone, Copy, Debug)]
    struct Scene {
        rectangle: Rectangle,
        reference: Vec3A,
    }

    impl Scene {
        /// An axis-aligned `width × height` rectangle in the plane z = 0,
        /// corner at the origin, seen from `reference`.
        fn flat(width: f32, height: f32, reference: Vec3A) -> Self {
            let rectangle = Rectangle::new(
                Vec3A::ZERO,
                Vec3A::new(width, 0.0, 0.0),
                Vec3A::new(0.0, height, 0.0),
            );
            Self {
                rectangle,
                reference,
            }
        }

        fn sampler(&self) -> SphericalRectangle {
            SphericalRectangle::new(self.reference, &self.rectangle)
                .expect("the reference is off the plane")
        }

        /// The spacing of f32 points in this scene, as a fraction of the
        /// reference point's height above the rectangle's plane: how
        /// precisely a point can pin down a direction.
        fn point_resolution(&self) -> f32 {
            let r = self.rectangle;
            let magnitude = [r.corner, r.corner + r.edge_u + r.edge_v, self.reference]
                .iter()
                .map(|point| point.abs().max_element())
                .fold(0.0, f32::max);
            let height = (self.reference - r.corner).dot(r.normal).abs();
            f32::EPSILON * magnitude / height
        }
    }

    /// Rectangles with edges from 0.1 to 3, anywhere near the origin and
    /// facing anywhere, seen from a height of 0.003 to 100 times their
    /// size above their plane (either side), with the foot of the
    /// perpendicular from 0.01 to 100 sizes from their centre: close,
    /// far and grazing views, the foot inside and outside.
    fn scenes() -> impl Strategy<Value = Scene> {
        (
            prop::array::uniform3(-1.0f32..1.0),
            prop::array::uniform3(-1.0f32..1.0),
            0.0f32..TAU,
            (-1.0f32..0.5, -1.0f32..0.5),
            (-2.5f32..2.0, -2.0f32..2.0, 0.0f32..TAU, any::<bool>()),
        )
            .prop_map(
                |(
                    centre,
                    axis,
                    angle,
                    (log_width, log_height),
                    (log_height_above, log_offset, azimuth, above),
                )| {
                    let axis = Vec3A::from(axis);
                    let axis = if axis.length() > 1e-3 {
                        axis.normalize()
                    } else {
                        Vec3A::Z
                    };
                    let (width, height) = (10f32.powf(log_width), 10f32.powf(log_height));
                    let frame = Frame::from_normal(axis);
                    let (sin, cos) = angle.sin_cos();
                    let edge_u = width * (cos * frame.tangent + sin * frame.bitangent);
                    let edge_v = height * (-sin * frame.tangent + cos * frame.bitangent);
                    let centre = Vec3A::from(centre);
                    let rectangle =
                        Rectangle::new(centre - 0.5 * edge_u - 0.5 * edge_v, edge_u, edge_v);
                    let size = width.max(height);
                    let along = azimuth.cos() * frame.tangent + azimuth.sin() * frame.bitangent;
                    let side = if above { 1.0 } else { -1.0 };
                    let reference = centre
                        + size * 10f32.powf(log_offset) * along
                        + side * size * 10f32.powf(log_height_above) * axis;
                    Scene {
                        rectangle,
                        reference,
                    }
                },
            )
    }

    /// The hard cases of the module notes, each of which breaks a naive
    /// `f32` implementation of the parametrisation.
    fn hard_scenes() -> [(&'static str, Scene); SPHERICAL_RECTANGLE_HARD as usize] {
        [
            (
                "very close, above the centre",
                Scene::flat(1.0, 1.0, Vec3A::new(0.5, 0.5, 1e-3)),
            ),
            (
                "very close, below a corner",
                Scene::flat(1.0, 2.0, Vec3A::new(1e-4, -1e-4, -1e-4)),
            ),
            ("grazing", Scene::flat(1.0, 1.0, Vec3A::new(3.0, 0.4, 3e-3))),
            ("tiny", Scene::flat(1e-4, 1e-4, Vec3A::new(0.3, -0.2, 1.0))),
            ("huge", Scene::flat(1e3, 1e3, Vec3A::new(400.0, 700.0, 1.0))),
            (
                "far",
                Scene::flat(10.0, 10.0, Vec3A::new(-300.0, 200.0, 1e3)),
            ),
        ]
    }

    /// The solid angle of the parallelogram `corner + s edge_a + t edge_b`,
    /// `s, t ∈ [0, 1]`, seen from `reference`, as two triangles by Van
    /// Oosterom and Strackee's formula: the tests' own, in world space.
    fn parallelogram_solid_angle(
        reference: DVec3,
        corner: DVec3,
        edge_a: DVec3,
        edge_b: DVec3,
    ) -> f64 {
        let triangle = |a: DVec3, b: DVec3, c: DVec3| {
            let (la, lb, lc) = (a.length(), b.length(), c.length());
            let denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
            2.0 * a.dot(b.cross(c)).abs().atan2(denominator)
        };
        let a = corner - reference;
        triangle(a, a + edge_a, a + edge_a + edge_b) + triangle(a, a + edge_a + edge_b, a + edge_b)
    }

    /// Histogram cells on the rectangle, bounded by lines of its
    /// parameters `u` and `v`. Along each edge the lines are spaced equally
    /// in the angle `atan((x - foot) / scale)`, where `foot` is the foot
    /// of the perpendicular from the reference point and `scale` its
    /// distance to the rectangle's other direction's extent: close and
    /// grazing views, whose density piles up near the foot, still spread
    /// their samples over many cells. The last cell takes samples off the
    /// rectangle.
    struct AngleCells {
        scene: Scene,
        u_edges: Vec<f64>,
        v_edges: Vec<f64>,
    }

    impl AngleCells {
        fn new(scene: Scene, cells_per_axis: usize) -> Self {
            let rectangle = scene.rectangle;
            let (edge_u, edge_v) = (rectangle.edge_u.as_dvec3(), rectangle.edge_v.as_dvec3());
            let lengths = (edge_u.length(), edge_v.length());
            let (axis_u, axis_v) = (edge_u / lengths.0, edge_v / lengths.1);
            let offset = scene.reference.as_dvec3() - rectangle.corner.as_dvec3();
            let foot = (offset.dot(axis_u), offset.dot(axis_v));
            let height = offset.dot(axis_u.cross(axis_v)).abs();
            let outside = |foot: f64, length: f64| (-foot).max(foot - length).max(0.0);
            let scales = (
                height.hypot(outside(foot.1, lengths.1)),
                height.hypot(outside(foot.0, lengths.0)),
            );
            let edges = |foot: f64, length: f64, scale: f64| -> Vec<f64> {
                let (start, end) = ((-foot / scale).atan(), ((length - foot) / scale).atan());
                let mut edges: Vec<f64> = (0..=cells_per_axis)
                    .map(|i| {
                        let angle = start + (end - start) * i as f64 / cells_per_axis as f64;
                        ((foot + scale * angle.tan()) / length).clamp(0.0, 1.0)
                    })
                    .collect();
                (edges[0], edges[cells_per_axis]) = (0.0, 1.0);
                edges
            };
            let u_edges = edges(foot.0, lengths.0, scales.0);
            let v_edges = edges(foot.1, lengths.1, scales.1);
            Self {
                scene,
                u_edges,
                v_edges,
            }
        }

        fn len(&self) -> usize {
            (self.u_edges.len() - 1) * (self.v_edges.len() - 1) + 1
        }

        fn index(&self, point: Vec3A) -> usize {
            let rectangle = self.scene.rectangle;
            let offset = (point - rectangle.corner).as_dvec3();
            let (edge_u, edge_v) = (rectangle.edge_u.as_dvec3(), rectangle.edge_v.as_dvec3());
            let (u, v) = (
                offset.dot(edge_u) / edge_u.length_squared(),
                offset.dot(edge_v) / edge_v.length_squared(),
            );
            // Rounding may put a point a hair off the rectangle.
            let inside = |t: f64| (-1e-4..=1.0 + 1e-4).contains(&t);
            if !(inside(u) && inside(v)) {
                return self.len() - 1;
            }
            let find = |edges: &[f64], t: f64| {
                edges
                    .partition_point(|&edge| edge <= t)
                    .clamp(1, edges.len() - 1)
                    - 1
            };
            find(&self.v_edges, v) * (self.u_edges.len() - 1) + find(&self.u_edges, u)
        }

        fn histogram(&self, points: impl Iterator<Item = Vec3A>) -> Vec<f64> {
            let mut counts = vec![0.0; self.len()];
            for point in points {
                counts[self.index(point)] += 1.0;
            }
            counts
        }

        /// `samples` times the integral over each cell of a density per
        /// steradian, `∫ p_ω dω = ∫ p_ω cos θ / d² dA` (the density per
        /// unit area `p_A = p_ω cos θ / d²` integrated over the cell): the
        /// midpoint rule on 4 × 4 sub-cells, each weighted by its exact
        /// solid angle. Weighting by solid angle rather than by area keeps
        /// the rule accurate however peaked `cos θ / d²` is, and for the
        /// constant `p_ω = 1 / Ω` it is exact.
        fn expected(&self, pdf_per_steradian: impl Fn(Vec3A) -> f64, samples: usize) -> Vec<f64> {
            const STEPS: usize = 4;
            let rectangle = self.scene.rectangle;
            let (corner, edge_u, edge_v) = (
                rectangle.corner.as_dvec3(),
                rectangle.edge_u.as_dvec3(),
                rectangle.edge_v.as_dvec3(),
            );
            let reference = self.scene.reference.as_dvec3();
            let mut expected = Vec::with_capacity(self.len());
            for v in self.v_edges.windows(2) {
                for u in self.u_edges.windows(2) {
                    let (du, dv) = ((u[1] - u[0]) / STEPS as f64, (v[1] - v[0]) / STEPS as f64);
                    let mut integral = 0.0;
                    for i in 0..STEPS {
                        for j in 0..STEPS {
                            let (s, t) = (u[0] + i as f64 * du, v[0] + j as f64 * dv);
                            let sub_corner = corner + s * edge_u + t * edge_v;
                            let centre =
                                (sub_corner + 0.5 * du * edge_u + 0.5 * dv * edge_v).as_vec3a();
                            let solid_angle = parallelogram_solid_angle(
                                reference,
                                sub_corner,
                                du * edge_u,
                                dv * edge_v,
                            );
                            integral += pdf_per_steradian(centre) * solid_angle;
                        }
                    }
                    expected.push(samples as f64 * integral);
                }
            }
            expected.push(0.0);
            expected
        }

        /// The expected counts of a sampler's own pdf.
        fn expected_of(&self, sampler: &SphericalRectangle, samples: usize) -> Vec<f64> {
            self.expected(|point| sampler.pdf(point) as f64, samples)
        }
    }

    fn check_scene(scene: Scene, seed: u64, what: &str) {
        let sampler = scene.sampler();
        let cells = AngleCells::new(scene, 12);
        let mut rng = PixelRng::for_pixel(seed, 11, 0);
        let observed =
            cells.histogram((0..SAMPLES).map(|_| sampler.sample(uniform_2d(&mut rng)).point));
        let expected = cells.expected_of(&sampler, SAMPLES);
        let by = if sampler.samples_by_area() {
            "area"
        } else {
            "solid angle"
        };
        assert_fits(
            &observed,
            &expected,
            &format!("{what}, sampled by {by}: {scene:?}"),
        );
    }

    proptest! {
        #![proptest_config(crate::proptest_config!(SPHERICAL_RECTANGLE_CASES, 11))]

        #[test]
        fn samples_follow_the_pdf(scene in scenes()) {
            let seed = seed_from(&[scene.reference.x, scene.reference.y, scene.rectangle.corner.z, scene.rectangle.edge_u.x]);
            check_scene(scene, seed, "random view");
        }
    }

    #[test]
    fn hard_views_follow_the_pdf() {
        for (index, (what, scene)) in hard_scenes().into_iter().enumerate() {
            check_scene(scene, 200 + index as u64, what);
        }
    }

    /// Samples uniform in solid angle are not uniform in area: tested
    /// against the area pdf `1 / A`, a close view fails.
    #[test]
    fn a_wrong_pdf_is_caught() {
        let scene = Scene::flat(1.0, 1.0, Vec3A::new(0.3, 0.6, 0.5));
        let sampler = scene.sampler();
        let cells = AngleCells::new(scene, 12);
        let mut rng = PixelRng::for_pixel(12, 0, 0);
        let observed =
            cells.histogram((0..SAMPLES).map(|_| sampler.sample(uniform_2d(&mut rng)).point));
        // The area pdf 1 / A per unit area is d² / (A cos θ) per steradian.
        let area_pdf = |point: Vec3A| {
            let to_point = (point - scene.reference).as_dvec3();
            let cos_theta = to_point
                .normalize()
                .dot(scene.rectangle.normal.as_dvec3())
                .abs();
            to_point.length_squared() / (scene.rectangle.area() as f64 * cos_theta)
        };
        let wrong = cells.expected(area_pdf, SAMPLES);
        let result = chi_square_test(&observed, &wrong);
        assert!(
            result.p_value < alpha(),
            "a wrong pdf passed: {}",
            result.describe()
        );
    }

    #[test]
    fn the_pdf_integrates_to_one() {
        let views = hard_scenes()
            .into_iter()
            .chain([("behind", Scene::flat(2.0, 0.5, Vec3A::new(-1.0, 0.2, -0.7)))]);
        for (what, scene) in views {
            let sampler = scene.sampler();
            let integral: f64 = AngleCells::new(scene, 16)
                .expected_of(&sampler, 1)
                .iter()
                .sum();
            assert!((integral - 1.0).abs() < 1e-3, "{what}: {integral}");
        }
    }

    #[test]
    fn solid_angles_match_closed_forms() {
        // A w × h rectangle seen from distance d above its centre:
        // Ω = 4 asin(w h / √((w² + 4d²)(h² + 4d²))).
        for (w, h, d) in [
            (1.0f64, 1.0, 1.0),
            (2.0, 0.5, 0.1),
            (1.0, 1.0, 1e-4),
            (1e-3, 2e-3, 10.0),
            (1.0, 1.0, 1e3),
        ] {
            let scene = Scene::flat(
                w as f32,
                h as f32,
                Vec3A::new(w as f32 / 2.0, h as f32 / 2.0, d as f32),
            );
            let exact =
                4.0 * (w * h / ((w * w + 4.0 * d * d) * (h * h + 4.0 * d * d)).sqrt()).asin();
            let solid_angle = rectangle_solid_angle(scene.reference, &scene.rectangle) as f64;
            assert!(
                (solid_angle / exact - 1.0).abs() < 1e-5,
                "{w} × {h} at {d}: {solid_angle} vs {exact}"
            );
            assert_eq!(scene.sampler().solid_angle(), solid_angle as f32);
        }
        // pbrt-v4's sum of interior angles agrees where it has the digits.
        let scene = Scene::flat(1.0, 2.0, Vec3A::new(-0.3, 0.4, 0.8));
        let local = scene.sampler().view.local;
        let corners = [
            DVec3::new(local.x0, local.y0, local.z0),
            DVec3::new(local.x1, local.y0, local.z0),
            DVec3::new(local.x1, local.y1, local.z0),
            DVec3::new(local.x0, local.y1, local.z0),
        ];
        let normals: Vec<DVec3> = (0..4)
            .map(|i| corners[i].cross(corners[(i + 1) % 4]).normalize())
            .collect();
        let angles: f64 = (0..4)
            .map(|i| angle_between(-normals[i], normals[(i + 1) % 4]))
            .sum();
        let solid_angle = rectangle_solid_angle(scene.reference, &scene.rectangle) as f64;
        assert!((angles - std::f64::consts::TAU - solid_angle).abs() < 1e-6);
        // And so do the tests' own formula and the integral of cos θ / d².
        let reference = scene.reference.as_dvec3();
        let tests_own = parallelogram_solid_angle(reference, DVec3::ZERO, DVec3::X, 2.0 * DVec3::Y);
        let integral = midpoint_2d(
            |x, y| {
                let d = DVec3::new(x, y, 0.0) - reference;
                -d.z / d.length().powi(3)
            },
            (0.0, 1.0),
            (0.0, 2.0),
            400,
        );
        assert!(
            (tests_own - solid_angle).abs() < 1e-6 && (integral - solid_angle).abs() < 1e-4,
            "{tests_own} {integral} {solid_angle}"
        );
    }

    /// One arctangent of a product gives the sum of two angles over the
    /// whole range `[0, 2π)`, including sums just below and just above π
    /// (where `atan2` wraps: a small, far light from below), for vectors of
    /// any length.
    #[test]
    fn sum_of_angles_matches_the_sum_of_two_arctangents() {
        let direction =
            |angle: f64, length: f64| DVec3::new(angle.cos(), angle.sin(), 0.0) * length;
        let eps = 1e-9;
        let half_pi = std::f64::consts::FRAC_PI_2;
        let angles = [
            0.0,
            1e-7,
            0.3,
            half_pi - eps,
            half_pi,
            half_pi + eps,
            2.5,
            3.1,
            std::f64::consts::PI - 1e-5,
        ];
        for &first in &angles {
            for &second in &angles {
                let (a, b) = (direction(0.2, 3.0), direction(0.2 + first, 0.5));
                let (c, d) = (direction(-1.0, 1e-3), direction(-1.0 + second, 7.0));
                let expected = angle_between(a, b) + angle_between(c, d);
                let combined = sum_of_angles(a, b, c, d);
                assert!(
                    (combined - expected).abs() < 1e-14,
                    "{first} + {second}: {combined} against {expected}"
                );
            }
        }
    }

    /// `SphericalRectangle::new`'s precomputed terms against pbrt-v4's own
    /// definitions from unit edge-plane normals `n_i = v_i × v_(i+1)`:
    /// `b0 = n0.z`, `b1 = n2.z`, `1 − b0²`, and the angle offset
    /// `g2 + g3 = ∠(−n2, n3) + ∠(−n3, n0)`, for views from inside the
    /// light's footprint, beside it, and far off, from both sides.
    #[test]
    fn the_precomputed_terms_match_pbrts_definitions() {
        for reference in [
            Vec3A::new(-0.3, 0.4, 0.8),
            Vec3A::new(0.5, 1.0, 0.05),
            Vec3A::new(3.0, -2.0, 1.5),
            Vec3A::new(0.2, 0.3, -0.7),
        ] {
            let sampler = Scene::flat(1.0, 2.0, reference).sampler();
            let local = sampler.view.local;
            let corners = [
                DVec3::new(local.x0, local.y0, local.z0),
                DVec3::new(local.x1, local.y0, local.z0),
                DVec3::new(local.x1, local.y1, local.z0),
                DVec3::new(local.x0, local.y1, local.z0),
            ];
            let n: Vec<DVec3> = (0..4)
                .map(|i| corners[i].cross(corners[(i + 1) % 4]).normalize())
                .collect();
            let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
            assert!(close(sampler.b0, n[0].z), "b0 at {reference:?}");
            assert!(close(sampler.b1, n[2].z), "b1 at {reference:?}");
            assert!(close(sampler.one_minus_b0_squared, 1.0 - n[0].z * n[0].z));
            let offset = angle_between(-n[2], n[3]) + angle_between(-n[3], n[0]);
            assert!(
                close(sampler.angle_offset, offset),
                "offset at {reference:?}"
            );
            assert_eq!(sampler.reference, reference.as_dvec3());
        }
    }

    #[test]
    fn points_in_the_plane_see_nothing_and_both_sides_see_the_same_solid_angle() {
        let rectangle = Scene::flat(1.0, 1.0, Vec3A::ZERO).rectangle;
        for point in [
            Vec3A::new(0.5, 0.5, 0.0),
            Vec3A::new(3.0, -2.0, 0.0),
            Vec3A::ZERO,
        ] {
            assert!(SphericalRectangle::new(point, &rectangle).is_none());
            assert_eq!(rectangle_solid_angle(point, &rectangle), 0.0);
        }
        let (front, behind) = (Vec3A::new(0.5, 0.5, 1.0), Vec3A::new(0.5, 0.5, -1.0));
        let (a, b) = (
            SphericalRectangle::new(front, &rectangle).unwrap(),
            SphericalRectangle::new(behind, &rectangle).unwrap(),
        );
        assert_eq!(a.solid_angle(), b.solid_angle());
        // Degenerate rectangles and points that are not finite.
        let flat = Rectangle {
            corner: Vec3A::ZERO,
            edge_u: Vec3A::X,
            edge_v: Vec3A::ZERO,
            normal: Vec3A::Z,
        };
        assert!(SphericalRectangle::new(front, &flat).is_none());
        assert!(SphericalRectangle::new(Vec3A::new(f32::NAN, 0.0, 1.0), &rectangle).is_none());
        assert!(SphericalRectangle::new(Vec3A::new(0.0, f32::INFINITY, 1.0), &rectangle).is_none());
    }

    #[test]
    fn tiny_lights_fall_back_to_area_sampling_with_its_own_pdf() {
        let scene = hard_scenes()[3].1;
        let sampler = scene.sampler();
        assert!(sampler.samples_by_area());
        let sample = sampler.sample(Vec2::new(0.25, 0.75));
        let to_light = sample.point - scene.reference;
        let cos_light = to_light.normalize().dot(scene.rectangle.normal).abs();
        let area_pdf_per_steradian =
            to_light.length_squared() / (scene.rectangle.area() * cos_light);
        assert!((sample.pdf / area_pdf_per_steradian - 1.0).abs() < 1e-4);
        // ... which is close to one over the solid angle.
        assert!((sample.pdf * sampler.solid_angle() - 1.0).abs() < 1e-3);
        assert!(!hard_scenes()[5].1.sampler().samples_by_area());
    }

    /// A tiny light is sampled by area as long as area sampling's largest
    /// density, `d³ / (A |z₀|)` at its farthest corner, is a finite f32,
    /// and refused beyond. A 10⁻¹⁵ m square 1 km away has a density of
    /// about 10³⁶ per steradian, within f32; a density computed with the
    /// distance on the wrong side of the fraction, 10⁴², would refuse it.
    #[test]
    fn a_tiny_far_light_is_kept_while_its_area_density_is_finite() {
        let tiny = Scene::flat(1e-15, 1e-15, Vec3A::new(0.0, 0.0, 1e3));
        let sampler = SphericalRectangle::new(tiny.reference, &tiny.rectangle)
            .expect("a density of 1e36 is a finite f32");
        assert!(sampler.samples_by_area());
        let sample = sampler.sample(Vec2::new(0.5, 0.5));
        assert!((sample.pdf / 1e36 - 1.0).abs() < 1e-3, "{}", sample.pdf);
        // A thousand times smaller in area: 10³⁹, beyond f32.
        let tinier = Scene::flat(1e-15, 1e-18, Vec3A::new(0.0, 0.0, 1e3));
        assert!(SphericalRectangle::new(tinier.reference, &tinier.rectangle).is_none());
    }

    proptest! {
        #![proptest_config(crate::proptest_config!(512, 13))]

        /// Round trips in f64 through the warp and its inverse, and through
        /// f32 points, whose rounding limits how well a point can give
        /// back its `u` when the reference is close to the plane.
        #[test]
        fn round_trips(scene in scenes(), u in 0.0f32..1.0, v in 0.0f32..1.0) {
            let sampler = scene.sampler();
            // The view's conditioning, computed here rather than by
            // `condition`, which chooses the view: choosing either edge as x
            // keeps it at most 2.
            let local = sampler.view.local;
            let x = local.x0.abs().max(local.x1.abs());
            let condition = 1.0 + x * x / (local.z0 * local.z0 + local.y0 * local.y0);
            prop_assert!(condition <= 2.0 + 1e-12, "condition {condition}");
            let u = Vec2::new(u, v);
            if !sampler.samples_by_area() {
                let (x, y) = sampler.warp(u.x as f64, u.y as f64);
                let (param_u, param_v) = sampler.view.params_from_local(x, y);
                let (u0, u1) = sampler.invert_params(param_u, param_v);
                let error = (u0 - u.x as f64).abs().max((u1 - u.y as f64).abs());
                prop_assert!(error < 1e-6, "{u}: ({u0}, {u1})");
            }
            let sample = sampler.sample(u);
            let back = sampler.invert(sample.point);
            let tolerance = 1e-5 + 16.0 * scene.point_resolution();
            prop_assert!((back - u).abs().max_element() < tolerance, "{u} -> {back}, tolerance {tolerance}");
            // The other way round: a point of the rectangle, its u, and the
            // point that u gives back.
            let (param_u, param_v) = (u.x as f64, u.y as f64);
            let (u0, u1) = sampler.invert_params(param_u, param_v);
            let again = if sampler.samples_by_area() {
                (u0, u1)
            } else {
                let (x, y) = sampler.warp(u0, u1);
                sampler.view.params_from_local(x, y)
            };
            prop_assert!((again.0 - param_u).abs().max((again.1 - param_v).abs()) < 1e-5, "{u} -> ({u0}, {u1}) -> {again:?}");
        }
    }

    #[test]
    fn hard_inputs_stay_finite() {
        let nearly_one = 1.0 - f32::EPSILON / 2.0;
        let extra = [
            (
                "touching",
                Scene::flat(1.0, 1.0, Vec3A::new(0.5, 0.5, 1e-7)),
            ),
            (
                "touching an edge",
                Scene::flat(1.0, 1.0, Vec3A::new(0.0, 0.5, 1e-6)),
            ),
            (
                "in line with an edge",
                Scene::flat(1.0, 1.0, Vec3A::new(-2.0, 0.0, 1e-3)),
            ),
            (
                "far and grazing",
                Scene::flat(1.0, 1.0, Vec3A::new(1e3, 0.5, 1e-2)),
            ),
            (
                "huge and close",
                Scene::flat(1e3, 1e3, Vec3A::new(500.0, 500.0, 1e-3)),
            ),
            (
                "tiny and close",
                Scene::flat(1e-4, 1e-4, Vec3A::new(5e-5, 5e-5, 1e-7)),
            ),
        ];
        for (what, scene) in hard_scenes().into_iter().chain(extra) {
            let sampler = scene.sampler();
            assert!(
                sampler.solid_angle() > 0.0 && sampler.solid_angle() <= TAU,
                "{what}"
            );
            for u in [0.0, 1e-7, 0.5, nearly_one] {
                for v in [0.0, 1e-7, 0.5, nearly_one] {
                    let sample = sampler.sample(Vec2::new(u, v));
                    let where_ = format!("{what}, u = ({u}, {v}): {sample:?}");
                    assert!(
                        sample.point.is_finite() && sample.pdf.is_finite() && sample.pdf > 0.0,
                        "{where_}"
                    );
                    assert!(
                        (0.0..=1.0).contains(&sample.params.x)
                            && (0.0..=1.0).contains(&sample.params.y),
                        "{where_}"
                    );
                    let back = sampler.invert(sample.point);
                    assert!(
                        (0.0..1.0).contains(&back.x) && (0.0..1.0).contains(&back.y),
                        "{where_}: {back}"
                    );
                }
            }
        }
    }
}
