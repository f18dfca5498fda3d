//! Edge-pair events merged into the vertex event they lie within ε of (§3.2, §5.1;
//! fig. 4.6: at this ε a vertex within ε of the line stands for its edges).
//!
//! The line of an SEE (DEE) candidate can pass within ε of an endpoint `w` of one of
//! its two edges: exactly, the line through the light and both edges is then (or
//! nearly is) the line through `w`, the SV (DV) event of `w`. The two are one event at
//! this ε, and the cast of the edge-pair line, whose direction is rounded, can decide
//! what the exact line leaves undecided: a face through `w` whose plane holds the light
//! is seen edge-on along the exact line, and the rounding of the computed line puts it
//! on one side or the other: its edge blocks or generates the line by rounding, not
//! by the exact event (the line is the exact image of one line in every exactly
//! symmetric frame, `vee` summing in canonical order, but which side it falls on is
//! still a matter of rounding). Such an edge-pair node is dropped when the node of `w`
//! stands for it on every swath it lies on, so that it cannot change any partition:
//! every generator it has or met, the vertex node has or met too (an edge also through
//! one of its endpoints). Nodes within ε along a swath are one point of its partition
//! anyway, kept as the first in key order, which the vertex node is (SV before SEE).

use std::collections::BTreeMap;

use super::shadow_graph::Node;
use crate::kernel::Kernel;
use crate::scene::{Scene, VertexId};
use crate::stabbing::{EslKind, Generator};

/// The nodes without the edge-pair nodes that the node of a vertex within ε of their
/// line stands for (module docs), in the same order.
#[must_use]
pub fn merge_at_vertices<K: Kernel + ?Sized>(k: &K, scene: &Scene, nodes: Vec<Node>, eps: f64) -> Vec<Node> {
    let vertex_nodes: BTreeMap<VertexId, usize> = nodes
        .iter()
        .enumerate()
        .filter_map(|(i, n)| match (n.kind, n.generators.as_slice()) {
            (EslKind::SV | EslKind::DV, [Generator::Vertex(v)]) => Some((*v, i)),
            _ => None,
        })
        .collect();
    let merged: Vec<bool> = nodes
        .iter()
        .map(|n| stood_for(k, scene, &nodes, &vertex_nodes, n, eps))
        .collect();
    nodes
        .into_iter()
        .zip(merged)
        .filter_map(|(n, m)| (!m).then_some(n))
        .collect()
}

/// Whether the edge-pair node `n` passes within ε of an endpoint of one of its edges
/// whose vertex node stands for it on every swath.
fn stood_for<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    nodes: &[Node],
    vertex_nodes: &BTreeMap<VertexId, usize>,
    n: &Node,
    eps: f64,
) -> bool {
    if !matches!(n.kind, EslKind::SEE | EslKind::DEE) {
        return false;
    }
    n.generators
        .iter()
        .filter_map(|g| match *g {
            Generator::Edge(e) => Some(scene.edge_vertices(e)),
            _ => None,
        })
        .flatten()
        .filter(|&w| k.vertex_hit(scene.vertex(w), n.line, eps))
        .filter_map(|w| vertex_nodes.get(&w))
        .any(|&i| covers(scene, &nodes[i], n))
}

/// Whether every generator `n` has or met, `v` has or met too (an edge also through one
/// of its endpoints).
fn covers(scene: &Scene, v: &Node, n: &Node) -> bool {
    let has = |g: Generator| v.generators.contains(&g) || v.met.contains(&g);
    n.generators.iter().chain(&n.met).all(|&g| match g {
        Generator::Edge(e) => has(g) || scene.edge_vertices(e).into_iter().any(|w| has(Generator::Vertex(w))),
        _ => has(g),
    })
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use crate::casting::{BruteHits, GridHits};
    use crate::kernel::FilteredKernel;
    use crate::scene::{EdgeId, Scene};
    use crate::shadows::{Outcome, cast_candidate, edge_pair_candidates, silhouette_edges, skeleton};
    use crate::stabbing::{Generator, Light};

    /// Three faces of a regular tetrahedron (a campaign case, seed 14, minimized) and a
    /// point light in the plane of face 0: the SEE line of edges 1 and 4 passes through
    /// vertex 1, an endpoint of edge 4, in that plane.
    const POINTS: [[f64; 3]; 4] = [
        [61.0, 221.0, -320.0],
        [29.0, 189.0, -320.0],
        [29.0, 221.0, -288.0],
        [61.0, 189.0, -288.0],
    ];
    const LIGHT: [f64; 3] = [131.0, 339.0, -272.0];
    const EPS: f64 = 0.00390625;

    fn scene(perm: [usize; 3]) -> (Scene, Light) {
        let p = |a: [f64; 3]| DVec3::new(a[perm[0]], a[perm[1]], a[perm[2]]);
        let faces = vec![vec![0, 1, 2], vec![0, 2, 3], vec![1, 3, 2]];
        let scene = Scene::from_faces(POINTS.iter().map(|&a| p(a)).collect(), faces).expect("a valid scene");
        (scene, Light::Point(p(LIGHT)))
    }

    /// Whether the SEE candidate of edges 1 and 4 is an event, cast as the skeleton does.
    fn see_is_event(scene: &Scene, light: Light) -> bool {
        let k = FilteredKernel::new();
        let grid = GridHits::new(scene, &k, EPS);
        let brute = BruteHits { scene, kernel: &k };
        let want = [Generator::Edge(EdgeId(1)), Generator::Edge(EdgeId(4))];
        edge_pair_candidates(&k, &grid, light, EdgeId(1), EPS)
            .iter()
            .filter(|c| c.generators == want)
            .any(|c| !matches!(cast_candidate(&k, scene, &brute, c, EPS), Outcome::Invalid))
    }

    #[test]
    fn an_edge_pair_line_through_a_vertex_is_merged_into_its_vertex_node_in_every_frame() {
        let k = FilteredKernel::new();
        let mut keys = Vec::new();
        for perm in [[0, 1, 2], [2, 0, 1]] {
            let (scene, light) = scene(perm);
            assert!(silhouette_edges(&k, &scene, light).contains(&EdgeId(4)));
            // The rounding of the computed line decides the edge-on face's side; the
            // line is the exact image of one line in both frames (`vee` sums in
            // canonical order), so the raw SEE event exists in both, and only the
            // merge keeps it out of the graph.
            assert!(see_is_event(&scene, light), "perm {perm:?}");
            let hits = GridHits::new(&scene, &k, EPS);
            let (g, _) = skeleton(&k, &hits, light, EPS, &());
            keys.push(g.nodes.iter().map(|n| n.key()).collect::<Vec<_>>());
        }
        assert_eq!(keys[0], keys[1]);
        assert_eq!(keys[0].len(), 4, "{:?}", keys[0]);
    }
}
