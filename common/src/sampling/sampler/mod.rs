//! The sampler: the numbers of every sample dimension a path draws
//! (chapters 1 to 5).
//!
//! A pixel's value is an integral, and each chapter integrates over one more
//! dimension: the film position inside the pixel (chapter 1), a point on an
//! area light (2), a direction in a glossy lobe (3), a point on the lens (4)
//! and an instant of the shutter interval (5). A path does not know in
//! advance how many numbers it needs: two lights take two light samples, a
//! second glossy bounce takes a second gloss sample. So, as in pbrt-v4
//! (`Sampler::Get1D`/`Get2D`, section 8.3), the dimensions are an open
//! sequence: [`PixelSampler::start_sample`] gives the film position and
//! restarts the sequence, and every later [`PixelSampler::next_2d`] or
//! [`PixelSampler::next_1d`] takes the next dimension. The film is
//! dimension 0; a path then draws, in a fixed order, the lens and the time
//! of its camera ray (chapters 4 and 5), and at each bounce one light sample
//! per area light and one gloss sample per rough lobe. Dimension `d` of
//! sample `i` is a function of the seed, the pixel, `d` and `i` only, so a
//! chapter that draws nothing beyond the film pays nothing for the others,
//! and no bounce reuses another's numbers.
//!
//! Where the points go is the [`SamplerKind`], chosen per render, and it
//! may differ per [`Dimension`] (the purpose a dimension is drawn for,
//! [`SamplerOverrides`]):
//!
//! | kind | points | spp | file |
//! | --- | --- | --- | --- |
//! | `independent` | uniform random | any | `independent.rs` |
//! | `stratified` | `k × k` jittered strata (`spp` intervals in 1D), strata permuted per pixel and dimension | `k²` | `stratified.rs` |
//! | `fixed_pattern` | the stratified points of one pixel, reused in every pixel (the 2005 project's scheme) | `k²` | `stratified.rs` |
//! | `sobol` | Owen-scrambled Sobol points, scrambled per pixel and dimension | any, best a power of two | `sobol.rs` |
//!
//! The strategies follow pbrt-v4, sections 8.4 (`IndependentSampler`),
//! 8.5 (`StratifiedSampler`) and 8.7 (`PaddedSobolSampler`); the
//! per-dimension permutations are the modern form of the look-up tables
//! with which Cook, Porter and Carpenter ("Distributed Ray Tracing", 1984)
//! kept the dimensions of a sample from lining up.
//!
//! The film dimension is drawn, for the independent and stratified kinds,
//! from the pixel's generator [`PixelRng::for_pixel`]`(seed, x, y)`, two
//! numbers per sample in order, exactly as chapter 1 always has, so chapter
//! 1's images never change. Whatever else a tracer draws at random (the
//! 2005 project's shadow-ray jitter, say) comes from
//! [`PixelSampler::tracer_rng`], a stream of its own.

mod independent;
mod sobol;
mod stratified;
#[cfg(test)]
mod tests;

use super::PixelRng;
use super::pixel_rng::{derive_seed, mix64};
use crate::math::Vec2;
use sobol::SobolScrambles;
use std::fmt;

// ANCHOR: sampler_kind
/// How a render places its samples (`--sampler`, or `sampler` in the
/// scene's `[render]` table).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum SamplerKind {
    /// Uniform random numbers; any spp.
    Independent,
    /// k x k jittered strata, permuted per pixel and dimension; spp = k².
    #[default]
    Stratified,
    /// The same jittered k x k pattern in every pixel; spp = k².
    // Also `fixed-pattern`, as command-line words are spelt.
    #[value(alias = "fixed-pattern")]
    FixedPattern,
    /// Owen-scrambled Sobol points, scrambled per pixel; any spp, best 2^m.
    Sobol,
}
// ANCHOR_END: sampler_kind

impl SamplerKind {
    /// Every kind, for tests and comparisons.
    pub const ALL: [SamplerKind; 4] = [
        SamplerKind::Independent,
        SamplerKind::Stratified,
        SamplerKind::FixedPattern,
        SamplerKind::Sobol,
    ];

