//! Overlapping swaths of silhouette edges coplanar with the light (§5.2 "2D planar
//! critical line-sets partitioning", fig. 5.8): the swaths of such edges lie in one
//! plane through the light, and where they overlap each edge's own partition gives a
//! sub-swath over the same lines, so two arcs would cover one piece of the shadow
//! boundary on the receiver. On each receiver, the ends of their arcs are sorted along
//! the plane's pencil of lines (the order along the line where the plane meets the
//! receiver), points within ε there are one, consecutive points are paired, and each
//! pair covered by one of the arcs is one sub-swath of the merged partition, validated
//! by its midline as any other (§5.2).

use std::collections::BTreeMap;

use glam::DVec3;
use rayon::prelude::*;

use super::shadow_graph::{Arc, Node};
use super::shadow_swath::{Midlines, coincident_classes, edge_parameter, validate};
use crate::casting::HitSource;
use crate::kernel::{Direction, Kernel, Sign};
use crate::scene::{DisjointSets, EdgeId, Element, Scene};
use crate::stabbing::{Generator, Light};

/// What the merge did: how many (plane, receiver) groups of arcs overlapped and were
/// re-partitioned, and the arcs before and after in those groups.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct OverlapStats {
    /// Groups of arcs (one plane through the light, one receiver) re-partitioned.
    pub merged_groups: usize,
    /// Their arcs before the merge.
    pub arcs_before: usize,
    /// Their arcs after it.
    pub arcs_after: usize,
}

/// The inputs of a merge that do not change from one group to the next.
pub(crate) struct Context<'a, K: ?Sized, H: ?Sized> {
    /// The kernel.
    pub k: &'a K,
    /// The scene.
    pub scene: &'a Scene,
    /// The casting hits.
    pub hits: &'a H,
    /// The light.
    pub light: Light,
    /// The nodes.
    pub nodes: &'a [Node],
    /// The silhouette edges, increasing.
    pub silhouettes: &'a [EdgeId],
    /// ε.
    pub eps: f64,
}

/// Whether the line of the edge `[a, b]` passes through the light (its swath has no
/// plane), decided exactly.
fn through_light<K: Kernel + ?Sized>(k: &K, light: Light, [a, b]: [DVec3; 2]) -> bool {
    match light {
        Light::Point(l) => k.collinear(l, a, b),
        Light::Directional(d) => [DVec3::X, DVec3::Y, DVec3::Z]
            .iter()
            .all(|&x| k.orient_dirs(Direction::Points(a, b), Direction::Vector(d), Direction::Vector(x)) == Sign::Zero),
    }
}

/// Whether the edge `f` lies in the plane of the light and the edge `e` (exact signs:
/// the light's position, or its direction, and the four endpoints are coplanar).
fn in_plane<K: Kernel + ?Sized>(k: &K, scene: &Scene, light: Light, e: EdgeId, f: EdgeId) -> bool {
    let [a, b] = scene.edge_points(e);
    scene.edge_points(f).iter().all(|&p| match light {
        Light::Point(l) => k.orient3d(l, a, b, p) == Sign::Zero,
        Light::Directional(d) => k.orient_dir(a, b, p, Direction::Vector(d)) == Sign::Zero,
    })
}

