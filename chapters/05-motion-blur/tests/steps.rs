//! Step checks of chapter 5, one per page of the book:
//! `cargo test -p motion-blur --test steps shutter_integral` (or
//! `time_schemes`) checks what that page builds, through the functions the
//! tracer calls.

mod shutter_integral {
    use common::math::Vec3A;
    use common::ray::Ray;
    use common::scene::{AnyShape, Moving, Shutter};
    use common::shapes::Sphere;

    #[test]
    fn instants_span_the_shutter_and_a_zero_length_one_is_an_instant() {
        let shutter = Shutter {
            open: 2.0,
            close: 3.0,
        };
        assert_eq!(shutter.time(0.0), 2.0);
        assert_eq!(shutter.time(0.5), 2.5);
        assert!(shutter.time(1.0 - f32::EPSILON / 2.0) <= 3.0);
        let instant = Shutter {
            open: 0.25,
            close: 0.25,
        };
        assert_eq!(instant.time(0.9), 0.25);
    }

    #[test]
    fn a_moving_shape_is_hit_by_the_ray_moved_the_other_way() {
        let moving = Moving {
            shape: AnyShape::Sphere(Sphere::new(Vec3A::ZERO, 0.5)),
            velocity: Vec3A::new(2.0, 0.0, 0.0),
        };
        let ray = Ray {
            origin: Vec3A::new(1.0, 0.0, -5.0),
            direction: Vec3A::Z,
            time: 0.5,
        };
        assert_eq!(moving.ray_at_rest(&ray).origin, Vec3A::new(0.0, 0.0, -5.0));
        let hit = moving
            .intersect(&ray, f32::INFINITY)
            .expect("hit at t = 0.5");
        let (geometry, _) = moving.surface(&ray, hit, false);
        assert!((geometry.point - Vec3A::new(1.0, 0.0, -0.5)).length() < 1e-5);
        let early = Ray { time: 0.0, ..ray };
        assert!(moving.intersect(&early, f32::INFINITY).is_none());
    }
}

mod time_schemes {
    use common::render::{RenderSettings, TimeScheme};
    use common::sampling::SamplerKind;
    use motion_blur::MotionBlur;

    #[test]
    fn the_shared_pattern_is_the_fixed_pattern_sampler_for_time_alone() {
        let settings = RenderSettings::default();
        let shared = MotionBlur {
            time_scheme: TimeScheme::SharedPattern,
            ..MotionBlur::default()
        };
        let overrides = shared.settings(&settings).sampler_overrides;
        assert_eq!(overrides.time, Some(SamplerKind::FixedPattern));
        assert_eq!((overrides.lens, overrides.light), (None, None));
        assert_eq!(MotionBlur::default().settings(&settings), settings);
    }
}
