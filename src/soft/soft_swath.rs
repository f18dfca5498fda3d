//! The planar swaths of an area light (§6.4 "Swath enumeration", §5.2): VsE, apex at a
//! light vertex through a scene edge (the sub-swaths of the point light at that
//! vertex), and EsV, apex at a scene vertex through a light edge; each partitioned by
//! the nodes lying on it, ordered along its reference element, and each sub-swath
//! validated by casting its midline.

use std::collections::BTreeMap;

use glam::DVec3;

use super::soft_graph::{Discontinuity, SoftArc, SoftNode, SwathKind};
use super::soft_light::AreaLight;
use crate::casting::{CastMode, EslCast, HitSource, cast_esl};
use crate::kernel::Kernel;
use crate::lines::Line;
use crate::predicates::{Viewer, edge_silhouette};
use crate::scene::{EdgeId, Element, Scene, VertexId};
use crate::shadows::{Coincident, Midlines, Node, coincident_as_one, edges_met_by_all, sub_swaths, was_met};
use crate::stabbing::{EslKind, Generator, Light};

/// The VsE sub-swaths of light vertex `i` (§6.4: "exactly the same way as for point
/// light source"): the point light's sub-swaths ([`sub_swaths`]) of the silhouette
/// edges seen from that vertex, over the nodes with that light vertex as a generator;
/// kept when the midline leaves on the emitting side.
#[allow(clippy::too_many_arguments)]
pub fn light_vertex_swaths<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    light: &AreaLight,
    (i, silhouettes): (usize, &[EdgeId]),
    nodes: &[SoftNode],
    eps: f64,
) -> Vec<SoftArc>
where
    K: Kernel + ?Sized,
    H: HitSource + Sync + ?Sized,
{
    let lv = Generator::LightVertex(i as u32);
    let index: Vec<usize> = (0..nodes.len())
        .filter(|&n| matches!(nodes[n].kind, EslKind::VsV | EslKind::VsEE) && nodes[n].generators.contains(&lv))
        .collect();
    let point: Vec<Node> = index.iter().map(|&n| point_node(&nodes[n])).collect();
    let arcs = sub_swaths(
        k,
        scene,
        hits,
        Light::Point(light.vertex(i)),
        &point,
        silhouettes,
        eps,
        (Coincident::OrderedByKey, Midlines::Plain),
    );
    arcs.into_iter()
        .filter(|a| light.emits_along(a.midline))
        .map(|a| {
            let mut generators = vec![lv];
            generators.extend(a.generators);
            generators.sort_unstable();
            let edges = [(i + light.len() - 1) % light.len(), i];
            SoftArc {
                kind: SwathKind::VsE,
                swath: vec![lv, Generator::Edge(a.edge)],
                discontinuity: order(scene, light, &edges, &generators, &[], eps),
                generators,
                ends: a.ends.map(|e| index[e]),
                span: a.span,
                receiver: a.receiver,
                midline: a.midline,
                receiver_point: a.receiver_point,
                boundary: None,
                samples: Vec::new(),
            }
        })
        .collect()
}

/// The point-light node a VsV or VsEE node is for its light vertex.
fn point_node(n: &SoftNode) -> Node {
    let generators: Vec<Generator> = n
        .generators
        .iter()
        .copied()
        .filter(|g| !matches!(g, Generator::LightVertex(_) | Generator::LightEdge(_)))
        .collect();
    Node {
        kind: if generators.len() == 1 {
            EslKind::SV
        } else {
            EslKind::SEE
        },
        generators,
        root: n.root,
        crossing: n.crossing,
        line: n.line,
        met: n.met.clone(),
        blocker: n.blocker,
        closing: Vec::new(),
        receiver_point: n.receiver_point,
    }
}

/// D1 when a scene edge among `generators` (or, for an EsV swath, at its apex vertex
/// `apex_edges`) is coplanar within ε with one of the light edges `light_edges` of the
/// swath (§6.1, fig. 5.8); D2 otherwise.
fn order(
    scene: &Scene,
    light: &AreaLight,
    light_edges: &[usize],
    generators: &[Generator],
    apex_edges: &[EdgeId],
    eps: f64,
) -> Discontinuity {
    let edges = generators
        .iter()
        .filter_map(|g| match g {
            Generator::Edge(e) => Some(*e),
            _ => None,
        })
        .chain(apex_edges.iter().copied());
    let coplanar = edges.into_iter().any(|e| {
        light_edges
            .iter()
            .any(|&j| coplanar_edges(light.edge(j), scene.edge_points(e), eps))
    });
    if coplanar { Discontinuity::D1 } else { Discontinuity::D2 }
}

