//! The exact signs of the predicate vocabulary (definitions 1–4): f64 filters with
//! proven error bounds, exact evaluation when the filter cannot decide.

use glam::DVec3;
use std::ops::{Add, Mul, Sub};

use super::arith_bounded::{Bounded, U};
use super::arith_dyadic::Dyadic;
use super::{Direction, Sign};

/// Shewchuk's bound for the orient3d determinant evaluated from the nine differences
/// `a − d, b − d, c − d` (*Adaptive Precision Floating-Point Arithmetic and Fast Robust
/// Geometric Predicates*, 1997, §4.3: `errboundA = (7 + 56U)U` times the permanent).
pub const O3D_ERRBOUND_A: f64 = (7.0 + 56.0 * U) * U;

/// Below this permanent the static bound could be spoiled by underflow, above it by
/// overflow: such inputs go straight to the exact evaluation.
const O3D_SAFE_PERMANENT: (f64, f64) = (1e-280, 1e280);

/// The range of non-zero input magnitudes for which Shewchuk's adaptive orient3d is
/// exact: its expansions hold terms down to about (smallest difference)³ · 2⁻¹⁵⁹, and a
/// difference of inputs of magnitude at least 2⁻²⁰⁰ is at least 2⁻²⁵², so no term
/// underflows; 2²⁰⁰ keeps every product far from overflow. Outside, exact dyadic
/// arithmetic decides.
const ADAPTIVE_SAFE_MAGNITUDE: (f64, f64) = (6.223_015_277_861_142e-61, 1.606_938_044_258_990_3e60);

/// Which stage decided a sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolution {
    /// The f64 filter's error bound excluded zero.
    Filter,
    /// The exact evaluation decided.
    Exact,
}

