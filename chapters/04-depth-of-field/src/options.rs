//! Chapter 4's own command-line flags, after chapter 3's (chapter 4).

use crate::{DepthOfField, LensOverride, LensSamples};
use common::camera::ApertureShape;
use common::cli::Strategy;
use common::render::{RenderSettings, check_lens_samples};
use common::sampling::{SamplerKind, SamplerOverrides};
use rough_reflection::RoughReflectionFlags;

/// The largest aperture radius or focus distance accepted, in metres (the
/// scene's largest length).
const MAX_LENGTH: f32 = 1e12;

/// Flags of `depth-of-field`, after the shared ones.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct DepthOfFieldFlags {
    /// Chapter 3's flags (and through them chapter 2's), whose effects this chapter keeps.
    #[command(flatten)]
    pub rough_reflection: RoughReflectionFlags,
    /// Lens positions per pixel in a fixed k x k pattern, a perfect square dividing spp (the 2005 project's 16 = 4x4); default one point per camera sample from the sampler's lens dimension. Overrides the scene's [render] lens_samples.
    #[arg(long, value_parser = common::cli::usage::setting_number("lens_samples"))]
    pub lens_samples: Option<u32>,
    /// How the lens points are placed, if not as the render's --sampler; overrides the scene's [render] lens_sampler.
    #[arg(long, value_enum)]
    pub lens_sampler: Option<SamplerKind>,
    /// Thin-lens aperture radius in metres (0 is a pinhole); replaces the scene's lens by a thin lens.
    #[arg(long, value_parser = common::cli::usage::real_number::<f32>)]
    pub aperture_radius: Option<f32>,
    /// Thin-lens distance to the plane of focus in metres, along the view axis; replaces the scene's lens by a thin lens.
    #[arg(long, value_parser = common::cli::usage::real_number::<f32>)]
    pub focus_distance: Option<f32>,
    /// Thin-lens aperture shape; replaces the scene's lens by a thin lens.
    #[arg(long, value_enum)]
    pub aperture: Option<ApertureShape>,
}

impl DepthOfFieldFlags {
    /// The render settings with these flags' sampler choices applied: the
    /// lens sampler and the lens samples, checked against the spp.
    pub fn settings(&self, settings: &RenderSettings) -> Result<RenderSettings, String> {
        let settings = RenderSettings {
            sampler_overrides: SamplerOverrides {
                lens: self.lens_sampler.or(settings.sampler_overrides.lens),
                ..settings.sampler_overrides
            },
            lens_samples: self.lens_samples.or(settings.lens_samples),
            ..*settings
        };
        settings.check()?;
        Ok(settings)
    }

    /// The tracer these flags (and the scene's settings) ask for.
    pub fn tracer(&self, settings: &RenderSettings) -> Result<DepthOfField, String> {
        let lens_samples = self.lens_samples.or(settings.lens_samples);
        check_lens_samples(lens_samples, settings.spp)?;
        let lens_samples = match lens_samples {
            None => LensSamples::Sampler,
            Some(samples) => LensSamples::Pattern {
                strata_per_axis: samples.isqrt(),
            },
        };
        for (flag, value, zero) in [
            ("--aperture-radius", self.aperture_radius, true),
            ("--focus-distance", self.focus_distance, false),
        ] {
            if let Some(value) = value
                && !(value.is_finite()
                    && value <= MAX_LENGTH
                    && (value > 0.0 || zero && value == 0.0))
            {
                let least = if zero { "0 (a pinhole)" } else { "above 0" };
                return Err(format!(
                    "{flag} is a length in metres and must be {least} up to {MAX_LENGTH:e}, got {}",
                    common::printable::number(value)
                ));
            }
        }
        Ok(DepthOfField {
            rough_reflection: self.rough_reflection.tracer(settings)?,
            lens_samples,
            lens_override: LensOverride {
                aperture_radius: self.aperture_radius,
                focus_distance: self.focus_distance,
                aperture: self.aperture,
            },
        })
    }
}

