//! Steps between neighbouring f64 values and the perturbation amounts of the
//! nearly-degenerate families. Every amount shrinks towards the exact degeneracy.

use proptest::prelude::*;
use proptest::sample::select;

/// The sign bit of an f64.
const SIGN_BIT: u64 = 1 << 63;
/// The ordered key of +∞ (the largest finite key is one less).
const INFINITY_KEY: i64 = 0x7FF0_0000_0000_0000;
/// Bits of the f64 exponent bias.
const EXPONENT_BIAS: i32 = 1023;
/// Number of explicit mantissa bits of an f64.
const MANTISSA_BITS: u32 = 52;

/// The largest perturbation, in ulps, of the nearly-degenerate families.
pub const MAX_ULPS: i64 = 64;

/// ε multiples of the grazing and offset families; the exact boundary `1.0` is first
/// so that shrinking reaches the case where the distance is exactly ε (§4.1, closed
/// test: a distance equal to ε is a hit).
pub const EPS_FACTORS: [f64; 6] = [1.0, 0.1, 0.5, 0.99, 1.01, 2.0];

/// Heights of sliver triangles in multiples of ε; the zero-area triangle is first
/// (§4.3, fig. 4.10).
pub const SLIVER_FACTORS: [f64; 6] = [0.0, 0.1, 0.5, 0.99, 1.01, 2.0];

/// Diameters of tiny triangles in multiples of ε, smallest (most degenerate) first
/// (§4.3, fig. 4.10); the last two are the contrasting "just above ε" sizes.
pub const TINY_FACTORS: [f64; 5] = [0.1, 0.5, 0.99, 1.01, 2.0];

/// Maps an f64 to an integer that orders like the value, with ±0 both at 0.
fn ordered_key(x: f64) -> i64 {
    let bits = x.to_bits();
    let magnitude = (bits & !SIGN_BIT) as i64;
    if bits & SIGN_BIT == 0 { magnitude } else { -magnitude }
}

/// The f64 of an ordered key (0 maps to +0).
fn from_key(key: i64) -> f64 {
    if key >= 0 {
        f64::from_bits(key as u64)
    } else {
        f64::from_bits(key.unsigned_abs() | SIGN_BIT)
    }
}

/// `x` moved by `n` representable values: towards +∞ for `n > 0` (next-up steps),
/// towards −∞ for `n < 0`. Zero is one value, so stepping −0 or +0 by ±1 gives the
/// smallest subnormal of that sign; `n = 0` returns `x` unchanged (bits included).
/// Saturates at ±∞; a NaN stays NaN.
pub fn ulps(x: f64, n: i64) -> f64 {
    if n == 0 || x.is_nan() {
        return x;
    }
    let key = ordered_key(x).saturating_add(n);
    from_key(key.clamp(-INFINITY_KEY, INFINITY_KEY))
}

/// The number of representable values from `a` up to `b` (negative when `b < a`),
/// so that `ulps(a, ulp_distance(a, b)) == b` (up to the sign of zero); `None` when
/// either is NaN or the count does not fit an i64.
pub fn ulp_distance(a: f64, b: f64) -> Option<i64> {
    if a.is_nan() || b.is_nan() {
        return None;
    }
    ordered_key(b).checked_sub(ordered_key(a))
}

/// Knuth's TwoSum: the rounded sum and its exact rounding error.
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    (s, err)
}

/// `a + b` when the sum is exactly representable, else `None`.
pub(crate) fn exact_add(a: f64, b: f64) -> Option<f64> {
    let (s, err) = two_sum(a, b);
    (s.is_finite() && err == 0.0).then_some(s)
}

/// `2^e` exactly, for `e` in the normal range (clamped to it otherwise).
pub(crate) fn pow2(e: i32) -> f64 {
    let e = e.clamp(1 - EXPONENT_BIAS, EXPONENT_BIAS);
    f64::from_bits(((e + EXPONENT_BIAS) as u64) << MANTISSA_BITS)
}

