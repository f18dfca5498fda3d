//! The brute-force reference of a fat-ray cast (report §7.1, "Casting a ray": "test for
//! intersection against all the objects of the scene"): every element probed, the hits
//! sorted by `(key, index)` — the order the grid and the BVH must reproduce.

use super::bounder::{CastEnd, FatElements, RayHit};
use super::fat_probe::{HalfLine, ProbeRay};
use super::grid_traversal::clip_to_box;
use glam::DVec3;
use std::ops::ControlFlow;

/// Casts the half-line `origin + t dir`, `0 ≤ t ≤ t_max`, against every element; same
/// hits, keys and order as [`Grid::cast`](crate::Grid::cast).
pub fn cast_brute<E, F>(elements: &E, origin: DVec3, dir: DVec3, t_max: f64, mut visit: F) -> CastEnd
where
    E: FatElements + ?Sized,
    F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
{
    for hit in brute_hits(elements, &HalfLine::new(origin, dir, t_max)) {
        if visit(hit).is_break() {
            return CastEnd::Stopped;
        }
    }
    CastEnd::Exhausted
}

/// All hits of the ray, in order.
#[must_use]
pub fn brute_hits<E: FatElements + ?Sized>(elements: &E, ray: &HalfLine) -> Vec<RayHit<E::Element>> {
    let (lo, hi) = elements.bounds();
    let Some((_, t1)) = clip_to_box(ray, lo, hi) else {
        return Vec::new();
    };
    let probe_ray = ProbeRay::new(HalfLine { t_max: t1, ..*ray });
    let mut keys: Vec<(u64, u32)> = (0..elements.count())
        .filter_map(|i| elements.probe(i, &probe_ray).map(|t| (t.to_bits(), i as u32)))
        .collect();
    keys.sort_unstable();
    keys.into_iter()
        .map(|(bits, i)| RayHit {
            element: elements.element(i as usize),
            index: i,
            t: f64::from_bits(bits),
        })
        .collect()
}
