//! Definition 10: the edge silhouette predicate of fig. 4.9 (§4.2, "Edge
//! Block / Generate").

use crate::error::OracleError;
use crate::exact_number::{P3, Sign, V3, cross, is_zero, point, points, sub};
use crate::line::{Dir, exact_dir};
use crate::orientation::{orient_dir_exact, orient3d_exact};

/// The class of an edge seen from a viewer (definition 10, fig. 4.9).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EdgeClass {
    /// Every face side is 0 (fig. 4.9b). Non-silhouette.
    Flat,
    /// Faces on both sides of the plane through the edge and the viewer
    /// (fig. 4.9f). Non-silhouette.
    Block,
    /// All sides equal and non-zero (fig. 4.9e).
    Silhouette,
    /// The non-zero sides are all equal and at least one side is 0
    /// (fig. 4.9c–d, silhouette with a planar face).
    SilhouetteFlat,
}

impl EdgeClass {
    /// `true` for `Silhouette` and `SilhouetteFlat`.
    pub const fn is_silhouette(self) -> bool {
        matches!(self, Self::Silhouette | Self::SilhouetteFlat)
    }
}

/// Where the edge is seen from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Viewer {
    /// Along a direction: `σ = orient_dir(a, b, c, r)`.
    Dir(Dir),
    /// From a point `L`: `σ = orient3d(a, b, c, L)`.
    Point(P3),
}

/// One face adjacent to the edge `(a, b)` of [`edge_silhouette`].
///
/// `cycle` is the face's full vertex cycle as points; `a_index` and
/// `b_index` are the positions of `a` and `b` in it. They must be
/// consecutive in the cycle (either order) and hold exactly `a` and `b`.
#[derive(Clone, Debug, PartialEq)]
pub struct AdjacentFace {
    /// The face's vertices in cycle order (at least three).
    pub cycle: Vec<P3>,
    /// Position of the edge endpoint `a` in `cycle`.
    pub a_index: usize,
    /// Position of the edge endpoint `b` in `cycle`.
    pub b_index: usize,
}

/// Definition 10: the class of edge `(a, b)` (smaller vertex id first) with
/// its adjacent faces, seen from `viewer`.
///
/// Each face's third point `cF` is the first vertex met going round the
/// cycle from the vertex following the edge with `(b − a) × (cF − a) ≠ 0`;
/// a face without one has σ = 0. Needs at least one face.
pub fn edge_silhouette(a: P3, b: P3, faces: &[AdjacentFace], viewer: Viewer) -> Result<EdgeClass, OracleError> {
    if faces.is_empty() {
        return Err(OracleError::NoAdjacentFaces);
    }
    let (ea, eb) = (point(a)?, point(b)?);
    let viewer = ExactViewer::new(viewer)?;
    let mut sigmas = Vec::with_capacity(faces.len());
    for (i, face) in faces.iter().enumerate() {
        let start = follower(face, a, b).ok_or(OracleError::InvalidAdjacentFace { face: i })?;
        let cycle = points(&face.cycle)?;
        let refs: Vec<&V3> = cycle.iter().collect();
        sigmas.push(face_side(&ea, &eb, &refs, start, &viewer));
    }
    Ok(classify(&sigmas))
}

/// The position following the edge in the face cycle, after checking the face.
fn follower(face: &AdjacentFace, a: P3, b: P3) -> Option<usize> {
    let n = face.cycle.len();
    let (ia, ib) = (face.a_index, face.b_index);
    if n < 3 || ia >= n || ib >= n || face.cycle[ia] != a || face.cycle[ib] != b {
        return None;
    }
    edge_follower(n, ia, ib)
}

/// For an edge at consecutive positions `ia`, `ib` of an `n`-cycle, the
/// position of the vertex that follows the edge; `None` if not consecutive.
pub(crate) fn edge_follower(n: usize, ia: usize, ib: usize) -> Option<usize> {
    if (ia + 1) % n == ib {
        Some((ib + 1) % n)
    } else if (ib + 1) % n == ia {
        Some((ia + 1) % n)
    } else {
        None
    }
}

/// An exact viewer.
pub(crate) enum ExactViewer {
    /// Along a direction.
    Dir(V3),
    /// From a point.
    Point(V3),
}

