//! The checks every value of a scene goes through (chapter 1), and the
//! limits they enforce.
//!
//! A number that `f32` holds can still make a derived quantity overflow or
//! underflow: a squared length, an area, a normal, a light's power. The
//! renderer then draws nothing or draws NaN. So positions and lengths are
//! bounded, and every derived quantity the build computes (squared lengths,
//! areas and their inverses, cross products) must be a normal `f32`, or the
//! table is refused with a message saying which quantity and why. The book's
//! appendix "Scene format and units" lists the limits.

use super::messages::{number, quoted, suggest};
use super::values::{Color, Vector};
use crate::math::Vec3A;
use std::collections::HashMap;

/// A problem found in one table; the caller adds the file and place.
pub type Check<T> = Result<T, String>;

/// The largest coordinate or length accepted, in metres. The triangle test
/// multiplies three coordinate differences together (up to `(2 × 10¹²)³ × 3
/// ≈ 2.4 × 10³⁷`), and every other test at most two, so nothing derived from
/// accepted positions overflows `f32` (3.4 × 10³⁸).
pub const MAX_COORDINATE: f32 = 1e12;
/// The range of indices of refraction accepted. Real materials lie between
/// 1 and about 4 (and their inverses, seen from inside); beyond these bounds
/// Fresnel's `(1 / ior)²` loses all precision long before it overflows.
pub const IOR_RANGE: (f32, f32) = (1e-3, 1e3);
/// The largest texture frequency accepted, in repetitions per unit of
/// texture coordinate: beyond it a texel is far smaller than `f32`'s
/// spacing of texture coordinates a few units from the origin.
pub const MAX_TEXTURE_FREQUENCY: f32 = 1e6;
/// The narrowest vertical field of view accepted, in degrees.
pub const MIN_FOV_DEGREES: f32 = 1e-3;

/// `value` itself, if it is finite.
pub fn finite(name: &str, value: f32) -> Check<f32> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("`{name}` must be a finite number, got {value}"))
    }
}

/// `value` itself, if it is finite and above zero.
pub fn positive(name: &str, value: f32) -> Check<f32> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(format!("`{name}` must be positive, got {}", number(value)))
    }
}

/// A length: positive, at most [`MAX_COORDINATE`], and with a normal
/// (not underflowing) square.
pub fn length(name: &str, value: f32) -> Check<f32> {
    positive(name, value)?;
    if value > MAX_COORDINATE {
        return Err(format!(
            "`{name}` = {value:e} is larger than {MAX_COORDINATE:e} m, the largest length \
             accepted (larger ones overflow f32 inside the intersection tests)"
        ));
    }
    if !(value * value).is_normal() {
        return Err(format!(
            "`{name}` = {value:e} is too small: its square underflows f32"
        ));
    }
    Ok(value)
}

/// A position: finite components of magnitude at most [`MAX_COORDINATE`].
pub fn point(name: &str, vector: Vector) -> Check<Vec3A> {
    for component in vector.0 {
        finite(name, component)?;
        if component.abs() > MAX_COORDINATE {
            return Err(format!(
                "`{name}` has a component {component:e}, beyond ±{MAX_COORDINATE:e} m, the \
                 largest coordinate accepted (larger ones overflow f32 inside the \
                 intersection tests)"
            ));
        }
    }
    Ok(Vec3A::from_array(vector.0))
}

/// A direction: a bounded, non-zero vector whose squared length is a
/// normal `f32`, so that normalising it is exact to rounding.
pub fn direction(name: &str, vector: Vector) -> Check<Vec3A> {
    let v = point(name, vector)?;
    if v == Vec3A::ZERO {
        return Err(format!(
            "`{name}` must be a non-zero vector, got {:?}",
            vector.0
        ));
    }
    if !v.length_squared().is_normal() {
        return Err(format!(
            "`{name}` is too short to give a direction: its squared length underflows f32, \
             got {:?}",
            vector.0
        ));
    }
    Ok(v)
}

/// Why a rectangle or triangle of `area` m² (a rectangle's area, or twice
/// a triangle's, computed in `f64`) cannot be built, if it cannot. Its
/// normal is the cross product of its edges, normalised, whose squared
/// length is `area²`: that square must be a normal `f32`, so `area` lies
/// in [2⁻⁶³, 2⁶⁴) ≈ [1.1 × 10⁻¹⁹, 1.8 × 10¹⁹) m², a square's sides or a
/// right triangle's legs below 2³² ≈ 4.3 × 10⁹ m. `squared` is the square
/// as the build computes it, in `f32`, which must be normal too.
fn area_out_of_range(shape: &str, what: &str, area: f64, squared: f32) -> Option<String> {
    let square = area * area;
    let (largest, smallest) = (f64::from(f32::MAX), f64::from(f32::MIN_POSITIVE));
    let too_large = square > largest || (squared.is_infinite() && area >= 1.0);
    if too_large {
        return Some(format!(
            "the {shape} is too large: {what}, {area:.3e} m², squared is {square:.3e}, beyond \
             {largest:.3e}, the largest 32-bit float (its normal is computed from that \
             square); {what} must be below {:.3e} m²: make it smaller",
            largest.sqrt()
        ));
    }
    if square < smallest || !squared.is_normal() {
        return Some(format!(
            "the {shape} is too small: {what}, {area:.3e} m², squared is {square:.3e}, below \
             {smallest:.3e}, the smallest normal 32-bit float (its normal is computed from \
             that square); {what} must be at least {:.3e} m²: make it larger",
            smallest.sqrt()
        ));
    }
    None
}

