//! What a render costs as the depth limit grows, one lobe ray per camera
//! sample against 16 per rough hit (chapter 3's report).
//!
//! Cook's form keeps a path a path: each bounce adds at most one ray per
//! camera sample. Splitting multiplies: a path that meets `d` rough
//! surfaces would cost `16^d` rays, and only the ray tree's budget
//! (`MAX_SECONDARY_RAYS` per camera sample) and its throughput cut-off stop
//! it. The table counts the secondary rays (reflection and refraction) per
//! camera sample and the time at each `max_depth`, so the cap shows as the
//! point where the count stops growing.

use common::render::{Progress, RenderSettings};
use common::scene::Scene;
use rough_reflection::{GlossEstimator, GlossRays, RoughReflection};
use std::fmt::Write as _;
use std::time::Instant;

/// The depth limits measured.
const DEPTHS: [u32; 6] = [1, 2, 3, 4, 5, 6];
/// Image size and samples of each render: small, since splitting at depth
/// 6 costs thousands of rays per camera sample.
const SIZE: (u32, u32) = (64, 48);

/// The tracers compared.
fn forms() -> [(&'static str, RoughReflection); 3] {
    let tracer = |estimator, gloss_rays| RoughReflection {
        estimator,
        gloss_rays,
        ..RoughReflection::default()
    };
    let split = GlossRays::Split { strata_per_axis: 4 };
    [
        (
            "importance, 1 per sample",
            tracer(GlossEstimator::Importance, GlossRays::CameraSample),
        ),
        (
            "importance, 16 per hit",
            tracer(GlossEstimator::Importance, split),
        ),
        (
            "seed, 16 per hit (2005)",
            tracer(GlossEstimator::Seed, split),
        ),
    ]
}

/// One form at one depth: secondary rays per camera sample and the median
/// time of `runs` renders.
fn cost(
    tracer: &RoughReflection,
    scene: &Scene,
    settings: &RenderSettings,
    runs: usize,
) -> (f64, f64) {
    let mut times = Vec::new();
    let mut rays = 0;
    for run in 0..runs.max(1) {
        let seeded = RenderSettings {
            seed: settings.seed + run as u64,
            ..*settings
        };
        let start = Instant::now();
        let render = whitted::render_with(tracer, scene, &seeded, Progress::Quiet);
        times.push(start.elapsed().as_secs_f64());
        rays = render.rays.reflection + render.rays.refraction;
    }
    let samples = f64::from(settings.width * settings.height * settings.spp);
    (rays as f64 / samples, common::stats::median(&mut times))
}

/// The cost of each form at each depth limit on `scene`, as markdown and
/// CSV, with the sentence saying how it was measured.
pub fn table(
    scene: &Scene,
    base: &RenderSettings,
    runs: usize,
) -> Result<(String, String), String> {
    let forms = forms();
    let mut markdown = format!(
        "{}x{} pixels, 1 sample per pixel; time: median of {runs} runs.\n\n\
         <div class=\"report-table\">\n\n| max_depth | 16^depth",
        SIZE.0, SIZE.1
    );
    let mut csv = String::from("max_depth,form,secondary_rays_per_sample,seconds\n");
    for (name, _) in &forms {
        let _ = write!(markdown, " | {name}: rays per sample | time (s)");
    }
    markdown.push_str(" |\n| ---");
    markdown.push_str(&" | ---:".repeat(1 + 2 * forms.len()));
    markdown.push_str(" |\n");
    for depth in DEPTHS {
        let settings = RenderSettings {
            width: SIZE.0,
            height: SIZE.1,
            spp: 1,
            max_depth: depth,
            ..*base
        };
        settings.check()?;
        let _ = write!(markdown, "| {depth} | {}", 16u64.pow(depth));
        for (name, tracer) in &forms {
            let (rays, seconds) = cost(tracer, scene, &settings, runs);
            common::tell!("depth {depth}, {name}: {rays:.1} rays per sample, {seconds:.3} s");
            let _ = write!(markdown, " | {rays:.1} | {seconds:.3}");
            let _ = writeln!(csv, "{depth},{name},{rays:.3},{seconds:.6}");
        }
        markdown.push_str(" |\n");
    }
    markdown.push_str("\n</div>\n");
    Ok((markdown, csv))
}
