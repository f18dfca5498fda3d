//! Swath events at a receiver's border and at a vertex's node (definition 18), on
//! cuts of the bunny under a directional light, each reduced face by face to the faces
//! its case needs.
//!
//! - `bunny-cut-event-border.obj` (3 faces): the swath of a silhouette edge is received
//!   by a face `r` up to an event where its fat lines come within ε of an edge `b` of
//!   `r` and pass it (the face is hit within ε of its border only, fig. 4.6). The
//!   swath's plane crosses `r` up to `b`, so the boundary runs on past the event to
//!   `b`: ended at the event, it leaves a gap to the border through which the regions
//!   on its two sides join, and the face leaks. (The event is found from the node of
//!   the edge's endpoint, where another silhouette edge's boundary ends open, as in
//!   the second cut.)
//! - `bunny-cut-vertex-partner.obj` (5 faces): a silhouette vertex `v` whose node lands
//!   on a face `r`, where the boundary of one of its edges ends. The sub-swath of its
//!   other silhouette edge `e` at the node has its midline beyond `r`'s border (its
//!   lines pass within ε of that border), so the end at `v` is open unless `e`'s
//!   sub-swath is searched from the node (`node_partners`): it is split at the
//!   event where its lines leave `r`, and the part from the node is received by `r`.
//! - `bunny-cut-vertex-seek.obj` (7 faces): a vertex with four silhouette edges whose
//!   node lands on a face `r`, where one of its edges' boundaries ends, and whose three
//!   other silhouette edges have no sub-swath at the node (their midlines land
//!   nowhere: the lines leave `r` and pass everything). Their swaths are searched from
//!   the node (`seek_partners`): the lines near the vertex land on `r` up to an event,
//!   and the sub-swaths from the node to the events close the boundary on `r`.
//! - `bunny-cut-event-rounds.obj` (8 faces): as in the third cut, a vertex whose node
//!   lands on a face `r` and a silhouette edge `e` of it with no sub-swath at the node;
//!   but searched from the node towards the far end of `e`, with the natives of that
//!   end's node, the lines near the vertex are not valid. The first round places an
//!   event halfway along `e` (from its sub-swath beyond); the second round searches
//!   from the node towards that event, finds where the lines leave `r`, and the
//!   sub-swath from the node closes the boundary on `r`.
//!
//! The other open ends of the cuts (at nodes whose boundaries continue on faces the
//! cut removed) are not these tests' subject.

use epsvis::{
    Arc, Constraint, ConstraintKind, EdgeId, Element, EslKind, FaceId, FilteredKernel, Generator, Graph, GridHits,
    Light, Node, Scene, VertexId, Violation, arc_pieces, check_graph, face_plane, line_plane, mesh_face, oracle_line,
    oracle_mesh, shade_regions, sharp_shadows, skeleton,
};
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;

use common::shadow::BUNNY_EPS;

/// The light of both cuts.
fn light() -> Light {
    Light::Directional(DVec3::new(0.3, -1.0, 0.2).normalize())
}

/// The `DV` node of vertex `v`, which lands on face `r`.
fn vertex_node_on(graph: &Graph, v: VertexId, r: FaceId) -> usize {
    let (n, node) = common::shadow::vertex_node(graph, v);
    assert_eq!(node.blocker, Some(Element::Face(r)));
    n
}

/// The cut `name`, and its graph, checked to have no open end and no leaking region.
fn closed_graph(name: &str) -> (Scene, Graph) {
    let scene = common::test_scene(name);
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, BUNNY_EPS);
    let (graph, _) = skeleton(&k, &hits, light(), BUNNY_EPS, &());
    assert!(
        check_graph(&scene, &graph).is_empty(),
        "{:?}",
        check_graph(&scene, &graph)
    );
    let run = sharp_shadows(&k, &hits, light(), BUNNY_EPS, &Default::default(), &());
    assert_eq!(run.leaking_regions, 0);
    drop(hits);
    (scene, graph)
}

/// The arcs from node `n` to an event of their own edge.
fn to_own_events(graph: &Graph, n: usize) -> Vec<&Arc> {
    graph
        .arcs
        .iter()
        .filter(|a| a.ends.contains(&n))
        .filter(|a| {
            let other = &graph.nodes[a.ends[0] + a.ends[1] - n];
            other.kind == EslKind::DE && other.generators == [Generator::Edge(a.edge)]
        })
        .collect()
}

