//! Leaking regions shaded per part (§6.5): a region whose probes disagree joins a lit
//! and a shadowed part around a gap in the boundaries (an open end), so one cast
//! cannot shade it. Each of its triangles is cast from its incenter instead, and the
//! region is split into the connected parts over which those shades agree. The gap
//! itself stays: the leak is counted before the split
//! ([`shade_regions`](super::shade_regions)), and the triangles that straddle the
//! missing boundary keep one shade each.

use std::collections::{HashMap, VecDeque};

use glam::DVec3;

use super::shadow_regions::incenter;
use crate::meshing::{FaceMesh, Region, Shade};

/// Splits each region of `m` listed in `leaking` into the connected parts (across
/// shared triangle edges) whose triangles have the same shade by `shade` at their
/// incenters, and renumbers the regions in the order of their first triangle, `shades`
/// with them. A triangle whose shade is not clear (its incenter in the ε-band of a
/// boundary) takes that of the nearest clear triangle of its region across edges; a
/// region without any keeps its shade and stays whole. Returns the regions, renumbered,
/// that are leaking regions or parts of one (increasing).
pub(crate) fn split_leaking(
    m: &mut FaceMesh,
    shades: &mut Vec<Shade>,
    leaking: &[u32],
    shade: &dyn Fn(DVec3) -> (Shade, bool),
) -> Vec<u32> {
    if leaking.is_empty() {
        return Vec::new();
    }
    let neighbours = triangle_neighbours(m);
    let mut own: Vec<Option<Shade>> = vec![None; m.triangles.len()];
    for (t, &r) in m.triangle_region.iter().enumerate() {
        if leaking.binary_search(&r).is_ok() {
            let (s, clear) = shade(incenter(m, t as u32));
            own[t] = clear.then_some(s);
        }
    }
    spread_clear(m, &neighbours, &mut own);
    let part = parts(m, &neighbours, &own);
    renumber(m, shades, &part, &own, leaking)
}

/// The triangles sharing an edge with each triangle, in the same region.
fn triangle_neighbours(m: &FaceMesh) -> Vec<Vec<u32>> {
    let mut by_edge: HashMap<[u32; 2], Vec<u32>> = HashMap::new();
    for (t, tri) in m.triangles.iter().enumerate() {
        for i in 0..3 {
            let (a, b) = (tri[i], tri[(i + 1) % 3]);
            by_edge.entry([a.min(b), a.max(b)]).or_default().push(t as u32);
        }
    }
    let mut out = vec![Vec::new(); m.triangles.len()];
    for (t, tri) in m.triangles.iter().enumerate() {
        for i in 0..3 {
            let (a, b) = (tri[i], tri[(i + 1) % 3]);
            let others = by_edge.get(&[a.min(b), a.max(b)]).map_or(&[][..], Vec::as_slice);
            out[t].extend(
                others
                    .iter()
                    .filter(|&&u| u as usize != t && m.triangle_region[u as usize] == m.triangle_region[t]),
            );
        }
    }
    out
}

/// Gives every triangle of a split region without a clear shade the shade of the
/// nearest clear one across edges (breadth first from the clear triangles in index
/// order, so the result does not depend on the thread count).
fn spread_clear(m: &FaceMesh, neighbours: &[Vec<u32>], own: &mut [Option<Shade>]) {
    let mut queue: VecDeque<u32> = (0..m.triangles.len() as u32)
        .filter(|&t| own[t as usize].is_some())
        .collect();
    while let Some(t) = queue.pop_front() {
        let s = own[t as usize];
        for &u in &neighbours[t as usize] {
            if own[u as usize].is_none() {
                own[u as usize] = s;
                queue.push_back(u);
            }
        }
    }
}

/// The part of each triangle: its region's first triangle for a triangle with no own
/// shade (its region stays whole), else the first triangle of the connected set of
/// same-shade triangles of its region that holds it.
fn parts(m: &FaceMesh, neighbours: &[Vec<u32>], own: &[Option<Shade>]) -> Vec<u32> {
    let mut part = vec![u32::MAX; m.triangles.len()];
    let mut first_of_region: HashMap<u32, u32> = HashMap::new();
    for t in 0..m.triangles.len() {
        if part[t] != u32::MAX {
            continue;
        }
        let Some(s) = own[t] else {
            part[t] = *first_of_region.entry(m.triangle_region[t]).or_insert(t as u32);
            continue;
        };
        part[t] = t as u32;
        let mut stack = vec![t as u32];
        while let Some(u) = stack.pop() {
            for &w in &neighbours[u as usize] {
                if part[w as usize] == u32::MAX && own[w as usize] == Some(s) {
                    part[w as usize] = t as u32;
                    stack.push(w);
                }
            }
        }
    }
    part
}

