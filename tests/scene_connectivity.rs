//! Layers 2 and 3 (report §7) on small hand-made scenes, and their laziness.

use epsvis::{EdgeId, FaceId, LayersBuilt, LoadOptions, Scene, SceneError, VertexId};
use glam::DVec3;

fn scene(points: &[[f64; 3]], faces: &[&[u32]]) -> Scene {
    let s = Scene::from_faces(
        points.iter().map(|&p| DVec3::from(p)).collect(),
        faces.iter().map(|f| f.to_vec()).collect(),
    )
    .expect("a valid scene");
    s.build_layers();
    s.assert_well_formed();
    s
}

fn tetrahedron() -> Scene {
    let p = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]];
    scene(&p, &[&[0, 2, 1], &[0, 1, 3], &[1, 2, 3], &[0, 3, 2]])
}

#[test]
fn a_tetrahedron_is_closed() {
    let t = tetrahedron();
    assert_eq!(t.edge_count(), 6);
    assert!(t.edge_ids().all(|e| t.edge_faces(e).len() == 2));
    assert_eq!(t.boundary_edges().count() + t.non_manifold_edges().count(), 0);
    assert_eq!(t.inconsistently_oriented_edges().count(), 0);
    for v in (0..4).map(VertexId) {
        assert_eq!(t.vertex_neighbors(v).len(), 3);
        assert_eq!(t.vertex_faces(v).len(), 3);
    }
    assert_eq!(t.edge_vertices(EdgeId(0)), [VertexId(0), VertexId(1)]);
    for f in t.face_ids() {
        let face = t.face(f);
        for (i, e) in t.face_edges(f).enumerate() {
            let [a, b] = t.edge_vertices(e);
            let (x, y) = (face[i], face[(i + 1) % 3]);
            assert_eq!([a, b], [x.min(y), x.max(y)]);
            assert!(t.edge_faces(e).contains(&f));
        }
    }
    assert_eq!(t.edge_between(VertexId(2), VertexId(2)), None);
}

#[test]
fn a_fin_is_non_manifold() {
    let p = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., -1., 0.], [0., 0., 1.]];
    let s = scene(&p, &[&[0, 1, 2], &[1, 0, 3], &[0, 1, 4]]);
    let shared = s.edge_between(VertexId(0), VertexId(1)).unwrap();
    assert_eq!(s.non_manifold_edges().collect::<Vec<_>>(), [shared]);
    assert_eq!(s.edge_faces(shared), [FaceId(0), FaceId(1), FaceId(2)]);
    assert_eq!(s.boundary_edges().count(), 6);
}

#[test]
fn a_single_triangle_has_three_boundary_edges() {
    let s = scene(&[[0., 0., 0.], [1., 0., 0.], [0., 1., 0.]], &[&[0, 1, 2]]);
    assert_eq!(s.edge_count(), 3);
    assert_eq!(s.boundary_edges().count(), 3);
    assert_eq!(s.components().count, 1);
}

#[test]
fn a_cube_of_quads_is_closed_and_oriented() {
    let p: Vec<[f64; 3]> = (0..8)
        .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
        .collect();
    let faces: [&[u32]; 6] = [
        &[0, 2, 3, 1],
        &[4, 5, 7, 6],
        &[0, 1, 5, 4],
        &[2, 6, 7, 3],
        &[0, 4, 6, 2],
        &[1, 3, 7, 5],
    ];
    let s = scene(&p, &faces);
    assert_eq!((s.vertex_count(), s.edge_count(), s.face_count()), (8, 12, 6));
    assert!(s.edge_ids().all(|e| s.edge_faces(e).len() == 2));
    assert_eq!(s.inconsistently_oriented_edges().count(), 0);
    assert!((0..8).all(|v| s.vertex_neighbors(VertexId(v)).len() == 3));
    let mut flipped: Vec<Vec<u32>> = faces.iter().map(|f| f.to_vec()).collect();
    flipped[0].reverse();
    let s = Scene::from_faces(p.iter().map(|&q| DVec3::from(q)).collect(), flipped).unwrap();
    assert_eq!(s.inconsistently_oriented_edges().count(), 4);
    let d = s.diagonal();
    assert!((d - 3f64.sqrt()).abs() < 1e-15);
}

