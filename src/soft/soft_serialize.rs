//! The canonical serialization of a soft graph (as the point light's, §6.3): nodes and
//! arcs in key order, keys from generator ids only, coordinates rounded to a power of
//! ten above ε ([`COORDINATE_ROUNDING_EPS`](crate::shadows::COORDINATE_ROUNDING_EPS)),
//! so that the text is the same on every platform and for every thread count.

use std::fmt::Write as _;

use serde_json::{Value, json};

use super::soft_graph::{Boundary, SoftArc, SoftGraph, SoftNode};
use crate::shadows::{element_name, ending_text, generator_name, rounded_point};
use crate::stabbing::Generator;

fn names(gs: &[Generator]) -> String {
    gs.iter().map(|g| generator_name(*g)).collect::<Vec<_>>().join(" ")
}

fn light_text(graph: &SoftGraph) -> String {
    let pts: Vec<String> = graph
        .light
        .vertices()
        .iter()
        .map(|p| rounded_point(*p, graph.eps))
        .collect();
    format!("area {}", pts.join(" "))
}

fn node_text(n: &SoftNode, eps: f64) -> String {
    let mut s = format!("{:?} [{}]", n.kind, names(&n.generators));
    if let Some(f) = n.plane_face {
        let _ = write!(s, " plane f{}", f.0);
    }
    s.push_str(&ending_text((n.root, n.crossing), n.blocker, n.receiver_point, eps));
    s
}

fn boundary_text(b: Option<Boundary>) -> String {
    b.map_or_else(|| "untagged".to_owned(), |b| format!("{b:?}"))
}

fn arc_tags(a: &SoftArc) -> String {
    format!("{:?} {:?} {}", a.kind, a.discontinuity, boundary_text(a.boundary))
}

/// The readable form: the light, the counts, one line per node (`n0`, `n1`, … in key
/// order), per arc (kind, generators, ends, receiver, order and boundary) and per
/// contact arc (order, boundary, receiver, segment).
#[must_use]
pub fn soft_readable(graph: &SoftGraph) -> String {
    let eps = graph.eps;
    let mut s = String::new();
    let _ = writeln!(s, "light {}", light_text(graph));
    let support: Vec<String> = graph.support.iter().map(|f| format!("f{}", f.0)).collect();
    let _ = writeln!(
        s,
        "support [{}], nodes {}, arcs {}",
        support.join(" "),
        graph.nodes.len(),
        graph.arcs.len()
    );
    for (i, n) in graph.nodes.iter().enumerate() {
        let _ = writeln!(s, "n{i} {}", node_text(n, eps));
    }
    for a in &graph.arcs {
        let _ = writeln!(
            s,
            "arc {} [{}] n{} - n{} on {}",
            arc_tags(a),
            names(&a.generators),
            a.ends[0],
            a.ends[1],
            element_name(a.receiver)
        );
    }
    for c in &graph.contacts {
        let _ = writeln!(
            s,
            "contact {:?} {} on f{} from {} to {}",
            c.discontinuity,
            boundary_text(c.boundary),
            c.receiver.0,
            rounded_point(c.segment[0], eps),
            rounded_point(c.segment[1], eps)
        );
    }
    s
}

/// The JSON form: light, ε, support faces, nodes and arcs with their keys, receivers,
/// rounded receiver points and tags, and the contact arcs (D0).
#[must_use]
pub fn soft_to_json(graph: &SoftGraph) -> Value {
    let eps = graph.eps;
    let gens = |gs: &[Generator]| gs.iter().map(|g| generator_name(*g)).collect::<Vec<_>>();
    let nodes: Vec<Value> = graph
        .nodes
        .iter()
        .enumerate()
        .map(|(i, n)| {
            json!({
                "id": i,
                "kind": format!("{:?}", n.kind),
                "generators": gens(&n.generators),
                "plane_face": n.plane_face.map(|f| format!("f{}", f.0)),
                "root": n.root,
                "crossing": n.crossing,
                "met": gens(&n.met),
                "blocker": n.blocker.map(element_name),
                "receiver_point": n.receiver_point.map(|p| rounded_point(p, eps)),
            })
        })
        .collect();
    let arcs: Vec<Value> = graph
        .arcs
        .iter()
        .map(|a| {
            json!({
                "kind": format!("{:?}", a.kind),
                "swath": gens(&a.swath),
                "generators": gens(&a.generators),
                "ends": a.ends,
                "receiver": element_name(a.receiver),
                "receiver_point": rounded_point(a.receiver_point, eps),
                "discontinuity": format!("{:?}", a.discontinuity),
                "boundary": a.boundary.map(|b| format!("{b:?}")),
                "samples": a.samples.iter().map(|p| rounded_point(*p, eps)).collect::<Vec<_>>(),
            })
        })
        .collect();
    let contacts: Vec<Value> = graph
        .contacts
        .iter()
        .map(|c| {
            json!({
                "receiver": format!("f{}", c.receiver.0),
                "segment": c.segment.map(|p| rounded_point(p, eps)),
                "discontinuity": format!("{:?}", c.discontinuity),
                "boundary": c.boundary.map(|b| format!("{b:?}")),
            })
        })
        .collect();
    json!({
        "light": light_text(graph),
        "eps": eps,
        "support_faces": graph.support.iter().map(|f| format!("f{}", f.0)).collect::<Vec<_>>(),
        "nodes": nodes,
        "arcs": arcs,
        "contacts": contacts,
    })
}
