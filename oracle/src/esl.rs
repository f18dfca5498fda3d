//! Exact extremal stabbing line candidates of §3.2 with at most two edges:
//! VV, VEE, their point-light forms SV, SEE and the directional forms DV, DEE.
//!
//! Every candidate is exact: directions are cross products of rational
//! vectors, and the on-edge tests are signs of exact determinants.

use crate::error::OracleError;
use crate::exact_number::{P3, Sign, V3, cross, dot, is_zero, point, sub};
use crate::line::{Dir, exact_dir};
use crate::plucker::{EdgeMeet, ExactLine};

/// A closed segment (an edge) `[a, b]`.
pub type Segment = [P3; 2];

/// An exact segment.
pub(crate) type ExactSegment = [V3; 2];

/// One extremal stabbing line and how it meets each edge generator.
#[derive(Clone, Debug)]
pub struct Esl {
    /// The line.
    pub line: ExactLine,
    /// One entry per edge generator, in the order the edges were given.
    pub meets: Vec<EdgeMeet>,
}

impl Esl {
    /// Whether the line passes through an endpoint of one of its edges: the
    /// candidate is then really of a lower type (VV or VEE).
    pub fn through_endpoint(&self) -> bool {
        self.meets.iter().any(|m| m.at_endpoint())
    }
}

/// Why a generator set defines no isolated line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Degeneracy {
    /// The two points of a VV (or SV) coincide.
    CoincidentPoints,
    /// An edge with equal endpoints.
    ZeroLengthEdge,
    /// The vertex lies on an edge's supporting line (VEE, SEE).
    PointOnEdgeLine,
    /// The vertex and both edges are coplanar (VEE, SEE), or both edges
    /// project along the direction onto one line (DEE).
    Coplanar,
    /// An edge is parallel to the direction (DEE).
    EdgeAlongDirection,
    /// The 4×6 E4 system has rank < 4: the kernel has this dimension (> 2).
    KernelDimension(u8),
    /// The E4 reality quadratic vanishes identically: a one-parameter family
    /// of real transversals.
    LineFamily,
}

/// The outcome of one candidate computation.
#[derive(Clone, Debug)]
pub enum EslCandidate {
    /// One or two lines meeting every generator.
    Lines(Vec<Esl>),
    /// No real line meets every generator.
    None,
    /// The generators are in a degenerate configuration.
    Degenerate(Degeneracy),
}

impl EslCandidate {
    /// The lines, empty unless `Lines`.
    pub fn lines(&self) -> &[Esl] {
        match self {
            Self::Lines(l) => l,
            _ => &[],
        }
    }

    /// `Lines` when `lines` is not empty, else `None`.
    pub(crate) fn from_lines(lines: Vec<Esl>) -> Self {
        if lines.is_empty() {
            Self::None
        } else {
            Self::Lines(lines)
        }
    }
}

/// VV: the line through two vertices (`u = q − p`).
pub fn vv(p: P3, q: P3) -> Result<EslCandidate, OracleError> {
    Ok(vv_exact(&point(p)?, &point(q)?))
}

/// VEE: the line through `v` meeting the edges `e1` and `e2` (§3.2, fig. 3.3).
///
/// With `n_i = (a_i − v) × (b_i − v)` the normals of the planes `π_i`, the
/// direction is `u = n1 × n2`. `e1` is met iff `a1`, `b1` are on opposite
/// sides of `π2` or on it (and likewise `e2` with `π1`); a line parallel to an
/// edge leaves both its endpoints strictly on one side, so it misses it.
pub fn vee(v: P3, e1: Segment, e2: Segment) -> Result<EslCandidate, OracleError> {
    Ok(vee_exact(&point(v)?, &exact_segment(e1)?, &exact_segment(e2)?))
}

/// SV: the line from the point light `light` through vertex `v` (a VV).
pub fn sv(light: P3, v: P3) -> Result<EslCandidate, OracleError> {
    vv(light, v)
}

/// SEE: the line from the point light `light` meeting `e1` and `e2` (a VEE).
pub fn see(light: P3, e1: Segment, e2: Segment) -> Result<EslCandidate, OracleError> {
    vee(light, e1, e2)
}

/// DV: the line through `v` with the light direction `d`.
pub fn dv(d: Dir, v: P3) -> Result<EslCandidate, OracleError> {
    Ok(dv_exact(&exact_dir(d)?, &point(v)?))
}

/// DEE: the line with direction `d` meeting `e1` and `e2` (the apparent
/// intersection of the edges projected along `d`), oriented along `d`.
///
/// Planes `π_i`: through `e_i`, containing `d`, normal `m_i = (b_i − a_i) × d`.
/// The line is `π1 ∩ π2`: `u = m1 × m2`, `v = h2 m1 − h1 m2` with `h_i = m_i·a_i`.
pub fn dee(d: Dir, e1: Segment, e2: Segment) -> Result<EslCandidate, OracleError> {
    let d = exact_dir(d)?;
    Ok(dee_exact(&d, &exact_segment(e1)?, &exact_segment(e2)?))
}

/// The exact segment.
pub(crate) fn exact_segment(e: Segment) -> Result<ExactSegment, OracleError> {
    Ok([point(e[0])?, point(e[1])?])
}

