//! EsEE swaths of an area light (§6.4 "Swath enumeration", §6.5): the lines through a
//! point of the light edge `Es` meeting two scene edges `E1`, `E2`. They rule a quadric
//! (a regulus of the three supporting lines), so the swath is curved, and its trace on
//! a receiver plane is a conic arc, sampled here into a polyline within a tolerance.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use glam::DVec3;

use super::soft_hourglass::oriented_from;
use crate::lines::{Line, segment_line_dist2_scaled};

/// The planes `(Es(s), E1)` and `(Es(s), E2)` count as parallel (no single line) when
/// `|n1 × n2| ≤ ESEE_PARALLEL_REL · |n1| |n2|` (`sin` of their angle below 1e-12, a few
/// thousand ulps: the direction of their intersection is then noise).
pub const ESEE_PARALLEL_REL: f64 = 1e-12;

/// Precision of the ends of [`esee_spans`] in the light edge's parameter: each end is
/// bisected until its bracket is narrower than 2⁻⁴⁰ ≈ 9.1e-13.
pub const ESEE_SPAN_TOL: f64 = 1.0 / (1u64 << 40) as f64;

/// Uniform samples of `[0, 1]` added to the exact breakpoints of [`esee_spans`], so
/// that an ε-effect between breakpoints (the distance to a segment dipping below ε
/// without the exact line meeting it) is seen once it spans more than 1/32.
pub const ESEE_SPAN_SAMPLES: usize = 32;

/// Offsets from a chord below `QUADRIC_NOISE_REL` times the largest coordinate of the
/// piece are rounding noise (the trace points carry errors of a few hundred ulps of
/// their coordinates through the plane intersections; 1e-12 is some 4500 ulps) and
/// count as on the chord; the noise is added to the piece's bound.
pub const QUADRIC_NOISE_REL: f64 = 1e-12;

/// Bisection steps of an end of [`esee_spans`] (enough for [`ESEE_SPAN_TOL`]).
const SPAN_BISECTION_STEPS: usize = 64;

/// The point `Es(s)`.
fn at(es: [DVec3; 2], s: f64) -> DVec3 {
    es[0] + s * (es[1] - es[0])
}

/// The EsEE line (§6.4) through `Es(s)` meeting the supporting lines of `e1` and `e2`:
/// the intersection of the planes `(Es(s), E1)` and `(Es(s), E2)`, with its origin at
/// `Es(s)`, oriented towards the two edges (the mean of their contact parameters
/// positive) and `through` at the farther contact. `None` when `Es(s)` is on a
/// supporting line, the planes are parallel ([`ESEE_PARALLEL_REL`]) or a value is not
/// finite.
#[must_use]
pub fn esee_line(es: [DVec3; 2], e1: [DVec3; 2], e2: [DVec3; 2], s: f64) -> Option<Line> {
    let p = at(es, s);
    let n1 = (e1[0] - p).cross(e1[1] - p);
    let n2 = (e2[0] - p).cross(e2[1] - p);
    let u = n1.cross(n2);
    let ul = u.length();
    if !(ul > ESEE_PARALLEL_REL * n1.length() * n2.length() && ul.is_finite()) {
        return None;
    }
    oriented_from(p, u / ul, &[e1, e2])
}

/// Whether the EsEE line at `s` exists and passes within ε of both segments (the
/// plain f64 distance of definition 8).
fn meets_both(es: [DVec3; 2], e1: [DVec3; 2], e2: [DVec3; 2], s: f64, eps: f64) -> bool {
    esee_line(es, e1, e2, s).is_some_and(|l| {
        [e1, e2].iter().all(|e| {
            let (d, rr) = segment_line_dist2_scaled(e[0], e[1], l);
            d <= eps * eps * rr
        })
    })
}

/// The parameter where the light edge's supporting line crosses the plane through `q`
/// with normal `n`, when it does.
fn plane_crossing(es: [DVec3; 2], q: DVec3, n: DVec3) -> Option<f64> {
    let den = n.dot(es[1] - es[0]);
    let s = n.dot(q - es[0]) / den;
    (den != 0.0 && s.is_finite()).then_some(s)
}

