//! Swath events searched from an edge pair's node (definition 18), on 4 faces cut from
//! the bunny on its floor under the point light above it
//! (`tests/scenes/bunny-cut-see-partner.obj`, reduced face by face).
//!
//! Face 0's edge `e = (v0, v1)` and face 3's edge `g = (v7, v10)` are silhouette edges
//! whose `SEE` node lands on face 2, where `e`'s boundary ends. `g`'s partition has no
//! point between its vertex `v7` and the node, and its sub-swath there, validated at
//! its midline, is received by face 1: near `v7` its lines pass within ε of face 2's
//! edge `(v7, v8)` and go on beyond face 2's border. So `e`'s end on face 2 is open
//! unless `g`'s sub-swath at the node is searched too (`node_partners`, the pair's
//! other edge as a vertex's other edges): it is split at the event where its lines
//! leave that border, and the part from the event to the node is received by face 2.

use epsvis::{
    EslKind, FaceId, FilteredKernel, Generator, Light, Violation, check_graph, midline_natives, oracle_line,
    oracle_mesh,
};
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;

/// The ε of the bunny on its floor (1e-5 of its bounding-box diagonal).
const EPS: f64 = 5.711330437953649e-6;

/// The point light above the bunny on its floor (`light_above` of that scene).
const LIGHT: [f64; 3] = [-0.016840499999999994, 0.47288752189768246, -0.0015369999999999967];

#[test]
fn the_other_edge_at_an_open_edge_pair_node_is_searched() {
    let scene = common::test_scene("bunny-cut-see-partner");
    let light = Light::Point(DVec3::from_array(LIGHT));
    let (graph, stats) = common::shadow::consistent_skeleton(&scene, light, EPS);
    let (e, g, border) = (
        common::edge_between(&scene, 0, 1),
        common::edge_between(&scene, 7, 10),
        common::edge_between(&scene, 7, 8),
    );
    let (face1, face2) = (FaceId(1), FaceId(2));
    let mut pair = [Generator::Edge(e), Generator::Edge(g)];
    pair.sort_unstable();
    let (n, node) = graph
        .nodes
        .iter()
        .enumerate()
        .find(|(_, x)| x.kind == EslKind::SEE && x.generators == pair)
        .expect("the SEE node of e and g");
    assert_eq!(node.blocker, Some(epsvis::Element::Face(face2)));
    let (i, event) = common::event_of(&graph, g);
    assert!(event.met.contains(&Generator::Edge(border)), "{:?}", event.met);
    assert!(stats.events >= 1, "{stats:?}");

    // g's sub-swaths: from v7 to the event on face 1, from the event to the node on
    // face 2, where e's boundary ends.
    let of_g: Vec<&epsvis::Arc> = graph
        .arcs
        .iter()
        .filter(|a| a.edge == g && a.ends.contains(&i))
        .collect();
    let near = of_g
        .iter()
        .find(|a| a.receiver == epsvis::Element::Face(face1))
        .expect("g on face 1");
    let far = of_g
        .iter()
        .find(|a| a.ends.contains(&n) && a.receiver == epsvis::Element::Face(face2))
        .expect("g from the event to the node, on face 2");

    // The oracle's exact cast of the far part's midline, with its natives: valid, on
    // face 2.
    let mesh = oracle_mesh(&scene);
    let natives = midline_natives(
        &FilteredKernel::new(),
        &scene,
        light,
        g,
        far.ends.map(|x| &graph.nodes[x]),
    );
    let exact: Vec<oracle::Gen> = natives.iter().filter_map(|x| common::oracle_gen(&scene, *x)).collect();
    let x = oracle::cast_joined(&mesh, oracle_line(far.midline), &exact, EPS).expect("exact");
    assert!(x.valid, "{x:?}");
    assert_eq!(x.blocker.map(|b| b.element), Some(oracle::Elem::Face(face2.0)));

    // Kept whole (received by face 1, as its midline is), e's end on face 2 is open.
    let mut whole = graph.clone();
    let mut merged = (*near).clone();
    let (lo, hi) = if near.span[0] < far.span[0] {
        (near, far)
    } else {
        (far, near)
    };
    merged.span = [lo.span[0], hi.span[1]];
    merged.ends = [lo.ends[0], hi.ends[1]];
    whole.arcs.retain(|a| !(a.edge == g && a.ends.contains(&i)));
    whole.arcs.push(merged);
    let open = check_graph(&scene, &whole);
    assert!(
        open.iter()
            .any(|v| matches!(v, Violation::OpenEnd { node, face, .. } if *node == n && *face == face2)),
        "{open:?}"
    );
}