/// The distance from `p` to the segment `[a, b]`.
fn segment_distance(p: DVec3, [a, b]: [DVec3; 2]) -> f64 {
    let t = ((p - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
    p.distance(a + (b - a) * t)
}

/// The leaking regions of face `f` meshed with `constraints`.
fn leaks(scene: &Scene, f: FaceId, constraints: &[Constraint]) -> usize {
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, BUNNY_EPS);
    let m = mesh_face(scene, f, constraints, BUNNY_EPS);
    shade_regions(&k, scene, &hits, light(), &m, BUNNY_EPS).1
}

/// The shadow constraints of face `f` (every arc's pieces there), the piece of `arc`
/// ending at its end `end` moved to `to` if given.
fn constraints(scene: &Scene, graph: &Graph, f: FaceId, moved: Option<(&Arc, usize, DVec3)>) -> Vec<Constraint> {
    let mut out = Vec::new();
    for a in &graph.arcs {
        let pieces = arc_pieces(scene, graph, a);
        let n = pieces.len();
        for (i, p) in pieces.iter().enumerate() {
            let mut points = p.points;
            if let Some((m, end, to)) = moved
                && std::ptr::eq(m, a)
                && i == if end == 0 { 0 } else { n - 1 }
            {
                points[end] = to;
            }
            if p.face == f {
                out.push(Constraint {
                    a: points[0],
                    b: points[1],
                    kind: ConstraintKind::Shadow,
                });
            }
        }
    }
    out
}

/// The piece of `arc` at its end `end` reaches past the arc's span to the edge `b` of
/// its face `r` (the swath's crossing with `b`), while the event's own landing lies
/// more than ε from `b`; meshed with the piece as it is, `r` does not leak, and with
/// the piece ended at the event's landing it does.
fn assert_reaches_border(
    scene: &Scene,
    graph: &Graph,
    (arc, end): (&Arc, usize),
    event: &Node,
    (r, b): (FaceId, EdgeId),
) {
    let pieces = arc_pieces(scene, graph, arc);
    let p = if end == 0 { pieces.first() } else { pieces.last() }.expect("a piece");
    assert_eq!(p.face, r);
    let toward = if end == 1 { 1.0 } else { -1.0 };
    assert!(
        (p.span[end] - arc.span[end]) * toward > 0.0,
        "{:?} {:?}",
        p.span,
        arc.span
    );
    let border = scene.edge_points(b);
    assert!(
        segment_distance(p.points[end], border) < 1e-9 * BUNNY_EPS,
        "{:?}",
        p.points
    );
    let landing = line_plane(event.line, face_plane(scene, r)).expect("the event's landing");
    assert!(segment_distance(landing, border) > BUNNY_EPS, "{landing:?}");
    assert_eq!(leaks(scene, r, &constraints(scene, graph, r, None)), 0);
    let short = constraints(scene, graph, r, Some((arc, end, landing)));
    assert!(
        leaks(scene, r, &short) > 0,
        "ended at the event, the boundary leaves no gap"
    );
}

#[test]
fn a_boundary_ending_at_an_event_reaches_the_receiver_border() {
    let scene = common::test_scene("bunny-cut-event-border");
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, BUNNY_EPS);
    let (graph, _) = skeleton(&k, &hits, light(), BUNNY_EPS, &());
    // The swath of the back face's edge (v0, v1), received by face 1 up to the event,
    // where its lines come within ε of face 1's edge (v2, v3) and pass.
    let (e, b, r) = (
        common::edge_between(&scene, 0, 1),
        common::edge_between(&scene, 2, 3),
        FaceId(1),
    );
    let (i, event) = common::event_of(&graph, e);
    assert_eq!(event.kind, EslKind::DE);
    assert!(event.met.contains(&Generator::Edge(b)), "{:?}", event.met);
    assert!(scene.face_edges(r).any(|x| x == b));
    let arc = graph
        .arcs
        .iter()
        .find(|a| a.ends.contains(&i))
        .expect("the arc at the event");
    assert_eq!(arc.receiver, Element::Face(r));
    let end = arc.ends.iter().position(|&x| x == i).expect("end");
    assert_reaches_border(&scene, &graph, (arc, end), event, (r, b));

    // The pipeline's mesh of face 1 does not leak either.
    let run = sharp_shadows(&k, &hits, light(), BUNNY_EPS, &Default::default(), &());
    assert!(run.leaking[r.index()].is_empty(), "{:?}", run.leaking);

    // The oracle's exact cast of the event's line, with the edge as native: valid and
    // having met the border edge.
    let x = oracle::cast_joined(
        &oracle_mesh(&scene),
        oracle_line(event.line),
        &[oracle::Gen::Edge(0, 1)],
        BUNNY_EPS,
    )
    .expect("exact cast");
    assert!(x.valid, "{x:?}");
    assert!(x.generators.contains(&oracle::Gen::Edge(2, 3)), "{:?}", x.generators);
}

