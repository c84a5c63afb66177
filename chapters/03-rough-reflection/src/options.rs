//! Chapter 3's own command-line flags, after chapter 2's, which override
//! the same choices in the scene's `[render]` table (chapter 3).

use crate::{GlossEstimator, GlossRays, RoughReflection};
use common::cli::Strategy;
use common::render::{GlossSettings, RenderSettings};
use soft_shadows::SoftShadowFlags;

/// Flags of `rough-reflection`, after the shared ones.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct RoughReflectionFlags {
    /// Chapter 2's flags, whose effects this chapter keeps.
    #[command(flatten)]
    pub soft_shadows: SoftShadowFlags,
    /// How rough lobes are sampled: importance (default, directions from the lobe), uniform (the hemisphere, weighted by the lobe) or seed (the 2005 project's constrained region, self-normalised cos^n weights); overrides the scene.
    #[arg(long, value_enum)]
    pub gloss_estimator: Option<GlossEstimator>,
    /// Rays per rough hit, a perfect square k² (the 2005 project's 16 = 4x4), traced at every rough hit; default one per camera sample, stratified across the pixel; overrides the scene.
    #[arg(long, value_parser = common::cli::usage::setting_number("gloss_rays"))]
    pub gloss_rays: Option<u32>,
}

impl RoughReflectionFlags {
    /// The choices of these flags, and the scene's where they make none.
    pub fn choices(&self, settings: &RenderSettings) -> GlossSettings {
        let flags = GlossSettings {
            estimator: self.gloss_estimator,
            rays: self.gloss_rays,
        };
        flags.or(settings.gloss)
    }

    /// The tracer these flags and the scene's settings ask for.
    pub fn tracer(&self, settings: &RenderSettings) -> Result<RoughReflection, String> {
        let choices = self.choices(settings);
        choices.check()?;
        let gloss_rays = match choices.rays {
            None => GlossRays::CameraSample,
            Some(rays) => GlossRays::Split {
                strata_per_axis: rays.isqrt(),
            },
        };
        Ok(RoughReflection {
            soft_shadows: self.soft_shadows.tracer(settings)?,
            estimator: choices.estimator.unwrap_or_default(),
            gloss_rays,
        })
    }
}

impl Strategy for RoughReflectionFlags {
    /// Chapter 2's strategy and the gloss estimator, as the summary names them.
    fn strategy(&self, settings: &RenderSettings) -> Option<String> {
        let choices = self.choices(settings);
        let soft_shadows = self.soft_shadows.strategy(settings).unwrap_or_default();
        let gloss = format!("gloss: {}", choices.estimator.unwrap_or_default().name());
        Some(match choices.rays {
            None => format!("{soft_shadows}; {gloss}"),
            Some(rays) => format!("{soft_shadows}; {gloss}, {rays} rays per rough hit"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(flags: &[&str]) -> Result<RoughReflectionFlags, String> {
        common::check::try_parse_flags("rough-reflection", flags)
    }

    #[test]
    fn the_flags_make_the_tracer() {
        let default = parse(&[])
            .unwrap()
            .tracer(&RenderSettings::default())
            .unwrap();
        assert_eq!(default, RoughReflection::default());
        let seed = parse(&["--gloss-estimator", "seed", "--gloss-rays", "16"])
            .unwrap()
            .tracer(&RenderSettings::default())
            .unwrap();
        assert_eq!(seed.estimator, GlossEstimator::Seed);
        assert_eq!(seed.gloss_rays, GlossRays::Split { strata_per_axis: 4 });
        let with_chapter_2 = parse(&["--light-sampling", "area"])
            .unwrap()
            .tracer(&RenderSettings::default());
        assert!(with_chapter_2.is_ok());
    }

    #[test]
    fn the_flags_override_the_scene_and_the_scene_fills_in_the_rest() {
        let scene = RenderSettings {
            gloss: GlossSettings {
                estimator: Some(GlossEstimator::Seed),
                rays: Some(16),
            },
            ..RenderSettings::default()
        };
        let from_scene = parse(&[]).unwrap().tracer(&scene).unwrap();
        assert_eq!(from_scene.estimator, GlossEstimator::Seed);
        assert_eq!(
            from_scene.gloss_rays,
            GlossRays::Split { strata_per_axis: 4 }
        );
        let flags = parse(&["--gloss-estimator", "uniform"]).unwrap();
        let mixed = flags.tracer(&scene).unwrap();
        assert_eq!(mixed.estimator, GlossEstimator::Uniform);
        assert_eq!(mixed.gloss_rays, GlossRays::Split { strata_per_axis: 4 });
        let summary = flags.strategy(&scene).unwrap();
        assert!(
            summary.ends_with("gloss: uniform, 16 rays per rough hit"),
            "{summary}"
        );
    }

    #[test]
    fn bad_gloss_rays_are_refused_with_what_is_expected() {
        for rays in ["0", "15", "1048576"] {
            let message = parse(&["--gloss-rays", rays])
                .unwrap()
                .tracer(&RenderSettings::default())
                .unwrap_err();
            assert!(
                message.contains("perfect square") && message.contains(rays),
                "{message}"
            );
        }
        let message = parse(&["--gloss-estimator", "cosine"]).unwrap_err();
        assert!(message.contains("importance"), "{message}");
    }
}
