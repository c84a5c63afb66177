//! Step checks for chapter 2: the light estimator, run on its own with
//! `cargo test -p soft-shadows --test steps light_estimator`.
//!
//! The step chapter 2 adds is `LightSampler`: a point on the rectangle
//! light and `1 / p_ω`, from which the tracer forms the estimate
//! `f_r L cos θ / p_ω`. Here the tracer's own `LightSampler::new` and
//! `sample` are fed a midpoint grid of `u ∈ [0, 1)²` (deterministic; its
//! error is far below the tolerance for these smooth integrands), and the
//! mean of `L cos θ / p_ω`, the irradiance, is compared with the view-factor
//! closed form of a rectangle parallel to the receiving surface, for both
//! strategies. The statistical version over random lights is
//! `tests/checks/irradiance.rs`; this one is the first thing to run after
//! rewriting the sampler.

use approx::assert_relative_eq;
use common::light::RectangleLight;
use common::math::{Vec2, Vec3A};
use common::shapes::Rectangle;
use soft_shadows::{LightSampler, LightSampling};

/// Points per side of the midpoint grid.
const GRID: u32 = 256;

/// A light of radiance `radiance` on the rectangle `x ∈ [x0, x0 + width]`,
/// `z ∈ [z0, z0 + depth]` of the plane y = `height`, facing down.
fn ceiling_light(
    x0: f32,
    z0: f32,
    width: f32,
    depth: f32,
    height: f32,
    radiance: f32,
) -> RectangleLight {
    // edge_u × edge_v = x × z = −y: the light faces down, towards y = 0.
    let rectangle = Rectangle::new(
        Vec3A::new(x0, height, z0),
        Vec3A::new(width, 0.0, 0.0),
        Vec3A::new(0.0, 0.0, depth),
    );
    let area = rectangle.area();
    RectangleLight::new(
        rectangle,
        Vec3A::splat(radiance),
        Vec3A::splat(radiance * area),
        area,
    )
}

/// The irradiance at the origin (normal +y) estimated with the tracer's
/// sampler: the mean over the grid of `L cos θ / p_ω`, zero where a
/// sample contributes nothing.
fn estimated_irradiance(light: &RectangleLight, strategy: LightSampling) -> f64 {
    let sampler =
        LightSampler::new(light, strategy, Vec3A::ZERO).expect("the origin is under the light");
    let mut sum = 0.0;
    for j in 0..GRID {
        for i in 0..GRID {
            let u = Vec2::new(
                (i as f32 + 0.5) / GRID as f32,
                (j as f32 + 0.5) / GRID as f32,
            );
            if let Some(sample) = sampler.sample(u) {
                let cos_theta = sample.point.normalize().y;
                sum += (light.radiance.x * cos_theta * sample.inverse_pdf) as f64;
            }
        }
    }
    sum / (GRID * GRID) as f64
}

/// Irradiance at a point under one corner of an `a × b` rectangle of unit
/// radiance at height `h`, parallel to the surface: `π` times the view
/// factor (Howell's catalogue, configuration B-3),
/// `E = ½ [X/√(1+X²) atan(Y/√(1+X²)) + Y/√(1+Y²) atan(X/√(1+Y²))]`,
/// `X = a/h`, `Y = b/h`.
fn corner_irradiance(a: f64, b: f64, h: f64) -> f64 {
    let (x, y) = (a / h, b / h);
    let (root_x, root_y) = ((1.0 + x * x).sqrt(), (1.0 + y * y).sqrt());
    0.5 * (x / root_x * (y / root_x).atan() + y / root_y * (x / root_y).atan())
}

mod light_estimator {
    use super::*;

    #[test]
    fn under_the_corner_of_a_rectangle() {
        // Point under the corner of a 1 x 2 light, 0.5 m up, radiance 3.
        let light = ceiling_light(0.0, 0.0, 1.0, 2.0, 0.5, 3.0);
        let exact = 3.0 * corner_irradiance(1.0, 2.0, 0.5);
        for strategy in LightSampling::ALL {
            let estimate = estimated_irradiance(&light, strategy);
            assert_relative_eq!(estimate, exact, max_relative = 2e-3);
        }
    }

    #[test]
    fn under_the_centre_of_a_square() {
        // Four corners' worth: a 2 x 2 light centred 1 m above the point.
        let light = ceiling_light(-1.0, -1.0, 2.0, 2.0, 1.0, 1.0);
        let exact = 4.0 * corner_irradiance(1.0, 1.0, 1.0);
        for strategy in LightSampling::ALL {
            let estimate = estimated_irradiance(&light, strategy);
            assert_relative_eq!(estimate, exact, max_relative = 2e-3);
        }
    }

    #[test]
    fn the_infinite_light_limit_is_pi_times_the_radiance() {
        // A light far wider than its height covers the whole hemisphere:
        // E → π L. At half width 100 h the corner formula gives π L (1 - 1/100)
        // to first order; both must be close to it.
        let light = ceiling_light(-100.0, -100.0, 200.0, 200.0, 1.0, 1.0);
        let exact = 4.0 * corner_irradiance(100.0, 100.0, 1.0);
        assert_relative_eq!(exact, std::f64::consts::PI, max_relative = 2e-2);
        let estimate = estimated_irradiance(&light, LightSampling::SolidAngle);
        assert_relative_eq!(estimate, exact, max_relative = 2e-3);
    }

    #[test]
    fn nothing_from_behind_the_light() {
        // The light faces down; a point above it receives nothing.
        let light = ceiling_light(-1.0, -1.0, 2.0, 2.0, -1.0, 1.0);
        for strategy in LightSampling::ALL {
            assert!(LightSampler::new(&light, strategy, Vec3A::ZERO).is_none());
        }
    }
}