#[test]
fn the_other_silhouette_edge_at_an_open_vertex_node_is_searched() {
    let scene = common::test_scene("bunny-cut-vertex-partner");
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, BUNNY_EPS);
    let (graph, _) = skeleton(&k, &hits, light(), BUNNY_EPS, &());
    let r = FaceId(1);
    let n = vertex_node_on(&graph, VertexId(2), r);
    let open_at = |g: &Graph| {
        check_graph(&scene, g)
            .into_iter()
            .any(|v| matches!(v, Violation::OpenEnd { node, face, .. } if node == n && face == r))
    };
    assert!(!open_at(&graph), "{:?}", check_graph(&scene, &graph));

    // The vertex's other silhouette edge e = (v1, v2): its sub-swath from the node is
    // received by r up to an event that met r's edge (v3, v4), and the part beyond is
    // received elsewhere.
    let (e, b) = (common::edge_between(&scene, 1, 2), common::edge_between(&scene, 3, 4));
    let near = graph
        .arcs
        .iter()
        .find(|a| a.edge == e && a.ends.contains(&n))
        .expect("e's arc at the node");
    assert_eq!(near.receiver, Element::Face(r));
    let i = near.ends[0] + near.ends[1] - n;
    let event = &graph.nodes[i];
    assert_eq!(event.kind, EslKind::DE);
    assert!(event.met.contains(&Generator::Edge(b)), "{:?}", event.met);
    let far = graph
        .arcs
        .iter()
        .find(|a| a.edge == e && a.ends.contains(&i) && !a.ends.contains(&n))
        .expect("e's arc beyond the event");
    assert_ne!(far.receiver, Element::Face(r));
    let end = near.ends.iter().position(|&x| x == i).expect("end");
    assert_reaches_border(&scene, &graph, (near, end), event, (r, b));

    // Joined back into one sub-swath received where its midline lands, the end at the
    // vertex's node is open on r.
    let mut whole = graph.clone();
    let mut merged = far.clone();
    let far_end = far.ends.iter().position(|&x| x == i).expect("end");
    merged.span[far_end] = near.span[1 - end];
    merged.ends[far_end] = n;
    whole.arcs.retain(|a| !(a.edge == e && a.ends.contains(&i)));
    whole.arcs.push(merged);
    assert!(open_at(&whole), "joined back, the end at the vertex's node is closed");

    // The oracle's exact cast of the near sub-swath's midline, with its natives, is
    // valid and lands on r.
    let natives = epsvis::midline_natives(&k, &scene, light(), e, near.ends.map(|x| &graph.nodes[x]));
    let exact: Vec<oracle::Gen> = natives.iter().filter_map(|g| common::oracle_gen(&scene, *g)).collect();
    let x = oracle::cast_joined(&oracle_mesh(&scene), oracle_line(near.midline), &exact, BUNNY_EPS).expect("exact");
    assert!(x.valid, "{x:?}");
    assert_eq!(x.blocker.map(|b| b.element), Some(oracle::Elem::Face(r.0)));
}

#[test]
fn the_bare_silhouette_edges_at_an_open_vertex_node_are_searched_from_it() {
    let (scene, graph) = closed_graph("bunny-cut-vertex-seek");
    let k = FilteredKernel::new();
    let r = FaceId(0);
    let n = vertex_node_on(&graph, VertexId(5), r);
    // The sub-swaths from the node to an event of their own edge, on r: the ones the
    // search from the node adds.
    let sought = to_own_events(&graph, n);
    assert_eq!(sought.len(), 3, "{sought:?}");
    let mesh = oracle_mesh(&scene);
    for a in &sought {
        assert_eq!(a.receiver, Element::Face(r));
        assert!(scene.edge_vertices(a.edge).contains(&VertexId(5)));
        let natives = epsvis::midline_natives(&k, &scene, light(), a.edge, a.ends.map(|x| &graph.nodes[x]));
        let exact: Vec<oracle::Gen> = natives.iter().filter_map(|g| common::oracle_gen(&scene, *g)).collect();
        let x = oracle::cast_joined(&mesh, oracle_line(a.midline), &exact, BUNNY_EPS).expect("exact");
        assert!(x.valid, "{x:?}");
        assert_eq!(x.blocker.map(|b| b.element), Some(oracle::Elem::Face(r.0)));
    }
    // Without them the end at the vertex's node is open on r.
    let mut without = graph.clone();
    without.arcs.retain(|a| !sought.contains(&a));
    let open = check_graph(&scene, &without);
    assert!(
        open.iter()
            .any(|v| matches!(v, Violation::OpenEnd { node, face, .. } if *node == n && *face == r)),
        "{open:?}"
    );
}

