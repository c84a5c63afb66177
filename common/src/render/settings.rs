//! Render settings and their limits (chapter 1).
//!
//! Settings come from a scene's `[render]` table and are overridden by the
//! command line; both paths go through [`RenderSettings::check`], so no
//! input can ask for an absurd image before anything is allocated.

use crate::light::LightSampling;
use crate::material::GlossEstimator;
use crate::sampling::{SamplerKind, SamplerOverrides, ShadowJitter};

/// The largest image width or height accepted.
pub const MAX_DIMENSION: u32 = 16_384;
/// The largest number of pixels accepted: a render's peak memory is about
/// 33 bytes per pixel (the film's mean and variance, and the image being
/// written; measured by `book/measure-memory.sh`), some 2.2 GB at the limit.
pub const MAX_PIXELS: u64 = 1 << 26;
/// The largest number of samples per pixel accepted.
pub const MAX_SPP: u32 = 1 << 16;
/// The deepest recursion accepted.
pub const MAX_DEPTH: u32 = 64;

/// How to render: image size, sampling and recursion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderSettings {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Samples per pixel: a perfect square `k²` for the samplers that tile
    /// the pixel with `k × k` strata, any number up to [`MAX_SPP`] otherwise.
    pub spp: u32,
    /// How the samples are placed.
    pub sampler: SamplerKind,
    /// Another kind for the dimensions of some purposes (none by default).
    pub sampler_overrides: SamplerOverrides,
    /// Maximum number of reflection and refraction bounces.
    pub max_depth: u32,
    /// Seed of the per-pixel random number generators.
    pub seed: u64,
    /// Chapter 2's choices, if the scene makes them (its flags override them).
    pub soft_shadows: SoftShadowSettings,
    /// Chapter 3's choices, if the scene makes them (its flags override them).
    pub gloss: GlossSettings,
    /// Chapter 5's choices, if the scene makes them (its flags override them).
    pub motion: MotionSettings,
    /// Chapter 4's lens positions per pixel in a fixed pattern, if the
    /// scene asks for them (`--lens-samples` overrides it).
    pub lens_samples: Option<u32>,
    /// Adaptive sampling (`--adaptive-spp`): a pilot pass, then the rest of the
    /// samples where the pilot was noisy (`render::adaptive`).
    pub adaptive_spp: bool,
}

/// The most shadow rays per visible point and light accepted.
pub const MAX_SHADOW_RAYS: u32 = 1 << 16;

/// Chapter 2's strategy, as a scene's `[render]` table or chapter 2's flags
/// choose it: each field `None` leaves the choice to the defaults.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SoftShadowSettings {
    /// How points on rectangle lights are chosen.
    pub light_sampling: Option<LightSampling>,
    /// Shadow rays per visible point and light, a perfect square.
    pub shadow_rays: Option<u32>,
    /// How those shadow rays are jittered.
    pub shadow_jitter: Option<ShadowJitter>,
}

impl SoftShadowSettings {
    /// Each of `self`'s choices, or else `fallback`'s (the command line's
    /// over the scene's).
    pub fn or(self, fallback: Self) -> Self {
        Self {
            light_sampling: self.light_sampling.or(fallback.light_sampling),
            shadow_rays: self.shadow_rays.or(fallback.shadow_rays),
            shadow_jitter: self.shadow_jitter.or(fallback.shadow_jitter),
        }
    }

    /// Checks that the choices make sense together.
    pub fn check(&self) -> Result<(), String> {
        match (self.shadow_rays, self.shadow_jitter) {
            (None, Some(_)) => Err(
                "shadow_jitter (--shadow-jitter) needs shadow_rays (--shadow-rays): the jitter \
                 is that of the k x k shadow rays, as in the 2005 project's --shadow-rays 16"
                    .into(),
            ),
            (Some(rays), _)
                if rays == 0 || rays > MAX_SHADOW_RAYS || rays.isqrt().pow(2) != rays =>
            {
                Err(format!(
                    "shadow_rays (--shadow-rays) must be a perfect square k² from 1 to \
                     {MAX_SHADOW_RAYS} (k x k cells on the light), got {rays}"
                ))
            }
            _ => Ok(()),
        }
    }
}

