//! Running-error f64 arithmetic: the filter in front of the exact fallback.
//!
//! A [`Bounded`] carries the rounded value `v` and a bound `e` on its distance to the
//! exact value of the same expression (Higham, *Accuracy and Stability of Numerical
//! Algorithms*, §3.3, running error analysis). With round-to-nearest and `U = 2^-53`:
//!
//! - inputs are exact: `e = 0`;
//! - `x ± y`: the exact sum is within `ex + ey` of `vx ± vy`, whose rounding adds at
//!   most `U·|fl(vx ± vy)|`;
//! - `x · y`: `|xy − vx·vy| ≤ |vx|·ey + |vy|·ex + ex·ey`, and rounding adds at most
//!   `U·|fl(vx·vy)|`;
//! - every operation adds [`SUBNORMAL_SLACK`] for the absolute error of a result in
//!   the subnormal range, where the relative bound does not hold;
//! - each bound update is itself computed with at most 6 roundings, each shrinking it
//!   by at most a factor `1 − U`; multiplying by [`BOUND_INFLATION`] `= 1 + 2^-49`
//!   (one more rounding) keeps it an upper bound.
//!
//! The sign of the exact value is certain when `|v| > e`; otherwise the predicate asks
//! the exact kernel ([`super::arith_dyadic::Dyadic`]). A non-finite value or bound is
//! never certain.

use std::ops::{Add, Mul, Sub};

use super::Sign;

/// Unit roundoff of f64 with round-to-nearest.
pub const U: f64 = 1.0 / 9_007_199_254_740_992.0; // 2^-53

/// Factor applied to every updated bound to absorb the rounding of the bound itself
/// (see the module documentation).
pub const BOUND_INFLATION: f64 = 1.0 + 4.0 * 4.0 * U; // 1 + 2^-49

/// Absolute error allowance per operation for results in the subnormal range
/// (their rounding error is at most 2^-1075; 2^-1070 over-covers it).
pub const SUBNORMAL_SLACK: f64 = f64::from_bits(1 << 4); // 2^-1070

/// An f64 value with a proven bound on its error.
#[derive(Clone, Copy, Debug)]
pub struct Bounded {
    /// The computed value.
    pub v: f64,
    /// An upper bound on `|exact − v|`.
    pub e: f64,
}

impl Bounded {
    /// An exact input.
    #[inline]
    #[must_use]
    pub fn exact(v: f64) -> Bounded {
        Bounded { v, e: 0.0 }
    }

    /// The certain sign, or `None` when the bound does not exclude zero.
    #[inline]
    #[must_use]
    pub fn certain_sign(self) -> Option<Sign> {
        if !(self.v.is_finite() && self.e.is_finite()) {
            return None;
        }
        if self.v > self.e {
            Some(Sign::Positive)
        } else if -self.v > self.e {
            Some(Sign::Negative)
        } else if self.v == 0.0 && self.e == 0.0 {
            Some(Sign::Zero)
        } else {
            None
        }
    }
}

#[inline]
fn bound(sum: f64, v: f64) -> f64 {
    (sum + U * v.abs() + SUBNORMAL_SLACK) * BOUND_INFLATION
}

impl Add for Bounded {
    type Output = Bounded;
    #[inline]
    fn add(self, rhs: Bounded) -> Bounded {
        let v = self.v + rhs.v;
        Bounded {
            v,
            e: bound(self.e + rhs.e, v),
        }
    }
}

impl Sub for Bounded {
    type Output = Bounded;
    #[inline]
    fn sub(self, rhs: Bounded) -> Bounded {
        let v = self.v - rhs.v;
        Bounded {
            v,
            e: bound(self.e + rhs.e, v),
        }
    }
}

impl Mul for Bounded {
    type Output = Bounded;
    #[inline]
    fn mul(self, rhs: Bounded) -> Bounded {
        let v = self.v * rhs.v;
        let prop = self.v.abs() * rhs.e + rhs.v.abs() * self.e + self.e * rhs.e;
        Bounded { v, e: bound(prop, v) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_zero_is_certain_only_when_error_free() {
        let a = Bounded::exact(0.5);
        assert_eq!((a * a - Bounded::exact(0.25)).certain_sign(), None);
        assert_eq!(Bounded::exact(0.0).certain_sign(), Some(Sign::Zero));
    }

    #[test]
    fn a_large_margin_is_certain() {
        let x = Bounded::exact(3.0) * Bounded::exact(7.0) - Bounded::exact(20.0);
        assert_eq!(x.certain_sign(), Some(Sign::Positive));
    }

    #[test]
    fn non_finite_is_never_certain() {
        let x = Bounded::exact(1e300) * Bounded::exact(1e300);
        assert_eq!(x.certain_sign(), None);
    }
}
