//! The instants of the camera samples: uniform over the shutter
//! (chi-square, Šidák-corrected α = 0.01 over the cases, fixed seeds) and
//! stratified, one instant per slice of the shutter in every pixel, for
//! each scheme; the shared pattern's instants are the same in every pixel,
//! the decorrelated ones are not; `time_samples` N gives N distinct
//! instants, one per slice of N. Measured by breaking the code: instants
//! `u (0.9 + 0.1 u)`, 10% too early at the end of the shutter, fail the
//! chi-square test (independent sampler: χ² = 59.8 on 31 degrees of
//! freedom, p = 0.0014 < 0.0025) and the one-per-slice test.

use crate::support::scene_file;
use common::math::Vec2;
use common::render::{RayCounts, RenderSettings};
use common::sampling::{PixelSampler, SamplerKind};
use common::stats::{chi_square_test, sidak_alpha};
use motion_blur::{MotionBlur, TimeScheme};
use whitted::{RayTreeLimits, TraceContext, Tracer};

/// The instants chapter 5 gives the `spp` camera samples of pixel `(x, y)`.
fn instants(tracer: &MotionBlur, settings: &RenderSettings, x: u32, y: u32) -> Vec<f32> {
    let (scene, _) = scene_file("motion-seed.toml");
    let settings = tracer.settings(settings);
    let camera = scene.camera(settings.width, settings.height);
    let mut sampler = PixelSampler::with_overrides(
        settings.sampler,
        settings.sampler_overrides,
        settings.spp,
        settings.seed,
    );
    let mut rays = RayCounts::default();
    sampler.start_pixel(x, y);
    (0..settings.spp)
        .map(|index| {
            let film = sampler.start_sample(index);
            let mut context = TraceContext::new(
                &scene,
                RayTreeLimits::new(settings.max_depth),
                &mut sampler,
                &mut rays,
            );
            let film = Vec2::new(x as f32, y as f32) + film;
            tracer.camera_ray(&camera, film, &mut context).time
        })
        .collect()
}

fn tracer(scheme: TimeScheme, time_samples: Option<u32>) -> MotionBlur {
    MotionBlur {
        time_scheme: scheme,
        time_samples,
        ..MotionBlur::default()
    }
}

const CASES: [(SamplerKind, TimeScheme); 4] = [
    (SamplerKind::Stratified, TimeScheme::Decorrelated),
    (SamplerKind::Sobol, TimeScheme::Decorrelated),
    (SamplerKind::Independent, TimeScheme::Decorrelated),
    (SamplerKind::Stratified, TimeScheme::SharedPattern),
];

// ANCHOR: time_chi_square
#[test]
fn instants_are_uniform_over_the_shutter() {
    let alpha = sidak_alpha(0.01, CASES.len() as u32);
    let cells = 32;
    for (sampler, scheme) in CASES {
        let settings = RenderSettings {
            sampler,
            spp: 16,
            seed: 5,
            ..RenderSettings::default()
        };
        let mut observed = vec![0.0; cells];
        let mut count = 0.0;
        // The shared pattern is one set of instants per render: 400
        // renders' worth of seeds, one pixel each, test its distribution.
        for pixel in 0..400u32 {
            let (settings, x, y) = match scheme {
                TimeScheme::SharedPattern => (
                    RenderSettings {
                        seed: u64::from(pixel),
                        ..settings
                    },
                    0,
                    0,
                ),
                TimeScheme::Decorrelated => (settings, pixel % 20, pixel / 20),
            };
            for time in instants(&tracer(scheme, None), &settings, x, y) {
                assert!((0.0..=1.0).contains(&time), "{time}");
                observed[((time * cells as f32) as usize).min(cells - 1)] += 1.0;
                count += 1.0;
            }
        }
        let expected = vec![count / cells as f64; cells];
        let result = chi_square_test(&observed, &expected);
        assert!(
            result.p_value > alpha,
            "{sampler}, {scheme:?}: {}",
            result.describe()
        );
    }
}
// ANCHOR_END: time_chi_square

#[test]
fn each_pixel_has_one_instant_per_slice_of_the_shutter() {
    for (sampler, scheme) in CASES {
        if sampler == SamplerKind::Independent {
            continue;
        }
        let settings = RenderSettings {
            sampler,
            spp: 16,
            ..RenderSettings::default()
        };
        for (x, y) in [(0, 0), (3, 7), (100, 20)] {
            let mut slices: Vec<usize> = instants(&tracer(scheme, None), &settings, x, y)
                .iter()
                .map(|time| (time * 16.0) as usize)
                .collect();
            slices.sort_unstable();
            assert_eq!(slices, (0..16).collect::<Vec<_>>(), "{sampler}, {scheme:?}");
        }
    }
}

#[test]
fn the_shared_pattern_is_the_same_in_every_pixel_and_decorrelated_is_not() {
    let settings = RenderSettings::default();
    let shared = tracer(TimeScheme::SharedPattern, None);
    let first = instants(&shared, &settings, 0, 0);
    for (x, y) in [(1, 0), (0, 1), (250, 130)] {
        assert_eq!(instants(&shared, &settings, x, y), first);
    }
    let decorrelated = tracer(TimeScheme::Decorrelated, None);
    assert_ne!(
        instants(&decorrelated, &settings, 0, 0),
        instants(&decorrelated, &settings, 1, 0)
    );
}

#[test]
fn time_samples_gives_that_many_instants_one_per_slice() {
    let settings = RenderSettings::default();
    for scheme in [TimeScheme::Decorrelated, TimeScheme::SharedPattern] {
        let times = instants(&tracer(scheme, Some(4)), &settings, 5, 9);
        // Sample i takes instant i mod 4.
        for (index, time) in times.iter().enumerate() {
            assert_eq!(*time, times[index % 4]);
        }
        let mut slices: Vec<usize> = times[..4].iter().map(|t| (t * 4.0) as usize).collect();
        slices.sort_unstable();
        assert_eq!(slices, vec![0, 1, 2, 3], "{scheme:?}");
    }
}
