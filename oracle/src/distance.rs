//! Exact squared distances and the elementary ε-tests, definitions 7 and 8 (§4.2).
//!
//! Distances are compared squared, so every ε-test is exact and closed:
//! a distance equal to ε is a hit.

use rug::Rational;

use crate::error::OracleError;
use crate::exact_number::{P3, V3, cross, dot, eps_squared, point, q, sub};
use crate::line::{ExactLine, Line};

/// The exact squared distance from `p` to its orthogonal projection on ℓ:
/// `|(p − o) × r|² / |r|²`.
pub fn point_line_dist2(p: P3, l: Line) -> Result<Rational, OracleError> {
    Ok(point_line_dist2_exact(&point(p)?, &ExactLine::new(l)?))
}

/// The exact squared distance between the closed segment `[a, b]` and ℓ
/// (definition 8): the minimum over `x ∈ [a, b]` of `dist(x, ℓ)²`.
///
/// For `x = a + t(b − a)` the squared distance is `|w + t m|² / |r|²` with
/// `w = (a − o) × r`, `m = (b − a) × r`; its minimiser `t* = −(w·m)/(m·m)`
/// is clamped to `[0, 1]`. When `m = 0` (segment parallel to ℓ, or `a = b`)
/// the distance is constant.
pub fn segment_line_dist2(a: P3, b: P3, l: Line) -> Result<Rational, OracleError> {
    let l = ExactLine::new(l)?;
    Ok(segment_line_dist2_exact(&point(a)?, &point(b)?, &l))
}

/// Definition 7: `dist(p, ℓ) ≤ ε`, exactly. ε must be finite and ≥ 0.
pub fn vertex_hit(p: P3, l: Line, eps: f64) -> Result<bool, OracleError> {
    let eps2 = eps_squared(eps)?;
    Ok(point_line_dist2(p, l)? <= eps2)
}

/// Definition 8: `min over x ∈ [a, b] of dist(x, ℓ) ≤ ε`, exactly.
/// ε must be finite and ≥ 0.
pub fn edge_hit(a: P3, b: P3, l: Line, eps: f64) -> Result<bool, OracleError> {
    let eps2 = eps_squared(eps)?;
    Ok(segment_line_dist2(a, b, l)? <= eps2)
}

/// `sqrt(d2) / ε` rounded to f64, for reporting `η = |ratio − 1|`.
///
/// Requires ε finite and > 0; otherwise returns NaN. This is the only place
/// where the oracle produces a float, and no decision depends on it.
pub fn dist_ratio(d2: &Rational, eps: f64) -> f64 {
    let Ok(e) = q(eps) else { return f64::NAN };
    if !e.is_positive() {
        return f64::NAN;
    }
    let ratio2 = Rational::from(d2 / &Rational::from(&e * &e));
    ratio2.to_f64().sqrt()
}

/// Exactly `(ε(1 − η))² ≤ d2 ≤ (ε(1 + η))²`, the lower bound taken as 0 when
/// `ε(1 − η) < 0`. Non-finite ε or η give `false`.
pub fn within_band(d2: &Rational, eps: f64, eta: f64) -> bool {
    let (Ok(e), Ok(h)) = (q(eps), q(eta)) else {
        return false;
    };
    let lower = Rational::from(&e * &(Rational::from(1) - &h));
    let upper = Rational::from(&e * &(Rational::from(1) + &h));
    if upper.is_negative() {
        return false;
    }
    let low_ok = lower.is_negative() || Rational::from(&lower * &lower) <= *d2;
    low_ok && *d2 <= Rational::from(&upper * &upper)
}

/// Exact squared point–line distance.
pub(crate) fn point_line_dist2_exact(p: &V3, l: &ExactLine) -> Rational {
    let w = cross(&sub(p, &l.o), &l.r);
    dot(&w, &w) / dot(&l.r, &l.r)
}

