//! Random numbers and sample patterns (chapter 1).
//!
//! Chapter 1 needs one sample dimension, the position of each camera ray
//! inside its pixel; every later chapter adds more (design table in the
//! book's introduction). [`PixelSampler`] gives each camera sample its film
//! position and then every further dimension its path draws, in order, by
//! the strategy a render chooses ([`SamplerKind`]); [`ShadowPattern`]
//! reproduces the 2005 project's shadow-ray grid for chapter 2.

mod pixel_rng;
mod sampler;
mod shadow_pattern;
mod stratified;
pub mod warps;

pub use pixel_rng::PixelRng;
pub(crate) use pixel_rng::derive_seed;
pub use sampler::{Dimension, PixelSampler, SamplerKind, SamplerOverrides};
pub use shadow_pattern::{ShadowJitter, ShadowPattern};
pub(crate) use stratified::{column_and_row, keep_in_stratum};
pub use stratified::{stratified_1d, stratified_2d};