/// Two perpendicular edges of a rectangle: their unit normal and the area,
/// whose square must be a normal `f32` ([`area_out_of_range`]).
pub fn rectangle_edges(edge_u: Vector, edge_v: Vector) -> Check<(Vec3A, Vec3A, Vec3A, f32)> {
    let (u, v) = (direction("edge_u", edge_u)?, direction("edge_v", edge_v)?);
    let (axis_u, axis_v) = (u.normalize(), v.normalize());
    if axis_u.dot(axis_v).abs() > 1e-4 {
        return Err("`edge_u` and `edge_v` must be perpendicular".into());
    }
    // From unit edges, so that tiny edges still give a unit normal.
    let normal = axis_u.cross(axis_v).normalize();
    let wide = |v: Vec3A| glam::DVec3::from(v.to_array().map(f64::from));
    let wide_area = wide(u).length() * wide(v).length();
    let squared = u.cross(v).length_squared();
    if let Some(message) = area_out_of_range("rectangle", "its area", wide_area, squared) {
        return Err(message);
    }
    Ok((u, v, normal, u.length() * v.length()))
}

/// The three vertices of a triangle that is not degenerate: the squared
/// length of its edges' cross product must be a normal `f32`
/// ([`area_out_of_range`]).
pub fn triangle(vertices: [Vector; 3]) -> Check<[Vec3A; 3]> {
    let [v0, v1, v2] = vertices.map(|v| point("vertices", v));
    let (v0, v1, v2) = (v0?, v1?, v2?);
    let squared = (v1 - v0).cross(v2 - v0).length_squared();
    // In f64, so that a tiny triangle is not mistaken for a degenerate one.
    let wide = |v: Vec3A| glam::DVec3::from(v.to_array().map(f64::from));
    let cross = (wide(v1) - wide(v0)).cross(wide(v2) - wide(v0));
    if cross == glam::DVec3::ZERO {
        return Err(
            "the `vertices` of a triangle must not be collinear (as 32-bit floats, which scene \
             numbers are)"
                .into(),
        );
    }
    match area_out_of_range("triangle", "twice its area", cross.length(), squared) {
        Some(message) => Err(message),
        None => Ok([v0, v1, v2]),
    }
}

/// A non-negative colour, black if absent.
pub fn color(name: &str, value: Option<Color>) -> Check<Vec3A> {
    let Some(Color(rgb)) = value else {
        return Ok(Vec3A::ZERO);
    };
    for channel in rgb {
        finite(name, channel)?;
        if channel < 0.0 {
            return Err(format!("`{name}` must not be negative, got {rgb:?}"));
        }
    }
    Ok(Vec3A::from_array(rgb))
}

/// A light's strength, whose power (`scale` times it: 4π for a point
/// light, π times the area for a rectangle) must stay finite.
pub fn light_strength(name: &str, value: Color, scale: f32) -> Check<Vec3A> {
    let rgb = color(name, Some(value))?;
    if !(rgb * scale).is_finite() {
        return Err(format!(
            "`{name}` {:?} is too large: the light's power overflows f32",
            rgb.to_array()
        ));
    }
    Ok(rgb)
}

/// A colour in [0, 1], black if absent.
pub fn reflectance(name: &str, value: Option<Color>) -> Check<Vec3A> {
    let rgb = color(name, value)?;
    if rgb.max_element() > 1.0 {
        return Err(format!(
            "`{name}` is a reflectance and must lie in [0, 1], got {:?}",
            rgb.to_array()
        ));
    }
    Ok(rgb)
}

/// An index of refraction within [`IOR_RANGE`].
pub fn ior(value: f32) -> Check<f32> {
    let value = positive("ior", value)?;
    let (low, high) = IOR_RANGE;
    if !(low..=high).contains(&value) {
        return Err(format!(
            "`ior` must lie in [{low}, {high}], got {value:e} (real materials lie between 1 \
             and about 4)"
        ));
    }
    Ok(value)
}

/// A texture frequency, at most [`MAX_TEXTURE_FREQUENCY`].
pub fn frequency(value: Option<f32>) -> Check<f32> {
    let value = positive("frequency", value.unwrap_or(1.0))?;
    if value > MAX_TEXTURE_FREQUENCY || !(1.0 / value).is_finite() {
        return Err(format!(
            "`frequency` must lie in (0, {MAX_TEXTURE_FREQUENCY:e}] repetitions per unit, got \
             {value:e}"
        ));
    }
    Ok(value)
}

