//! Homogeneous ray parameters (report §7, "Basic Geometric Algorithms": the ray–sphere
//! and ray–cylinder intersections are computed "in homogeneous coordinates to avoid
//! divisions"). A parameter is a pair `num / den` with `den > 0`; two of them compare by
//! cross-multiplication, and the one division happens only when a caller needs the f64.

use glam::DVec3;

/// A ray parameter `λ = num / den` with `den > 0`, kept unevaluated (report §7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayParam {
    /// The numerator.
    pub num: f64,
    /// The denominator, `> 0`.
    pub den: f64,
}

impl RayParam {
    /// `num / den`, the sign moved to the numerator so that the denominator is positive.
    /// `den` must be non-zero.
    #[inline]
    #[must_use]
    pub fn new(num: f64, den: f64) -> RayParam {
        debug_assert!(den != 0.0, "a homogeneous parameter needs a non-zero denominator");
        if den < 0.0 {
            RayParam { num: -num, den: -den }
        } else {
            RayParam { num, den }
        }
    }

    /// The parameter as a float (the only division).
    #[inline]
    #[must_use]
    pub fn value(self) -> f64 {
        self.num / self.den
    }

    /// `self < other`, decided by cross-multiplication (no division).
    #[inline]
    #[must_use]
    pub fn lt(self, other: RayParam) -> bool {
        self.num * other.den < other.num * self.den
    }

    /// The smaller of the two (by [`RayParam::lt`]).
    #[inline]
    #[must_use]
    pub fn min(self, other: RayParam) -> RayParam {
        if other.lt(self) { other } else { self }
    }

    /// The larger of the two (by [`RayParam::lt`]).
    #[inline]
    #[must_use]
    pub fn max(self, other: RayParam) -> RayParam {
        if self.lt(other) { other } else { self }
    }

    /// The parameter for the direction `u · s` when `self` is the one for `u · scale · s`
    /// — an exact rescaling when `scale` is a power of two.
    #[inline]
    #[must_use]
    pub(crate) fn rescaled(self, scale: f64) -> RayParam {
        RayParam {
            num: self.num * scale,
            den: self.den,
        }
    }
}

/// A power of two `s` such that the largest component of `v · s` lies in `[1, 2)`; `1`
/// for a zero, subnormal or non-finite `v`. Multiplying by `s` is exact, so the
/// homogeneous formulas can work with a direction of unit size whatever the scale of the
/// input (no overflow of `|u|⁶ r²`, no underflow), and their parameters are rescaled
/// exactly by [`RayParam::rescaled`].
#[inline]
#[must_use]
pub(crate) fn unit_scale(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    let exp = ((m.to_bits() >> 52) & 0x7ff) as i64;
    if exp == 0 || exp == 0x7ff {
        return 1.0;
    }
    // 2^(1023 - exp) has the biased exponent 2046 - exp, in the normal range for exp in 1..2046.
    f64::from_bits(((2046 - exp) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_scale_is_a_power_of_two_normalising_the_largest_component() {
        for m in [1e-200, 3e-5, 0.75, 1.0, 7.0, 1e150] {
            let s = unit_scale(DVec3::new(m, -m / 3.0, 0.0));
            let x = m * s;
            assert!((1.0..2.0).contains(&x), "{m} → {x}");
            assert_eq!(s.to_bits() & ((1 << 52) - 1), 0);
        }
        assert_eq!(unit_scale(DVec3::ZERO), 1.0);
    }

    #[test]
    fn comparisons_cross_multiply() {
        let a = RayParam::new(1.0, 3.0);
        let b = RayParam::new(-1.0, -2.0);
        assert_eq!(b, RayParam { num: 1.0, den: 2.0 });
        assert!(a.lt(b) && !b.lt(a));
        assert_eq!(a.min(b), a);
        assert_eq!(a.max(b), b);
    }
}
