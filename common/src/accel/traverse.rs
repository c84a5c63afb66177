//! Walking the bounding volume hierarchy (the "Acceleration" appendix).
//!
//! pbrt-v4 section 7.3.5: a loop with a small stack instead of recursion.
//! At an interior node the ray goes first into the child on the side it
//! comes from (the one with smaller coordinates along the split axis if the
//! ray travels towards larger ones), so the nearest hit tends to be found
//! early and shrinks the range in which later boxes must be entered.

use super::Bvh;
use super::bounds::RaySlabs;
use super::build::MAX_DEPTH;
use crate::ray::Ray;

impl Bvh {
    // ANCHOR: nearest
    /// Offers `test` every shape whose leaf box the ray enters at or before
    /// `t_max`, near boxes first. `test(shape, t_max)` returns the ray
    /// parameter of a hit it accepts as the new nearest, which then
    /// becomes `t_max` for the rest of the walk.
    pub fn nearest(
        &self,
        ray: &Ray,
        t_max: &mut f32,
        mut test: impl FnMut(u32, f32) -> Option<f32>,
    ) {
        self.walk(ray, t_max, |shape, t_max| {
            if let Some(t) = test(shape, *t_max) {
                *t_max = t;
            }
            false
        });
    }
    // ANCHOR_END: nearest

    /// True if `hits(shape)` holds for a shape whose leaf box the ray
    /// enters at or before `t_max`; stops at the first such shape, as a
    /// shadow ray may.
    pub fn any(&self, ray: &Ray, t_max: f32, mut hits: impl FnMut(u32) -> bool) -> bool {
        let mut t_max = t_max;
        self.walk(ray, &mut t_max, |shape, _| hits(shape))
    }

    // ANCHOR: walk
    /// The walk itself: `visit(shape, t_max)` may lower `t_max`, and ends
    /// the walk by returning true.
    fn walk(
        &self,
        ray: &Ray,
        t_max: &mut f32,
        mut visit: impl FnMut(u32, &mut f32) -> bool,
    ) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let slabs = RaySlabs::new(ray);
        // Nodes still to visit; the tree is at most MAX_DEPTH deep and each
        // level leaves at most one sibling here.
        let mut to_visit = [0u32; MAX_DEPTH + 1];
        let mut pending = 0;
        let mut current = 0usize;
        loop {
            let node = &self.nodes[current];
            if node.bounds.entry(&slabs, *t_max).is_some() {
                if node.count > 0 {
                    let first = node.offset as usize;
                    for &shape in &self.members[first..first + node.count as usize] {
                        if visit(shape, t_max) {
                            return true;
                        }
                    }
                } else {
                    // Near child now, far child later.
                    let (near, far) = if slabs.negative(node.axis as usize) {
                        (node.offset as usize, current + 1)
                    } else {
                        (current + 1, node.offset as usize)
                    };
                    to_visit[pending] = far as u32;
                    pending += 1;
                    current = near;
                    continue;
                }
            }
            if pending == 0 {
                return false;
            }
            pending -= 1;
            current = to_visit[pending] as usize;
        }
    }
    // ANCHOR_END: walk
}
