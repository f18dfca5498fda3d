//! The soft graph's invariants (§3.4; design.md "Consistent topology"): every arc has
//! two existing, distinct end nodes; nodes are unique and in key order; no two nodes
//! within ε share their generators; on each receiver, the boundaries form closed loops
//! or end on the receiver's border, on another boundary, or at a contact.
//!
//! An arc's end on a face is its end node's line crossed with the face's plane
//! ([`soft_arc_pieces`]).

use std::collections::BTreeMap;

use glam::DVec3;

use super::soft_graph::{SoftGraph, SoftNode};
use super::soft_receiver::{in_face, nearest_on_segment, soft_arc_pieces};
use crate::kernel::{EPS_TEST_ETA, FilteredKernel, Kernel};
use crate::scene::{Element, FaceId, Scene, VertexId};
use crate::shadows::{Piece, Violation, edge_parameter, face_plane};
use crate::stabbing::Generator;

/// Every broken invariant of `graph` (empty when it is well formed).
#[must_use]
pub fn check_soft_graph(scene: &Scene, graph: &SoftGraph) -> Vec<Violation> {
    let keys: Vec<_> = graph.nodes.iter().map(SoftNode::key).collect();
    let mut out = crate::shadows::structure(graph.arcs.iter().map(|a| a.ends), &keys);
    out.extend(duplicates(scene, graph));
    if out.is_empty() {
        out.extend(open_ends(scene, graph));
    }
    out
}

/// Panics with the list of violations if `graph` is not well formed.
pub fn assert_soft_well_formed(scene: &Scene, graph: &SoftGraph) {
    let v = check_soft_graph(scene, graph);
    assert!(v.is_empty(), "the soft graph breaks {} invariant(s): {v:?}", v.len());
}

/// Nodes with the same kind, generators and plane face whose lines pass within ε of
/// each other on every generator edge (scene or light).
fn duplicates(scene: &Scene, graph: &SoftGraph) -> Vec<Violation> {
    let nodes = &graph.nodes;
    let same =
        |a: &SoftNode, b: &SoftNode| a.kind == b.kind && a.generators == b.generators && a.plane_face == b.plane_face;
    let mut out = Vec::new();
    let mut i = 0;
    while i < nodes.len() {
        let mut j = i + 1;
        while j < nodes.len() && same(&nodes[i], &nodes[j]) {
            j += 1;
        }
        for a in i..j {
            for b in a + 1..j {
                if within_eps(scene, graph, &nodes[a], &nodes[b]) {
                    out.push(Violation::DuplicateWithinEps { a, b });
                }
            }
        }
        i = j;
    }
    out
}

fn within_eps(scene: &Scene, graph: &SoftGraph, a: &SoftNode, b: &SoftNode) -> bool {
    let close = |[p, q]: [DVec3; 2]| {
        let at = |n: &SoftNode| p + (q - p) * edge_parameter(n.line, p, q);
        at(a).distance(at(b)) <= graph.eps
    };
    a.generators.iter().all(|g| match *g {
        Generator::Edge(e) => close(scene.edge_points(e)),
        Generator::LightEdge(j) => {
            a.line.origin.distance(b.line.origin) <= graph.eps || close(graph.light.edge(j as usize))
        }
        _ => true,
    })
}

/// One end of a piece on a face: (face, node) → (boundaries ending there, an arc, does
/// one of them leave the face there).
type Ends = BTreeMap<(FaceId, usize), (usize, usize, bool)>;

