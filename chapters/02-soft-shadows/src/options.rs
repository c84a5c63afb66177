//! Chapter 2's own command-line flags.

use crate::{Estimator, LightSampling, SoftShadows};
use common::cli::Strategy;
use common::sampling::{ShadowJitter, ShadowPattern};

/// The most shadow rays per visible point and light accepted.
const MAX_SHADOW_RAYS: u32 = 1 << 16;

/// Flags of `soft-shadows`, after the shared ones.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct SoftShadowFlags {
    /// How points on rectangle lights are chosen: uniform by solid angle (default) or by area (the seed's).
    #[arg(long, value_enum, default_value_t)]
    pub light_sampling: LightSampling,
    /// Shadow rays per visible point and light, a perfect square k² (the seed's 16 = 4x4); default one per camera sample, stratified across the pixel.
    #[arg(long)]
    pub shadow_rays: Option<u32>,
    /// With --shadow-rays: a fresh jitter per shadow test (random_jitter, default) or one for the whole render (constant_jitter).
    #[arg(long, value_enum)]
    pub shadow_jitter: Option<ShadowJitter>,
}

impl SoftShadowFlags {
    /// The tracer these flags ask for, in a render seeded with `seed`.
    pub fn tracer(&self, seed: u64) -> Result<SoftShadows, String> {
        let estimator = match (self.shadow_rays, self.shadow_jitter) {
            (None, None) => Estimator::CameraSample,
            (None, Some(_)) => {
                return Err(
                    "--shadow-jitter needs --shadow-rays (the seed's scheme: --shadow-rays 16)"
                        .into(),
                );
            }
            (Some(rays), jitter) => {
                let k = rays.isqrt();
                if rays == 0 || rays > MAX_SHADOW_RAYS || k * k != rays {
                    return Err(format!(
                        "--shadow-rays must be a perfect square k² from 1 to {MAX_SHADOW_RAYS} (k x k cells on the light), got {rays}"
                    ));
                }
                Estimator::ShadowRays(ShadowPattern::new(jitter.unwrap_or_default(), k, seed))
            }
        };
        Ok(SoftShadows {
            light_sampling: self.light_sampling,
            estimator,
        })
    }
}

impl Strategy for SoftShadowFlags {
    /// The light sampling and the estimator, as the summary line names them.
    fn strategy(&self) -> Option<String> {
        let estimator = match self.shadow_rays {
            None => "one shadow ray per camera sample".to_string(),
            Some(rays) => format!(
                "{rays} shadow rays per point, {}",
                self.shadow_jitter.unwrap_or_default().name()
            ),
        };
        Some(format!(
            "{} light sampling, {estimator}",
            self.light_sampling.name()
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flags_name_the_strategy_they_select() {
        let default = SoftShadowFlags::default().strategy().unwrap();
        assert_eq!(
            default,
            "solid_angle light sampling, one shadow ray per camera sample"
        );
        let seed = SoftShadowFlags {
            light_sampling: LightSampling::Area,
            shadow_rays: Some(16),
            shadow_jitter: Some(ShadowJitter::ConstantJitter),
        };
        assert_eq!(
            seed.strategy().unwrap(),
            "area light sampling, 16 shadow rays per point, constant_jitter"
        );
    }
}
