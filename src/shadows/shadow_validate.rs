//! The graph invariants (§3.4; design.md "Consistent topology"), as a public check
//! callable after every stage: every arc has two existing, distinct end nodes; nodes
//! are unique and in key order; no two nodes within ε share their generators; on each
//! receiver, the boundaries form closed loops or end on the receiver's border, on
//! another boundary, or at a contact.

use super::shadow_graph::{Graph, Node};
use super::shadow_receiver::face_plane;
use crate::kernel::EPS_TEST_ETA;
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
    let mut out = Vec::new();
    let n = graph.nodes.len();
    for (i, a) in graph.arcs.iter().enumerate() {
        for &e in &a.ends {
            if e >= n {
                out.push(Violation::MissingEnd { arc: i, node: e });
            }
        }
        if a.ends[0] == a.ends[1] {
            out.push(Violation::SameEnds { arc: i });
        }
    }
    for i in 1..n {
        if graph.nodes[i - 1].key() >= graph.nodes[i].key() {
            out.push(Violation::NodeOrder { node: i });
        }
    }
    out.extend(duplicates(scene, graph));
    if out.is_empty() {
        out.extend(open_ends(scene, graph));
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

/// Arc ends on a receiver face not closed by another arc on that face, the face's
/// border, or a contact.
fn open_ends(scene: &Scene, graph: &Graph) -> Vec<Violation> {
    let mut ends: Vec<(FaceId, usize, usize)> = Vec::new();
    for (i, a) in graph.arcs.iter().enumerate() {
        if let Element::Face(f) = a.receiver {
            ends.extend(a.ends.iter().map(|&n| (f, n, i)));
        }
    }
    ends.sort_unstable();
    let mut out = Vec::new();
    for (idx, &(f, n, arc)) in ends.iter().enumerate() {
        let shared = (idx > 0 && ends[idx - 1].0 == f && ends[idx - 1].1 == n)
            || (idx + 1 < ends.len() && ends[idx + 1].0 == f && ends[idx + 1].1 == n);
        if !shared && !on_border(scene, &graph.nodes[n], f) && !at_contact(scene, &graph.nodes[n], f, graph.eps) {
            out.push(Violation::OpenEnd { arc, node: n, face: f });
        }
    }
    out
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
        Generator::Light => None,
    });
    let elements = gens.chain(node.closing.iter().map(|e| Some(*e))).chain([node.blocker]);
    elements.flatten().any(|e| match e {
        Element::Vertex(v) => vertex_of_f(v),
        Element::Edge(e) => edge_of_f(e),
        Element::Face(_) => false,
    })
}

/// Whether the node passes through a vertex lying on face `f`'s plane within
/// ε(1 + η): the boundary starts at a contact (§6.2).
fn at_contact(scene: &Scene, node: &Node, f: FaceId, eps: f64) -> bool {
    let (p0, n) = face_plane(scene, f);
    let len = n.length();
    if len == 0.0 {
        return false;
    }
    node.met.iter().any(|g| match *g {
        Generator::Vertex(v) => (scene.vertex(v) - p0).dot(n).abs() / len <= eps * (1.0 + EPS_TEST_ETA),
        _ => false,
    })
}
