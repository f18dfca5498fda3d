//! Exact signs on f64 inputs read as dyadic rationals, used to certify the exact
//! families. Inputs are brought to one power-of-two unit and evaluated with i128 and
//! 256-bit integers; a result of `None` means the inputs span too many binary
//! magnitudes for this small kernel (never a wrong sign).

use crate::types::{DirDesc, Line, P3};
use crate::ulps::lowest_bit_exp;
use crate::wide::I256;
use std::cmp::Ordering;

/// Largest magnitude, in bits, of a coordinate in the common unit.
const MAX_UNIT_BITS: u32 = 120;
/// Largest magnitude, in bits, of a coordinate difference fed to the products.
const MAX_DIFF_BITS: u32 = 60;

type I3 = [i128; 3];

/// Exact integer images of `values` in the unit `2^e`, `e` the lowest set bit of all.
fn to_units(values: &[f64]) -> Option<Vec<i128>> {
    if values.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let unit = values.iter().filter_map(|&v| lowest_bit_exp(v)).min().unwrap_or(0);
    values.iter().map(|&v| one_to_units(v, unit)).collect()
}

/// `v / 2^unit` as an integer (exact because `unit` is at most v's lowest bit).
fn one_to_units(v: f64, unit: i32) -> Option<i128> {
    let Some(low) = lowest_bit_exp(v) else {
        return Some(0);
    };
    let top = crate::ulps::floor_log2(v)?;
    if top - unit >= MAX_UNIT_BITS as i32 {
        return None;
    }
    // v = odd · 2^low with odd < 2^53 and |v| / 2^unit < 2^MAX_UNIT_BITS: no bit is lost.
    let odd = crate::ulps::odd_part(v)? as i128;
    let magnitude = odd << (low - unit);
    Some(if v < 0.0 { -magnitude } else { magnitude })
}

/// Groups a flat list of units into points.
fn points(units: &[i128]) -> Vec<I3> {
    units.chunks(3).map(|c| [c[0], c[1], c[2]]).collect()
}

fn flatten(points: &[P3]) -> Vec<f64> {
    points.iter().flat_map(|p| p.iter().copied()).collect()
}

/// `q − p`, `None` when a component exceeds the product budget.
fn diff(p: I3, q: I3) -> Option<I3> {
    let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    let limit = 1i128 << MAX_DIFF_BITS;
    d.iter().all(|x| x.abs() < limit).then_some(d)
}

