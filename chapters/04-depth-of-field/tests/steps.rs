//! Step checks of chapter 4, one per page of the book:
//! `cargo test -p depth-of-field --test steps thin_lens` (or `screen_lens`,
//! `lens_samples`) checks what that page builds, through the functions the
//! tracer calls.

use approx::assert_relative_eq;
use common::camera::{ApertureShape, Camera, ScreenLens, ThinLens};
use common::math::{Vec2, Vec3A};

fn camera() -> Camera {
    Camera::look_at(
        Vec3A::new(0.0, 0.9, -4.0),
        Vec3A::new(0.3, 0.45, 4.0),
        Vec3A::Y,
        40.0,
        320,
        240,
    )
}

mod thin_lens {
    use super::*;
    use depth_of_field::thin_lens::{circle_of_confusion_pixels, thin_lens_ray};

    #[test]
    fn rays_from_the_whole_aperture_meet_on_the_plane_of_focus() {
        let camera = camera();
        let lens = ThinLens {
            aperture: ApertureShape::Disk,
            aperture_radius: 0.08,
            focus_distance: 4.5,
        };
        let film = Vec2::new(200.5, 100.5);
        let pinhole = camera.generate_ray(film);
        let focus_point = pinhole.at(4.5 / pinhole.direction.dot(camera.forward));
        for u in [
            Vec2::new(0.05, 0.5),
            Vec2::new(0.5, 0.95),
            Vec2::new(0.7, 0.3),
        ] {
            let ray = thin_lens_ray(&camera, &lens, film, u);
            let t = (focus_point - ray.origin).dot(ray.direction);
            assert_relative_eq!(ray.at(t), focus_point, epsilon = 1e-4);
        }
    }

    #[test]
    fn the_circle_of_confusion_follows_the_formula() {
        // A = 0.16 m, z_f = 4.5, z = 2: 0.16 · 2.5 / 9 on the image plane.
        let camera = camera();
        let lens = ThinLens {
            aperture: ApertureShape::Disk,
            aperture_radius: 0.08,
            focus_distance: 4.5,
        };
        let pixel = 2.0 * libm::tanf(20f32.to_radians()) / 240.0;
        assert_relative_eq!(
            circle_of_confusion_pixels(&camera, &lens, 2.0),
            0.16 * 2.5 / 9.0 / pixel,
            max_relative = 1e-5
        );
    }
}

mod screen_lens {
    use super::*;
    use depth_of_field::screen_lens::blur_pixels;
    use depth_of_field::thin_lens::circle_of_confusion_pixels;

    #[test]
    fn its_blur_is_a_thin_lens_blur_with_the_aperture_scaled_by_zf_over_zf_minus_1() {
        let camera = camera();
        let screen = ScreenLens {
            size_pixels: 128.0,
            focal_distance: 2.0,
        };
        let side = 128.0 * camera.pixel_size();
        let thin = ThinLens {
            aperture: ApertureShape::Square,
            aperture_radius: side * 3.0 / (2.0 * 2.0),
            focus_distance: 3.0,
        };
        for depth in [1.5f32, 2.0, 3.0, 4.5, 9.0, 100.0] {
            assert_relative_eq!(
                blur_pixels(&screen, depth),
                circle_of_confusion_pixels(&camera, &thin, depth),
                max_relative = 1e-4,
                epsilon = 1e-4
            );
        }
    }
}

mod lens_samples {
    use common::sampling::{PixelSampler, SamplerKind};
    use depth_of_field::LensSamples;

    #[test]
    fn the_fixed_pattern_puts_one_point_in_each_cell_of_its_grid() {
        let mut sampler = PixelSampler::new(SamplerKind::Independent, 32, 5);
        sampler.start_pixel(3, 4);
        let pattern = LensSamples::Pattern { strata_per_axis: 4 };
        let mut count = [0; 16];
        for index in 0..32 {
            sampler.start_sample(index);
            let u = pattern.lens_point(&mut sampler);
            let cell = (u.y * 4.0) as usize * 4 + (u.x * 4.0) as usize;
            // Sample i takes cell i mod 16.
            assert_eq!(cell, index as usize % 16);
            count[cell] += 1;
        }
        assert_eq!(count, [2; 16]);
    }
}
