//! What each chapter's report measures: its scene and its strategies.

use super::measure::{Measurement, Strategy, quiet};
use common::render::{Progress, Render, RenderSettings, SamplingDefaults};
use common::sampling::SamplerKind;
use common::scene::Scene;

/// Says whether a strategy can run with some settings, and if not why.
pub type AcceptsFunction = Box<dyn Fn(&RenderSettings) -> Result<(), String>>;

/// A strategy and the settings it can run with.
pub struct ChapterStrategy {
    /// The strategy.
    pub strategy: Strategy,
    /// Whether it accepts these settings (e.g. stratified needs square spp).
    pub accepts: AcceptsFunction,
}

/// One chapter's report.
pub struct Chapter {
    /// Chapter number.
    pub number: u32,
    /// File name of the report.
    pub name: &'static str,
    /// Title of the table and plot.
    pub title: &'static str,
    /// Scene, relative to the workspace root.
    pub scene: &'static str,
    /// Image size of the report.
    pub size: (u32, u32),
    /// Renders the converged reference.
    pub reference: fn(&Scene, &RenderSettings) -> Render,
    /// The strategies compared.
    pub strategies: fn() -> Vec<ChapterStrategy>,
    /// The tables the chapter adds to its speed-against-error table.
    pub extras: fn(&ExtraInput) -> Result<Vec<ExtraTable>, String>,
}

/// What a chapter's extra tables are made from.
pub struct ExtraInput<'a> {
    /// The chapter's scene.
    pub scene: &'a Scene,
    /// The report's settings (size, seed), before the strategy's.
    pub settings: &'a RenderSettings,
    /// The speed-against-error measurements.
    pub rows: &'a [Measurement],
    /// Runs per timing.
    pub runs: usize,
    /// How the measurements were made, for the tables drawn from them.
    pub how: &'a str,
}

/// One extra table: written as `NAME-SUFFIX.md` and `NAME-SUFFIX.csv`.
pub struct ExtraTable {
    /// What follows the report's name in the file names.
    pub suffix: &'static str,
    /// The table as markdown, ready to include in the book.
    pub markdown: String,
    /// The same numbers as CSV.
    pub csv: String,
}

/// No extra tables.
fn no_extras(_: &ExtraInput) -> Result<Vec<ExtraTable>, String> {
    Ok(Vec::new())
}

/// Chapter 3's extra tables: the time each strategy takes to reach RMSE
/// 0.01 and 0.002, the cost against the depth limit, and the two biases of
/// the 2005 project's estimator where the exact answer is known.
fn chapter_3_extras(input: &ExtraInput) -> Result<Vec<ExtraTable>, String> {
    use super::{depth_cost, gloss_bias, time_to_error};
    let table = |suffix, (markdown, csv)| ExtraTable {
        suffix,
        markdown,
        csv,
    };
    Ok(vec![
        table(
            "time-to-error",
            time_to_error::table(input.rows, &[0.01, 0.002], input.how),
        ),
        table(
            "depth-cost",
            depth_cost::table(input.scene, input.settings, input.runs)?,
        ),
        table("ratio-bias", gloss_bias::ratio_bias_table()),
        table("region-bias", gloss_bias::region_bias_table()),
    ])
}

/// The chapter-1 strategies: the samplers, for anti-aliasing, and the two
/// best with adaptive samples per pixel (the "Adaptive sampling" appendix).
fn chapter_1_samplers() -> Vec<ChapterStrategy> {
    [
        ("independent", SamplerKind::Independent, false),
        ("fixed_pattern", SamplerKind::FixedPattern, false),
        ("stratified", SamplerKind::Stratified, false),
        ("sobol", SamplerKind::Sobol, false),
        ("stratified, adaptive spp", SamplerKind::Stratified, true),
        ("sobol, adaptive spp", SamplerKind::Sobol, true),
    ]
    .into_iter()
    .map(|(name, sampler, adaptive_spp)| {
        let render = quiet(whitted::render);
        let with = move |settings: &RenderSettings| RenderSettings {
            sampler,
            adaptive_spp,
            ..*settings
        };
        ChapterStrategy {
            strategy: Strategy::new(name, move |scene, settings| render(scene, &with(settings))),
            accepts: Box::new(move |settings| with(settings).check()),
        }
    })
    .collect()
}