/// Definition 1: `sign det[b − a; c − a; d − a]`, filtered, exact fallback.
#[must_use]
pub fn orient3d_filtered(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> (Sign, Resolution) {
    let (ad, bd, cd) = (a - d, b - d, c - d);
    let bxcy = bd.x * cd.y;
    let cxby = cd.x * bd.y;
    let cxay = cd.x * ad.y;
    let axcy = ad.x * cd.y;
    let axby = ad.x * bd.y;
    let bxay = bd.x * ad.y;
    // Shewchuk's det(a − d, b − d, c − d) is the negative of definition 1.
    let det = ad.z * (bxcy - cxby) + bd.z * (cxay - axcy) + cd.z * (axby - bxay);
    let permanent = (bxcy.abs() + cxby.abs()) * ad.z.abs()
        + (cxay.abs() + axcy.abs()) * bd.z.abs()
        + (axby.abs() + bxay.abs()) * cd.z.abs();
    let bound = O3D_ERRBOUND_A * permanent;
    let safe = permanent > O3D_SAFE_PERMANENT.0 && permanent < O3D_SAFE_PERMANENT.1;
    if safe && (det > bound || -det > bound) {
        return (Sign::of(-det), Resolution::Filter);
    }
    if safe && [a, b, c, d].iter().all(|p| adaptive_safe(*p)) {
        // robust::orient3d is exact (adaptive) when nothing under- or overflows.
        let r = robust::orient3d(coord(a), coord(b), coord(c), coord(d));
        return (Sign::of(-r), Resolution::Exact);
    }
    (orient3d_exact(a, b, c, d), Resolution::Exact)
}

/// Definition 1 evaluated in plain f64: the naive predicate.
#[inline]
#[must_use]
pub fn orient3d_plain(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign {
    Sign::of((b - a).cross(c - a).dot(d - a))
}

/// Definition 1 in exact dyadic arithmetic.
#[must_use]
pub fn orient3d_exact(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign {
    let [a, b, c, d] = [a, b, c, d].map(dyadic3);
    det3(diff(&b, &a), diff(&c, &a), diff(&d, &a)).sign()
}

/// Definition 2 for three directions: `sign det[x; y; r]`, filtered, exact fallback.
/// `orient_dir(a, b, c, r)` is `x = b − a`, `y = c − a`.
#[must_use]
pub fn orient_dirs_filtered(x: Direction, y: Direction, r: Direction) -> (Sign, Resolution) {
    if let Some(s) = orient_dirs_as_orient3d(x, y, r) {
        return s;
    }
    let v = orient_dirs_expr(x, y, r, Bounded::exact);
    if let Some(s) = v.certain_sign() {
        return (s, Resolution::Filter);
    }
    (orient_dirs_expr(x, y, r, Dyadic::from_f64).sign(), Resolution::Exact)
}

/// `det[b − a; c − a; t − o]` is `orient3d(a, b, c, t)` when `o = a`, and
/// `−orient3d(a, b, c, o)` when `t = a` (a ray from or towards the wedge's apex, as
/// for every ray from a point light to a vertex): Shewchuk's adaptive predicate then
/// decides, much faster than the general exact evaluation.
fn orient_dirs_as_orient3d(x: Direction, y: Direction, r: Direction) -> Option<(Sign, Resolution)> {
    let (Direction::Points(a, b), Direction::Points(a2, c), Direction::Points(o, t)) = (x, y, r) else {
        return None;
    };
    if a != a2 {
        return None;
    }
    if o == a {
        Some(orient3d_filtered(a, b, c, t))
    } else if t == a {
        let (s, res) = orient3d_filtered(a, b, c, o);
        Some((s.flip(), res))
    } else {
        None
    }
}

/// Definition 2 in plain f64.
#[inline]
#[must_use]
pub fn orient_dirs_plain(x: Direction, y: Direction, r: Direction) -> Sign {
    Sign::of(x.plain().cross(y.plain()).dot(r.plain()))
}

/// Definition 3 for three directions: the sign of the dot product of `x` and `y`
/// projected on the plane orthogonal to `r`, filtered, exact fallback.
#[must_use]
pub fn proj_dot_dirs_filtered(x: Direction, y: Direction, r: Direction) -> (Sign, Resolution) {
    let v = proj_dot_dirs_expr(x, y, r, Bounded::exact);
    if let Some(s) = v.certain_sign() {
        return (s, Resolution::Filter);
    }
    (proj_dot_dirs_expr(x, y, r, Dyadic::from_f64).sign(), Resolution::Exact)
}

/// Definition 3 in plain f64.
#[inline]
#[must_use]
pub fn proj_dot_dirs_plain(x: Direction, y: Direction, r: Direction) -> Sign {
    let (x, y, r) = (x.plain(), y.plain(), r.plain());
    Sign::of(x.dot(y) * r.dot(r) - x.dot(r) * y.dot(r))
}

/// Whether `a`, `b`, `c` are exactly collinear: `(b − a) × (c − a) = 0`.
#[must_use]
pub fn collinear_filtered(a: DVec3, b: DVec3, c: DVec3) -> (bool, Resolution) {
    let x = cross_expr(a, b, c, Bounded::exact);
    let signs: Vec<Option<Sign>> = x.iter().map(|m| m.certain_sign()).collect();
    if signs.iter().any(|s| matches!(s, Some(Sign::Positive | Sign::Negative))) {
        return (false, Resolution::Filter);
    }
    if signs.iter().all(|s| *s == Some(Sign::Zero)) {
        return (true, Resolution::Filter);
    }
    let x = cross_expr(a, b, c, Dyadic::from_f64);
    (x.iter().all(|m| m.sign() == Sign::Zero), Resolution::Exact)
}

/// Collinearity in plain f64.
#[inline]
#[must_use]
pub fn collinear_plain(a: DVec3, b: DVec3, c: DVec3) -> bool {
    (b - a).cross(c - a) == DVec3::ZERO
}

// ---- generic expressions, written once for the filter and the exact kernel ----

fn orient_dirs_expr<T, F>(x: Direction, y: Direction, r: Direction, lift: F) -> T
where
    T: Clone + Add<Output = T> + Sub<Output = T> + Mul<Output = T>,
    F: Fn(f64) -> T + Copy,
{
    det3(direction(x, lift), direction(y, lift), direction(r, lift))
}

fn proj_dot_dirs_expr<T, F>(x: Direction, y: Direction, r: Direction, lift: F) -> T
where
    T: Clone + Add<Output = T> + Sub<Output = T> + Mul<Output = T>,
    F: Fn(f64) -> T + Copy,
{
    let (x, y, r) = (direction(x, lift), direction(y, lift), direction(r, lift));
    dot(&x, &y) * dot(&r, &r) - dot(&x, &r) * dot(&y, &r)
}

fn cross_expr<T, F>(a: DVec3, b: DVec3, c: DVec3, lift: F) -> [T; 3]
where
    T: Clone + Add<Output = T> + Sub<Output = T> + Mul<Output = T>,
    F: Fn(f64) -> T + Copy,
{
    let [a, b, c] = [a, b, c].map(|p| lift3(p, lift));
    cross(&diff(&b, &a), &diff(&c, &a))
}

fn direction<T, F>(r: Direction, lift: F) -> [T; 3]
where
    T: Clone + Sub<Output = T>,
    F: Fn(f64) -> T + Copy,
{
    match r {
        Direction::Points(o, t) => diff(&lift3(t, lift), &lift3(o, lift)),
        Direction::Vector(v) => lift3(v, lift),
    }
}

fn lift3<T, F: Fn(f64) -> T>(p: DVec3, lift: F) -> [T; 3] {
    [lift(p.x), lift(p.y), lift(p.z)]
}

fn dyadic3(p: DVec3) -> [Dyadic; 3] {
    lift3(p, Dyadic::from_f64)
}

fn diff<T: Clone + Sub<Output = T>>(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
    [
        a[0].clone() - b[0].clone(),
        a[1].clone() - b[1].clone(),
        a[2].clone() - b[2].clone(),
    ]
}

fn dot<T: Clone + Add<Output = T> + Mul<Output = T>>(a: &[T; 3], b: &[T; 3]) -> T {
    a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone()
}

fn cross<T: Clone + Sub<Output = T> + Mul<Output = T>>(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
    [
        a[1].clone() * b[2].clone() - a[2].clone() * b[1].clone(),
        a[2].clone() * b[0].clone() - a[0].clone() * b[2].clone(),
        a[0].clone() * b[1].clone() - a[1].clone() * b[0].clone(),
    ]
}

fn det3<T>(x: [T; 3], y: [T; 3], z: [T; 3]) -> T
where
    T: Clone + Add<Output = T> + Sub<Output = T> + Mul<Output = T>,
{
    dot(&cross(&x, &y), &z)
}

fn adaptive_safe(p: DVec3) -> bool {
    let ok = |x: f64| x == 0.0 || (ADAPTIVE_SAFE_MAGNITUDE.0..=ADAPTIVE_SAFE_MAGNITUDE.1).contains(&x.abs());
    ok(p.x) && ok(p.y) && ok(p.z)
}

fn coord(p: DVec3) -> robust::Coord3D<f64> {
    robust::Coord3D { x: p.x, y: p.y, z: p.z }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn orient_dir_filtered(a: DVec3, b: DVec3, c: DVec3, r: Direction) -> (Sign, Resolution) {
        orient_dirs_filtered(Direction::Points(a, b), Direction::Points(a, c), r)
    }

    fn proj_dot_filtered(a: DVec3, b: DVec3, c: DVec3, r: Direction) -> (Sign, Resolution) {
        proj_dot_dirs_filtered(Direction::Points(a, b), Direction::Points(a, c), r)
    }

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    #[test]
    fn unit_tetrahedron_is_positive() {
        let (o, x, y, z) = (v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.), v(0., 0., 1.));
        assert_eq!(orient3d_filtered(o, x, y, z).0, Sign::Positive);
        assert_eq!(orient3d_exact(o, x, y, z), Sign::Positive);
        assert_eq!(orient3d_filtered(o, y, x, z).0, Sign::Negative);
    }

    #[test]
    fn rounded_coplanar_point_goes_exact() {
        // d = a + 0.1(b − a) + 0.7(c − a), rounded: nearly coplanar, the filter can't tell.
        let (a, b, c) = (v(0.1, 0.2, 0.3), v(1.7, -0.4, 2.2), v(-0.9, 3.1, 0.5));
        let d = a + 0.1 * (b - a) + 0.7 * (c - a);
        let (s, res) = orient3d_filtered(a, b, c, d);
        assert_eq!(res, Resolution::Exact);
        assert_eq!(s, orient3d_exact(a, b, c, d));
    }

    /// corpus/found/orient3d-9994cc20c9afde9b.obj: a subnormal coordinate made the
    /// adaptive fallback underflow and answer zero.
    #[test]
    fn regression_subnormal_coordinate() {
        let a = v(-0.6494140625, 0.0234375, 0.505859375);
        let b = v(-0.0263671875, -0.3447265625, 0.1376953125);
        let c = v(-0.0576171875, -0.4072265625, 0.2041015625);
        let d = v(-0.1787109375, 0.1298828125, -1.5e-323);
        assert_eq!(orient3d_filtered(a, b, c, d).0, Sign::Positive);
        assert_eq!(orient3d_exact(a, b, c, d), Sign::Positive);
    }

    #[test]
    fn exactly_coplanar_is_zero() {
        let (a, b, c) = (v(1., 2., 3.), v(4., 5., 6.), v(0.5, 9., -1.));
        let d = v(2.5, 3.5, 4.5); // midpoint of a and b
        assert_eq!(orient3d_filtered(a, b, c, d).0, Sign::Zero);
        assert_eq!(
            orient_dir_filtered(a, b, d, Direction::Vector(v(0., 0., 1.))).0,
            Sign::Zero
        );
        assert!(collinear_filtered(a, b, d).0);
    }

    #[test]
    fn orient_dir_matches_orient3d_for_a_point_direction() {
        // det[b − a; c − a; t − o] with o = a equals orient3d(a, b, c, t).
        let (a, b, c, t) = (v(0.3, 0.1, 0.0), v(1.0, 0.2, 0.1), v(0.2, 1.1, -0.3), v(0.7, 0.4, 2.0));
        assert_eq!(
            orient_dir_filtered(a, b, c, Direction::Points(a, t)).0,
            orient3d_exact(a, b, c, t)
        );
    }

    #[test]
    fn proj_dot_of_orthogonal_projection() {
        // x = (1,0,1), y = (0,1,1) along r = z: projected (1,0)·(0,1) = 0.
        let o = v(0., 0., 0.);
        let r = Direction::Vector(v(0., 0., 1.));
        assert_eq!(proj_dot_filtered(o, v(1., 0., 1.), v(0., 1., 1.), r).0, Sign::Zero);
        assert_eq!(proj_dot_filtered(o, v(1., 0., 1.), v(1., 1., -5.), r).0, Sign::Positive);
        assert_eq!(proj_dot_filtered(o, v(1., 0., 1.), v(-1., 1., 5.), r).0, Sign::Negative);
    }
}