    /// The name used on the command line and in scene files.
    pub fn name(self) -> &'static str {
        match self {
            SamplerKind::Independent => "independent",
            SamplerKind::Stratified => "stratified",
            SamplerKind::FixedPattern => "fixed_pattern",
            SamplerKind::Sobol => "sobol",
        }
    }

    /// The seed purpose of this kind's dimensions (see [`derive_seed`]).
    fn family(self) -> u64 {
        match self {
            SamplerKind::Independent => INDEPENDENT_PURPOSE,
            SamplerKind::Stratified => STRATIFIED_PURPOSE,
            SamplerKind::FixedPattern => FIXED_PATTERN_PURPOSE,
            SamplerKind::Sobol => SOBOL_PURPOSE,
        }
    }

    /// True if this kind tiles the pixel with `k × k` strata, so that spp
    /// must be a perfect square.
    pub fn needs_square_spp(self) -> bool {
        matches!(self, SamplerKind::Stratified | SamplerKind::FixedPattern)
    }
}

impl fmt::Display for SamplerKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

// ANCHOR: dimension
/// What a sample dimension is drawn for. It picks the dimension's
/// [`SamplerKind`] (see [`SamplerOverrides`]); its place in the sequence
/// is the order in which the path draws it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dimension {
    /// Position inside the pixel (chapter 1), 2D: always dimension 0.
    Film,
    /// Point on an area light (chapter 2), 2D.
    Light,
    /// Direction in a glossy lobe (chapter 3), 2D.
    Gloss,
    /// Point on the lens (chapter 4), 2D.
    Lens,
    /// Instant in the shutter interval (chapter 5), 1D.
    Time,
}
// ANCHOR_END: dimension

impl Dimension {
    /// Every purpose.
    pub const ALL: [Dimension; 5] = [
        Dimension::Film,
        Dimension::Light,
        Dimension::Gloss,
        Dimension::Lens,
        Dimension::Time,
    ];
}

// ANCHOR: sampler_overrides
/// Another sampler kind for the dimensions of some purposes than the
/// render's own (the 2005 project shares one time pattern among all pixels
/// while jittering the rest per pixel: `time: Some(FixedPattern)`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SamplerOverrides {
    /// The kind of area-light samples, if not the render's.
    pub light: Option<SamplerKind>,
    /// The kind of glossy-lobe samples, if not the render's.
    pub gloss: Option<SamplerKind>,
    /// The kind of lens samples, if not the render's.
    pub lens: Option<SamplerKind>,
    /// The kind of shutter times, if not the render's.
    pub time: Option<SamplerKind>,
}
// ANCHOR_END: sampler_overrides

impl SamplerOverrides {
    /// No overrides: one kind for every dimension.
    pub const NONE: Self = Self {
        light: None,
        gloss: None,
        lens: None,
        time: None,
    };

    /// The kind of dimensions drawn for `purpose` in a render of `kind`.
    pub fn kind(&self, kind: SamplerKind, purpose: Dimension) -> SamplerKind {
        let chosen = match purpose {
            Dimension::Film => None,
            Dimension::Light => self.light,
            Dimension::Gloss => self.gloss,
            Dimension::Lens => self.lens,
            Dimension::Time => self.time,
        };
        chosen.unwrap_or(kind)
    }

    /// Every kind in use besides the render's own.
    pub fn kinds(&self) -> impl Iterator<Item = SamplerKind> {
        [self.light, self.gloss, self.lens, self.time]
            .into_iter()
            .flatten()
    }
}

