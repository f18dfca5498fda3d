//! Definition 11: angular coverage around a centre, seen along a direction
//! (§4.2, "Vertex Block / Generate", fig. 4.7).
//!
//! The decision is made in an exact 2D frame of the plane orthogonal to `r`,
//! by angular sorting, not by 3D determinants.

use std::cmp::Ordering;

use rug::Rational;

use crate::error::OracleError;
use crate::exact_number::{P3, Sign, V3, cross, det3, dot, point, sub};
use crate::line::{Dir, exact_dir};

/// Definition 11: do the wedges `(p_i, n_i)` around `center` cover every
/// direction of the plane orthogonal to `r` except finitely many?
///
/// Each wedge is the projected triangle `(center, p_i, n_i)`. A wedge with
/// `orient_dir(center, p_i, n_i, r) = 0` covers nothing; any other covers the
/// open sector, smaller than π, between the projections of `p_i − center`
/// and `n_i − center`. No wedge at all covers nothing.
pub fn covers(center: P3, wedges: &[(P3, P3)], r: Dir) -> Result<bool, OracleError> {
    let c = point(center)?;
    let r = exact_dir(r)?;
    let exact: Vec<(V3, V3)> = wedges
        .iter()
        .map(|&(p, n)| Ok((point(p)?, point(n)?)))
        .collect::<Result<_, OracleError>>()?;
    let refs: Vec<(&V3, &V3)> = exact.iter().map(|(p, n)| (p, n)).collect();
    Ok(covers_exact(&c, &refs, &r))
}

/// A vector of the plane, in the frame `(e1, e2)`.
#[derive(Clone, Debug, PartialEq)]
struct P2 {
    x: Rational,
    y: Rational,
}

impl P2 {
    fn cross(&self, o: &P2) -> Rational {
        Rational::from(&self.x * &o.y) - Rational::from(&self.y * &o.x)
    }

    fn dot(&self, o: &P2) -> Rational {
        Rational::from(&self.x * &o.x) + Rational::from(&self.y * &o.y)
    }

    fn is_zero(&self) -> bool {
        self.x.is_zero() && self.y.is_zero()
    }

    fn plus(&self, o: &P2) -> P2 {
        P2 {
            x: Rational::from(&self.x + &o.x),
            y: Rational::from(&self.y + &o.y),
        }
    }

    fn neg(&self) -> P2 {
        P2 {
            x: Rational::from(-&self.x),
            y: Rational::from(-&self.y),
        }
    }

    /// The vector turned by +π/2.
    fn perp(&self) -> P2 {
        P2 {
            x: Rational::from(-&self.y),
            y: self.x.clone(),
        }
    }

    /// 0 for angles in `[0, π)`, 1 for `[π, 2π)`.
    fn half(&self) -> u8 {
        let upper = self.y.is_positive() || (self.y.is_zero() && self.x.is_positive());
        if upper { 0 } else { 1 }
    }
}

/// Counter-clockwise angular order from the positive x axis.
fn angle_cmp(a: &P2, b: &P2) -> Ordering {
    a.half().cmp(&b.half()).then_with(|| a.cross(b).cmp0().reverse())
}

/// An exact orthogonal frame `(e1, e2)` of the plane orthogonal to `r ≠ 0`,
/// with `(e1, e2, r)` right-handed: `e1 = r × axis_k` for the axis `k` with
/// the smallest `|r_k|`, `e2 = r × e1`. Then `(e1 × e2)·r = |e1|²|r|² > 0`,
/// so a positive 2D cross product is a positive `orient_dir` along `r`.
struct Frame {
    e1: V3,
    e2: V3,
}

impl Frame {
    fn new(r: &V3) -> Self {
        let k = (0..3)
            .min_by(|&i, &j| r[i].clone().abs().cmp(&r[j].clone().abs()))
            .unwrap_or(0);
        let mut axis: V3 = Default::default();
        axis[k] = Rational::from(1);
        let e1 = cross(r, &axis);
        let e2 = cross(r, &e1);
        Self { e1, e2 }
    }

    fn project(&self, v: &V3) -> P2 {
        P2 {
            x: dot(v, &self.e1),
            y: dot(v, &self.e2),
        }
    }
}

/// An open angular sector of the plane orthogonal to a direction `r`: the
/// directions met turning counter-clockwise (seen along `r`) from the
/// projection of `from` to that of `to`, both excluded. Any opening in
/// `(0, 2π)` is allowed, e.g. the half-turn of an edge (definition 15); a
/// sector whose bounds project to zero or to one same direction is empty.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct DirSector {
    pub(crate) from: V3,
    pub(crate) to: V3,
}

impl DirSector {
    /// The sector of the wedge `(c, p, n)` of definition 11 along `r`, or
    /// `None` when `orient_dir(c, p, n, r) = 0`.
    pub(crate) fn of_wedge(c: &V3, p: &V3, n: &V3, r: &V3) -> Option<Self> {
        let (u, w) = (sub(p, c), sub(n, c));
        match Sign::of(&det3(&u, &w, r)) {
            Sign::Positive => Some(Self { from: u, to: w }),
            Sign::Negative => Some(Self { from: w, to: u }),
            Sign::Zero => None,
        }
    }

    /// The half-turn counter-clockwise from `u` to `−u`.
    pub(crate) fn half_turn(u: V3) -> Self {
        let to = [Rational::from(-&u[0]), Rational::from(-&u[1]), Rational::from(-&u[2])];
        Self { from: u, to }
    }
}

/// An open sector of the exact 2D frame turning counter-clockwise from
/// `start` to `end` (distinct non-zero directions), of angle in `(0, 2π)`.
struct Sector {
    start: P2,
    end: P2,
}

