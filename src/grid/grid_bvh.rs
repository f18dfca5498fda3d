//! The baseline of the benchmarks: a bounding-volume hierarchy (report §7.1, "Hierarchy
//! of Bounding Boxes") from the `bvh` crate (SAH build) over the same ε-inflated element
//! boxes, answering the same fat query front to back with the same early exit.
//!
//! The traversal is best-first: nodes wait in a min-heap by the parameter at which the
//! ray enters their box, found hits in a second heap by key; a hit is released once its
//! key is below the entry of every waiting node (minus the same margin as the grid's),
//! since an element's box, and so every ancestor's, contains the ray point at its key.

use super::bounder::{Bounder, CastEnd, FatElements, RayHit, cast_bounds};
use super::fat_probe::{HalfLine, ProbeRay, key};
use super::grid_traversal::{HitQueue, RELEASE_MARGIN_REL, clip_to_box, release};
use bvh::aabb::{Aabb, Bounded};
use bvh::bounding_hierarchy::BHShape;
use bvh::bvh::{Bvh, BvhNode};
use glam::DVec3;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::ops::ControlFlow;
use std::time::Instant;

/// One element's inflated box, as the `bvh` crate sees it.
struct BoxShape {
    aabb: Aabb<f64, 3>,
    node: usize,
}

impl Bounded<f64, 3> for BoxShape {
    fn aabb(&self) -> Aabb<f64, 3> {
        self.aabb
    }
}

impl BHShape<f64, 3> for BoxShape {
    fn set_bh_node_index(&mut self, index: usize) {
        self.node = index;
    }

    fn bh_node_index(&self) -> usize {
        self.node
    }
}

/// Counters of the BVH casts done with one scratch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BvhStats {
    /// Casts.
    pub rays: u64,
    /// Nodes popped (inner and leaves).
    pub nodes: u64,
    /// Elements probed.
    pub probes: u64,
    /// Hits handed to the visitor.
    pub reported: u64,
}

/// Working memory of a BVH cast.
#[derive(Debug, Default)]
pub struct BvhScratch {
    nodes: BinaryHeap<Reverse<(u64, u32)>>,
    hits: HitQueue,
    /// The counters, accumulated over the casts.
    pub stats: BvhStats,
}

/// The BVH baseline over a bounder's elements.
pub struct BvhBaseline {
    bvh: Bvh<f64, 3>,
    bounds: (DVec3, DVec3),
    scale: f64,
    count: usize,
    build_seconds: f64,
}

impl std::fmt::Debug for BvhBaseline {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BvhBaseline")
            .field("nodes", &self.bvh.nodes.len())
            .field("count", &self.count)
            .finish()
    }
}

impl BvhBaseline {
    /// Builds the hierarchy of the (inflated) element boxes.
    #[must_use]
    pub fn build<B: Bounder + ?Sized>(elements: &B) -> BvhBaseline {
        let start = Instant::now();
        let count = elements.count();
        let mut shapes: Vec<BoxShape> = (0..count)
            .map(|i| {
                let (lo, hi) = elements.bbox(i);
                BoxShape {
                    aabb: Aabb::with_bounds(lo.to_array().into(), hi.to_array().into()),
                    node: 0,
                }
            })
            .collect();
        let bvh = Bvh::build(&mut shapes);
        let (bounds, scale) = cast_bounds(elements);
        BvhBaseline {
            bvh,
            bounds,
            scale,
            count,
            build_seconds: start.elapsed().as_secs_f64(),
        }
    }

    /// The number of nodes.
    #[must_use]
    pub fn node_count(&self) -> usize {
        self.bvh.nodes.len()
    }

    /// Build time, seconds.
    #[must_use]
    pub fn build_seconds(&self) -> f64 {
        self.build_seconds
    }

    /// Bytes held by the nodes.
    #[must_use]
    pub fn memory_bytes(&self) -> usize {
        self.bvh.nodes.len() * std::mem::size_of::<BvhNode<f64, 3>>()
    }

    /// The same query as [`Grid::cast_with`](crate::Grid::cast_with): hits in
    /// increasing `(key, index)` until the visitor breaks.
    pub fn cast_with<E, F>(&self, scratch: &mut BvhScratch, elements: &E, ray: &HalfLine, mut visit: F) -> CastEnd
    where
        E: FatElements + ?Sized,
        F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
    {
        scratch.nodes.clear();
        scratch.hits.clear();
        scratch.stats.rays += 1;
        let Some((t0, t1)) = clip_to_box(ray, self.bounds.0, self.bounds.1) else {
            return CastEnd::Exhausted;
        };
        if self.bvh.nodes.is_empty() {
            return CastEnd::Exhausted;
        }
        let probe_ray = ProbeRay::new(HalfLine { t_max: t1, ..*ray });
        let margin = RELEASE_MARGIN_REL * self.scale / ray.dir.length();
        scratch.nodes.push(Reverse((key(t0).to_bits(), 0)));
        while let Some(&Reverse((bits, node))) = scratch.nodes.peek() {
            if release(
                &mut scratch.hits,
                &mut scratch.stats.reported,
                elements,
                f64::from_bits(bits) - margin,
                &mut visit,
            )
            .is_break()
            {
                return CastEnd::Stopped;
            }
            scratch.nodes.pop();
            self.expand(scratch, elements, node as usize, &probe_ray);
        }
        match release(
            &mut scratch.hits,
            &mut scratch.stats.reported,
            elements,
            f64::INFINITY,
            &mut visit,
        ) {
            ControlFlow::Break(()) => CastEnd::Stopped,
            ControlFlow::Continue(()) => CastEnd::Exhausted,
        }
    }

    /// Probes a leaf's element or queues an inner node's children that the ray enters.
    #[inline]
    fn expand<E: FatElements + ?Sized>(&self, scratch: &mut BvhScratch, elements: &E, node: usize, ray: &ProbeRay) {
        scratch.stats.nodes += 1;
        match &self.bvh.nodes[node] {
            BvhNode::Leaf { shape_index, .. } => {
                scratch.stats.probes += 1;
                if let Some(t) = elements.probe(*shape_index, ray) {
                    scratch.hits.push(Reverse((t.to_bits(), *shape_index as u32)));
                }
            }
            BvhNode::Node {
                child_l_index,
                child_l_aabb,
                child_r_index,
                child_r_aabb,
                ..
            } => {
                for (child, aabb) in [(*child_l_index, child_l_aabb), (*child_r_index, child_r_aabb)] {
                    let lo = DVec3::new(aabb.min[0], aabb.min[1], aabb.min[2]);
                    let hi = DVec3::new(aabb.max[0], aabb.max[1], aabb.max[2]);
                    if let Some(t) = ray.box_entry_min_max(lo, hi) {
                        scratch.nodes.push(Reverse((key(t).to_bits(), child as u32)));
                    }
                }
            }
        }
    }
}
