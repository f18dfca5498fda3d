//! The composite ε-predicates on hand-built scenes, with the answers the report's
//! figures give, each checked against the oracle's independent implementation.

use epsvis::predicates::{
    BlockOrGenerate, EdgeClass, FaceHit, Viewer, edge_silhouette, face_hit, multiface, multiface_block, vertex_block,
};
use epsvis::{Direction, FaceId, FilteredKernel, Line, Scene, VertexId};
use epsvis_oracle as oracle;
use glam::DVec3;

fn v(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

fn scene(vertices: &[DVec3], faces: &[&[u32]]) -> (Scene, oracle::Mesh) {
    let s = Scene::from_faces(vertices.to_vec(), faces.iter().map(|f| f.to_vec()).collect()).unwrap();
    let m = oracle::Mesh {
        vertices: vertices.iter().map(|p| p.to_array()).collect(),
        faces: faces.iter().map(|f| f.to_vec()).collect(),
    };
    (s, m)
}

fn oline(l: Line) -> oracle::Line {
    oracle::Line::new(l.origin.to_array(), l.through.to_array())
}

fn same_block(a: BlockOrGenerate, b: oracle::BlockOrGenerate) -> bool {
    matches!(
        (a, b),
        (BlockOrGenerate::Block, oracle::BlockOrGenerate::Block)
            | (BlockOrGenerate::Generate, oracle::BlockOrGenerate::Generate)
    )
}

/// A closed tetrahedron, outward-facing.
fn tetrahedron() -> (Scene, oracle::Mesh) {
    let p = [v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.), v(0., 0., 1.)];
    scene(&p, &[&[0, 2, 1], &[0, 1, 3], &[0, 3, 2], &[1, 2, 3]])
}

#[test]
fn tetrahedron_vertex_blocks_a_line_through_the_solid_and_generates_a_grazing_one() {
    let (s, m) = tetrahedron();
    let k = FilteredKernel::new();
    let eps = 1e-3;
    // Through vertex 0 and the interior: fig. 4.7 top, blocker.
    let inside = Line::new(v(-1., -1., -1.), v(0.25, 0.25, 0.25));
    // Through vertex 0, outside the solid angle: fig. 4.7 bottom, generator.
    let grazing = Line::new(v(-1., 1., 0.5), v(1., -1., -0.5));
    for (line, want) in [(inside, BlockOrGenerate::Block), (grazing, BlockOrGenerate::Generate)] {
        let got = vertex_block(&k, &s, VertexId(0), line, eps);
        assert_eq!(got, want, "{line:?}");
        let exact = oracle::vertex_block(&m, 0, oline(line), eps).unwrap();
        assert!(same_block(got, exact));
    }
}

#[test]
fn roof_ridge_blocks_from_above_and_is_silhouette_level_with_the_ridge() {
    // Two triangles folded along the ridge (0,1), the ridge on top.
    let p = [v(0., 0., 1.), v(1., 0., 1.), v(0.5, -1., 0.), v(0.5, 1., 0.)];
    for winding in [[[0u32, 1, 3], [1, 0, 2]], [[0, 1, 3], [0, 1, 2]]] {
        let (s, _) = scene(&p, &[&winding[0], &winding[1]]);
        let e = s.edge_between(VertexId(0), VertexId(1)).unwrap();
        let k = FilteredKernel::new();
        let down = Viewer::Dir(Direction::Vector(v(0., 0., -1.)));
        let along = Viewer::Dir(Direction::Vector(v(0., 1., 0.)));
        let slope = Viewer::Dir(Direction::Vector(v(0., 1., 1.)));
        assert_eq!(edge_silhouette(&k, &s, e, down), EdgeClass::Block);
        assert_eq!(edge_silhouette(&k, &s, e, along), EdgeClass::Silhouette);
        assert_eq!(edge_silhouette(&k, &s, e, slope), EdgeClass::SilhouetteFlat);
        assert_eq!(
            edge_silhouette(&k, &s, e, Viewer::Dir(Direction::Vector(v(1., 0., 0.)))),
            EdgeClass::Flat
        );
        // From a point light above the ridge: block; level with the ridge: silhouette.
        assert_eq!(
            edge_silhouette(&k, &s, e, Viewer::Point(v(0.5, 0.0, 5.0))),
            EdgeClass::Block
        );
        assert_eq!(
            edge_silhouette(&k, &s, e, Viewer::Point(v(0.5, -9.0, 1.0))),
            EdgeClass::Silhouette
        );
    }
}

