//! Chapter 5's own command-line flags, after the earlier chapters'
//! (chapter 5).

use crate::{MotionBlur, TimeScheme};
use common::cli::Strategy;
use common::render::{MotionSettings, RenderSettings};
use depth_of_field::DepthOfFieldFlags;

/// Flags of `motion-blur`, after the shared ones.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct MotionBlurFlags {
    /// Chapter 4's flags (and through them the earlier chapters'), whose effects this chapter keeps.
    #[command(flatten)]
    pub depth_of_field: DepthOfFieldFlags,
    /// How the samples of a pixel get their instants: decorrelated (default: the sampler's own time dimension, per pixel) or shared_pattern (the 2005 project's: sub-pixel i takes time slice σ(i), the same in every pixel).
    #[arg(long, value_enum)]
    pub time_scheme: Option<TimeScheme>,
    /// Distinct instants per pixel, from 1 to spp (sample i takes instant i mod N); default one per sample.
    #[arg(long, value_parser = common::cli::usage::setting_number("time_samples"))]
    pub time_samples: Option<u32>,
}

impl MotionBlurFlags {
    /// Chapter 5's choices: these flags, else the scene's `[render]` table.
    pub fn choices(&self, settings: &RenderSettings) -> MotionSettings {
        let flags = MotionSettings {
            time_samples: self.time_samples,
            time_scheme: self.time_scheme,
        };
        flags.or(settings.motion)
    }

    /// The render settings with this chapter's choices (so that their
    /// check sees `--time-samples` beside `--adaptive-spp`) and the earlier
    /// chapters' sampler choices applied (chapter 4's lens sampler); the
    /// time scheme's sampler is applied by [`crate::render_with`].
    pub fn settings(&self, settings: &RenderSettings) -> Result<RenderSettings, String> {
        let settings = RenderSettings {
            motion: self.choices(settings),
            ..*settings
        };
        self.depth_of_field.settings(&settings)
    }

    /// The tracer these flags (and the scene's settings) ask for.
    pub fn tracer(&self, settings: &RenderSettings) -> Result<MotionBlur, String> {
        let choices = self.choices(settings);
        choices.check(settings.spp)?;
        let tracer = MotionBlur {
            depth_of_field: self.depth_of_field.tracer(settings)?,
            // One instant per sample is the default, drawn as such.
            time_samples: choices
                .time_samples
                .filter(|&samples| samples != settings.spp),
            time_scheme: choices.time_scheme.unwrap_or_default(),
        };
        tracer
            .settings(settings)
            .check()
            .map_err(|message| format!("--time-scheme {}: {message}", tracer.time_scheme.name()))?;
        Ok(tracer)
    }
}

impl Strategy for MotionBlurFlags {
    /// The time choices and chapter 4's lens choices ([`MotionBlurFlags::settings`]).
    fn adjust_settings(&self, settings: &RenderSettings) -> Result<RenderSettings, String> {
        self.settings(settings)
    }

    /// The earlier chapters' strategy and the time scheme, as the summary
    /// names them.
    fn strategy(&self, settings: &RenderSettings) -> Option<String> {
        let choices = self.choices(settings);
        let previous = self.depth_of_field.strategy(settings).unwrap_or_default();
        let time = format!("time: {}", choices.time_scheme.unwrap_or_default().name());
        Some(match choices.time_samples {
            Some(samples) if samples != settings.spp => {
                format!("{previous}; {time}, {samples} instants per pixel")
            }
            _ => format!("{previous}; {time}"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::sampling::SamplerKind;

    fn parse(flags: &[&str]) -> MotionBlurFlags {
        common::check::parse_flags("motion-blur", flags)
    }

    #[test]
    fn the_flags_make_the_tracer_and_the_time_sampler() {
        let settings = RenderSettings::default();
        let default = parse(&[]).tracer(&settings).unwrap();
        assert_eq!(default, MotionBlur::default());
        assert_eq!(default.settings(&settings), settings);
        let seed = parse(&["--time-scheme", "shared_pattern", "--time-samples", "4"])
            .tracer(&settings)
            .unwrap();
        assert_eq!(seed.time_scheme, TimeScheme::SharedPattern);
        assert_eq!(seed.time_samples, Some(4));
        assert_eq!(
            seed.settings(&settings).sampler_overrides.time,
            Some(SamplerKind::FixedPattern)
        );
        // One instant per sample is the default, however it is asked for.
        let all = parse(&["--time-samples", "16"]).tracer(&settings).unwrap();
        assert_eq!(all.time_samples, None);
    }

    #[test]
    fn the_scene_chooses_unless_a_flag_does() {
        let settings = RenderSettings {
            motion: MotionSettings {
                time_samples: Some(2),
                time_scheme: Some(TimeScheme::SharedPattern),
            },
            ..RenderSettings::default()
        };
        let from_scene = parse(&[]).tracer(&settings).unwrap();
        assert_eq!(from_scene.time_samples, Some(2));
        assert_eq!(from_scene.time_scheme, TimeScheme::SharedPattern);
        let overridden = parse(&["--time-scheme", "decorrelated"])
            .tracer(&settings)
            .unwrap();
        assert_eq!(overridden.time_scheme, TimeScheme::Decorrelated);
        assert_eq!(overridden.time_samples, Some(2));
    }

    #[test]
    fn time_samples_given_as_a_flag_are_refused_with_adaptive_spp() {
        // Instants cycled by sample index need the same count in every pixel.
        let adaptive = RenderSettings {
            adaptive_spp: true,
            ..RenderSettings::default()
        };
        let message = parse(&["--time-samples", "4"])
            .settings(&adaptive)
            .unwrap_err();
        assert!(
            message.contains("--adaptive-spp") && message.contains("--time-samples"),
            "{message}"
        );
        // One instant per sample, the default, is no cycle.
        assert!(parse(&["--time-samples", "16"]).settings(&adaptive).is_ok());
        assert!(
            parse(&["--time-samples", "4"])
                .settings(&RenderSettings::default())
                .is_ok()
        );
    }

    #[test]
    fn bad_choices_are_refused_with_what_is_expected() {
        let settings = RenderSettings::default();
        for samples in ["0", "17"] {
            let message = parse(&["--time-samples", samples])
                .tracer(&settings)
                .unwrap_err();
            assert!(
                message.contains("--time-samples") && message.contains(samples),
                "{message}"
            );
        }
        // The shared pattern tiles the pixel: independent at 10 spp cannot.
        let odd = RenderSettings {
            spp: 10,
            sampler: SamplerKind::Independent,
            ..settings
        };
        let message = parse(&["--time-scheme", "shared_pattern"])
            .tracer(&odd)
            .unwrap_err();
        assert!(message.contains("perfect square"), "{message}");
    }
}
