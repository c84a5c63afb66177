//! Which lens a render looks through, and where on it each camera sample
//! lands (chapter 4).
//!
//! The scene's `[camera]` table gives the lens; `--aperture-radius`,
//! `--focus-distance` and `--aperture` replace it by a thin lens made of
//! what they set and the scene's thin lens (or, without one, a pinhole
//! focused on `look_at`). The point on the lens comes from the sampler's
//! lens dimension, whose kind the render's sampler or `--lens-sampler`
//! picks, or from the 2005 project's fixed pattern of lens positions
//! ([`LensSamples`]).

use common::camera::{ApertureShape, Lens, ThinLens};
use common::math::Vec2;
use common::sampling::{Dimension, PixelSampler, stratified_2d};
use common::scene::CameraPose;

/// Where a camera sample's point on the lens comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LensSamples {
    /// The sampler's lens dimension, one point per camera sample, of the
    /// render's sampler kind or the lens override's.
    #[default]
    Sampler,
    /// The 2005 project's fixed pattern: camera sample `i` of a pixel goes
    /// through cell `i mod k²` of a `k × k` grid over the lens, jittered
    /// inside it (its 16 lens positions per pixel are `k = 4`).
    Pattern {
        /// `k`, the cells along each side of the lens.
        strata_per_axis: u32,
    },
}

// ANCHOR: lens_point
impl LensSamples {
    /// The current camera sample's point of `[0, 1)²`, to be mapped onto
    /// the aperture.
    pub fn lens_point(self, sampler: &mut PixelSampler) -> Vec2 {
        match self {
            LensSamples::Sampler => sampler.next_2d(Dimension::Lens),
            LensSamples::Pattern { strata_per_axis } => {
                let cell = sampler.sample_index() % (strata_per_axis * strata_per_axis);
                stratified_2d(cell, strata_per_axis, sampler.tracer_rng())
            }
        }
    }
}
// ANCHOR_END: lens_point

/// The command line's changes to the scene's lens: each `None` keeps it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LensOverride {
    /// `--aperture-radius`, metres; zero is a pinhole.
    pub aperture_radius: Option<f32>,
    /// `--focus-distance`, metres along the view axis.
    pub focus_distance: Option<f32>,
    /// `--aperture`.
    pub aperture: Option<ApertureShape>,
}

impl LensOverride {
    /// The lens a render of a scene with camera `pose` looks through;
    /// `None` (or a lens for which [`Lens::is_pinhole`]) for the pinhole.
    pub fn lens(&self, pose: &CameraPose) -> Option<Lens> {
        if *self == Self::default() {
            return pose.lens;
        }
        let scene_lens = match pose.lens {
            Some(Lens::Thin(thin)) => thin,
            _ => ThinLens {
                aperture: ApertureShape::Disk,
                aperture_radius: 0.0,
                focus_distance: (pose.look_at - pose.eye).length(),
            },
        };
        Some(Lens::Thin(ThinLens {
            aperture: self.aperture.unwrap_or(scene_lens.aperture),
            aperture_radius: self.aperture_radius.unwrap_or(scene_lens.aperture_radius),
            focus_distance: self.focus_distance.unwrap_or(scene_lens.focus_distance),
        }))
    }
}
