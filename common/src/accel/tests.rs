//! The hierarchy answers exactly as the linear loops do: the same nearest
//! hit (point, normal, shape, material) and the same verdict for shadow
//! rays, on random scenes and rays, including degenerate scenes (every
//! shape at one point, flat scenes with rays in their plane, shapes from a
//! ten-thousandth to ten thousand metres). Seeds are fixed, so every run
//! checks the same cases.

use super::*;
use crate::math::Vec3A;
use crate::ray::Ray;
use crate::sampling::PixelRng;
use crate::scene::{Acceleration, Primitive, Scene};
use crate::shapes::{Plane, Rectangle, Sphere, Triangle};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};
use std::path::Path;

fn proptest_config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

/// How a random scene places its shapes.
#[derive(Clone, Copy, Debug)]
enum Layout {
    /// Anywhere in a 10 m cube, sizes from 1 cm to 2 m.
    General,
    /// Every shape the same, at the origin: every hit is a tie.
    OnePoint,
    /// Everything in the plane z = 0: flat boxes, and rays in that plane.
    Flat,
    /// Sizes from 0.1 mm to 10 km in one scene.
    Scales,
}

struct Random(PixelRng);

impl Random {
    fn in_range(&mut self, low: f32, high: f32) -> f32 {
        low + (high - low) * self.0.uniform()
    }
    fn point(&mut self, half: f32) -> Vec3A {
        Vec3A::new(
            self.in_range(-half, half),
            self.in_range(-half, half),
            self.in_range(-half, half),
        )
    }
    fn log_uniform(&mut self, low: f32, high: f32) -> f32 {
        low * (high / low).powf(self.0.uniform())
    }
    fn direction(&mut self) -> Vec3A {
        loop {
            let v = self.point(1.0);
            if v.length_squared() > 1e-4 && v.length_squared() <= 1.0 {
                return v.normalize();
            }
        }
    }
}

fn empty_scene() -> Scene {
    let source = "[camera]\neye = [0, 0, -5]\nlook_at = [0, 0, 0]\nfov = 40\n\
                  [materials.a]\nalbedo = 0.5\n[materials.b]\nalbedo = 0.2\n";
    Scene::parse(source, Path::new("random.toml")).expect("the base scene")
}

/// A random scene of `count` bounded shapes (and sometimes a plane).
fn random_scene(layout: Layout, count: usize, seed: u64) -> Scene {
    let mut random = Random(PixelRng::for_pixel(seed, 1, 2));
    let mut scene = empty_scene();
    let material = |i: usize| scene_material(i);
    for i in 0..count {
        let kind = random.0.below(3);
        let (center, size) = match layout {
            Layout::General => (random.point(5.0), random.log_uniform(0.01, 2.0)),
            Layout::OnePoint => (Vec3A::ZERO, 1.0),
            Layout::Flat => {
                let p = random.point(5.0);
                (Vec3A::new(p.x, p.y, 0.0), random.log_uniform(0.01, 2.0))
            }
            Layout::Scales => (random.point(50.0), random.log_uniform(1e-4, 1e4)),
        };
        match (kind, layout) {
            (0, _) => scene.spheres.push(Primitive {
                shape: Sphere::new(center, size),
                material: material(i),
            }),
            (1, Layout::OnePoint) => scene.rectangles.push(Primitive {
                shape: Rectangle::new(center, Vec3A::X, Vec3A::Y),
                material: material(i),
            }),
            (1, Layout::Flat) => scene.rectangles.push(Primitive {
                shape: Rectangle::new(center, size * Vec3A::X, size * Vec3A::Y),
                material: material(i),
            }),
            (1, _) => {
                let u = random.direction();
                let v = u.cross(random.direction()).normalize();
                scene.rectangles.push(Primitive {
                    shape: Rectangle::new(center, size * u, size * v),
                    material: material(i),
                });
            }
            (_, Layout::OnePoint) => scene.triangles.push(Primitive {
                shape: Triangle::new(center, center + Vec3A::X, center + Vec3A::Y),
                material: material(i),
            }),
            (_, Layout::Flat) => {
                let mut corner = || {
                    let d = size * random.direction();
                    center + Vec3A::new(d.x, d.y, 0.0)
                };
                let (a, b, c) = (corner(), corner(), corner());
                if (b - a).cross(c - a).length() > 1e-6 {
                    scene.triangles.push(Primitive {
                        shape: Triangle::new(a, b, c),
                        material: material(i),
                    });
                }
            }
            (_, _) => {
                let (a, b, c) = (
                    center + size * random.direction(),
                    center + size * random.direction(),
                    center + size * random.direction(),
                );
                if (b - a).cross(c - a).length() > 1e-6 * size * size {
                    scene.triangles.push(Primitive {
                        shape: Triangle::new(a, b, c),
                        material: material(i),
                    });
                }
            }
        }
    }
    if random.0.below(3) == 0 {
        scene.planes.push(Primitive {
            shape: Plane::new(Vec3A::new(0.0, -3.0, 0.0), random.direction()),
            material: material(0),
        });
    }
    scene
}

