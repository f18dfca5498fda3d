//! Angular coverage around a projected point (definition 11), the core of the vertex
//! block/generate predicate (fig. 4.7), of the multiface predicate (fig. 4.13) and of
//! the BlockerFan's pie (fig. 5.5).
//!
//! Decided combinatorially from exact signs: the projected directions are sorted by
//! angle with `orient_dirs` and `proj_dot_dirs`, the circle is cut into the elementary
//! arcs between consecutive distinct directions, and every arc must lie in a sector.

use glam::DVec3;
use std::cmp::Ordering;

use crate::kernel::{Direction, Kernel, Sign};

/// An angular sector of the plane orthogonal to the ray: the directions met going
/// counter-clockwise (positive `orient_dirs` seen along the ray) from `from` to `to`,
/// both excluded. Any opening in (0, 2π) is allowed; `from` and `to` must not project
/// to zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sector {
    /// The first boundary direction.
    pub from: Direction,
    /// The last boundary direction.
    pub to: Direction,
}

impl Sector {
    /// The sector of the projected triangle `(c, p, n)`, if it is not flat (smaller
    /// than π, between `p − c` and `n − c`).
    #[must_use]
    pub fn of_wedge<K: Kernel + ?Sized>(k: &K, c: DVec3, p: DVec3, n: DVec3, r: Direction) -> Option<Sector> {
        let (dp, dn) = (Direction::Points(c, p), Direction::Points(c, n));
        match k.orient_dir(c, p, n, r) {
            Sign::Positive => Some(Sector { from: dp, to: dn }),
            Sign::Negative => Some(Sector { from: dn, to: dp }),
            Sign::Zero => None,
        }
    }
}

/// Whether the wedges `(p, n)` around `center` cover every direction orthogonal to
/// `r` but finitely many (definition 11). A wedge whose projected triangle is flat
/// covers nothing.
#[must_use]
pub fn covers<K: Kernel + ?Sized>(k: &K, center: DVec3, wedges: &[(DVec3, DVec3)], r: Direction) -> bool {
    let sectors: Vec<Sector> = wedges
        .iter()
        .filter_map(|&(p, n)| Sector::of_wedge(k, center, p, n, r))
        .collect();
    sectors_cover(k, &sectors, r)
}

/// Whether the sectors cover every direction orthogonal to `r` but finitely many.
#[must_use]
pub fn sectors_cover<K: Kernel + ?Sized>(k: &K, sectors: &[Sector], r: Direction) -> bool {
    let Some(first) = sectors.first() else {
        return false;
    };
    let reference = first.from;
    let cmp = |x: &Direction, y: &Direction| angular_cmp(k, reference, *x, *y, r);
    let mut dirs: Vec<Direction> = sectors.iter().flat_map(|s| [s.from, s.to]).collect();
    dirs.sort_by(cmp);
    dirs.dedup_by(|x, y| cmp(x, y) == Ordering::Equal);
    let m = dirs.len();
    let index = |x: &Direction| dirs.binary_search_by(|d| cmp(d, x)).unwrap_or(0);
    let mut covered = vec![false; m];
    for s in sectors {
        let (mut i, j) = (index(&s.from), index(&s.to));
        // A sector from a direction to itself would be the full turn less one
        // direction; sectors are built with distinct ends, so it does not occur.
        loop {
            covered[i] = true;
            i = (i + 1) % m;
            if i == j {
                break;
            }
        }
    }
    covered.iter().all(|&c| c)
}

/// The half of the circle, counter-clockwise from `reference`, that `x` lies in:
/// 0 for angles in `[0, π)`, 1 for `[π, 2π)`.
fn half<K: Kernel + ?Sized>(k: &K, reference: Direction, x: Direction, r: Direction) -> u8 {
    if x == reference {
        return 0;
    }
    match k.orient_dirs(reference, x, r) {
        Sign::Positive => 0,
        Sign::Negative => 1,
        Sign::Zero => u8::from(k.proj_dot_dirs(reference, x, r) == Sign::Negative),
    }
}

/// The counter-clockwise angular order of projected directions, from `reference`.
fn angular_cmp<K: Kernel + ?Sized>(k: &K, reference: Direction, x: Direction, y: Direction, r: Direction) -> Ordering {
    if x == y {
        // The same two points: exactly the same direction, no predicate needed (wedges
        // of adjacent faces share their boundary directions).
        return Ordering::Equal;
    }
    let (hx, hy) = (half(k, reference, x, r), half(k, reference, y, r));
    hx.cmp(&hy).then_with(|| match k.orient_dirs(x, y, r) {
        Sign::Positive => Ordering::Less,
        Sign::Negative => Ordering::Greater,
        Sign::Zero => Ordering::Equal,
    })
}