/// The silhouette edges in one plane with the light whose swaths overlap: each such
/// edge mapped to the smallest edge of its plane. Candidate pairs are the silhouette
/// edges an arc is enriched with (its midline met both, so their swaths overlap at
/// this ε); a pair is kept only if the two edges are exactly coplanar with the light
/// (orientation signs of the kernel, exact or filtered), which is an equivalence
/// among edges whose lines miss the light, closed here by union–find.
fn coplanar_groups<K: Kernel + ?Sized>(
    c: &Context<'_, K, impl HitSource + ?Sized>,
    arcs: &[Arc],
) -> BTreeMap<EdgeId, EdgeId> {
    let mut pairs: Vec<(EdgeId, EdgeId)> = Vec::new();
    for a in arcs {
        for g in &a.generators {
            if let Generator::Edge(f) = *g
                && f != a.edge
                && c.silhouettes.binary_search(&f).is_ok()
            {
                pairs.push((a.edge.min(f), a.edge.max(f)));
            }
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    if pairs.is_empty() {
        return BTreeMap::new();
    }
    let plane_of = |e: EdgeId| !through_light(c.k, c.light, c.scene.edge_points(e));
    let mut sets = DisjointSets::new(c.scene.edge_count());
    let mut members: Vec<EdgeId> = Vec::new();
    for (e, f) in pairs {
        if plane_of(e) && plane_of(f) && in_plane(c.k, c.scene, c.light, e, f) {
            sets.union(e.0 as usize, f.0 as usize);
            members.extend([e, f]);
        }
    }
    members
        .into_iter()
        .map(|e| (e, EdgeId(sets.find(e.0 as usize) as u32)))
        .collect()
}

/// The arcs with the overlaps of coplanar silhouette edges merged per receiver (§5.2,
/// fig. 5.8), and what the merge did. Arcs of other edges, and groups whose arcs do
/// not overlap, are returned as they are; a group whose merged partition does not
/// validate on the same receiver is kept as it was. Groups are taken in key order, so
/// the result does not depend on the thread count.
pub(crate) fn merge_overlaps<K, H>(c: &Context<'_, K, H>, arcs: Vec<Arc>) -> (Vec<Arc>, OverlapStats)
where
    K: Kernel + ?Sized,
    H: HitSource + Sync + ?Sized,
{
    let groups = coplanar_groups(c, &arcs);
    let mut stats = OverlapStats::default();
    if groups.is_empty() {
        return (arcs, stats);
    }
    let mut out = Vec::with_capacity(arcs.len());
    let mut buckets: BTreeMap<(EdgeId, Element), Vec<Arc>> = BTreeMap::new();
    for a in arcs {
        match groups.get(&a.edge) {
            Some(&g) => buckets.entry((g, a.receiver)).or_default().push(a),
            None => out.push(a),
        }
    }
    let class = coincident_classes(c.scene, c.nodes, c.silhouettes, c.eps);
    let merged: Vec<(Vec<Arc>, bool, usize)> = buckets
        .into_par_iter()
        .map(|((plane, receiver), list)| {
            let before = list.len();
            match merge_bucket(c, &class, (plane, receiver), &list) {
                Some(m) => (m, true, before),
                None => (list, false, before),
            }
        })
        .collect();
    for (list, changed, before) in merged {
        if changed {
            stats.merged_groups += 1;
            stats.arcs_before += before;
            stats.arcs_after += list.len();
        }
        out.extend(list);
    }
    (out, stats)
}

/// The position of lines along the pencil of a plane through the light: an angle
/// around a point light, an offset across a directional light's rays.
struct Pencil {
    light: Light,
    /// A direction of the plane, towards the swaths (point light) or along the rays.
    u: DVec3,
    /// The plane's direction orthogonal to `u`.
    w: DVec3,
}

impl Pencil {
    /// The pencil of the plane of the light and the edge `e`.
    fn of(scene: &Scene, light: Light, e: EdgeId) -> Option<Pencil> {
        let [a, b] = scene.edge_points(e);
        let (u, n) = match light {
            Light::Point(l) => ((0.5 * (a + b) - l).try_normalize()?, (a - l).cross(b - l)),
            Light::Directional(d) => (d.try_normalize()?, (b - a).cross(d)),
        };
        let w = n.cross(u).try_normalize()?;
        Some(Pencil { light, u, w })
    }

    /// The position of `line` (a line of the light) along the pencil.
    fn position(&self, line: crate::lines::Line) -> f64 {
        match self.light {
            Light::Point(_) => {
                let d = line.dir();
                d.dot(self.w).atan2(d.dot(self.u))
            }
            Light::Directional(_) => line.origin.dot(self.w),
        }
    }

    /// The largest gap in position between two lines within ε of each other up to
    /// distance `reach` from a point light (angle × distance is at least the chord),
    /// or anywhere for a directional light (parallel lines at a constant distance).
    fn tolerance(&self, eps: f64, reach: f64) -> f64 {
        match self.light {
            Light::Point(_) => eps / reach.max(f64::MIN_POSITIVE),
            Light::Directional(_) => eps,
        }
    }
}

/// The merged partition of one group of arcs (one plane, one receiver), if its arcs
/// overlap and every sub-swath of the merge validates on that receiver.
fn merge_bucket<K, H>(
    c: &Context<'_, K, H>,
    class: &[usize],
    (plane, receiver): (EdgeId, Element),
    list: &[Arc],
) -> Option<Vec<Arc>>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    if list.len() < 2 {
        return None;
    }
    let pencil = Pencil::of(c.scene, c.light, plane)?;
    let points = merged_points(c, &pencil, class, list);
    let at = |n: usize| points.iter().position(|p| p.contains(&n));
    let spans: Vec<(usize, usize, &Arc)> = list
        .iter()
        .filter_map(|a| {
            let (i, j) = (at(a.ends[0])?, at(a.ends[1])?);
            (i != j).then_some((i.min(j), i.max(j), a))
        })
        .collect();
    let gaps = points.len().saturating_sub(1);
    let covering = |g: usize| spans.iter().filter(move |s| s.0 <= g && g < s.1).map(|s| s.2);
    let overlaps = (0..gaps).any(|g| covering(g).count() > 1) || spans.iter().any(|s| s.1 > s.0 + 1);
    if !overlaps {
        return None;
    }
    let mut out: Vec<Arc> = list
        .iter()
        .filter(|a| !spans.iter().any(|s| std::ptr::eq(s.2, *a)))
        .cloned()
        .collect();
    for g in 0..gaps {
        let Some(e) = covering(g).map(|a| a.edge).min() else {
            continue;
        };
        let arc = sub_swath(c, e, [points[g][0], points[g + 1][0]])?;
        if arc.receiver != receiver {
            return None;
        }
        out.push(arc);
    }
    Some(out)
}

/// The end nodes of the arcs sorted along the pencil, as points of the merged
/// partition: consecutive nodes in one coincident class ([`coincident_classes`]) or
/// whose lines are within ε of each other as far as the receiver are one point, its
/// nodes in increasing order (the first stands for it).
fn merged_points<K: ?Sized, H: ?Sized>(
    c: &Context<'_, K, H>,
    pencil: &Pencil,
    class: &[usize],
    list: &[Arc],
) -> Vec<Vec<usize>> {
    let mut ends: Vec<usize> = list.iter().flat_map(|a| a.ends).collect();
    ends.sort_unstable();
    ends.dedup();
    let reach = |p: DVec3| match c.light {
        Light::Point(l) => p.distance(l),
        Light::Directional(_) => 0.0,
    };
    let far = list
        .iter()
        .map(|a| a.receiver_point)
        .chain(ends.iter().filter_map(|&n| c.nodes[n].receiver_point))
        .map(reach)
        .fold(0.0, f64::max);
    let tol = pencil.tolerance(c.eps, far);
    let mut placed: Vec<(f64, usize)> = ends.iter().map(|&n| (pencil.position(c.nodes[n].line), n)).collect();
    placed.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    let mut points: Vec<Vec<usize>> = Vec::new();
    let mut last = f64::NEG_INFINITY;
    for (s, n) in placed {
        match points.last_mut() {
            Some(p) if s - last <= tol || p.iter().any(|&m| class[m] == class[n]) => p.push(n),
            _ => points.push(vec![n]),
        }
        last = s;
    }
    for p in &mut points {
        p.sort_unstable();
    }
    points
}

/// The sub-swath of the silhouette edge `e` between the nodes `ends`, validated by
/// its midline ([`validate`], as the swath partition's), its ends in order along `e`.
fn sub_swath<K, H>(c: &Context<'_, K, H>, e: EdgeId, ends: [usize; 2]) -> Option<Arc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let [a, b] = c.scene.edge_points(e);
    let mut placed = ends.map(|n| (edge_parameter(c.nodes[n].line, a, b), n));
    placed.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    validate(
        c.k,
        c.scene,
        c.hits,
        (c.light, e, c.eps, Midlines::JoinedSilhouettes),
        c.nodes,
        placed,
    )
}
