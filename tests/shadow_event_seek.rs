//! Swath events searched from a vertex's node to its edge's far end (definition 18):
//! the Stanford bunny under a directional light.
//!
//! The silhouette vertex `v13299` lands on face `f16707`, where a boundary ends. Its
//! silhouette edge `g = (v13299, v13614)` has no sub-swath at its node, and no other
//! point in its partition: the line through its other endpoint is not valid (the
//! edge's own faces close the fan there), so no node marks it. `g`'s lines near the
//! vertex land on `f16707` up to where they come within ε of the silhouette edge
//! `(v13613, v13614)`, the third edge of `g`'s face `f16866` and an edge of
//! `f16707`. Searched from the node towards the far end, the change is an event that
//! met that edge: the sub-swath from the node to it closes the boundary at the
//! vertex, and ends at `f16707`'s border. (Cut out of the bunny, the vertex's end was closed without
//! the search, so the test runs on the whole bunny: about a second.)

use epsvis::{
    Element, EslKind, FaceId, FilteredKernel, Generator, GridHits, Light, Scene, VertexId, Violation, check_graph,
    midline_natives, oracle_line, skeleton,
};
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;

/// The bunny's ε (1e-5 of its bounding-box diagonal, `Scene::default_eps`).
const BUNNY_EPS: f64 = 2.5024663121209046e-6;

/// The exact cast of `line` with the native generators `natives`, over the bunny's
/// faces near it, and the bunny's face its blocker is, if a face.
fn exact_cast(scene: &Scene, line: epsvis::Line, natives: &[Generator]) -> (oracle::ExactCast, Option<FaceId>) {
    let (mesh, ids, faces) = common::faces_near_line(scene, line, 2.0 * BUNNY_EPS);
    let at = |v: VertexId| ids.binary_search(&v.0).expect("a kept vertex") as u32;
    let exact: Vec<oracle::Gen> = natives
        .iter()
        .filter_map(|g| match *g {
            Generator::Vertex(v) => Some(oracle::Gen::Vertex(at(v))),
            Generator::Edge(e) => {
                let [a, b] = scene.edge_vertices(e);
                Some(oracle::Gen::Edge(at(a), at(b)))
            }
            _ => None,
        })
        .collect();
    let cast = oracle::cast_joined(&mesh, oracle_line(line), &exact, BUNNY_EPS).expect("exact");
    let face = match cast.blocker.as_ref().map(|b| &b.element) {
        Some(&oracle::Elem::Face(f)) => Some(faces[f as usize]),
        _ => None,
    };
    (cast, face)
}

#[test]
fn a_vertex_edge_with_no_partition_point_inwards_is_searched_to_its_far_end() {
    let path = common::corpus_dir().join("real/stanford-bunny.obj");
    let (scene, _) = Scene::load_obj(&path, &epsvis::LoadOptions::default()).expect("the bunny loads");
    assert_eq!(scene.default_eps(), BUNNY_EPS);
    let light = Light::Directional(DVec3::new(0.3, -1.0, 0.2).normalize());
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, BUNNY_EPS);
    let (graph, _) = skeleton(&k, &hits, light, BUNNY_EPS, &());
    let (v, far) = (VertexId(13299), VertexId(13614));
    let (g, other, r) = (
        common::edge_between(&scene, 13299, 13614),
        common::edge_between(&scene, 13613, 13614),
        FaceId(16707),
    );
    let (n, node) = graph
        .nodes
        .iter()
        .enumerate()
        .find(|(_, x)| x.kind == EslKind::DV && x.generators == [Generator::Vertex(v)])
        .expect("the vertex's node");
    assert_eq!(node.blocker, Some(Element::Face(r)));
    let open_at = |x: &epsvis::Graph| {
        check_graph(&scene, x)
            .iter()
            .any(|w| matches!(w, Violation::OpenEnd { node, .. } if *node == n))
    };
    assert!(!open_at(&graph), "the vertex's end is closed");

    // No node marks g's far end: its line is not valid, exactly.
    assert!(!graph.nodes.iter().any(|x| x.generators == [Generator::Vertex(far)]));
    let far_line = light.ray_to(&scene, scene.vertex(far));
    assert!(!exact_cast(&scene, far_line, &[Generator::Vertex(far)]).0.valid);

    // g's one sub-swath: from the node to an event that met the other edge, on r.
    let of_g: Vec<&epsvis::Arc> = graph.arcs.iter().filter(|a| a.edge == g).collect();
    assert_eq!(of_g.len(), 1, "{:?}", of_g.iter().map(|a| a.span).collect::<Vec<_>>());
    let arc = of_g[0];
    assert!(arc.ends.contains(&n) && arc.receiver == Element::Face(r));
    let i = arc.ends[usize::from(arc.ends[0] == n)];
    let event = &graph.nodes[i];
    assert_eq!(event.kind, EslKind::DE);
    assert!(event.met.contains(&Generator::Edge(other)), "{:?}", event.met);
    assert!(scene.edge_faces(other).contains(&r), "the other edge borders r");
    assert!(
        !check_graph(&scene, &graph)
            .iter()
            .any(|w| matches!(w, Violation::OpenEnd { node, .. } if *node == i)),
        "the boundary ends at r's border"
    );

    // The oracle's exact cast of its midline, with its natives: valid, on r.
    let natives = midline_natives(&k, &scene, light, g, arc.ends.map(|x| &graph.nodes[x]));
    let (x, receiver) = exact_cast(&scene, arc.midline, &natives);
    assert!(x.valid, "{x:?}");
    assert_eq!(receiver, Some(r));

    // Without it, the vertex's end is open.
    let mut without = graph.clone();
    without.arcs.retain(|a| a.edge != g);
    assert!(open_at(&without), "without g's sub-swath the vertex's end is open");
}
