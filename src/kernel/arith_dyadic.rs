//! Exact dyadic rationals: the engine's exact fallback.
//!
//! Every finite f64 is `m · 2^e` with integer `m`; sums, differences and products of
//! such numbers stay of that form, so any polynomial predicate of f64 inputs is
//! evaluated exactly with a big-integer mantissa and an integer exponent. This keeps
//! the engine free of GMP: only the predicates whose f64 filter cannot decide get here.

use num_bigint::BigInt;
use num_traits::Zero;
use std::ops::{Add, Mul, Sub};

use super::Sign;

/// An exact number `mantissa · 2^exponent`.
#[derive(Clone, Debug)]
pub struct Dyadic {
    mantissa: BigInt,
    exponent: i64,
}

impl Dyadic {
    /// The exact value of a finite f64. A non-finite input has no value and reads as
    /// zero: the scene rejects NaN and infinities at load time, so predicates never
    /// see them.
    #[must_use]
    pub fn from_f64(x: f64) -> Dyadic {
        if x == 0.0 || !x.is_finite() {
            return Dyadic {
                mantissa: BigInt::zero(),
                exponent: 0,
            };
        }
        let bits = x.to_bits();
        let biased = ((bits >> 52) & 0x7ff) as i64;
        let fraction = bits & ((1u64 << 52) - 1);
        let (m, e) = if biased == 0 {
            (fraction, -1074)
        } else {
            (fraction | (1u64 << 52), biased - 1075)
        };
        let m = BigInt::from(m);
        let mantissa = if x < 0.0 { -m } else { m };
        Dyadic { mantissa, exponent: e }
    }

    /// The sign of the exact value.
    #[must_use]
    pub fn sign(&self) -> Sign {
        match self.mantissa.sign() {
            num_bigint::Sign::Minus => Sign::Negative,
            num_bigint::Sign::NoSign => Sign::Zero,
            num_bigint::Sign::Plus => Sign::Positive,
        }
    }

    /// Both numbers written over the smaller exponent.
    fn aligned(self, other: Dyadic) -> (BigInt, BigInt, i64) {
        let e = self.exponent.min(other.exponent);
        let a = self.mantissa << ((self.exponent - e) as u64);
        let b = other.mantissa << ((other.exponent - e) as u64);
        (a, b, e)
    }
}

impl Add for Dyadic {
    type Output = Dyadic;
    fn add(self, rhs: Dyadic) -> Dyadic {
        let (a, b, exponent) = self.aligned(rhs);
        Dyadic {
            mantissa: a + b,
            exponent,
        }
    }
}

impl Sub for Dyadic {
    type Output = Dyadic;
    fn sub(self, rhs: Dyadic) -> Dyadic {
        let (a, b, exponent) = self.aligned(rhs);
        Dyadic {
            mantissa: a - b,
            exponent,
        }
    }
}

impl Mul for Dyadic {
    type Output = Dyadic;
    fn mul(self, rhs: Dyadic) -> Dyadic {
        Dyadic {
            mantissa: self.mantissa * rhs.mantissa,
            exponent: self.exponent + rhs.exponent,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(x: f64) -> Dyadic {
        Dyadic::from_f64(x)
    }

    #[test]
    fn cancellation_is_exact() {
        // (1 + 2^-52) - 1 - 2^-52 is exactly zero; in f64 the same holds, but
        // (2^60 + 1) is not representable: 2^60 + 1 - 2^60 = 1 only exactly.
        let big = d(2f64.powi(60));
        let one = d(1.0);
        assert_eq!((big.clone() + one - big).sign(), Sign::Positive);
        assert_eq!((d(0.1) * d(3.0) - d(0.3)).sign(), Sign::Positive); // 0.1*3 > 0.3 exactly
        assert_eq!((d(0.5) * d(0.5) - d(0.25)).sign(), Sign::Zero);
    }

    #[test]
    fn subnormals_and_signs() {
        let tiny = d(f64::from_bits(1));
        assert_eq!(tiny.sign(), Sign::Positive);
        assert_eq!((d(-0.0)).sign(), Sign::Zero);
        assert_eq!((tiny.clone() * tiny - d(0.0)).sign(), Sign::Positive);
        assert_eq!((d(-3.0) * d(2.0) + d(6.0)).sign(), Sign::Zero);
    }
}