impl Strategy for DepthOfFieldFlags {
    /// The lens sampler and the lens samples ([`DepthOfFieldFlags::settings`]).
    fn adjust_settings(&self, settings: &RenderSettings) -> Result<RenderSettings, String> {
        self.settings(settings)
    }

    /// Chapter 3's strategy and where the lens points come from.
    fn strategy(&self, settings: &RenderSettings) -> Option<String> {
        let lens = match self.lens_samples.or(settings.lens_samples) {
            None => {
                let kind = self
                    .lens_sampler
                    .or(settings.sampler_overrides.lens)
                    .unwrap_or(settings.sampler);
                format!("lens: {kind} sampler")
            }
            Some(samples) => format!("lens: {samples} positions per pixel"),
        };
        let rough = self.rough_reflection.strategy(settings).unwrap_or_default();
        Some(format!("{rough}; {lens}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(flags: &[&str]) -> Result<DepthOfFieldFlags, String> {
        common::check::try_parse_flags("depth-of-field", flags)
    }

    #[test]
    fn the_flags_make_the_tracer() {
        let settings = RenderSettings::default();
        let default = parse(&[]).unwrap().tracer(&settings).unwrap();
        assert_eq!(default, DepthOfField::default());
        let seed = parse(&["--lens-samples", "16", "--aperture-radius", "0.1"])
            .unwrap()
            .tracer(&settings)
            .unwrap();
        assert_eq!(
            seed.lens_samples,
            LensSamples::Pattern { strata_per_axis: 4 }
        );
        assert_eq!(seed.lens_override.aperture_radius, Some(0.1));
        let scene_samples = RenderSettings {
            lens_samples: Some(4),
            ..settings
        };
        let from_scene = parse(&[]).unwrap().tracer(&scene_samples).unwrap();
        assert_eq!(
            from_scene.lens_samples,
            LensSamples::Pattern { strata_per_axis: 2 }
        );
        let with_sampler = parse(&["--lens-sampler", "sobol"])
            .unwrap()
            .settings(&settings)
            .unwrap();
        assert_eq!(
            with_sampler.sampler_overrides.lens,
            Some(SamplerKind::Sobol)
        );
    }

    #[test]
    fn bad_lens_flags_are_refused_with_what_is_expected() {
        let settings = RenderSettings::default();
        for (flags, expected) in [
            (&["--lens-samples", "15"][..], "perfect square"),
            (&["--lens-samples", "0"], "perfect square"),
            (&["--lens-samples", "64"], "multiple of lens_samples"),
            (&["--aperture-radius", "-1"], "--aperture-radius"),
            (&["--aperture-radius", "inf"], "--aperture-radius"),
            // A value with a hyphen is the flag's, not a flag `-i` of its own.
            (&["--aperture-radius", "-inf"], "up to 1e12, got -inf"),
            (&["--focus-distance", "-nan"], "above 0 up to 1e12, got NaN"),
            (&["--focus-distance", "0"], "--focus-distance"),
            (&["--focus-distance", "1e13"], "--focus-distance"),
            // Repeated as written, not as 38 digits.
            (&["--focus-distance", "3e38"], "up to 1e12, got 3e38"),
        ] {
            let message = parse(flags).unwrap().tracer(&settings).unwrap_err();
            assert!(message.contains(expected), "{flags:?}: {message}");
        }
        // Beyond f32, a radius would read as infinity: refused as written.
        let message = parse(&["--aperture-radius", "1e40"]).unwrap_err();
        assert!(message.contains("1e40 is too large"), "{message}");
        let message = parse(&["--aperture", "hexagon"]).unwrap_err();
        assert!(message.contains("square"), "{message}");
        let message = parse(&["--lens-samples", "64"])
            .unwrap()
            .settings(&settings)
            .unwrap_err();
        assert!(message.contains("multiple"), "{message}");
    }
}