/// The midpoint of a segment (an anchor).
pub(crate) fn midpoint(e: &ExactSegment) -> V3 {
    [0, 1, 2].map(|i| rug::Rational::from(&e[0][i] + &e[1][i]) / 2u32)
}

/// Exact VV.
pub(crate) fn vv_exact(p: &V3, q: &V3) -> EslCandidate {
    let u = sub(q, p);
    if is_zero(&u) {
        return EslCandidate::Degenerate(Degeneracy::CoincidentPoints);
    }
    let line = ExactLine::from_point_dir(p, &u, [p.clone(), q.clone()]);
    EslCandidate::Lines(vec![Esl {
        line,
        meets: Vec::new(),
    }])
}

/// Exact VEE.
pub(crate) fn vee_exact(v: &V3, e1: &ExactSegment, e2: &ExactSegment) -> EslCandidate {
    if e1[0] == e1[1] || e2[0] == e2[1] {
        return EslCandidate::Degenerate(Degeneracy::ZeroLengthEdge);
    }
    let n1 = cross(&sub(&e1[0], v), &sub(&e1[1], v));
    let n2 = cross(&sub(&e2[0], v), &sub(&e2[1], v));
    if is_zero(&n1) || is_zero(&n2) {
        return EslCandidate::Degenerate(Degeneracy::PointOnEdgeLine);
    }
    let u = cross(&n1, &n2);
    if is_zero(&u) {
        return EslCandidate::Degenerate(Degeneracy::Coplanar);
    }
    let side = |n: &V3, x: &V3| Sign::of(&dot(n, &sub(x, v)));
    let meet1 = plane_meet(side(&n2, &e1[0]), side(&n2, &e1[1]));
    let meet2 = plane_meet(side(&n1, &e2[0]), side(&n1, &e2[1]));
    let (Some(m1), Some(m2)) = (meet1, meet2) else {
        return EslCandidate::None;
    };
    let line = ExactLine::from_point_dir(v, &u, [v.clone(), midpoint(e2)]);
    debug_assert_eq!(line.meet_exact(&e1[0], &e1[1]), Some(m1));
    debug_assert_eq!(line.meet_exact(&e2[0], &e2[1]), Some(m2));
    EslCandidate::Lines(vec![Esl {
        line,
        meets: vec![m1, m2],
    }])
}

/// Exact DV.
pub(crate) fn dv_exact(d: &V3, v: &V3) -> EslCandidate {
    let ahead: V3 = [0, 1, 2].map(|i| rug::Rational::from(&v[i] + &d[i]));
    let line = ExactLine::from_point_dir(v, d, [v.clone(), ahead]);
    EslCandidate::Lines(vec![Esl {
        line,
        meets: Vec::new(),
    }])
}

/// Exact DEE (see [`dee`]).
pub(crate) fn dee_exact(d: &V3, e1: &ExactSegment, e2: &ExactSegment) -> EslCandidate {
    if e1[0] == e1[1] || e2[0] == e2[1] {
        return EslCandidate::Degenerate(Degeneracy::ZeroLengthEdge);
    }
    let m1 = cross(&sub(&e1[1], &e1[0]), d);
    let m2 = cross(&sub(&e2[1], &e2[0]), d);
    if is_zero(&m1) || is_zero(&m2) {
        return EslCandidate::Degenerate(Degeneracy::EdgeAlongDirection);
    }
    let (h1, h2) = (dot(&m1, &e1[0]), dot(&m2, &e2[0]));
    let mut u = cross(&m1, &m2);
    if is_zero(&u) {
        // Parallel planes: one plane (a family of lines) or none.
        return if dot(&m1, &e2[0]) == h1 {
            EslCandidate::Degenerate(Degeneracy::Coplanar)
        } else {
            EslCandidate::None
        };
    }
    let mut v: V3 = [0, 1, 2].map(|i| rug::Rational::from(&h2 * &m1[i]) - rug::Rational::from(&h1 * &m2[i]));
    if dot(&u, d).is_negative() {
        u = u.map(|c| -c);
        v = v.map(|c| -c);
    }
    let side = |m: &V3, h: &rug::Rational, x: &V3| Sign::of(&(dot(m, x) - h));
    let meet1 = plane_meet(side(&m2, &h2, &e1[0]), side(&m2, &h2, &e1[1]));
    let meet2 = plane_meet(side(&m1, &h1, &e2[0]), side(&m1, &h1, &e2[1]));
    let (Some(k1), Some(k2)) = (meet1, meet2) else {
        return EslCandidate::None;
    };
    let line = ExactLine::from_rational(&u, &v, [midpoint(e1), midpoint(e2)]);
    EslCandidate::Lines(vec![Esl {
        line,
        meets: vec![k1, k2],
    }])
}

/// How an edge of one plane meets the other plane (hence the line of the two
/// planes), from the signs of its endpoints against the other plane.
fn plane_meet(sa: Sign, sb: Sign) -> Option<EdgeMeet> {
    match (sa, sb) {
        (Sign::Zero, Sign::Zero) => Some(EdgeMeet::Contains),
        (Sign::Zero, _) => Some(EdgeMeet::AtA),
        (_, Sign::Zero) => Some(EdgeMeet::AtB),
        (a, b) if a != b => Some(EdgeMeet::Interior),
        _ => None,
    }
}