/// Exact squared segment–line distance (see [`segment_line_dist2`]).
pub(crate) fn segment_line_dist2_exact(a: &V3, b: &V3, l: &ExactLine) -> Rational {
    let w = cross(&sub(a, &l.o), &l.r);
    let m = cross(&sub(b, a), &l.r);
    let mm = dot(&m, &m);
    let rr = dot(&l.r, &l.r);
    if mm.is_zero() {
        return dot(&w, &w) / rr;
    }
    let t = (-dot(&w, &m) / &mm).clamp(&Rational::from(0), &Rational::from(1));
    // |w + t m|² = w·w + 2t (w·m) + t² (m·m)
    let mut num = dot(&w, &w);
    num += Rational::from(&t * &dot(&w, &m)) * 2u32;
    num += Rational::from(&t * &t) * &mm;
    num / rr
}

#[cfg(test)]
mod tests {
    use super::*;

    fn z_axis() -> Line {
        Line::new([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])
    }

    #[test]
    fn point_distances() {
        assert_eq!(point_line_dist2([3.0, 4.0, 7.0], z_axis()), Ok(Rational::from(25)));
        let diag = Line::new([0.0, 0.0, 0.0], [1.0, 1.0, 1.0]);
        // (1,0,0) is at distance sqrt(2/3) from the main diagonal.
        assert_eq!(point_line_dist2([1.0, 0.0, 0.0], diag), Ok(Rational::from((2, 3))));
        assert_eq!(vertex_hit([3.0, 4.0, 0.0], z_axis(), 5.0), Ok(true));
        assert_eq!(vertex_hit([3.0, 4.0, 0.0], z_axis(), 4.999), Ok(false));
        assert_eq!(vertex_hit([0.0, 0.0, 9.0], z_axis(), 0.0), Ok(true));
        assert_eq!(vertex_hit([0.0; 3], z_axis(), f64::NAN), Err(OracleError::NonFinite));
    }

    #[test]
    fn segment_distances() {
        let l = z_axis();
        // Crossing segment at height 5, offset 2 in y: nearest point interior.
        let d = segment_line_dist2([-1.0, 2.0, 5.0], [1.0, 2.0, 5.0], l);
        assert_eq!(d, Ok(Rational::from(4)));
        // Segment whose supporting line passes at 2 but ends before: endpoint (1,2).
        let d = segment_line_dist2([1.0, 2.0, 5.0], [3.0, 2.0, -5.0], l);
        assert_eq!(d, Ok(Rational::from(5)));
        // Parallel segment and a point segment.
        assert_eq!(
            segment_line_dist2([1.0, 1.0, 0.0], [1.0, 1.0, 8.0], l),
            Ok(Rational::from(2))
        );
        assert_eq!(
            segment_line_dist2([0.0, 3.0, 1.0], [0.0, 3.0, 1.0], l),
            Ok(Rational::from(9))
        );
        // A segment through the line.
        assert_eq!(
            segment_line_dist2([-1.0, -1.0, 0.0], [1.0, 1.0, 3.0], l),
            Ok(Rational::from(0))
        );
        assert_eq!(edge_hit([-1.0, 2.0, 5.0], [1.0, 2.0, 5.0], l, 2.0), Ok(true));
        assert_eq!(edge_hit([1.0, 2.0, 5.0], [3.0, 2.0, -5.0], l, 2.0), Ok(false));
    }

    #[test]
    fn ratio_and_band() {
        let d2 = Rational::from(4);
        assert_eq!(dist_ratio(&d2, 2.0), 1.0);
        assert_eq!(dist_ratio(&d2, 1.0), 2.0);
        assert!(dist_ratio(&d2, 0.0).is_nan());
        assert!(within_band(&d2, 2.0, 0.0));
        assert!(!within_band(&d2, 1.9, 0.05));
        assert!(within_band(&d2, 1.9, 0.06));
        assert!(within_band(&d2, 2.1, 0.05));
        assert!(!within_band(&d2, 2.2, 0.05));
        assert!(within_band(&Rational::from(0), 1.0, 2.0));
    }
}
