//! What a chapter's binary renders with when neither the scene nor the
//! command line says (chapter 1 sets the first defaults; chapter 2 changes
//! them).
//!
//! Chapter 1's binary places its samples the way chapter 1 teaches:
//! stratified, the same number in every pixel. From chapter 2 on, the
//! binaries default to what the measurements found fastest at equal error:
//! Owen-scrambled Sobol points (the "Sampling" appendix) with the samples
//! shared out where the image is noisy (the "Adaptive sampling" appendix).
//! In the peer tables of chapters 2 and 4's measured pages it reaches
//! Mitsuba 3's error in the least time of every configuration, or within a
//! few percent of it, and the reports of chapters 3 to 5 have it as a row.
//!
//! Each default gives way to an explicit choice: a scene's or the command
//! line's `sampler`, a scene's `adaptive_spp`, `--adaptive-spp` or
//! `--uniform-spp`, or a setting that needs every pixel to take the
//! render's own spp ([`RenderSettings::uniform_spp_needed_by`]),
//! such as chapter 4's `--lens-samples`. The summary line names what ran.

use super::RenderSettings;
use crate::sampling::SamplerKind;

// ANCHOR: sampling_defaults
/// A chapter binary's defaults for how samples are placed and counted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SamplingDefaults {
    /// The sampler of a scene that names none.
    pub sampler: SamplerKind,
    /// Whether the render samples adaptively unless told otherwise.
    pub adaptive_spp: bool,
}

impl SamplingDefaults {
    /// Chapter 1's: stratified, every pixel the same spp.
    pub const STRATIFIED_UNIFORM: Self = Self {
        sampler: SamplerKind::Stratified,
        adaptive_spp: false,
    };

    /// Chapters 2 to 5's: Sobol points, adaptive spp.
    pub const SOBOL_ADAPTIVE: Self = Self {
        sampler: SamplerKind::Sobol,
        adaptive_spp: true,
    };

    /// `settings` with adaptive sampling as `requested` (by the command
    /// line, else the scene: `Some(true)` for `--adaptive-spp`,
    /// `Some(false)` for `--uniform-spp`), or if nothing was, as these
    /// defaults say wherever no setting needs a uniform spp.
    pub fn apply(&self, settings: RenderSettings, requested: Option<bool>) -> RenderSettings {
        let adaptive_spp = match requested {
            Some(choice) => choice,
            None => self.adaptive_spp && settings.uniform_spp_needed_by().is_none(),
        };
        RenderSettings {
            adaptive_spp,
            ..settings
        }
    }
}
// ANCHOR_END: sampling_defaults

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn adaptive_sampling_is_the_default_only_where_it_can_run() {
        let plain = RenderSettings::default();
        let sobol = SamplingDefaults::SOBOL_ADAPTIVE;
        assert!(sobol.apply(plain, None).adaptive_spp);
        assert!(!sobol.apply(plain, Some(false)).adaptive_spp);
        assert!(
            !SamplingDefaults::STRATIFIED_UNIFORM
                .apply(plain, None)
                .adaptive_spp
        );
        assert!(
            SamplingDefaults::STRATIFIED_UNIFORM
                .apply(plain, Some(true))
                .adaptive_spp
        );

        // A fixed lens pattern needs every pixel at spp: the default gives
        // way, and the settings stay valid.
        let lens = RenderSettings {
            lens_samples: Some(4),
            ..plain
        };
        let resolved = sobol.apply(lens, None);
        assert!(!resolved.adaptive_spp);
        assert!(resolved.check().is_ok());
        // Asked for explicitly, the combination is refused by the check.
        let message = sobol.apply(lens, Some(true)).check().unwrap_err();
        assert!(message.contains("--lens-samples"), "{message}");
    }
}
