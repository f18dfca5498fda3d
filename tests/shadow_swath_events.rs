//! Swath events (definition 18): the directional two-boxes scene at ε = 1e-2 of the
//! diagonal. The swath of the floating box's bottom edge e7 lands on the floor along the
//! standing box's foot e20 (its fat lines pass within ε of e20 and cross the box's side
//! face as a special hit) up to where their distance to e20 reaches ε; past that the
//! side face blocks them. The catalogue's next node on e7 (the DEE of e7 and e15) lands
//! on the box, so without an event the floor boundary of e7 ends there with nothing
//! going on. The event `DE(e7)` ends it on the floor at the contact with e20, and the
//! part beyond is received by the box; the graph is consistent, and the oracle's exact
//! cast of the event's line agrees with the engine's.

use epsvis::{
    Element, EslKind, FilteredKernel, Generator, GridHits, LoadOptions, Scene, check_graph, edge_parameter,
    header_light, oracle_line, oracle_mesh, skeleton,
};
use epsvis_oracle as oracle;

mod common;

/// The scene's floor face, its floating box's bottom edge and the standing box's foot.
const FLOOR: u32 = 1;
const SWATH_EDGE: u32 = 7;
const FOOT: u32 = 20;

#[test]
fn an_event_ends_the_floor_boundary_where_the_wall_starts_to_block() {
    let path = common::corpus_dir().join("shadow/two-boxes-directional.obj");
    let text = std::fs::read_to_string(&path).expect("corpus scene");
    let (scene, _) = Scene::parse_obj(&text, "two-boxes-directional", &LoadOptions::default()).expect("scene");
    let light = header_light(&text).expect("the scene names its light");
    let eps = 1e-2 * scene.diagonal();
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, eps);
    let (g, stats) = skeleton(&k, &hits, light, eps, &());
    assert!(check_graph(&scene, &g).is_empty(), "{:?}", check_graph(&scene, &g));
    assert_eq!(stats.events, g.nodes.iter().filter(|n| n.kind == EslKind::DE).count());

    let e7 = Generator::Edge(epsvis::EdgeId(SWATH_EDGE));
    let (i, event) = g
        .nodes
        .iter()
        .enumerate()
        .find(|(_, n)| n.kind == EslKind::DE && n.generators == [e7])
        .expect("an event on the swath of e7");
    assert_eq!(event.blocker, Some(Element::Face(epsvis::FaceId(FLOOR))));
    assert!(
        event.met.contains(&Generator::Edge(epsvis::EdgeId(FOOT))),
        "{:?}",
        event.met
    );

    // The arcs at the event: the floor arc before it, and the one beyond, which the box
    // receives; the catalogue node ending the latter lands on the box, off the floor.
    let at: Vec<_> = g.arcs.iter().filter(|a| a.ends.contains(&i)).collect();
    assert_eq!(at.len(), 2, "{at:?}");
    let floor = at
        .iter()
        .find(|a| a.receiver == Element::Face(epsvis::FaceId(FLOOR)))
        .expect("floor arc");
    let beyond = at.iter().find(|a| a.receiver != floor.receiver).expect("arc beyond");
    let far = &g.nodes[beyond.ends[0] + beyond.ends[1] - i];
    assert_eq!(far.kind, EslKind::DEE);
    assert_ne!(far.blocker, Some(Element::Face(epsvis::FaceId(FLOOR))));
    assert!(
        far.receiver_point.is_some_and(|p| p.y > 2.0 * eps),
        "{:?}",
        far.receiver_point
    );

    // The change lies within ε of that node along e7 (one point of the partition) but
    // farther than the bisection's bracket, ε/8.
    let [a, b] = scene.edge_points(epsvis::EdgeId(SWATH_EDGE));
    let gap = (edge_parameter(far.line, a, b) - edge_parameter(event.line, a, b)).abs() * (b - a).length();
    assert!(gap > eps / 8.0 && gap < eps, "gap {gap} eps {eps}");

    // The oracle's exact cast of the event's line, with its one native: valid, on the
    // floor, having met the foot.
    let mesh = oracle_mesh(&scene);
    let x = oracle::cast_joined(&mesh, oracle_line(event.line), &[oracle::Gen::Edge(6, 7)], eps).expect("exact cast");
    assert_eq!(x.blocker.map(|b| b.element), Some(oracle::Elem::Face(FLOOR)));
    let met_e7 = [oracle::Gen::Edge(6, 7), oracle::Gen::Vertex(6), oracle::Gen::Vertex(7)];
    assert!(met_e7.iter().any(|g| x.generators.contains(g)), "{:?}", x.generators);
    assert!(x.generators.contains(&oracle::Gen::Edge(14, 17)), "{:?}", x.generators);
}
