//! E4: the lines through four edges (§3.2), by the kernel of the 4×6 Plücker system.
//!
//! Two claims of §3.2 are wrong and are not followed here: the discriminant of the
//! reality quadratic is not always positive (zero, one or two real transversals), and
//! two real kernel lines are possible (their combinations are real only where the
//! quadratic vanishes). All cases are handled: no real root, a double root, two roots,
//! a root at infinity (leading coefficient zero) and a quadratic vanishing on the whole
//! pencil (a regulus: degenerate).
//!
//! Plücker coordinates mix units (direction in length, moment in length²): the four
//! edges are centred on their centroid and divided by their size before elimination,
//! and the pivots are compared with ε divided by that size, so the answer does not
//! change under translation and scaling.

use glam::DVec3;

use super::esl_types::{Degeneracy, Stabbing};
use crate::kernel::Kernel;
use crate::lines::Line;

/// A pivot of the normalised system is taken as zero below
/// `E4_RANK_TOLERANCE_FACTOR · ε / size`: the side operator of two unit lines at
/// distance d and angle θ is d·sin θ, so a pivot below ε/size means the new edge's line
/// is within ε of meeting the pencil already spanned (the report's rule, §3.2 "Note on
/// the degenerate configurations", applied to normalised rows).
pub const E4_RANK_TOLERANCE_FACTOR: f64 = 1.0;

/// Relative size below which the reality quadratic's coefficients count as zero.
const QUADRATIC_ZERO: f64 = 1e-12;

type Row = [f64; 6];

/// E4: the transversals of the four segments that pass within ε of each of them.
#[must_use]
pub fn e4<K: Kernel + ?Sized>(k: &K, edges: [[DVec3; 2]; 4], eps: f64) -> Stabbing {
    let pts: Vec<DVec3> = edges.iter().flatten().copied().collect();
    let centre = pts.iter().fold(DVec3::ZERO, |s, p| s + *p) / 8.0;
    let size = pts
        .iter()
        .map(|p| (*p - centre).abs().max_element())
        .fold(0.0, f64::max);
    if !(size > 0.0 && size.is_finite()) {
        return Stabbing::Degenerate(Degeneracy::KernelAbove2);
    }
    let local = |p: DVec3| (p - centre) / size;
    let rows = edges.map(|[a, b]| plucker_row(local(a), local(b)));
    let tol = E4_RANK_TOLERANCE_FACTOR * eps / size;
    let Some([x1, x2]) = kernel_pencil(rows, tol) else {
        return Stabbing::Degenerate(Degeneracy::KernelAbove2);
    };
    let lines = match real_lines(x1, x2) {
        Ok(ls) => ls,
        Err(d) => return Stabbing::Degenerate(d),
    };
    let out = lines
        .into_iter()
        .filter_map(|x| to_line(x, centre, size, &edges))
        .filter(|l| edges.iter().all(|e| k.edge_hit(e[0], e[1], *l, eps)))
        .collect();
    Stabbing::Lines(out)
}

/// The row of the linear map `X ↦ side(X, ab)`: `(v, u)` of the line `ab`, so that
/// `row · (u_X, v_X) = v·u_X + u·v_X`; scaled to unit norm so pivots are comparable.
fn plucker_row(a: DVec3, b: DVec3) -> Row {
    let (u, v) = (b - a, a.cross(b));
    let r = [v.x, v.y, v.z, u.x, u.y, u.z];
    let n = r.iter().map(|x| x * x).sum::<f64>().sqrt();
    if n > 0.0 { r.map(|x| x / n) } else { r }
}

