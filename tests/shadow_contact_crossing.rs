//! Boxes in contact (the `box_contact` campaign family, minimized): the side face of
//! the other box lies in the plane of a side face f1 and its edges cross the top edge
//! e2 that f1 shares with the top face f0, exactly. The shadow of such an edge on f0
//! ends on e2, at the line from the light through the crossing: an SEE of the
//! silhouette edge and the receiver edge e2, which is `Block` and blocks it (a crossing
//! node, §6.3 "Silhouette Elements"). The two edges are at one depth along that line;
//! the walk's tie order (definition 14: by id) visits e2 first, so the silhouette edge
//! is never met, and before the rule of [`cast_candidate`] for a native at the
//! blocker's depth the node was missing: the swath had no sub-swath on f0 and the
//! neighbouring boundary ended open at the corner's SV node.
//!
//! With the vertices numbered the other way round the silhouette edge has the smaller
//! id, the walk meets it first, and the node was found even before the rule: the
//! outcome depended on the numbering alone.
//!
//! The scenes are the minimized campaign cases (seed 2 case 24, seed 3 case 17), with
//! literal coordinates.

use epsvis::{
    CastMode, EdgeId, Element, FilteredKernel, Generator, GridHits, Light, Outcome, Scene, cast_candidate, cast_esl,
    check_graph, edge_pair_candidates, skeleton,
};
use glam::DVec3;

/// One case: vertices, triangles, light, ε, and the crossing: the silhouette edge's
/// endpoints and the shared edge's endpoints (vertex indices).
struct Case {
    points: [[f64; 3]; 7],
    faces: [[u32; 3]; 3],
    light: [f64; 3],
    eps: f64,
    silhouette: [u32; 2],
    shared: [u32; 2],
}

/// Seed 2, case 24.
const SEED_2: Case = Case {
    points: [
        [-0.1875, -0.0703125, 0.046875],
        [0.0, -0.0703125, 0.046875],
        [0.0, 0.109375, 0.046875],
        [0.0, 0.109375, -0.140625],
        [0.0, 0.0703125, 0.140625],
        [0.0, 0.0703125, -0.046875],
        [0.0, -0.109375, 0.140625],
    ],
    faces: [[0, 1, 2], [2, 1, 3], [4, 5, 6]],
    light: [0.0625, 0.140625, 1.0],
    eps: 2.6226043701171875e-6,
    silhouette: [4, 5],
    shared: [1, 2],
};

/// Seed 3, case 17.
const SEED_3: Case = Case {
    points: [
        [-0.015625, -0.00390625, 0.00390625],
        [0.0, -0.00390625, 0.00390625],
        [0.0, 0.01171875, 0.00390625],
        [0.0, 0.01171875, -0.01171875],
        [0.0, 0.00390625, -0.00390625],
        [0.0, -0.01171875, 0.01171875],
        [0.0, 0.00390625, 0.01171875],
    ],
    faces: [[0, 1, 2], [3, 2, 1], [4, 5, 6]],
    light: [0.005859375, 0.01171875, 0.09375],
    eps: 3.337860107421875e-6,
    silhouette: [4, 6],
    shared: [1, 2],
};

/// The scene with its vertices numbered by `order` (new index i holds old vertex
/// `order[i]`), and the edges of the crossing in that numbering.
fn scene(c: &Case, order: &[u32; 7]) -> (Scene, EdgeId, EdgeId) {
    let new_of = |old: u32| order.iter().position(|&o| o == old).expect("a permutation") as u32;
    let vertices = order.iter().map(|&o| DVec3::from(c.points[o as usize])).collect();
    let faces = c.faces.iter().map(|f| f.iter().map(|&v| new_of(v)).collect()).collect();
    let scene = Scene::from_faces(vertices, faces).expect("a valid scene");
    let edge = |[a, b]: [u32; 2]| {
        let (a, b) = (new_of(a), new_of(b));
        scene
            .edge_between(epsvis::VertexId(a), epsvis::VertexId(b))
            .expect("an edge")
    };
    let (s, x) = (edge(c.silhouette), edge(c.shared));
    (scene, s, x)
}