/// Whether the segments are coplanar within `eps`: the endpoint of `b` nearer the
/// plane through `a` and `b`'s other endpoint (the one farther from `a`'s line, for the
/// best-conditioned plane) is within `eps` of it; parallel segments are coplanar.
#[must_use]
pub fn coplanar_edges([p, q]: [DVec3; 2], [x, y]: [DVec3; 2], eps: f64) -> bool {
    let w = q - p;
    let off = |z: DVec3| (z - p).cross(w).length();
    let (far, near) = if off(x) >= off(y) { (x, y) } else { (y, x) };
    let Some(n) = w.cross(far - p).try_normalize() else {
        return true;
    };
    (near - p).dot(n).abs() <= eps
}

/// Nodes placed along light edge `j` (parameter, node), sorted by parameter, each node
/// once, each run of nodes closer than ε along the edge one point of the swath
/// ([`coincident_as_one`]).
pub(crate) fn along_light_edge(
    light: &AreaLight,
    j: usize,
    mut placed: Vec<(f64, usize)>,
    eps: f64,
) -> Vec<(f64, usize)> {
    placed.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    let mut seen = std::collections::BTreeSet::new();
    placed.retain(|x| seen.insert(x.1));
    let [p, q] = light.edge(j);
    coincident_as_one(&placed, eps / (q - p).length().max(f64::MIN_POSITIVE))
}

/// An EsV swath: its light edge and scene vertex.
type EvSwath = (usize, VertexId);

/// The nodes on each EsV swath (light edge, scene vertex), with their parameters along
/// the light edge: a node lies on it when it has that light edge (at the parameter of
/// its line's origin) or one of its vertices (at 0 or 1) as a generator, and the scene
/// vertex as a generator or met.
fn nodes_on_ev(light: &AreaLight, nodes: &[SoftNode]) -> BTreeMap<EvSwath, Vec<(f64, usize)>> {
    let n = light.len();
    let mut map: BTreeMap<EvSwath, Vec<(f64, usize)>> = BTreeMap::new();
    for (idx, node) in nodes.iter().enumerate() {
        let mut places = Vec::new();
        for g in &node.generators {
            match *g {
                Generator::LightEdge(j) => {
                    let [p, q] = light.edge(j as usize);
                    let t = (node.line.origin - p).dot(q - p) / (q - p).length_squared();
                    places.push((j as usize, t.clamp(0.0, 1.0)));
                }
                Generator::LightVertex(i) => {
                    places.push((i as usize, 0.0));
                    places.push(((i as usize + n - 1) % n, 1.0));
                }
                _ => {}
            }
        }
        let mut vertices: Vec<VertexId> = node
            .generators
            .iter()
            .chain(&node.met)
            .filter_map(|g| match g {
                Generator::Vertex(v) => Some(*v),
                _ => None,
            })
            .collect();
        vertices.sort_unstable();
        vertices.dedup();
        for &(j, t) in &places {
            for &v in &vertices {
                map.entry((j, v)).or_default().push((t, idx));
            }
        }
    }
    map
}

/// Every validated EsV sub-swath (§6.4): for each light edge and scene vertex with
/// nodes on their swath, the nodes sorted along the light edge, taken pairwise, each
/// pair validated by casting the midline from the middle of their light-edge span
/// through the vertex (§5.2). In (light edge, vertex) order, then along the edge.
pub fn light_edge_swaths<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    light: &AreaLight,
    nodes: &[SoftNode],
    eps: f64,
) -> Vec<SoftArc>
where
    K: Kernel + ?Sized,
    H: HitSource + Sync + ?Sized,
{
    use rayon::prelude::*;
    let groups: Vec<(EvSwath, Vec<(f64, usize)>)> = nodes_on_ev(light, nodes).into_iter().collect();
    let per: Vec<Vec<SoftArc>> = groups
        .into_par_iter()
        .map(|((j, v), placed)| {
            along_light_edge(light, j, placed, eps)
                .windows(2)
                .filter_map(|w| validate_ev(k, scene, hits, (light, j, v, eps), nodes, [w[0], w[1]]))
                .collect()
        })
        .collect();
    per.into_iter().flatten().collect()
}

