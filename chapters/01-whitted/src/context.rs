//! What every step of the tracer is given (chapter 1).
//!
//! The steps of [`crate::Tracer`] need the scene, the ray tree's limits,
//! the sampler of the current camera sample (from which each step draws the
//! sample dimensions it uses: chapter 2's light samples, chapter 3's gloss
//! samples) and the ray counters. They travel together, by `&mut`, down the
//! recursion.

use crate::RayTreeLimits;
use common::render::RayCounts;
use common::sampling::PixelSampler;
use common::scene::Scene;

// ANCHOR: trace_context
/// What every step may use: the scene, the ray tree's limits, the
/// camera sample's sampler and the ray counters.
pub struct TraceContext<'a> {
    /// The scene being rendered.
    pub scene: &'a Scene,
    /// Where the ray tree stops.
    pub limits: RayTreeLimits,
    /// The current camera sample: [`PixelSampler::next_2d`] gives each new
    /// sample dimension, [`PixelSampler::tracer_rng`] anything else drawn
    /// at random.
    pub sampler: &'a mut PixelSampler,
    /// Rays cast so far, by kind.
    pub rays: &'a mut RayCounts,
}
// ANCHOR_END: trace_context

impl<'a> TraceContext<'a> {
    /// The context of one camera sample.
    pub fn new(
        scene: &'a Scene,
        limits: RayTreeLimits,
        sampler: &'a mut PixelSampler,
        rays: &'a mut RayCounts,
    ) -> Self {
        Self {
            scene,
            limits,
            sampler,
            rays,
        }
    }
}
