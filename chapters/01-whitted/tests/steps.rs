//! Step checks for chapter 1: one module per book section that builds
//! something, each run on its own with `cargo test -p whitted --test steps
//! STEP`, where STEP is `sphere`, `plane`, `rectangle`, `triangle`,
//! `camera`, `shading`, `reflection`, `refraction`, `fresnel` or
//! `anti_aliasing`.
//!
//! Each module calls the public function the tracer calls (the shapes'
//! `Shape::intersect` and `surface`, `Camera::generate_ray`,
//! `whitted::phong_brdf`, `common::optics`, `PixelSampler`) and compares it
//! with an answer worked out by hand: a hit distance, an angle, Snell's law,
//! a Fresnel value at normal incidence. So a reader who rewrites one of them
//! learns which one is wrong, before the whole-image reference test.

use approx::assert_relative_eq;
use common::math::{Vec2, Vec3A};
use common::ray::Ray;
use common::shapes::Shape;

/// The hit of `ray` on `shape` (with no distance limit) as the tracer gets
/// it: the distance `t`, then the point and normal from `surface`.
fn hit(shape: &impl Shape, ray: &Ray) -> Option<(f32, Vec3A, Vec3A)> {
    let hit = shape.intersect(ray, f32::INFINITY)?;
    let geometry = shape.surface(ray, hit);
    Some((hit.t, geometry.point, geometry.normal))
}

/// A ray from `origin` along the direction `towards` (normalised here).
fn ray(origin: [f32; 3], towards: [f32; 3]) -> Ray {
    Ray::new(Vec3A::from(origin), Vec3A::from(towards).normalize())
}

/// `a` and `b` agree to `tolerance` in every component.
fn assert_close(a: Vec3A, b: Vec3A, tolerance: f32) {
    assert!((a - b).abs().max_element() <= tolerance, "{a} is not {b}");
}

mod sphere {
    use super::*;
    use common::shapes::Sphere;

    #[test]
    fn a_ray_at_the_centre_hits_the_near_side() {
        // Unit sphere at distance 5: the near side is at t = 4, facing back.
        let sphere = Sphere::new(Vec3A::new(0.0, 0.0, -5.0), 1.0);
        let (t, point, normal) = hit(&sphere, &ray([0.0; 3], [0.0, 0.0, -1.0])).expect("a hit");
        assert_relative_eq!(t, 4.0, max_relative = 1e-6);
        assert_close(point, Vec3A::new(0.0, 0.0, -4.0), 1e-5);
        assert_close(normal, Vec3A::Z, 1e-6);
    }

    #[test]
    fn an_offset_ray_hits_where_pythagoras_says() {
        // Offset 0.6 from the centre line of a unit sphere: the chord's half
        // length is 0.8, so t = 5 - 0.8, and the normal is (0.6, 0, 0.8).
        let sphere = Sphere::new(Vec3A::new(0.0, 0.0, -5.0), 1.0);
        let (t, _, normal) = hit(&sphere, &ray([0.6, 0.0, 0.0], [0.0, 0.0, -1.0])).expect("a hit");
        assert_relative_eq!(t, 4.2, max_relative = 1e-5);
        assert_close(normal, Vec3A::new(0.6, 0.0, 0.8), 1e-5);
    }

    #[test]
    fn misses_behind_and_inside() {
        let sphere = Sphere::new(Vec3A::new(0.0, 0.0, -5.0), 1.0);
        assert!(
            hit(&sphere, &ray([1.01, 0.0, 0.0], [0.0, 0.0, -1.0])).is_none(),
            "passes beside"
        );
        assert!(
            hit(&sphere, &ray([0.0; 3], [0.0, 0.0, 1.0])).is_none(),
            "sphere is behind"
        );
        assert!(
            sphere
                .intersect(&ray([0.0; 3], [0.0, 0.0, -1.0]), 3.9)
                .is_none(),
            "beyond t_max"
        );
        // From inside, the hit is the far side, with the outward normal.
        let (t, _, normal) = hit(&sphere, &ray([0.0, 0.0, -5.0], [1.0, 0.0, 0.0])).expect("a hit");
        assert_relative_eq!(t, 1.0, max_relative = 1e-5);
        assert_close(normal, Vec3A::X, 1e-6);
    }
}

mod plane {
    use super::*;
    use common::shapes::Plane;

