//! Exact numbers of a real quadratic field: `a + b√d` with `a, b, d`
//! rational and `d ≥ 0` (§3.2: the E4 transversals live in `Q(√Δ)`).
//!
//! `d` need not be square-free, nor even a non-square: every decision is
//! made by exact sign rules that hold for any `d ≥ 0`. Two numbers can be
//! combined only when they share `d`; a number whose `b` (or `d`) is zero is
//! rational and combines with any `d`.

use std::cmp::Ordering;
use std::ops::{Add, Mul, Neg, Sub};

use rug::{Integer, Rational};

use crate::exact_number::Sign;

/// The exact real number `a + b√d` (`d ≥ 0`).
///
/// Equality and order are by value ([`QSqrt::partial_cmp`] is `None` only
/// for two irrational parts with different `d`). The arithmetic operators
/// panic on such a mismatch, which the oracle never produces.
#[derive(Clone, Debug)]
pub struct QSqrt {
    a: Rational,
    b: Rational,
    d: Rational,
}

impl QSqrt {
    /// `a + b√d`, or `None` when `d < 0`.
    pub fn new(a: Rational, b: Rational, d: Rational) -> Option<Self> {
        (!d.is_negative()).then_some(Self { a, b, d })
    }

    /// The rational `a` (as `a + 0√0`).
    pub fn rational(a: Rational) -> Self {
        Self {
            a,
            b: Rational::new(),
            d: Rational::new(),
        }
    }

    /// The rational part `a`.
    pub fn a(&self) -> &Rational {
        &self.a
    }

    /// The coefficient `b` of `√d`.
    pub fn b(&self) -> &Rational {
        &self.b
    }

    /// The radicand `d ≥ 0`.
    pub fn d(&self) -> &Rational {
        &self.d
    }

    /// Whether the value is syntactically rational (`b = 0` or `d = 0`).
    /// A perfect-square `d` with `b ≠ 0` is not reported as rational.
    pub fn is_rational(&self) -> bool {
        self.b.is_zero() || self.d.is_zero()
    }

    /// The value when [`QSqrt::is_rational`].
    pub fn to_rational(&self) -> Option<Rational> {
        self.is_rational().then(|| self.a.clone())
    }

    /// The exact sign of `a + b√d`.
    ///
    /// When `a` and `b√d` have opposite signs, `|a|` and `|b|√d` are compared
    /// through `a²` and `b²d`; equality gives `Zero`.
    pub fn sign(&self) -> Sign {
        let sa = Sign::of(&self.a);
        let sb = if self.d.is_zero() {
            Sign::Zero
        } else {
            Sign::of(&self.b)
        };
        match (sa, sb) {
            (s, Sign::Zero) | (Sign::Zero, s) => s,
            (s, t) if s == t => s,
            _ => {
                let a2 = Rational::from(self.a.square_ref());
                let b2d = Rational::from(self.b.square_ref()) * &self.d;
                match a2.cmp(&b2d) {
                    Ordering::Greater => sa,
                    Ordering::Less => sb,
                    Ordering::Equal => Sign::Zero,
                }
            }
        }
    }

    /// Whether the value is exactly zero.
    pub fn is_zero(&self) -> bool {
        self.sign() == Sign::Zero
    }

    /// The exact comparison of two numbers sharing `d` (or rational).
    pub fn cmp_value(&self, other: &Self) -> Option<Ordering> {
        self.compatible(other).then(|| match (self - other).sign() {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        })
    }

    /// `self · r` for a rational `r`.
    pub fn scale(&self, r: &Rational) -> Self {
        Self {
            a: Rational::from(&self.a * r),
            b: Rational::from(&self.b * r),
            d: self.d.clone(),
        }
    }

    /// The conjugate `a − b√d`.
    pub fn conjugate(&self) -> Self {
        Self {
            a: self.a.clone(),
            b: Rational::from(-&self.b),
            d: self.d.clone(),
        }
    }

    /// The norm `a² − b²d = (a + b√d)(a − b√d)`.
    pub fn norm(&self) -> Rational {
        let b2d = Rational::from(self.b.square_ref()) * &self.d;
        Rational::from(self.a.square_ref()) - b2d
    }

    /// `self / other`, when `other` has a non-zero norm (always the case for a
    /// non-zero `other` when `d` is not a perfect square).
    pub fn checked_div(&self, other: &Self) -> Option<Self> {
        let n = other.norm();
        if n.is_zero() || !self.compatible(other) {
            return None;
        }
        Some((self * &other.conjugate()).scale(&n.recip()))
    }

