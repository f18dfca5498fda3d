//! The quadric part of the soft skeleton (§6.4): the EsEEE nodes of the hourglass
//! enumeration ([`eseee_silhouettes`]) and the EsEE swaths between the nodes lying on them,
//! validated by their midlines and sampled on their receivers ([`quadric_polyline`],
//! §6.5).

use std::collections::BTreeMap;

use glam::DVec3;
use rayon::prelude::*;

use super::soft_enumerate::SoftCandidate;
use super::soft_graph::{SoftArc, SoftNode, SwathKind};
use super::soft_hourglass::eseee_silhouettes;
use super::soft_light::AreaLight;
use super::soft_quadric::{QuadricPolyline, esee_line, quadric_polyline};
use super::soft_swath::coplanar_edges;
use super::soft_swath::{SubSwath, along_light_edge, validated};
use crate::casting::{GridHits, HitSource};
use crate::kernel::Kernel;
use crate::scene::{EdgeId, Element, FaceId, Scene};
use crate::shadows::face_plane;
use crate::stabbing::{EslKind, Generator};

/// The largest distance, in ε, between an EsEE arc's sampled polyline on its receiver
/// and the conic it stands for: the receiver's constraints are ε-accurate anyway (the
/// ESLs at their ends are), so a finer polyline would only add vertices.
pub const ESEE_TRACE_TOL_EPS: f64 = 1.0;

/// The most points of an EsEE arc's polyline: enough for a conic arc within ε at any
/// scale the corpus has (the refinement halves the worst piece; 64 points bound the
/// deviation by 64⁻² of a single chord's).
pub const ESEE_MAX_TRACE_POINTS: usize = 64;

/// The EsEEE candidates of every light edge (§6.4: the hourglass of the light edge and
/// a scene edge, traversed for pairs of edges, E4 through the four), leaving the light
/// on its emitting side; a light edge the enumeration refuses adds nothing (counted in
/// the second value).
#[must_use]
pub fn eseee_soft_candidates<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    eps: f64,
) -> (Vec<SoftCandidate>, usize) {
    let mut out = Vec::new();
    let mut refused = 0;
    for j in 0..light.len() {
        let Ok(found) = eseee_silhouettes(k, hits, light.edge(j), eps) else {
            refused += 1;
            continue;
        };
        for c in found.into_iter().filter(|c| light.emits_along(c.line)) {
            let natives = c.edges.iter().map(|&e| Generator::Edge(e)).collect();
            out.push(on_light_edge((EslKind::EsEEE, j), natives, None, c.root, c.line));
        }
    }
    (out, refused)
}

/// A candidate of light edge `j` with the scene generators `natives` (sorted).
fn on_light_edge(
    (kind, j): (EslKind, usize),
    natives: Vec<Generator>,
    plane_face: Option<FaceId>,
    root: u8,
    line: crate::lines::Line,
) -> SoftCandidate {
    let mut generators = vec![Generator::LightEdge(j as u32)];
    generators.extend(&natives);
    SoftCandidate {
        kind,
        generators,
        natives,
        plane_face,
        root,
        line,
    }
}

/// An EsEE swath: its light edge and two scene edges, increasing.
type EeSwath = (usize, EdgeId, EdgeId);

/// The nodes on each EsEE swath, with their parameter along its light edge: an EsEEE
/// node lies on the swaths of each pair of its edges; a VsEE node on the swath of its
/// two edges, at 0 on the next light edge and 1 on the previous; an EsVE node on the
/// swaths of its edge and each edge at its vertex (where the swath leaves that edge).
fn nodes_on_ee(scene: &Scene, light: &AreaLight, nodes: &[SoftNode]) -> BTreeMap<EeSwath, Vec<(f64, usize)>> {
    let n = light.len();
    let mut map: BTreeMap<EeSwath, Vec<(f64, usize)>> = BTreeMap::new();
    for (idx, node) in nodes.iter().enumerate() {
        let edges: Vec<EdgeId> = node.generators.iter().filter_map(edge_of).collect();
        let mut pairs = Vec::new();
        for (a, &x) in edges.iter().enumerate() {
            pairs.extend(edges[a + 1..].iter().map(|&y| (x.min(y), x.max(y))));
        }
        for g in &node.generators {
            if let Generator::Vertex(v) = *g {
                for x in scene.vertex_edges(v) {
                    pairs.extend(edges.iter().filter(|&&y| y != x).map(|&y| (x.min(y), x.max(y))));
                }
            }
        }
        let places: Vec<(usize, f64)> = node
            .generators
            .iter()
            .flat_map(|g| match *g {
                Generator::LightEdge(j) => {
                    let [p, q] = light.edge(j as usize);
                    let t = (node.line.origin - p).dot(q - p) / (q - p).length_squared();
                    vec![(j as usize, t.clamp(0.0, 1.0))]
                }
                Generator::LightVertex(i) => vec![(i as usize, 0.0), ((i as usize + n - 1) % n, 1.0)],
                _ => Vec::new(),
            })
            .collect();
        for &(j, t) in &places {
            for &(x, y) in &pairs {
                map.entry((j, x, y)).or_default().push((t, idx));
            }
        }
    }
    map
}

