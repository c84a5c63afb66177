//! How deep a ray is in the ray tree, and how much it can still matter
//! (chapter 1).
//!
//! Whitted's recursion spawns a mirror ray and a refracted ray at every
//! glass hit, so the ray tree doubles at each level: at `max_depth` 64 it
//! would never finish. But a ray deep in the tree carries little: its
//! radiance reaches the pixel multiplied by the product of the weights
//! (mirror and transmission coefficients, Fresnel factors) along its
//! branch, the branch's *throughput*. So the tree stops in three ways
//! ([`RayTreeLimits`]):
//!
//! - at the depth limit, as Whitted's did;
//! - where a branch's throughput falls below [`MIN_THROUGHPUT`]: it could
//!   add at most 1e-5 of the radiance its ray would see. (At 1e-4 the bias
//!   was already visible to the reference test's z-test with Sobol samples
//!   at 256 spp, below the bright highlights of `scenes/whitted.toml`.)
//! - where the camera sample's budget of [`MAX_SECONDARY_RAYS`] is spent.
//!   Throughput alone bounds the tree only if the weights at a hit add up
//!   to at most 1; a scene whose mirror and transmission coefficients add
//!   up to more creates energy at every glass hit, and its tree would
//!   never finish. The budget is shared out at every fork in proportion to
//!   the branches' weights, never first come first served, so that a deep
//!   mirror branch cannot starve a shallow refracted one.
//!
//! Both cut-offs are deterministic: they add no noise and keep images
//! identical whatever the thread count. Russian roulette (pbrt-v4, section
//! 13.1.1) would be unbiased, but noisier, and needs energy-conserving
//! weights to bound the tree.

use common::math::Vec3A;

/// The throughput below which a branch of the ray tree is not traced.
pub const MIN_THROUGHPUT: f32 = 1e-5;

/// The most reflected and refracted rays one camera sample may cast.
pub const MAX_SECONDARY_RAYS: u32 = 1 << 16;

// ANCHOR: ray_tree_limits
/// Where the ray tree stops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayTreeLimits {
    /// Maximum number of reflection/refraction bounces.
    pub max_depth: u32,
    /// Branches of lower throughput are not traced.
    pub min_throughput: f32,
    /// Reflected and refracted rays one camera sample may cast.
    pub max_secondary_rays: u32,
}
// ANCHOR_END: ray_tree_limits

impl RayTreeLimits {
    /// The course's limits, with the render's depth limit.
    pub fn new(max_depth: u32) -> Self {
        Self {
            max_depth,
            min_throughput: MIN_THROUGHPUT,
            max_secondary_rays: MAX_SECONDARY_RAYS,
        }
    }

    /// Whitted's own: only the depth limit, for comparisons.
    pub fn depth_only(max_depth: u32) -> Self {
        Self {
            max_depth,
            min_throughput: 0.0,
            max_secondary_rays: u32::MAX,
        }
    }
}

// ANCHOR: bounce
/// A ray's place in the ray tree: its depth (0 for a camera ray), the
/// product of the weights along its branch, and how many more rays its
/// subtree may cast.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounce {
    /// Reflections and refractions between the camera and this ray.
    pub depth: u32,
    /// What the ray's radiance is multiplied by on its way to the pixel.
    pub throughput: Vec3A,
    /// Rays the subtree below this ray may still cast.
    pub rays_left: u32,
}

impl Bounce {
    /// A camera ray.
    pub fn camera(limits: &RayTreeLimits) -> Bounce {
        Bounce {
            depth: 0,
            throughput: Vec3A::ONE,
            rays_left: limits.max_secondary_rays,
        }
    }

