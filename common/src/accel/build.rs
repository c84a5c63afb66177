//! Building the bounding volume hierarchy with the binned surface area
//! heuristic (the "Acceleration" appendix).
//!
//! Top down, as pbrt-v4 section 7.3.2 and Wald, "On fast Construction of
//! SAH-based Bounding Volume Hierarchies" (2007) do it: at each node the
//! shapes' centroids are dropped into a dozen bins along the longest axis
//! of their bounds, and of the eleven planes between bins the one that
//! minimises the expected cost of a ray through the node wins. The cost
//! model counts a box test as half a shape test, and a child is reached
//! with the probability that its area is hit given that its parent's was:
//! the ratio of their surface areas. A node becomes a leaf when no split
//! is cheaper than testing all its shapes.

use super::bounds::Bounds3;
use super::{Bvh, Node};

/// Centroid bins per split (pbrt-v4 uses 12).
const BINS: usize = 12;
/// The most shapes a leaf holds when a split would still pay.
const MAX_LEAF_SHAPES: usize = 4;
/// The cost of a box test, relative to a shape test.
const TRAVERSAL_COST: f32 = 0.5;
/// Deeper nodes become leaves, which bounds the traversal's stack.
pub(super) const MAX_DEPTH: usize = 60;

/// One shape as the builder sees it.
#[derive(Clone, Copy)]
struct Item {
    bounds: Bounds3,
    centroid: glam::Vec3A,
    /// The shape's position in the list the hierarchy was built from.
    index: u32,
}

impl Bvh {
    /// The hierarchy over shapes whose (padded) boxes are `bounds`;
    /// traversal reports the shapes by their position in that slice.
    pub fn build(bounds: &[Bounds3]) -> Self {
        let mut items: Vec<Item> = bounds
            .iter()
            .enumerate()
            .map(|(index, b)| Item {
                bounds: *b,
                centroid: b.centroid(),
                index: index as u32,
            })
            .collect();
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(2 * items.len()),
            members: Vec::with_capacity(items.len()),
        };
        if !items.is_empty() {
            bvh.build_node(&mut items, 0);
        }
        bvh
    }

    // ANCHOR: build_node
    /// Appends the subtree over `items` in depth-first order (first child
    /// right after its parent) and returns its root's index.
    fn build_node(&mut self, items: &mut [Item], depth: usize) -> usize {
        let bounds = items.iter().fold(Bounds3::EMPTY, |b, i| b.union(i.bounds));
        let index = self.nodes.len();
        self.nodes
            .push(Node::leaf(bounds, self.members.len(), items.len()));
        let Some((axis, split)) = choose_split(items, &bounds, depth) else {
            self.members.extend(items.iter().map(|i| i.index));
            return index;
        };
        let (left, right) = partition(items, |i| i.centroid[axis] < split);
        self.build_node(left, depth + 1);
        let second = self.build_node(right, depth + 1);
        self.nodes[index] = Node::interior(bounds, second, axis);
        index
    }
    // ANCHOR_END: build_node
}

// ANCHOR: choose_split
/// The axis and coordinate of the cheapest split of `items`, or `None` when
/// testing them all in a leaf is cheaper (or they cannot be told apart).
fn choose_split(items: &[Item], bounds: &Bounds3, depth: usize) -> Option<(usize, f32)> {
    if items.len() == 1 || depth >= MAX_DEPTH {
        return None;
    }
    let centroids = items
        .iter()
        .fold(Bounds3::EMPTY, |b, i| b.union_point(i.centroid));
    let extent = centroids.max - centroids.min;
    let axis = extent.max_position();
    if extent[axis] <= 0.0 {
        return None; // every centroid at one point: no plane separates them
    }
    let bin_of = |item: &Item| {
        let relative = (item.centroid[axis] - centroids.min[axis]) / extent[axis];
        ((relative * BINS as f32) as usize).min(BINS - 1)
    };
    let mut bins = [(0usize, Bounds3::EMPTY); BINS];
    for item in items {
        let bin = &mut bins[bin_of(item)];
        *bin = (bin.0 + 1, bin.1.union(item.bounds));
    }
    // Shapes on a line have boxes of zero area: weigh them by length then.
    let weight = if bounds.surface_area() > 0.0 {
        |b: &Bounds3| b.surface_area()
    } else {
        |b: &Bounds3| (b.max - b.min).max(glam::Vec3A::ZERO).element_sum()
    };
    // cost[i]: split between bins i and i + 1, from a sweep each way.
    let mut cost = [0.0_f32; BINS - 1];
    let (mut count, mut below) = (0, Bounds3::EMPTY);
    for i in 0..BINS - 1 {
        count += bins[i].0;
        below = below.union(bins[i].1);
        cost[i] = count as f32 * weight(&below);
    }
    let (mut count, mut above) = (0, Bounds3::EMPTY);
    for i in (1..BINS).rev() {
        count += bins[i].0;
        above = above.union(bins[i].1);
        cost[i - 1] += count as f32 * weight(&above);
    }
    let (best, best_cost) = cost
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("there is more than one bin");
    let split_cost = TRAVERSAL_COST + best_cost / weight(bounds);
    let leaf_cost = items.len() as f32;
    if items.len() <= MAX_LEAF_SHAPES && split_cost >= leaf_cost {
        return None;
    }
    // Bins are monotone in the centroid, so the bins up to `best` hold
    // exactly the centroids up to the highest among them.
    Some((axis, split_above(items, axis, |i| bin_of(i) <= best)))
}
// ANCHOR_END: choose_split

/// The least coordinate on `axis` strictly above the centroids of the
/// items with `below(item)`: with monotone bins, at or under every other.
fn split_above(items: &[Item], axis: usize, below: impl Fn(&Item) -> bool) -> f32 {
    let highest_below = items
        .iter()
        .filter(|i| below(i))
        .map(|i| i.centroid[axis])
        .fold(f32::NEG_INFINITY, f32::max);
    highest_below.next_up()
}

/// Reorders `items` so those with `left(item)` come first, and splits the
/// slice there.
fn partition(items: &mut [Item], left: impl Fn(&Item) -> bool) -> (&mut [Item], &mut [Item]) {
    let mut boundary = 0;
    for i in 0..items.len() {
        if left(&items[i]) {
            items.swap(i, boundary);
            boundary += 1;
        }
    }
    items.split_at_mut(boundary)
}
