//! Events joined to the boundary they end on (definition 18): two plates over a floor,
//! under a point light, whose front edges cross at a small angle θ as seen from the
//! light. The lower plate's front edge `g` lies on the floor boundary past the crossing;
//! the upper plate's front edge `e`, nearer the light, shadows the lower plate there,
//! except where its fat lines pass within ε of `g` and go on to the floor. The upper
//! edge ends 1.5 times that stretch past the crossing, so the sub-swath between its
//! corner and the crossing has its midline on the floor and its corner node on the
//! lower plate: an event ends `e`'s floor boundary where its distance to `g` reaches
//! ε. That end lies on `g`'s floor boundary, which no node of `g` marks there: `g`'s
//! sub-swath is split at the event, and the graph is consistent. Without the split,
//! the end is open.
//!
//! The other tests run on cuts of the Stanford bunny and on the bunny itself under a
//! directional light, each described at the test.

use common::shadow::{BUNNY_EPS, bunny_skeleton, event_meeting, exact_cast_near, open_at};
use epsvis::{
    Element, EslKind, FaceId, FilteredKernel, Generator, GridHits, Light, Scene, Violation, check_graph,
    edge_parameter, oracle_line, oracle_mesh, skeleton,
};
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;

/// The angle, as a slope, between the two front edges seen from the light.
const THETA: f64 = 0.02;
/// ε, in scene units (the scene is some 8.7 across).
const EPS: f64 = 1e-3;
/// The floor, the plates' heights, the light's height above the floor.
const FLOOR: FaceId = FaceId(0);
const LOWER_Y: f64 = 1.0;
const UPPER_Y: f64 = 2.0;
const LIGHT_Y: f64 = 10.0;

/// The scene: the floor (face 0), the lower plate (face 1, front edge along x at
/// z = 0, the plate towards −z) and the upper plate (face 2, front edge `z = θ x`,
/// the plate towards −z), whose front edge starts `1.5` stretches before the crossing.
fn plates() -> Scene {
    // Seen from the light, the upper front edge at x lies θ x (LIGHT_Y − LOWER_Y) /
    // (LIGHT_Y − UPPER_Y) from the lower one at the lower plate's height: within ε for
    // |x| below this stretch.
    let stretch = EPS / (THETA * (LIGHT_Y - LOWER_Y) / (LIGHT_Y - UPPER_Y));
    let xa = -1.5 * stretch;
    let v = vec![
        DVec3::new(-3.0, 0.0, -3.0),
        DVec3::new(-3.0, 0.0, 3.0),
        DVec3::new(3.0, 0.0, 3.0),
        DVec3::new(3.0, 0.0, -3.0),
        DVec3::new(-1.0, LOWER_Y, -1.0),
        DVec3::new(-1.0, LOWER_Y, 0.0),
        DVec3::new(1.0, LOWER_Y, 0.0),
        DVec3::new(1.0, LOWER_Y, -1.0),
        DVec3::new(xa, UPPER_Y, THETA * xa - 1.0),
        DVec3::new(xa, UPPER_Y, THETA * xa),
        DVec3::new(1.0, UPPER_Y, THETA),
        DVec3::new(1.0, UPPER_Y, THETA - 1.0),
    ];
    Scene::from_faces(v, vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7], vec![8, 9, 10, 11]]).expect("scene")
}