    /// The rays one level down through lobes of the given weights, each
    /// `None` if too deep, carrying too little, or beyond the budget; the
    /// budget left is shared out in proportion to the weights.
    pub fn branches<const N: usize>(
        self,
        weights: [Vec3A; N],
        limits: &RayTreeLimits,
    ) -> [Option<Bounce>; N] {
        let worth = |weight: Vec3A| {
            let throughput = (self.throughput * weight).max_element();
            (weight != Vec3A::ZERO && throughput >= limits.min_throughput).then_some(throughput)
        };
        let mut children = [None; N];
        // A surface that neither mirrors nor transmits (a diffuse floor,
        // half the hits of a typical scene) spawns nothing: no weight is
        // worth a ray, so there is nothing to rank or share out.
        if self.depth >= limits.max_depth || weights.iter().all(|&w| w == Vec3A::ZERO) {
            return children;
        }
        // The branches worth a ray, heaviest first, as many as the budget
        // pays (in arrays, so that no hit allocates).
        let worths: [Option<f32>; N] = std::array::from_fn(|i| worth(weights[i]));
        let mut order: [usize; N] = std::array::from_fn(|i| i);
        let rank = |i: usize| worths[i].unwrap_or(-1.0);
        order.sort_unstable_by(|&a, &b| rank(b).total_cmp(&rank(a)));
        let traced = worths.iter().flatten().count().min(self.rays_left as usize);
        let traced = &order[..traced];
        let spare = self.rays_left - traced.len() as u32;
        let total: f64 = traced.iter().map(|&i| rank(i) as f64).sum();
        let mut given = 0;
        for &i in traced {
            // Rounded down, and never more than is left after rounding.
            let share = ((spare as f64 * rank(i) as f64 / total) as u32).min(spare - given);
            given += share;
            children[i] = Some(Bounce {
                depth: self.depth + 1,
                throughput: self.throughput * weights[i],
                rays_left: share,
            });
        }
        // What rounding left over goes to the heaviest branch.
        if let Some(&heaviest) = traced.first()
            && let Some(child) = &mut children[heaviest]
        {
            child.rays_left += spare - given;
        }
        children
    }
}
// ANCHOR_END: bounce

#[cfg(test)]
mod tests {
    use super::*;

    fn one(bounce: Bounce, weight: Vec3A, limits: &RayTreeLimits) -> Option<Bounce> {
        bounce.branches([weight], limits)[0]
    }

    #[test]
    fn branches_stop_at_the_depth_limit_and_below_the_throughput_cut_off() {
        let limits = RayTreeLimits::new(5);
        let glass = Vec3A::splat(0.04);
        let first = one(Bounce::camera(&limits), glass, &limits).expect("depth 1");
        assert_eq!(first.depth, 1);
        let second = one(first, glass, &limits).expect("0.04² = 1.6e-3 is traced");
        assert_eq!(second.throughput, Vec3A::splat(0.04 * 0.04));
        let third = one(second, glass, &limits).expect("0.04³ = 6.4e-5 is traced");
        assert_eq!(one(third, glass, &limits), None, "0.04⁴ = 2.6e-6 is not");
        let whitted = RayTreeLimits::depth_only(5);
        assert!(one(third, glass, &whitted).is_some(), "without the cut-off");
        let mut deep = Bounce::camera(&whitted);
        for _ in 0..5 {
            deep = one(deep, Vec3A::ONE, &whitted).expect("above the depth limit");
        }
        assert_eq!(one(deep, Vec3A::ONE, &whitted), None, "max_depth");
        let start = Bounce::camera(&whitted);
        assert_eq!(one(start, Vec3A::ZERO, &whitted), None, "no weight");
        // One channel above the cut-off is enough (tinted glass).
        let red = Vec3A::new(1.0, 0.0, 0.0);
        assert!(one(Bounce::camera(&limits), red, &limits).is_some());
    }