fn cross(u: I3, v: I3) -> I3 {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// `u · v` in 256 bits (each component may be up to 2^122).
fn wide_dot(u: I3, v: I3) -> I256 {
    (0..3).fold(I256::default(), |acc, k| acc.add(I256::mul(u[k], v[k])))
}

/// `u · v` for differences (each product below 2^120, the sum fits i128).
fn dot(u: I3, v: I3) -> i128 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// Exact `orient3d(a, b, c, d) = sign det[b − a; c − a; d − a]`.
pub fn exact_orient3d(a: P3, b: P3, c: P3, d: P3) -> Option<i32> {
    let p = points(&to_units(&flatten(&[a, b, c, d]))?);
    let (u, v, w) = (diff(p[0], p[1])?, diff(p[0], p[2])?, diff(p[0], p[3])?);
    Some(wide_dot(cross(u, v), w).signum())
}

/// The direction of `r` together with the triangle, in one unit.
fn with_direction(tri: [P3; 3], r: &DirDesc) -> Option<(I3, I3, I3)> {
    let mut all = vec![tri[0], tri[1], tri[2]];
    match r {
        DirDesc::Points(o, t) => all.extend([*o, *t]),
        DirDesc::Vector(v) => all.push(*v),
    }
    let p = points(&to_units(&flatten(&all))?);
    let dir = match r {
        DirDesc::Points(..) => diff(p[3], p[4])?,
        DirDesc::Vector(_) => diff([0; 3], p[3])?,
    };
    Some((diff(p[0], p[1])?, diff(p[0], p[2])?, dir))
}

/// Exact `orient_dir(a, b, c, r) = sign det[b − a; c − a; r]`.
pub fn exact_orient_dir(a: P3, b: P3, c: P3, r: &DirDesc) -> Option<i32> {
    let (u, v, dir) = with_direction([a, b, c], r)?;
    Some(wide_dot(cross(u, v), dir).signum())
}

/// Exact `proj_dot(a, b, c, r)`: the sign of `(u·v)(r·r) − (u·r)(v·r)`.
pub fn exact_proj_dot(a: P3, b: P3, c: P3, r: &DirDesc) -> Option<i32> {
    let (u, v, dir) = with_direction([a, b, c], r)?;
    let lhs = I256::mul(dot(u, v), dot(dir, dir));
    let rhs = I256::mul(dot(u, dir), dot(v, dir));
    Some(lhs.sub(rhs).signum())
}

/// True when `a`, `b`, `c` are exactly collinear (coincident points included).
pub fn exact_collinear(a: P3, b: P3, c: P3) -> Option<bool> {
    let p = points(&to_units(&flatten(&[a, b, c]))?);
    let (u, v) = (diff(p[0], p[1])?, diff(p[0], p[2])?);
    Some(cross(u, v) == [0; 3])
}

/// True when `p` lies exactly on the closed segment `[a, b]`.
pub fn exact_on_segment(a: P3, b: P3, p: P3) -> Option<bool> {
    let q = points(&to_units(&flatten(&[a, b, p]))?);
    let (u, v) = (diff(q[0], q[1])?, diff(q[0], q[2])?);
    if cross(u, v) != [0; 3] {
        return Some(false);
    }
    let t = dot(u, v);
    Some(t >= 0 && t <= dot(u, u))
}

/// Compares the exact distance from `p` to the line with `eps`.
pub fn exact_point_line_cmp(p: P3, line: &Line, eps: f64) -> Option<Ordering> {
    let all = [p, line.origin, line.through, [eps, 0.0, 0.0]];
    let q = points(&to_units(&flatten(&all))?);
    let (u, w) = (diff(q[1], q[2])?, diff(q[1], q[0])?);
    let e = q[3][0];
    if e.unsigned_abs() >= 1u128 << MAX_DIFF_BITS {
        return None;
    }
    // dist² = |w × u|² / |u|², compared with eps².
    let lhs = wide_dot(cross(w, u), cross(w, u));
    let rhs = I256::mul(e * e, dot(u, u));
    Some(lhs.sub(rhs).signum().cmp(&0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_signs() {
        let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let tiny = crate::ulps::pow2(-40);
        assert_eq!(exact_orient3d(a, b, c, [0.3, 0.1, tiny]), Some(1));
        assert_eq!(exact_orient3d(a, b, c, [0.3, 0.1, -tiny]), Some(-1));
        assert_eq!(exact_orient3d(a, b, c, [0.3, 0.1, 1e-300]), None);
        assert_eq!(exact_orient3d(a, b, c, [1e3, -7.5, 0.0]), Some(0));
        assert_eq!(exact_collinear(a, [0.5, 0.0, 0.0], b), Some(true));
        assert_eq!(exact_on_segment(a, b, [1.5, 0.0, 0.0]), Some(false));
        let line = Line {
            origin: [0.0, 1.0, 0.0],
            through: [1.0, 1.0, 0.0],
        };
        assert_eq!(exact_point_line_cmp(a, &line, 1.0), Some(Ordering::Equal));
        assert_eq!(exact_point_line_cmp(a, &line, 0.75), Some(Ordering::Greater));
        let r = DirDesc::Vector([0.0, 0.0, 1.0]);
        assert_eq!(exact_orient_dir(a, b, c, &r), Some(1));
        assert_eq!(exact_proj_dot(a, b, c, &r), Some(0));
    }
}
