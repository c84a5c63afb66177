//! The lens samples: where the camera rays of chapter 4 leave the lens.
//!
//! - **Chi-square.** For each source of lens points (the independent,
//!   stratified and Sobol samplers, and the 2005 project's fixed pattern of
//!   16 positions), the origins of 200 000 camera rays over many pixels,
//!   in the lens's coordinates, are counted in equal-area cells of the
//!   aperture (rings and sectors of the disk, a grid on the square) and
//!   must fit the uniform density. The tests share a Šidák-corrected
//!   budget: a correct tracer fails any of them with probability 1%.
//! - **Stratification.** The 16 camera samples of a pixel (and of any
//!   pixel) put one lens point in each cell of a 4 x 4 grid of the unit
//!   square (before the map onto the aperture), for the stratified sampler,
//!   Sobol (a (0, 2)-net) and the fixed pattern; independent points do not,
//!   which the test checks too so that it can fail.

use common::camera::{ApertureShape, Camera, ThinLens};
use common::math::{Vec2, Vec3A};
use common::sampling::warps::test_support::assert_fits_at;
use common::sampling::warps::uniform_disk_concentric_to_square;
use common::sampling::{PixelSampler, SamplerKind, SamplerOverrides};
use common::stats::sidak_alpha;
use depth_of_field::LensSamples;
use depth_of_field::thin_lens::{lens_coordinates, thin_lens_ray};

/// Chi-square tests in this file: four sources of lens points, two
/// aperture shapes.
const CHI_SQUARE_TESTS: u32 = 8;
const SAMPLES: u32 = 200_000;
const SPP: u32 = 16;
const RADIUS: f32 = 0.3;

fn camera() -> Camera {
    Camera::look_at(
        Vec3A::new(0.5, 1.0, -3.0),
        Vec3A::new(0.0, 0.8, 0.0),
        Vec3A::Y,
        45.0,
        64,
        48,
    )
}

