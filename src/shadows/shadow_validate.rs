//! The graph invariants (§3.4; design.md "Consistent topology"), as a public check
//! callable after every stage: every arc has two existing, distinct end nodes; nodes
//! are unique and in key order; no two nodes within ε share their generators; on each
//! receiver, the boundaries form closed loops or end on the receiver's border, on
//! another boundary, or at a contact.

use std::collections::BTreeMap;

use glam::DVec3;

use super::shadow_graph::{Arc, Graph, Node};
use super::shadow_receiver::{arc_pieces, face_plane, line_plane, swath_line};
use super::shadow_swath::coincident_classes;
use crate::kernel::{EPS_TEST_ETA, FilteredKernel, Kernel};
use crate::scene::{Element, FaceId, Scene, VertexId};
use crate::stabbing::Generator;

/// One broken invariant.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Violation {
    /// An arc names a node that does not exist.
    MissingEnd {
        /// The arc.
        arc: usize,
        /// The missing node index.
        node: usize,
    },
    /// An arc starts and ends at the same node.
    SameEnds {
        /// The arc.
        arc: usize,
    },
    /// Two nodes out of key order, or with equal keys.
    NodeOrder {
        /// The later node.
        node: usize,
    },
    /// Two nodes with the same generators whose lines are within ε at every generator.
    DuplicateWithinEps {
        /// The first node.
        a: usize,
        /// The second node.
        b: usize,
    },
    /// An arc ends at a node on its receiver where no other boundary, border or contact
    /// is.
    OpenEnd {
        /// The arc.
        arc: usize,
        /// Its end node.
        node: usize,
        /// The receiver face.
        face: FaceId,
    },
}

/// Every broken invariant of `graph` (empty when it is well formed).
#[must_use]
pub fn check_graph(scene: &Scene, graph: &Graph) -> Vec<Violation> {
    let keys: Vec<_> = graph.nodes.iter().map(Node::key).collect();
    let mut out = structure(graph.arcs.iter().map(|a| a.ends), &keys);
    out.extend(duplicates(scene, graph));
    if out.is_empty() {
        out.extend(open_ends(scene, graph));
    }
    out
}

/// The arcs' ends that name no node or the same node twice, and the node keys out of
/// order or repeated (`keys` in node order).
pub(crate) fn structure<K: Ord>(ends: impl Iterator<Item = [usize; 2]>, keys: &[K]) -> Vec<Violation> {
    let mut out = Vec::new();
    for (i, e) in ends.enumerate() {
        for &x in &e {
            if x >= keys.len() {
                out.push(Violation::MissingEnd { arc: i, node: x });
            }
        }
        if e[0] == e[1] {
            out.push(Violation::SameEnds { arc: i });
        }
    }
    for i in 1..keys.len() {
        if keys[i - 1] >= keys[i] {
            out.push(Violation::NodeOrder { node: i });
        }
    }
    out
}

/// Panics with the list of violations if `graph` is not well formed.
pub fn assert_well_formed(scene: &Scene, graph: &Graph) {
    let v = check_graph(scene, graph);
    assert!(v.is_empty(), "the graph breaks {} invariant(s): {v:?}", v.len());
}

/// Nodes with the same kind and generators whose lines pass within ε of each other on
/// every generator edge.
fn duplicates(scene: &Scene, graph: &Graph) -> Vec<Violation> {
    let mut out = Vec::new();
    let nodes = &graph.nodes;
    let mut i = 0;
    while i < nodes.len() {
        let mut j = i + 1;
        while j < nodes.len() && nodes[j].kind == nodes[i].kind && nodes[j].generators == nodes[i].generators {
            j += 1;
        }
        for a in i..j {
            for b in a + 1..j {
                if same_within_eps(scene, &nodes[a], &nodes[b], graph.eps) {
                    out.push(Violation::DuplicateWithinEps { a, b });
                }
            }
        }
        i = j;
    }
    out
}

fn same_within_eps(scene: &Scene, a: &Node, b: &Node, eps: f64) -> bool {
    a.generators.iter().all(|g| match *g {
        Generator::Edge(e) => {
            let [p, q] = scene.edge_points(e);
            let at = |n: &Node| {
                let s = super::shadow_swath::edge_parameter(n.line, p, q);
                p + (q - p) * s
            };
            at(a).distance(at(b)) <= eps
        }
        _ => true,
    })
}

/// The boundaries ending at one point of a receiver face: how many, the first arc and
/// node seen there, whether one of them leaves the face there, and the nodes they end at.
#[derive(Default)]
struct EndPoint {
    degree: usize,
    first: Option<(usize, usize)>,
    leaves: bool,
    nodes: Vec<usize>,
}

