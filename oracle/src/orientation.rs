//! The exact signs of definitions 1–4 (definitions.md; appendix A for 4).

use rug::Rational;

use crate::error::OracleError;
use crate::exact_number::{P3, Sign, V3, cross, det3, dot, point, sub};
use crate::line::{Dir, ExactLine, Line, exact_dir};

/// Definition 1: `sign det[b − a; c − a; d − a]` (rows).
///
/// Positive when `d` lies on the side of the normal `(b − a) × (c − a)`.
pub fn orient3d(a: P3, b: P3, c: P3, d: P3) -> Result<Sign, OracleError> {
    let [a, b, c, d] = [point(a)?, point(b)?, point(c)?, point(d)?];
    Ok(orient3d_exact(&a, &b, &c, &d))
}

/// Definition 2: `sign det[b − a; c − a; r]`, the orientation of triangle `abc`
/// seen along `r` (its projection on a plane orthogonal to `r`).
pub fn orient_dir(a: P3, b: P3, c: P3, r: Dir) -> Result<Sign, OracleError> {
    let [a, b, c] = [point(a)?, point(b)?, point(c)?];
    Ok(orient_dir_exact(&a, &b, &c, &exact_dir(r)?))
}

/// Definition 3: `sign(((b − a)·(c − a))(r·r) − ((b − a)·r)((c − a)·r))`, the
/// sign of the dot product of `b − a` and `c − a` projected on the plane
/// orthogonal to `r`.
pub fn proj_dot(a: P3, b: P3, c: P3, r: Dir) -> Result<Sign, OracleError> {
    let [a, b, c] = [point(a)?, point(b)?, point(c)?];
    let r = exact_dir(r)?;
    let (u, w) = (sub(&b, &a), sub(&c, &a));
    let lhs = Rational::from(&dot(&u, &w) * &dot(&r, &r));
    let rhs = Rational::from(&dot(&u, &r) * &dot(&w, &r));
    Ok(Sign::of(&(lhs - rhs)))
}

/// Definition 2 for directions given independently: `sign det[x; y; r]`, the
/// orientation of the pair `(x, y)` seen along `r`.
pub fn orient_dirs(x: Dir, y: Dir, r: Dir) -> Result<Sign, OracleError> {
    let (x, y, r) = (exact_dir(x)?, exact_dir(y)?, exact_dir(r)?);
    Ok(Sign::of(&det3(&x, &y, &r)))
}

/// Definition 3 for directions given independently: the sign of
/// `(x·y)(r·r) − (x·r)(y·r)`.
pub fn proj_dot_dirs(x: Dir, y: Dir, r: Dir) -> Result<Sign, OracleError> {
    let (x, y, r) = (exact_dir(x)?, exact_dir(y)?, exact_dir(r)?);
    let lhs = Rational::from(&dot(&x, &y) * &dot(&r, &r));
    let rhs = Rational::from(&dot(&x, &r) * &dot(&y, &r));
    Ok(Sign::of(&(lhs - rhs)))
}

/// Definition 4 (appendix A): the sign of the Plücker side operator
/// `u1·v2 + u2·v1` of `l1 = (p, q)` and `l2 = (r, s)`, with `u = q − p`,
/// `v = p × q`. Both lines must be non-degenerate.
pub fn side(l1: Line, l2: Line) -> Result<Sign, OracleError> {
    let (l1, l2) = (ExactLine::new(l1)?, ExactLine::new(l2)?);
    Ok(side_exact(&l1.o, &l1.t, &l2.o, &l2.t))
}

/// Exact definition 1.
pub(crate) fn orient3d_exact(a: &V3, b: &V3, c: &V3, d: &V3) -> Sign {
    Sign::of(&det3(&sub(b, a), &sub(c, a), &sub(d, a)))
}

/// Exact definition 2.
pub(crate) fn orient_dir_exact(a: &V3, b: &V3, c: &V3, r: &V3) -> Sign {
    Sign::of(&det3(&sub(b, a), &sub(c, a), r))
}

/// Exact definition 4 for the lines through `(p, q)` and `(r, s)`; any points
/// are accepted (a degenerate pair has `u = v = 0`, hence sign zero).
pub(crate) fn side_exact(p: &V3, q: &V3, r: &V3, s: &V3) -> Sign {
    let (u1, v1) = (sub(q, p), cross(p, q));
    let (u2, v2) = (sub(s, r), cross(r, s));
    Sign::of(&(dot(&u1, &v2) + dot(&u2, &v1)))
}

#[cfg(test)]
mod tests {
    use super::*;

    const O: P3 = [0.0, 0.0, 0.0];
    const X: P3 = [1.0, 0.0, 0.0];
    const Y: P3 = [0.0, 1.0, 0.0];
    const Z: P3 = [0.0, 0.0, 1.0];

    #[test]
    fn unit_tetrahedron_orientation() {
        assert_eq!(orient3d(O, X, Y, Z), Ok(Sign::Positive));
        assert_eq!(orient3d(O, Y, X, Z), Ok(Sign::Negative));
        assert_eq!(orient3d(O, X, Y, [3.0, -7.0, 0.0]), Ok(Sign::Zero));
        assert_eq!(orient3d(O, X, Y, [f64::NAN, 0.0, 0.0]), Err(OracleError::NonFinite));
    }

    #[test]
    fn orientation_along_a_direction() {
        assert_eq!(orient_dir(O, X, Y, Dir::Vector(Z)), Ok(Sign::Positive));
        assert_eq!(orient_dir(O, X, Y, Dir::Points(Z, O)), Ok(Sign::Negative));
        assert_eq!(orient_dir(O, X, Z, Dir::Vector(X)), Ok(Sign::Zero));
        assert_eq!(orient_dir(O, X, Y, Dir::Points(X, X)), Err(OracleError::ZeroDirection));
        assert_eq!(orient_dir(O, X, Y, Dir::Vector(O)), Err(OracleError::ZeroDirection));
    }

    #[test]
    fn projected_dot_product() {
        // X and X + Z are at 45° in space but parallel once projected along Z.
        assert_eq!(proj_dot(O, X, [1.0, 0.0, 1.0], Dir::Vector(Z)), Ok(Sign::Positive));
        // X and Y + X seen along (1, 1, 0): projections are opposite-ish.
        assert_eq!(proj_dot(O, X, Y, Dir::Vector([1.0, 1.0, 0.0])), Ok(Sign::Negative));
        // Orthogonal in space, one of them along r: projects to zero.
        assert_eq!(proj_dot(O, X, Z, Dir::Vector(Z)), Ok(Sign::Zero));
        assert_eq!(proj_dot(O, X, Y, Dir::Vector(Z)), Ok(Sign::Zero));
    }

    #[test]
    fn side_of_skew_and_meeting_lines() {
        let l1 = Line::new(O, X);
        assert_eq!(side(l1, Line::new(Y, [0.0, 1.0, 1.0])), Ok(Sign::Positive));
        assert_eq!(side(l1, Line::new([0.0, 1.0, 1.0], Y)), Ok(Sign::Negative));
        assert_eq!(side(l1, Line::new(Y, Z)), Ok(Sign::Positive));
        assert_eq!(side(l1, Line::new(O, Y)), Ok(Sign::Zero)); // meeting
        assert_eq!(side(l1, Line::new(Y, [5.0, 1.0, 0.0])), Ok(Sign::Zero)); // parallel
        assert_eq!(side(l1, Line::new(Y, Y)), Err(OracleError::DegenerateLine));
    }
}
