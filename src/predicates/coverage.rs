//! Angular coverage around a projected point (definition 11), the core of the vertex
//! block/generate predicate (fig. 4.7), of the multiface predicate (fig. 4.13) and of
//! the BlockerFan's pie (fig. 5.5).
//!
//! Decided combinatorially from exact signs: the projected directions are sorted by
//! angle with `orient_dirs` and `proj_dot_dirs`, the circle is cut into the elementary
//! arcs between consecutive distinct directions, and every arc must lie in a sector.

use glam::DVec3;
use std::cmp::Ordering;
use std::f64::consts::TAU;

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
    if k.exact_signs() && surely_open(sectors, r) {
        return false;
    }
    cover_by_signs(k, first.from, sectors, r)
}

/// Definition 11 decided from the signs alone: the directions sorted by angle from
/// `reference`, and every elementary arc between consecutive ones in a sector.
fn cover_by_signs<K: Kernel + ?Sized>(k: &K, reference: Direction, sectors: &[Sector], r: Direction) -> bool {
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

/// The error bound of an f64 angle of a projected direction `d`, in units of
/// `f64::EPSILON · |d| / |d projected|`: the rounding of `d` itself (one ulp per
/// coordinate), of the two dot products with the basis (three ulps each) and of the
/// basis (a few ulps off orthogonal to `r`) stay below 16 such units; 64 is a margin.
const ANGLE_ERROR_UNITS: f64 = 64.0;

/// An absolute error added to every angle bound (radians): the rounding of `atan2`
/// and of the interval arithmetic on angles below 2π (a few ulps of 2π, 1e-15).
const ANGLE_ERROR_FLOOR: f64 = 1e-12;

/// Angle bounds above this (radians) give up the filter: the direction is too close
/// to `r` for its f64 angle to mean anything.
const ANGLE_ERROR_GIVE_UP: f64 = 1e-3;

/// A certified f64 filter for [`sectors_cover`]: `true` when the sectors certainly
/// leave an open arc of directions uncovered (each sector's f64 angles, widened by
/// their error bounds, still leave a gap), so they do not cover; `false` when unsure.
/// Coverage depends only on the cyclic order of the directions, which any fixed
/// near-isometric projection preserves, so only each direction's own error counts.
fn surely_open(sectors: &[Sector], r: Direction) -> bool {
    let Some(angle) = AngleFrame::new(r) else {
        return false;
    };
    let mut arcs: Vec<(f64, f64)> = Vec::with_capacity(2 * sectors.len());
    for s in sectors {
        let (Some((tf, ef)), Some((tt, et))) = (angle.of(s.from), angle.of(s.to)) else {
            return false;
        };
        let opening = (tt - tf).rem_euclid(TAU);
        let slack = ef + et;
        if opening <= slack || opening + slack >= TAU {
            return false; // the two ends are too close to tell the way round
        }
        let start = (tf - ef).rem_euclid(TAU);
        let end = start + opening + slack;
        if end > TAU {
            arcs.push((start, TAU));
            arcs.push((0.0, end - TAU));
        } else {
            arcs.push((start, end));
        }
    }
    arcs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut reached = 0.0_f64;
    for (start, end) in arcs {
        if start > reached {
            return true;
        }
        reached = reached.max(end);
    }
    reached < TAU
}

/// An orthonormal frame of the plane orthogonal to `r`, counter-clockwise seen along
/// `r` (positive `orient_dirs`), in f64.
struct AngleFrame {
    u: DVec3,
    v: DVec3,
}

impl AngleFrame {
    fn new(r: Direction) -> Option<AngleFrame> {
        let r = r.plain().try_normalize()?;
        let u = r.any_orthonormal_vector();
        Some(AngleFrame { u, v: r.cross(u) })
    }

    /// The f64 angle of `d` in the frame and its error bound, if meaningful.
    fn of(&self, d: Direction) -> Option<(f64, f64)> {
        let d = d.plain();
        let (x, y) = (d.dot(self.u), d.dot(self.v));
        let projected = x.hypot(y);
        let err = ANGLE_ERROR_UNITS * f64::EPSILON * d.length() / projected + ANGLE_ERROR_FLOOR;
        (projected > 0.0 && err.is_finite() && err < ANGLE_ERROR_GIVE_UP).then(|| (y.atan2(x), err))
    }
}

/// The half of the circle, counter-clockwise from `reference`, that `x` lies in:
/// 0 for angles in `[0, π)`, 1 for `[π, 2π)`.
fn half<K: Kernel + ?Sized>(k: &K, reference: Direction, x: Direction, r: Direction) -> u8 {
    if x == reference {
        return 0;
    }
    if reversed(x, reference) {
        // `b − a` against `a − b`: exactly opposite (neither projects to zero), no
        // predicate needed (an edge's half-turns, the edge between two hit vertices).
        return 1;
    }
    match k.orient_dirs(reference, x, r) {
        Sign::Positive => 0,
        Sign::Negative => 1,
        Sign::Zero => u8::from(k.proj_dot_dirs(reference, x, r) == Sign::Negative),
    }
}

/// Whether `x` is `y` with its two points swapped: the exactly opposite direction.
fn reversed(x: Direction, y: Direction) -> bool {
    matches!((x, y), (Direction::Points(a, b), Direction::Points(c, d)) if a == d && b == c)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::ray_sets::SplitMix64;
    use crate::kernel::FilteredKernel;

    /// A point of the cube `[-1, 1]³`.
    fn point(rng: &mut SplitMix64) -> DVec3 {
        rng.in_box(DVec3::NEG_ONE, DVec3::ONE)
    }

    /// Fans of wedges around a centre: closed fans (consecutive wedges sharing their
    /// boundary points, which cover), fans with one wedge left out or nudged, and
    /// random wedges. Whenever the f64 filter says "open", the signs agree.
    #[test]
    fn the_filter_never_contradicts_the_signs() {
        let k = FilteredKernel::new();
        let mut rng = SplitMix64(7);
        let (mut open, mut cases) = (0, 0);
        for case in 0..3000 {
            let c = point(&mut rng);
            let r = Direction::Points(c - point(&mut rng) * 3.0, c);
            let n = 3 + case % 7;
            let ring: Vec<DVec3> = (0..n).map(|_| point(&mut rng)).collect();
            let mut wedges: Vec<(DVec3, DVec3)> = match case % 3 {
                0 => (0..n).map(|i| (ring[i], ring[(i + 1) % n])).collect(),
                1 => (1..n).map(|i| (ring[i], ring[(i + 1) % n])).collect(),
                _ => (0..n).map(|i| (ring[i], point(&mut rng))).collect(),
            };
            if case % 5 == 0 {
                // A ring point nudged by an ulp: nearly touching, not sharing.
                wedges[0].1 = DVec3::new(
                    f64::from_bits(wedges[0].1.x.to_bits() + 1),
                    wedges[0].1.y,
                    wedges[0].1.z,
                );
            }
            let sectors: Vec<Sector> = wedges
                .iter()
                .filter_map(|&(p, q)| Sector::of_wedge(&k, c, p, q, r))
                .collect();
            let Some(first) = sectors.first() else { continue };
            cases += 1;
            if surely_open(&sectors, r) {
                open += 1;
                assert!(!cover_by_signs(&k, first.from, &sectors, r), "case {case}");
            }
        }
        assert!(open > cases / 4 && open < cases, "{open} of {cases}");
    }
}
