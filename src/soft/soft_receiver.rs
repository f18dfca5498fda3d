//! Where the soft-shadow arcs meet their receivers (§6.5 "compute swath-face
//! intersections"): a planar arc's segment between the points where its end nodes'
//! lines cross the receiver face's plane, a quadric arc's polyline through its
//! samples.

use std::collections::BTreeMap;

use glam::DVec3;

use super::soft_esee::esee_trace_on;
use super::soft_graph::{Discontinuity, SoftArc, SoftGraph};
use super::soft_swath::coplanar_edges;
use crate::meshing::{Constraint, ConstraintKind};
use crate::scene::{EdgeId, Element, FaceId, Scene};
use crate::shadows::{Piece, face_plane, line_plane};
use crate::stabbing::Generator;

/// How many faces beyond its receiver an arc's trace is followed, across their
/// common edges, to the face an end node lands on ([`receiver_faces`]). Four cover a
/// trace that crosses the fan of a vertex (six faces around a vertex of a regular
/// triangulation, at most three of them on one side of the trace) and reaches the
/// node's face beyond it; on the bunny alone under its square light, eight gave the
/// same 909 invariant violations as four, so a node landing farther is left to its
/// own arcs.
pub const TRACE_WALK_FACES: usize = 4;

/// The faces an arc lands on: the faces of its receiver ([`element_faces`]), and the
/// faces its trace crosses on the way to the face an end node lands on, when that face
/// is reached within [`TRACE_WALK_FACES`] faces across common edges, each facing the
/// light and met by the arc's trace on its plane (§6.5: the swath meets the receivers
/// face by face). On a finely tessellated surface a shadow boundary crosses many
/// faces: the midline decides one receiver, while the lines at an end node land on
/// another face of the same surface, where the other boundaries ending at that node
/// (the other swaths through it, whose midlines land there) end too. The chain keeps
/// to that surface (faces sharing edges, facing the light, each met by the trace on
/// its plane): the same boundary continued. A face an end node lands on that no such
/// chain reaches is another surface (an occluder's edge crossed at the node), not the
/// arc's trace.
#[must_use]
pub fn receiver_faces(scene: &Scene, graph: &SoftGraph, arc: &SoftArc) -> Vec<FaceId> {
    let mut out = element_faces(scene, graph, arc.receiver);
    let start = out.clone();
    for &i in &arc.ends {
        let Some(Element::Face(g)) = graph.nodes.get(i).and_then(|n| n.blocker) else {
            continue;
        };
        if out.contains(&g) {
            continue;
        }
        for h in walk_to(scene, graph, arc, &start, g).unwrap_or_default() {
            if !out.contains(&h) {
                out.push(h);
            }
        }
    }
    out
}

/// The faces of the shortest chain from one of `start` to `g` (`g` included, `start`
/// not), through faces sharing an edge, each facing the light and met by the arc's
/// trace on its plane, within [`TRACE_WALK_FACES`] faces; `None` if there is none.
/// Breadth first in face order: the same chain on every run.
fn walk_to(scene: &Scene, graph: &SoftGraph, arc: &SoftArc, start: &[FaceId], g: FaceId) -> Option<Vec<FaceId>> {
    let mut prev: BTreeMap<FaceId, Option<FaceId>> = start.iter().map(|&f| (f, None)).collect();
    let mut frontier = start.to_vec();
    for _ in 0..TRACE_WALK_FACES {
        let mut next = Vec::new();
        for &h in &frontier {
            for e in scene.face_edges(h) {
                for &x in scene.edge_faces(e) {
                    if prev.contains_key(&x) || !faces_light(scene, graph, x) || !trace_meets(scene, graph, arc, x) {
                        continue;
                    }
                    prev.insert(x, Some(h));
                    if x == g {
                        let mut path = vec![x];
                        while let Some(&Some(p)) = prev.get(path.last()?) {
                            path.push(p);
                        }
                        path.retain(|f| !start.contains(f));
                        return Some(path);
                    }
                    next.push(x);
                }
            }
        }
        frontier = next;
    }
    None
}

/// Whether face `f` faces the light's centroid.
fn faces_light(scene: &Scene, graph: &SoftGraph, f: FaceId) -> bool {
    let (p0, n) = face_plane(scene, f);
    n.dot(graph.light.centroid() - p0) > 0.0
}

