//! Acceleration: a bounding volume hierarchy over a scene's bounded shapes
//! (the "Acceleration" appendix; not part of any chapter's idea).
//!
//! A ray that tests every shape costs time linear in their number: right for
//! the five shapes of a chapter's scene, wrong for the five hundred of Ray
//! Tracing in One Weekend's cover. A hierarchy of boxes lets a ray skip every
//! shape inside a box it misses, or one it enters beyond the nearest hit
//! found so far, which makes the cost grow with the logarithm of the count.
//! The hierarchy follows pbrt-v4 section 7.3: built top down with the binned
//! surface area heuristic ([`build`]), stored flat in depth-first order, and
//! traversed near child first with an early exit for shadow rays
//! ([`traverse`]).

mod bounds;
mod build;
#[cfg(test)]
mod tests;
mod traverse;

pub use bounds::{Bounds3, RaySlabs};

// ANCHOR: threshold
/// The fewest bounded shapes (spheres, rectangles and triangles) for which
/// a scene builds a hierarchy. Below it, testing every shape is as fast or
/// faster, and the scene keeps the linear loops of chapter 1. On random
/// spheres and thousands of different rays the two cost the same at about
/// this count: `cargo bench -p common --bench acceleration -- threshold`,
/// and the table of the "Acceleration" appendix.
pub const BVH_THRESHOLD: usize = 80;
// ANCHOR_END: threshold

/// A bounding volume hierarchy: a binary tree of boxes whose leaves list
/// shapes by their position in the list it was built from.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    /// The nodes in depth-first order; the root is `nodes[0]`.
    nodes: Vec<Node>,
    /// The shapes' positions, leaf after leaf.
    members: Vec<u32>,
}

// ANCHOR: node
/// A node of the flattened tree: its box, and either the leaf's range in
/// [`Bvh::members`] or an interior node's second child (the first child is
/// the next node) and the axis it was split on.
#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Bounds3,
    /// A leaf's first member, or an interior node's second child.
    offset: u32,
    /// How many members a leaf has; zero for an interior node.
    count: u32,
    /// The split axis of an interior node, which decides which child a ray
    /// visits first.
    axis: u32,
}
// ANCHOR_END: node

impl Node {
    fn leaf(bounds: Bounds3, first: usize, count: usize) -> Self {
        Self {
            bounds,
            offset: first as u32,
            count: count as u32,
            axis: 0,
        }
    }

    fn interior(bounds: Bounds3, second_child: usize, axis: usize) -> Self {
        Self {
            bounds,
            offset: second_child as u32,
            count: 0,
            axis: axis as u32,
        }
    }
}

impl Bvh {
    /// How many nodes the tree has.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The box around everything, or `None` for a hierarchy over nothing.
    pub fn bounds(&self) -> Option<Bounds3> {
        self.nodes.first().map(|n| n.bounds)
    }
}