fn scene_material(i: usize) -> crate::material::MaterialId {
    crate::material::MaterialId((i % 2) as u32)
}

/// A random ray: aimed at a shape half of the time, in the plane z = 0
/// for a flat scene a quarter of the time.
fn random_ray(scene: &Scene, layout: Layout, random: &mut Random) -> Ray {
    let reach = if matches!(layout, Layout::Scales) {
        60.0
    } else {
        12.0
    };
    let mut origin = random.point(reach);
    let mut direction = random.direction();
    if random.0.below(2) == 0 && !scene.spheres.is_empty() {
        let target = scene.spheres[random.0.below(scene.spheres.len() as u32) as usize]
            .shape
            .center;
        direction = (target + 0.1 * random.direction() - origin).normalize();
    }
    if matches!(layout, Layout::Flat) && random.0.below(4) == 0 {
        origin.z = 0.0;
        direction = Vec3A::new(direction.x, direction.y, 0.0).normalize();
    }
    Ray::new(origin, direction)
}

fn assert_same_answers(layout: Layout, count: usize, seed: u64) {
    let mut linear = random_scene(layout, count, seed);
    linear.set_acceleration(Acceleration::Linear);
    let mut accelerated = linear.clone();
    accelerated.set_acceleration(Acceleration::Hierarchy);
    assert!(accelerated.hierarchy().is_some());
    let mut random = Random(PixelRng::for_pixel(seed, 3, 4));
    let mut hits = 0;
    for _ in 0..256 {
        let ray = random_ray(&linear, layout, &mut random);
        let expected = linear.intersect(&ray);
        assert_eq!(
            accelerated.intersect(&ray),
            expected,
            "{layout:?} scene of {count} shapes, seed {seed}, ray {ray:?}"
        );
        hits += usize::from(expected.is_some());
        // Shadow rays: just short of the hit, exactly at it, beyond it.
        let t = expected.map_or(30.0, |hit| hit.t);
        for t_max in [0.5 * t, t, t.next_up(), 2.0 * t] {
            assert_eq!(
                accelerated.occluded(&ray, t_max),
                linear.occluded(&ray, t_max),
                "{layout:?} scene of {count} shapes, seed {seed}, ray {ray:?}, t_max {t_max}"
            );
        }
    }
    // Otherwise the test would prove little.
    assert!(count < 4 || hits > 0, "no ray hit the {layout:?} scene");
}

fn layout() -> impl Strategy<Value = Layout> {
    prop_oneof![
        Just(Layout::General),
        Just(Layout::OnePoint),
        Just(Layout::Flat),
        Just(Layout::Scales),
    ]
}

proptest! {
    #![proptest_config(proptest_config(96, 11))]

    #[test]
    fn the_hierarchy_finds_what_the_loops_find(
        layout in layout(),
        count in 0usize..300,
        seed in any::<u64>(),
    ) {
        assert_same_answers(layout, count, seed);
    }
}

#[test]
fn a_scene_of_a_thousand_spheres_agrees_too() {
    assert_same_answers(Layout::General, 1000, 7);
    assert_same_answers(Layout::Scales, 1000, 8);
}

#[test]
fn every_shape_is_in_exactly_one_leaf_inside_the_leaf_box() {
    let mut random = Random(PixelRng::for_pixel(5, 0, 0));
    let boxes: Vec<Bounds3> = (0..500)
        .map(|_| {
            let center = random.point(10.0);
            let half = Vec3A::splat(random.log_uniform(0.001, 1.0));
            Bounds3::from_points(&[center - half, center + half])
        })
        .collect();
    let bvh = Bvh::build(&boxes);
    let mut seen = vec![0; boxes.len()];
    for (index, node) in bvh.nodes.iter().enumerate() {
        if node.count > 0 {
            let first = node.offset as usize;
            for &member in &bvh.members[first..first + node.count as usize] {
                seen[member as usize] += 1;
                let inner = boxes[member as usize];
                assert_eq!(node.bounds.union(inner), node.bounds);
            }
        } else {
            // Both children lie after their parent, inside their parent's box.
            let second = node.offset as usize;
            assert!(index + 1 < second && second < bvh.nodes.len());
            for child in [index + 1, second] {
                assert_eq!(node.bounds.union(bvh.nodes[child].bounds), node.bounds);
            }
        }
    }
    assert!(seen.iter().all(|&n| n == 1), "{seen:?}");
    // The binned SAH makes a shallow tree of small leaves here.
    assert!(bvh.nodes.iter().all(|n| n.count <= 4));
}

#[test]
fn a_scene_under_the_threshold_keeps_the_loops_and_one_over_it_builds_a_hierarchy() {
    let mut scene = crate::check::random_spheres(BVH_THRESHOLD - 1, 3, Acceleration::Auto);
    assert!(scene.hierarchy().is_none());
    scene.spheres.push(scene.spheres[0].clone());
    scene.set_acceleration(Acceleration::Auto);
    assert!(scene.hierarchy().is_some());
}