#[test]
fn planar_sliver_is_special_its_multiface_blocks_inside_a_sheet_and_generates_at_its_border() {
    // A 2×1 strip of squares at z = 0; the right square is a fan around vertex 6, a hair
    // right of the midpoint of the shared edge (1, 4), so that face 2 is a sliver.
    let h = 1e-9;
    let p = [
        v(0., 0., 0.),
        v(1., 0., 0.),
        v(2., 0., 0.),
        v(0., 1., 0.),
        v(1., 1., 0.),
        v(2., 1., 0.),
        v(1. + h, 0.5, 0.),
    ];
    let sheet: &[&[u32]] = &[&[0, 1, 4], &[0, 4, 3], &[1, 6, 4], &[1, 2, 6], &[2, 5, 6], &[6, 5, 4]];
    let k = FilteredKernel::new();
    let eps = 1e-6;
    // Straight down through the sliver: vertex 6 and edge (4, 1) are within ε.
    let line = Line::new(v(1.0, 0.5, 1.0), v(1.0, 0.5, -1.0));
    let (s, m) = scene(&p, sheet);
    assert_eq!(face_hit(&k, &s, FaceId(2), line, eps), FaceHit::Special);
    let mf = multiface(&k, &s, FaceId(2), line, eps);
    let exact: Vec<FaceId> = oracle::multiface(&m, 2, oline(line), eps)
        .unwrap()
        .into_iter()
        .map(FaceId)
        .collect();
    assert_eq!(mf, exact);
    assert_eq!(mf, [0, 2, 3, 4, 5].map(FaceId));
    assert_eq!(multiface_block(&k, &s, FaceId(2), line, eps), BlockOrGenerate::Block);
    assert!(same_block(
        BlockOrGenerate::Block,
        oracle::multiface_block(&m, 2, oline(line), eps).unwrap()
    ));
    // Without the left square, edge (1, 4) is the sheet's border and it is hit: the
    // multiface opens there and generates.
    let (s, m) = scene(&p, &sheet[2..]);
    let got = multiface_block(&k, &s, FaceId(0), line, eps);
    assert_eq!(got, BlockOrGenerate::Generate);
    assert!(same_block(
        got,
        oracle::multiface_block(&m, 0, oline(line), eps).unwrap()
    ));
}

#[test]
fn standing_sliver_does_not_extend_its_multiface_across_silhouette_flat_edges() {
    // The sliver stands in the plane x = 1, containing the line's direction: every edge
    // of it is flat or silhouette-flat along the line, so the multiface is the sliver
    // alone, all its edges are hit, and it generates (the BlockerFan closes this case).
    let p = [
        v(0., 0., 0.),
        v(1., 0., 0.),
        v(1., 1., 0.),
        v(1., 0.5, 1e-9),
        v(0., 1., 0.),
    ];
    let (s, m) = scene(&p, &[&[1, 3, 2], &[0, 1, 2], &[0, 2, 4]]);
    let k = FilteredKernel::new();
    let line = Line::new(v(1.0, 0.5, 1.0), v(1.0, 0.5, -1.0));
    assert_eq!(face_hit(&k, &s, FaceId(0), line, 1e-6), FaceHit::Special);
    assert_eq!(multiface(&k, &s, FaceId(0), line, 1e-6), [FaceId(0)]);
    let got = multiface_block(&k, &s, FaceId(0), line, 1e-6);
    assert_eq!(got, BlockOrGenerate::Generate);
    assert!(same_block(
        got,
        oracle::multiface_block(&m, 0, oline(line), 1e-6).unwrap()
    ));
}
