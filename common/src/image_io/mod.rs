//! Reading and writing images (chapter 1).
//!
//! Renders are linear RGB. They are written as 8-bit PNG through the exact
//! sRGB transfer function, or as 32-bit float OpenEXR, by the output file's
//! extension. Files appear atomically: the image is written to a temporary
//! file beside the target and renamed over it, so an interrupted render
//! never leaves half a file, and a signal during the write removes the
//! temporary file (`temporary.rs`).

pub mod png;
mod read_errors;
mod srgb;
mod temporary;
mod write;

pub use srgb::{
    linear_to_srgb, linear_to_srgb8, srgb_to_linear, srgb8_pixels_to_linear, srgb8_to_linear_rgb,
};
pub use temporary::remove_temporary_files;
pub use write::{
    ImageFormat, MAX_READ_PIXELS, check_can_write, encode_linear_image, folder_of,
    read_linear_image, write_atomically, write_linear_image, write_linear_images,
};
