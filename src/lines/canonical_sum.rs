//! Sums of three products evaluated in an order fixed by their values, not by the
//! axes, so that the constructions using them commute exactly with axis permutations
//! (design.md "Metamorphic").
//!
//! f64 addition is not associative: `x·x′ + y·y′ + z·z′` summed in axis order rounds
//! differently once the axes are permuted, and a construction rounded differently
//! in an exactly symmetric frame can fall on the other side of an exact sign (the
//! SEE line of an edge and an edge ending within rounding of it, §3.2). Summing the
//! three products from the smallest magnitude up (ties by value) gives the same
//! f64 for any order of the axes; sign flips of both vectors leave each product
//! unchanged, and power-of-two scalings scale every partial sum exactly (barring
//! underflow and overflow).

use std::cmp::Ordering;

use glam::DVec3;

/// `a · b`, the three products summed from the smallest magnitude up (ties by value),
/// the same f64 for any permutation of the axes.
#[inline]
#[must_use]
pub fn dot_canonical(a: DVec3, b: DVec3) -> f64 {
    let mut t = (a * b).to_array();
    t.sort_unstable_by(|x, y| match x.abs().total_cmp(&y.abs()) {
        Ordering::Equal => x.total_cmp(y),
        o => o,
    });
    (t[0] + t[1]) + t[2]
}

/// `|a|` from [`dot_canonical`]: the same f64 for any permutation of the axes.
#[inline]
#[must_use]
pub fn length_canonical(a: DVec3) -> f64 {
    dot_canonical(a, a).sqrt()
}

/// `a / |a|` with [`length_canonical`] (so that it commutes exactly with axis
/// permutations), or `None` when `a` is zero or not finite.
#[inline]
#[must_use]
pub fn normalize_canonical(a: DVec3) -> Option<DVec3> {
    let rcp = 1.0 / length_canonical(a);
    (rcp.is_finite() && rcp > 0.0).then(|| a * rcp)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every permutation of the axes of `a` and `b`.
    fn permutations(a: DVec3, b: DVec3) -> Vec<(DVec3, DVec3)> {
        let p = |v: DVec3, q: [usize; 3]| DVec3::new(v[q[0]], v[q[1]], v[q[2]]);
        [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]]
            .into_iter()
            .map(|q| (p(a, q), p(b, q)))
            .collect()
    }

    /// Products whose axis-order sum rounds differently under a permutation: `1 + 2⁻⁵³`
    /// rounds to 1 while `2⁻⁵³ + 2⁻⁵³ + 1` is exact.
    #[test]
    fn the_canonical_dot_is_the_same_under_every_axis_permutation() {
        let (a, b) = (DVec3::new(1.0, 2f64.powi(-53), 2f64.powi(-53)), DVec3::ONE);
        let plain: Vec<f64> = permutations(a, b).iter().map(|(x, y)| x.dot(*y)).collect();
        assert!(plain.iter().any(|&d| d != plain[0]), "{plain:?}");
        for (x, y) in permutations(a, b) {
            assert_eq!(dot_canonical(x, y), 1.0 + 2f64.powi(-52));
        }
    }

    #[test]
    fn the_canonical_normal_is_none_for_zero_and_permutes_with_the_axes() {
        assert_eq!(normalize_canonical(DVec3::ZERO), None);
        assert_eq!(normalize_canonical(DVec3::new(f64::NAN, 0.0, 1.0)), None);
        let a = DVec3::new(-3.0, 0.1, 7.25);
        let n = normalize_canonical(a).expect("a unit vector");
        for (x, _) in permutations(a, a) {
            let m = normalize_canonical(x).expect("a unit vector");
            let mut sorted = [m.x, m.y, m.z];
            let mut want = [n.x, n.y, n.z];
            sorted.sort_by(f64::total_cmp);
            want.sort_by(f64::total_cmp);
            assert_eq!(sorted, want);
        }
    }
}
