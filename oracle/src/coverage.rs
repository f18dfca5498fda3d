//! Definition 11: angular coverage around a centre, seen along a direction
//! (§4.2, "Vertex Block / Generate", fig. 4.7).
//!
//! The decision is made in an exact 2D frame of the plane orthogonal to `r`,
//! by angular sorting, not by 3D determinants.

use std::cmp::Ordering;

use rug::Rational;

use crate::error::OracleError;
use crate::exact_number::{P3, V3, cross, dot, point, sub};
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
    a.half()
        .cmp(&b.half())
        .then_with(|| a.cross(b).cmp0().reverse())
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

/// An open sector `(start, end)` turning counter-clockwise, of angle in `(0, π)`.
struct Sector {
    start: P2,
    end: P2,
}

impl Sector {
    /// The sector of a wedge, or `None` for a wedge of zero orientation.
    fn new(p: P2, n: P2) -> Option<Self> {
        match p.cross(&n).cmp0() {
            Ordering::Greater => Some(Self { start: p, end: n }),
            Ordering::Less => Some(Self { start: n, end: p }),
            Ordering::Equal => None,
        }
    }

    fn contains(&self, m: &P2) -> bool {
        self.start.cross(m).is_positive() && m.cross(&self.end).is_positive()
    }
}

/// Exact definition 11.
pub(crate) fn covers_exact(c: &V3, wedges: &[(&V3, &V3)], r: &V3) -> bool {
    let frame = Frame::new(r);
    let sectors: Vec<Sector> = wedges
        .iter()
        .filter_map(|(p, n)| Sector::new(frame.project(&sub(p, c)), frame.project(&sub(n, c))))
        .collect();
    let mut dirs: Vec<P2> = sectors
        .iter()
        .flat_map(|s| [s.start.clone(), s.end.clone()])
        .collect();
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
    use crate::exact_number::Sign;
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
        let pts = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.3, -0.7, 2.0],
            [-1.0, 0.5, 0.0],
        ];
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
