//! A band of two triangles seen edge-on within ε (definition 15, the "joined" case):
//! between two rings of a tessellated sphere, the lines of the light to the far edge,
//! a silhouette edge, pass within ε of the near edge and of the diagonal, which are
//! `Block`. A multiface joins them to the silhouette edge's face, so they do not
//! block: the swath of the silhouette edge is valid all along, and its shadow on the
//! floor has no gap.

use epsvis::{
    BruteHits, CastMode, EdgeId, Element, FaceId, FilteredKernel, Generator, GridHits, IMesh, Light, Line, Scene,
    VertexId, cast_esl, check_graph, floor_quad, sharp_shadows, uv_sphere,
};
use epsvis_oracle as oracle;
use glam::{DVec2, DVec3};

/// The light above the sphere, and ε (1e-5 of the diagonal of the scaling scene this
/// configuration comes from, `spheres_over_floor(1000)`).
const LIGHT: [f64; 3] = [0.0, 8.072564421468158, 0.0];
const EPS: f64 = 1.1545128842936316e-4;

/// The band (two rings of the sphere at y = 1.5 and y = 1.2389…), the triangle above
/// it and the one below its far edge, then a floor quad.
const POINTS: [[f64; 3]; 10] = [
    [1.7636155821376347, 1.7128355544951825, -1.2636155821376351],
    [1.8898979485566354, 1.5000000000000002, -1.3898979485566358],
    [2.0400825161530123, 1.5000000000000002, -1.165130859228474],
    [1.957091392256015, 1.2389185421335445, -1.4570913922560154],
    [2.1278749811731275, 1.2389185421335445, -1.2014956889139712],
    [2.1278749811731275, 0.9610814578664558, -1.2014956889139712],
    [-4.0, 0.0, -4.0],
    [-4.0, 0.0, 4.0],
    [4.0, 0.0, 4.0],
    [4.0, 0.0, -4.0],
];
const FACES: [&[u32]; 5] = [&[0, 2, 1], &[1, 2, 4], &[1, 4, 3], &[3, 4, 5], &[6, 7, 8, 9]];

/// The midpoint of the silhouette edge (points 3 and 4).
const MIDPOINT: [f64; 3] = [2.042483186714571, 1.2389185421335445, -1.3292935405849933];

fn band() -> Scene {
    let vertices = POINTS.iter().map(|&p| DVec3::from(p)).collect();
    Scene::from_faces(vertices, FACES.iter().map(|f| f.to_vec()).collect()).expect("a valid scene")
}

#[test]
fn the_midline_of_the_far_edge_is_valid_for_the_engine_and_the_oracle() {
    let scene = band();
    let k = FilteredKernel::new();
    let far = scene.edge_between(VertexId(3), VertexId(4)).expect("the far edge");
    let near = scene.edge_between(VertexId(1), VertexId(2)).expect("the near edge");
    let line = Line::new(DVec3::from(LIGHT), DVec3::from(MIDPOINT));
    let brute = BruteHits {
        scene: &scene,
        kernel: &k,
    };
    let cast = cast_esl(
        &k,
        &scene,
        &brute,
        line,
        &[Generator::Edge(far)],
        EPS,
        CastMode::Epsilon,
    );
    assert!(cast.valid, "{cast:?}");
    assert_eq!(cast.generators, vec![Generator::Edge(far)]);
    let blocker = cast.blocker.expect("the floor");
    assert_eq!(blocker.element, Element::Face(FaceId(4)));
    // Without a native edge the near edge blocks by itself (definition 15).
    let plain = cast_esl(&k, &scene, &brute, line, &[], EPS, CastMode::Epsilon);
    assert_eq!(plain.blocker.map(|b| b.element), Some(Element::Edge(near)));

    let mesh = oracle::Mesh {
        vertices: POINTS.to_vec(),
        faces: FACES.iter().map(|f| f.to_vec()).collect(),
    };
    let exact = oracle::cast(
        &mesh,
        oracle::Line::new(LIGHT, MIDPOINT),
        &[oracle::Gen::Edge(3, 4)],
        EPS,
    )
    .expect("valid input");
    assert!(exact.valid, "{exact:?}");
    assert_eq!(exact.generators, vec![oracle::Gen::Edge(3, 4)]);
    assert_eq!(exact.blocker.map(|b| b.element), Some(oracle::Elem::Face(4)));
    let exact_plain = oracle::cast(&mesh, oracle::Line::new(LIGHT, MIDPOINT), &[], EPS).expect("valid input");
    assert_eq!(exact_plain.blocker.map(|b| b.element), Some(oracle::Elem::Edge(1, 2)));
}

/// The sphere of the band, whole (`uv_sphere` with 9 stacks and 16 slices), over the
/// floor: every silhouette edge's shadow lands on the floor along its whole length.
#[test]
fn every_silhouette_edge_of_the_sphere_casts_its_whole_shadow() {
    let (mut vertices, mut faces) = uv_sphere(DVec3::new(1.4, 1.1, -0.9), 0.8, 9, 16);
    let (floor, quad) = floor_quad(DVec2::splat(-4.0), DVec2::splat(4.0), 0.0);
    let base = vertices.len() as u32;
    vertices.extend(floor);
    faces.extend(quad.into_iter().map(|f| f.into_iter().map(|v| v + base).collect()));
    let scene = Scene::from_faces(vertices, faces).expect("a valid scene");
    let floor_face = FaceId(scene.face_count() as u32 - 1);
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, EPS);
    let contacts = IMesh::build(&scene, EPS).segments_by_face();
    let run = sharp_shadows(&k, &hits, Light::Point(DVec3::from(LIGHT)), EPS, &contacts, &());
    let g = &run.graph;
    assert_eq!(check_graph(&scene, g), vec![]);
    assert_eq!(run.leaking_regions, 0);
    // The floor's border edges are silhouettes too, whose swaths escape.
    let on_sphere = |e: &&EdgeId| scene.edge_vertices(**e).iter().all(|v| v.0 < base);
    for &e in g.silhouettes.iter().filter(on_sphere) {
        let mut arcs: Vec<_> = g.arcs.iter().filter(|a| a.edge == e).collect();
        arcs.sort_by(|a, b| a.span[0].total_cmp(&b.span[0]));
        assert!(!arcs.is_empty(), "{e:?} has no arc");
        assert_eq!(arcs[0].span[0], 0.0, "{e:?}");
        assert_eq!(arcs[arcs.len() - 1].span[1], 1.0, "{e:?}");
        for w in arcs.windows(2) {
            assert_eq!(w[0].ends[1], w[1].ends[0], "{e:?}: the arcs do not chain");
        }
        assert!(arcs.iter().all(|a| a.receiver == Element::Face(floor_face)), "{e:?}");
    }
    // The band's far edge (ring 3, slice 14 to 15): cut by the lines through the near
    // edge's endpoints (SEE nodes met at those vertices) into three arcs.
    let far = scene.edge_between(VertexId(63), VertexId(64)).expect("the far edge");
    let mut chain: Vec<_> = g.arcs.iter().filter(|a| a.edge == far).collect();
    chain.sort_by(|a, b| a.span[0].total_cmp(&b.span[0]));
    assert_eq!(chain.len(), 3, "{chain:?}");
    let met: Vec<_> = chain[1..].iter().map(|a| &g.nodes[a.ends[0]].met).collect();
    assert_eq!(
        met,
        vec![
            &vec![Generator::Vertex(VertexId(47)), Generator::Edge(far)],
            &vec![Generator::Vertex(VertexId(48)), Generator::Edge(far)]
        ]
    );
}