    #[test]
    fn hits_at_height_over_cosine() {
        // The floor y = -1 seen from the origin at 60° from the vertical:
        // t = h / cos 60° = 2.
        let floor = Plane::new(Vec3A::new(0.0, -1.0, 0.0), Vec3A::Y);
        let direction = [0.75f32.sqrt(), -0.5, 0.0];
        let (t, point, normal) = hit(&floor, &ray([0.0; 3], direction)).expect("a hit");
        assert_relative_eq!(t, 2.0, max_relative = 1e-5);
        assert_relative_eq!(point.y, -1.0, max_relative = 1e-5);
        assert_close(normal, Vec3A::Y, 1e-6);
        assert!(
            hit(&floor, &ray([0.0; 3], [1.0, 0.0, 0.0])).is_none(),
            "parallel"
        );
        assert!(
            hit(&floor, &ray([0.0; 3], [0.0, 1.0, 0.0])).is_none(),
            "away"
        );
    }
}

mod rectangle {
    use super::*;
    use common::shapes::Rectangle;

    #[test]
    fn hits_inside_and_misses_outside() {
        // A 2 x 1 rectangle in the plane z = -3, corner at (-1, 0, -3).
        let rectangle = Rectangle::new(
            Vec3A::new(-1.0, 0.0, -3.0),
            Vec3A::new(2.0, 0.0, 0.0),
            Vec3A::new(0.0, 1.0, 0.0),
        );
        let (t, point, normal) =
            hit(&rectangle, &ray([0.5, 0.5, 0.0], [0.0, 0.0, -1.0])).expect("a hit");
        assert_relative_eq!(t, 3.0, max_relative = 1e-6);
        assert_close(point, Vec3A::new(0.5, 0.5, -3.0), 1e-5);
        // edge_u × edge_v = x × y = +z.
        assert_close(normal, Vec3A::Z, 1e-6);
        assert!(
            hit(&rectangle, &ray([1.1, 0.5, 0.0], [0.0, 0.0, -1.0])).is_none(),
            "beside edge_u"
        );
        assert!(
            hit(&rectangle, &ray([0.0, 1.1, 0.0], [0.0, 0.0, -1.0])).is_none(),
            "above edge_v"
        );
        assert!(
            hit(&rectangle, &ray([0.0, -0.1, 0.0], [0.0, 0.0, -1.0])).is_none(),
            "below the corner"
        );
    }
}

mod triangle {
    use super::*;
    use common::shapes::Triangle;

    #[test]
    fn hits_inside_and_misses_outside() {
        let triangle = Triangle::new(
            Vec3A::new(0.0, 0.0, -2.0),
            Vec3A::new(1.0, 0.0, -2.0),
            Vec3A::new(0.0, 1.0, -2.0),
        );
        let (t, point, normal) =
            hit(&triangle, &ray([0.25, 0.25, 0.0], [0.0, 0.0, -1.0])).expect("a hit");
        assert_relative_eq!(t, 2.0, max_relative = 1e-6);
        assert_close(point, Vec3A::new(0.25, 0.25, -2.0), 1e-5);
        // (v1 − v0) × (v2 − v0) = x × y = +z.
        assert_close(normal, Vec3A::Z, 1e-6);
        // Just past the hypotenuse x + y = 1.
        assert!(hit(&triangle, &ray([0.51, 0.5, 0.0], [0.0, 0.0, -1.0])).is_none());
        // Just past the other two edges, x = 0 and y = 0.
        assert!(hit(&triangle, &ray([-0.01, 0.5, 0.0], [0.0, 0.0, -1.0])).is_none());
        assert!(hit(&triangle, &ray([0.5, -0.01, 0.0], [0.0, 0.0, -1.0])).is_none());
    }

    #[test]
    fn a_ray_through_a_shared_edge_hits_one_of_the_two_triangles() {
        // Watertightness: two triangles sharing the diagonal of a square; a
        // ray exactly through the diagonal must not slip between them.
        let [a, b, c, d] =
            [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]].map(|[x, y]| Vec3A::new(x, y, -2.0));
        let (lower, upper) = (Triangle::new(a, b, c), Triangle::new(a, c, d));
        for i in 1..16 {
            let s = i as f32 / 16.0;
            let r = ray([s, s, 0.0], [0.0, 0.0, -1.0]);
            assert!(
                hit(&lower, &r).is_some() || hit(&upper, &r).is_some(),
                "a crack at ({s}, {s})"
            );
        }
    }
}

mod camera {
    use super::*;
    use common::camera::Camera;

    fn camera() -> Camera {
        // 90° vertical field of view, 200 x 100 pixels, looking down -z.
        Camera::look_at(
            Vec3A::new(0.0, 1.0, 0.0),
            Vec3A::new(0.0, 1.0, -1.0),
            Vec3A::Y,
            90.0,
            200,
            100,
        )
    }

    #[test]
    fn the_centre_of_the_film_looks_at_the_target() {
        let ray = camera().generate_ray(Vec2::new(100.0, 50.0));
        assert_close(ray.origin, Vec3A::new(0.0, 1.0, 0.0), 0.0);
        assert_close(ray.direction, Vec3A::new(0.0, 0.0, -1.0), 1e-6);
    }

