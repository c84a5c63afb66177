//! Mirror reflection, Snell refraction and dielectric Fresnel (chapter 1).
//!
//! All directions are unit vectors pointing *along* the ray, and the normal
//! `n` passed in faces the side the incident ray comes from (`d · n < 0`).
//! Formulas as in pbrt-v4, sections 9.3 ("Specular Reflection and
//! Transmission") and 9.5.

use crate::math::Vec3A;

// ANCHOR: reflect
/// The mirror reflection of the incident direction `d` about the normal `n`.
pub fn reflect(d: Vec3A, n: Vec3A) -> Vec3A {
    d - 2.0 * d.dot(n) * n
}
// ANCHOR_END: reflect

/// `cos² θ_t = 1 − η² sin² θ_i`, in f64 with `sin² θ_i = (1 − c)(1 + c)`,
/// which is exact there for an f32 cosine `c`. So at `η = 1` it is exactly
/// `cos² θ_i` (a grazing ray is never mistaken for total internal
/// reflection by rounding), and `η²` cannot overflow for any positive f32
/// `η`: at `η = 1e30` it is 1e60, and the result is only compared with
/// zero or, when positive, at most 1. (In f32, `η²` overflows above about
/// 1.8e19 and gave `inf − inf = NaN`.)
fn cos2_transmitted(cos_incident: f32, eta: f32) -> f32 {
    let c = cos_incident as f64;
    let sin2_incident = (1.0 - c) * (1.0 + c);
    let eta = eta as f64;
    (1.0 - eta * eta * sin2_incident) as f32
}

// ANCHOR: refract
/// The direction of `d` after crossing into a medium, by Snell's law, where
/// `eta` is the ratio of indices `n_incident / n_transmitted`; `None` on
/// total internal reflection.
pub fn refract(d: Vec3A, n: Vec3A, eta: f32) -> Option<Vec3A> {
    let cos_incident = -d.dot(n);
    // The part of `d` along the surface, of length sin θ_i.
    let tangential = d + cos_incident * n;
    let cos2_transmitted = if cos_incident > 0.5 {
        // Near normal incidence the cosine rounds to 1 while `d` still has
        // a tangential part (at 0.001°), which a huge `eta` turns into
        // total reflection: take sin² θ_i from that part itself.
        (1.0 - (eta as f64).powi(2) * tangential.length_squared() as f64) as f32
    } else {
        cos2_transmitted(cos_incident, eta)
    };
    if cos2_transmitted <= 0.0 {
        return None;
    }
    let cos_transmitted = cos2_transmitted.sqrt();
    // `η (d + cos θ_i n)` has length `η sin θ_i ≤ 1` whenever the ray
    // refracts, so nothing here overflows for a huge `η`.
    Some((eta * tangential - cos_transmitted * n).normalize())
}
// ANCHOR_END: refract

