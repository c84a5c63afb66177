//! The line a chapter's binary prints after a render (chapter 1).
//!
//! By default it is short: the image, the samples and the strategy that
//! made them, the time and the ray rate. `--stats` adds the rays cast by
//! kind, which the book quotes to show where a chapter's time goes.

use crate::render::{Render, RenderSettings};
use std::path::Path;
use std::time::Duration;

/// A chapter's flags, as the shared code sees them: the strategy they
/// select, so that the summary names what actually ran without the shared
/// code knowing any chapter's tracer, and the render settings they change.
pub trait Strategy {
    /// The strategy in a few words, in the flags' terms (chapter 2:
    /// "light: solid_angle"), or `None` for a chapter that offers no
    /// choice.
    fn strategy(&self, settings: &RenderSettings) -> Option<String>;

    /// `settings` with the flags' own render settings applied (chapter 4's
    /// `--lens-samples`, say), checked; unchanged for flags that set none.
    /// Applied before the chapter's sampling defaults, which give way to
    /// what the flags set.
    fn adjust_settings(&self, settings: &RenderSettings) -> Result<RenderSettings, String> {
        Ok(*settings)
    }
}

/// What the summary line reports.
#[derive(Clone, Copy, Debug)]
pub struct Summary<'a> {
    /// The binary's name.
    pub chapter: &'a str,
    /// The settings the render used.
    pub settings: &'a RenderSettings,
    /// The chapter's strategy, if it has a choice of one.
    pub strategy: Option<&'a str>,
    /// Worker threads.
    pub threads: usize,
    /// Wall-clock time of the render.
    pub elapsed: Duration,
    /// The render, for its ray counts.
    pub render: &'a Render,
    /// The image written.
    pub output: &'a Path,
}

impl Summary<'_> {
    /// The line, with the rays by kind if `stats`.
    pub fn line(&self, stats: bool) -> String {
        let settings = self.settings;
        let rays = &self.render.rays;
        let seconds = self.elapsed.as_secs_f64();
        let threads = if self.threads == 1 {
            "1 thread".to_string()
        } else {
            format!("{} threads", self.threads)
        };
        let strategy = self
            .strategy
            .map(|text| format!("; {text}"))
            .unwrap_or_default();
        let breakdown = if stats {
            format!(
                "; rays: {} camera, {} shadow, {} reflection, {} refraction = {}",
                rays.camera,
                rays.shadow,
                rays.reflection,
                rays.refraction,
                rays.total()
            )
        } else {
            String::new()
        };
        // A pixel's count varies under --adaptive-spp; spp is then the mean.
        let adaptive = if settings.adaptive_spp {
            ", adaptive spp"
        } else {
            ""
        };
        format!(
            "{}: {}x{} at {} spp ({} sampler{adaptive}{strategy}) on {threads} in {seconds:.3} s, \
             {:.2} Mrays/s{breakdown}; wrote {}",
            self.chapter,
            settings.width,
            settings.height,
            settings.spp,
            settings.sampler,
            rays.total() as f64 / seconds.max(1e-9) / 1e6,
            crate::printable::printable_path(self.output)
        )
    }
}

/// The warnings a render's repaired samples call for, one line each
/// (none for an ordinary scene): see [`crate::film::SampleRepairs`].
pub fn repair_warnings(render: &Render, settings: &RenderSettings) -> Vec<String> {
    let samples = u64::from(settings.width) * u64::from(settings.height) * u64::from(settings.spp);
    let repairs = &render.repairs;
    let mut warnings = Vec::new();
    if repairs.saturated > 0 {
        warnings.push(format!(
            "warning: {} of {samples} samples were brighter than a 32-bit float holds ({:.1e}) \
             and were saturated to it: the scene's light is too strong for f32 somewhere (a \
             strong light close to a surface, or radiances that add up past the limit)",
            repairs.saturated,
            f32::MAX
        ));
    }
    if repairs.undefined > 0 {
        warnings.push(format!(
            "warning: {} of {samples} samples had no defined value (NaN) and were made black",
            repairs.undefined
        ));
    }
    warnings
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::film::Film;
    use crate::math::Vec3A;
    use crate::sampling::SamplerKind;

    #[test]
    fn repaired_samples_are_warned_of_and_an_ordinary_render_is_not() {
        let settings = RenderSettings {
            width: 2,
            height: 1,
            spp: 4,
            ..RenderSettings::default()
        };
        let mut render = Render {
            film: Film::black(2, 1),
            rays: Default::default(),
            repairs: Default::default(),
            sample_counts: None,
        };
        assert!(repair_warnings(&render, &settings).is_empty());
        render.repairs.saturated = 3;
        render.repairs.undefined = 1;
        let warnings = repair_warnings(&render, &settings);
        assert_eq!(warnings.len(), 2, "{warnings:?}");
        assert!(
            warnings[0].starts_with("warning: 3 of 8 samples were brighter than"),
            "{warnings:?}"
        );
        assert!(
            warnings[1].starts_with("warning: 1 of 8 samples had no defined value"),
            "{warnings:?}"
        );
    }

    #[test]
    fn the_summary_is_short_names_the_strategy_and_counts_rays_on_request() {
        let settings = RenderSettings {
            sampler: SamplerKind::FixedPattern,
            ..RenderSettings::default()
        };
        let mut render = Render {
            film: Film {
                width: 1,
                height: 1,
                pixels: vec![Vec3A::ZERO],
                variance: vec![Vec3A::ZERO],
            },
            rays: Default::default(),
            repairs: Default::default(),
            sample_counts: None,
        };
        render.rays.camera = 3_000_000;
        render.rays.shadow = 1_000_000;
        let summary = Summary {
            chapter: "soft-shadows",
            settings: &settings,
            strategy: Some("light: area"),
            threads: 2,
            elapsed: Duration::from_secs(2),
            render: &render,
            output: Path::new("out.png"),
        };
        let short = summary.line(false);
        assert_eq!(
            short,
            "soft-shadows: 320x240 at 16 spp (fixed_pattern sampler; light: area) \
             on 2 threads in 2.000 s, 2.00 Mrays/s; wrote out.png"
        );
        let long = summary.line(true);
        assert!(
            long.contains(
                "; rays: 3000000 camera, 1000000 shadow, 0 reflection, 0 refraction = 4000000;"
            ),
            "{long}"
        );
        let plain = Summary {
            strategy: None,
            ..summary
        };
        assert!(plain.line(false).contains("(fixed_pattern sampler) on"));
        let adaptive_settings = RenderSettings {
            adaptive_spp: true,
            ..settings
        };
        let adaptive = Summary {
            settings: &adaptive_settings,
            ..summary
        };
        let line = adaptive.line(false);
        assert!(
            line.contains("at 16 spp (fixed_pattern sampler, adaptive spp; light: area) on"),
            "{line}"
        );
    }
}