#[test]
fn layers_are_built_only_when_needed() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
    let (s, _) = Scene::parse_obj(text, "t", &LoadOptions::default()).unwrap();
    assert_eq!(s.layers_built(), LayersBuilt::default());
    let _ = (s.face(FaceId(0)), s.bbox(), s.components());
    assert_eq!(s.layers_built(), LayersBuilt::default());
    assert_eq!(s.vertex_faces(VertexId(0)).len(), 3);
    assert_eq!(
        s.layers_built(),
        LayersBuilt {
            edges: false,
            vertex_faces: true,
            edge_faces: false
        }
    );
    assert_eq!(s.vertex_neighbors(VertexId(0)).len(), 3);
    assert_eq!(
        s.layers_built(),
        LayersBuilt {
            edges: true,
            vertex_faces: true,
            edge_faces: false
        }
    );
    let (s, _) = Scene::parse_obj(text, "t", &LoadOptions::default()).unwrap();
    assert_eq!(s.edge_faces(EdgeId(0)).len(), 2);
    assert_eq!(
        s.layers_built(),
        LayersBuilt {
            edges: true,
            vertex_faces: false,
            edge_faces: true
        }
    );
    assert!(s.layer_memory().layer3 > 0);
}

#[test]
fn scenes_are_shared_between_threads() {
    fn is_send_sync<T: Send + Sync>() {}
    is_send_sync::<Scene>();
    let t = tetrahedron();
    let t = Scene::from_faces(
        t.vertices().to_vec(),
        t.face_ids().map(|f| t.face(f).iter().map(|v| v.0).collect()).collect(),
    )
    .unwrap();
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| assert_eq!(t.edge_faces(EdgeId(5)).len(), 2));
        }
    });
    t.assert_well_formed();
}

#[test]
fn from_faces_rejects_bad_input_without_repair() {
    let p = || vec![DVec3::ZERO, DVec3::X, DVec3::Y];
    let err = |faces: Vec<Vec<u32>>| Scene::from_faces(p(), faces).unwrap_err();
    assert!(matches!(err(vec![]), SceneError::Empty { .. }));
    assert!(matches!(
        err(vec![vec![0, 1]]),
        SceneError::TooFewVertices {
            face: FaceId(0),
            count: 2
        }
    ));
    assert!(matches!(
        err(vec![vec![0, 1, 2], vec![0, 1, 3]]),
        SceneError::IndexOutOfRange {
            face: FaceId(1),
            index: 3,
            ..
        }
    ));
    assert!(matches!(
        err(vec![vec![0, 1, 2, 1]]),
        SceneError::RepeatedVertex {
            vertex: VertexId(1),
            ..
        }
    ));
    let nan = Scene::from_faces(vec![DVec3::ZERO, DVec3::X, DVec3::NAN], vec![vec![0, 1, 2]]).unwrap_err();
    assert!(matches!(
        nan,
        SceneError::NonFiniteVertex {
            vertex: VertexId(2),
            ..
        }
    ));
    let huge = Scene::from_faces(vec![DVec3::ZERO, DVec3::X, DVec3::splat(1e200)], vec![vec![0, 1, 2]]).unwrap_err();
    assert!(matches!(huge, SceneError::CoordinateOutOfRange { .. }));
    let objects = vec![epsvis::SceneObject {
        name: "a".into(),
        faces: 0..2,
    }];
    assert!(matches!(
        Scene::from_objects(p(), vec![vec![0, 1, 2]], objects),
        Err(SceneError::BadObjects { .. })
    ));
}
