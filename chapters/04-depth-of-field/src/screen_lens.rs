//! The 2005 project's screen-space lens (chapter 4).
//!
//! Guoning Chen, *A Practice of Distribution Ray Tracing* (CS551 term
//! project, Oregon State University, 2005), section "Depth of field". Its
//! steps, as this course reads them:
//!
//! 1. The lens is a square of the image plane (one unit in front of the
//!    eye), `size` pixels on a side, centred on the film position: it
//!    moves with the pixel, unlike a real lens.
//! 2. The focal point of a film position is where the pinhole ray through
//!    it meets the focal plane, `focal_distance` beyond the image plane
//!    (the project's "focal plane = -2.0" is that plane in a camera looking
//!    down −z; the distance is 2).
//! 3. The camera rays start at jittered points of the square, on the image
//!    plane, not at the eye, and pass through the focal point.
//!
//! The rays of one film position behave like those of a thin lens of side
//! `s` (the size in image-plane units) placed on the image plane and
//! focused at `focal_distance` from it, so the blur of a point at depth
//! `z` from the eye is `s |z_f − z| / ((z_f − 1) z)` on the image plane,
//! `z_f = 1 + focal_distance`; a thin lens of diameter `A` at the eye gives
//! `A |z_f − z| / (z_f z)` instead. The two differ in three ways: the lens
//! size is in pixels, so the same scene blurs by the same number of pixels
//! at every resolution and its aperture in metres shrinks as the image
//! grows; the blur of the far distance tends to `s / (z_f − 1)`, not
//! `A / z_f`; and nothing between the eye and the image plane is seen.

use common::camera::{Camera, ScreenLens};
use common::math::Vec2;
use common::ray::Ray;

// ANCHOR: screen_lens_ray
/// The camera ray of film position `film` through the point of the screen
/// lens that `u` in `[0, 1)²` maps to.
pub fn screen_lens_ray(camera: &Camera, lens: &ScreenLens, film: Vec2, u: Vec2) -> Ray {
    // The pinhole ray's direction reaches the image plane at unit distance
    // along the view axis, and the focal plane at 1 + focal_distance.
    let focal_point = camera.film_to_image_plane(film) * (1.0 + lens.focal_distance);
    let lens_offset = (u - Vec2::splat(0.5)) * lens.size_pixels;
    let origin = camera.film_to_image_plane(film + lens_offset);
    Ray::new(camera.eye + origin, (focal_point - origin).normalize())
}
// ANCHOR_END: screen_lens_ray

/// The side, in pixels, of the square over which the screen lens spreads a
/// point at depth `depth` (metres from the eye along the view axis).
pub fn blur_pixels(lens: &ScreenLens, depth: f32) -> f32 {
    let focal_depth = 1.0 + lens.focal_distance;
    lens.size_pixels * (focal_depth - depth).abs() / ((focal_depth - 1.0) * depth)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use common::math::Vec3A;

    #[test]
    fn rays_start_on_the_image_plane_around_the_pixel_and_meet_at_the_focal_point() {
        let camera = Camera::look_at(
            Vec3A::new(1.0, 2.0, 3.0),
            Vec3A::new(1.0, 2.0, 0.0),
            Vec3A::Y,
            60.0,
            100,
            80,
        );
        let lens = ScreenLens {
            size_pixels: 16.0,
            focal_distance: 2.0,
        };
        let film = Vec2::new(30.25, 61.5);
        let pinhole = camera.generate_ray(film);
        let focal_point = pinhole.at(3.0 / pinhole.direction.dot(camera.forward));
        for u in [Vec2::ZERO, Vec2::new(0.5, 0.5), Vec2::new(0.9, 0.2)] {
            let ray = screen_lens_ray(&camera, &lens, film, u);
            let offset = ray.origin - camera.eye;
            assert_relative_eq!(offset.dot(camera.forward), 1.0, epsilon = 1e-6);
            let on_film = offset - camera.forward;
            let pixels = Vec2::new(
                on_film.dot(camera.right) - camera.film_to_image_plane(film).dot(camera.right),
                camera.film_to_image_plane(film).dot(camera.up) - on_film.dot(camera.up),
            ) / camera.pixel_size();
            assert_relative_eq!(pixels, (u - Vec2::splat(0.5)) * 16.0, epsilon = 1e-3);
            let t = (focal_point - ray.origin).dot(ray.direction);
            assert_relative_eq!(ray.at(t), focal_point, epsilon = 1e-5);
        }
    }

    #[test]
    fn the_blur_is_the_lens_size_on_the_image_plane_and_zero_on_the_focal_plane() {
        let lens = ScreenLens {
            size_pixels: 128.0,
            focal_distance: 2.0,
        };
        assert_relative_eq!(blur_pixels(&lens, 1.0), 128.0);
        assert_eq!(blur_pixels(&lens, 3.0), 0.0);
        assert_relative_eq!(blur_pixels(&lens, 6.0), 128.0 * 3.0 / 12.0);
    }
}