// ANCHOR: fresnel
/// The fraction of unpolarised light reflected at a smooth dielectric
/// interface, for the cosine of the incident angle and `eta` as in
/// [`refract`]; 1 on total internal reflection.
pub fn fresnel_dielectric(cos_incident: f32, eta: f32) -> f32 {
    let cos_i = cos_incident.clamp(0.0, 1.0);
    let cos2_t = cos2_transmitted(cos_i, eta);
    if cos2_t <= 0.0 {
        return 1.0;
    }
    let cos_t = cos2_t.sqrt();
    // With eta = n_i / n_t, multiply the textbook forms through by 1 / n_t.
    // Each ratio lies in [-1, 1] for any positive eta and no term squares
    // eta, so the result is in [0, 1] from eta = 1e-30 to 1e30. The only
    // 0 / 0 (cos_i = cos_t = 0) needs eta = 1 and grazing incidence, where
    // cos2_t is exactly 0 and total reflection was returned above.
    let parallel = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    let perpendicular = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    0.5 * (parallel * parallel + perpendicular * perpendicular)
}
// ANCHOR_END: fresnel

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn incident_at(angle_degrees: f32) -> Vec3A {
        let angle = angle_degrees.to_radians();
        Vec3A::new(angle.sin(), -angle.cos(), 0.0)
    }

    #[test]
    fn reflection_keeps_the_tangential_part() {
        let d = incident_at(30.0);
        let r = reflect(d, Vec3A::Y);
        assert_relative_eq!(r, Vec3A::new(d.x, -d.y, 0.0), epsilon = 1e-6);
    }

    #[test]
    fn index_one_passes_straight_through() {
        for angle in [0.0, 10.0, 45.0, 89.0, 89.999] {
            let d = incident_at(angle);
            let t = refract(d, Vec3A::Y, 1.0).expect("no TIR at eta = 1");
            assert_relative_eq!(t, d, epsilon = 1e-5);
            assert!(fresnel_dielectric(d.dot(-Vec3A::Y), 1.0) < 1e-10);
        }
    }

    #[test]
    fn snell_law_holds() {
        let d = incident_at(40.0);
        let t = refract(d, Vec3A::Y, 1.0 / 1.5).unwrap();
        assert_relative_eq!(t.x * 1.5, d.x, epsilon = 1e-6);
        assert!(t.y < 0.0);
        assert_relative_eq!(t.length(), 1.0, epsilon = 1e-6);
    }

    #[test]
    fn total_internal_reflection_at_the_critical_angle() {
        // Glass to air: eta = 1.5, critical angle asin(1 / 1.5) ≈ 41.81°.
        let critical = (1.0f32 / 1.5).asin().to_degrees();
        let below = incident_at(critical - 0.01);
        let above = incident_at(critical + 0.01);
        let t = refract(below, Vec3A::Y, 1.5).expect("just below critical refracts");
        assert!(t.y < -0.0 && t.y > -0.05, "grazing exit, got {t:?}");
        assert!(refract(above, Vec3A::Y, 1.5).is_none());
        assert_eq!(fresnel_dielectric(-above.y, 1.5), 1.0);
        let just_below = fresnel_dielectric(-below.y, 1.5);
        assert!(just_below > 0.5 && just_below < 1.0, "got {just_below}");
    }

    /// Over thirty decades of the index, from either side, at angles from
    /// normal to grazing: Fresnel stays in [0, 1] and refraction gives a
    /// unit vector or total internal reflection, never a NaN. The index
    /// is what a scene gives; the tracer passes `1 / ior` entering and
    /// `ior` leaving, so both are tested.
    #[test]
    fn extreme_indices_give_finite_answers() {
        let mut ior = 1e-30f32;
        while ior <= 1e30 {
            for eta in [ior, 1.0 / ior] {
                for angle in [0.0, 1e-3, 10.0, 45.0, 80.0, 89.9, 90.0] {
                    let d = incident_at(angle);
                    let f = fresnel_dielectric(-d.y, eta);
                    assert!((0.0..=1.0).contains(&f), "F({angle}°, {eta}) = {f}");
                    if let Some(t) = refract(d, Vec3A::Y, eta) {
                        assert!(t.is_finite(), "refract({angle}°, {eta}) = {t:?}");
                        let length = t.length();
                        assert!(
                            (length - 1.0).abs() < 1e-5,
                            "|refract({angle}°, {eta})| = {length}"
                        );
                        assert!(t.y < 0.0, "refract({angle}°, {eta}) = {t:?}");
                    }
                }
            }
            ior *= 10.0;
        }
        // A huge index still lets light through at exact normal incidence,
        // straight on, and reflects nearly all of it: F = ((n-1)/(n+1))².
        let straight = refract(-Vec3A::Y, Vec3A::Y, 1e30).expect("normal incidence refracts");
        assert_relative_eq!(straight, -Vec3A::Y, epsilon = 1e-6);
        assert_relative_eq!(fresnel_dielectric(1.0, 1e30), 1.0, epsilon = 1e-6);
        assert_relative_eq!(fresnel_dielectric(1.0, 1e-30), 1.0, epsilon = 1e-6);
    }

    #[test]
    fn fresnel_at_normal_incidence() {
        // ((n − 1) / (n + 1))² = 0.04 for n = 1.5, from either side.
        assert_relative_eq!(fresnel_dielectric(1.0, 1.0 / 1.5), 0.04, epsilon = 1e-6);
        assert_relative_eq!(fresnel_dielectric(1.0, 1.5), 0.04, epsilon = 1e-6);
        // Grazing incidence reflects everything.
        assert_relative_eq!(fresnel_dielectric(0.0, 1.0 / 1.5), 1.0, epsilon = 1e-6);
    }
}
