//! The chain of tracers and the ray tree's limits.
//!
//! - Every bounce re-enters the recursion through the outermost tracer, so
//!   a step a later chapter replaces is used at every depth, even when the
//!   recursion passes through steps an earlier chapter wrote.
//! - The ray tree stops: a render of nested glass and mirror spheres at the
//!   deepest recursion allowed finishes, casting few rays, and its image is
//!   what Whitted's unpruned tree gives, to far below one 8-bit step.

use common::material::Material;
use common::math::Vec3A;
use common::ray::Ray;
use common::render::{MAX_DEPTH, Progress, RenderSettings};
use common::scene::Scene;
use std::path::Path;
use std::sync::atomic::{AtomicU32, Ordering};
use whitted::{Bounce, Outer, RayTreeLimits, ShadingPoint, TraceContext, Tracer, Whitted};

fn scene_from(text: &str) -> Scene {
    Scene::parse(text, Path::new("inline.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// A later chapter's tracer that replaces only the mirror step, counting
/// its calls, and forwards everything else to Whitted's.
#[derive(Default)]
struct CountingMirror {
    calls: AtomicU32,
}

impl Tracer for CountingMirror {
    type Previous = Whitted;

    fn previous(&self) -> &Whitted {
        &Whitted
    }

    fn reflected<T: Tracer>(
        &self,
        outer: Outer<T>,
        point: &ShadingPoint,
        material: &Material,
        mirror_direction: Vec3A,
        bounce: Bounce,
        context: &mut TraceContext,
    ) -> Vec3A {
        self.calls.fetch_add(1, Ordering::Relaxed);
        self.previous()
            .reflected(outer, point, material, mirror_direction, bounce, context)
    }
}

/// Inside a mirror sphere every ray reflects until the depth limit: with
/// `max_depth` 6 the outermost tracer's mirror step must run at all six
/// depths, although each reflected ray is traced by Whitted's step. A chain
/// whose recursion re-entered through the inner tracer would count one.
#[test]
fn every_bounce_re_enters_through_the_outermost_tracer() {
    let scene = scene_from(
        "background = 1\n[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nfov = 40\n\
         [materials.mirror]\nmirror = 0.5\n\
         [[spheres]]\ncenter = [0, 0, 0]\nradius = 10\nmaterial = \"mirror\"\n",
    );
    let tracer = CountingMirror::default();
    let ray = Ray::new(Vec3A::ZERO, Vec3A::new(0.0, 0.0, -1.0));
    let (radiance, rays) = whitted::trace_one_ray(&tracer, &scene, &ray, 6);
    assert_eq!(
        tracer.calls.load(Ordering::Relaxed),
        6,
        "one call per bounce"
    );
    assert_eq!(rays.reflection, 6);
    // The last ray is not traced: nothing is seen but mirror, black.
    assert_eq!(radiance, Vec3A::ZERO);
}

/// A later chapter's tracer that replaces no step at all: every step is
/// the trait's default, which forwards to the previous tracer.
struct ReplacesNothing;

impl Tracer for ReplacesNothing {
    type Previous = Whitted;

    fn previous(&self) -> &Whitted {
        &Whitted
    }
}

/// The trait's default steps forward to the previous chapter's: a tracer
/// that replaces none of them renders a scene with every kind of step
/// (camera rays, point lights, mirrors and glass) exactly as Whitted's
/// does, ray counts included. (A default `reflected` that returned black,
/// a mutant cargo-mutants found, passed every other test of chapter 1,
/// whose own tracers all replace that step.)
#[test]
fn a_tracer_that_replaces_no_step_renders_as_the_previous_one() {
    let scene = scene_from(NESTED_GLASS);
    let settings = RenderSettings {
        width: 12,
        height: 9,
        spp: 4,
        ..scene.settings
    };
    let forwarded = whitted::render_with(&ReplacesNothing, &scene, &settings, Progress::Quiet);
    let whitted = whitted::render(&scene, &settings, Progress::Quiet);
    assert!(forwarded.film.pixels == whitted.film.pixels);
    assert_eq!(forwarded.rays, whitted.rays);
    assert!(whitted.rays.reflection > 0 && whitted.rays.refraction > 0);
}

/// Glass spheres nested in glass spheres inside a mirror sphere: every
/// glass hit spawns two rays, so Whitted's tree has about 2^depth of them.
const NESTED_GLASS: &str = r#"
background = [0.3, 0.5, 0.9]
[render]
width = 24
height = 18
spp = 4
[camera]
eye = [0, 0, -3.5]
look_at = [0, 0, 0]
fov = 50
[materials.glass]
transmission = 1.0
ior = 1.5
fresnel = true
[materials.mirror]
albedo = 0.1
mirror = 0.8
[materials.floor]
albedo = 0.6
[[spheres]]
center = [0, 0, 0]
radius = 1.0
material = "glass"
[[spheres]]
center = [0, 0, 0]
radius = 0.6
material = "glass"
[[spheres]]
center = [0, 0, 0]
radius = 0.3
material = "glass"
[[spheres]]
center = [0, 0, 0]
radius = 6
material = "mirror"
[[point_lights]]
position = [1, 3, -2]
intensity = 10
"#;

#[test]
fn the_deepest_ray_tree_finishes_and_its_cut_off_changes_nothing_visible() {
    let scene = scene_from(NESTED_GLASS);
    // At the deepest recursion allowed, a 1x1, 1-spp render finishes and
    // casts at most the cap of secondary rays.
    let tiny = RenderSettings {
        width: 1,
        height: 1,
        spp: 1,
        max_depth: MAX_DEPTH,
        ..scene.settings
    };
    let deepest = whitted::render(&scene, &tiny, Progress::Quiet);
    let secondary = deepest.rays.reflection + deepest.rays.refraction;
    assert!(
        secondary <= whitted::MAX_SECONDARY_RAYS as u64,
        "{secondary}"
    );
    assert!(deepest.film.pixels[0].is_finite());

    // Coefficients that create energy (mirror + transmission = 2) keep the
    // throughput from falling; the budget still ends the tree.
    let energy_creating = scene_from(&NESTED_GLASS.replace(
        "transmission = 1.0\nior = 1.5\nfresnel = true",
        "transmission = 1.0\nior = 1.5\nmirror = 1.0",
    ));
    assert_ne!(energy_creating.materials, scene.materials);
    let finite = whitted::render(&energy_creating, &tiny, Progress::Quiet);
    let secondary = finite.rays.reflection + finite.rays.refraction;
    assert!(
        secondary <= whitted::MAX_SECONDARY_RAYS as u64,
        "{secondary}"
    );
    assert!(finite.film.pixels[0].is_finite());

    // At depth 12 Whitted's unpruned tree is still affordable: the pruned
    // image is the same to far below one 8-bit step, with far fewer rays.
    let settings = RenderSettings {
        max_depth: 12,
        ..scene.settings
    };
    let pruned = whitted::render(&scene, &settings, Progress::Quiet);
    let unpruned = whitted::render_with_limits(
        &Whitted,
        &scene,
        &settings,
        RayTreeLimits::depth_only(12),
        Progress::Quiet,
    );
    let rays = |render: &common::render::Render| render.rays.reflection + render.rays.refraction;
    assert!(
        rays(&pruned) * 2 < rays(&unpruned),
        "the cut-off should save more than half the rays: {} against {}",
        rays(&pruned),
        rays(&unpruned)
    );
    let largest_difference = pruned
        .film
        .pixels
        .iter()
        .zip(&unpruned.film.pixels)
        .map(|(a, b)| (*a - *b).abs().max_element())
        .fold(0.0f32, f32::max);
    // The cut-off drops branches of throughput below 1e-5 seeing at most
    // the point light's reflections and the sky: far below one 8-bit step.
    assert!(largest_difference < 1e-3, "{largest_difference}");
}
