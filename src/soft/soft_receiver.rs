//! Where the soft-shadow arcs meet their receivers (§6.5 "compute swath-face
//! intersections"): a planar arc's segment between the points where its end nodes'
//! lines cross the receiver face's plane, a quadric arc's polyline through its
//! samples.

use std::collections::BTreeMap;

use glam::DVec3;

use super::soft_graph::{SoftArc, SoftGraph};
use crate::meshing::{Constraint, ConstraintKind};
use crate::scene::{Element, FaceId, Scene};
use crate::shadows::{Piece, face_plane, line_plane};

/// The faces an arc lands on: its receiver face, or, for an arc blocked by an edge or a
/// vertex, the faces around it that face the light's centroid.
#[must_use]
pub fn receiver_faces(scene: &Scene, graph: &SoftGraph, arc: &SoftArc) -> Vec<FaceId> {
    let around: Vec<FaceId> = match arc.receiver {
        Element::Face(f) => return vec![f],
        Element::Edge(e) => scene.edge_faces(e).to_vec(),
        Element::Vertex(v) => scene.vertex_faces(v).to_vec(),
    };
    let c = graph.light.centroid();
    around
        .into_iter()
        .filter(|&f| {
            let (p0, n) = face_plane(scene, f);
            n.dot(c - p0) > 0.0
        })
        .collect()
}

/// Where an arc lands on its receiver (§6.5): on each of its [`receiver_faces`], the
/// segment between its end nodes' lines crossed with the face's plane (every boundary
/// ending at a node on a face then ends at the same point), or, for a quadric arc, the
/// polyline through its samples, one piece per sample gap. Segments may leave the face:
/// the mesher clips them. Unlike the point light's walk, pieces are not carried to the
/// faces beyond the receiver.
#[must_use]
pub fn soft_arc_pieces(scene: &Scene, graph: &SoftGraph, arc: &SoftArc) -> Vec<Piece> {
    let mut out = Vec::new();
    for f in receiver_faces(scene, graph, arc) {
        if arc.samples.len() >= 2 {
            let k = arc.samples.len() - 1;
            let s = |i: usize| arc.span[0] + (arc.span[1] - arc.span[0]) * i as f64 / k as f64;
            out.extend(arc.samples.windows(2).enumerate().map(|(i, w)| Piece {
                face: f,
                span: [s(i), s(i + 1)],
                points: [w[0], w[1]],
            }));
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

/// The constraints of each face: the arcs' pieces ([`soft_arc_pieces`]) as shadow
/// constraints, in arc order.
#[must_use]
pub fn soft_constraints(scene: &Scene, graph: &SoftGraph) -> BTreeMap<FaceId, Vec<Constraint>> {
    let mut out: BTreeMap<FaceId, Vec<Constraint>> = BTreeMap::new();
    for arc in &graph.arcs {
        for p in soft_arc_pieces(scene, graph, arc) {
            out.entry(p.face).or_default().push(Constraint {
                a: p.points[0],
                b: p.points[1],
                kind: ConstraintKind::Shadow,
            });
        }
    }
    out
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
