//! Chapter 2's light sampler at its edges: which points it samples from,
//! the densities it refuses, and the names its strategies go by.

use clap::ValueEnum;
use common::light::RectangleLight;
use common::math::{Vec2, Vec3A};
use common::shapes::Rectangle;
use soft_shadows::{LightSampler, LightSampling};

/// A unit square light in the plane y = 0, facing down (−y).
fn unit_light() -> RectangleLight {
    let rectangle = Rectangle::new(Vec3A::new(-0.5, 0.0, -0.5), Vec3A::X, Vec3A::Z);
    assert_eq!(rectangle.normal, -Vec3A::Y);
    RectangleLight::new(rectangle, Vec3A::ONE, Vec3A::ONE, 1.0)
}

/// `LightSampler::new` prepares a sampler only for a point in front of
/// the light: below this one, even just below; not above it, not in its
/// plane (on it or beside it), and never for a zero-size light.
#[test]
fn only_points_in_front_of_the_light_are_sampled_from() {
    let light = unit_light();
    for strategy in LightSampling::ALL {
        for in_front in [Vec3A::new(0.2, -1.0, 0.1), Vec3A::new(3.0, -1e-3, 0.0)] {
            assert!(
                LightSampler::new(&light, strategy, in_front).is_some(),
                "{strategy:?} at {in_front:?}"
            );
        }
        for not_in_front in [
            Vec3A::new(0.2, 1.0, 0.1),
            Vec3A::new(0.2, 0.0, 0.1),
            Vec3A::new(3.0, 0.0, 0.0),
        ] {
            assert!(
                LightSampler::new(&light, strategy, not_in_front).is_none(),
                "{strategy:?} at {not_in_front:?}"
            );
        }
        let zero_size = RectangleLight::new(
            Rectangle {
                edge_u: Vec3A::ZERO,
                edge_v: Vec3A::ZERO,
                ..light.rectangle
            },
            Vec3A::ZERO,
            light.normal_intensity,
            0.0,
        );
        assert!(LightSampler::new(&zero_size, strategy, Vec3A::new(0.0, -1.0, 0.0)).is_none());
    }
}

/// A sample is only ever returned with a positive, finite `1 / p_ω`. From
/// 1e20 away, area sampling's `d²` overflows and `1 / p_ω` comes out 0:
/// that sample must be refused, not returned with a zero weight that
/// claims a density of infinity.
#[test]
fn samples_with_a_density_that_does_not_fit_are_refused() {
    let light = unit_light();
    let far = Vec3A::new(0.0, -1e20, 0.0);
    let sampler = LightSampler::new(&light, LightSampling::Area, far).expect("in front");
    for u in [Vec2::splat(0.5), Vec2::new(0.1, 0.9)] {
        assert_eq!(sampler.sample(u), None, "at {u:?}");
    }
    let near = Vec3A::new(0.1, -0.5, 0.2);
    for strategy in LightSampling::ALL {
        let sampler = LightSampler::new(&light, strategy, near).expect("in front");
        let sample = sampler.sample(Vec2::new(0.3, 0.6)).expect("a sample");
        assert!(sample.inverse_pdf > 0.0 && sample.inverse_pdf.is_finite());
    }
}

/// `LightSampling::name` is the name `--light-sampling` accepts.
#[test]
fn strategy_names_are_the_command_line_names() {
    for strategy in LightSampling::ALL {
        let value = strategy
            .to_possible_value()
            .expect("every strategy is a value");
        assert_eq!(strategy.name(), value.get_name());
    }
    assert_eq!(LightSampling::Area.name(), "area");
    assert_eq!(LightSampling::SolidAngle.name(), "solid_angle");
    assert_eq!(LightSampling::Adaptive.name(), "adaptive");
}

/// `nearest_and_farthest_squared` against the smallest and largest squared
/// distance over a fine grid of the light, from points over it, beside
/// it, beyond a corner, on either side of its centre lines and far off.
#[test]
fn nearest_and_farthest_points_match_a_search_over_the_light() {
    let rectangle = Rectangle::new(
        Vec3A::new(-1.0, 2.0, 0.5),
        Vec3A::new(2.0, 0.0, 0.0),
        Vec3A::new(0.0, 0.0, 1.0),
    );
    let light = RectangleLight::new(rectangle, Vec3A::ONE, Vec3A::splat(2.0), 2.0);
    let steps = 200;
    for reference in [
        Vec3A::new(0.0, 0.0, 1.0),
        Vec3A::new(0.3, 1.5, 0.6),
        Vec3A::new(-0.2, -1.0, 1.4),
        Vec3A::new(3.0, 0.0, 1.0),
        Vec3A::new(-4.0, 1.0, -2.0),
        Vec3A::new(0.5, 1.9, 5.0),
        Vec3A::new(40.0, -30.0, 20.0),
    ] {
        let (mut nearest, mut farthest) = (f32::INFINITY, 0.0f32);
        for i in 0..=steps {
            for j in 0..=steps {
                let (u, v) = (i as f32 / steps as f32, j as f32 / steps as f32);
                let point = rectangle.corner + u * rectangle.edge_u + v * rectangle.edge_v;
                let distance_squared = (point - reference).length_squared();
                nearest = nearest.min(distance_squared);
                farthest = farthest.max(distance_squared);
            }
        }
        let (near, far) =
            soft_shadows::light_sampler::nearest_and_farthest_squared(&light, reference);
        // The grid's spacing (0.01 by 0.005) bounds how far its nearest
        // point can be from the true one; the farthest is a corner, on it.
        let spacing = 0.01f32;
        assert!(
            near <= nearest * (1.0 + 1e-5) && near.sqrt() >= nearest.sqrt() - spacing,
            "nearest from {reference:?}: {near} against {nearest}"
        );
        assert!(
            (far / farthest - 1.0).abs() < 1e-5,
            "farthest from {reference:?}: {far} against {farthest}"
        );
    }
}

/// Adaptive sampling takes solid angle close to a light, where area
/// sampling's weight varies much across it, and area far from it.
#[test]
fn adaptive_sampling_takes_solid_angle_near_a_light_and_area_far_from_it() {
    let light = unit_light();
    let adaptive = |reference| {
        LightSampler::new(&light, LightSampling::Adaptive, reference).expect("in front")
    };
    for near in [Vec3A::new(0.0, -0.3, 0.0), Vec3A::new(0.6, -0.05, 0.1)] {
        assert!(
            matches!(adaptive(near), LightSampler::SolidAngle(_)),
            "{near:?}"
        );
    }
    for far in [Vec3A::new(0.0, -3.0, 0.0), Vec3A::new(2.0, -5.0, 1.0)] {
        assert!(
            matches!(adaptive(far), LightSampler::Area { .. }),
            "{far:?}"
        );
    }
}
