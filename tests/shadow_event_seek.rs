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

use common::shadow::{BUNNY_EPS, bunny_skeleton, exact_cast_near, open_at, vertex_node};
use epsvis::{Element, EslKind, FaceId, FilteredKernel, Generator, Light, VertexId, midline_natives};
use glam::DVec3;

mod common;

#[test]
fn a_vertex_edge_with_no_partition_point_inwards_is_searched_to_its_far_end() {
    let light = Light::Directional(DVec3::new(0.3, -1.0, 0.2).normalize());
    let (scene, graph) = bunny_skeleton(light);
    let (v, far) = (VertexId(13299), VertexId(13614));
    let (g, other, r) = (
        common::edge_between(&scene, 13299, 13614),
        common::edge_between(&scene, 13613, 13614),
        FaceId(16707),
    );
    let (n, node) = vertex_node(&graph, v);
    assert_eq!(node.blocker, Some(Element::Face(r)));
    assert!(!open_at(&scene, &graph, n), "the vertex's end is closed");

    // No node marks g's far end: its line is not valid, exactly.
    assert!(!graph.nodes.iter().any(|x| x.generators == [Generator::Vertex(far)]));
    let far_line = light.ray_to(&scene, scene.vertex(far));
    assert!(
        !exact_cast_near(&scene, far_line, &[Generator::Vertex(far)], BUNNY_EPS)
            .0
            .valid
    );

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
    assert!(!open_at(&scene, &graph, i), "the boundary ends at r's border");

    // The oracle's exact cast of its midline, with its natives: valid, on r.
    let natives = midline_natives(
        &FilteredKernel::new(),
        &scene,
        light,
        g,
        arc.ends.map(|x| &graph.nodes[x]),
    );
    let (x, receiver) = exact_cast_near(&scene, arc.midline, &natives, BUNNY_EPS);
    assert!(x.valid, "{x:?}");
    assert_eq!(receiver, Some(r));

    // Without it, the vertex's end is open.
    let mut without = graph.clone();
    without.arcs.retain(|a| a.edge != g);
    assert!(
        open_at(&scene, &without, n),
        "without g's sub-swath the vertex's end is open"
    );
}
