//! Definition 10 on hand-made edges: a boundary edge, a roof, a
//! non-manifold edge and inconsistent windings (fig. 4.9).

use epsvis_oracle::{AdjacentFace, Dir, EdgeClass, OracleError, P3, Viewer, edge_silhouette};

// Roof: ridge A–B along y at height 1, eaves L (x < 0) and R (x > 0).
const A: P3 = [0.0, 0.0, 1.0];
const B: P3 = [0.0, 4.0, 1.0];
const L: P3 = [-2.0, 2.0, 0.0];
const R: P3 = [2.0, 2.0, 0.0];

fn along(v: P3) -> Viewer {
    Viewer::Dir(Dir::Vector(v))
}

fn face(cycle: &[P3], a_index: usize, b_index: usize) -> AdjacentFace {
    AdjacentFace {
        cycle: cycle.to_vec(),
        a_index,
        b_index,
    }
}

/// The roof with consistent winding (the ridge traversed both ways).
fn roof() -> [AdjacentFace; 2] {
    [face(&[A, B, L], 0, 1), face(&[B, A, R], 1, 0)]
}

/// The roof with inconsistent winding (the ridge traversed A→B twice).
fn roof_flipped() -> [AdjacentFace; 2] {
    [face(&[A, B, L], 0, 1), face(&[A, B, R], 0, 1)]
}

#[test]
fn boundary_edge_of_a_single_triangle_is_silhouette() {
    let t = [face(&[A, B, L], 0, 1)];
    assert_eq!(
        edge_silhouette(A, B, &t, along([0.0, 0.0, -1.0])),
        Ok(EdgeClass::Silhouette)
    );
    assert_eq!(
        edge_silhouette(A, B, &t, Viewer::Point([0.5, 2.0, 9.0])),
        Ok(EdgeClass::Silhouette)
    );
    // Seen within the triangle's plane.
    assert_eq!(edge_silhouette(A, B, &t, along([-2.0, 2.0, -1.0])), Ok(EdgeClass::Flat));
}

#[test]
fn roof_seen_from_above_blocks() {
    for faces in [roof(), roof_flipped()] {
        assert_eq!(
            edge_silhouette(A, B, &faces, along([0.0, 0.0, -1.0])),
            Ok(EdgeClass::Block)
        );
        assert_eq!(
            edge_silhouette(A, B, &faces, along([0.25, 0.5, -1.0])),
            Ok(EdgeClass::Block)
        );
        assert_eq!(
            edge_silhouette(A, B, &faces, Viewer::Point([0.5, 2.0, 9.0])),
            Ok(EdgeClass::Block)
        );
    }
}

#[test]
fn roof_seen_along_the_ridge_planes_is_silhouette() {
    for faces in [roof(), roof_flipped()] {
        // Horizontal, across the ridge: both faces below the viewing plane.
        assert_eq!(
            edge_silhouette(A, B, &faces, along([1.0, 0.0, 0.0])),
            Ok(EdgeClass::Silhouette)
        );
        // Within the plane of the left face.
        let in_left = along([-2.0, 2.0, -1.0]);
        assert_eq!(edge_silhouette(A, B, &faces, in_left), Ok(EdgeClass::SilhouetteFlat));
        // From a point in the plane of the right face.
        let in_right = Viewer::Point([4.0, 7.0, -1.0]);
        assert_eq!(edge_silhouette(A, B, &faces, in_right), Ok(EdgeClass::SilhouetteFlat));
        // Along the ridge itself: every side is 0.
        assert_eq!(
            edge_silhouette(A, B, &faces, along([0.0, 1.0, 0.0])),
            Ok(EdgeClass::Flat)
        );
    }
}

#[test]
fn non_manifold_edge_with_three_faces() {
    let (p, q): (P3, P3) = ([0.0; 3], [1.0, 0.0, 0.0]);
    let fin = |c: P3| face(&[p, q, c], 0, 1);
    let down = along([0.0, 0.0, 1.0]);
    let both = [fin([0.5, 1.0, 0.0]), fin([0.5, -1.0, 0.0]), fin([0.5, 0.0, 1.0])];
    assert_eq!(edge_silhouette(p, q, &both, down), Ok(EdgeClass::Block));
    let one_side = [fin([0.5, 1.0, 0.0]), fin([0.5, 1.0, 1.0]), fin([0.5, 2.0, -1.0])];
    assert_eq!(edge_silhouette(p, q, &one_side, down), Ok(EdgeClass::Silhouette));
    let with_flat = [fin([0.5, 1.0, 0.0]), fin([0.5, 0.0, 1.0]), fin([3.0, 2.0, 0.0])];
    assert_eq!(edge_silhouette(p, q, &with_flat, down), Ok(EdgeClass::SilhouetteFlat));
}

#[test]
fn rejected_inputs() {
    let bad = [face(&[A, B, L], 0, 1), face(&[B, A, R], 0, 1)]; // a_index holds B
    let err = edge_silhouette(A, B, &bad, along([0.0, 0.0, 1.0]));
    assert_eq!(err, Err(OracleError::InvalidAdjacentFace { face: 1 }));
    assert_eq!(
        edge_silhouette(A, B, &roof(), along([0.0; 3])),
        Err(OracleError::ZeroDirection)
    );
    let nan = Viewer::Point([f64::NAN, 0.0, 0.0]);
    assert_eq!(edge_silhouette(A, B, &roof(), nan), Err(OracleError::NonFinite));
}
