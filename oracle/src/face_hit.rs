//! Definition 9: the face hit of fig. 4.6 (§4.2, "Face").

use rug::Rational;

use crate::crossing::crosses_polygon_exact;
use crate::distance::{point_line_dist2_exact, segment_line_dist2_exact};
use crate::error::OracleError;
use crate::exact_number::{P3, V3, eps_squared, points};
use crate::line::{ExactLine, Line};

/// The classification of a face by a line at ε (definition 9, fig. 4.4–4.6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FaceHit {
    /// No vertex, no edge and not the main frame is hit.
    No,
    /// The main frame is crossed, no vertex or edge is ε-hit.
    Full,
    /// Exactly one vertex `p_i` is ε-hit and no other edge.
    Vertex(usize),
    /// No vertex and exactly one edge `(p_i, p_{i+1})` is ε-hit.
    Edge(usize),
    /// Any other combination (fig. 4.5): handled by the multiface.
    Special,
}

/// Definition 9: the face hit of `poly = (p0, …, pn−1)` by ℓ at ε.
///
/// `V` is the set of ε-hit vertices, `E` the set of ε-hit edges
/// `(pi, pi+1)` with neither endpoint in `V`. `#V = #E = 0` gives `Full` when
/// ℓ crosses the main frame (definition 6), else `No`; one vertex alone gives
/// `Vertex(i)`, one edge alone `Edge(i)`, anything else `Special`.
/// Needs at least three points and ε finite ≥ 0.
pub fn face_hit(poly: &[P3], l: Line, eps: f64) -> Result<FaceHit, OracleError> {
    if poly.len() < 3 {
        return Err(OracleError::PolygonTooSmall { len: poly.len() });
    }
    let l = ExactLine::new(l)?;
    let eps2 = eps_squared(eps)?;
    let poly = points(poly)?;
    let refs: Vec<&V3> = poly.iter().collect();
    Ok(face_hit_exact(&refs, &l, &eps2))
}

/// Exact definition 9 on an exact cycle of points.
pub(crate) fn face_hit_exact(poly: &[&V3], l: &ExactLine, eps2: &Rational) -> FaceHit {
    let n = poly.len();
    let in_v: Vec<bool> = poly.iter().map(|p| point_line_dist2_exact(p, l) <= *eps2).collect();
    let hit_edges: Vec<usize> = (0..n)
        .filter(|&i| !in_v[i] && !in_v[(i + 1) % n])
        .filter(|&i| segment_line_dist2_exact(poly[i], poly[(i + 1) % n], l) <= *eps2)
        .collect();
    let hit_vertices: Vec<usize> = (0..n).filter(|&i| in_v[i]).collect();
    match (hit_vertices.as_slice(), hit_edges.as_slice()) {
        ([], []) if crosses_polygon_exact(l, poly) => FaceHit::Full,
        ([], []) => FaceHit::No,
        ([v], []) => FaceHit::Vertex(*v),
        ([], [e]) => FaceHit::Edge(*e),
        _ => FaceHit::Special,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TRI: [P3; 3] = [[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [0.0, 4.0, 0.0]];

    fn vertical(x: f64, y: f64) -> Line {
        Line::new([x, y, -1.0], [x, y, 1.0])
    }

    #[test]
    fn regular_hits() {
        assert_eq!(face_hit(&TRI, vertical(1.0, 1.0), 0.25), Ok(FaceHit::Full));
        assert_eq!(face_hit(&TRI, vertical(5.0, 5.0), 0.25), Ok(FaceHit::No));
        assert_eq!(face_hit(&TRI, vertical(4.0, 0.0), 0.0), Ok(FaceHit::Vertex(1)));
        assert_eq!(face_hit(&TRI, vertical(0.0, 4.0), 0.0), Ok(FaceHit::Vertex(2)));
        // ε/2 off the edge (p1, p2), outside the triangle.
        assert_eq!(face_hit(&TRI, vertical(2.25, 2.25), 0.5), Ok(FaceHit::Edge(1)));
        // ε/2 off the edge (p0, p1), inside the triangle.
        assert_eq!(face_hit(&TRI, vertical(2.0, 0.25), 0.5), Ok(FaceHit::Edge(0)));
        // Exactly at distance ε: closed test.
        assert_eq!(face_hit(&TRI, vertical(2.0, -0.5), 0.5), Ok(FaceHit::Edge(0)));
        assert_eq!(face_hit(&TRI, vertical(2.0, -0.5), 0.25), Ok(FaceHit::No));
    }

    #[test]
    fn line_along_an_edge_hits_its_two_vertices() {
        let along = Line::new([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
        assert_eq!(face_hit(&TRI, along, 0.0), Ok(FaceHit::Special));
    }

    #[test]
    fn special_hits() {
        // A sliver: all three vertices within ε.
        let sliver = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 0.001, 0.0]];
        let l = Line::new([0.5, 0.0, -1.0], [0.5, 0.0, 1.0]);
        assert_eq!(face_hit(&sliver, l, 0.75), Ok(FaceHit::Special));
        // Two edges hit near the vertex p0 without hitting it (non-planar double edge).
        assert_eq!(face_hit(&TRI, vertical(0.25, 0.25), 0.3), Ok(FaceHit::Special));
        assert_eq!(
            face_hit(&TRI[..2], vertical(0.0, 0.0), 0.0),
            Err(OracleError::PolygonTooSmall { len: 2 })
        );
    }
}