// ANCHOR: pixel_sampler
/// The samples of one pixel after another: create one per row (or thread),
/// call [`start_pixel`](Self::start_pixel), then for each index `0, 1, …,
/// spp − 1` in order [`start_sample`](Self::start_sample) followed by as
/// many [`next_2d`](Self::next_2d)/[`next_1d`](Self::next_1d) as the path
/// needs.
#[derive(Clone, Debug)]
pub struct PixelSampler {
    kind: SamplerKind,
    overrides: SamplerOverrides,
    spp: u32,
    strata_per_axis: u32,
    seed: u64,
    /// The seed of each kind's dimensions, in [`SamplerKind::ALL`]'s order.
    family_seeds: [u64; 4],
    /// A hash of the current pixel's position.
    pixel_hash: u64,
    /// The film's generator for the current pixel (independent and
    /// stratified kinds; the fixed pattern's is the same in every pixel).
    film_rng: PixelRng,
    /// The current pixel's stream for whatever the tracer draws.
    tracer_rng: PixelRng,
    /// The current sample's index, and the next dimension it draws.
    index: u32,
    next_dimension: u32,
    /// The current sample's index with its bits mirrored, which every
    /// Sobol dimension of the sample starts from (set only if a Sobol
    /// sampler is in use).
    index_reversed: u32,
    /// Whether any dimension draws Sobol points, which is when
    /// `index_reversed` is kept.
    uses_sobol: bool,
    /// The keys of the current pixel's first dimensions, filled as the
    /// first sample draws them: every sample of the pixel draws the same
    /// dimensions, and a key costs two hashes (and its Sobol scrambles
    /// three more).
    key_cache: [Option<DimensionKey>; CACHED_KEYS],
}

/// A dimension's key, the kind it was made for, and the Sobol scrambles
/// drawn from it.
#[derive(Clone, Copy, Debug)]
struct DimensionKey {
    kind: SamplerKind,
    key: u64,
    sobol: SobolScrambles,
}
// ANCHOR_END: pixel_sampler

/// How many dimensions' keys a pixel keeps: the film, the lens, the time,
/// and a light and a gloss sample at each of several bounces.
const CACHED_KEYS: usize = 16;

/// Seed purposes (see [`derive_seed`]): a family tag, plus the dimension
/// number for the families drawn per dimension.
const STRATIFIED_PURPOSE: u64 = 0x100;
const FIXED_PATTERN_PURPOSE: u64 = 0x200;
const SOBOL_PURPOSE: u64 = 0x300;
const INDEPENDENT_PURPOSE: u64 = 0x600;
const TRACER_PURPOSE: u64 = 0x500;

impl PixelSampler {
    /// A sampler of `spp` samples per pixel of `kind` for a render seeded
    /// with `seed`.
    ///
    /// # Panics
    /// If `spp` is 0, above 65536, or not a perfect square for a kind that
    /// needs one ([`crate::render::RenderSettings::check`] reports these as
    /// errors first).
    pub fn new(kind: SamplerKind, spp: u32, seed: u64) -> Self {
        Self::with_overrides(kind, SamplerOverrides::NONE, spp, seed)
    }

    /// The same, with another kind for the dimensions of some purposes.
    ///
    /// # Panics
    /// As [`PixelSampler::new`], for every kind in use.
    pub fn with_overrides(
        kind: SamplerKind,
        overrides: SamplerOverrides,
        spp: u32,
        seed: u64,
    ) -> Self {
        let strata_per_axis = checked_strata_per_axis(kind, overrides, spp);
        Self {
            kind,
            overrides,
            spp,
            strata_per_axis,
            seed,
            family_seeds: SamplerKind::ALL.map(|kind| derive_seed(seed, kind.family())),
            pixel_hash: 0,
            film_rng: PixelRng::for_pixel(seed, 0, 0),
            tracer_rng: PixelRng::for_pixel(derive_seed(seed, TRACER_PURPOSE), 0, 0),
            index: 0,
            next_dimension: 1,
            index_reversed: 0,
            uses_sobol: std::iter::once(kind)
                .chain(overrides.kinds())
                .any(|kind| kind == SamplerKind::Sobol),
            key_cache: [None; CACHED_KEYS],
        }
    }

