//! Chapter 3's own command-line flags, after chapter 2's (chapter 3).

use crate::{GlossEstimator, GlossRays, RoughReflection};
use common::cli::Strategy;
use common::render::RenderSettings;
use soft_shadows::SoftShadowFlags;

/// The most gloss rays per rough hit accepted.
const MAX_GLOSS_RAYS: u32 = 1 << 16;

/// Flags of `rough-reflection`, after the shared ones.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct RoughReflectionFlags {
    /// Chapter 2's flags, whose effects this chapter keeps.
    #[command(flatten)]
    pub soft_shadows: SoftShadowFlags,
    /// How rough lobes are sampled: importance (default, directions from the lobe), uniform (the hemisphere, weighted by the lobe) or seed (the 2005 project's constrained region, self-normalised cos^n weights).
    #[arg(long, value_enum, default_value_t)]
    pub gloss_estimator: GlossEstimator,
    /// Rays per rough hit, a perfect square k² (the 2005 project's 16 = 4x4), traced at every rough hit; default one per camera sample, stratified across the pixel.
    #[arg(long)]
    pub gloss_rays: Option<u32>,
}

impl RoughReflectionFlags {
    /// The tracer these flags (and the scene's settings, for chapter 2's
    /// choices) ask for.
    pub fn tracer(&self, settings: &RenderSettings) -> Result<RoughReflection, String> {
        let gloss_rays = match self.gloss_rays {
            None => GlossRays::CameraSample,
            Some(rays) => {
                let k = rays.isqrt();
                if rays == 0 || rays > MAX_GLOSS_RAYS || k * k != rays {
                    return Err(format!(
                        "--gloss-rays must be a perfect square k² from 1 to {MAX_GLOSS_RAYS} (k x k cells of the lobe), got {rays}"
                    ));
                }
                GlossRays::Split { strata_per_axis: k }
            }
        };
        Ok(RoughReflection {
            soft_shadows: self.soft_shadows.tracer(settings)?,
            estimator: self.gloss_estimator,
            gloss_rays,
        })
    }
}

impl Strategy for RoughReflectionFlags {
    /// Chapter 2's strategy and the gloss estimator, as the summary names them.
    fn strategy(&self, settings: &RenderSettings) -> Option<String> {
        let rays = match self.gloss_rays {
            None => "one gloss ray per camera sample".to_string(),
            Some(rays) => format!("{rays} gloss rays per rough hit"),
        };
        let soft_shadows = self.soft_shadows.strategy(settings).unwrap_or_default();
        Some(format!(
            "{soft_shadows}; {} gloss estimator, {rays}",
            self.gloss_estimator.name()
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::{Args, FromArgMatches};

    fn parse(flags: &[&str]) -> Result<RoughReflectionFlags, String> {
        let command = RoughReflectionFlags::augment_args(clap::Command::new("rough-reflection"));
        let matches = command
            .try_get_matches_from(std::iter::once("rough-reflection").chain(flags.iter().copied()))
            .map_err(|e| e.to_string())?;
        RoughReflectionFlags::from_arg_matches(&matches).map_err(|e| e.to_string())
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