/// Arc ends on a receiver face not closed by another boundary on that face, the face's
/// border, or a contact. An arc enriched with several silhouette edges stands for that
/// many boundaries merged within ε (a sliver's two sides), so it counts once per
/// silhouette edge among its generators. Nodes closer than ε along a silhouette edge
/// are one point of its swath's partition (§5.2, [`coincident_classes`]): the arcs
/// ending at any of them end at that one point, so they are counted together, and an
/// arc with both ends at one point of one face (the classes chain nodes across swaths)
/// is not counted there: it cannot close another boundary's end.
pub(crate) fn open_ends(scene: &Scene, graph: &Graph) -> Vec<Violation> {
    let class = coincident_classes(scene, &graph.nodes, &graph.silhouettes, graph.eps);
    let mut points: BTreeMap<(FaceId, usize), EndPoint> = BTreeMap::new();
    for (i, a) in graph.arcs.iter().enumerate() {
        let merged = a
            .generators
            .iter()
            .filter(|g| matches!(g, Generator::Edge(e) if graph.silhouettes.binary_search(e).is_ok()))
            .count()
            .max(1);
        let ends = end_faces(scene, graph, a);
        if let [(_, f0), (_, f1)] = ends[..]
            && f0 == f1
            && class[a.ends[0]] == class[a.ends[1]]
        {
            // Both ends at one point of one face: the arc closes nothing there.
            continue;
        }
        for (end, f) in ends {
            let n = a.ends[end];
            let point = points.entry((f, class[n])).or_default();
            point.degree += merged;
            point.first.get_or_insert((i, n));
            point.leaves |= leaves_face(scene, graph, a, end, f);
            point.nodes.push(n);
        }
    }
    points
        .into_iter()
        .filter(|((f, _), p)| {
            p.degree < 2 && !p.leaves && !p.nodes.iter().any(|&n| closed_at(scene, graph, &graph.nodes[n], *f))
        })
        .filter_map(|((f, _), p)| p.first.map(|(arc, node)| Violation::OpenEnd { arc, node, face: f }))
        .collect()
}

/// Whether a boundary ending at `node` on face `f` is closed there without another
/// boundary: on the face's border or at a contact.
fn closed_at(scene: &Scene, graph: &Graph, node: &Node, f: FaceId) -> bool {
    on_border(scene, node, f) || line_meets_border(scene, node, f, graph.eps) || at_contact(scene, node, f, graph.eps)
}

/// The face each end of an arc lands on (end index, face): for a receiver face, the faces of its pieces at the arc's two
/// ends ([`arc_pieces`]; an end no piece reaches leaves the receiver surface at a border
/// and has no face).
fn end_faces(scene: &Scene, graph: &Graph, a: &Arc) -> Vec<(usize, FaceId)> {
    let pieces = arc_pieces(scene, graph, a);
    let mut out = Vec::new();
    if let Some(p) = pieces.first().filter(|p| p.span[0] == a.span[0]) {
        out.push((0, p.face));
    }
    if let Some(p) = pieces.last().filter(|p| p.span[1] == a.span[1]) {
        out.push((1, p.face));
    }
    out
}

/// Whether the arc's segment on face `f` reaches the face's border at end `end`: its
/// endpoint (the swath line there crossed with the face's plane) lies outside the face
/// or within ε(1 + η) of its border, so the boundary leaves the receiver there.
fn leaves_face(scene: &Scene, graph: &Graph, arc: &Arc, end: usize, f: FaceId) -> bool {
    let plane = face_plane(scene, f);
    let line = swath_line(scene, graph.light, arc, arc.span[end]);
    let Some(p) = line_plane(line, plane) else {
        return true;
    };
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let n = plane.1;
    let wide = graph.eps * (1.0 + EPS_TEST_ETA);
    (0..pts.len()).any(|i| {
        let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
        let outward = (b - a).cross(n);
        let len = outward.length();
        len > 0.0 && (p - a).dot(outward) / len >= -wide
    })
}

/// Whether the node meets the border of face `f`: one of its generators, met
/// generators, blocker or closing elements is a vertex or an edge of `f`.
fn on_border(scene: &Scene, node: &Node, f: FaceId) -> bool {
    let face: &[VertexId] = scene.face(f);
    let vertex_of_f = |v: VertexId| face.contains(&v);
    let edge_of_f = |e: crate::scene::EdgeId| scene.edge_vertices(e).iter().all(|&v| vertex_of_f(v));
    let gens = node.generators.iter().chain(&node.met).map(|g| match *g {
        Generator::Vertex(v) => Some(Element::Vertex(v)),
        Generator::Edge(e) => Some(Element::Edge(e)),
        Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => None,
    });
    let elements = gens.chain(node.closing.iter().map(|e| Some(*e))).chain([node.blocker]);
    elements.flatten().any(|e| match e {
        Element::Vertex(v) => vertex_of_f(v),
        Element::Edge(e) => edge_of_f(e),
        Element::Face(_) => false,
    })
}

/// Whether the node's line ε-hits the border of face `f` (one of its edges, within
/// ε(1 + η)): the boundary ends on the receiver's border at this ε even where the
/// walk did not record that edge (an edge met through its endpoint, or one that
/// blocked).
fn line_meets_border(scene: &Scene, node: &Node, f: FaceId, eps: f64) -> bool {
    let k = FilteredKernel::new();
    let pts: Vec<_> = scene.face_points(f).collect();
    let wide = eps * (1.0 + EPS_TEST_ETA);
    (0..pts.len()).any(|i| k.edge_hit(pts[i], pts[(i + 1) % pts.len()], node.line, wide))
}

/// Whether the node passes through a vertex, or along an edge, lying on face `f`'s
/// plane within ε(1 + η): the boundary starts at a contact (§6.2).
fn at_contact(scene: &Scene, node: &Node, f: FaceId, eps: f64) -> bool {
    let (p0, n) = face_plane(scene, f);
    let len = n.length();
    if len == 0.0 {
        return false;
    }
    let on_plane = |v: VertexId| (scene.vertex(v) - p0).dot(n).abs() / len <= eps * (1.0 + EPS_TEST_ETA);
    node.met.iter().any(|g| match *g {
        Generator::Vertex(v) => on_plane(v),
        Generator::Edge(e) => scene.edge_vertices(e).into_iter().all(on_plane),
        _ => false,
    })
}