    /// Moves to pixel `(x, y)`; its samples depend on nothing else.
    pub fn start_pixel(&mut self, x: u32, y: u32) {
        self.pixel_hash = mix64(((y as u64) << 32) | x as u64);
        self.film_rng = match self.kind {
            SamplerKind::FixedPattern => {
                PixelRng::for_pixel(derive_seed(self.seed, FIXED_PATTERN_PURPOSE), 0, 0)
            }
            _ => PixelRng::for_pixel(self.seed, x, y),
        };
        self.tracer_rng = PixelRng::for_pixel(derive_seed(self.seed, TRACER_PURPOSE), x, y);
        self.index = 0;
        self.next_dimension = 1;
        self.key_cache = [None; CACHED_KEYS];
    }

    // ANCHOR: start_sample
    /// Starts sample `index` of the current pixel: returns its film
    /// position inside the pixel, in `[0, 1)²` (dimension 0), and restarts
    /// the sequence of further dimensions.
    pub fn start_sample(&mut self, index: u32) -> Vec2 {
        debug_assert!(index < self.spp);
        self.index = index;
        self.next_dimension = 1;
        if self.uses_sobol {
            self.index_reversed = index.reverse_bits();
        }
        let k = self.strata_per_axis;
        match self.kind {
            SamplerKind::Independent => {
                // Two statements, so x is drawn before y.
                let x = self.film_rng.uniform();
                Vec2::new(x, self.film_rng.uniform())
            }
            // The film takes its strata in index order (chapter 1).
            SamplerKind::Stratified | SamplerKind::FixedPattern => {
                super::stratified_2d(index, k, &mut self.film_rng)
            }
            SamplerKind::Sobol => sobol::sample_2d(
                &self.dimension_key(SamplerKind::Sobol, 0).sobol,
                self.index_reversed,
            ),
        }
    }
    // ANCHOR_END: start_sample

    // ANCHOR: next_dimension
    /// The next 2D dimension of the current sample, drawn for `purpose`.
    pub fn next_2d(&mut self, purpose: Dimension) -> Vec2 {
        let dimension = self.take_dimension();
        let (index, k) = (self.index, self.strata_per_axis);
        match self.overrides.kind(self.kind, purpose) {
            SamplerKind::Independent => independent::sample_2d(
                self.dimension_key(SamplerKind::Independent, dimension).key,
                index,
            ),
            SamplerKind::Stratified => stratified::sample_2d(
                self.dimension_key(SamplerKind::Stratified, dimension).key,
                index,
                k,
            ),
            SamplerKind::FixedPattern => stratified::sample_2d(
                self.dimension_key(SamplerKind::FixedPattern, dimension).key,
                index,
                k,
            ),
            SamplerKind::Sobol => sobol::sample_2d(
                &self.dimension_key(SamplerKind::Sobol, dimension).sobol,
                self.index_reversed,
            ),
        }
    }

    /// The next 1D dimension of the current sample, drawn for `purpose`.
    pub fn next_1d(&mut self, purpose: Dimension) -> f32 {
        self.next_1d_of(purpose, self.spp)
    }

    /// The next 1D dimension, drawn for `purpose` as if the pixel had only
    /// `count` samples (`1..=spp`): sample `i` takes the value sample
    /// `i mod count` of a `count`-sample set would, so the dimension has
    /// `count` distinct values, each stratified among `count` strata
    /// (chapter 5's `--time-samples`: fewer instants than samples).
    /// `count = spp` is [`PixelSampler::next_1d`].
    pub fn next_1d_of(&mut self, purpose: Dimension, count: u32) -> f32 {
        debug_assert!((1..=self.spp).contains(&count));
        let dimension = self.take_dimension();
        let index = self.index % count;
        match self.overrides.kind(self.kind, purpose) {
            SamplerKind::Independent => independent::sample_1d(
                self.dimension_key(SamplerKind::Independent, dimension).key,
                index,
            ),
            SamplerKind::Stratified => stratified::sample_1d(
                self.dimension_key(SamplerKind::Stratified, dimension).key,
                index,
                count,
            ),
            SamplerKind::FixedPattern => stratified::sample_1d(
                self.dimension_key(SamplerKind::FixedPattern, dimension).key,
                index,
                count,
            ),
            SamplerKind::Sobol => sobol::sample_1d(
                &self.dimension_key(SamplerKind::Sobol, dimension).sobol,
                index.reverse_bits(),
            ),
        }
    }
    // ANCHOR_END: next_dimension

