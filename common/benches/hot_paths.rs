//! Micro-benchmarks of the hot paths (sampling appendix): each shape's
//! intersection test, each warp, and sample generation by every sampler.
//! (Chapter 3's warps are benchmarked in chapter 3's crate.)
//!
//! `cargo bench -p common --features bench --bench hot_paths` (CI only compiles them, with
//! `cargo bench --no-run`: timings belong to a quiet machine, not to CI).

use common::math::{Vec2, Vec3A};
use common::ray::Ray;
use common::sampling::warps::{
    RectangleFrame, SphericalRectangle, square_to_cosine_hemisphere,
    square_to_uniform_disk_concentric, square_to_uniform_hemisphere,
};
use common::sampling::{Dimension, PixelRng, PixelSampler, SamplerKind};
use common::shapes::{Plane, Rectangle, Shape, Sphere, Triangle};
use divan::{Bencher, black_box};

fn main() {
    divan::main();
}

/// 1024 rays from around the origin towards the +z half-space, fixed seed.
fn rays() -> Vec<Ray> {
    let mut rng = PixelRng::for_pixel(42, 0, 0);
    (0..1024)
        .map(|_| {
            let origin = Vec3A::new(rng.uniform() - 0.5, rng.uniform() - 0.5, -3.0);
            let target = Vec3A::new(2.0 * rng.uniform() - 1.0, 2.0 * rng.uniform() - 1.0, 0.0);
            Ray::new(origin, (target - origin).normalize())
        })
        .collect()
}

fn intersect_all(bencher: Bencher, shape: &(impl Shape + Sync)) {
    let rays = rays();
    bencher
        .counter(divan::counter::ItemsCount::new(rays.len()))
        .bench(|| {
            let mut hits = 0u32;
            for ray in &rays {
                hits += shape.intersect(black_box(ray), f32::INFINITY).is_some() as u32;
            }
            hits
        });
}

#[divan::bench]
fn sphere(bencher: Bencher) {
    intersect_all(bencher, &Sphere::new(Vec3A::ZERO, 0.7));
}

#[divan::bench]
fn plane(bencher: Bencher) {
    intersect_all(
        bencher,
        &Plane::new(Vec3A::ZERO, Vec3A::new(0.1, 0.2, -1.0).normalize()),
    );
}

#[divan::bench]
fn rectangle(bencher: Bencher) {
    intersect_all(
        bencher,
        &Rectangle::new(Vec3A::new(-0.5, -0.5, 0.0), Vec3A::X, Vec3A::Y),
    );
}

#[divan::bench]
fn triangle(bencher: Bencher) {
    intersect_all(
        bencher,
        &Triangle::new(
            Vec3A::new(-0.8, -0.8, 0.0),
            Vec3A::new(0.8, -0.8, 0.0),
            Vec3A::new(0.0, 0.8, 0.2),
        ),
    );
}

#[divan::bench]
fn pixel_rng_uniform_2d(bencher: Bencher) {
    let mut rng = PixelRng::for_pixel(1, 2, 3);
    bencher
        .counter(divan::counter::ItemsCount::new(1u32))
        .bench_local(|| Vec2::new(rng.uniform(), rng.uniform()));
}

/// 1024 points of the unit square, fixed seed.
fn unit_square_points() -> Vec<Vec2> {
    let mut rng = PixelRng::for_pixel(7, 0, 0);
    (0..1024)
        .map(|_| Vec2::new(rng.uniform(), rng.uniform()))
        .collect()
}

fn warp_all<T>(bencher: Bencher, warp: impl Fn(Vec2) -> T + Sync) {
    let points = unit_square_points();
    bencher
        .counter(divan::counter::ItemsCount::new(points.len()))
        .bench(|| {
            for &u in &points {
                black_box(warp(black_box(u)));
            }
        });
}

#[divan::bench]
fn warp_concentric_disk(bencher: Bencher) {
    warp_all(bencher, square_to_uniform_disk_concentric);
}

#[divan::bench]
fn warp_uniform_hemisphere(bencher: Bencher) {
    warp_all(bencher, square_to_uniform_hemisphere);
}

#[divan::bench]
fn warp_cosine_hemisphere(bencher: Bencher) {
    warp_all(bencher, square_to_cosine_hemisphere);
}

#[divan::bench]
fn warp_spherical_rectangle(bencher: Bencher) {
    let light = Rectangle::new(
        Vec3A::new(-1.0, 3.0, -1.0),
        Vec3A::new(2.0, 0.0, 0.0),
        Vec3A::new(0.0, 0.0, 2.0),
    );
    let reference = Vec3A::new(0.5, 0.0, 0.2);
    let spherical =
        SphericalRectangle::new(reference, &light).expect("the light is above the point");
    warp_all(bencher, |u| spherical.sample(u));
}

/// 1024 shading points on the floor under a 2 m light, as in chapter 2's
/// scene.
fn floor_points() -> Vec<Vec3A> {
    let mut rng = PixelRng::for_pixel(43, 0, 0);
    (0..1024)
        .map(|_| Vec3A::new(8.0 * rng.uniform() - 4.0, 0.0, 8.0 * rng.uniform() - 4.0))
        .collect()
}

/// The spherical rectangle's set-up at every shading point, from the
/// rectangle alone (`false`: its frame recomputed at each point) or from
/// the light's precomputed frame (`true`, what chapter 2 does).
#[divan::bench(args = [false, true])]
fn spherical_rectangle_set_up(bencher: Bencher, precomputed_frame: bool) {
    let light = Rectangle::new(
        Vec3A::new(-1.0, 4.0, -1.0),
        Vec3A::new(2.0, 0.0, 0.0),
        Vec3A::new(0.0, 0.0, 2.0),
    );
    let frame = RectangleFrame::new(&light);
    let points = floor_points();
    bencher
        .counter(divan::counter::ItemsCount::new(points.len()))
        .bench(|| {
            for &point in &points {
                let set_up = if precomputed_frame {
                    SphericalRectangle::from_frame(black_box(point), &frame)
                } else {
                    SphericalRectangle::new(black_box(point), &light)
                };
                black_box(set_up);
            }
        });
}

/// One pixel's 16 samples, each with the film and four more dimensions
/// (lens, time, a light and a gloss sample), by sampler.
#[divan::bench(args = SamplerKind::ALL)]
fn sampler_pixel_16_spp_five_dimensions(bencher: Bencher, kind: SamplerKind) {
    let mut sampler = PixelSampler::new(kind, 16, 1);
    let mut x = 0;
    bencher
        .counter(divan::counter::ItemsCount::new(16u32))
        .bench_local(|| {
            x += 1;
            sampler.start_pixel(x, 0);
            for index in 0..16 {
                black_box(sampler.start_sample(index));
                black_box(sampler.next_2d(Dimension::Lens));
                black_box(sampler.next_1d(Dimension::Time));
                black_box(sampler.next_2d(Dimension::Light));
                black_box(sampler.next_2d(Dimension::Gloss));
            }
        });
}
