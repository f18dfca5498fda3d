//! Exact rational numbers and 3-vectors: the conversion boundary from f64.
//!
//! Every finite f64 is a dyadic rational; [`q`] converts it without rounding, so
//! every later operation (sums, products, comparisons) is exact.

use std::cmp::Ordering;

use rug::Rational;

use crate::error::OracleError;

/// A point given by three f64 coordinates.
pub type P3 = [f64; 3];

/// An exact 3-vector.
pub(crate) type V3 = [Rational; 3];

/// The sign of an exact quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sign {
    /// Strictly below zero.
    Negative,
    /// Exactly zero.
    Zero,
    /// Strictly above zero.
    Positive,
}

impl Sign {
    /// −1, 0 or +1.
    pub const fn as_i32(self) -> i32 {
        match self {
            Self::Negative => -1,
            Self::Zero => 0,
            Self::Positive => 1,
        }
    }

    /// The sign of an exact rational.
    pub(crate) fn of(x: &Rational) -> Self {
        match x.cmp0() {
            Ordering::Less => Self::Negative,
            Ordering::Equal => Self::Zero,
            Ordering::Greater => Self::Positive,
        }
    }
}

/// Converts a finite f64 exactly; NaN and ±∞ give [`OracleError::NonFinite`].
pub(crate) fn q(x: f64) -> Result<Rational, OracleError> {
    Rational::from_f64(x).ok_or(OracleError::NonFinite)
}

/// Converts a point exactly.
pub(crate) fn point(p: P3) -> Result<V3, OracleError> {
    Ok([q(p[0])?, q(p[1])?, q(p[2])?])
}

/// Converts a slice of points exactly.
pub(crate) fn points(ps: &[P3]) -> Result<Vec<V3>, OracleError> {
    ps.iter().map(|&p| point(p)).collect()
}

/// The exact ε², after checking that ε is finite and not negative.
pub(crate) fn eps_squared(eps: f64) -> Result<Rational, OracleError> {
    let e = q(eps)?;
    if e.is_negative() {
        return Err(OracleError::NegativeEpsilon);
    }
    Ok(Rational::from(&e * &e))
}

/// `a − b`.
pub(crate) fn sub(a: &V3, b: &V3) -> V3 {
    [
        Rational::from(&a[0] - &b[0]),
        Rational::from(&a[1] - &b[1]),
        Rational::from(&a[2] - &b[2]),
    ]
}

/// `a · b`.
pub(crate) fn dot(a: &V3, b: &V3) -> Rational {
    let mut s = Rational::from(&a[0] * &b[0]);
    s += Rational::from(&a[1] * &b[1]);
    s += Rational::from(&a[2] * &b[2]);
    s
}

/// `a × b`.
pub(crate) fn cross(a: &V3, b: &V3) -> V3 {
    [
        Rational::from(&a[1] * &b[2]) - Rational::from(&a[2] * &b[1]),
        Rational::from(&a[2] * &b[0]) - Rational::from(&a[0] * &b[2]),
        Rational::from(&a[0] * &b[1]) - Rational::from(&a[1] * &b[0]),
    ]
}

/// `det[x; y; z]` (rows) `= x · (y × z)`.
pub(crate) fn det3(x: &V3, y: &V3, z: &V3) -> Rational {
    dot(x, &cross(y, z))
}

/// Whether every component is exactly zero.
pub(crate) fn is_zero(a: &V3) -> bool {
    a.iter().all(Rational::is_zero)
}

/// The Newell normal `Σ pi × pi+1` of a polygon.
pub(crate) fn newell(pts: &[&V3]) -> V3 {
    let n = pts.len();
    let mut sum: V3 = Default::default();
    for i in 0..n {
        let c = cross(pts[i], pts[(i + 1) % n]);
        for k in 0..3 {
            sum[k] += &c[k];
        }
    }
    sum
}

/// The exact squared distance from `x` to the closed segment `[a, b]`.
pub(crate) fn point_segment_dist2(x: &V3, a: &V3, b: &V3) -> Rational {
    let d = sub(b, a);
    let dd = dot(&d, &d);
    let ax = sub(x, a);
    if dd.is_zero() {
        return dot(&ax, &ax);
    }
    let t = (dot(&ax, &d) / &dd).clamp(&Rational::from(0), &Rational::from(1));
    let r: V3 = [0, 1, 2].map(|k| Rational::from(&ax[k] - &Rational::from(&d[k] * &t)));
    dot(&r, &r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_is_exact_and_guards_non_finite() {
        let tiny = f64::from_bits(1); // the smallest subnormal, 2^-1074
        let r = q(tiny).expect("finite");
        assert_eq!(r, Rational::from((1, 1)) >> 1074u32);
        assert_eq!(q(0.1).expect("finite").to_f64(), 0.1);
        assert_eq!(q(f64::NAN), Err(OracleError::NonFinite));
        assert_eq!(q(f64::INFINITY), Err(OracleError::NonFinite));
        assert_eq!(eps_squared(-1.0), Err(OracleError::NegativeEpsilon));
    }

    #[test]
    fn vector_algebra() {
        let a = point([1.0, 2.0, 3.0]).expect("finite");
        let b = point([4.0, 5.0, 6.0]).expect("finite");
        assert_eq!(dot(&a, &b), 32);
        assert_eq!(
            cross(&a, &b),
            [Rational::from(-3), Rational::from(6), Rational::from(-3)]
        );
        assert_eq!(det3(&a, &b, &sub(&a, &b)), 0);
        assert!(is_zero(&sub(&a, &a)));
        assert_eq!(Sign::of(&Rational::from(-2)).as_i32(), -1);
    }
}