#[test]
fn an_event_splits_the_boundary_it_ends_on() {
    let scene = plates();
    let light = Light::Point(DVec3::new(0.0, LIGHT_Y, 0.0));
    let (graph, stats) = common::shadow::consistent_skeleton(&scene, light, EPS);
    let (e, g) = (common::edge_between(&scene, 9, 10), common::edge_between(&scene, 5, 6));
    let (i, event) = graph
        .nodes
        .iter()
        .enumerate()
        .find(|(_, n)| n.kind == EslKind::SE && n.generators == [Generator::Edge(e)])
        .expect("an event on the upper front edge");
    assert_eq!(event.blocker, Some(Element::Face(FLOOR)));
    assert!(event.met.contains(&Generator::Edge(g)), "{:?}", event.met);
    assert_eq!((stats.events, stats.event_joins), (1, 1));

    // The two halves of g's floor boundary meet at the event, at g's point nearest
    // the event's line.
    let halves: Vec<usize> = (0..graph.arcs.len())
        .filter(|&j| graph.arcs[j].edge == g && graph.arcs[j].ends.contains(&i))
        .collect();
    assert_eq!(halves.len(), 2, "{halves:?}");
    let [a, b] = scene.edge_points(g);
    let s = edge_parameter(event.line, a, b);
    let (lo, hi) = (&graph.arcs[halves[0]], &graph.arcs[halves[1]]);
    let (lo, hi) = if lo.span[0] < hi.span[0] { (lo, hi) } else { (hi, lo) };
    assert_eq!((lo.span[1], hi.span[0]), (s, s));
    assert!(lo.receiver == Element::Face(FLOOR) && hi.receiver == Element::Face(FLOOR));

    // Joined back into one sub-swath, the event's end is open on the floor.
    let mut whole = graph.clone();
    let mut merged = lo.clone();
    merged.span[1] = hi.span[1];
    merged.ends[1] = if hi.ends[0] == i { hi.ends[1] } else { hi.ends[0] };
    whole.arcs.retain(|x| !(x.edge == g && x.ends.contains(&i)));
    whole.arcs.push(merged);
    let open = check_graph(&scene, &whole);
    assert!(
        open.iter()
            .any(|v| matches!(v, Violation::OpenEnd { node, face, .. } if *node == i && *face == FLOOR)),
        "{open:?}"
    );

    // The oracle's exact cast of the event's line, with e as native: valid, on the
    // floor, having met g; and the line passes within ε(1 + η) of g, exactly.
    let mesh = oracle_mesh(&scene);
    let x = oracle::cast_joined(&mesh, oracle_line(event.line), &[oracle::Gen::Edge(9, 10)], EPS).expect("exact cast");
    assert!(x.valid, "{x:?}");
    assert_eq!(x.blocker.map(|b| b.element), Some(oracle::Elem::Face(FLOOR.0)));
    assert!(x.generators.contains(&oracle::Gen::Edge(5, 6)), "{:?}", x.generators);
}

/// A cut of the bunny under a directional light (`tests/scenes/bunny-cut-event-fill.obj`):
/// an event of edge `e = (v17, v28)` lies within ε of another silhouette edge
/// `g = (v11, v12)` whose partition has no valid sub-swath there (its sub-swath's
/// midline is blocked; `g`'s lines near the event are valid). The event is then a
/// point of `g`'s partition: the sub-swath between it and its neighbour, the node of
/// `g`'s vertex, is validated and added. The boundary is closed at both its ends;
/// without it one of them is open, and the oracle's exact cast of its midline, with
/// the same natives, is valid.
#[test]
fn an_event_is_a_point_of_the_partition_of_the_edge_it_meets() {
    let scene = common::test_scene("bunny-cut-event-fill");
    let light = Light::Directional(DVec3::new(0.3, -1.0, 0.2).normalize());
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, BUNNY_EPS);
    let (graph, stats) = skeleton(&k, &hits, light, BUNNY_EPS, &());
    assert!(stats.event_joins >= 1, "{stats:?}");
    let (e, g) = (
        common::edge_between(&scene, 17, 28),
        common::edge_between(&scene, 11, 12),
    );
    let (i, _) = event_meeting(&graph, e, g);
    let filled: Vec<usize> = (0..graph.arcs.len())
        .filter(|&j| {
            let a = &graph.arcs[j];
            let other = a.ends[usize::from(a.ends[0] == i)];
            a.edge == g && a.ends.contains(&i) && graph.nodes[other].kind == EslKind::DV
        })
        .collect();
    assert_eq!(filled.len(), 1, "{filled:?}");
    let a = &graph.arcs[filled[0]];
    let ends = a.ends;
    let open_at = |x: &epsvis::Graph| {
        check_graph(&scene, x)
            .iter()
            .any(|v| matches!(v, Violation::OpenEnd { node, .. } if ends.contains(node)))
    };
    assert!(
        !open_at(&graph),
        "the boundary is closed at both ends of the filled sub-swath"
    );
    let mut without = graph.clone();
    without.arcs.remove(filled[0]);
    assert!(open_at(&without), "without the filled sub-swath an end of it is open");
    let natives = epsvis::midline_natives(&k, &scene, light, g, a.ends.map(|x| &graph.nodes[x]));
    let exact: Vec<oracle::Gen> = natives.iter().filter_map(|x| common::oracle_gen(&scene, *x)).collect();
    let x = oracle::cast_joined(&oracle_mesh(&scene), oracle_line(a.midline), &exact, BUNNY_EPS).expect("exact");
    assert!(x.valid, "{x:?}");
}

