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

#[cfg(test)]
mod tests {
    use super::*;
    use common::camera::ScreenLens;
    use common::math::Vec3A;

    fn pose(lens: Option<Lens>) -> CameraPose {
        CameraPose {
            eye: Vec3A::new(0.0, 1.0, -5.0),
            look_at: Vec3A::new(0.0, 1.0, 1.0),
            up: Vec3A::Y,
            shutter: common::scene::Shutter::default(),
            fov_degrees: 40.0,
            lens,
        }
    }

    #[test]
    fn no_override_keeps_the_scenes_lens() {
        let screen = Some(Lens::Screen(ScreenLens {
            size_pixels: 16.0,
            focal_distance: 2.0,
        }));
        for lens in [None, screen] {
            assert_eq!(LensOverride::default().lens(&pose(lens)), lens);
        }
    }

    #[test]
    fn an_override_makes_a_thin_lens_from_the_flags_and_the_scenes_thin_lens() {
        let radius = LensOverride {
            aperture_radius: Some(0.1),
            ..LensOverride::default()
        };
        // Without a thin lens in the scene: focused on look_at, 6 m away.
        let expected = ThinLens {
            aperture: ApertureShape::Disk,
            aperture_radius: 0.1,
            focus_distance: 6.0,
        };
        assert_eq!(radius.lens(&pose(None)), Some(Lens::Thin(expected)));
        let screen = Some(Lens::Screen(ScreenLens {
            size_pixels: 16.0,
            focal_distance: 2.0,
        }));
        assert_eq!(radius.lens(&pose(screen)), Some(Lens::Thin(expected)));
        // With one: each field the flags leave alone is the scene's.
        let scene = ThinLens {
            aperture: ApertureShape::Square,
            aperture_radius: 0.3,
            focus_distance: 2.0,
        };
        let focus = LensOverride {
            focus_distance: Some(9.0),
            ..LensOverride::default()
        };
        assert_eq!(
            focus.lens(&pose(Some(Lens::Thin(scene)))),
            Some(Lens::Thin(ThinLens {
                focus_distance: 9.0,
                ..scene
            }))
        );
    }
}