/// Gauss reduction with full pivoting (column swaps recorded); pivots below `tol` are
/// zeros. Returns a basis of the kernel when it has dimension exactly 2.
fn kernel_pencil(mut m: [Row; 4], tol: f64) -> Option<[Row; 2]> {
    let mut cols = [0, 1, 2, 3, 4, 5];
    for r in 0..4 {
        let (pi, pj) = (r..4)
            .flat_map(|i| (r..6).map(move |j| (i, j)))
            .max_by(|&(a, b), &(c, d)| m[a][b].abs().total_cmp(&m[c][d].abs()))?;
        if m[pi][pj].abs() <= tol {
            return None; // rank below 4: a kernel of dimension above 2
        }
        m.swap(r, pi);
        for row in m.iter_mut() {
            row.swap(r, pj);
        }
        cols.swap(r, pj);
        eliminate(&mut m, r);
    }
    // Reduced to [I | F] in permuted columns: kernel vectors (−F·e_k, e_k).
    let mut basis = [[0.0; 6]; 2];
    for (k, x) in basis.iter_mut().enumerate() {
        let mut y = [0.0; 6];
        y[4 + k] = 1.0;
        for r in 0..4 {
            y[r] = -m[r][4 + k];
        }
        for (i, &c) in cols.iter().enumerate() {
            x[c] = y[i];
        }
    }
    Some(basis)
}

/// Clears column `r` in every other row and scales row `r` to a unit pivot.
fn eliminate(m: &mut [Row; 4], r: usize) {
    let p = m[r][r];
    m[r] = m[r].map(|x| x / p);
    for i in 0..4 {
        if i != r {
            let (f, pivot) = (m[i][r], m[r]);
            for (x, p) in m[i].iter_mut().zip(pivot) {
                *x -= f * p;
            }
        }
    }
}

fn uv(x: Row) -> (DVec3, DVec3) {
    (DVec3::new(x[0], x[1], x[2]), DVec3::new(x[3], x[4], x[5]))
}

fn unit(x: Row) -> Row {
    let n = x.iter().map(|a| a * a).sum::<f64>().sqrt();
    x.map(|a| a / n)
}

/// The real lines `x1 + λ x2` (and `x2` itself for the root at infinity): the roots of
/// `(u1 + λu2)·(v1 + λv2) = aλ² + bλ + c`.
fn real_lines(x1: Row, x2: Row) -> Result<Vec<Row>, Degeneracy> {
    let (x1, x2) = (unit(x1), unit(x2));
    let ((u1, v1), (u2, v2)) = (uv(x1), uv(x2));
    let (a, b, c) = (u2.dot(v2), u1.dot(v2) + u2.dot(v1), u1.dot(v1));
    let zero = |t: f64| t.abs() <= QUADRATIC_ZERO;
    let comb = |l: f64| {
        let mut y = [0.0; 6];
        for i in 0..6 {
            y[i] = x1[i] + l * x2[i];
        }
        y
    };
    Ok(match (zero(a), zero(b), zero(c)) {
        (true, true, true) => return Err(Degeneracy::Regulus),
        (true, true, false) => vec![x2],
        (true, false, _) => vec![comb(-c / b), x2],
        (false, _, _) => {
            let disc = b * b - 4.0 * a * c;
            if disc < -QUADRATIC_ZERO {
                Vec::new()
            } else if disc <= QUADRATIC_ZERO {
                vec![comb(-b / (2.0 * a))]
            } else {
                // The stable pair of roots: q/a and c/q.
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                vec![comb(q / a), comb(c / q)]
            }
        }
    })
}

/// Below this spread of the generators along the line (in normalised units) the
/// line's two defining points are taken one unit apart instead.
const MIN_POINT_SPREAD: f64 = 0.5;