fn edge_of(g: &Generator) -> Option<EdgeId> {
    match *g {
        Generator::Edge(e) => Some(e),
        _ => None,
    }
}

/// The pseudo-ESLs of the EsEE swaths (§5.2, fig. 5.9, applied to quadric swaths):
/// where the plane of a face at one of the swath's two scene edges crosses the light
/// edge, that edge stops (or starts) being a silhouette for the light point, and the
/// swath ends there: the EsEE line through that crossing point, a `Pseudo` candidate
/// with the face as its plane. For the swaths with a node on them ([`ee_swath`]).
#[must_use]
pub fn quadric_pseudo_candidates(scene: &Scene, light: &AreaLight, nodes: &[SoftNode], eps: f64) -> Vec<SoftCandidate> {
    let mut out = Vec::new();
    for (j, x, y) in nodes_on_ee(scene, light, nodes).into_keys() {
        let (es, e1, e2) = (light.edge(j), scene.edge_points(x), scene.edge_points(y));
        if !ee_swath(es, e1, e2, eps) {
            continue;
        }
        let mut faces: Vec<FaceId> = scene.edge_faces(x).iter().chain(scene.edge_faces(y)).copied().collect();
        faces.sort_unstable();
        faces.dedup();
        for f in faces {
            let Some(u) = face_plane(scene, f).1.try_normalize() else {
                continue;
            };
            let p0 = scene.face_points(f).next().unwrap_or_default();
            let (dp, dq) = ((es[0] - p0).dot(u), (es[1] - p0).dot(u));
            if dp * dq >= 0.0 || !(dp * dq).is_finite() {
                continue;
            }
            let Some(line) = esee_line(es, e1, e2, dp / (dp - dq)) else {
                continue;
            };
            if light.emits_along(line) {
                let natives = vec![Generator::Edge(x), Generator::Edge(y)];
                out.push(on_light_edge((EslKind::Pseudo, j), natives, Some(f), 0, line));
            }
        }
    }
    out
}

/// Whether the lines through a light edge and two scene edges form an EsEE swath of
/// their own: the two scene edges are not coplanar with their lines within `eps` of
/// each other (meeting edges give the EsV swath of their common point, parallel ones
/// no line through a point of the light edge) and the light edge is not coplanar with
/// both. Edges coplanar within `eps` whose lines pass farther than `eps` apart (a box's
/// vertical edge and the top edge of a box below it, offset by about ε: their lines
/// cross nowhere near the edges) do have a swath of their own, the lines from the
/// light edge grazing both, as skew edges do. A quadric, or, when the light edge is
/// coplanar with one scene edge, the planar pencil of that D1 plane through the point
/// where the other edge crosses it (§5.2, fig. 5.8: the overlapping swaths of a scene
/// edge coplanar with a light edge).
#[must_use]
pub fn ee_swath(es: [DVec3; 2], e1: [DVec3; 2], e2: [DVec3; 2], eps: f64) -> bool {
    let degenerate = coplanar_edges(e1, e2, eps) && !lines_apart(e1, e2, eps);
    !(degenerate || (coplanar_edges(es, e1, eps) && coplanar_edges(es, e2, eps)))
}

/// Whether the lines of two segments are skew and pass more than `eps` apart (the
/// distance along their common normal); parallel lines are not apart.
fn lines_apart([a, b]: [DVec3; 2], [c, d]: [DVec3; 2], eps: f64) -> bool {
    let Some(n) = (b - a).cross(d - c).try_normalize() else {
        return false;
    };
    (c - a).dot(n).abs() > eps
}

/// Every validated EsEE sub-swath (§6.4 "Swath enumeration", §5.2): for each swath of a
/// light edge and two scene edges with nodes on it ([`ee_swath`]), the nodes sorted along the light edge and taken pairwise, each pair validated
/// by casting the EsEE line at the middle of their span ([`esee_line`]); its trace on
/// the receiver face sampled into a polyline ([`quadric_polyline`], within
/// [`ESEE_TRACE_TOL_EPS`] ε).
pub fn quadric_swaths<K, H>(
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
    let groups: Vec<(EeSwath, Vec<(f64, usize)>)> = nodes_on_ee(scene, light, nodes)
        .into_iter()
        .filter(|((j, x, y), list)| {
            list.len() >= 2 && ee_swath(light.edge(*j), scene.edge_points(*x), scene.edge_points(*y), eps)
        })
        .collect();
    let per: Vec<Vec<SoftArc>> = groups
        .into_par_iter()
        .map(|(swath, placed)| {
            along_light_edge(light, swath.0, placed, eps)
                .windows(2)
                .filter_map(|w| quadric_arc(k, scene, hits, (light, swath, eps), nodes, [w[0], w[1]]))
                .collect()
        })
        .collect();
    per.into_iter().flatten().collect()
}

