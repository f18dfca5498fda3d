//! An arc of the soft skeleton (§6.4) on the faces its trace crosses on the way to
//! the face an end node lands on (`receiver_faces`, §6.5), on a cut of the bunny under
//! its square light.
//!
//! `bunny-cut-soft-walk.obj` (6 faces, reduced face by face): the EsV swath of light
//! edge 3 through vertex 5 is hidden by face 5 up to the EsVE node `n` where its lines
//! pass that face's edge 14; `n` lands on face 0, and so do the EsV arc from `n` and
//! its midline. The EsEE swaths through edge 14 and the edges at vertex 5 also start
//! at `n`, but their midlines land on faces 1 and 3, which share an edge with face 0:
//! their traces cross that edge and reach face 0 at `n`. With each arc on its
//! midline's face only, the EsV arc's end at `n` on face 0 was closed by nothing.

use epsvis::{
    AreaLight, EdgeId, Element, EslKind, FaceId, FilteredKernel, Generator, GridHits, Scene, SoftGraph, SwathKind,
    VertexId, check_soft_graph, oracle_line, oracle_mesh, receiver_faces, soft_skeleton,
};
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;

use common::shadow::BUNNY_EPS;

/// The bunny's square light (`square_light_above` at `SQUARE_LIGHT_SIDE_DIAGONALS`),
/// written out: the cut's own box would give another.
fn light() -> AreaLight {
    let (y, x0, x1, z0, z1) = (
        0.312_444_315_606_045_24,
        -0.029_352_831_560_604_52,
        -0.004_328_168_439_395_475,
        -0.014_049_331_560_604_523,
        0.010_975_331_560_604_523,
    );
    AreaLight::new(vec![
        DVec3::new(x0, y, z0),
        DVec3::new(x1, y, z0),
        DVec3::new(x1, y, z1),
        DVec3::new(x0, y, z1),
    ])
    .expect("a square light")
}

fn cut() -> (Scene, SoftGraph) {
    let scene = common::test_scene("bunny-cut-soft-walk");
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, BUNNY_EPS);
    let graph = soft_skeleton(&k, &hits, &light(), BUNNY_EPS, &()).0;
    drop(hits);
    (scene, graph)
}

/// The EsVE node of light edge 3, vertex 5 and edge 14.
fn node_n(graph: &SoftGraph) -> usize {
    let gens = [
        Generator::LightEdge(3),
        Generator::Vertex(VertexId(5)),
        Generator::Edge(EdgeId(14)),
    ];
    graph
        .nodes
        .iter()
        .position(|x| x.kind == EslKind::EsVE && x.generators == gens)
        .expect("the EsVE node of vertex 5 and edge 14")
}

/// The cut's soft graph breaks no invariant: the EsV arc's end at `n` on face 0 is
/// closed by the EsEE arcs whose traces cross onto face 0 there.
#[test]
fn the_end_on_the_next_face_is_closed() {
    let (scene, graph) = cut();
    let v = check_soft_graph(&scene, &graph);
    assert!(v.is_empty(), "{v:?}");
    let n = node_n(&graph);
    assert_eq!(graph.nodes[n].blocker, Some(Element::Face(FaceId(0))));
    let at_n: Vec<_> = graph.arcs.iter().filter(|a| a.ends.contains(&n)).collect();
    assert!(
        at_n.iter()
            .any(|a| a.kind == SwathKind::EsV && a.receiver == Element::Face(FaceId(0)))
    );
    let walked: Vec<_> = at_n
        .iter()
        .filter(|a| a.kind == SwathKind::EsEE && a.receiver != Element::Face(FaceId(0)))
        .filter(|a| receiver_faces(&scene, &graph, a).contains(&FaceId(0)))
        .collect();
    assert!(!walked.is_empty(), "an EsEE arc at n carried onto face 0");
}

/// The oracle certifies the receivers (definition 17, exact): `n`'s line, cast with
/// its natives, is valid and lands on face 0; the midline of each EsEE arc carried
/// onto face 0 at `n` lands on another face sharing an edge with face 0. So the
/// swath's lines land on two faces of one surface between the midline and `n`, and
/// its trace crosses their common edge.
#[test]
fn the_oracle_certifies_the_two_receivers() {
    let (scene, graph) = cut();
    let mesh = oracle_mesh(&scene);
    let exact = |g: &Generator| common::oracle_gen(&scene, *g);
    let face_of = |b: &Option<oracle::ExactBlocker>| match b.as_ref().map(|b| &b.element) {
        Some(oracle::Elem::Face(f)) => Some(FaceId(*f)),
        _ => None,
    };
    let n = node_n(&graph);
    let node = &graph.nodes[n];
    let natives: Vec<_> = node.generators.iter().filter_map(exact).collect();
    let cast = oracle::cast(&mesh, oracle_line(node.line), &natives, BUNNY_EPS).expect("an exact cast");
    assert!(cast.valid);
    assert_eq!(face_of(&cast.blocker), Some(FaceId(0)));
    let mut certified = 0;
    for a in graph
        .arcs
        .iter()
        .filter(|a| a.ends.contains(&n) && a.kind == SwathKind::EsEE)
    {
        if !receiver_faces(&scene, &graph, a).contains(&FaceId(0)) || a.receiver == Element::Face(FaceId(0)) {
            continue;
        }
        let natives: Vec<_> = a.swath.iter().filter_map(exact).collect();
        let cast = oracle::cast(&mesh, oracle_line(a.midline), &natives, BUNNY_EPS).expect("an exact cast");
        assert!(cast.valid);
        let f = face_of(&cast.blocker).expect("the midline lands on a face");
        assert_eq!(Element::Face(f), a.receiver);
        let shared = scene.face_edges(f).any(|e| scene.edge_faces(e).contains(&FaceId(0)));
        assert!(shared, "face {f:?} shares an edge with face 0");
        certified += 1;
    }
    assert!(certified >= 1, "{certified} arcs certified");
}