/// The four sources, as the render's sampler (with the lens override) and
/// the tracer's choice.
fn sources() -> [(&'static str, SamplerKind, SamplerOverrides, LensSamples); 4] {
    let lens_only = |kind| SamplerOverrides {
        lens: Some(kind),
        ..SamplerOverrides::NONE
    };
    [
        (
            "independent",
            SamplerKind::Stratified,
            lens_only(SamplerKind::Independent),
            LensSamples::Sampler,
        ),
        (
            "stratified",
            SamplerKind::Stratified,
            SamplerOverrides::NONE,
            LensSamples::Sampler,
        ),
        (
            "sobol",
            SamplerKind::Stratified,
            lens_only(SamplerKind::Sobol),
            LensSamples::Sampler,
        ),
        (
            "16 fixed positions",
            SamplerKind::Stratified,
            SamplerOverrides::NONE,
            LensSamples::Pattern { strata_per_axis: 4 },
        ),
    ]
}

/// The lens coordinates of the camera rays of `pixels` pixels, `SPP`
/// each, in pixel order; a chapter-2 light sample drawn after each lens
/// sample, as a path would, checks that the lens keeps its own dimension.
fn lens_points(
    kind: SamplerKind,
    overrides: SamplerOverrides,
    lens_samples: LensSamples,
    lens: &ThinLens,
    pixels: u32,
) -> Vec<Vec2> {
    let camera = camera();
    let mut sampler = PixelSampler::with_overrides(kind, overrides, SPP, 11);
    let mut points = Vec::new();
    for pixel in 0..pixels {
        sampler.start_pixel(pixel % 64, pixel / 64);
        for index in 0..SPP {
            let film =
                sampler.start_sample(index) + Vec2::new((pixel % 64) as f32, (pixel / 64) as f32);
            let u = lens_samples.lens_point(&mut sampler);
            let _light = sampler.next_2d(common::sampling::Dimension::Light);
            let ray = thin_lens_ray(&camera, lens, film, u);
            points.push(lens_coordinates(&camera, ray.origin));
        }
    }
    points
}

/// The cell of `point` (lens coordinates) among `RINGS × SECTORS`
/// equal-area cells of the disk, or a `GRID × GRID` grid of the square.
fn cell(aperture: ApertureShape, point: Vec2) -> usize {
    const RINGS: usize = 8;
    const SECTORS: usize = 16;
    const GRID: usize = 11;
    let unit = point / RADIUS;
    match aperture {
        ApertureShape::Disk => {
            let ring = ((unit.length_squared() * RINGS as f32) as usize).min(RINGS - 1);
            let angle = unit.y.atan2(unit.x) / std::f32::consts::TAU + 0.5;
            let sector = ((angle * SECTORS as f32) as usize).min(SECTORS - 1);
            ring * SECTORS + sector
        }
        ApertureShape::Square => {
            let grid = |v: f32| (((v + 1.0) / 2.0 * GRID as f32) as usize).min(GRID - 1);
            grid(unit.y) * GRID + grid(unit.x)
        }
    }
}

#[test]
fn lens_points_are_uniform_on_the_aperture() {
    let alpha = sidak_alpha(0.01, CHI_SQUARE_TESTS);
    for aperture in [ApertureShape::Disk, ApertureShape::Square] {
        let lens = ThinLens {
            aperture,
            aperture_radius: RADIUS,
            focus_distance: 2.5,
        };
        let cells = match aperture {
            ApertureShape::Disk => 8 * 16,
            ApertureShape::Square => 11 * 11,
        };
        for (name, kind, overrides, lens_samples) in sources() {
            let points = lens_points(kind, overrides, lens_samples, &lens, SAMPLES / SPP);
            let mut observed = vec![0.0; cells];
            for point in &points {
                observed[cell(aperture, *point)] += 1.0;
            }
            let expected = vec![points.len() as f64 / cells as f64; cells];
            let result = assert_fits_at(
                &observed,
                &expected,
                &format!("{name}, {aperture:?}"),
                alpha,
            );
            println!("{name}, {aperture:?}: {}", result.describe());
        }
    }
}

/// The cell of the 4 x 4 grid of the unit square that the lens point came
/// from, found by inverting the map onto the aperture.
fn square_cell(aperture: ApertureShape, point: Vec2) -> usize {
    let unit = point / RADIUS;
    let u = match aperture {
        ApertureShape::Disk => uniform_disk_concentric_to_square(unit),
        ApertureShape::Square => (unit + Vec2::ONE) / 2.0,
    };
    // Points on a cell's edge may round either way; a hair inside keeps
    // them where the sampler put them.
    let cell = |v: f32| ((v * 4.0).clamp(0.0, 3.999)) as usize;
    cell(u.y) * 4 + cell(u.x)
}

fn stratified_pixels(name: &str, aperture: ApertureShape) -> usize {
    let lens = ThinLens {
        aperture,
        aperture_radius: RADIUS,
        focus_distance: 2.5,
    };
    let (_, kind, overrides, lens_samples) = sources()
        .into_iter()
        .find(|source| source.0 == name)
        .expect("a source");
    let points = lens_points(kind, overrides, lens_samples, &lens, 64);
    points
        .chunks(SPP as usize)
        .filter(|pixel| {
            let mut seen = [false; 16];
            for point in *pixel {
                seen[square_cell(aperture, *point)] = true;
            }
            seen.iter().all(|&cell| cell)
        })
        .count()
}

#[test]
fn the_16_lens_points_of_a_pixel_cover_a_4_by_4_grid() {
    for aperture in [ApertureShape::Disk, ApertureShape::Square] {
        for name in ["stratified", "sobol", "16 fixed positions"] {
            assert_eq!(
                stratified_pixels(name, aperture),
                64,
                "{name}, {aperture:?}"
            );
        }
        // 16 independent points fill all 16 cells with probability
        // 16!/16¹⁶ ≈ 1.1e-6 per pixel.
        assert_eq!(
            stratified_pixels("independent", aperture),
            0,
            "{aperture:?}"
        );
    }
}