const IDENTITY: [u32; 7] = [0, 1, 2, 3, 4, 5, 6];
/// The vertices in reverse order: the silhouette edge then has the smaller id, and the
/// walk visits it before the shared edge.
const REVERSED: [u32; 7] = [6, 5, 4, 3, 2, 1, 0];

/// The graph's crossing node of the silhouette edge `s` with the shared edge `x`, and
/// the graph's violations.
fn crossing(c: &Case, order: &[u32; 7]) -> Vec<String> {
    let (scene, s, x) = scene(c, order);
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, c.eps);
    let light = Light::Point(DVec3::from(c.light));
    let (graph, _) = skeleton(&k, &hits, light, c.eps, &());
    let violations = check_graph(&scene, &graph);
    assert!(violations.is_empty(), "{order:?}: {violations:?}");
    let pair = [Generator::Edge(s.min(x)), Generator::Edge(s.max(x))];
    let nodes: Vec<usize> = (0..graph.nodes.len())
        .filter(|&i| graph.nodes[i].generators == pair)
        .collect();
    assert_eq!(nodes.len(), 1, "{order:?}: one node of the pair");
    let node = &graph.nodes[nodes[0]];
    assert!(node.crossing, "{order:?}: {node:?}");
    assert_eq!(node.blocker, Some(Element::Edge(x)), "{order:?}");
    // The swath of the silhouette edge: on the top face above the crossing, on the side
    // face below it (a contact), the two sub-swaths meeting at the node.
    let mut receivers: Vec<String> = graph
        .arcs
        .iter()
        .filter(|a| a.edge == s && a.ends.contains(&nodes[0]))
        .map(|a| format!("{:?}", a.receiver))
        .collect();
    receivers.sort();
    receivers
}

#[test]
fn the_crossing_of_the_shared_edge_is_a_node_in_both_numberings() {
    for c in [&SEED_2, &SEED_3] {
        let want = ["Face(FaceId(0))", "Face(FaceId(1))"];
        assert_eq!(crossing(c, &IDENTITY), want);
        // Reversed, f0 is still the first face.
        assert_eq!(crossing(c, &REVERSED), want);
    }
}

#[test]
fn the_walk_meets_the_shared_edge_first_and_the_outcome_is_still_a_crossing() {
    for c in [&SEED_2, &SEED_3] {
        let (scene, s, x) = scene(c, &IDENTITY);
        assert!(x < s, "the shared edge has the smaller id");
        let k = FilteredKernel::new();
        let hits = GridHits::new(&scene, &k, c.eps);
        let light = Light::Point(DVec3::from(c.light));
        let candidate = edge_pair_candidates(&k, &hits, light, s, c.eps)
            .into_iter()
            .find(|cand| cand.generators.contains(&Generator::Edge(x)))
            .expect("the SEE of the two edges");
        // The walk alone: the shared edge (Block) stops the line before the silhouette
        // edge at the same depth is visited.
        let cast = cast_esl(
            &k,
            &scene,
            &hits,
            candidate.line,
            &candidate.generators,
            c.eps,
            CastMode::Epsilon,
        );
        assert!(!cast.valid);
        assert!(!cast.generators.contains(&Generator::Edge(s)), "{cast:?}");
        assert_eq!(cast.blocker.map(|b| b.element), Some(Element::Edge(x)));
        // The outcome: a crossing, the silhouette edge met at the blocker.
        match cast_candidate(&k, &scene, &hits, &candidate, c.eps) {
            Outcome::Crossing(cast) => assert!(cast.generators.contains(&Generator::Edge(s)), "{cast:?}"),
            other => panic!("not a crossing: {other:?}"),
        }
    }
}