fn quadric_arc<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    (light, (j, x, y), eps): (&AreaLight, EeSwath, f64),
    nodes: &[SoftNode],
    [(t0, i0), (t1, i1)]: [(f64, usize); 2],
) -> Option<SoftArc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let (es, e1, e2) = (light.edge(j), scene.edge_points(x), scene.edge_points(y));
    let midline = esee_line(es, e1, e2, 0.5 * (t0 + t1))?;
    let (gx, gy) = (Generator::Edge(x), Generator::Edge(y));
    let sub = SubSwath {
        kind: SwathKind::EsEE,
        swath: vec![Generator::LightEdge(j as u32), gx, gy],
        natives: vec![gx, gy],
        light_edges: vec![j],
        apex_edges: Vec::new(),
        ends: [i0, i1],
        span: [t0, t1],
        midline,
    };
    let mut arc = validated(k, scene, hits, light, nodes, sub, eps)?;
    if let Some(poly) = esee_trace(scene, light, &arc, eps) {
        arc.samples = poly.points;
    }
    Some(arc)
}

/// The trace of an EsEE arc on its receiver face's plane, sampled within
/// [`ESEE_TRACE_TOL_EPS`] ε ([`quadric_polyline`]); `None` for another kind of arc, a
/// receiver that is not a face, an empty span, or a trace that cannot be sampled.
pub(crate) fn esee_trace(scene: &Scene, light: &AreaLight, arc: &SoftArc, eps: f64) -> Option<QuadricPolyline> {
    let Element::Face(f) = arc.receiver else {
        return None;
    };
    esee_trace_on(scene, light, arc, f, eps)
}

/// The trace of an EsEE arc on the plane of face `f` ([`esee_trace`] on another face
/// than its receiver: a face its trace goes on to, `receiver_faces`).
pub(crate) fn esee_trace_on(
    scene: &Scene,
    light: &AreaLight,
    arc: &SoftArc,
    f: FaceId,
    eps: f64,
) -> Option<QuadricPolyline> {
    let [Generator::LightEdge(j), Generator::Edge(x), Generator::Edge(y)] = arc.swath[..] else {
        return None;
    };
    if arc.kind != SwathKind::EsEE {
        return None;
    }
    let [t0, t1] = arc.span;
    (t1 > t0 && (j as usize) < light.len()).then_some(())?;
    let (es, e1, e2) = (light.edge(j as usize), scene.edge_points(x), scene.edge_points(y));
    let tol = ESEE_TRACE_TOL_EPS * eps;
    quadric_polyline(es, e1, e2, [t0, t1], face_plane(scene, f), tol, ESEE_MAX_TRACE_POINTS).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A light edge above a box's top edge (along z) and, offset by 1e-3 in x and z, the
    /// vertical edge of a box above it, at ε = 8.7e-4: the vertical edge's lower end lies
    /// 0.8e-3 from the plane of the top edge and its upper end.
    const EPS: f64 = 8.7e-4;
    const LIGHT_EDGE: [DVec3; 2] = [DVec3::new(-0.87, 6.36, -0.87), DVec3::new(0.87, 6.36, -0.87)];
    const TOP_EDGE: [DVec3; 2] = [DVec3::new(-0.5, 1.5, -0.5), DVec3::new(-0.5, 1.5, 0.5)];

    #[test]
    fn coplanar_edges_whose_lines_pass_apart_have_a_swath() {
        let vertical = [DVec3::new(-0.499, 1.6, -0.499), DVec3::new(-0.499, 2.0, -0.499)];
        assert!(coplanar_edges(TOP_EDGE, vertical, EPS));
        assert!(ee_swath(LIGHT_EDGE, TOP_EDGE, vertical, EPS));
    }

    #[test]
    fn meeting_and_parallel_edges_have_none() {
        let meeting = [DVec3::new(-0.5, 1.5, -0.5), DVec3::new(-0.5, 2.0, -0.5)];
        let parallel = [DVec3::new(-0.499, 2.0, -0.5), DVec3::new(-0.499, 2.0, 0.5)];
        for e in [meeting, parallel] {
            assert!(!ee_swath(LIGHT_EDGE, TOP_EDGE, e, EPS), "{e:?}");
        }
    }
}
