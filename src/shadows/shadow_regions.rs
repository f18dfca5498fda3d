//! Shading the regions of a meshed receiver (§6.5) with a check for leaks: a region is
//! bounded by the shadow boundaries, so visibility of the light is constant over it and
//! one cast decides it — unless a boundary has a gap (an open end, see
//! [`check_graph`](super::check_graph)) and the region joins a lit and a shadowed part.
//! Each region is therefore probed at several triangles; when the probes disagree the
//! region *leaks*, which is counted.

use glam::DVec3;

use super::shadow_shade::judged_shade;
use crate::casting::HitSource;
use crate::kernel::Kernel;
use crate::meshing::{FaceMesh, Shade};
use crate::scene::Scene;
use crate::stabbing::Light;

/// Triangles probed per region (its sample triangle and others spread over its list).
pub const LEAK_PROBES: usize = 8;

/// The shade of every region of `m` (one cast from its sample point), and the number of
/// regions found leaking: probed at up to [`LEAK_PROBES`] of their triangles, they do
/// not agree. A leaking region keeps its sample's shade here; the pipeline then shades
/// it per part ([`sharp_shadows`](super::sharp_shadows)). The count is a diagnostic of
/// gaps in the boundaries, reported with the run. Only
/// clear shades are compared, the sample's and the probes' (`judged_shade`): a point
/// whose ray passes within ε of a vertex or an edge lies in the ε-band of a boundary,
/// where both shades are admissible (a thin triangle along a boundary has its incenter
/// there).
pub fn shade_regions<K, H>(k: &K, scene: &Scene, hits: &H, light: Light, m: &FaceMesh, eps: f64) -> (Vec<Shade>, usize)
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let (shades, leaking) = shade_regions_judged(m, &|p| judged_shade(k, scene, hits, light, (m.face, p), eps));
    (shades, leaking.len())
}

/// The shade of every region by `shade` at its sample point, and the regions whose
/// clear shades (the sample's and the probes') disagree.
pub(super) fn shade_regions_judged(m: &FaceMesh, shade: &dyn Fn(DVec3) -> (Shade, bool)) -> (Vec<Shade>, Vec<u32>) {
    let mut members: Vec<Vec<u32>> = vec![Vec::new(); m.regions.len()];
    for (t, &r) in m.triangle_region.iter().enumerate() {
        if let Some(list) = members.get_mut(r as usize) {
            list.push(t as u32);
        }
    }
    let mut leaking = Vec::new();
    let shades = m
        .regions
        .iter()
        .zip(&members)
        .enumerate()
        .map(|(i, (region, list))| {
            let (first, clear) = shade(region.sample);
            let probes = probe_triangles(list, region.sample_triangle);
            let mut judged = probes.iter().filter_map(|&t| match shade(incenter(m, t)) {
                (s, true) => Some(s),
                (_, false) => None,
            });
            let reference = if clear { Some(first) } else { judged.next() };
            if let Some(r) = reference
                && judged.any(|s| s != r)
            {
                leaking.push(i as u32);
            }
            first
        })
        .collect();
    (shades, leaking)
}

/// Up to [`LEAK_PROBES`] − 1 triangles of a region other than its sample triangle,
/// spread evenly over its list.
fn probe_triangles(members: &[u32], sample: u32) -> Vec<u32> {
    let others: Vec<u32> = members.iter().copied().filter(|&t| t != sample).collect();
    let n = others.len().min(LEAK_PROBES - 1);
    (0..n).map(|i| others[i * others.len() / n.max(1)]).collect()
}

/// The incenter of triangle `t`.
pub(super) fn incenter(m: &FaceMesh, t: u32) -> DVec3 {
    let [a, b, c] = m.triangles[t as usize].map(|i| m.vertices[i as usize]);
    let (la, lb, lc) = ((b - c).length(), (c - a).length(), (a - b).length());
    let perimeter = la + lb + lc;
    if perimeter <= 0.0 || !perimeter.is_finite() {
        return (a + b + c) / 3.0;
    }
    (a * la + b * lb + c * lc) / perimeter
}
