//! Counting rays by kind without slowing the hot path (chapter 1).
//!
//! Every row of the image gets its own counters, passed by `&mut` down the
//! recursion; rows' counts are summed when the image is assembled. No
//! atomics, no sharing between threads, so counting costs a register add.

use std::ops::AddAssign;

/// Rays cast, by kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayCounts {
    /// Primary rays from the camera.
    pub camera: u64,
    /// Shadow (visibility) rays towards lights.
    pub shadow: u64,
    /// Reflected rays.
    pub reflection: u64,
    /// Refracted rays.
    pub refraction: u64,
}

impl RayCounts {
    /// All rays cast.
    pub fn total(&self) -> u64 {
        self.camera + self.shadow + self.reflection + self.refraction
    }
}

impl std::ops::Add for RayCounts {
    type Output = Self;
    fn add(mut self, other: Self) -> Self {
        self += other;
        self
    }
}

impl AddAssign for RayCounts {
    fn add_assign(&mut self, other: Self) {
        self.camera += other.camera;
        self.shadow += other.shadow;
        self.reflection += other.reflection;
        self.refraction += other.refraction;
    }
}
