//! Measuring one strategy at one sample count: time, rays and error.

use common::film::Film;
use common::render::{Progress, Render, RenderSettings};
use common::scene::Scene;
use common::stats::image_metrics;
use std::time::Instant;

/// Renders a scene with some settings.
pub type RenderFunction = Box<dyn Fn(&Scene, &RenderSettings) -> Render + Sync>;

/// A way of rendering a scene that the report compares with others.
pub struct Strategy {
    /// Name shown in tables and plots.
    pub name: String,
    /// Renders the scene with these settings.
    pub render: RenderFunction,
}

impl Strategy {
    /// A strategy from a name and a render function.
    pub fn new(
        name: &str,
        render: impl Fn(&Scene, &RenderSettings) -> Render + Sync + 'static,
    ) -> Self {
        Self {
            name: name.to_string(),
            render: Box::new(render),
        }
    }
}

/// One row of the report.
#[derive(Clone, Debug)]
pub struct Measurement {
    /// The strategy's name.
    pub strategy: String,
    /// Samples per pixel.
    pub spp: u32,
    /// Median wall time over the runs, in seconds.
    pub seconds: f64,
    /// Rays cast by one run.
    pub rays: u64,
    /// Root mean squared error against the reference.
    pub rmse: f64,
    /// Relative mean squared error against the reference.
    pub relative_mse: f64,
    /// `1 / (MSE × time)`: higher is better; doubling the samples of an
    /// unbiased estimator leaves it unchanged, a better strategy raises it.
    pub efficiency: f64,
}

/// Renders `runs` times with seeds `seed, seed + 1, ...`, keeps the median
/// time and the mean squared error over the runs: one image's error is
/// dominated by a few pixels (a highlight caught by few samples), so a
/// single seed would make the error curves jagged.
pub fn measure(
    strategy: &Strategy,
    scene: &Scene,
    settings: &RenderSettings,
    runs: usize,
    reference: &Film,
) -> Measurement {
    assert!(runs >= 1, "a measurement takes at least one run");
    let mut times = Vec::with_capacity(runs);
    let (mut mse, mut relative_mse, mut rays) = (0.0, 0.0, 0);
    for run in 0..runs {
        let seeded = RenderSettings {
            seed: settings.seed + run as u64,
            ..*settings
        };
        let start = Instant::now();
        let render = (strategy.render)(scene, &seeded);
        times.push(start.elapsed().as_secs_f64());
        let metrics = image_metrics(&render.film.pixels, &reference.pixels);
        mse += metrics.rmse * metrics.rmse / runs as f64;
        relative_mse += metrics.relative_mse / runs as f64;
        rays = render.rays.total();
    }
    let seconds = common::stats::median(&mut times);
    Measurement {
        strategy: strategy.name.clone(),
        spp: settings.spp,
        seconds,
        rays,
        rmse: mse.sqrt(),
        relative_mse,
        efficiency: 1.0 / (mse.max(1e-30) * seconds.max(1e-9)),
    }
}

/// Renders `scene` quietly with `settings`.
pub fn quiet(
    render: fn(&Scene, &RenderSettings, Progress) -> Render,
) -> impl Fn(&Scene, &RenderSettings) -> Render {
    move |scene, settings| render(scene, settings, Progress::Quiet)
}