/// The most gloss rays per rough hit accepted.
pub const MAX_GLOSS_RAYS: u32 = 1 << 16;

/// Chapter 3's strategy, as a scene's `[render]` table or chapter 3's flags
/// choose it: each field `None` leaves the choice to the defaults.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct GlossSettings {
    /// How rough lobes are sampled.
    pub estimator: Option<GlossEstimator>,
    /// Lobe rays per rough hit, a perfect square; `None` for one per camera
    /// sample.
    pub rays: Option<u32>,
}

impl GlossSettings {
    /// Each of `self`'s choices, or else `fallback`'s (the command line's
    /// over the scene's).
    pub fn or(self, fallback: Self) -> Self {
        Self {
            estimator: self.estimator.or(fallback.estimator),
            rays: self.rays.or(fallback.rays),
        }
    }

    /// Checks that the number of rays is a perfect square in range.
    pub fn check(&self) -> Result<(), String> {
        match self.rays {
            Some(rays) if rays == 0 || rays > MAX_GLOSS_RAYS || rays.isqrt().pow(2) != rays => {
                Err(format!(
                    "gloss_rays (--gloss-rays) must be a perfect square k² from 1 to \
                     {MAX_GLOSS_RAYS} (k x k cells of the lobe), got {rays}"
                ))
            }
            _ => Ok(()),
        }
    }
}

// ANCHOR: time_scheme
/// How chapter 5 gives the samples of a pixel their instants
/// (`--time-scheme`, or `time_scheme` in `[render]`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum TimeScheme {
    /// From the render sampler's own time dimension, permuted and jittered
    /// per pixel (or scrambled, for sobol).
    #[default]
    Decorrelated,
    /// The 2005 project's: sample `i` (sub-pixel `i`) takes time slice
    /// `σ(i)`, with the same slices and jitter in every pixel.
    // Also `shared-pattern`, as command-line words are spelt.
    #[value(alias = "shared-pattern")]
    SharedPattern,
}
// ANCHOR_END: time_scheme

impl TimeScheme {
    /// The name used on the command line and in scene files.
    pub fn name(self) -> &'static str {
        match self {
            TimeScheme::Decorrelated => "decorrelated",
            TimeScheme::SharedPattern => "shared_pattern",
        }
    }

    /// The sampler kind of the time dimension under this scheme, if not
    /// the render's: the shared pattern is the fixed-pattern sampler, which
    /// draws the same strata and jitter in every pixel.
    pub fn time_sampler(self) -> Option<SamplerKind> {
        match self {
            TimeScheme::Decorrelated => None,
            TimeScheme::SharedPattern => Some(SamplerKind::FixedPattern),
        }
    }
}

/// Chapter 5's strategy, as a scene's `[render]` table or chapter 5's flags
/// choose it: each field `None` leaves the choice to the defaults.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MotionSettings {
    /// Distinct instants per pixel, `1..=spp`; default one per sample.
    pub time_samples: Option<u32>,
    /// How the instants are given to the samples.
    pub time_scheme: Option<TimeScheme>,
}

impl MotionSettings {
    /// Each of `self`'s choices, or else `fallback`'s (the command line's
    /// over the scene's).
    pub fn or(self, fallback: Self) -> Self {
        Self {
            time_samples: self.time_samples.or(fallback.time_samples),
            time_scheme: self.time_scheme.or(fallback.time_scheme),
        }
    }

    /// Checks the choices against the render's samples per pixel.
    pub fn check(&self, spp: u32) -> Result<(), String> {
        match self.time_samples {
            Some(samples) if samples == 0 || samples > spp => Err(format!(
                "time_samples (--time-samples) must be from 1 to the samples per pixel \
                 ({spp}): each sample takes one instant, got {samples}"
            )),
            _ => Ok(()),
        }
    }
}

