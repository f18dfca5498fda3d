//! The ε-degeneracy census on hand-made configurations, one per category.

use epsvis::{DegeneracyReport, FaceId, Scene, TJunction, VertexId};
use glam::DVec3;

const EPS: f64 = 1e-3;

fn census(points: &[[f64; 3]], faces: &[&[u32]]) -> (Scene, DegeneracyReport) {
    let s = Scene::from_faces(
        points.iter().map(|&p| DVec3::from(p)).collect(),
        faces.iter().map(|f| f.to_vec()).collect(),
    )
    .unwrap();
    let d = s.degeneracies(EPS).unwrap();
    s.assert_well_formed();
    (s, d)
}

fn counts(d: &DegeneracyReport) -> [usize; 7] {
    [
        d.sliver_faces.count,
        d.tiny_faces.count,
        d.collinear_edges.count,
        d.overlapping_edges.count,
        d.coplanar_faces.count,
        d.t_junctions.count,
        d.close_vertices.count,
    ]
}

#[test]
fn a_clean_tetrahedron_has_none() {
    let p = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]];
    let (_, d) = census(&p, &[&[0, 2, 1], &[0, 1, 3], &[1, 2, 3], &[0, 3, 2]]);
    assert_eq!(counts(&d), [0; 7]);
    assert!(
        Scene::from_faces(p.iter().map(|&q| DVec3::from(q)).collect(), vec![vec![0, 1, 2]])
            .unwrap()
            .degeneracies(0.0)
            .is_err()
    );
}

#[test]
fn slivers_and_tiny_faces() {
    let p = [
        [0., 0., 0.],
        [1., 0., 0.],
        [0.5, 1e-4, 0.],
        [5., 5., 5.],
        [5.0002, 5., 5.],
        [5., 5.0002, 5.],
    ];
    let (s, d) = census(&p, &[&[0, 1, 2], &[3, 4, 5]]);
    assert_eq!(d.sliver_faces.first, [FaceId(0)]);
    assert_eq!(d.tiny_faces.first, [FaceId(1)]);
    // The sliver's apex lies within ε of the opposite side, and the sides at each of its
    // corners are collinear within ε; so are those of the tiny face (3 + 3 pairs).
    assert_eq!(d.collinear_edges.count, 6);
    assert_eq!(
        d.t_junctions.first,
        [TJunction {
            vertex: VertexId(2),
            edge: s.edge_between(VertexId(0), VertexId(1)).unwrap()
        }]
    );
    // The tiny face's vertices are pairwise closer than ε.
    assert_eq!(d.close_vertices.count, 3);
}

#[test]
fn coplanar_faces_and_a_t_junction() {
    // Two triangles folded by much less than ε, and a third whose vertex 5 touches edge 0-1.
    let p = [
        [0., 0., 0.],
        [2., 0., 0.],
        [1., 1., 0.],
        [1., -1., 1e-5],
        [1., 0.00001, 1.],
        [3., 0., 1.],
    ];
    let (_, d) = census(&p, &[&[0, 1, 2], &[1, 0, 3]]);
    assert_eq!(d.coplanar_faces.first, [[FaceId(0), FaceId(1)]]);
    assert_eq!(counts(&d)[5], 0);
    let p = [
        [0., 0., 0.],
        [2., 0., 0.],
        [1., 1., 0.],
        [1., 1e-5, 0.],
        [1., -1., 0.],
        [2., -1., 0.],
    ];
    let (s, d) = census(&p, &[&[0, 1, 2], &[3, 4, 5]]);
    let e01 = s.edge_between(VertexId(0), VertexId(1)).unwrap();
    assert_eq!(
        d.t_junctions.first,
        [TJunction {
            vertex: VertexId(3),
            edge: e01
        }]
    );
}

#[test]
fn overlapping_and_collinear_edges() {
    // Two separate triangles whose bottom sides overlap along y = 0 over [1, 2].
    let p = [
        [0., 0., 0.],
        [2., 0., 0.],
        [1., 1., 0.],
        [1., 0., 1e-4],
        [3., 0., 0.],
        [2., -1., 0.],
    ];
    let (s, d) = census(&p, &[&[0, 1, 2], &[3, 5, 4]]);
    let a = s.edge_between(VertexId(0), VertexId(1)).unwrap();
    let b = s.edge_between(VertexId(3), VertexId(4)).unwrap();
    assert_eq!(d.overlapping_edges.first, [[a.min(b), a.max(b)]]);
    // A quad with a flat corner: its two sides at vertex 1 are collinear.
    let p = [[0., 0., 0.], [1., 0., 0.], [2., 0., 0.], [1., 1., 0.]];
    let (s, d) = census(&p, &[&[0, 1, 2, 3]]);
    let e = [
        s.edge_between(VertexId(0), VertexId(1)).unwrap(),
        s.edge_between(VertexId(1), VertexId(2)).unwrap(),
    ];
    assert_eq!(d.collinear_edges.first, [[e[0].min(e[1]), e[0].max(e[1])]]);
    assert_eq!(d.overlapping_edges.count, 0);
}
