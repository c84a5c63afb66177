//! How many rays a rough hit traces, and how the ray tree's budget is
//! shared among them (chapter 3).
//!
//! Cook et al. (1984) trace one lobe ray per camera sample per bounce, each
//! from a sample dimension of its own, so that the pixel's samples
//! stratify the lobe as they stratify the pixel: the ray tree stays a
//! path. The 2005 project (Guoning Chen, *A Practice of Distribution Ray
//! Tracing*, CS551 term project, Oregon State University, 2005) instead
//! traces 16 rays at every rough hit, recursively, so a path that meets
//! rough surfaces `d` times costs `16^d` rays. [`GlossRays`] selects the
//! form; in the splitting form [`split_bounce`] shares the ray tree's
//! budget (`whitted`'s `bounce.rs`) among the `k²` rays, as
//! `Bounce::branches` does at a glass hit, and divides their throughput by
//! `k²`, so that the growth stops where the budget or the throughput
//! cut-off says: at most `MAX_SECONDARY_RAYS` rays per camera sample.

use whitted::Bounce;

// ANCHOR: gloss_rays
/// How many lobe rays a rough hit traces.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GlossRays {
    /// One ray per camera sample, from the bounce's gloss dimension
    /// (Cook's form, the default).
    #[default]
    CameraSample,
    /// `k²` rays at every rough hit, one per cell of a `k × k` stratified
    /// pattern on the lobe's square (the 2005 project's 16 = 4 x 4).
    Split {
        /// `k`.
        strata_per_axis: u32,
    },
}
// ANCHOR_END: gloss_rays

// ANCHOR: split_bounce
/// The places in the ray tree of `rays` lobe rays that replace the one ray
/// `bounce`, or `None` if the budget cannot pay for them all. The one
/// ray's slot and the budget below it are shared equally, what rounding
/// leaves going to the first; each carries `1 / rays` of the throughput.
/// An iterator, so that a rough hit allocates nothing.
pub fn split_bounce(bounce: Bounce, rays: u32) -> Option<impl Iterator<Item = Bounce>> {
    let available = bounce.rays_left.checked_add(1)?;
    if rays == 0 || available < rays {
        return None;
    }
    let spare = available - rays;
    let share = spare / rays;
    let child = Bounce {
        depth: bounce.depth,
        throughput: bounce.throughput / rays as f32,
        rays_left: share,
    };
    let rounding = spare - share * rays;
    Some((0..rays).map(move |i| Bounce {
        rays_left: if i == 0 { share + rounding } else { share },
        ..child
    }))
}
// ANCHOR_END: split_bounce

#[cfg(test)]
mod tests {
    use super::*;
    use common::math::Vec3A;
    use whitted::RayTreeLimits;

    #[test]
    fn the_budget_is_shared_and_never_exceeded() {
        let bounce = Bounce {
            depth: 1,
            throughput: Vec3A::splat(0.5),
            rays_left: 100,
        };
        let children: Vec<Bounce> = split_bounce(bounce, 16)
            .expect("101 rays pay for 16")
            .collect();
        assert_eq!(children.len(), 16);
        let total: u32 = children.iter().map(|child| 1 + child.rays_left).sum();
        assert_eq!(total, 101, "the one ray and its budget, exactly");
        assert_eq!(children[0].rays_left, 85 - 5 * 15);
        assert!(children[1..].iter().all(|child| child.rays_left == 5));
        assert!(children.iter().all(|child| child.depth == 1));
        assert_eq!(children[3].throughput, Vec3A::splat(0.5 / 16.0));
        let poor = Bounce {
            rays_left: 14,
            ..bounce
        };
        assert!(split_bounce(poor, 16).is_none());
        assert!(
            split_bounce(
                Bounce {
                    rays_left: 15,
                    ..bounce
                },
                16
            )
            .is_some()
        );
    }

    // ANCHOR: splitting_cap
    /// A path of rough mirrors of weight 1, each hit splitting into 16 rays,
    /// as deep as the limits let it: `16^d` rays at the `d`-th rough hit
    /// until the budget cannot pay for 16 more, then one ray per hit until
    /// it is spent: never more than `MAX_SECONDARY_RAYS` in all.
    #[test]
    fn splitting_is_capped_by_the_budget_and_the_throughput() {
        let limits = RayTreeLimits::new(64);
        let first = Bounce::camera(&limits).branches([Vec3A::ONE], &limits)[0];
        let mut level: Vec<Bounce> = first.into_iter().collect();
        let mut rays_per_level = Vec::new();
        while !level.is_empty() {
            let mut rays = 0;
            let mut next = Vec::new();
            for bounce in level {
                let split: Vec<Bounce> = match split_bounce(bounce, 16) {
                    Some(children) => children.collect(),
                    None => vec![bounce],
                };
                for ray in split {
                    rays += 1;
                    // The ray meets the next rough mirror.
                    next.extend(ray.branches([Vec3A::ONE], &limits)[0]);
                }
            }
            rays_per_level.push(rays);
            level = next;
        }
        println!("rays at each rough hit level: {rays_per_level:?}");
        assert_eq!(rays_per_level[..3], [16, 256, 4096]);
        let total: u32 = rays_per_level.iter().sum();
        assert!(total <= limits.max_secondary_rays, "{total}");
        // Where 16⁴ = 65536 rays would follow, the budget pays for a few:
        // the rest of the tree goes on with one ray per rough hit.
        assert!(rays_per_level[3] < 16u32.pow(4) / 4, "{rays_per_level:?}");
    }
    // ANCHOR_END: splitting_cap
}
