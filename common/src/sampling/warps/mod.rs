//! Sample warps: maps from uniform numbers in `[0, 1)^k` to the domains the
//! renderer integrates over (chapters 2 to 5, and the sampling appendix).
//!
//! Each warp comes as a family of functions, in the naming of Mitsuba 3's
//! `warp` module: `square_to_X` maps uniform numbers to the domain,
//! `square_to_X_pdf` is the density of the result (per unit area for
//! points, per steradian for directions, per second for times), and
//! `X_to_square` is the inverse, where one exists, which the tests use for
//! round trips and which lets a sample pattern be checked in the domain.
//! The formulas follow pbrt-v4, appendix A.5 (Pharr, Jakob and Humphreys,
//! *Physically Based Rendering*, 4th edition), unless a file says otherwise.
//!
//! | warp | file | first used in |
//! | --- | --- | --- |
//! | square to rectangle (area-uniform) | `rectangle.rs` | chapter 2, soft shadows |
//! | solid angle of a rectangle (Ureña et al. 2013) | `spherical_rectangle.rs` | chapter 2, soft shadows |
//! | uniform and cosine-weighted hemisphere | `hemisphere.rs`, `cosine_hemisphere.rs` | chapter 3, rough reflection |
//! | square to disk (Shirley and Chiu 1997) | `disk.rs` | chapter 4, depth of field |
//! | unit interval to shutter interval | `shutter.rs` | chapter 5, motion blur |
//!
//! Chapter 3's own warps, the normalised Phong lobe and the 2005 project's
//! constrained region, live in chapter 3's crate
//! (`chapters/03-rough-reflection/src/`), which tests them with the same
//! tools ([`test_support`]).
//!
//! Every warp is tested the same way (see each file's tests): a chi-square
//! goodness-of-fit test of its samples against its pdf, round trips through
//! its inverse, a numerical check that its pdf integrates to one, and hard
//! inputs that must not produce NaN or infinity.

mod cosine_hemisphere;
mod disk;
mod hemisphere;
mod rectangle;
mod shutter;
mod spherical_rectangle;

pub mod test_support;

pub use cosine_hemisphere::{
    cosine_hemisphere_to_square, square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf,
};
pub use disk::{
    square_to_uniform_disk_concentric, square_to_uniform_disk_concentric_pdf,
    uniform_disk_concentric_to_square,
};
pub use hemisphere::{
    azimuth_fraction, square_to_uniform_hemisphere, square_to_uniform_hemisphere_pdf,
    uniform_hemisphere_to_square,
};
pub use rectangle::{rectangle_to_square, square_to_rectangle, square_to_rectangle_pdf};
pub use shutter::{interval_to_shutter, interval_to_shutter_pdf, shutter_to_interval};
pub use spherical_rectangle::{
    RectangleFrame, SphericalRectangle, SphericalRectangleSample, rectangle_solid_angle,
};

/// The largest `f32` below one: where a warp's inverse must return a value
/// in `[0, 1)` and rounding could give exactly 1.
pub const ONE_MINUS_EPSILON: f32 = 1.0 - f32::EPSILON / 2.0;
