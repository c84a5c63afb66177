//! Chapter 2's own command-line flags, which override the same choices in
//! the scene's `[render]` table.

use crate::{Estimator, LightSampling, SoftShadows};
use common::cli::Strategy;
use common::render::{RenderSettings, SoftShadowSettings};
use common::sampling::{ShadowJitter, ShadowPattern};

/// Flags of `soft-shadows`, after the shared ones.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct SoftShadowFlags {
    /// How points on rectangle lights are chosen: uniform by area (the 2005 project's), by solid angle, or adaptive (default: solid angle near a light, area far from it); overrides the scene.
    #[arg(long, value_enum)]
    pub light_sampling: Option<LightSampling>,
    /// Shadow rays per visible point and light, a perfect square k² (the 2005 project's 16 = 4x4); default one per camera sample, stratified across the pixel; overrides the scene.
    #[arg(long, value_parser = common::cli::usage::setting_number("shadow_rays"))]
    pub shadow_rays: Option<u32>,
    /// With --shadow-rays: a fresh jitter per shadow test (random_jitter, default) or one for the whole render (constant_jitter); overrides the scene.
    #[arg(long, value_enum)]
    pub shadow_jitter: Option<ShadowJitter>,
}

impl SoftShadowFlags {
    /// The choices of these flags, and the scene's where they make none.
    pub fn choices(&self, settings: &RenderSettings) -> SoftShadowSettings {
        let flags = SoftShadowSettings {
            light_sampling: self.light_sampling,
            shadow_rays: self.shadow_rays,
            shadow_jitter: self.shadow_jitter,
        };
        flags.or(settings.soft_shadows)
    }

    /// The tracer these flags and the scene's settings ask for.
    pub fn tracer(&self, settings: &RenderSettings) -> Result<SoftShadows, String> {
        let choices = self.choices(settings);
        choices.check()?;
        let estimator = match choices.shadow_rays {
            None => Estimator::CameraSample,
            Some(rays) => Estimator::ShadowRays(ShadowPattern::new(
                choices.shadow_jitter.unwrap_or_default(),
                rays.isqrt(),
                settings.seed,
            )),
        };
        Ok(SoftShadows {
            light_sampling: choices.light_sampling.unwrap_or_default(),
            estimator,
        })
    }
}

impl Strategy for SoftShadowFlags {
    /// The light sampling and the estimator, as the summary line names them.
    fn strategy(&self, settings: &RenderSettings) -> Option<String> {
        let choices = self.choices(settings);
        // In the flags' own words, and the ray count only where it is not
        // the default one per camera sample, so that the summary stays a
        // short line even when chapter 5 adds every later chapter's choice.
        let light = format!(
            "light: {}",
            choices.light_sampling.unwrap_or_default().name()
        );
        Some(match choices.shadow_rays {
            None => light,
            Some(rays) => format!(
                "{light}, {rays} shadow rays per point, {}",
                choices.shadow_jitter.unwrap_or_default().name()
            ),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flags_name_the_strategy_they_select() {
        let settings = RenderSettings::default();
        let default = SoftShadowFlags::default().strategy(&settings).unwrap();
        assert_eq!(default, "light: adaptive");
        let project = SoftShadowFlags {
            light_sampling: Some(LightSampling::Area),
            shadow_rays: Some(16),
            shadow_jitter: Some(ShadowJitter::ConstantJitter),
        };
        assert_eq!(
            project.strategy(&settings).unwrap(),
            "light: area, 16 shadow rays per point, constant_jitter"
        );
    }

    #[test]
    fn flags_override_the_scene_and_the_scene_fills_in_the_rest() {
        let settings = RenderSettings {
            soft_shadows: SoftShadowSettings {
                light_sampling: Some(LightSampling::Area),
                shadow_rays: Some(16),
                shadow_jitter: None,
            },
            ..RenderSettings::default()
        };
        let flags = SoftShadowFlags {
            light_sampling: Some(LightSampling::SolidAngle),
            ..SoftShadowFlags::default()
        };
        let tracer = flags.tracer(&settings).expect("valid choices");
        assert_eq!(tracer.light_sampling, LightSampling::SolidAngle);
        assert_eq!(
            tracer.estimator,
            Estimator::ShadowRays(ShadowPattern::new(ShadowJitter::RandomJitter, 4, 0))
        );
        let jitter_alone = SoftShadowFlags {
            shadow_jitter: Some(ShadowJitter::ConstantJitter),
            ..SoftShadowFlags::default()
        };
        let error = jitter_alone.tracer(&RenderSettings::default()).unwrap_err();
        assert!(error.contains("needs shadow_rays"), "{error}");
        let not_square = SoftShadowFlags {
            shadow_rays: Some(10),
            ..SoftShadowFlags::default()
        };
        let error = not_square.tracer(&settings).unwrap_err();
        assert!(error.contains("perfect square"), "{error}");
    }
}
