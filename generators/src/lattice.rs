//! Integer lattice vectors: every exact construction is made of integers first and
//! only then converted to f64 by an exact power-of-two scaling.

use crate::types::P3;
use proptest::prelude::*;

/// An integer point or vector (its magnitude stays below 2^53, so it converts exactly).
pub(crate) type I3 = [i64; 3];

/// Integer vectors with integer length, `(v, |v|)`: the offset directions whose
/// length, hence the distance they measure, is exact. The axis vector is first.
pub(crate) const PYTHAGOREAN: [(I3, i64); 7] = [
    ([1, 0, 0], 1),
    ([3, 4, 0], 5),
    ([1, 2, 2], 3),
    ([2, 3, 6], 7),
    ([1, 4, 8], 9),
    ([4, 4, 7], 9),
    ([2, 6, 9], 11),
];

/// Fraction bits given to ε in lattice units, so that ε multiples such as 0.99 round to
/// integers with a relative error below 2^-10.
pub(crate) const EPS_FRACTION_BITS: u32 = 10;

pub(crate) fn add(a: I3, b: I3) -> I3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn sub(a: I3, b: I3) -> I3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn mul(a: I3, k: i64) -> I3 {
    [a[0] * k, a[1] * k, a[2] * k]
}

pub(crate) fn shl(a: I3, bits: u32) -> I3 {
    [a[0] << bits, a[1] << bits, a[2] << bits]
}

pub(crate) fn neg(a: I3) -> I3 {
    [-a[0], -a[1], -a[2]]
}

pub(crate) fn cross(u: I3, v: I3) -> I3 {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

pub(crate) fn is_zero(v: I3) -> bool {
    v == [0, 0, 0]
}

/// The f64 image of an integer point (exact below 2^53).
pub(crate) fn to_f64(v: I3) -> P3 {
    [v[0] as f64, v[1] as f64, v[2] as f64]
}

/// A non-zero vector orthogonal to `w`, built from `k` (`w × k`, or `w × axis` when
/// `k` is parallel to `w`).
pub(crate) fn orthogonal_to(w: I3, k: I3) -> I3 {
    let candidates = [k, [1, 0, 0], [0, 1, 0], [0, 0, 1]];
    candidates
        .iter()
        .map(|&c| cross(w, c))
        .find(|c| !is_zero(*c))
        .unwrap_or([0, 0, 1])
}

/// A lattice vector with components in `-max..=max` (may be zero).
pub(crate) fn lattice_point(max: i64) -> impl Strategy<Value = I3> {
    [-max..=max, -max..=max, -max..=max]
}

/// A non-zero lattice vector with components in `-max..=max` (zero maps to x̂).
pub(crate) fn lattice_vector(max: i64) -> impl Strategy<Value = I3> {
    lattice_point(max).prop_map(|v| if is_zero(v) { [1, 0, 0] } else { v })
}

/// An index into [`PYTHAGOREAN`], shrinking to the axis vector.
pub(crate) fn pythagorean_index() -> impl Strategy<Value = usize> {
    0..PYTHAGOREAN.len()
}
