//! The thin lens's camera ray (chapter 4).
//!
//! Cook, Porter and Carpenter (1984), "Depth of field", after Potmesil and
//! Chakravarty's thin-lens model (1981); pbrt-v4, section 5.2.3. A thin
//! lens of focal length `f` images the plane at distance `z_f` in front of
//! it sharply onto a film at `z_i` behind it, where
//! `1/z_i + 1/z_f = 1/f`; every ray through a point of the lens that
//! leaves towards one point of the film passes through the same point of
//! that plane of focus. So the camera ray of a film position starts at a
//! point of the aperture and aims at the point where the pinhole ray of
//! the film position meets the plane of focus: the pinhole ray is the ray
//! through the lens's centre, which a thin lens does not bend. The film
//! and `f` then drop out; the camera is given by its field of view (as the
//! pinhole is), the aperture and `focus_distance`.
//!
//! The aperture is a disk of radius `R`, sampled uniformly by the
//! concentric map (`common`'s `warps/disk.rs`), or a square of half-width
//! `R` along the camera's right and up axes.

use common::camera::{ApertureShape, Camera, ThinLens};
use common::math::{Vec2, Vec3A};
use common::ray::Ray;
use common::sampling::warps::square_to_uniform_disk_concentric;

// ANCHOR: aperture_point
/// The point of the aperture that `u` in `[0, 1)²` maps to, uniformly by
/// area, in the lens's own coordinates (metres along right and up).
pub fn aperture_point(lens: &ThinLens, u: Vec2) -> Vec2 {
    let unit = match lens.aperture {
        ApertureShape::Disk => square_to_uniform_disk_concentric(u),
        ApertureShape::Square => 2.0 * u - Vec2::ONE,
    };
    lens.aperture_radius * unit
}
// ANCHOR_END: aperture_point

// ANCHOR: thin_lens_ray
/// The camera ray of film position `film` through the lens point that `u`
/// maps to.
pub fn thin_lens_ray(camera: &Camera, lens: &ThinLens, film: Vec2, u: Vec2) -> Ray {
    // The pinhole ray's direction, one unit along the view axis: scaled
    // by the focus distance it reaches the plane of focus.
    let focus_point = camera.film_to_image_plane(film) * lens.focus_distance;
    let point = aperture_point(lens, u);
    let origin = point.x * camera.right + point.y * camera.up;
    // Both points are relative to the eye, so that the direction is not
    // computed from two large coordinates far from the origin.
    Ray::new(camera.eye + origin, (focus_point - origin).normalize())
}
// ANCHOR_END: thin_lens_ray

// ANCHOR: circle_of_confusion
/// The diameter, in pixels, of the circle of confusion of a point at depth
/// `depth` (metres along the view axis), as seen through `lens` by
/// `camera`: on the image plane at unit distance a lens of diameter
/// `A = 2R` spreads it over `A |depth − z_f| / (depth z_f)`.
pub fn circle_of_confusion_pixels(camera: &Camera, lens: &ThinLens, depth: f32) -> f32 {
    let focus = lens.focus_distance;
    let diameter = 2.0 * lens.aperture_radius;
    diameter * (depth - focus).abs() / (depth * focus) / camera.pixel_size()
}
// ANCHOR_END: circle_of_confusion

/// Where on the lens (in the lens's coordinates) a ray leaves from: its
/// origin's offset from the eye along the camera's right and up axes.
pub fn lens_coordinates(camera: &Camera, origin: Vec3A) -> Vec2 {
    let offset = origin - camera.eye;
    Vec2::new(offset.dot(camera.right), offset.dot(camera.up))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn camera() -> Camera {
        Camera::look_at(
            Vec3A::new(0.0, 1.0, 5.0),
            Vec3A::new(0.0, 1.0, 0.0),
            Vec3A::Y,
            40.0,
            64,
            48,
        )
    }

    fn lens(aperture: ApertureShape) -> ThinLens {
        ThinLens {
            aperture,
            aperture_radius: 0.2,
            focus_distance: 3.0,
        }
    }

    #[test]
    fn every_ray_of_a_film_position_meets_the_pinhole_ray_on_the_plane_of_focus() {
        let camera = camera();
        for aperture in [ApertureShape::Disk, ApertureShape::Square] {
            let lens = lens(aperture);
            let film = Vec2::new(10.3, 40.7);
            let pinhole = camera.generate_ray(film);
            let target = pinhole.at(3.0 / pinhole.direction.dot(camera.forward));
            for u in [
                Vec2::new(0.1, 0.9),
                Vec2::new(0.5, 0.5),
                Vec2::new(0.99, 0.01),
            ] {
                let ray = thin_lens_ray(&camera, &lens, film, u);
                let t = (target - ray.origin).dot(ray.direction);
                assert_relative_eq!(ray.at(t), target, epsilon = 1e-5);
                // The origin lies on the lens, in the plane through the eye.
                assert_relative_eq!(
                    (ray.origin - camera.eye).dot(camera.forward),
                    0.0,
                    epsilon = 1e-6
                );
                let point = lens_coordinates(&camera, ray.origin);
                assert_relative_eq!(point, aperture_point(&lens, u), epsilon = 1e-6);
            }
        }
    }

    #[test]
    fn the_aperture_is_a_disk_or_a_square_of_the_given_size() {
        let disk = lens(ApertureShape::Disk);
        let square = lens(ApertureShape::Square);
        for i in 0..32 {
            for j in 0..32 {
                let u = Vec2::new(i as f32 + 0.5, j as f32 + 0.5) / 32.0;
                assert!(aperture_point(&disk, u).length() <= 0.2 + 1e-6);
                assert!(aperture_point(&square, u).abs().max_element() <= 0.2);
            }
        }
        assert_relative_eq!(aperture_point(&square, Vec2::ZERO), Vec2::splat(-0.2));
        assert_relative_eq!(
            aperture_point(&disk, Vec2::new(1.0, 0.5)),
            Vec2::new(0.2, 0.0)
        );
    }

    #[test]
    fn the_circle_of_confusion_vanishes_at_focus_and_grows_either_side() {
        let camera = camera();
        let lens = lens(ApertureShape::Disk);
        assert_eq!(circle_of_confusion_pixels(&camera, &lens, 3.0), 0.0);
        let near = circle_of_confusion_pixels(&camera, &lens, 2.0);
        let far = circle_of_confusion_pixels(&camera, &lens, 6.0);
        // 0.4 · 1 / 6 = 1/15 on the image plane either way; 48 pixels span
        // 2 tan 20°.
        let expected = 0.4 / 6.0 / (2.0 * libm::tanf(20f32.to_radians()) / 48.0);
        assert_relative_eq!(near, expected, max_relative = 1e-5);
        assert_relative_eq!(far, expected, max_relative = 1e-5);
    }
}
