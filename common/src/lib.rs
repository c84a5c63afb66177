//! The shared core of the distribution ray tracing course.
//!
//! Everything the chapters have in common lives here, so that each chapter's
//! crate holds only its own idea: geometry and intersection ([`shapes`]),
//! the camera, materials, textures and lights, scene files ([`scene`]),
//! sampling, the film and image files, the parallel render loop
//! ([`render`]) and the command line every chapter binary shares ([`cli`]).

pub mod accel;
pub mod camera;
pub mod check;
pub mod cli;
pub mod film;
pub mod image_io;
pub mod input_file;
pub mod light;
pub mod material;
pub mod math;
pub mod memory;
pub mod optics;
pub mod os_errors;
pub mod printable;
pub mod ray;
pub mod render;
pub mod sampling;
pub mod scene;
pub mod shapes;
pub mod stats;
pub mod texture;

/// Every program built on this crate reports memory the system refuses
/// instead of aborting (see [`memory`]).
#[global_allocator]
static ALLOCATOR: memory::RefusalReporting = memory::RefusalReporting;