/// The odd integer `m` with `|x| = m · 2^lowest_bit_exp(x)`, for finite non-zero `x`.
pub(crate) fn odd_part(x: f64) -> Option<u64> {
    if x == 0.0 || !x.is_finite() {
        return None;
    }
    let bits = x.abs().to_bits();
    let mut mantissa = bits & ((1 << MANTISSA_BITS) - 1);
    if bits >> MANTISSA_BITS != 0 {
        mantissa |= 1 << MANTISSA_BITS;
    }
    Some(mantissa >> mantissa.trailing_zeros())
}

/// `floor(log2 |x|)` for a finite non-zero `x`; `None` otherwise.
pub(crate) fn floor_log2(x: f64) -> Option<i32> {
    if x == 0.0 || !x.is_finite() {
        return None;
    }
    let bits = x.abs().to_bits();
    let biased = (bits >> MANTISSA_BITS) as i32;
    if biased == 0 {
        let mantissa = bits & ((1 << MANTISSA_BITS) - 1);
        let top = 63 - mantissa.leading_zeros() as i32;
        return Some(top - (MANTISSA_BITS as i32) + 1 - EXPONENT_BIAS);
    }
    Some(biased - EXPONENT_BIAS)
}

/// The exponent of the lowest set bit of a finite non-zero `x` (x is an odd multiple
/// of `2^result`); `None` for zero and non-finite values.
pub(crate) fn lowest_bit_exp(x: f64) -> Option<i32> {
    let top = floor_log2(x)?;
    let bits = x.abs().to_bits();
    let biased = (bits >> MANTISSA_BITS) as i32;
    let mut mantissa = bits & ((1 << MANTISSA_BITS) - 1);
    if biased != 0 {
        mantissa |= 1 << MANTISSA_BITS;
    }
    let width = 64 - mantissa.leading_zeros() as i32;
    Some(top - width + 1 + mantissa.trailing_zeros() as i32)
}

/// A perturbation in ulps from `-MAX_ULPS..=MAX_ULPS`, shrinking to 0 (exact).
pub fn ulp_offset() -> impl Strategy<Value = i64> {
    -MAX_ULPS..=MAX_ULPS
}

/// An ε multiple from [`EPS_FACTORS`], shrinking to exactly 1.0.
pub fn eps_factor() -> impl Strategy<Value = f64> {
    select(EPS_FACTORS.to_vec())
}

/// A sliver height factor from [`SLIVER_FACTORS`], shrinking to 0 (zero area).
pub fn sliver_factor() -> impl Strategy<Value = f64> {
    select(SLIVER_FACTORS.to_vec())
}

/// A tiny-triangle size factor from [`TINY_FACTORS`], shrinking to the smallest.
pub fn tiny_factor() -> impl Strategy<Value = f64> {
    select(TINY_FACTORS.to_vec())
}

/// How far a constructed feature is moved off its exact degenerate position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Offset {
    /// Exactly on the degenerate position.
    Exact,
    /// Moved by this many ulps on one coordinate (0 is exact).
    Ulps(i64),
    /// Moved by this multiple of ε, orthogonally to the feature.
    Eps(f64),
}

impl Offset {
    /// True when the feature stays on its exact degenerate position.
    pub fn is_exact(&self) -> bool {
        matches!(self, Offset::Exact | Offset::Ulps(0) | Offset::Eps(0.0))
    }
}

/// An [`Offset`]: exact first, then a few ulps, then ε multiples; shrinks to `Exact`.
pub fn offset() -> impl Strategy<Value = Offset> {
    prop_oneof![
        Just(Offset::Exact),
        ulp_offset().prop_map(Offset::Ulps),
        eps_factor().prop_map(Offset::Eps),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bit_helpers() {
        assert_eq!(floor_log2(1.0), Some(0));
        assert_eq!(floor_log2(0.75), Some(-1));
        assert_eq!(floor_log2(f64::from_bits(1)), Some(-1074));
        assert_eq!(lowest_bit_exp(12.0), Some(2));
        assert_eq!(lowest_bit_exp(0.375), Some(-3));
        assert_eq!(lowest_bit_exp(f64::from_bits(1)), Some(-1074));
        assert_eq!(pow2(-3), 0.125);
        assert_eq!(exact_add(1.0, f64::EPSILON / 2.0), None);
        assert_eq!(exact_add(1.0, f64::EPSILON), Some(1.0 + f64::EPSILON));
    }
}