/// Whether the arc's trace on the plane of face `f` (the segment between its end
/// nodes' lines crossed with that plane) meets the face: an end inside it, or the
/// segment crossing one of its edges.
fn trace_meets(scene: &Scene, graph: &SoftGraph, arc: &SoftArc, f: FaceId) -> bool {
    let plane = face_plane(scene, f);
    let ends = arc
        .ends
        .map(|i| graph.nodes.get(i).and_then(|n| line_plane(n.line, plane)));
    let [Some(a), Some(b)] = ends else { return false };
    let Some(n) = plane.1.try_normalize() else { return false };
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let side = |x: DVec3, y: DVec3, z: DVec3| (y - x).cross(z - x).dot(n);
    let crosses = |p: DVec3, q: DVec3| side(a, b, p) * side(a, b, q) <= 0.0 && side(p, q, a) * side(p, q, b) <= 0.0;
    in_face(&pts, n, a) || in_face(&pts, n, b) || (0..pts.len()).any(|i| crosses(pts[i], pts[(i + 1) % pts.len()]))
}

/// The faces of a receiver element: a face, or the faces around an edge or a vertex
/// that face the light's centroid.
fn element_faces(scene: &Scene, graph: &SoftGraph, receiver: Element) -> Vec<FaceId> {
    let around: Vec<FaceId> = match receiver {
        Element::Face(f) => return vec![f],
        Element::Edge(e) => scene.edge_faces(e).to_vec(),
        Element::Vertex(v) => scene.vertex_faces(v).to_vec(),
    };
    around.into_iter().filter(|&f| faces_light(scene, graph, f)).collect()
}

/// Where an arc lands on its receiver (§6.5): on each of its [`receiver_faces`], the
/// segment between its end nodes' lines crossed with the face's plane (every boundary
/// ending at a node on a face then ends at the same point), or, for a quadric arc, the
/// polyline through its samples, one piece per sample gap (on a face beyond its
/// receiver, sampled on that face's plane). Segments may leave the face: the mesher
/// clips them. Unlike the point light's walk, pieces are carried beyond the receiver
/// only to the faces on the way to one where an end node lands.
#[must_use]
pub fn soft_arc_pieces(scene: &Scene, graph: &SoftGraph, arc: &SoftArc) -> Vec<Piece> {
    let mut out = Vec::new();
    for f in receiver_faces(scene, graph, arc) {
        if arc.samples.len() >= 2 && arc.receiver != Element::Face(f) {
            // A quadric arc's trace on a face beyond its receiver: sampled on that face.
            let Some(poly) = esee_trace_on(scene, &graph.light, arc, f, graph.eps) else {
                continue;
            };
            out.extend(pieces_of(f, arc.span, &poly.points));
            continue;
        }
        if arc.samples.len() >= 2 {
            out.extend(pieces_of(f, arc.span, &arc.samples));
            continue;
        }
        let plane = face_plane(scene, f);
        let ends = arc
            .ends
            .map(|i| graph.nodes.get(i).and_then(|n| line_plane(n.line, plane)));
        if let [Some(a), Some(b)] = ends {
            out.push(Piece {
                face: f,
                span: arc.span,
                points: [a, b],
            });
        }
    }
    out
}

/// The pieces of a polyline sampled evenly over `span` on face `f`, one per gap.
fn pieces_of(f: FaceId, span: [f64; 2], samples: &[DVec3]) -> Vec<Piece> {
    let k = samples.len().saturating_sub(1).max(1);
    let s = |i: usize| span[0] + (span[1] - span[0]) * i as f64 / k as f64;
    samples
        .windows(2)
        .enumerate()
        .map(|(i, w)| Piece {
            face: f,
            span: [s(i), s(i + 1)],
            points: [w[0], w[1]],
        })
        .collect()
}

/// The constraints of each face: the arcs' pieces ([`soft_arc_pieces`]) as shadow
/// constraints, in arc order; the overlapping D1 arcs of one plane (a scene edge
/// coplanar with a light edge, fig. 5.8) on one face replaced by one polyline through
/// all their ends, sorted along their common line, covering their union once (§5.2
/// "2D planar critical line-sets partitioning": a 1D problem on the receiver), after the
/// other constraints.
#[must_use]
pub fn soft_constraints(scene: &Scene, graph: &SoftGraph) -> BTreeMap<FaceId, Vec<Constraint>> {
    let mut out: BTreeMap<FaceId, Vec<Constraint>> = BTreeMap::new();
    let mut overlaps: BTreeMap<(FaceId, usize, EdgeId), Vec<[DVec3; 2]>> = BTreeMap::new();
    for arc in &graph.arcs {
        let plane = d1_plane(scene, graph, arc);
        for p in soft_arc_pieces(scene, graph, arc) {
            match plane {
                Some((j, e)) => overlaps.entry((p.face, j, e)).or_default().push(p.points),
                None => out.entry(p.face).or_default().push(shadow(p.points)),
            }
        }
    }
    for ((f, _, _), segments) in overlaps {
        out.entry(f)
            .or_default()
            .extend(union_polyline(&segments, graph.eps).into_iter().map(shadow));
    }
    out
}