/// A cut of the bunny under a directional light, reduced face by face to five faces
/// (`tests/scenes/bunny-cut-event-beyond.obj`): an event of edge `e = (v3, v4)` lies
/// within ε of another silhouette edge `g = (v1, v2)`. Its own landing, the last line
/// of the searched sub-swath, is on a face turned away from the light; past the change
/// `e`'s swath is received by face 3, where its boundary ends on `g`'s. That far side's
/// landing is the one `g`'s sub-swath holds: `g`'s partition is filled there, the graph
/// is consistent, and without the filled sub-swath the event's end on face 3 is open.
#[test]
fn an_event_is_joined_where_the_swath_lands_past_it() {
    let scene = common::test_scene("bunny-cut-event-beyond");
    let light = Light::Directional(DVec3::new(0.3, -1.0, 0.2).normalize());
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, BUNNY_EPS);
    let (graph, stats) = skeleton(&k, &hits, light, BUNNY_EPS, &());
    assert!(
        check_graph(&scene, &graph).is_empty(),
        "{:?}",
        check_graph(&scene, &graph)
    );
    assert!(stats.event_joins >= 1, "{stats:?}");
    let (e, g, far) = (
        common::edge_between(&scene, 3, 4),
        common::edge_between(&scene, 1, 2),
        FaceId(3),
    );
    let (i, event) = common::event_of(&graph, e);
    assert_eq!(event.kind, EslKind::DE);
    assert!(event.met.contains(&Generator::Edge(g)), "{:?}", event.met);
    let Some(Element::Face(own)) = event.blocker else {
        panic!("the event lands on a face: {:?}", event.blocker)
    };
    assert!(
        epsvis::faces_away(&scene, own, light, BUNNY_EPS),
        "the event's own landing faces away"
    );
    let beyond = graph
        .arcs
        .iter()
        .find(|a| a.edge == e && a.ends.contains(&i) && a.receiver == Element::Face(far))
        .expect("e's sub-swath on face 3 past the change");
    let filled = graph
        .arcs
        .iter()
        .find(|a| a.edge == g && a.ends.contains(&i))
        .expect("g's sub-swath at the event");
    assert!(beyond.ends.contains(&i));
    let mut without = graph.clone();
    without.arcs.retain(|a| !(a.edge == g && a.ends.contains(&i)));
    let open = check_graph(&scene, &without);
    assert!(
        open.iter()
            .any(|v| matches!(v, Violation::OpenEnd { node, face, .. } if *node == i && *face == far)),
        "{open:?}"
    );
    let natives = epsvis::midline_natives(&k, &scene, light, g, filled.ends.map(|x| &graph.nodes[x]));
    let exact: Vec<oracle::Gen> = natives.iter().filter_map(|x| common::oracle_gen(&scene, *x)).collect();
    let x = oracle::cast_joined(&oracle_mesh(&scene), oracle_line(filled.midline), &exact, BUNNY_EPS).expect("exact");
    assert!(x.valid, "{x:?}");
}