impl Sector {
    /// The sector from `start` to `end`, or `None` when it is empty.
    fn new(start: P2, end: P2) -> Option<Self> {
        let same = start.cross(&end).is_zero() && start.dot(&end).is_positive();
        (!start.is_zero() && !end.is_zero() && !same).then_some(Self { start, end })
    }

    fn contains(&self, m: &P2) -> bool {
        match self.start.cross(&self.end).cmp0() {
            Ordering::Greater => self.start.cross(m).is_positive() && m.cross(&self.end).is_positive(),
            // Reflex: the complement of the closed convex arc from `end` to `start`.
            Ordering::Less => !(self.end.cross(m).cmp0().is_ge() && m.cross(&self.start).cmp0().is_ge()),
            Ordering::Equal => self.start.cross(m).is_positive(),
        }
    }
}

/// Exact definition 11.
pub(crate) fn covers_exact(c: &V3, wedges: &[(&V3, &V3)], r: &V3) -> bool {
    let sectors: Vec<DirSector> = wedges
        .iter()
        .filter_map(|(p, n)| DirSector::of_wedge(c, p, n, r))
        .collect();
    sectors_cover(&sectors, r)
}

/// Definition 11 for sectors between arbitrary directions: do they cover
/// every direction of the plane orthogonal to `r ≠ 0` except finitely many?
pub(crate) fn sectors_cover(sectors: &[DirSector], r: &V3) -> bool {
    let frame = Frame::new(r);
    let sectors: Vec<Sector> = sectors
        .iter()
        .filter_map(|s| Sector::new(frame.project(&s.from), frame.project(&s.to)))
        .collect();
    let mut dirs: Vec<P2> = sectors.iter().flat_map(|s| [s.start.clone(), s.end.clone()]).collect();
    dirs.sort_by(angle_cmp);
    dirs.dedup_by(|a, b| angle_cmp(a, b) == Ordering::Equal);
    if dirs.len() < 2 {
        return false;
    }
    (0..dirs.len()).all(|i| {
        let m = inside_arc(&dirs[i], &dirs[(i + 1) % dirs.len()]);
        sectors.iter().any(|s| s.contains(&m))
    })
}

/// A direction strictly inside the open arc turning counter-clockwise from
/// `u` to `v` (two distinct directions).
fn inside_arc(u: &P2, v: &P2) -> P2 {
    match u.cross(v).cmp0() {
        Ordering::Greater => u.plus(v),
        Ordering::Less => u.plus(v).neg(),
        Ordering::Equal => u.perp(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orientation::orient_dir_exact;

    #[test]
    fn frame_matches_orient_dir() {
        let dirs = [
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -3.0],
            [1.0, -2.0, 0.5],
            [-5.0, 0.25, 7.0],
            [0.0, 1.0, 0.0],
        ];
        let pts = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, -0.7, 2.0], [-1.0, 0.5, 0.0]];
        let o = point([0.0; 3]).expect("finite");
        for d in dirs {
            let r = point(d).expect("finite");
            let f = Frame::new(&r);
            for a in &pts {
                for b in &pts {
                    let (a, b) = (point(*a).expect("finite"), point(*b).expect("finite"));
                    let s2 = Sign::of(&f.project(&a).cross(&f.project(&b)));
                    assert_eq!(s2, orient_dir_exact(&o, &a, &b, &r));
                }
            }
        }
    }

    #[test]
    fn sectors_of_any_opening() {
        let sector = |from: V3, to: V3| DirSector { from, to };
        // The second pass is the first turned by π about the x axis.
        for up in [1.0, -1.0] {
            let v = |x: f64, y: f64| point([x, up * y, 0.0]).expect("finite");
            let r = point([0.0, 0.0, up]).expect("finite");
            let half = |x: f64, y: f64| DirSector::half_turn(v(x, y));
            assert!(sectors_cover(&[half(1.0, 0.0), half(-1.0, 0.0)], &r));
            assert!(!sectors_cover(&[half(1.0, 0.0), half(1.0, 0.0)], &r));
            // Three quarters, then the missing quarter or only half of it.
            let reflex = sector(v(1.0, 0.0), v(0.0, -1.0));
            let quarter = sector(v(0.0, -1.0), v(1.0, 0.0));
            let eighth = sector(v(1.0, -1.0), v(1.0, 0.0));
            assert!(sectors_cover(&[reflex.clone(), quarter.clone()], &r));
            assert!(!sectors_cover(&[reflex.clone(), eighth], &r));
            assert!(!sectors_cover(&[reflex, half(0.0, 1.0)], &r));
            // Empty sectors: one direction twice, or a bound along r.
            let full = sector(v(1.0, 0.0), v(2.0, 0.0));
            let along = sector(point([0.0, 0.0, 3.0]).expect("finite"), v(1.0, 0.0));
            assert!(!sectors_cover(&[full, along, quarter], &r));
        }
    }

    #[test]
    fn arcs_and_sorting() {
        let p = |x: i32, y: i32| P2 {
            x: Rational::from(x),
            y: Rational::from(y),
        };
        let mut v = vec![p(0, -1), p(1, 0), p(-1, 0), p(0, 1), p(2, 0), p(1, 1)];
        v.sort_by(angle_cmp);
        v.dedup_by(|a, b| angle_cmp(a, b) == Ordering::Equal);
        assert_eq!(v, vec![p(1, 0), p(1, 1), p(0, 1), p(-1, 0), p(0, -1)]);
        assert_eq!(inside_arc(&p(1, 0), &p(-1, 0)), p(0, 1));
        assert_eq!(inside_arc(&p(1, 0), &p(0, -1)), p(-1, 1));
    }
}