/// The most lens positions per pixel accepted (chapter 4).
pub const MAX_LENS_SAMPLES: u32 = 1 << 16;

/// Checks chapter 4's fixed pattern of `lens_samples` positions per pixel
/// against the render's `spp`: camera sample `i` takes position
/// `i mod lens_samples`, so only a multiple of the pattern covers the lens.
pub fn check_lens_samples(lens_samples: Option<u32>, spp: u32) -> Result<(), String> {
    let Some(samples) = lens_samples else {
        return Ok(());
    };
    if samples == 0 || samples > MAX_LENS_SAMPLES || samples.isqrt().pow(2) != samples {
        return Err(format!(
            "lens_samples (--lens-samples) must be a perfect square k² from 1 to \
             {MAX_LENS_SAMPLES} (k x k cells of the lens), got {samples}"
        ));
    }
    if !spp.is_multiple_of(samples) {
        return Err(format!(
            "spp must be a multiple of lens_samples (--lens-samples) so that every one of \
             the {samples} lens positions is used equally often, got spp {spp}"
        ));
    }
    Ok(())
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self {
            width: 320,
            height: 240,
            spp: 16,
            sampler: SamplerKind::Stratified,
            sampler_overrides: SamplerOverrides::NONE,
            max_depth: 5,
            seed: 0,
            soft_shadows: SoftShadowSettings::default(),
            gloss: GlossSettings::default(),
            motion: MotionSettings::default(),
            lens_samples: None,
            adaptive_spp: false,
        }
    }
}

/// The values the whole-number setting `name` allows, in words, as its own
/// check gives them: for the messages that refuse a value of the wrong
/// type (`spp = -1`, `spp = 1.5`, `--spp 99999999999`) before that check
/// can run. `None` for any other name.
pub fn allowed_values(name: &str) -> Option<String> {
    Some(match name {
        "width" | "height" => format!("a whole number from 1 to {MAX_DIMENSION}"),
        "spp" => format!("a whole number from 1 to {MAX_SPP}"),
        "max_depth" => format!("a whole number from 0 to {MAX_DEPTH}"),
        "shadow_rays" => format!("a perfect square from 1 to {MAX_SHADOW_RAYS}"),
        "gloss_rays" => format!("a perfect square from 1 to {MAX_GLOSS_RAYS}"),
        "lens_samples" => format!("a perfect square from 1 to {MAX_LENS_SAMPLES}"),
        "time_samples" => "a whole number from 1 to the samples per pixel".to_string(),
        _ => return None,
    })
}

impl RenderSettings {
    /// Checks every limit; the error names the setting and what is allowed.
    pub fn check(&self) -> Result<(), String> {
        for (name, value) in [("width", self.width), ("height", self.height)] {
            if value == 0 || value > MAX_DIMENSION {
                return Err(format!(
                    "{name} must be between 1 and {MAX_DIMENSION} pixels, got {value}"
                ));
            }
        }
        let pixels = self.width as u64 * self.height as u64;
        if pixels > MAX_PIXELS {
            return Err(format!(
                "{}x{} is {pixels} pixels, more than the limit of {MAX_PIXELS}",
                self.width, self.height
            ));
        }
        if self.spp == 0 || self.spp > MAX_SPP {
            return Err(format!(
                "spp must be between 1 and {MAX_SPP}, got {}",
                self.spp
            ));
        }
        let tiled = self.tiled_kind();
        if let Some(kind) = tiled
            && self.strata_per_axis().pow(2) != self.spp
        {
            return Err(format!(
                "spp must be a perfect square (1, 4, 9, 16, 25, ...) so that k x k strata tile \
                 the pixel, got {} (for the {kind} sampler; independent and sobol take any spp)",
                self.spp
            ));
        }
        if self.max_depth > MAX_DEPTH {
            return Err(format!(
                "max_depth must be at most {MAX_DEPTH}, got {}",
                self.max_depth
            ));
        }
        self.soft_shadows.check()?;
        self.gloss.check()?;
        if self.adaptive_spp
            && let Some(setting) = self.uniform_spp_needed_by()
        {
            return Err(format!(
                "adaptive_spp (--adaptive-spp) gives each pixel its own number of samples, \
                 so it cannot be combined with {setting}"
            ));
        }
        check_lens_samples(self.lens_samples, self.spp)
    }

