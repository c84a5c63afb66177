//! Chapter 1's material terms, each in a render whose every pixel has a
//! closed-form value: the opaque Fresnel coat, tinted glass, the ambient
//! term. Each test fails for the learner's slip named in it.

use common::math::Vec3A;
use common::optics::fresnel_dielectric;
use common::render::Progress;
use common::scene::Scene;
use std::path::Path;

/// A plane `y = 0` of `material`, seen at 60° from the normal through a
/// 0.01° field of view (so every ray meets it at 60° to within 0.005°),
/// under a uniform background `0.5`; no lights. Returns every pixel.
fn plane_at_sixty_degrees(material: &str) -> Vec<Vec3A> {
    let (sin, cos) = 60f32.to_radians().sin_cos();
    let text = format!(
        "background = 0.5\n[render]\nwidth = 4\nheight = 4\nspp = 1\nmax_depth = 2\n\
         [camera]\neye = [0, {cos}, {}]\nlook_at = [0, 0, 0]\nfov = 0.01\n\
         [materials.m]\n{material}\n\
         [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"m\"\n",
        -sin
    );
    let scene = Scene::parse(&text, Path::new("inline.toml")).unwrap_or_else(|e| panic!("{e}"));
    whitted::render(&scene, &scene.settings, Progress::Quiet)
        .film
        .pixels
}

fn assert_all_near(pixels: &[Vec3A], expected: Vec3A, what: &str) {
    for pixel in pixels {
        assert!(
            (*pixel - expected).abs().max_element() <= 2e-3 * expected.max_element(),
            "{what}: {pixel:?}, expected {expected:?}"
        );
    }
}

/// An opaque material with a Fresnel coat (`fresnel = true`, no
/// transmission) reflects `F(60°)` of the background, for light going
/// from air into the coat (`η = 1 / ior`). With `η = ior` the ray would be
/// "inside" glass beyond the critical angle (41.8°) and reflect all of it.
#[test]
fn an_opaque_fresnel_coat_reflects_from_the_outside() {
    let pixels = plane_at_sixty_degrees("albedo = 0\nfresnel = true\nior = 1.5");
    let reflectance = fresnel_dielectric(0.5, 1.0 / 1.5);
    assert!(
        (0.05..0.15).contains(&reflectance),
        "F(60°) = {reflectance}"
    );
    assert_all_near(&pixels, Vec3A::splat(0.5 * reflectance), "Fresnel coat");
}

/// Tinted glass transmits `(1 − F) T` per channel and reflects `F`; the
/// background is the same above and below the plane, so each channel is
/// `0.5 (F + (1 − F) T)`. A tint of 1 would hide `(1 − F) / T`.
#[test]
fn tinted_glass_transmits_one_minus_fresnel_times_the_tint() {
    let pixels = plane_at_sixty_degrees(
        "albedo = 0\nfresnel = true\nior = 1.5\ntransmission = [0.2, 0.5, 1.0]",
    );
    let f = fresnel_dielectric(0.5, 1.0 / 1.5);
    let tint = Vec3A::new(0.2, 0.5, 1.0);
    let expected = 0.5 * (Vec3A::splat(f) + (1.0 - f) * tint);
    assert_all_near(&pixels, expected, "tinted glass");
}

/// Whitted's ambient term adds its radiance at every hit: a black surface
/// with ambient `a` and no lights shows exactly `a`.
#[test]
fn the_ambient_term_is_added() {
    let pixels = plane_at_sixty_degrees("albedo = 0\nambient = [0.1, 0.2, 0.3]");
    for pixel in &pixels {
        assert_eq!(*pixel, Vec3A::new(0.1, 0.2, 0.3));
    }
}