fn shadow([a, b]: [DVec3; 2]) -> Constraint {
    Constraint {
        a,
        b,
        kind: ConstraintKind::Shadow,
    }
}

/// The plane of a D1 arc: the first light edge of its swath (by index) and the first
/// scene edge (by id) among its generators or, for EsV, at its apex vertex, that are
/// coplanar within ε.
fn d1_plane(scene: &Scene, graph: &SoftGraph, arc: &SoftArc) -> Option<(usize, EdgeId)> {
    if arc.discontinuity != Discontinuity::D1 {
        return None;
    }
    let n = graph.light.len();
    let mut lights = Vec::new();
    let mut edges: Vec<EdgeId> = Vec::new();
    for g in arc.generators.iter().chain(&arc.swath) {
        match *g {
            Generator::LightEdge(j) => lights.push(j as usize),
            Generator::LightVertex(i) => lights.extend([(i as usize + n - 1) % n, i as usize]),
            Generator::Edge(e) => edges.push(e),
            Generator::Vertex(v) => edges.extend(scene.vertex_edges(v)),
            Generator::Light => {}
        }
    }
    lights.sort_unstable();
    edges.sort_unstable();
    lights.iter().find_map(|&j| {
        edges
            .iter()
            .find(|&&e| coplanar_edges(graph.light.edge(j), scene.edge_points(e), graph.eps))
            .map(|&e| (j, e))
    })
}

/// Segments on one line as the polyline of their union: every endpoint, sorted along
/// the line and merged within `eps`, consecutive points joined where an input segment
/// covers the middle of the gap.
fn union_polyline(segments: &[[DVec3; 2]], eps: f64) -> Vec<[DVec3; 2]> {
    let Some(dir) = segments
        .iter()
        .map(|[a, b]| *b - *a)
        .max_by(|x, y| x.length_squared().total_cmp(&y.length_squared()))
        .and_then(DVec3::try_normalize)
    else {
        return segments.to_vec();
    };
    let o = segments[0][0];
    let at = |p: DVec3| (p - o).dot(dir);
    let mut pts: Vec<DVec3> = segments.iter().flatten().copied().collect();
    pts.sort_by(|x, y| at(*x).total_cmp(&at(*y)));
    pts.dedup_by(|x, y| (at(*x) - at(*y)).abs() <= eps);
    let covered = |t: f64| {
        segments.iter().any(|[a, b]| {
            let (u, w) = (at(*a).min(at(*b)), at(*a).max(at(*b)));
            u <= t && t <= w
        })
    };
    pts.windows(2)
        .filter(|w| covered(0.5 * (at(w[0]) + at(w[1]))))
        .map(|w| [w[0], w[1]])
        .collect()
}

/// The point of the segment `[a, b]` nearest `p`.
#[must_use]
pub(crate) fn nearest_on_segment(p: DVec3, [a, b]: [DVec3; 2]) -> DVec3 {
    let w = b - a;
    let s = ((p - a).dot(w) / w.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
    a + w * s
}

/// Whether `x` (on the face's plane, `n` its normal) is inside the face polygon `pts`,
/// by the crossing number in the plane.
#[must_use]
pub(crate) fn in_face(pts: &[DVec3], n: DVec3, x: DVec3) -> bool {
    let u = n.any_orthonormal_vector();
    let v = n.cross(u);
    let flat = |p: DVec3| glam::DVec2::new((p - x).dot(u), (p - x).dot(v));
    let mut c = false;
    for i in 0..pts.len() {
        let (a, b) = (flat(pts[i]), flat(pts[(i + 1) % pts.len()]));
        if (a.y > 0.0) != (b.y > 0.0) && 0.0 < a.x - a.y * (b.x - a.x) / (b.y - a.y) {
            c = !c;
        }
    }
    c
}