/// The chapter-2 strategies: estimators x light sampling, with the
/// 2005 project's two 16-ray schemes.
fn chapter_2_light_sampling() -> Vec<ChapterStrategy> {
    use common::sampling::{ShadowJitter, ShadowPattern};
    use soft_shadows::{Estimator, LightSampling, SoftShadows};
    let per_point = |jitter, seed| Estimator::ShadowRays(ShadowPattern::new(jitter, 4, seed));
    let strategies: [(&str, LightSampling, Option<ShadowJitter>); 6] = [
        (
            "1 per sample, adaptive (default)",
            LightSampling::Adaptive,
            None,
        ),
        ("1 per sample, solid angle", LightSampling::SolidAngle, None),
        ("1 per sample, area", LightSampling::Area, None),
        (
            "16 per point, random jitter, area (2005 project)",
            LightSampling::Area,
            Some(ShadowJitter::RandomJitter),
        ),
        (
            "16 per point, constant jitter, area (2005 project)",
            LightSampling::Area,
            Some(ShadowJitter::ConstantJitter),
        ),
        (
            "16 per point, random jitter, solid angle",
            LightSampling::SolidAngle,
            Some(ShadowJitter::RandomJitter),
        ),
    ];
    strategies
        .into_iter()
        .map(|(name, light_sampling, jitter)| ChapterStrategy {
            strategy: Strategy::new(name, move |scene, settings| {
                let estimator = match jitter {
                    None => Estimator::CameraSample,
                    Some(jitter) => per_point(jitter, settings.seed),
                };
                let tracer = SoftShadows {
                    light_sampling,
                    estimator,
                };
                whitted::render_with(&tracer, scene, settings, Progress::Quiet)
            }),
            accepts: Box::new(|settings| settings.check()),
        })
        .chain(std::iter::once(ChapterStrategy {
            // The default with adaptive samples per pixel (the "Adaptive
            // sampling" appendix).
            strategy: Strategy::new("1 per sample, adaptive, adaptive spp", |scene, settings| {
                let settings = RenderSettings {
                    adaptive_spp: true,
                    ..*settings
                };
                soft_shadows::render(scene, &settings, Progress::Quiet)
            }),
            accepts: Box::new(|settings| {
                RenderSettings {
                    adaptive_spp: true,
                    ..*settings
                }
                .check()
            }),
        }))
        .collect()
}

/// A chapter-2 report: the light-sampling strategies on `scene`, at the
/// size of the peer measurement (Mitsuba 3 on the same set-up,
/// 320x240), so the figures compare.
fn soft_shadows_report(name: &'static str, title: &'static str, scene: &'static str) -> Chapter {
    Chapter {
        number: 2,
        name,
        title,
        scene,
        size: (320, 240),
        reference: |scene, settings| soft_shadows::render(scene, settings, Progress::Quiet),
        strategies: chapter_2_light_sampling,
        extras: no_extras,
    }
}

/// What the binaries of chapters 2 to 5 render with on a scene that names
/// no sampling (`SamplingDefaults::SOBOL_ADAPTIVE`): Sobol points and
/// adaptive spp, with the chapter's default tracer `render`. A row of its
/// own in the reports of chapters 3 to 5, so that each shows where the
/// default stands among the chapter's strategies.
fn binary_default(render: fn(&Scene, &RenderSettings, Progress) -> Render) -> ChapterStrategy {
    let with = |settings: &RenderSettings| {
        let defaults = SamplingDefaults::SOBOL_ADAPTIVE;
        let settings = RenderSettings {
            sampler: defaults.sampler,
            ..*settings
        };
        defaults.apply(settings, None)
    };
    ChapterStrategy {
        strategy: Strategy::new(
            "sobol, adaptive spp (the binary's default)",
            move |scene, settings| render(scene, &with(settings), Progress::Quiet),
        ),
        accepts: Box::new(move |settings| with(settings).check()),
    }
}

