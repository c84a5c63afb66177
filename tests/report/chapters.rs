//! What each chapter's report measures: its scene and its strategies.

use super::measure::{Measurement, Strategy, quiet};
use common::render::{Progress, Render, RenderSettings};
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

/// The chapter-1 strategies: the samplers, for anti-aliasing.
fn chapter_1_samplers() -> Vec<ChapterStrategy> {
    [
        SamplerKind::Independent,
        SamplerKind::FixedPattern,
        SamplerKind::Stratified,
        SamplerKind::Sobol,
    ]
    .into_iter()
    .map(|sampler| {
        let render = quiet(whitted::render);
        ChapterStrategy {
            strategy: Strategy::new(sampler.name(), move |scene, settings| {
                render(
                    scene,
                    &RenderSettings {
                        sampler,
                        ..*settings
                    },
                )
            }),
            accepts: Box::new(move |settings| {
                RenderSettings {
                    sampler,
                    ..*settings
                }
                .check()
            }),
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
    let strategies: [(&str, LightSampling, Option<ShadowJitter>); 5] = [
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
    ]
}