/// A normalised Plücker line back in scene coordinates, as two points of it spanning
/// its generators: those nearest the first and the last of the edges' midpoints along
/// it (so that rounding the points moves the line least where it matters), at least
/// [`MIN_POINT_SPREAD`] apart. `None` for a line at infinity (zero direction).
fn to_line(x: Row, centre: DVec3, size: f64, edges: &[[DVec3; 2]; 4]) -> Option<Line> {
    let (u, v) = uv(x);
    let uu = u.length_squared();
    if uu <= QUADRATIC_ZERO {
        return None;
    }
    let omega = u.cross(v) / uu;
    let dir = u / uu.sqrt();
    let ts = edges
        .iter()
        .map(|e| ((0.5 * (e[0] + e[1]) - centre) / size - omega).dot(dir));
    let (lo, hi) = ts.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| (a.min(t), b.max(t)));
    let hi = hi.max(lo + MIN_POINT_SPREAD);
    let at = |t: f64| centre + size * (omega + t * dir);
    let line = Line::new(at(lo), at(hi));
    line.is_valid().then_some(line)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::FilteredKernel;
    use crate::lines::point_line_dist2_scaled;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    fn seg(p: DVec3, d: DVec3) -> [DVec3; 2] {
        [p - d, p + d]
    }

    fn dist(p: DVec3, l: Line) -> f64 {
        let (d, rr) = point_line_dist2_scaled(p, l);
        (d / rr).sqrt()
    }

    /// Four skew edges crossing the z axis: the z axis is one of their transversals.
    fn crossing_z(offset: DVec3, scale: f64) -> [[DVec3; 2]; 4] {
        let e = [
            seg(v(0., 0., 0.), v(1., 0., 0.3)),
            seg(v(0., 0., 1.), v(0., 1., -0.2)),
            seg(v(0., 0., 2.), v(1., 1., 0.5)),
            seg(v(0., 0., 3.), v(1., -2., 0.1)),
        ];
        e.map(|[a, b]| [offset + scale * a, offset + scale * b])
    }

    #[test]
    fn finds_the_z_axis_under_translation_and_scaling() {
        for (offset, scale) in [
            (DVec3::ZERO, 1.0),
            (v(1e4, -3e3, 7e2), 1.0),
            (v(0.5, 0.25, 0.0), 1e-3),
            (DVec3::ZERO, 1e3),
        ] {
            let k = FilteredKernel::new();
            let Stabbing::Lines(lines) = e4(&k, crossing_z(offset, scale), 1e-9 * scale) else {
                panic!("degenerate")
            };
            let on_axis = |l: &Line| {
                [0.0, 3.0]
                    .iter()
                    .all(|z| dist(offset + scale * v(0., 0., *z), *l) <= 1e-9 * scale)
            };
            assert!(lines.iter().any(on_axis), "{offset} {scale}: {lines:?}");
        }
    }

    #[test]
    fn edges_through_a_common_point_or_in_a_plane_are_degenerate() {
        let k = FilteredKernel::new();
        let star = [v(1., 0., 0.), v(0., 1., 0.), v(0., 0., 1.), v(1., 1., 1.)].map(|d| seg(DVec3::ZERO, d));
        assert_eq!(e4(&k, star, 1e-9), Stabbing::Degenerate(Degeneracy::KernelAbove2));
        let flat = [v(1., 0., 0.), v(0., 1., 0.), v(1., 1., 0.), v(1., -2., 0.)]
            .into_iter()
            .zip([v(0., 0., 0.), v(1., 2., 0.), v(-1., 3., 0.), v(2., 2., 0.)])
            .map(|(d, p)| seg(p, d))
            .collect::<Vec<_>>();
        let flat = [flat[0], flat[1], flat[2], flat[3]];
        assert_eq!(e4(&k, flat, 1e-9), Stabbing::Degenerate(Degeneracy::KernelAbove2));
    }

    #[test]
    fn one_ruling_of_a_hyperboloid_is_degenerate() {
        // Lines (cos θ, sin θ, 0) + t (−sin θ, cos θ, 1) of x² + y² − z² = 1.
        let k = FilteredKernel::new();
        let ruling = [0.0f64, 1.0, 2.0, 4.0].map(|t| {
            let (s, c) = t.sin_cos();
            seg(v(c, s, 0.), v(-s, c, 1.))
        });
        assert!(matches!(e4(&k, ruling, 1e-9), Stabbing::Degenerate(_)));
    }

    #[test]
    fn edges_that_miss_the_transversals_give_no_line() {
        // Shorten the last edge so that it stops before the z axis.
        let k = FilteredKernel::new();
        let mut e = crossing_z(DVec3::ZERO, 1.0);
        e[3] = [v(0.5, -1.0, 3.05), v(1., -2., 3.1)];
        let Stabbing::Lines(lines) = e4(&k, e, 1e-9) else {
            panic!("degenerate")
        };
        for l in &lines {
            assert!(dist(v(0., 0., 0.), *l) > 1e-9 || dist(v(0., 0., 3.), *l) > 1e-9);
        }
    }
}
