//! Time per ray against the number of shapes, with the bounding volume
//! hierarchy and with the linear loops ("Acceleration" appendix): random
//! spheres filling a tenth of a cube, rays from outside into it
//! ([`common::check::random_spheres`]).
//!
//! `cargo bench -p common --features bench --bench acceleration` (the linear loop at 100 000
//! spheres takes a while). With the hierarchy the time should grow with the
//! logarithm of the count, without it in proportion to the count; the
//! `threshold` group shows where the two cross, which sets
//! `common::accel::BVH_THRESHOLD`. The number of rays per iteration falls
//! for the largest scenes, so compare counts by the items-per-second lines
//! (rays per second), not by the time per iteration.

use common::check::{random_spheres, rays_into_cube};
use common::scene::{Acceleration, Scene};
use divan::{Bencher, black_box};

fn main() {
    divan::main();
}

/// Thousands of different rays: the same few hundred, repeated, let the
/// processor's branch predictor learn the hierarchy's walk and make it look
/// faster than it is on a render's rays.
fn rays_for(scene: &Scene, seed: u64) -> Vec<common::ray::Ray> {
    let count = (4_000_000 / scene.spheres.len().max(1)).clamp(256, 4096);
    rays_into_cube(count, seed)
}

fn nearest_hits(bencher: Bencher, scene: &Scene) {
    let rays = rays_for(scene, 2);
    bencher
        .counter(divan::counter::ItemsCount::new(rays.len()))
        .bench(|| {
            let mut hits = 0u32;
            for ray in &rays {
                hits += scene.intersect(black_box(ray)).is_some() as u32;
            }
            hits
        });
}

fn shadow_rays(bencher: Bencher, scene: &Scene) {
    let rays = rays_for(scene, 3);
    bencher
        .counter(divan::counter::ItemsCount::new(rays.len()))
        .bench(|| {
            let mut blocked = 0u32;
            for ray in &rays {
                blocked += scene.occluded(black_box(ray), 8.0) as u32;
            }
            blocked
        });
}

const COUNTS: [usize; 5] = [10, 100, 1_000, 10_000, 100_000];

/// Nearest hits through the hierarchy.
#[divan::bench(args = COUNTS)]
fn nearest_hierarchy(bencher: Bencher, count: usize) {
    nearest_hits(bencher, &random_spheres(count, 1, Acceleration::Hierarchy));
}

/// Nearest hits by testing every sphere.
#[divan::bench(args = COUNTS, sample_count = 10)]
fn nearest_linear(bencher: Bencher, count: usize) {
    nearest_hits(bencher, &random_spheres(count, 1, Acceleration::Linear));
}

/// Shadow rays through the hierarchy, which stop at the first blocker.
#[divan::bench(args = COUNTS)]
fn occluded_hierarchy(bencher: Bencher, count: usize) {
    shadow_rays(bencher, &random_spheres(count, 1, Acceleration::Hierarchy));
}

/// Where the hierarchy starts to pay: small counts, both ways.
mod threshold {
    use super::*;

    const SMALL: [usize; 7] = [8, 16, 32, 48, 64, 100, 128];

    #[divan::bench(args = SMALL)]
    fn hierarchy(bencher: Bencher, count: usize) {
        nearest_hits(bencher, &random_spheres(count, 1, Acceleration::Hierarchy));
    }

    #[divan::bench(args = SMALL)]
    fn linear(bencher: Bencher, count: usize) {
        nearest_hits(bencher, &random_spheres(count, 1, Acceleration::Linear));
    }
}
