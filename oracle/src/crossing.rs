//! Definitions 5 and 6: does the query line cross a triangle, a face's main frame.

use crate::error::OracleError;
use crate::exact_number::{P3, Sign, V3, point, points};
use crate::line::{ExactLine, Line};
use crate::orientation::side_exact;

/// Definition 5: ℓ meets the closed triangle `abc`.
///
/// With `s1 = side(ℓ, ab)`, `s2 = side(ℓ, bc)`, `s3 = side(ℓ, ca)`: true iff the
/// three signs are not all zero and do not contain both +1 and −1. A line in the
/// triangle's plane (all zero) counts as not crossing.
pub fn crosses_triangle(l: Line, a: P3, b: P3, c: P3) -> Result<bool, OracleError> {
    let l = ExactLine::new(l)?;
    let [a, b, c] = [point(a)?, point(b)?, point(c)?];
    Ok(crosses_triangle_exact(&l, &a, &b, &c))
}

/// Definition 6: ℓ crosses one of the fan triangles `(p0, pi, pi+1)`,
/// `1 ≤ i ≤ n − 2`, the main frame of the face (fig. 4.6).
///
/// A slice of fewer than three points has no fan triangle and gives `false`.
pub fn crosses_polygon(l: Line, poly: &[P3]) -> Result<bool, OracleError> {
    let l = ExactLine::new(l)?;
    let poly = points(poly)?;
    let refs: Vec<&V3> = poly.iter().collect();
    Ok(crosses_polygon_exact(&l, &refs))
}

/// Exact definition 5.
pub(crate) fn crosses_triangle_exact(l: &ExactLine, a: &V3, b: &V3, c: &V3) -> bool {
    let signs = [
        side_exact(&l.o, &l.t, a, b),
        side_exact(&l.o, &l.t, b, c),
        side_exact(&l.o, &l.t, c, a),
    ];
    let has = |s: Sign| signs.contains(&s);
    let all_zero = signs.iter().all(|&s| s == Sign::Zero);
    !(all_zero || (has(Sign::Positive) && has(Sign::Negative)))
}

/// Exact definition 6.
pub(crate) fn crosses_polygon_exact(l: &ExactLine, poly: &[&V3]) -> bool {
    let Some((p0, rest)) = poly.split_first() else {
        return false;
    };
    rest.windows(2).any(|w| crosses_triangle_exact(l, p0, w[0], w[1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: P3 = [0.0, 0.0, 0.0];
    const B: P3 = [4.0, 0.0, 0.0];
    const C: P3 = [0.0, 4.0, 0.0];

    fn vertical(x: f64, y: f64) -> Line {
        Line::new([x, y, -1.0], [x, y, 1.0])
    }

    #[test]
    fn triangle_interior_boundary_and_outside() {
        assert_eq!(crosses_triangle(vertical(1.0, 1.0), A, B, C), Ok(true));
        assert_eq!(crosses_triangle(vertical(1.0, 1.0), A, C, B), Ok(true));
        assert_eq!(crosses_triangle(vertical(2.0, 0.0), A, B, C), Ok(true)); // on edge
        assert_eq!(crosses_triangle(vertical(0.0, 0.0), A, B, C), Ok(true)); // at vertex
        assert_eq!(crosses_triangle(vertical(3.0, 3.0), A, B, C), Ok(false));
        assert_eq!(crosses_triangle(vertical(-1.0, 1.0), A, B, C), Ok(false));
    }

    #[test]
    fn line_in_the_plane_does_not_cross() {
        let in_plane = Line::new([-1.0, 1.0, 0.0], [5.0, 1.0, 0.0]);
        assert_eq!(crosses_triangle(in_plane, A, B, C), Ok(false));
    }

    #[test]
    fn polygon_fan() {
        let square = [A, B, [4.0, 4.0, 0.0], C];
        assert_eq!(crosses_polygon(vertical(3.0, 3.0), &square), Ok(true));
        assert_eq!(crosses_polygon(vertical(5.0, 3.0), &square), Ok(false));
        assert_eq!(crosses_polygon(vertical(1.0, 1.0), &square[..2]), Ok(false));
        assert_eq!(crosses_polygon(vertical(1.0, 1.0), &[]), Ok(false));
    }
}