    // ANCHOR: tracer_rng
    /// The current pixel's generator for whatever else the tracer draws at
    /// random (a stream of its own: drawing from it moves no sample).
    pub fn tracer_rng(&mut self) -> &mut PixelRng {
        &mut self.tracer_rng
    }
    // ANCHOR_END: tracer_rng

    /// The samples per pixel this sampler is set for.
    pub fn spp(&self) -> u32 {
        self.spp
    }

    /// Makes this sampler one for `spp` samples per pixel, from the next
    /// [`start_pixel`](Self::start_pixel) on: what a new sampler of the
    /// same kinds and seed would be, without its set-up (adaptive sampling
    /// gives each pixel its own count).
    ///
    /// # Panics
    /// As [`PixelSampler::new`].
    pub fn set_spp(&mut self, spp: u32) {
        self.strata_per_axis = checked_strata_per_axis(self.kind, self.overrides, spp);
        self.spp = spp;
    }

    /// The index of the current sample in its pixel, `0` to `spp − 1`: for
    /// a fixed pattern that a tracer cycles through by sample (chapter 4's
    /// lens positions).
    pub fn sample_index(&self) -> u32 {
        self.index
    }

    fn take_dimension(&mut self) -> u32 {
        let dimension = self.next_dimension;
        self.next_dimension += 1;
        dimension
    }

    /// The key of `dimension` for `kind` in the current pixel: everything
    /// its values depend on but the sample index. The fixed pattern's
    /// ignores the pixel, so every pixel gets the same points.
    fn dimension_key(&mut self, kind: SamplerKind, dimension: u32) -> DimensionKey {
        let Some(slot) = self.key_cache.get_mut(dimension as usize) else {
            return self.computed_key(kind, dimension);
        };
        match *slot {
            Some(cached) if cached.kind == kind => cached,
            _ => {
                let computed = self.computed_key(kind, dimension);
                self.key_cache[dimension as usize] = Some(computed);
                computed
            }
        }
    }

    /// [`Self::dimension_key`], computed.
    fn computed_key(&self, kind: SamplerKind, dimension: u32) -> DimensionKey {
        let pixel = match kind {
            SamplerKind::FixedPattern => 0,
            _ => self.pixel_hash,
        };
        let key = mix64(self.family_seeds[kind as usize] ^ pixel ^ mix64(dimension as u64 + 1));
        let sobol = match kind {
            SamplerKind::Sobol => SobolScrambles::new(key),
            _ => SobolScrambles::default(),
        };
        DimensionKey { kind, key, sobol }
    }
}

/// `k` for `spp = k²`, after checking that `spp` is in `1..=65536` and a
/// perfect square if a kind in use tiles the pixel.
fn checked_strata_per_axis(kind: SamplerKind, overrides: SamplerOverrides, spp: u32) -> u32 {
    assert!(
        (1..=1 << 16).contains(&spp),
        "spp must be in 1..=65536, got {spp}"
    );
    let strata_per_axis = spp.isqrt();
    assert!(
        !std::iter::once(kind)
            .chain(overrides.kinds())
            .any(SamplerKind::needs_square_spp)
            || strata_per_axis * strata_per_axis == spp,
        "a stratified sampler needs a perfect square spp, got {spp}"
    );
    strata_per_axis
}

/// Two uniform numbers in `[0, 1)` from the 64-bit hash of `key` and
/// `index`, 24 bits each (so every value is an exact `f32` below 1): the
/// jitter of sample `index` in a dimension whose key is `key`.
#[inline]
fn hashed_uniforms(key: u64, index: u32) -> Vec2 {
    let bits = mix64(key ^ mix64(index as u64 ^ 0x2545_f491_4f6c_dd1d));
    let scale = 1.0 / (1u32 << 24) as f32;
    Vec2::new(
        (bits >> 40) as f32 * scale,
        ((bits >> 16) & 0xff_ffff) as f32 * scale,
    )
}
