//! Micro-benchmarks of chapter 3's warps, as common's `hot_paths` measures
//! the others (sampling appendix).
//!
//! `cargo bench -p rough-reflection --features bench --bench warps` (CI only compiles them).

use common::math::{Vec2, Vec3A};
use common::sampling::PixelRng;
use divan::{Bencher, black_box};
use rough_reflection::constrained_region::square_to_constrained_region;
use rough_reflection::phong_lobe::square_to_phong_lobe;

fn main() {
    divan::main();
}

/// 1024 fixed points of the unit square.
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

#[divan::bench(args = [10.0, 1000.0])]
fn warp_phong_lobe(bencher: Bencher, exponent: f32) {
    let axis = Vec3A::new(0.3, 0.4, 0.5).normalize();
    warp_all(bencher, |u| square_to_phong_lobe(u, axis, exponent));
}

#[divan::bench]
fn warp_constrained_region(bencher: Bencher) {
    let axis = Vec3A::new(0.3, 0.4, 0.5).normalize();
    warp_all(bencher, |u| {
        square_to_constrained_region(u, axis, std::f32::consts::FRAC_PI_2)
    });
}