impl ExactViewer {
    fn new(v: Viewer) -> Result<Self, OracleError> {
        Ok(match v {
            Viewer::Dir(d) => Self::Dir(exact_dir(d)?),
            Viewer::Point(p) => Self::Point(point(p)?),
        })
    }
}

/// σF for one face: the side of its third point seen from the viewer.
pub(crate) fn face_side(a: &V3, b: &V3, cycle: &[&V3], start: usize, v: &ExactViewer) -> Sign {
    let ab = sub(b, a);
    let n = cycle.len();
    let third = (0..n)
        .map(|k| cycle[(start + k) % n])
        .find(|c| !is_zero(&cross(&ab, &sub(c, a))));
    match (third, v) {
        (None, _) => Sign::Zero,
        (Some(c), ExactViewer::Dir(r)) => orient_dir_exact(a, b, c, r),
        (Some(c), ExactViewer::Point(l)) => orient3d_exact(a, b, c, l),
    }
}

/// The class from the σ of every adjacent face (k ≥ 1).
pub(crate) fn classify(sigmas: &[Sign]) -> EdgeClass {
    let pos = sigmas.contains(&Sign::Positive);
    let neg = sigmas.contains(&Sign::Negative);
    let zero = sigmas.contains(&Sign::Zero);
    match (pos, neg, zero) {
        (false, false, _) => EdgeClass::Flat,
        (true, true, _) => EdgeClass::Block,
        (_, _, false) => EdgeClass::Silhouette,
        (_, _, true) => EdgeClass::SilhouetteFlat,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: P3 = [0.0, 0.0, 0.0];
    const B: P3 = [1.0, 0.0, 0.0];
    const UP: Viewer = Viewer::Dir(Dir::Vector([0.0, 0.0, 1.0]));

    fn face(cycle: &[P3], a_index: usize, b_index: usize) -> AdjacentFace {
        AdjacentFace {
            cycle: cycle.to_vec(),
            a_index,
            b_index,
        }
    }

    #[test]
    fn boundary_edge_of_a_single_triangle() {
        let f = face(&[A, B, [0.0, 1.0, 0.0]], 0, 1);
        assert_eq!(
            edge_silhouette(A, B, std::slice::from_ref(&f), UP),
            Ok(EdgeClass::Silhouette)
        );
        let side = Viewer::Dir(Dir::Vector([0.0, 1.0, 0.0]));
        assert_eq!(edge_silhouette(A, B, &[f], side), Ok(EdgeClass::Flat));
    }

    #[test]
    fn third_point_skips_collinear_vertices() {
        // The vertex after the edge is collinear with it; the next is not.
        let f = face(&[A, B, [2.0, 0.0, 0.0], [0.0, 1.0, 0.0]], 0, 1);
        assert_eq!(edge_silhouette(A, B, &[f], UP), Ok(EdgeClass::Silhouette));
        let all_collinear = face(&[A, B, [2.0, 0.0, 0.0]], 0, 1);
        assert_eq!(edge_silhouette(A, B, &[all_collinear], UP), Ok(EdgeClass::Flat));
    }

    #[test]
    fn classes_from_signs() {
        use Sign::*;
        assert_eq!(classify(&[Zero, Zero]), EdgeClass::Flat);
        assert_eq!(classify(&[Positive, Negative, Zero]), EdgeClass::Block);
        assert_eq!(classify(&[Negative, Negative]), EdgeClass::Silhouette);
        assert_eq!(classify(&[Positive, Zero]), EdgeClass::SilhouetteFlat);
    }

    #[test]
    fn invalid_faces_are_rejected() {
        let c = [A, B, [0.0, 1.0, 0.0]];
        assert_eq!(edge_silhouette(A, B, &[], UP), Err(OracleError::NoAdjacentFaces));
        let bad = [face(&c, 0, 1), face(&c, 0, 7)];
        assert_eq!(
            edge_silhouette(A, B, &bad, UP),
            Err(OracleError::InvalidAdjacentFace { face: 1 })
        );
        let swapped = [face(&c, 1, 0)];
        assert_eq!(
            edge_silhouette(A, B, &swapped, UP),
            Err(OracleError::InvalidAdjacentFace { face: 0 })
        );
        let far = [face(&[A, [0.0, 1.0, 0.0], B, [5.0, 5.0, 0.0]], 0, 2)];
        assert_eq!(
            edge_silhouette(A, B, &far, UP),
            Err(OracleError::InvalidAdjacentFace { face: 0 })
        );
    }
}
