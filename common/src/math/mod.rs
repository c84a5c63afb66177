//! Vectors, frames and floating-point error bounds (chapter 1), and the
//! sine and cosine of a small angle (chapter 4).
//!
//! The course does its maths in `f32` with glam's SIMD `Vec3A`: the
//! intersection tests in [`crate::shapes`] are written so that `f32` is
//! enough, and the hard-case tests check that it is.

mod float_error;
mod frame;
mod sin_cos;

pub use float_error::{gamma, offset_ray_origin};
pub use frame::Frame;
pub use glam::{Vec2, Vec3, Vec3A};
pub use sin_cos::sin_cos_small;