    #[test]
    fn the_edges_span_the_field_of_view() {
        let camera = camera();
        // Top edge: 45° up (half of 90°); the film's y grows downwards.
        let top = camera.generate_ray(Vec2::new(100.0, 0.0)).direction;
        assert_close(top, Vec3A::new(0.0, 1.0, -1.0).normalize(), 1e-6);
        let bottom = camera.generate_ray(Vec2::new(100.0, 100.0)).direction;
        assert_close(bottom, Vec3A::new(0.0, -1.0, -1.0).normalize(), 1e-6);
        // Right edge: tan of the half angle is the aspect ratio 2 times tan 45°.
        let right = camera.generate_ray(Vec2::new(200.0, 50.0)).direction;
        assert_close(right, Vec3A::new(2.0, 0.0, -1.0).normalize(), 1e-6);
        assert!(
            right.length() > 0.999 && right.length() < 1.001,
            "directions are unit"
        );
    }
}

mod shading {
    use super::*;
    use std::f32::consts::PI;
    use whitted::phong_brdf;

    const ALBEDO: Vec3A = Vec3A::new(0.8, 0.5, 0.2);

    #[test]
    fn lambert_is_albedo_over_pi_in_every_direction() {
        let to_light = Vec3A::new(0.6, 0.0, 0.8);
        for to_viewer in [
            Vec3A::Z,
            Vec3A::new(0.0, 0.6, 0.8),
            Vec3A::new(-0.8, 0.0, 0.6),
        ] {
            let f = phong_brdf(ALBEDO, Vec3A::ZERO, 20.0, Vec3A::Z, to_light, to_viewer);
            assert_close(f, ALBEDO / PI, 1e-7);
        }
    }

    #[test]
    fn the_lobe_peaks_at_the_mirror_direction_with_the_normalised_height() {
        // At the mirror direction cos α = 1: f = ρ/π + k_s (n + 2) / (2π).
        let (specular, exponent) = (Vec3A::splat(0.3), 20.0);
        let to_light = Vec3A::new(0.6, 0.0, 0.8);
        let mirror = Vec3A::new(-0.6, 0.0, 0.8);
        let peak = phong_brdf(ALBEDO, specular, exponent, Vec3A::Z, to_light, mirror);
        assert_close(
            peak,
            ALBEDO / PI + specular * (exponent + 2.0) / (2.0 * PI),
            1e-5,
        );
        // 30° off the mirror direction the lobe is cos^n 30° of its peak.
        let off = Vec3A::new(
            -(0.6f32.asin() + PI / 6.0).sin(),
            0.0,
            (0.6f32.asin() + PI / 6.0).cos(),
        );
        let lobe = phong_brdf(Vec3A::ZERO, specular, exponent, Vec3A::Z, to_light, off);
        let expected = 0.3 * (exponent + 2.0) / (2.0 * PI) * (PI / 6.0).cos().powf(exponent);
        assert_relative_eq!(lobe.x, expected, max_relative = 1e-3);
    }

    #[test]
    fn the_brdf_is_reciprocal() {
        let (a, b) = (
            Vec3A::new(0.6, 0.0, 0.8),
            Vec3A::new(-0.5, 0.1, 0.86).normalize(),
        );
        let ab = phong_brdf(ALBEDO, Vec3A::splat(0.4), 8.0, Vec3A::Z, a, b);
        let ba = phong_brdf(ALBEDO, Vec3A::splat(0.4), 8.0, Vec3A::Z, b, a);
        assert_close(ab, ba, 1e-6);
    }
}

mod reflection {
    use super::*;
    use common::optics::reflect;

    #[test]
    fn the_angle_of_reflection_equals_the_angle_of_incidence() {
        let d = Vec3A::new(0.6, -0.8, 0.0);
        assert_close(reflect(d, Vec3A::Y), Vec3A::new(0.6, 0.8, 0.0), 1e-7);
        // Head on, straight back.
        assert_close(reflect(-Vec3A::Z, Vec3A::Z), Vec3A::Z, 0.0);
    }
}

mod refraction {
    use super::*;
    use common::optics::refract;

    #[test]
    fn snells_law_holds() {
        // From air into glass (η = 1 / 1.5) at 45°: sin θ_t = sin 45° / 1.5.
        let eta = 1.0 / 1.5;
        let d = Vec3A::new(1.0, -1.0, 0.0).normalize();
        let t = refract(d, Vec3A::Y, eta).expect("no total internal reflection entering glass");
        assert_relative_eq!(t.length(), 1.0, max_relative = 1e-6);
        assert_relative_eq!(
            t.x,
            std::f32::consts::FRAC_1_SQRT_2 * eta,
            max_relative = 1e-5
        );
        assert!(t.y < 0.0, "the ray goes on into the glass");
        // Head on: straight through.
        assert_close(refract(-Vec3A::Y, Vec3A::Y, eta).unwrap(), -Vec3A::Y, 1e-6);
    }