/// Renumbers the regions of `m` by `part` (a region per distinct part, in the order of
/// their first triangle): a part that is a whole region keeps its region and shade, a
/// part of a split region gets a region of its own with its triangles' shade. Returns
/// the new regions that come from a region listed in `leaking`.
fn renumber(
    m: &mut FaceMesh,
    shades: &mut Vec<Shade>,
    part: &[u32],
    own: &[Option<Shade>],
    leaking: &[u32],
) -> Vec<u32> {
    let mut index: HashMap<u32, u32> = HashMap::new();
    let mut from_leaking = Vec::new();
    let mut regions: Vec<Region> = Vec::new();
    let mut new_shades: Vec<Shade> = Vec::new();
    let mut region_of = vec![0u32; m.triangles.len()];
    for t in 0..m.triangles.len() {
        let next = regions.len() as u32;
        let r = *index.entry(part[t]).or_insert(next);
        if r == next {
            let old = m.triangle_region[t] as usize;
            if leaking.binary_search(&(old as u32)).is_ok() {
                from_leaking.push(r);
            }
            let (region, s) = match own[t] {
                Some(s) => (part_region(m, part, part[t]), s),
                None => (m.regions[old], shades[old]),
            };
            regions.push(region);
            new_shades.push(s);
        }
        region_of[t] = r;
    }
    m.triangle_region = region_of;
    m.regions = regions;
    *shades = new_shades;
    from_leaking
}

/// The region made of the triangles of part `p`: sampled at the incenter of its
/// triangle of largest inradius, as the mesh's regions are.
fn part_region(m: &FaceMesh, part: &[u32], p: u32) -> Region {
    let mut out = Region {
        sample: DVec3::ZERO,
        inradius: -1.0,
        triangles: 0,
        sample_triangle: p,
        area: 0.0,
    };
    for t in (0..m.triangles.len()).filter(|&t| part[t] == p) {
        let [a, b, c] = m.triangles[t].map(|i| m.vertices[i as usize]);
        let area = 0.5 * (b - a).cross(c - a).length();
        let perimeter = (b - c).length() + (c - a).length() + (a - b).length();
        let inradius = if perimeter > 0.0 { 2.0 * area / perimeter } else { 0.0 };
        out.triangles += 1;
        out.area += area;
        if inradius > out.inradius {
            (out.inradius, out.sample_triangle) = (inradius, t as u32);
            out.sample = incenter(m, t as u32);
        }
    }
    out.inradius = out.inradius.max(0.0);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::meshing::{Constraint, ConstraintKind, mesh_face};
    use crate::scene::{FaceId, Scene};

    /// Half the width of the band around x = 0.5 where the test's shade is not clear.
    const BAND: f64 = 0.05;

    /// A unit square with a boundary from its lower side to its middle only (a gap
    /// above it), shaded lit left of x = 0.5 and umbra right of it: the one region
    /// leaks, and after the split every clear triangle has its own shade.
    #[test]
    fn a_leaking_region_is_shaded_per_part() {
        let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]].map(|[x, y]| DVec3::new(x, y, 0.0));
        let scene = Scene::from_faces(corners.to_vec(), vec![vec![0, 1, 2, 3]]).expect("a square");
        let half = Constraint {
            a: DVec3::new(0.5, 0.0, 0.0),
            b: DVec3::new(0.5, 0.5, 0.0),
            kind: ConstraintKind::Shadow,
        };
        let mut m = mesh_face(&scene, FaceId(0), &[half], 1e-6);
        assert_eq!(m.regions.len(), 1, "the gap joins both sides");
        let shade = |p: DVec3| {
            let s = if p.x < 0.5 { Shade::Lit } else { Shade::Umbra };
            (s, (p.x - 0.5).abs() > BAND)
        };
        let mut shades = vec![Shade::Lit];
        let parts = split_leaking(&mut m, &mut shades, &[0], &shade);
        assert!(m.regions.len() >= 2, "lit and umbra parts");
        assert_eq!(parts, (0..m.regions.len() as u32).collect::<Vec<_>>());
        assert_eq!(shades.len(), m.regions.len());
        for t in 0..m.triangles.len() {
            let (s, clear) = shade(incenter(&m, t as u32));
            if clear {
                assert_eq!(shades[m.triangle_region[t] as usize], s, "triangle {t}");
            }
        }
        let area: f64 = m.regions.iter().map(|r| r.area).sum();
        assert!((area - 1.0).abs() < 1e-9, "the parts cover the face");
        let firsts: Vec<usize> = (0..m.regions.len())
            .map(|r| {
                m.triangle_region
                    .iter()
                    .position(|&x| x as usize == r)
                    .expect("a triangle")
            })
            .collect();
        assert!(firsts.windows(2).all(|w| w[0] < w[1]), "numbered by first triangle");
    }
}