/// The chapter-3 strategies: each estimator in Cook's form, and the
/// splitting form with 16 rays per rough hit (at 1 and 4 spp only: its
/// cost grows as 16 to the number of rough hits along a path).
fn chapter_3_gloss() -> Vec<ChapterStrategy> {
    use rough_reflection::{GlossEstimator, GlossRays, RoughReflection};
    let split = GlossRays::Split { strata_per_axis: 4 };
    let strategies: [(&str, GlossEstimator, GlossRays); 5] = [
        (
            "importance, 1 per sample",
            GlossEstimator::Importance,
            GlossRays::CameraSample,
        ),
        (
            "uniform, 1 per sample",
            GlossEstimator::Uniform,
            GlossRays::CameraSample,
        ),
        (
            "seed, 1 per sample",
            GlossEstimator::Seed,
            GlossRays::CameraSample,
        ),
        ("importance, 16 per hit", GlossEstimator::Importance, split),
        ("seed, 16 per hit (2005)", GlossEstimator::Seed, split),
    ];
    strategies
        .into_iter()
        .map(|(name, estimator, gloss_rays)| ChapterStrategy {
            strategy: Strategy::new(name, move |scene, settings| {
                let tracer = RoughReflection {
                    estimator,
                    gloss_rays,
                    ..RoughReflection::default()
                };
                whitted::render_with(&tracer, scene, settings, Progress::Quiet)
            }),
            accepts: Box::new(move |settings| {
                settings.check()?;
                if gloss_rays != GlossRays::CameraSample && settings.spp > 4 {
                    return Err("16 rays per rough hit are measured up to 4 spp".into());
                }
                Ok(())
            }),
        })
        .chain(std::iter::once(binary_default(rough_reflection::render)))
        .collect()
}

/// The chapter-4 strategies: where the lens points come from, the
/// sampler's lens dimension of each kind (the rest of the path stratified)
/// or the 2005 project's fixed pattern of 16 positions (at spp a multiple
/// of 16).
fn chapter_4_lens() -> Vec<ChapterStrategy> {
    use common::sampling::SamplerOverrides;
    use depth_of_field::{DepthOfField, LensSamples};
    let lens_kind = |kind| SamplerOverrides {
        lens: Some(kind),
        ..SamplerOverrides::NONE
    };
    let strategies: [(&str, SamplerOverrides, LensSamples); 4] = [
        (
            "stratified lens points",
            SamplerOverrides::NONE,
            LensSamples::Sampler,
        ),
        (
            "sobol lens points",
            lens_kind(SamplerKind::Sobol),
            LensSamples::Sampler,
        ),
        (
            "independent lens points",
            lens_kind(SamplerKind::Independent),
            LensSamples::Sampler,
        ),
        (
            "16 fixed positions (2005)",
            SamplerOverrides::NONE,
            LensSamples::Pattern { strata_per_axis: 4 },
        ),
    ];
    strategies
        .into_iter()
        .map(|(name, overrides, lens_samples)| ChapterStrategy {
            strategy: Strategy::new(name, move |scene, settings| {
                let tracer = DepthOfField {
                    lens_samples,
                    ..DepthOfField::default()
                };
                let settings = RenderSettings {
                    sampler_overrides: overrides,
                    ..*settings
                };
                whitted::render_with(&tracer, scene, &settings, Progress::Quiet)
            }),
            accepts: Box::new(move |settings| {
                let lens_samples = match lens_samples {
                    LensSamples::Sampler => None,
                    LensSamples::Pattern { strata_per_axis } => Some(strata_per_axis.pow(2)),
                };
                RenderSettings {
                    sampler_overrides: overrides,
                    lens_samples,
                    ..*settings
                }
                .check()
            }),
        })
        .chain(std::iter::once(binary_default(depth_of_field::render)))
        .collect()
}