    #[test]
    fn total_internal_reflection_past_the_critical_angle() {
        // Leaving glass (η = 1.5): the critical angle is asin(1 / 1.5) ≈ 41.8°.
        let at = |degrees: f32| {
            let angle = degrees.to_radians();
            Vec3A::new(angle.sin(), -angle.cos(), 0.0)
        };
        assert!(refract(at(41.0), Vec3A::Y, 1.5).is_some());
        assert!(refract(at(42.5), Vec3A::Y, 1.5).is_none());
    }
}

mod fresnel {
    use super::*;
    use common::optics::fresnel_dielectric;

    #[test]
    fn normal_incidence_grazing_and_total_reflection() {
        // ((n1 − n2) / (n1 + n2))² = (0.5 / 2.5)² = 0.04 for glass, head on.
        assert_relative_eq!(
            fresnel_dielectric(1.0, 1.0 / 1.5),
            0.04,
            max_relative = 1e-5
        );
        assert_relative_eq!(fresnel_dielectric(1.0, 1.5), 0.04, max_relative = 1e-5);
        // At grazing incidence everything is reflected.
        assert_relative_eq!(fresnel_dielectric(0.0, 1.0 / 1.5), 1.0, max_relative = 1e-5);
        // Past the critical angle from inside: total internal reflection.
        assert_eq!(fresnel_dielectric(0.5, 1.5), 1.0);
        // Equal indices: nothing is reflected.
        assert!(fresnel_dielectric(0.7, 1.0).abs() < 1e-7);
    }

    #[test]
    fn brewsters_angle_for_one_polarisation() {
        // At Brewster's angle (tan θ = 1.5) the parallel part vanishes, so
        // the unpolarised value is half the perpendicular one:
        // R_s = ((cos θ_i − n cos θ_t) / (cos θ_i + n cos θ_t))², halved.
        let theta = 1.5f32.atan();
        let (cos_i, sin_t) = (theta.cos(), theta.sin() / 1.5);
        let cos_t = (1.0 - sin_t * sin_t).sqrt();
        let perpendicular = ((cos_i - 1.5 * cos_t) / (cos_i + 1.5 * cos_t)).powi(2);
        assert_relative_eq!(
            fresnel_dielectric(cos_i, 1.0 / 1.5),
            0.5 * perpendicular,
            max_relative = 1e-4
        );
    }
}

mod anti_aliasing {
    use common::sampling::{PixelSampler, SamplerKind};

    /// The 16 film offsets of pixel (x, y) by the stratified 4 x 4 sampler.
    fn stratified_offsets(x: u32, y: u32) -> Vec<(f32, f32)> {
        let mut sampler = PixelSampler::new(SamplerKind::Stratified, 16, 1);
        sampler.start_pixel(x, y);
        (0..16)
            .map(|i| sampler.start_sample(i))
            .map(|f| (f.x, f.y))
            .collect()
    }

    #[test]
    fn one_sample_in_each_of_the_16_strata() {
        for (x, y) in [(0, 0), (7, 3), (1000, 20)] {
            let mut seen = [false; 16];
            for (fx, fy) in stratified_offsets(x, y) {
                assert!(
                    (0.0..1.0).contains(&fx) && (0.0..1.0).contains(&fy),
                    "offset outside the pixel"
                );
                let stratum = (fy * 4.0) as usize * 4 + (fx * 4.0) as usize;
                assert!(
                    !seen[stratum],
                    "two samples in stratum {stratum} of pixel ({x}, {y})"
                );
                seen[stratum] = true;
            }
        }
    }

    #[test]
    fn an_edge_on_a_stratum_boundary_is_measured_exactly() {
        // A vertical edge at x = k/4 covers exactly k/4 of the pixel, and
        // stratified samples find that fraction exactly: k of every 4.
        for k in 1..4 {
            let covered = stratified_offsets(5, 9)
                .iter()
                .filter(|(fx, _)| *fx < k as f32 / 4.0)
                .count();
            assert_eq!(covered, 4 * k, "edge at x = {k}/4");
        }
    }

    #[test]
    fn the_jitter_changes_from_pixel_to_pixel() {
        assert_ne!(stratified_offsets(0, 0), stratified_offsets(1, 0));
        assert_eq!(
            stratified_offsets(3, 4),
            stratified_offsets(3, 4),
            "and is reproducible"
        );
    }
}