/// Arc ends on a receiver face closed by no other boundary ending there, no border,
/// no contact and no other boundary passing there. An arc that lies within ε of one
/// point of its face (a sub-swath between nodes within ε) is no boundary there: it
/// would close the ends at that point by itself.
fn open_ends(scene: &Scene, graph: &SoftGraph) -> Vec<Violation> {
    let mut ends: Ends = BTreeMap::new();
    let mut segments: BTreeMap<FaceId, Vec<(usize, [DVec3; 2])>> = BTreeMap::new();
    let wide = graph.eps * (1.0 + EPS_TEST_ETA);
    for (i, a) in graph.arcs.iter().enumerate() {
        let pieces = soft_arc_pieces(scene, graph, a);
        let mut by_face: BTreeMap<FaceId, Vec<&Piece>> = BTreeMap::new();
        for p in &pieces {
            by_face.entry(p.face).or_default().push(p);
        }
        for (f, ps) in by_face {
            let first = ps.first().map(|p| p.points[0]);
            let last = ps.last().map(|p| p.points[1]);
            if let (Some(x), Some(y)) = (first, last)
                && ps.len() == pieces.len()
                && x.distance(y) <= wide
            {
                // The whole arc within ε of one point of the face: it closes nothing.
                continue;
            }
            segments.entry(f).or_default().extend(ps.iter().map(|p| (i, p.points)));
            for (end, x) in [(0, first), (1, last)] {
                let Some(x) = x else { continue };
                let leaves = leaves_face(scene, f, x, wide);
                let entry = ends.entry((f, a.ends[end])).or_insert((0, i, false));
                entry.0 += 1;
                entry.2 |= leaves;
            }
        }
    }
    ends.into_iter()
        .filter(|&((f, n), (d, arc, leaves))| {
            let node = &graph.nodes[n];
            let x = node_point(scene, node, f);
            d < 2
                && !leaves
                && !on_border(scene, node, f)
                && !line_meets_border(scene, node, f, wide)
                && !at_contact(scene, node, f, wide)
                && !x.is_some_and(|x| on_other(&segments, f, arc, x, wide))
        })
        .map(|((f, n), (_, arc, _))| Violation::OpenEnd { arc, node: n, face: f })
        .collect()
}

fn node_point(scene: &Scene, node: &SoftNode, f: FaceId) -> Option<DVec3> {
    crate::shadows::line_plane(node.line, face_plane(scene, f))
}

/// Whether `x` lies within `wide` of another arc's segment on face `f` (a boundary
/// ending on another boundary).
fn on_other(segments: &BTreeMap<FaceId, Vec<(usize, [DVec3; 2])>>, f: FaceId, arc: usize, x: DVec3, wide: f64) -> bool {
    segments.get(&f).is_some_and(|list| {
        list.iter()
            .any(|&(i, s)| i != arc && nearest_on_segment(x, s).distance(x) <= wide)
    })
}

/// Whether the point `x` of face `f`'s plane lies outside the face or within `wide` of
/// its border.
fn leaves_face(scene: &Scene, f: FaceId, x: DVec3, wide: f64) -> bool {
    let (_, n) = face_plane(scene, f);
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let Some(n) = n.try_normalize() else { return true };
    let near_border =
        (0..pts.len()).any(|i| nearest_on_segment(x, [pts[i], pts[(i + 1) % pts.len()]]).distance(x) <= wide);
    near_border || !in_face(&pts, n, x)
}

/// Whether the node meets the border of face `f`: one of its generators, met
/// generators or blocker is a vertex or an edge of `f`.
fn on_border(scene: &Scene, node: &SoftNode, f: FaceId) -> bool {
    let face: &[VertexId] = scene.face(f);
    let vertex_of_f = |v: VertexId| face.contains(&v);
    let gens = node.generators.iter().chain(&node.met).filter_map(|g| match *g {
        Generator::Vertex(v) => Some(Element::Vertex(v)),
        Generator::Edge(e) => Some(Element::Edge(e)),
        _ => None,
    });
    gens.chain(node.blocker).any(|e| match e {
        Element::Vertex(v) => vertex_of_f(v),
        Element::Edge(e) => scene.edge_vertices(e).iter().all(|&v| vertex_of_f(v)),
        Element::Face(_) => false,
    })
}

/// Whether the node's line ε-hits an edge of face `f`.
fn line_meets_border(scene: &Scene, node: &SoftNode, f: FaceId, wide: f64) -> bool {
    let k = FilteredKernel::new();
    let pts: Vec<_> = scene.face_points(f).collect();
    (0..pts.len()).any(|i| k.edge_hit(pts[i], pts[(i + 1) % pts.len()], node.line, wide))
}

