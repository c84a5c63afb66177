//! The pinhole camera (chapter 1), and the lens a scene may give it
//! (chapter 4: [`Lens`], read from `[camera]`; chapter 4's crate turns it
//! into camera rays).
//!
//! The camera is placed with `eye`, `look_at` and `up`, and its vertical
//! field of view sets the image plane's height at unit distance. Film
//! coordinates run from (0, 0) at the top-left corner of the image to
//! (width, height) at the bottom-right, so pixel (x, y) covers
//! `[x, x + 1) × [y, y + 1)`.

use crate::math::{Vec2, Vec3A};
use crate::ray::Ray;

/// A pinhole camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The centre of projection.
    pub eye: Vec3A,
    /// Unit vector from the eye to the image centre.
    pub forward: Vec3A,
    /// Image-plane vector spanning half the image width at unit distance.
    pub half_right: Vec3A,
    /// Image-plane vector spanning half the image height at unit distance.
    pub half_up: Vec3A,
    /// Unit vector along the image's rows, to the right: `half_right`'s
    /// direction, kept so that a lens (chapter 4) need not normalise it
    /// for every camera ray.
    pub right: Vec3A,
    /// Unit vector along the image's columns, upwards.
    pub up: Vec3A,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

impl Camera {
    // ANCHOR: camera_look_at
    /// A camera at `eye` looking at `look_at`, with `up` roughly up,
    /// `vertical_fov_degrees` from the top to the bottom edge of the image.
    /// The caller guarantees `eye != look_at` and `up` not parallel to the
    /// view direction (scene validation checks both).
    pub fn look_at(
        eye: Vec3A,
        look_at: Vec3A,
        up: Vec3A,
        vertical_fov_degrees: f32,
        width: u32,
        height: u32,
    ) -> Self {
        let forward = (look_at - eye).normalize();
        let right = forward.cross(up).normalize();
        let true_up = right.cross(forward);
        let half_height = libm::tanf(vertical_fov_degrees.to_radians() * 0.5);
        let half_width = half_height * width as f32 / height as f32;
        Self {
            eye,
            forward,
            half_right: right * half_width,
            half_up: true_up * half_height,
            right,
            up: true_up,
            width,
            height,
        }
    }
    // ANCHOR_END: camera_look_at

    // ANCHOR: film_to_image_plane
    /// Where the film position `film` (in pixels, see the module
    /// documentation) lies on the image plane, one unit in front of the eye,
    /// as a vector from the eye (so no precision is lost to the eye's own
    /// coordinates far from the origin).
    pub fn film_to_image_plane(&self, film: Vec2) -> Vec3A {
        let ndc_x = 2.0 * film.x / self.width as f32 - 1.0;
        let ndc_y = 1.0 - 2.0 * film.y / self.height as f32;
        self.forward + ndc_x * self.half_right + ndc_y * self.half_up
    }
    // ANCHOR_END: film_to_image_plane

    // ANCHOR: generate_ray
    /// The pinhole ray through the film position `film`: from the eye,
    /// through its point on the image plane.
    pub fn generate_ray(&self, film: Vec2) -> Ray {
        Ray::new(self.eye, self.film_to_image_plane(film).normalize())
    }
    // ANCHOR_END: generate_ray
}

// ANCHOR: lens
/// The shape of a thin lens's aperture (chapter 4): `aperture` in a scene's
/// `[camera]` table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum ApertureShape {
    /// A disk of radius `aperture_radius`.
    #[default]
    Disk,
    /// A square of half-width `aperture_radius`, along the camera's right
    /// and up axes.
    Square,
}

/// A thin lens at the eye (chapter 4): sizes in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThinLens {
    /// The aperture's shape.
    pub aperture: ApertureShape,
    /// The disk's radius, or the square's half-width; zero is a pinhole.
    pub aperture_radius: f32,
    /// Distance from the lens to the plane of focus, along the view axis.
    pub focus_distance: f32,
}

/// The 2005 project's screen-space lens (chapter 4): a rectangle of the
/// image plane, centred on the film position, whose points are the camera
/// rays' origins.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenLens {
    /// The rectangle's side, in pixels of the image plane; zero is a pinhole.
    pub size_pixels: f32,
    /// Distance from the image plane (one unit in front of the eye) to the
    /// focal plane, along the view axis.
    pub focal_distance: f32,
}

/// A camera's lens (chapter 4), as a scene's `[camera]` table gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lens {
    /// A thin lens: `aperture_radius`, `focus_distance`, `aperture`.
    Thin(ThinLens),
    /// The 2005 project's lens: `screen_lens = { size, focal_distance }`.
    Screen(ScreenLens),
}

impl Lens {
    /// True if the lens has no aperture: every ray leaves from one point,
    /// the eye, and the camera is chapter 1's pinhole.
    pub fn is_pinhole(&self) -> bool {
        match self {
            Lens::Thin(thin) => thin.aperture_radius == 0.0,
            Lens::Screen(screen) => screen.size_pixels == 0.0,
        }
    }
}

impl Camera {
    /// The width of one pixel on the image plane, one unit in front of the
    /// eye (pixels are square).
    pub fn pixel_size(&self) -> f32 {
        2.0 * self.half_up.length() / self.height as f32
    }
}
// ANCHOR_END: lens

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn the_image_centre_looks_forward_and_corners_span_the_fov() {
        let camera = Camera::look_at(
            Vec3A::ZERO,
            Vec3A::new(0.0, 0.0, -1.0),
            Vec3A::Y,
            90.0,
            200,
            100,
        );
        let centre = camera.generate_ray(Vec2::new(100.0, 50.0));
        assert_relative_eq!(centre.direction, Vec3A::new(0.0, 0.0, -1.0), epsilon = 1e-6);
        // Top edge, centre column: 45 degrees up.
        let top = camera.generate_ray(Vec2::new(100.0, 0.0));
        assert_relative_eq!(
            top.direction.y,
            std::f32::consts::FRAC_1_SQRT_2,
            epsilon = 1e-6
        );
        // Right edge: aspect 2, so tan = 2.
        let right = camera.generate_ray(Vec2::new(200.0, 50.0)).direction;
        assert_relative_eq!(right.x / -right.z, 2.0, epsilon = 1e-5);
    }

    #[test]
    fn film_positions_map_to_the_image_plane_one_unit_ahead() {
        let camera = Camera::look_at(
            Vec3A::new(1.0, 2.0, 3.0),
            Vec3A::new(1.0, 2.0, 0.0),
            Vec3A::Y,
            90.0,
            200,
            100,
        );
        // Top-left corner: half a height (tan 45° = 1) up, two heights left.
        let corner = camera.film_to_image_plane(Vec2::ZERO);
        assert_relative_eq!(corner, Vec3A::new(-2.0, 1.0, -1.0), epsilon = 1e-6);
        // Every point lies on the plane one unit along the view direction.
        let point = camera.film_to_image_plane(Vec2::new(37.0, 81.5));
        assert_relative_eq!(point.dot(camera.forward), 1.0, epsilon = 1e-6);
    }
}
