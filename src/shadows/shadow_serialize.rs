//! The canonical serialization of a graph: nodes and arcs in key order, keys from
//! generator ids only, coordinates rounded to a power of ten above ε so that the text
//! is the same on every platform and for every thread count. JSON for tools and a
//! readable form for snapshot reviews.

use std::fmt::Write as _;

use glam::DVec3;
use serde_json::{Value, json};

use super::shadow_graph::{Graph, Node};
use crate::scene::Element;
use crate::stabbing::{Generator, Light};

/// Shown coordinates are rounded to the power of ten at least this many times ε: far
/// enough above ε that the rounding of the engine (within η·ε) cannot change them
/// except at a rounding boundary.
pub const COORDINATE_ROUNDING_EPS: f64 = 100.0;

/// The rounding step for coordinates at `eps`, and its number of decimals.
fn step(eps: f64) -> (f64, usize) {
    let e = (eps.max(f64::MIN_POSITIVE) * COORDINATE_ROUNDING_EPS).log10().ceil();
    let e = e.clamp(-12.0, 6.0);
    (10f64.powf(e), (-e).max(0.0) as usize)
}

/// A point rounded relative to ε, as text.
#[must_use]
pub fn rounded_point(p: DVec3, eps: f64) -> String {
    let (q, d) = step(eps);
    let r = |x: f64| {
        let v = (x / q).round() * q;
        // Avoid "-0.000".
        let v = if v == 0.0 { 0.0 } else { v };
        format!("{v:.d$}")
    };
    format!("({}, {}, {})", r(p.x), r(p.y), r(p.z))
}

/// The short name of a generator: `v12`, `e7`, `light`, and for an area light `lv2`
/// (its vertex 2) and `le2` (its edge from vertex 2 to vertex 3).
#[must_use]
pub fn generator_name(g: Generator) -> String {
    match g {
        Generator::Light => "light".into(),
        Generator::LightVertex(i) => format!("lv{i}"),
        Generator::LightEdge(i) => format!("le{i}"),
        Generator::Vertex(v) => format!("v{}", v.0),
        Generator::Edge(e) => format!("e{}", e.0),
    }
}

/// The short name of an element: `v12`, `e7`, `f3`.
#[must_use]
pub fn element_name(e: Element) -> String {
    match e {
        Element::Vertex(v) => format!("v{}", v.0),
        Element::Edge(x) => format!("e{}", x.0),
        Element::Face(f) => format!("f{}", f.0),
    }
}

fn names(gs: &[Generator]) -> String {
    gs.iter().map(|g| generator_name(*g)).collect::<Vec<_>>().join(" ")
}

fn light_text(light: Light, eps: f64) -> String {
    match light {
        Light::Point(p) => format!("point {}", rounded_point(p, eps)),
        Light::Directional(d) => format!("directional {}", rounded_point(d, eps)),
    }
}

fn node_text(n: &Node, eps: f64) -> String {
    let mut s = format!("{:?} [{}]", n.kind, names(&n.generators));
    s.push_str(&ending_text((n.root, n.crossing), n.blocker, n.receiver_point, eps));
    s
}

/// The end of a node's readable line: its root (when not 0), crossing flag, and
/// receiver with its rounded point (or `escapes`).
pub(crate) fn ending_text(
    (root, crossing): (u8, bool),
    blocker: Option<Element>,
    receiver_point: Option<DVec3>,
    eps: f64,
) -> String {
    let mut s = String::new();
    if root != 0 {
        let _ = write!(s, " root {root}");
    }
    if crossing {
        s.push_str(" crossing");
    }
    match (blocker, receiver_point) {
        (Some(b), Some(p)) => {
            let _ = write!(s, " -> {} at {}", element_name(b), rounded_point(p, eps));
        }
        _ => s.push_str(" escapes"),
    }
    s
}

/// The readable form: one line per node (`n0`, `n1`, … in key order) and per arc.
#[must_use]
pub fn readable(graph: &Graph) -> String {
    let eps = graph.eps;
    let mut s = String::new();
    let _ = writeln!(s, "light {}", light_text(graph.light, eps));
    let _ = writeln!(
        s,
        "silhouette edges {}, nodes {}, arcs {}",
        graph.silhouettes.len(),
        graph.nodes.len(),
        graph.arcs.len()
    );
    for (i, n) in graph.nodes.iter().enumerate() {
        let _ = writeln!(s, "n{i} {}", node_text(n, eps));
    }
    for a in &graph.arcs {
        let _ = writeln!(
            s,
            "arc [{}] n{} - n{} on {}",
            names(&a.generators),
            a.ends[0],
            a.ends[1],
            element_name(a.receiver)
        );
    }
    s
}

/// The JSON form: light, ε, silhouette edges, nodes and arcs with their keys, receivers
/// and rounded receiver points.
#[must_use]
pub fn to_json(graph: &Graph) -> Value {
    let eps = graph.eps;
    let nodes: Vec<Value> = graph
        .nodes
        .iter()
        .enumerate()
        .map(|(i, n)| {
            json!({
                "id": i,
                "kind": format!("{:?}", n.kind),
                "generators": n.generators.iter().map(|g| generator_name(*g)).collect::<Vec<_>>(),
                "root": n.root,
                "crossing": n.crossing,
                "met": n.met.iter().map(|g| generator_name(*g)).collect::<Vec<_>>(),
                "blocker": n.blocker.map(element_name),
                "closing": n.closing.iter().map(|e| element_name(*e)).collect::<Vec<_>>(),
                "receiver_point": n.receiver_point.map(|p| rounded_point(p, eps)),
            })
        })
        .collect();
    let arcs: Vec<Value> = graph
        .arcs
        .iter()
        .map(|a| {
            json!({
                "edge": format!("e{}", a.edge.0),
                "generators": a.generators.iter().map(|g| generator_name(*g)).collect::<Vec<_>>(),
                "ends": a.ends,
                "receiver": element_name(a.receiver),
                "receiver_point": rounded_point(a.receiver_point, eps),
            })
        })
        .collect();
    json!({
        "light": light_text(graph.light, eps),
        "eps": eps,
        "silhouette_edges": graph.silhouettes.iter().map(|e| format!("e{}", e.0)).collect::<Vec<_>>(),
        "nodes": nodes,
        "arcs": arcs,
    })
}