    /// A nearest-ish f64: relative error a few ulps, also when `a` and `b√d`
    /// nearly cancel (the conjugate form `(a² − b²d)/(a − b√d)` is used then).
    pub fn to_f64(&self) -> f64 {
        if self.d.is_zero() || self.b.is_zero() {
            return self.a.to_f64();
        }
        let root = sqrt_approx(&self.d);
        let bs = Rational::from(&self.b * &root);
        if self.a.is_zero() || self.a.is_negative() == self.b.is_negative() {
            return (bs + &self.a).to_f64();
        }
        let den = Rational::from(&self.a - &bs);
        (self.norm() / den).to_f64()
    }

    /// Whether the two numbers may be combined (same `d`, or one rational).
    fn compatible(&self, other: &Self) -> bool {
        self.is_rational() || other.is_rational() || self.d == other.d
    }

    /// The `d` of a combination of `self` and `other`.
    fn joint_d(&self, other: &Self) -> Rational {
        assert!(self.compatible(other), "QSqrt: different radicands");
        if self.is_rational() {
            other.d.clone()
        } else {
            self.d.clone()
        }
    }
}

/// `√x` for `x ≥ 0` to about 64 significant bits, as a rational.
fn sqrt_approx(x: &Rational) -> Rational {
    // √(n/m) = √(n m) / m, evaluated as ⌊√(n m 4^k)⌋ / (m 2^k).
    let nm = Integer::from(x.numer() * x.denom());
    let k = 64u32.saturating_sub(nm.significant_bits() / 2) + 1;
    let root = (nm << (2 * k)).sqrt();
    Rational::from((root, Integer::from(x.denom() << k)))
}

impl PartialEq for QSqrt {
    fn eq(&self, other: &Self) -> bool {
        self.cmp_value(other) == Some(Ordering::Equal)
    }
}

impl PartialOrd for QSqrt {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        self.cmp_value(other)
    }
}

impl From<Rational> for QSqrt {
    fn from(a: Rational) -> Self {
        Self::rational(a)
    }
}

impl Add for &QSqrt {
    type Output = QSqrt;
    fn add(self, rhs: &QSqrt) -> QSqrt {
        let d = self.joint_d(rhs);
        QSqrt {
            a: Rational::from(&self.a + &rhs.a),
            b: Rational::from(&self.b + &rhs.b),
            d,
        }
    }
}

impl Sub for &QSqrt {
    type Output = QSqrt;
    fn sub(self, rhs: &QSqrt) -> QSqrt {
        let d = self.joint_d(rhs);
        QSqrt {
            a: Rational::from(&self.a - &rhs.a),
            b: Rational::from(&self.b - &rhs.b),
            d,
        }
    }
}

impl Mul for &QSqrt {
    type Output = QSqrt;
    fn mul(self, rhs: &QSqrt) -> QSqrt {
        let d = self.joint_d(rhs);
        if self.b.is_zero() && rhs.b.is_zero() {
            let a = Rational::from(&self.a * &rhs.a);
            return QSqrt {
                a,
                b: Rational::new(),
                d,
            };
        }
        // (a1 + b1√d)(a2 + b2√d) = a1a2 + b1b2 d + (a1b2 + a2b1)√d
        let bb = Rational::from(&self.b * &rhs.b) * &d;
        let a = Rational::from(&self.a * &rhs.a) + bb;
        let b = Rational::from(&self.a * &rhs.b) + Rational::from(&rhs.a * &self.b);
        QSqrt { a, b, d }
    }
}