/// The id of `name` among `names`, or a message naming the nearest ones.
pub fn lookup<T: Copy>(kind: &str, names: &HashMap<&str, T>, name: &str) -> Check<T> {
    names.get(name).copied().ok_or_else(|| {
        let mut known: Vec<&str> = names.keys().copied().collect();
        known.sort_unstable();
        if known.is_empty() {
            format!(
                "unknown {kind} {}: the scene defines no {kind}s",
                quoted(name)
            )
        } else {
            format!("unknown {kind} {}; {}", quoted(name), suggest(name, &known))
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_quantities_that_leave_f32_are_refused() {
        let huge = Vector([3e19, 0.0, 0.0]);
        assert!(point("corner", huge).unwrap_err().contains("3e19"));
        assert!(point("p", Vector([-3.4e38, 0.0, 0.0])).is_err());
        assert!(
            length("radius", 2e19)
                .unwrap_err()
                .contains("largest length")
        );
        assert!(length("radius", 1e-20).unwrap_err().contains("underflows"));
        assert_eq!(length("radius", 1e-3), Ok(1e-3));
        let tiny = direction("normal", Vector([1e-25, 0.0, 0.0])).unwrap_err();
        assert!(tiny.contains("underflows"), "{tiny}");
        let edges = rectangle_edges(Vector([1e-15, 0.0, 0.0]), Vector([0.0, 1e-15, 0.0]));
        assert!(edges.unwrap_err().contains("area"));
        assert!(rectangle_edges(Vector([1.5e12, 0.0, 0.0]), Vector([0.0, 1.0, 0.0])).is_err());
        let small = triangle([[0.0; 3], [1e-20, 0.0, 0.0], [0.0, 1e-20, 0.0]].map(Vector));
        assert!(small.unwrap_err().contains("too small"));
        let power = light_strength("intensity", Color([3e38; 3]), 4.0 * std::f32::consts::PI);
        assert!(power.unwrap_err().contains("power overflows"));
        assert!(ior(2e19).unwrap_err().contains("[0.001, 1000]"));
        assert!(ior(5e-20).is_err());
        assert!(frequency(Some(1e37)).is_err());
        assert_eq!(frequency(None), Ok(1.0));
    }

    /// The size limits the appendix's table states: a square's sides, and a
    /// right triangle's legs, below 2³² ≈ 4.3e9 m; a rectangle's area, and
    /// twice a triangle's, at least 2⁻⁶³ ≈ 1.1e-19 m², and so is each of a
    /// rectangle's edges.
    #[test]
    fn size_limits_are_the_documented_ones() {
        let rectangle =
            |a: f32, b: f32| rectangle_edges(Vector([a, 0.0, 0.0]), Vector([0.0, b, 0.0]));
        let triangle_of =
            |a: f32, b: f32| triangle([[0.0; 3], [a, 0.0, 0.0], [0.0, b, 0.0]].map(Vector));
        assert!(rectangle(4.29e9, 4.29e9).is_ok());
        assert!(triangle_of(4.29e9, 4.29e9).is_ok());
        assert!(rectangle(1.1e-19, 1.0).is_ok() && triangle_of(1.1e-19, 1.0).is_ok());
        for side in [2f32.powi(32), 4.3e9] {
            let large = rectangle(side, side).unwrap_err();
            assert!(large.contains("the rectangle is too large"), "{large}");
            assert!(triangle_of(side, side).unwrap_err().contains("too large"));
        }
        // Each edge's own square must be normal too: `direction`'s check.
        assert!(
            rectangle(1e-19, 1.0)
                .unwrap_err()
                .contains("`edge_u` is too short")
        );
        let small = rectangle(1e-10, 1e-10).unwrap_err();
        assert!(small.contains("the rectangle is too small"), "{small}");
        assert!(triangle_of(1e-10, 1e-10).unwrap_err().contains("too small"));
    }

    /// A shape too large says so, with the value that overflows, not that
    /// it underflows or that a value that fits does not.
    #[test]
    fn a_shape_too_large_names_the_square_that_overflows() {
        let rectangle = rectangle_edges(Vector([1e10, 0.0, 0.0]), Vector([0.0, 1e10, 0.0]));
        let message = rectangle.unwrap_err();
        assert!(
            message.starts_with(
                "the rectangle is too large: its area, 1.000e20 m², squared is 1.000e40"
            ) && message.contains("below 1.845e19 m²: make it smaller"),
            "{message}"
        );
        let triangle = triangle([[0.0; 3], [1e10, 0.0, 0.0], [0.0, 1e10, 0.0]].map(Vector));
        let message = triangle.unwrap_err();
        assert!(
            message.starts_with(
                "the triangle is too large: twice its area, 1.000e20 m², squared is 1.000e40"
            ) && message.contains("make it smaller")
                && !message.contains("inf")
                && !message.contains("underflow"),
            "{message}"
        );
        let tiny = rectangle_edges(Vector([1e-15, 0.0, 0.0]), Vector([0.0, 1e-15, 0.0]));
        let message = tiny.unwrap_err();
        assert!(
            message.starts_with(
                "the rectangle is too small: its area, 1.000e-30 m², squared is 1.000e-60"
            ) && message.contains("at least 1.084e-19 m²: make it larger"),
            "{message}"
        );
    }
}
