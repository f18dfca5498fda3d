//! Naming the i-vertices (report §6.2): which pair of scene elements a contact or an
//! intersection point stands for, and where that i-vertex lies.
//!
//! An i-vertex is identified by its element pair (its *key*) and its location is a
//! function of the key alone, so that every face pair that meets it names and places it
//! the same way. A point found in the ε-neighbourhood of a face is named by the most
//! specific element it is within ε of: a vertex, else an edge, else the face itself.

use super::imesh_geometry::{FaceTable, FaceView, point_segment_dist2, segment_segment};
use super::imesh_types::{IEdgeKind, IVertexKind};
use crate::scene::{EdgeId, Element, Scene, VertexId};
use glam::DVec3;

/// The element pair of an i-element, in the order documented by [`IVertexKind`] and
/// [`IEdgeKind`].
pub(super) type Key = [Element; 2];

/// The ε-tests of one build.
#[derive(Clone, Copy, Debug)]
pub(super) struct Ctx<'a> {
    pub faces: &'a FaceTable,
    /// ε, and ε² for the squared distances.
    pub eps: f64,
    pub eps2: f64,
}

/// An edge with its endpoints in the order of [`Scene::edge_vertices`].
#[derive(Clone, Copy, Debug)]
pub(super) struct EdgeRef {
    pub id: EdgeId,
    pub ends: [VertexId; 2],
    pub points: [DVec3; 2],
}

impl EdgeRef {
    /// Edge `k` of a face.
    pub(super) fn of(face: &FaceView<'_>, k: usize) -> EdgeRef {
        let (a, b) = (face.vertices[k], face.vertices[(k + 1) % face.vertices.len()]);
        EdgeRef {
            id: face.edges[k],
            ends: if a < b { [a, b] } else { [b, a] },
            points: face.edge_points[k],
        }
    }

    /// The endpoint nearer `x` (the first on ties).
    fn nearer_end(&self, x: DVec3) -> usize {
        usize::from((x - self.points[1]).length_squared() < (x - self.points[0]).length_squared())
    }
}

/// The key of two vertices in contact, smaller id first.
fn vertex_pair(v: VertexId, w: VertexId) -> Key {
    [Element::Vertex(v.min(w)), Element::Vertex(v.max(w))]
}

/// The key of two edges, smaller id first.
pub(super) fn edge_pair(e: EdgeId, h: EdgeId) -> Key {
    [Element::Edge(e.min(h)), Element::Edge(e.max(h))]
}

/// The contact of vertex `v` (at `p`) with face `g` (§6.2 contact i-vertex): with its
/// nearest corner within ε, else its nearest edge within ε, else the face if within ε.
pub(super) fn vertex_contact(ctx: &Ctx<'_>, v: VertexId, p: DVec3, g: &FaceView<'_>) -> Option<Key> {
    let (i, d2) = g.nearest_corner(p);
    if d2 <= ctx.eps2 {
        return Some(vertex_pair(v, g.vertices[i]));
    }
    let (i, d2) = g.nearest_edge(p);
    if d2 <= ctx.eps2 {
        return Some([Element::Vertex(v), Element::Edge(g.edges[i])]);
    }
    (g.has_plane() && g.dist2(p) <= ctx.eps2).then_some([Element::Vertex(v), Element::Face(g.id)])
}

/// The contact of vertex `v` (at `p`) with edge `h`: with its nearer endpoint within ε,
/// else with the edge if within ε.
pub(super) fn vertex_edge_contact(ctx: &Ctx<'_>, v: VertexId, p: DVec3, h: &EdgeRef) -> Option<Key> {
    let k = h.nearer_end(p);
    if (p - h.points[k]).length_squared() <= ctx.eps2 {
        return Some(vertex_pair(v, h.ends[k]));
    }
    let [a, b] = h.points;
    (point_segment_dist2(p, a, b) <= ctx.eps2).then_some([Element::Vertex(v), Element::Edge(h.id)])
}

/// The i-vertex of the point `x` of edge `e` that lies within ε of face `g`:
///
/// 1. within ε of an endpoint of `e` that is in contact with `g`: that contact;
/// 2. within ε of a corner `w` of `g`: the contact of `w` with `e` (a vertex on an edge);
/// 3. within ε of an edge `h` of `g` (or on the edge `boundary` of `g`, when the caller
///    knows it): the intersection of `e` and `h`;
/// 4. within ε of `g`: the intersection of `e` with `g` (then `x` must be the crossing
///    point of `e` with the plane of `g`, the location of that i-vertex).
pub(super) fn edge_point_key(
    ctx: &Ctx<'_>,
    e: &EdgeRef,
    x: DVec3,
    g: &FaceView<'_>,
    boundary: Option<usize>,
) -> Option<Key> {
    let k = e.nearer_end(x);
    let near_end = (x - e.points[k]).length_squared() <= ctx.eps2;
    if let Some(key) = near_end
        .then(|| vertex_contact(ctx, e.ends[k], e.points[k], g))
        .flatten()
    {
        return Some(key);
    }
    let (i, d2) = g.nearest_corner(x);
    if d2 <= ctx.eps2 {
        return Some([Element::Vertex(g.vertices[i]), Element::Edge(e.id)]);
    }
    if let Some(h) = boundary {
        return Some(edge_pair(e.id, g.edges[h]));
    }
    let (i, d2) = g.nearest_edge(x);
    if d2 <= ctx.eps2 {
        return Some(edge_pair(e.id, g.edges[i]));
    }
    (g.has_plane() && g.dist2(x) <= ctx.eps2).then_some([Element::Edge(e.id), Element::Face(g.id)])
}

/// The kind of an i-vertex key: a vertex first is a contact, an edge first an
/// intersection.
pub(super) fn vertex_kind(key: &Key) -> IVertexKind {
    match key[0] {
        Element::Vertex(_) => IVertexKind::Contact,
        _ => IVertexKind::Intersection,
    }
}

/// The location of the i-vertex of a key (§6.2): the vertex; the midpoint of two
/// vertices; the midpoint of the nearest points of two edges; the crossing point of an
/// edge with a face's plane.
pub(super) fn vertex_point(scene: &Scene, faces: &FaceTable, key: &Key) -> DVec3 {
    match *key {
        [Element::Vertex(v), Element::Vertex(w)] => 0.5 * (scene.vertex(v) + scene.vertex(w)),
        [Element::Vertex(v), _] => scene.vertex(v),
        [Element::Edge(e), Element::Edge(h)] => {
            let ([p1, q1], [p2, q2]) = (scene.edge_points(e), scene.edge_points(h));
            let (c1, c2, _) = segment_segment(p1, q1, p2, q2);
            0.5 * (c1 + c2)
        }
        [Element::Edge(e), Element::Face(f)] => {
            let [p, q] = scene.edge_points(e);
            faces.face(f).crossing(p, q)
        }
        // No other key is ever formed; its first element's location is a harmless answer.
        [first, _] => element_point(scene, first),
    }
}

/// A representative point of an element (its first vertex).
fn element_point(scene: &Scene, e: Element) -> DVec3 {
    match e {
        Element::Vertex(v) => scene.vertex(v),
        Element::Edge(x) => scene.edge_points(x)[0],
        Element::Face(f) => scene.vertex(scene.face(f)[0]),
    }
}

/// The kind of an i-edge key: two faces are an intersection, the rest contacts.
pub(super) fn edge_kind(key: &Key) -> IEdgeKind {
    match key {
        [Element::Face(_), Element::Face(_)] => IEdgeKind::Intersection,
        _ => IEdgeKind::Contact,
    }
}
