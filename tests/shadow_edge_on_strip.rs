//! A strip of faces seen edge-on within ε between two silhouette edges (definition 15,
//! the "joined" case for silhouette edges), cut from the Stanford bunny on a floor
//! under the point light above it (`bench shadow … --floor`): the faces whose boxes,
//! grown by 2ε, the line of the light through the upper edge near its vertex meets.
//! The upper edge's lines run down the strip within ε of its diagonal and of the lower
//! edge, 242ε below, all silhouette edges. Cast as a plain ESL of the upper edge, the
//! half-pies of the upper edge and of the diagonal (on either side of the strip, seen
//! along the line) close the fan with the strip's faces just below the upper edge,
//! while the line through the upper edge's vertex, whose fan holds the vertex's own
//! sectors (the wedges of its faces around it, with a gap), passes both and lands on
//! the floor. A sub-swath midline meets the
//! joined edges without a partial blocker and lands on the floor too, so the upper
//! edge's shadow on the floor reaches the vertex's.

use epsvis::{
    BruteHits, CastMode, Element, FaceId, FilteredKernel, Generator, Line, Scene, VertexId, cast_esl, cast_joined,
    cast_swath_midline, oracle_line, oracle_mesh,
};
use epsvis_oracle as oracle;
use glam::DVec3;

/// The light above the bunny on its floor, and ε (1e-5 of that scene's diagonal).
const LIGHT: [f64; 3] = [-0.016840499999999994, 0.47288752189768246, -0.0015369999999999967];
const EPS: f64 = 5.711330437953649e-6;

/// The vertices near the line (bunny vertices 9482, 9483, 9385, 9484, 9379, 9485,
/// 9486, 9384, 9557, 9558, 9559), then the floor quad's corners.
const POINTS: [[f64; 3]; 15] = [
    [-0.01849, 0.081516, 0.057504],
    [-0.018488, 0.082908, 0.057614],
    [-0.019499, 0.082882, 0.05729],
    [-0.018493, 0.084277, 0.057401],
    [-0.019494, 0.084261, 0.057169],
    [-0.018488, 0.085637, 0.057136],
    [-0.018497, 0.086996, 0.05658],
    [-0.019489, 0.085617, 0.056795],
    [-0.017501, 0.084291, 0.057574],
    [-0.017489, 0.085645, 0.057252],
    [-0.017504, 0.087009, 0.05673],
    [-0.21981331560604522, 0.032987, -0.1869973156060452],
    [-0.21981331560604522, 0.032987, 0.18392331560604522],
    [0.18613231560604523, 0.032987, 0.18392331560604522],
    [0.18613231560604523, 0.032987, -0.1869973156060452],
];

/// Bunny faces 10498, 10500, 10501, 10503, 10505, 10662, 10664–10667, then the floor.
const FACES: [&[u32]; 11] = [
    &[0, 1, 2],
    &[3, 4, 2],
    &[1, 3, 2],
    &[3, 5, 4],
    &[5, 6, 7],
    &[8, 3, 1],
    &[9, 5, 3],
    &[8, 9, 3],
    &[10, 6, 5],
    &[9, 10, 5],
    &[11, 12, 13, 14],
];

/// The point at 0.99 of the upper edge (points 4 to 3), near its vertex 3.
const POINT: [f64; 3] = [-0.01850301, 0.08427684, 0.05739868];

#[test]
fn a_midline_along_the_strip_passes_the_joined_silhouette_edge_as_the_vertex_line_does() {
    let vertices = POINTS.iter().map(|&p| DVec3::from(p)).collect();
    let scene = Scene::from_faces(vertices, FACES.iter().map(|f| f.to_vec()).collect()).expect("a valid scene");
    let k = FilteredKernel::new();
    let hits = BruteHits {
        scene: &scene,
        kernel: &k,
    };
    let upper = scene.edge_between(VertexId(3), VertexId(4)).expect("the upper edge");
    let lower = scene.edge_between(VertexId(1), VertexId(2)).expect("the lower edge");
    let floor = Element::Face(FaceId(10));
    let light = DVec3::from(LIGHT);

    let line = Line::new(light, DVec3::from(POINT));
    let plain = cast_esl(
        &k,
        &scene,
        &hits,
        line,
        &[Generator::Edge(upper)],
        EPS,
        CastMode::Epsilon,
    );
    assert!(plain.valid, "{plain:?}");
    let diagonal = scene
        .edge_between(VertexId(2), VertexId(3))
        .expect("the strip's diagonal");
    let blocker = plain.blocker.expect("blocked");
    assert_eq!(blocker.element, Element::Edge(diagonal));
    assert!(blocker.closing.contains(&Element::Edge(upper)), "{blocker:?}");

    let midline = cast_swath_midline(&k, &scene, &hits, line, upper, EPS);
    assert!(midline.valid, "{midline:?}");
    assert!(midline.generators.contains(&Generator::Edge(lower)), "{midline:?}");
    assert_eq!(midline.blocker.map(|b| b.element), Some(floor));

    let vertex = Line::new(light, DVec3::from(POINTS[3]));
    let sv = cast_esl(
        &k,
        &scene,
        &hits,
        vertex,
        &[Generator::Vertex(VertexId(3))],
        EPS,
        CastMode::Epsilon,
    );
    assert!(sv.valid, "{sv:?}");
    assert!(sv.generators.contains(&Generator::Edge(lower)), "{sv:?}");
    assert_eq!(sv.blocker.map(|b| b.element), Some(floor));
}

/// The oracle decides the strip's casts as the engine does, exactly: the plain cast of
/// the upper edge's line is valid but stopped at the strip's diagonal, the same cast
/// with the joined-silhouette rule (`cast_joined`, as the sharp skeleton casts its
/// candidates and midlines) reaches the floor, meeting the lower edge; and the engine's
/// `cast_joined` of the same line lands on the floor too.
#[test]
fn the_oracle_casts_the_strip_as_the_engine_does_with_and_without_the_joined_rule() {
    let vertices = POINTS.iter().map(|&p| DVec3::from(p)).collect();
    let scene = Scene::from_faces(vertices, FACES.iter().map(|f| f.to_vec()).collect()).expect("a valid scene");
    let mesh = oracle_mesh(&scene);
    let line = Line::new(DVec3::from(LIGHT), DVec3::from(POINT));
    let natives = [oracle::Gen::Edge(3, 4)];
    let plain = oracle::cast(&mesh, oracle_line(line), &natives, EPS).expect("valid input");
    assert!(plain.valid, "{plain:?}");
    assert_eq!(plain.blocker.map(|b| b.element), Some(oracle::Elem::Edge(2, 3)));
    let joined = oracle::cast_joined(&mesh, oracle_line(line), &natives, EPS).expect("valid input");
    assert!(joined.valid, "{joined:?}");
    assert!(joined.generators.contains(&oracle::Gen::Edge(1, 2)), "{joined:?}");
    assert_eq!(joined.blocker.map(|b| b.element), Some(oracle::Elem::Face(10)));

    let k = FilteredKernel::new();
    let hits = BruteHits {
        scene: &scene,
        kernel: &k,
    };
    let upper = scene.edge_between(VertexId(3), VertexId(4)).expect("the upper edge");
    let engine = cast_joined(&k, &scene, &hits, line, &[Generator::Edge(upper)], EPS);
    assert_eq!(engine.blocker.map(|b| b.element), Some(Element::Face(FaceId(10))));
}