    /// `Bounce::branches` as first written, without the early return for
    /// all-zero weights.
    fn branches_in_full<const N: usize>(
        bounce: Bounce,
        weights: [Vec3A; N],
        limits: &RayTreeLimits,
    ) -> [Option<Bounce>; N] {
        let worth = |weight: Vec3A| {
            let throughput = (bounce.throughput * weight).max_element();
            (weight != Vec3A::ZERO && throughput >= limits.min_throughput).then_some(throughput)
        };
        let mut children = [None; N];
        if bounce.depth >= limits.max_depth {
            return children;
        }
        let worths: [Option<f32>; N] = std::array::from_fn(|i| worth(weights[i]));
        let mut order: [usize; N] = std::array::from_fn(|i| i);
        let rank = |i: usize| worths[i].unwrap_or(-1.0);
        order.sort_unstable_by(|&a, &b| rank(b).total_cmp(&rank(a)));
        let traced = worths
            .iter()
            .flatten()
            .count()
            .min(bounce.rays_left as usize);
        let traced = &order[..traced];
        let spare = bounce.rays_left - traced.len() as u32;
        let total: f64 = traced.iter().map(|&i| rank(i) as f64).sum();
        let mut given = 0;
        for &i in traced {
            let share = ((spare as f64 * rank(i) as f64 / total) as u32).min(spare - given);
            given += share;
            children[i] = Some(Bounce {
                depth: bounce.depth + 1,
                throughput: bounce.throughput * weights[i],
                rays_left: share,
            });
        }
        if let Some(&heaviest) = traced.first()
            && let Some(child) = &mut children[heaviest]
        {
            child.rays_left += spare - given;
        }
        children
    }

    /// The early return changes no branch: every pair of weights from zero,
    /// negative zero, NaN, below and above the cut-off and tinted, at
    /// depths below and at the limit, with budgets from none to plenty.
    #[test]
    fn the_early_return_for_zero_weights_changes_no_branch() {
        let weights = [
            Vec3A::ZERO,
            Vec3A::splat(-0.0),
            Vec3A::new(0.0, -0.0, 0.0),
            Vec3A::splat(f32::NAN),
            Vec3A::splat(1e-6),
            Vec3A::splat(0.04),
            Vec3A::new(1.0, 0.0, 0.0),
            Vec3A::ONE,
        ];
        for limits in [RayTreeLimits::new(3), RayTreeLimits::depth_only(3)] {
            for depth in [0, 2, 3] {
                for rays_left in [0, 1, 2, 5, MAX_SECONDARY_RAYS] {
                    for throughput in [Vec3A::ONE, Vec3A::splat(1e-3)] {
                        let bounce = Bounce {
                            depth,
                            throughput,
                            rays_left,
                        };
                        for &a in &weights {
                            assert_eq!(
                                bounce.branches([a], &limits),
                                branches_in_full(bounce, [a], &limits)
                            );
                            for &b in &weights {
                                let (new, old) = (
                                    bounce.branches([a, b], &limits),
                                    branches_in_full(bounce, [a, b], &limits),
                                );
                                // NaN throughputs compare unequal to
                                // themselves: compare their bits.
                                let bits = |c: [Option<Bounce>; 2]| {
                                    c.map(|b| {
                                        b.map(|b| {
                                            (
                                                b.depth,
                                                b.rays_left,
                                                b.throughput.to_array().map(f32::to_bits),
                                            )
                                        })
                                    })
                                };
                                assert_eq!(bits(new), bits(old), "{bounce:?} {a} {b}");
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn the_budget_is_shared_by_weight_and_never_exceeded() {
        let limits = RayTreeLimits {
            max_secondary_rays: 102,
            ..RayTreeLimits::new(64)
        };
        let start = Bounce::camera(&limits);
        let [mirror, refracted] = start.branches([Vec3A::splat(0.25), Vec3A::splat(0.75)], &limits);
        let (mirror, refracted) = (mirror.unwrap(), refracted.unwrap());
        // Two rays spent here; the 100 left go 25 : 75.
        assert_eq!((mirror.rays_left, refracted.rays_left), (25, 75));
        // With one ray left only the heavier branch is traced.
        let last = Bounce {
            rays_left: 1,
            ..start
        };
        let [a, b] = last.branches([Vec3A::splat(0.25), Vec3A::splat(0.75)], &limits);
        assert_eq!(a, None);
        assert_eq!(b.map(|b| b.rays_left), Some(0));
        let spent = Bounce {
            rays_left: 0,
            ..start
        };
        assert_eq!(one(spent, Vec3A::ONE, &limits), None);
    }
}