impl Neg for &QSqrt {
    type Output = QSqrt;
    fn neg(self) -> QSqrt {
        QSqrt {
            a: Rational::from(-&self.a),
            b: Rational::from(-&self.b),
            d: self.d.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn qs(a: i64, b: i64, d: i64) -> QSqrt {
        QSqrt::new(a.into(), b.into(), d.into()).expect("d >= 0")
    }

    /// The sign of `a + b√d` by f64 for the non-tied cases of the table.
    fn float_sign(a: i64, b: i64, d: i64) -> i32 {
        let x = a as f64 + b as f64 * (d as f64).sqrt();
        if x > 0.0 { 1 } else { -1 }
    }

    #[test]
    fn sign_table_with_perfect_squares_and_ties() {
        for d in 0..=16i64 {
            for a in -6..=6i64 {
                for b in -6..=6i64 {
                    let s = qs(a, b, d).sign().as_i32();
                    // a + b√d = 0 exactly iff a² = b²d with opposite signs (or both 0).
                    let tie = a * a == b * b * d && (a == 0 || b == 0 || (a > 0) != (b > 0));
                    let zero = a == 0 && (b == 0 || d == 0);
                    if tie || zero {
                        assert_eq!(s, 0, "{a} + {b}√{d}");
                    } else {
                        assert_eq!(s, float_sign(a, b, d), "{a} + {b}√{d}");
                    }
                }
            }
        }
    }

    #[test]
    fn exact_cancellation_and_opposite_signs() {
        assert_eq!(qs(-3, 1, 9).sign(), Sign::Zero);
        assert_eq!(qs(3, -1, 9).sign(), Sign::Zero);
        assert_eq!(qs(6, -3, 4).sign(), Sign::Zero);
        assert_eq!(qs(3, -1, 8).sign(), Sign::Positive); // 3 > √8
        assert_eq!(qs(-3, 1, 10).sign(), Sign::Positive); // √10 > 3
        assert_eq!(qs(-3, 1, 8).sign(), Sign::Negative);
        assert_eq!(qs(0, -1, 2).sign(), Sign::Negative);
        assert_eq!(qs(0, 5, 0).sign(), Sign::Zero); // d = 0
        assert_eq!(qs(-1, 5, 0).sign(), Sign::Negative);
        // Large near-tie: 1e9+1 vs √(1e18 + 2e9) = 1e9+1 − tiny.
        let big = QSqrt::new(
            Rational::from(1_000_000_001i64),
            Rational::from(-1),
            Rational::from(1_000_000_002_000_000_000i64),
        )
        .expect("d >= 0");
        assert_eq!(big.sign(), Sign::Positive);
        assert!(QSqrt::new(1.into(), 1.into(), (-1).into()).is_none());
    }

    #[test]
    fn rational_and_fractional_radicands() {
        // (1/2)√(1/4) = 1/4 exactly.
        let x = QSqrt::new(Rational::from((-1, 4)), Rational::from((1, 2)), Rational::from((1, 4))).expect("d >= 0");
        assert_eq!(x.sign(), Sign::Zero);
        let y = QSqrt::new(Rational::from((1, 3)), Rational::from((-1, 2)), Rational::from((4, 9))).expect("d >= 0"); // 1/3 − (1/2)(2/3) = 0
        assert_eq!(y.sign(), Sign::Zero);
        assert_eq!(y.to_f64(), 0.0);
    }

    #[test]
    fn arithmetic_is_exact() {
        let x = qs(1, 2, 3); // 1 + 2√3
        let y = qs(-4, 1, 3); // −4 + √3
        assert_eq!(&x + &y, qs(-3, 3, 3));
        assert_eq!(&x - &y, qs(5, 1, 3));
        // (1 + 2√3)(−4 + √3) = −4 + 6 + (1 − 8)√3 = 2 − 7√3
        assert_eq!(&x * &y, qs(2, -7, 3));
        assert_eq!(-&x, qs(-1, -2, 3));
        assert_eq!(x.norm(), Rational::from(-11));
        assert_eq!((&x * &x.conjugate()).to_rational(), Some(Rational::from(-11)));
        let q = x.checked_div(&y).expect("non-zero norm");
        assert_eq!(&q * &y, x);
        assert!(qs(2, 1, 4).checked_div(&qs(2, -1, 4)).is_none()); // norm 0, d square
        // A rational mixes with any d; order by value.
        let r = QSqrt::rational(Rational::from(3));
        assert_eq!((&r * &x).d(), &Rational::from(3));
        assert!(qs(0, 1, 3) < qs(2, 0, 3));
        assert!(qs(0, 1, 5) > qs(2, 0, 7));
        assert_eq!(qs(0, 1, 2).partial_cmp(&qs(0, 1, 3)), None);
        assert_eq!(qs(2, 0, 0), qs(0, 1, 4)); // equal values, different forms
    }

    #[test]
    fn float_conversion_survives_cancellation() {
        // 1e8 − √(1e16 − 1) ≈ 5e−9, computed without cancellation.
        let x = QSqrt::new(
            Rational::from(100_000_000i64),
            Rational::from(-1),
            Rational::from(10_000_000_000_000_000i64 - 1),
        )
        .expect("d >= 0");
        let f = x.to_f64();
        assert!((f / 5e-9 - 1.0).abs() < 1e-15, "{f}");
        assert!((qs(1, 1, 2).to_f64() - (1.0 + 2f64.sqrt())).abs() < 1e-15);
        assert_eq!(qs(-3, 1, 9).to_f64(), 0.0);
    }
}