    // ANCHOR: uniform_spp_needed_by
    /// The setting, if any, that needs every pixel to take the render's own
    /// spp, and so rules out adaptive sampling: both cycle a fixed set of
    /// values by sample index, laid out for the render's spp, and a pixel's
    /// adaptive count is another number.
    pub fn uniform_spp_needed_by(&self) -> Option<&'static str> {
        if self.lens_samples.is_some() {
            return Some("lens_samples (--lens-samples)");
        }
        // One instant per sample (time_samples = spp) is the default.
        if self.motion.time_samples.is_some_and(|n| n != self.spp) {
            return Some("time_samples (--time-samples)");
        }
        None
    }
    // ANCHOR_END: uniform_spp_needed_by

    /// The first sampler kind in use that tiles the pixel with `k × k`
    /// strata, if any: then every pixel's count must be a perfect square.
    fn tiled_kind(&self) -> Option<crate::sampling::SamplerKind> {
        std::iter::once(self.sampler)
            .chain(self.sampler_overrides.kinds())
            .find(|kind| kind.needs_square_spp())
    }

    /// True if a sampler in use needs a perfect square spp.
    pub fn needs_square_spp(&self) -> bool {
        self.tiled_kind().is_some()
    }

    /// `k` for `spp = k²` (rounded down for other values).
    pub fn strata_per_axis(&self) -> u32 {
        self.spp.isqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn adaptive_sampling_refuses_the_fixed_per_sample_patterns() {
        let adaptive = RenderSettings {
            adaptive_spp: true,
            ..RenderSettings::default()
        };
        assert!(adaptive.check().is_ok());
        let lens = RenderSettings {
            lens_samples: Some(4),
            ..adaptive
        };
        assert!(
            lens.check()
                .unwrap_err()
                .contains("lens_samples (--lens-samples)")
        );
        let mut time = adaptive;
        time.motion.time_samples = Some(4);
        assert!(
            time.check()
                .unwrap_err()
                .contains("time_samples (--time-samples)")
        );
    }

    #[test]
    fn limits_are_enforced_with_named_settings() {
        let ok = RenderSettings::default();
        assert!(ok.check().is_ok());
        let cases = [
            (RenderSettings { width: 0, ..ok }, "width"),
            (
                RenderSettings {
                    height: MAX_DIMENSION + 1,
                    ..ok
                },
                "height",
            ),
            (
                RenderSettings {
                    width: MAX_DIMENSION,
                    height: MAX_DIMENSION,
                    ..ok
                },
                "pixels",
            ),
            (RenderSettings { spp: 0, ..ok }, "spp"),
            (RenderSettings { spp: 10, ..ok }, "perfect square"),
            (
                RenderSettings {
                    spp: 10,
                    sampler: SamplerKind::FixedPattern,
                    ..ok
                },
                "fixed_pattern sampler",
            ),
            (
                RenderSettings {
                    spp: MAX_SPP + 1,
                    sampler: SamplerKind::Sobol,
                    ..ok
                },
                "spp must be between 1 and 65536",
            ),
            (
                RenderSettings {
                    max_depth: 1000,
                    ..ok
                },
                "max_depth",
            ),
        ];
        for (settings, expected) in cases {
            let message = settings.check().unwrap_err();
            assert!(
                message.contains(expected),
                "{message:?} should mention {expected:?}"
            );
        }
    }

    #[test]
    fn independent_and_sobol_take_any_spp() {
        for sampler in [SamplerKind::Independent, SamplerKind::Sobol] {
            for spp in [1, 2, 3, 10, 1000, MAX_SPP] {
                let settings = RenderSettings {
                    spp,
                    sampler,
                    ..RenderSettings::default()
                };
                assert!(settings.check().is_ok(), "{sampler} at {spp} spp");
            }
        }
    }
}