/// The parameters in `(0, 1)` where the exact meeting changes: the EsEE line passes
/// through an endpoint of one edge (`Es` crosses the plane of that endpoint and the
/// other edge) or becomes parallel to one edge (the correspondence's poles: `Es`
/// crosses the plane through one edge parallel to the other).
fn breakpoints(es: [DVec3; 2], e1: [DVec3; 2], e2: [DVec3; 2]) -> Vec<f64> {
    let mut out = vec![0.0, 1.0];
    for (a, b) in [(e1, e2), (e2, e1)] {
        for q in a {
            out.extend(plane_crossing(es, q, (b[0] - q).cross(b[1] - q)));
        }
        out.extend(plane_crossing(es, b[0], (b[1] - b[0]).cross(a[1] - a[0])));
    }
    out.extend((1..ESEE_SPAN_SAMPLES).map(|i| i as f64 / ESEE_SPAN_SAMPLES as f64));
    out.retain(|s| (0.0..=1.0).contains(s));
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

/// The ranges of `s ∈ [0, 1]` for which the EsEE line through `Es(s)` passes within ε
/// of both segments `e1` and `e2` (not only their lines), increasing and disjoint
/// (§6.4 "Swath enumeration": the swath's extent along the light edge).
///
/// **Method.** Between consecutive exact breakpoints (the line through
/// an endpoint, the line parallel to an edge) the exact answer is constant, and the
/// correspondence `s ↦` contact point is a projectivity, so the set is a union of at
/// most three intervals. The predicate is evaluated at the breakpoints, the midpoints
/// between them and [`ESEE_SPAN_SAMPLES`] uniform samples; each run of accepted samples
/// is an interval whose ends are bisected into the neighbouring rejected samples to
/// [`ESEE_SPAN_TOL`]. The ends returned are accepted parameters.
#[must_use]
pub fn esee_spans(es: [DVec3; 2], e1: [DVec3; 2], e2: [DVec3; 2], eps: f64) -> Vec<[f64; 2]> {
    if ![es, e1, e2].iter().flatten().all(|p| p.is_finite()) || eps.is_nan() || eps < 0.0 {
        return Vec::new();
    }
    let bps = breakpoints(es, e1, e2);
    let mut samples = Vec::with_capacity(2 * bps.len());
    for w in bps.windows(2) {
        samples.push(w[0]);
        samples.push(0.5 * (w[0] + w[1]));
    }
    samples.extend(bps.last());
    let ok: Vec<bool> = samples.iter().map(|&s| meets_both(es, e1, e2, s, eps)).collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < samples.len() {
        if !ok[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i + 1 < samples.len() && ok[i + 1] {
            i += 1;
        }
        let lo = match start.checked_sub(1) {
            Some(j) => bisect(|s| meets_both(es, e1, e2, s, eps), samples[start], samples[j]),
            None => samples[start],
        };
        let hi = match samples.get(i + 1) {
            Some(&f) => bisect(|s| meets_both(es, e1, e2, s, eps), samples[i], f),
            None => samples[i],
        };
        out.push([lo, hi]);
        i += 1;
    }
    out
}

/// The accepted end of the bracket `[good, bad]` (in either order) after bisecting it
/// to [`ESEE_SPAN_TOL`].
fn bisect(pred: impl Fn(f64) -> bool, mut good: f64, mut bad: f64) -> f64 {
    for _ in 0..SPAN_BISECTION_STEPS {
        if (good - bad).abs() <= ESEE_SPAN_TOL {
            break;
        }
        let mid = 0.5 * (good + bad);
        if pred(mid) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    good
}

/// The range of [`esee_spans`] when there is one; the first of them when the swath
/// splits in two along the light edge (a pole of the correspondence inside the edge:
/// [`esee_spans`] has them all); `None` when no line of the swath meets both edges.
#[must_use]
pub fn esee_span(es: [DVec3; 2], e1: [DVec3; 2], e2: [DVec3; 2], eps: f64) -> Option<[f64; 2]> {
    esee_spans(es, e1, e2, eps).first().copied()
}

/// Whether the EsEE swath of `es`, `e1`, `e2` is planar or degenerate (§6.4 "Swath
/// enumeration"): two of the three supporting lines meet or are parallel (within ε:
/// `|det[b − a, d − c, c − a]| ≤ ε |b − a| |d − c|`, distance times the sine of the
/// angle). Then the lines through a point of one meeting the other two form a plane
/// pencil (through the meeting point, or in the common plane), not a regulus; this
/// covers the three lines in one plane and the three through one point.
#[must_use]
pub fn is_planar(es: [DVec3; 2], e1: [DVec3; 2], e2: [DVec3; 2], eps: f64) -> bool {
    let coplanar = |[a, b]: [DVec3; 2], [c, d]: [DVec3; 2]| {
        let (u, w) = (b - a, d - c);
        u.cross(w).dot(c - a).abs() <= eps * u.length() * w.length()
    };
    coplanar(es, e1) || coplanar(es, e2) || coplanar(e1, e2)
}

/// A swath's trace on a receiver plane, as a polyline (§6.5).
#[derive(Clone, Debug, PartialEq)]
pub struct QuadricPolyline {
    /// The points, in increasing light-edge parameter, from `span[0]` to `span[1]`.
    pub points: Vec<DVec3>,
    /// The light-edge parameter of each point.
    pub params: Vec<f64>,
    /// True when `max_points` stopped the refinement before every piece met the
    /// tolerance (the polyline is then coarser than asked).
    pub capped: bool,
}

/// Why [`quadric_polyline`] could not sample.
#[derive(Clone, Debug, PartialEq)]
pub enum QuadricError {
    /// The tolerance is not positive and finite.
    Tolerance(f64),
    /// The span is not an ordered pair of finite values.
    Span([f64; 2]),
    /// The plane's point or normal is not finite, or the normal is zero.
    Plane(DVec3, DVec3),
    /// `max_points` is below 2.
    MaxPoints(usize),
    /// At this parameter the EsEE line does not exist or is parallel to the plane.
    Undefined(f64),
}

/// A piece `[sa, sb]` of the curve with its certified deviation bound.
struct Piece {
    s: [f64; 2],
    ends: [DVec3; 2],
    bound: f64,
}

impl PartialEq for Piece {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Piece {}
impl PartialOrd for Piece {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Piece {
    /// Largest bound first, then the smallest parameter (deterministic).
    fn cmp(&self, o: &Self) -> Ordering {
        self.bound.total_cmp(&o.bound).then(o.s[0].total_cmp(&self.s[0]))
    }
}

/// The trace of the EsEE swath of `es`, `e1`, `e2` for `s ∈ span` on the plane through
/// `plane.0` with normal `plane.1`, sampled adaptively into a polyline whose every
/// chord stays within `tol` of the curve (§6.5: constraints for the mesh), with at most
/// `max_points` points. Deterministic.
///
/// **Density rule.** A piece `[sa, sb]` is evaluated at its quarter points; with `x`
/// the abscissa along the chord and `h` the signed distance from it (in the plane),
/// the trace is a conic arc, convex, so once the samples are monotone in `x` and on
/// one side of the chord, `h` is a concave function of `x` on the piece and lies below
/// the extensions of the secants through neighbouring samples: the largest of those
/// upper bounds bounds the chord's deviation on the piece. A piece
/// whose samples are not monotone or change side gets an infinite bound. The piece of
/// largest bound is halved (in `s`) until every bound is at most `tol` or `max_points`
/// is reached (`capped`). The bound assumes each piece turns by less than a half turn
/// between its samples, which short pieces of a conic away from its points at
/// infinity do; a planar swath gives a straight trace, bound 0, two points.
///
/// # Errors
/// [`QuadricError`] for a bad tolerance, span, plane or `max_points`, or a parameter
/// where the line does not exist or does not cross the plane.
pub fn quadric_polyline(
    es: [DVec3; 2],
    e1: [DVec3; 2],
    e2: [DVec3; 2],
    span: [f64; 2],
    plane: (DVec3, DVec3),
    tol: f64,
    max_points: usize,
) -> Result<QuadricPolyline, QuadricError> {
    check_quadric_inputs(span, plane, tol, max_points)?;
    let trace = |s: f64| trace_point(es, e1, e2, s, plane).ok_or(QuadricError::Undefined(s));
    let piece = |s: [f64; 2], ends: [DVec3; 2]| -> Result<Piece, QuadricError> {
        let q = [0.25, 0.5, 0.75].map(|u| s[0] + u * (s[1] - s[0]));
        let mids = [trace(q[0])?, trace(q[1])?, trace(q[2])?];
        let bound = chord_bound(ends, mids, plane.1);
        Ok(Piece { s, ends, bound })
    };
    let ends = [trace(span[0])?, trace(span[1])?];
    let mut heap = BinaryHeap::from([piece(span, ends)?]);
    let mut done = Vec::new();
    let mut count = 2;
    let mut capped = false;
    while let Some(p) = heap.pop() {
        if p.bound <= tol {
            done.push(p);
            continue;
        }
        let mid = 0.5 * (p.s[0] + p.s[1]);
        if count >= max_points || mid <= p.s[0] || mid >= p.s[1] {
            capped = true;
            done.push(p);
            continue;
        }
        let m = trace(mid)?;
        heap.push(piece([p.s[0], mid], [p.ends[0], m])?);
        heap.push(piece([mid, p.s[1]], [m, p.ends[1]])?);
        count += 1;
    }
    done.sort_by(|a, b| a.s[0].total_cmp(&b.s[0]));
    let mut points: Vec<DVec3> = done.iter().map(|p| p.ends[0]).collect();
    points.extend(done.last().map(|p| p.ends[1]));
    let mut params: Vec<f64> = done.iter().map(|p| p.s[0]).collect();
    params.extend(done.last().map(|p| p.s[1]));
    Ok(QuadricPolyline { points, params, capped })
}

fn check_quadric_inputs(
    span: [f64; 2],
    plane: (DVec3, DVec3),
    tol: f64,
    max_points: usize,
) -> Result<(), QuadricError> {
    if !(tol > 0.0 && tol.is_finite()) {
        return Err(QuadricError::Tolerance(tol));
    }
    if !(span[0].is_finite() && span[1].is_finite() && span[0] <= span[1]) {
        return Err(QuadricError::Span(span));
    }
    if !(plane.0.is_finite() && plane.1.is_finite() && plane.1 != DVec3::ZERO) {
        return Err(QuadricError::Plane(plane.0, plane.1));
    }
    if max_points < 2 {
        return Err(QuadricError::MaxPoints(max_points));
    }
    Ok(())
}

/// The EsEE line at `s` crossing the plane, when both exist.
pub(crate) fn trace_point(
    es: [DVec3; 2],
    e1: [DVec3; 2],
    e2: [DVec3; 2],
    s: f64,
    (q, n): (DVec3, DVec3),
) -> Option<DVec3> {
    let l = esee_line(es, e1, e2, s)?;
    let r = l.dir();
    let den = n.dot(r);
    let p = l.origin + r * (n.dot(q - l.origin) / den);
    (den != 0.0 && p.is_finite()).then_some(p)
}

/// The bound of the curve's deviation from the chord `ends` given three interior
/// samples in order (see [`quadric_polyline`]); infinite when the samples are not
/// monotone along the chord or not on one side of it.
fn chord_bound(ends: [DVec3; 2], mids: [DVec3; 3], normal: DVec3) -> f64 {
    let c = ends[1] - ends[0];
    let len = c.length();
    if len == 0.0 {
        let far = mids.iter().map(|m| m.distance(ends[0])).fold(0.0, f64::max);
        return if far == 0.0 { 0.0 } else { f64::INFINITY };
    }
    let x_dir = c / len;
    let Some(h_dir) = normal.cross(x_dir).try_normalize() else {
        return f64::INFINITY;
    };
    let scale = ends
        .iter()
        .chain(&mids)
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max);
    let noise = QUADRIC_NOISE_REL * scale;
    let xs = mids.map(|m| (m - ends[0]).dot(x_dir));
    // Offsets within the rounding noise count as on the chord.
    let hs = mids
        .map(|m| (m - ends[0]).dot(h_dir))
        .map(|h| if h.abs() <= noise { 0.0 } else { h });
    let monotone = -noise <= xs[0] && xs[0] <= xs[1] + noise && xs[1] <= xs[2] + noise && xs[2] <= len + noise;
    let one_side = hs.iter().all(|h| *h >= 0.0) || hs.iter().all(|h| *h <= 0.0);
    if !(monotone && one_side) {
        return f64::INFINITY;
    }
    let xs = [xs[0].max(0.0), xs[1].max(xs[0]), xs[2].max(xs[1]).min(len)];
    let pts = [
        (0.0, 0.0),
        (xs[0], hs[0].abs()),
        (xs[1], hs[1].abs()),
        (xs[2], hs[2].abs()),
        (len, 0.0),
    ];
    concave_bound(&pts) + noise
}

/// The largest value on `[x_0, x_n]` that a concave function through the points
/// `(x_i, y_i)` (abscissae increasing) can take: on `[x_i, x_{i+1}]` it lies below the
/// extensions of the secants `(x_{i−1}, x_i)` and `(x_{i+1}, x_{i+2})`.
fn concave_bound(pts: &[(f64, f64)]) -> f64 {
    let secant = |i: usize| -> Option<(f64, f64)> {
        let ((x0, y0), (x1, y1)) = (*pts.get(i)?, *pts.get(i + 1)?);
        (x1 > x0).then(|| ((y1 - y0) / (x1 - x0), y0 - x0 * (y1 - y0) / (x1 - x0)))
    };
    let mut best = pts.iter().map(|p| p.1).fold(0.0, f64::max);
    for i in 0..pts.len().saturating_sub(1) {
        let (xa, xb) = (pts[i].0, pts[i + 1].0);
        if xb <= xa {
            continue;
        }
        let left = i.checked_sub(1).and_then(secant);
        let right = secant(i + 1);
        let f = |x: f64| {
            let l = left.map_or(f64::INFINITY, |(m, b)| m * x + b);
            let r = right.map_or(f64::INFINITY, |(m, b)| m * x + b);
            l.min(r)
        };
        let mut cands = vec![f(xa), f(xb)];
        if let (Some((m1, b1)), Some((m2, b2))) = (left, right)
            && m1 != m2
        {
            let x = (b2 - b1) / (m1 - m2);
            if xa < x && x < xb {
                cands.push(f(x));
            }
        }
        best = cands.into_iter().fold(best, f64::max);
    }
    best
}
