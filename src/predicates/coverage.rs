//! Angular coverage around a projected point (definition 11), the core of the vertex
//! block/generate predicate (fig. 4.7) and of the multiface predicate (fig. 4.13).
//!
//! Decided combinatorially from exact signs: the projected directions are sorted by
//! angle with `orient_dir` and `proj_dot`, the circle is cut into the elementary arcs
//! between consecutive distinct directions, and every arc must lie in some wedge.

use glam::DVec3;
use std::cmp::Ordering;

use crate::kernel::{Direction, Kernel, Sign};

/// Whether the wedges `(p, n)` around `center` cover every direction orthogonal to
/// `r` but finitely many (definition 11). A wedge whose projected triangle is flat
/// covers nothing.
#[must_use]
pub fn covers<K: Kernel + ?Sized>(k: &K, center: DVec3, wedges: &[(DVec3, DVec3)], r: Direction) -> bool {
    // Each non-flat wedge as (start, end), counter-clockwise from start to end.
    let sectors: Vec<(DVec3, DVec3)> = wedges
        .iter()
        .filter_map(|&(p, n)| match k.orient_dir(center, p, n, r) {
            Sign::Positive => Some((p, n)),
            Sign::Negative => Some((n, p)),
            Sign::Zero => None,
        })
        .collect();
    let Some(&(reference, _)) = sectors.first() else {
        return false;
    };
    let cmp = |x: &DVec3, y: &DVec3| angular_cmp(k, center, reference, *x, *y, r);
    let mut dirs: Vec<DVec3> = sectors.iter().flat_map(|&(s, e)| [s, e]).collect();
    dirs.sort_by(cmp);
    dirs.dedup_by(|x, y| cmp(x, y) == Ordering::Equal);
    let m = dirs.len();
    let index = |x: &DVec3| dirs.binary_search_by(|d| cmp(d, x)).unwrap_or(0);
    let mut covered = vec![false; m];
    for (s, e) in &sectors {
        let (mut i, j) = (index(s), index(e));
        while i != j {
            covered[i] = true;
            i = (i + 1) % m;
        }
    }
    covered.iter().all(|&c| c)
}

/// The half of the circle, counter-clockwise from `reference`, that `x` lies in:
/// 0 for angles in `[0, π)`, 1 for `[π, 2π)`.
fn half<K: Kernel + ?Sized>(k: &K, c: DVec3, reference: DVec3, x: DVec3, r: Direction) -> u8 {
    match k.orient_dir(c, reference, x, r) {
        Sign::Positive => 0,
        Sign::Negative => 1,
        Sign::Zero => u8::from(k.proj_dot(c, reference, x, r) == Sign::Negative),
    }
}

/// The counter-clockwise angular order of the projected directions `x − c`, `y − c`,
/// starting at `reference − c`.
fn angular_cmp<K: Kernel + ?Sized>(
    k: &K,
    c: DVec3,
    reference: DVec3,
    x: DVec3,
    y: DVec3,
    r: Direction,
) -> Ordering {
    let (hx, hy) = (half(k, c, reference, x, r), half(k, c, reference, y, r));
    hx.cmp(&hy).then_with(|| match k.orient_dir(c, x, y, r) {
        Sign::Positive => Ordering::Less,
        Sign::Negative => Ordering::Greater,
        Sign::Zero => Ordering::Equal,
    })
}