/// The Stanford bunny under a directional light: an event of edge `e = (v1019, v7915)`
/// meets the silhouette edge `g = (v1018, v7916)`, and past it `g`'s lines are blocked
/// by a face of `e` (`g` is not valid there). `g`'s sub-swath across the event was
/// valid at its midline, on the near side, and no node of `g`'s partition marks the
/// change. Split at the event, its near half is valid and is kept, ending at the
/// event, which closes `e`'s boundary there; its far half's midline is blocked
/// (exactly, by the oracle) and is dropped. Kept whole, the event's end is open.
#[test]
fn an_event_drops_the_half_of_the_boundary_that_is_blocked_past_it() {
    let light = Light::Directional(DVec3::new(0.3, -1.0, 0.2).normalize());
    let (scene, graph) = bunny_skeleton(light);
    let (e, g) = (
        common::edge_between(&scene, 1019, 7915),
        common::edge_between(&scene, 1018, 7916),
    );
    let (i, event) = event_meeting(&graph, e, g);
    assert!(!open_at(&scene, &graph, i), "the event's end is closed");

    // g's one sub-swath at the event: its near half, ending there.
    let [a, b] = scene.edge_points(g);
    let s = edge_parameter(event.line, a, b);
    let at: Vec<usize> = (0..graph.arcs.len())
        .filter(|&j| graph.arcs[j].edge == g && graph.arcs[j].ends.contains(&i))
        .collect();
    assert_eq!(at.len(), 1, "{at:?}");
    let near = &graph.arcs[at[0]];
    assert_eq!(near.span[1], s);

    // The far half: from the event to the next node of g's partition.
    let next = (0..graph.nodes.len())
        .filter(|&j| {
            let n = &graph.nodes[j];
            n.generators.contains(&Generator::Edge(g)) || n.met.contains(&Generator::Edge(g))
        })
        .map(|j| (edge_parameter(graph.nodes[j].line, a, b), j))
        .filter(|&(t, _)| t > s)
        .min_by(|x, y| x.0.total_cmp(&y.0))
        .expect("a node of g past the event");
    assert!(
        graph
            .arcs
            .iter()
            .all(|x| x.edge != g || x.span[1] <= s || x.span[0] >= next.0),
        "no sub-swath of g covers the far half"
    );
    let cast = |t: f64| {
        let line = light.ray_to(&scene, a + (b - a) * t);
        exact_cast_near(&scene, line, &[Generator::Edge(g)], BUNNY_EPS).0
    };
    assert!(!cast(0.5 * (s + next.0)).valid, "the far half's midline is blocked");
    assert!(cast(0.5 * (near.span[0] + s)).valid, "the near half's midline is valid");

    // Kept whole, the event's end is open.
    let mut whole = graph.clone();
    whole.arcs[at[0]].span[1] = next.0;
    whole.arcs[at[0]].ends[1] = next.1;
    assert!(
        open_at(&scene, &whole, i),
        "with g's sub-swath kept whole the event's end is open"
    );
}

/// The Stanford bunny under a directional light: the event of edge `e = (v12129,
/// v31452)` where its lines are blocked by a face of the silhouette edge `g = (v21641,
/// v31453)` (found from `v12129`'s node, searched to `e`'s far end) lands on face
/// `f49903`. The sub-swath of `g` across the event was validated at a midline that
/// lands on `f60598`; past the event, `g`'s lines land on `f49903` too. Split at the
/// event, the half on that side is received by `f49903`, where it closes `e`'s
/// boundary; kept whole, the event's end is open. The oracle's exact casts of the
/// two halves' midlines land on `f60598` and `f49903`.
#[test]
fn an_event_splits_the_boundary_whose_half_lands_where_it_does() {
    let light = Light::Directional(DVec3::new(0.3, -1.0, 0.2).normalize());
    let (scene, graph) = bunny_skeleton(light);
    let (e, g) = (
        common::edge_between(&scene, 12129, 31452),
        common::edge_between(&scene, 21641, 31453),
    );
    let (near_face, far_face) = (FaceId(60598), FaceId(49903));
    let (i, event) = event_meeting(&graph, e, g);
    assert_eq!(event.blocker, Some(Element::Face(far_face)));
    assert!(!open_at(&scene, &graph, i), "the event's end is closed");
    let halves: Vec<usize> = (0..graph.arcs.len())
        .filter(|&j| graph.arcs[j].edge == g && graph.arcs[j].ends.contains(&i))
        .collect();
    assert_eq!(halves.len(), 2, "{halves:?}");
    let (lo, hi) = (&graph.arcs[halves[0]], &graph.arcs[halves[1]]);
    let (lo, hi) = if lo.span[0] < hi.span[0] { (lo, hi) } else { (hi, lo) };
    let receivers = [lo.receiver, hi.receiver];
    assert!(
        receivers.contains(&Element::Face(near_face)) && receivers.contains(&Element::Face(far_face)),
        "{receivers:?}"
    );
    let k = FilteredKernel::new();
    for half in [lo, hi] {
        let natives = epsvis::midline_natives(&k, &scene, light, g, half.ends.map(|x| &graph.nodes[x]));
        let (x, landed) = exact_cast_near(&scene, half.midline, &natives, BUNNY_EPS);
        assert!(x.valid, "{x:?}");
        assert_eq!(landed.map(Element::Face), Some(half.receiver));
    }

    // Kept whole, on the near half's face, the event's end is open.
    let mut whole = graph.clone();
    let near = if lo.receiver == Element::Face(near_face) {
        lo
    } else {
        hi
    };
    let mut merged = near.clone();
    merged.span = [lo.span[0], hi.span[1]];
    merged.ends = [lo.ends[0], hi.ends[1]];
    whole.arcs.retain(|x| !(x.edge == g && x.ends.contains(&i)));
    whole.arcs.push(merged);
    assert!(open_at(&scene, &whole, i), "kept whole, the event's end is open");
}