/// Whether the boundary ends at a contact with face `f` (§6.2): the node passes
/// through a vertex on `f`'s plane, or it is blocked, off `f`, by an element touching
/// `f`'s plane (an occluder standing on the receiver: the boundary goes under it there,
/// along the contact's i-edge).
fn at_contact(scene: &Scene, node: &SoftNode, f: FaceId, wide: f64) -> bool {
    let (p0, n) = face_plane(scene, f);
    let Some(n) = n.try_normalize() else { return false };
    let on_plane = |v: VertexId| (scene.vertex(v) - p0).dot(n).abs() <= wide;
    let through = node
        .met
        .iter()
        .any(|g| matches!(*g, Generator::Vertex(v) if on_plane(v)));
    let blocker: Vec<VertexId> = match node.blocker {
        Some(Element::Face(b)) if b != f => scene.face(b).to_vec(),
        Some(Element::Edge(e)) => scene.edge_vertices(e).to_vec(),
        Some(Element::Vertex(v)) => vec![v],
        _ => Vec::new(),
    };
    through || blocker.into_iter().any(on_plane)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::casting::GridHits;
    use crate::soft::{AreaLight, soft_skeleton};

    /// A box over a floor under a square light.
    fn box_scene() -> (Scene, AreaLight) {
        let v = DVec3::new;
        let mut vs: Vec<DVec3> = (0..8)
            .map(|i| {
                let s = |bit: i32| if i & bit == 0 { -1.0 } else { 1.0 };
                v(0.1 + 0.5 * s(1), 1.5 + 0.25 * s(2), 0.05 + 0.4 * s(4))
            })
            .collect();
        let mut faces: Vec<Vec<u32>> = vec![
            vec![0, 2, 3, 1],
            vec![4, 5, 7, 6],
            vec![0, 1, 5, 4],
            vec![2, 6, 7, 3],
            vec![0, 4, 6, 2],
            vec![1, 3, 7, 5],
        ];
        vs.extend([v(-6., 0., -6.), v(-6., 0., 6.), v(6., 0., 6.), v(6., 0., -6.)]);
        faces.push(vec![8, 9, 10, 11]);
        let scene = Scene::from_faces(vs, faces).expect("a box over a floor");
        let light = AreaLight::new(vec![
            v(-0.5, 3., -0.5),
            v(0.5, 3., -0.5),
            v(0.5, 3., 0.5),
            v(-0.5, 3., 0.5),
        ])
        .expect("a square light");
        (scene, light)
    }

    /// An open end stays open when an arc lying at its point (from the point back to
    /// it) is added: such an arc closes nothing.
    #[test]
    fn an_arc_at_one_point_closes_nothing() {
        let (scene, light) = box_scene();
        let k = FilteredKernel::new();
        let eps = scene.default_eps();
        let hits = GridHits::new(&scene, &k, eps);
        let (g, _) = soft_skeleton(&k, &hits, &light, eps, &());
        assert!(open_ends(&scene, &g).is_empty());
        let mut tried = 0;
        for n in 0..g.nodes.len() {
            let at: Vec<usize> = (0..g.arcs.len()).filter(|&a| g.arcs[a].ends.contains(&n)).collect();
            let (Some(&keep), true) = (at.first(), at.len() >= 2) else {
                continue;
            };
            let mut cut = g.clone();
            cut.arcs = (0..g.arcs.len())
                .filter(|a| *a == keep || !at.contains(a))
                .map(|a| g.arcs[a].clone())
                .collect();
            let open_at = |graph: &SoftGraph| {
                open_ends(&scene, graph)
                    .iter()
                    .any(|x| matches!(x, Violation::OpenEnd { node, .. } if *node == n))
            };
            if !open_at(&cut) {
                continue;
            }
            let mut point = g.arcs[keep].clone();
            let end = usize::from(point.ends[1] == n);
            point.ends = [n, n];
            point.span = [point.span[end]; 2];
            cut.arcs.push(point);
            assert!(open_at(&cut), "n{n}: closed by an arc at its own point");
            tried += 1;
        }
        assert!(tried >= 3, "{tried} ends tried");
    }
}
