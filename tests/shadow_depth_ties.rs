//! Depth ties of the casting walk (definition 14): two collinear edges overlapping
//! (the `collinear_overlapping` campaign family). A line of the light through their
//! overlap meets both at the same point, an exact depth tie, decided by the
//! coordinate-free rule (edges by id): the edge of smaller id comes first, generates,
//! and the other closes the fan behind it. In f64 the two parameters differ by an ulp,
//! one way or the other depending on how the axes are ordered; the walk counts them as
//! one depth ([`DEPTH_TIE_ULPS`]) so that the decision is the same under every exact
//! symmetry of the scene.

use epsvis::{
    CastMode, DEPTH_TIE_ULPS, EdgeId, Element, FilteredKernel, Generator, GridHits, IMesh, Light, Line, Scene,
    VertexId, cast_esl, sharp_shadows,
};
use glam::DVec3;

/// Two triangles: edges 01 and 34 lie on one line; point 3 is at 3/4 of edge 01,
/// point 1 at 1/2 of edge 34.
const POINTS: [[f64; 3]; 6] = [
    [-137.875, -877.375, 505.0],
    [-326.875, -958.375, 721.0],
    [-226.875, -913.375, 619.5],
    [-279.625, -938.125, 667.0],
    [-374.125, -978.625, 775.0],
    [-332.375, -962.875, 714.5],
];
const FACES: [[u32; 3]; 2] = [[0, 2, 1], [3, 5, 4]];
const LIGHT: [f64; 3] = [-207.5384785370909, -819.8935290442797, 1385.5618686601401];
const EPS: f64 = 5.7220458984375e-6;
/// The midline of the sub-swath of edge 01 over the overlap: halfway between the node
/// at point 3 (as placed by the engine) and point 1.
const MID: f64 = 0.5 * (0.7499999999999959 + 1.0);

/// The axis permutation (x, y, z) → (z, x, y), exact.
fn rotate(p: [f64; 3]) -> [f64; 3] {
    [p[2], p[0], p[1]]
}

fn scene(map: fn([f64; 3]) -> [f64; 3]) -> Scene {
    let vertices = POINTS.iter().map(|&p| DVec3::from(map(p))).collect();
    Scene::from_faces(vertices, FACES.iter().map(|f| f.to_vec()).collect()).expect("a valid scene")
}

fn identity(p: [f64; 3]) -> [f64; 3] {
    p
}

/// The two collinear edges, 01 (the smaller id) and 34.
fn collinear(scene: &Scene) -> (EdgeId, EdgeId) {
    let first = scene.edge_between(VertexId(0), VertexId(1)).expect("edge 01");
    let second = scene.edge_between(VertexId(3), VertexId(4)).expect("edge 34");
    assert!(first < second);
    (first, second)
}

#[test]
fn the_tolerance_is_far_below_the_pad() {
    let r = DVec3::from(POINTS[1]) - DVec3::from(LIGHT);
    let tol = DEPTH_TIE_ULPS * f64::EPSILON * 2.0;
    assert!(tol < 1e-3 * EPS / r.length(), "{tol}");
}

#[test]
fn the_edge_of_smaller_id_generates_and_the_other_receives_in_both_orientations() {
    for map in [identity as fn([f64; 3]) -> [f64; 3], rotate] {
        let scene = scene(map);
        let k = FilteredKernel::new();
        let (first, second) = collinear(&scene);
        let [a, b] = scene.edge_points(first);
        assert_eq!([a, b], [DVec3::from(map(POINTS[0])), DVec3::from(map(POINTS[1]))]);
        let line = Line::new(DVec3::from(map(LIGHT)), a + (b - a) * MID);
        let hits = GridHits::new(&scene, &k, EPS);
        let natives = [Generator::Edge(first)];
        let cast = cast_esl(&k, &scene, &hits, line, &natives, EPS, CastMode::Epsilon);
        assert!(cast.valid);
        assert_eq!(cast.generators, [Generator::Edge(first)]);
        let blocker = cast.blocker.expect("the second edge closes the fan");
        assert_eq!(blocker.element, Element::Edge(second));
        assert_eq!(blocker.closing, [Element::Edge(first), Element::Edge(second)]);
    }
}

#[test]
fn the_graphs_of_both_orientations_have_the_same_arc() {
    for map in [identity as fn([f64; 3]) -> [f64; 3], rotate] {
        let scene = scene(map);
        let k = FilteredKernel::new();
        let hits = GridHits::new(&scene, &k, EPS);
        let contacts = IMesh::build(&scene, EPS).segments_by_face();
        let run = sharp_shadows(&k, &hits, Light::Point(DVec3::from(map(LIGHT))), EPS, &contacts, &());
        let arcs: Vec<(EdgeId, Element)> = run.graph.arcs.iter().map(|a| (a.edge, a.receiver)).collect();
        let (first, second) = collinear(&scene);
        assert_eq!(arcs, [(first, Element::Edge(second))]);
        // The SV nodes of the six vertices; the edge-pair lines through the collinear
        // edges' endpoints are merged into those (`merge_at_vertices`).
        let kinds: Vec<epsvis::EslKind> = run.graph.nodes.iter().map(|n| n.kind).collect();
        assert_eq!(kinds, [epsvis::EslKind::SV; 6], "{:?}", run.graph.nodes);
    }
}