/// The EsV sub-swath of light edge `j` and vertex `v` between two consecutive nodes,
/// if its midline (from the middle of their span on the light edge through `v`) is
/// valid and blocked.
fn validate_ev<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    (light, j, v, eps): (&AreaLight, usize, VertexId, f64),
    nodes: &[SoftNode],
    [(t0, i0), (t1, i1)]: [(f64, usize); 2],
) -> Option<SoftArc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let midline = Line::new(light.edge_point(j, 0.5 * (t0 + t1)), scene.vertex(v));
    let (le, gv) = (Generator::LightEdge(j as u32), Generator::Vertex(v));
    let sub = SubSwath {
        kind: SwathKind::EsV,
        swath: vec![le, gv],
        natives: vec![gv],
        light_edges: vec![j],
        apex_edges: scene.vertex_edges(v).collect(),
        ends: [i0, i1],
        span: [t0, t1],
        midline,
    };
    validated(k, scene, hits, light, nodes, sub, eps)
}

/// A sub-swath to validate by its midline (§5.2).
pub(crate) struct SubSwath {
    /// Its swath's kind.
    pub kind: SwathKind,
    /// The swath's generators.
    pub swath: Vec<Generator>,
    /// The scene generators the midline must meet.
    pub natives: Vec<Generator>,
    /// The light edges of the swath (for its order of discontinuity).
    pub light_edges: Vec<usize>,
    /// Scene edges whose coplanarity with a light edge makes it D1 besides its own.
    pub apex_edges: Vec<EdgeId>,
    /// The end nodes.
    pub ends: [usize; 2],
    /// Their parameters along the reference element.
    pub span: [f64; 2],
    /// The midline.
    pub midline: Line,
}

/// The arc of a sub-swath whose midline leaves the light on its emitting side and is
/// valid and blocked (§5.2): its generators are the swath's, enriched with those the
/// midline and both end nodes meet.
pub(crate) fn validated<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    light: &AreaLight,
    nodes: &[SoftNode],
    sub: SubSwath,
    eps: f64,
) -> Option<SoftArc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    if !light.emits_along(sub.midline) {
        return None;
    }
    let cast = cast_midline(k, scene, hits, nodes, &sub, eps);
    let (true, Some(blocker)) = (cast.valid, cast.blocker) else {
        return None;
    };
    let mut generators = sub.swath.clone();
    generators.extend(
        cast.generators
            .iter()
            .copied()
            .filter(|g| !sub.natives.contains(g) && sub.ends.iter().all(|&i| was_met(scene, &nodes[i].met, *g))),
    );
    generators.sort_unstable();
    generators.dedup();
    Some(SoftArc {
        kind: sub.kind,
        swath: sub.swath,
        discontinuity: order(scene, light, &sub.light_edges, &generators, &sub.apex_edges, eps),
        generators,
        ends: sub.ends,
        span: sub.span,
        receiver: blocker.element,
        midline: sub.midline,
        receiver_point: blocker.point,
        boundary: None,
        samples: Vec::new(),
    })
}

/// Casts the midline of a sub-swath (§5.2) with its natives and the silhouettes nearly
/// coincident with them ([`coincident_silhouettes`]); valid when the sub-swath's own
/// natives are met. With such silhouettes, a native edge that is no silhouette seen
/// from the midline's point (`Block` along it: its faces both turn away, one of them
/// seen edge-on within ε) stands for the coincident silhouette the edge-on face joins
/// it to, as that silhouette's other edge: it is cast as no native, so that, joined
/// to the silhouette, it does not block (definition 15), and it counts as met when the
/// midline is not blocked by it (the midline passes through it by construction).
fn cast_midline<K, H>(k: &K, scene: &Scene, hits: &H, nodes: &[SoftNode], sub: &SubSwath, eps: f64) -> EslCast
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    // A two-plane swath's lines lie in its face's plane: both end nodes meet every edge
    // of that face, one face with the swath's edge, not a silhouette coincident with it.
    let coincident = match sub.kind {
        SwathKind::TwoPlane => Vec::new(),
        SwathKind::VsE | SwathKind::EsV | SwathKind::EsEE => coincident_silhouettes(k, scene, nodes, sub),
    };
    if coincident.is_empty() {
        return cast_esl(k, scene, hits, sub.midline, &sub.natives, eps, CastMode::Epsilon);
    }
    let viewer = Viewer::Point(sub.midline.origin);
    let standing =
        |g: &Generator| matches!(*g, Generator::Edge(e) if !edge_silhouette(k, scene, e, viewer).is_silhouette());
    let own: Vec<Generator> = sub.natives.iter().copied().filter(|g| !standing(g)).collect();
    let natives: Vec<Generator> = own.iter().copied().chain(coincident).collect();
    let cast = cast_esl(k, scene, hits, sub.midline, &natives, eps, CastMode::Epsilon);
    let blocked_by_standing = cast.blocker.as_ref().is_some_and(|b| {
        sub.natives
            .iter()
            .any(|g| standing(g) && matches!((*g, b.element), (Generator::Edge(e), Element::Edge(x)) if e == x))
    });
    let valid = !blocked_by_standing && own.iter().all(|&g| was_met(scene, &cast.generators, g));
    EslCast { valid, ..cast }
}