/// The chapter-5 strategies: decorrelated instants from each sampler,
/// the 2005 project's shared pattern, and one instant per pixel.
fn chapter_5_time() -> Vec<ChapterStrategy> {
    use motion_blur::{MotionBlur, TimeScheme};
    let strategies: [(&str, SamplerKind, TimeScheme, Option<u32>); 5] = [
        (
            "decorrelated, stratified",
            SamplerKind::Stratified,
            TimeScheme::Decorrelated,
            None,
        ),
        (
            "decorrelated, sobol",
            SamplerKind::Sobol,
            TimeScheme::Decorrelated,
            None,
        ),
        (
            "decorrelated, independent",
            SamplerKind::Independent,
            TimeScheme::Decorrelated,
            None,
        ),
        (
            "shared pattern (2005 project)",
            SamplerKind::Stratified,
            TimeScheme::SharedPattern,
            None,
        ),
        (
            "one instant per pixel",
            SamplerKind::Stratified,
            TimeScheme::Decorrelated,
            Some(1),
        ),
    ];
    strategies
        .into_iter()
        .map(|(name, sampler, time_scheme, time_samples)| {
            let tracer = MotionBlur {
                time_scheme,
                time_samples,
                ..MotionBlur::default()
            };
            let for_settings = move |settings: &RenderSettings| RenderSettings {
                sampler,
                ..*settings
            };
            let accepted = tracer.clone();
            ChapterStrategy {
                strategy: Strategy::new(name, move |scene, settings| {
                    let settings = for_settings(settings);
                    motion_blur::render_with(&tracer, scene, &settings, Progress::Quiet)
                }),
                accepts: Box::new(move |settings| {
                    accepted.settings(&for_settings(settings)).check()
                }),
            }
        })
        .chain(std::iter::once(binary_default(motion_blur::render)))
        .collect()
}

/// Every chapter with a report.
pub fn all() -> Vec<Chapter> {
    vec![
        Chapter {
            number: 1,
            name: "chapter-1-whitted",
            title: "Chapter 1: anti-aliasing error of the Whitted homage by sampler",
            scene: "scenes/whitted.toml",
            size: (160, 120),
            reference: |scene, settings| whitted::render(scene, settings, Progress::Quiet),
            strategies: chapter_1_samplers,
            extras: no_extras,
        },
        soft_shadows_report(
            "chapter-2-soft-shadows",
            "Chapter 2: soft-shadow error by estimator and light sampling",
            "scenes/soft-shadows.toml",
        ),
        soft_shadows_report(
            "chapter-2-soft-shadows-large",
            "Chapter 2, a 4 m light: soft-shadow error by estimator and light sampling",
            "scenes/soft-shadows-large.toml",
        ),
        soft_shadows_report(
            "chapter-2-soft-shadows-near",
            "Chapter 2, a 4 m light close above: soft-shadow error by estimator and light sampling",
            "scenes/soft-shadows-near.toml",
        ),
        Chapter {
            number: 3,
            name: "chapter-3-rough-reflection",
            title: "Chapter 3: rough-reflection error by estimator and form",
            scene: "scenes/rough-reflection.toml",
            size: (160, 120),
            reference: |scene, settings| rough_reflection::render(scene, settings, Progress::Quiet),
            strategies: chapter_3_gloss,
            extras: chapter_3_extras,
        },
        Chapter {
            number: 4,
            name: "chapter-4-depth-of-field",
            title: "Chapter 4: depth-of-field error by source of lens points",
            scene: "scenes/depth-of-field.toml",
            size: (160, 120),
            reference: |scene, settings| depth_of_field::render(scene, settings, Progress::Quiet),
            strategies: chapter_4_lens,
            extras: no_extras,
        },
        Chapter {
            number: 4,
            name: "chapter-4-dof-seed-128",
            title: "Chapter 4, the 2005 project's 128-pixel lens: error by source of lens points",
            scene: "scenes/dof-seed-128.toml",
            size: (160, 120),
            reference: |scene, settings| depth_of_field::render(scene, settings, Progress::Quiet),
            strategies: chapter_4_lens,
            extras: no_extras,
        },
        Chapter {
            number: 5,
            name: "chapter-5-motion-blur",
            title: "Chapter 5: motion-blur error of a fast thin bar by time scheme",
            scene: "scenes/motion-thin-fast.toml",
            size: (160, 80),
            reference: |scene, settings| motion_blur::render(scene, settings, Progress::Quiet),
            strategies: chapter_5_time,
            extras: no_extras,
        },
    ]
}