#[test]
fn a_second_round_searches_from_the_vertex_node_towards_the_first_rounds_event() {
    let (scene, graph) = closed_graph("bunny-cut-event-rounds");
    let k = FilteredKernel::new();
    let (r, v) = (FaceId(2), VertexId(7));
    let n = vertex_node_on(&graph, v, r);
    // The one sub-swath from the node to an event of its own edge e, received by r.
    let sought = to_own_events(&graph, n);
    assert_eq!(sought.len(), 1, "{sought:?}");
    let a = sought[0];
    assert_eq!(a.receiver, Element::Face(r));
    assert!(scene.edge_vertices(a.edge).contains(&v));
    // e has a second event, farther from the node: the first round's, the point the
    // second round's search ran to.
    let event = a.ends[0] + a.ends[1] - n;
    let [p, q] = scene.edge_points(a.edge);
    let at = |i: usize| epsvis::edge_parameter(graph.nodes[i].line, p, q);
    let from_node = |i: usize| (at(i) - at(n)).abs();
    let farther = graph.nodes.iter().enumerate().filter(|(i, x)| {
        x.kind == EslKind::DE && x.generators == [Generator::Edge(a.edge)] && from_node(*i) > from_node(event)
    });
    assert_eq!(farther.count(), 1);

    // The oracle's exact casts: the sub-swath's midline (with its natives) is valid and
    // lands on r; the event's line (with e) is valid and, as the engine found it,
    // blocked by nothing (the last line of the swath that crosses r farther than ε
    // from its border, definition 18 with the grazed receiver of `shadow_grazing`).
    let mesh = oracle_mesh(&scene);
    let natives = epsvis::midline_natives(&k, &scene, light(), a.edge, a.ends.map(|x| &graph.nodes[x]));
    let exact: Vec<oracle::Gen> = natives.iter().filter_map(|g| common::oracle_gen(&scene, *g)).collect();
    let x = oracle::cast_joined(&mesh, oracle_line(a.midline), &exact, BUNNY_EPS).expect("exact");
    assert!(x.valid, "{x:?}");
    assert_eq!(x.blocker.map(|b| b.element), Some(oracle::Elem::Face(r.0)));
    let own: Vec<oracle::Gen> = common::oracle_gen(&scene, Generator::Edge(a.edge))
        .into_iter()
        .collect();
    let y = oracle::cast_joined(&mesh, oracle_line(graph.nodes[event].line), &own, BUNNY_EPS).expect("exact");
    assert!(y.valid, "{y:?}");
    assert_eq!(graph.nodes[event].blocker, None);
    assert!(y.blocker.is_none(), "{y:?}");
    let crossing = line_plane(graph.nodes[event].line, face_plane(&scene, r)).expect("crossing");
    let c: Vec<DVec3> = scene.face_points(r).collect();
    let normal = (c[1] - c[0]).cross(c[2] - c[0]);
    for i in 0..3 {
        let side = [c[i], c[(i + 1) % 3]];
        assert!(
            (side[1] - side[0]).cross(crossing - side[0]).dot(normal) > 0.0,
            "inside r"
        );
        assert!(
            segment_distance(crossing, side) > BUNNY_EPS,
            "farther than ε from r's border"
        );
    }

    // Without it the end at the vertex's node is open on r.
    let mut without = graph.clone();
    without.arcs.retain(|b| b != a);
    let open = check_graph(&scene, &without);
    assert!(
        open.iter()
            .any(|x| matches!(x, Violation::OpenEnd { node, face, .. } if *node == n && *face == r)),
        "{open:?}"
    );
}