/// The midline natives of a sub-swath beyond its own (definition 15, as the sharp
/// skeleton's `midline_natives`): the scene edges that both end nodes met (directly or
/// through an endpoint), that are silhouettes seen from the midline's point on the
/// light, and that share no endpoint with a native edge or vertex of the sub-swath:
/// silhouettes nearly coincident with the swath's generators along the sub-swath, one
/// silhouette with them at this ε (§5.2's degenerate swaths). A `Block` edge joined to
/// such a silhouette (a face between them seen edge-on within ε) then does not block
/// the midline, as it does not block that silhouette's own lines; only the swath's
/// natives need be met. Increasing.
fn coincident_silhouettes<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    nodes: &[SoftNode],
    sub: &SubSwath,
) -> Vec<Generator> {
    let own: Vec<VertexId> = sub
        .natives
        .iter()
        .flat_map(|g| match *g {
            Generator::Edge(e) => scene.edge_vertices(e).to_vec(),
            Generator::Vertex(v) => vec![v],
            _ => Vec::new(),
        })
        .collect();
    let met: Vec<&[Generator]> = sub.ends.iter().map(|&i| nodes[i].met.as_slice()).collect();
    let near = edges_met_by_all(scene, &met, &own);
    let viewer = Viewer::Point(sub.midline.origin);
    near.into_iter()
        .filter(|&x| edge_silhouette(k, scene, x, viewer).is_silhouette())
        .map(Generator::Edge)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The nodes of a swath traversed the other way: parameter `1 − t`, sorted again.
    fn reversed(placed: &[(f64, usize)]) -> Vec<(f64, usize)> {
        let mut out: Vec<(f64, usize)> = placed.iter().map(|&(t, n)| (1.0 - t, n)).collect();
        out.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        out
    }

    fn nodes(points: &[(f64, usize)]) -> Vec<usize> {
        points.iter().map(|x| x.1).collect()
    }

    #[test]
    fn a_run_is_one_point_kept_as_its_first_node_in_key_order() {
        let placed = [(0.0, 7), (0.0, 3), (1e-9, 5), (0.4, 1), (1.0, 2), (1.0, 0)];
        assert_eq!(nodes(&coincident_as_one(&placed, 1e-6)), vec![3, 1, 0]);
        assert_eq!(nodes(&coincident_as_one(&placed, 0.0)), vec![3, 5, 1, 0]);
    }

    #[test]
    fn the_partition_does_not_depend_on_the_direction() {
        let mut placed: Vec<(f64, usize)> = vec![
            (0.0, 4),
            (0.0, 9),
            (0.25, 2),
            (0.5, 6),
            (0.5 + 1e-9, 1),
            (1.0, 3),
            (1.0, 8),
        ];
        placed.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        let forward = nodes(&coincident_as_one(&placed, 1e-6));
        let mut backward = nodes(&coincident_as_one(&reversed(&placed), 1e-6));
        backward.reverse();
        assert_eq!(forward, vec![4, 2, 1, 3]);
        assert_eq!(forward, backward);
    }

    #[test]
    fn ordering_a_run_by_key_depends_on_the_direction() {
        let mut placed: Vec<(f64, usize)> = vec![(0.0, 4), (0.0, 9), (0.25, 2), (1.0, 3), (1.0, 8)];
        placed.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        let key_ordered = |mut p: Vec<(f64, usize)>| {
            crate::shadows::order_coincident(&mut p, 1e-6);
            nodes(&p)
        };
        let forward = key_ordered(placed.clone());
        let mut backward = key_ordered(reversed(&placed));
        backward.reverse();
        assert_ne!(forward, backward);
    }
}
