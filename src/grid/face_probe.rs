//! The faces of [`SceneElements`](crate::SceneElements) laid out for the fat-ray probes
//! (report §7.1, "Elements"; the ε-tests of §7 "Basic Geometric Algorithms").
//!
//! The ε-test of a convex polygon ([`polygon_key`](crate::polygon_key)) clips the ray by
//! the plane of every side orthogonal to the polygon, whose inward normal is
//! `m = n × (b − a)`, pushed out by `ε |b − a|`; the stand-in blocker's closest approach
//! ([`polygon_closest`](crate::polygon_closest)) clips by the same planes. Both
//! computed `m` and the square root `|b − a|` again for every ray; the faces' records
//! here keep them, computed once per side by the very same operations, and one body of
//! each test ([`Sides`]) runs on the records or on sides computed from the corners, so
//! that both give the same bits (a unit test compares them on many rays, among them
//! rays grazing the ε-neighbourhoods).
//! A face's record starts with the box its probe tests first, then its normal, so that
//! a ray missing the box reads one record of 80 bytes.

use super::fat_probe::{HalfLine, PrismClip, ProbeRay, key, polygon_probe_box, segment_closest, slab};
use super::ray_cylinder::ray_capsule_unit;
use glam::DVec3;

/// One side `[a, b]` of a face (`b` the corner of the next side): `a`, the inward normal
/// `m = n × (b − a)` of the side's plane (`n` the face's unit normal) and `|b − a|`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FaceSide {
    a: DVec3,
    m: DVec3,
    len: f64,
}

/// A face as the probes read it: the probe box ([`polygon_probe_box`]), the unit
/// normal (zero for a face without area), and where its sides are.
#[derive(Clone, Copy, Debug, PartialEq)]
struct FaceHead {
    lo: DVec3,
    hi: DVec3,
    normal: DVec3,
    start: u32,
    count: u32,
}

/// The probe records of the faces, in index order.
#[derive(Debug, Default)]
pub(crate) struct FaceRecords {
    heads: Vec<FaceHead>,
    sides: Vec<FaceSide>,
}

impl FaceRecords {
    /// Appends the face with corners `points` (at least one) and unit normal `normal`,
    /// for rays of radius `eps`.
    pub(crate) fn push(&mut self, points: &[DVec3], normal: DVec3, eps: f64) {
        let (lo, hi) = polygon_probe_box(points, eps);
        let start = self.sides.len() as u32;
        self.sides
            .extend((0..points.len()).map(|i| FaceSide::of(points, normal, i)));
        self.heads.push(FaceHead {
            lo,
            hi,
            normal,
            start,
            count: points.len() as u32,
        });
    }

    /// The sides and the normal of face `f`.
    #[inline]
    fn face(&self, f: usize) -> (&[FaceSide], DVec3) {
        let h = &self.heads[f];
        (&self.sides[h.start as usize..(h.start + h.count) as usize], h.normal)
    }

    /// One number of face `f`'s record, read ahead of its probe.
    #[inline]
    pub(crate) fn touch(&self, f: usize) -> f64 {
        self.heads[f].lo.x
    }

    /// The key of face `f` for the ray: [`polygon_key`](crate::polygon_key) of its
    /// corners and normal, bit for bit. Kept out of line, so that the probe of a vertex
    /// or an edge stays a short function (one percent fewer instructions per cast).
    #[inline(never)]
    pub(crate) fn probe(&self, f: usize, ray: &ProbeRay, eps: f64) -> Option<f64> {
        let h = &self.heads[f];
        if !ray.meets_box(h.lo, h.hi) {
            return None;
        }
        let (sides, normal) = self.face(f);
        polygon_key_sides(ray, sides, normal, eps)
    }

    /// The closest approach of the ray to face `f`: [`polygon_closest`](crate::polygon_closest)
    /// of its corners and normal, bit for bit.
    #[inline]
    pub(crate) fn closest(&self, f: usize, ray: &HalfLine) -> (f64, f64) {
        let (sides, normal) = self.face(f);
        polygon_closest_sides(ray, sides, normal)
    }
}

impl FaceSide {
    /// Side `i` of the polygon `points` with unit normal `normal`, computed as
    /// [`FaceRecords::push`] does.
    #[inline]
    pub(crate) fn of(points: &[DVec3], normal: DVec3, i: usize) -> FaceSide {
        let a = points[i];
        let e = points[(i + 1) % points.len()] - a;
        FaceSide {
            a,
            m: normal.cross(e),
            len: e.length(),
        }
    }
}

/// The sides of a face, kept in its record or computed from its corners on demand
/// (the general [`polygon_key`](crate::polygon_key) and
/// [`polygon_closest`](crate::polygon_closest)): one body of the tests for both.
pub(crate) trait Sides {
    /// The number of sides (corners).
    fn count(&self) -> usize;
    /// Side `i`.
    fn side(&self, i: usize) -> FaceSide;
    /// The corner after side `i`'s first one.
    #[inline]
    fn next_corner(&self, i: usize) -> DVec3 {
        self.side(if i + 1 == self.count() { 0 } else { i + 1 }).a
    }
}

impl Sides for [FaceSide] {
    #[inline]
    fn count(&self) -> usize {
        self.len()
    }
    #[inline]
    fn side(&self, i: usize) -> FaceSide {
        self[i]
    }
}

/// The sides of a polygon given by its corners and unit normal.
pub(crate) struct CornerSides<'a>(pub(crate) &'a [DVec3], pub(crate) DVec3);

impl Sides for CornerSides<'_> {
    #[inline]
    fn count(&self) -> usize {
        self.0.len()
    }
    #[inline]
    fn side(&self, i: usize) -> FaceSide {
        FaceSide::of(self.0, self.1, i)
    }
    #[inline]
    fn next_corner(&self, i: usize) -> DVec3 {
        self.0[(i + 1) % self.0.len()]
    }
}

/// The ε-test of a convex polygon whose probe box the ray meets, on its sides: the key
/// of [`polygon_key`](crate::polygon_key).
pub(crate) fn polygon_key_sides<S: Sides + ?Sized>(ray: &ProbeRay, sides: &S, normal: DVec3, eps: f64) -> Option<f64> {
    let (o, u, tm) = (ray.origin, ray.dir, ray.t_max);
    let mut span = (f64::INFINITY, f64::NEG_INFINITY);
    let mut reach = (f64::NEG_INFINITY, f64::INFINITY);
    let flat = normal != DVec3::ZERO;
    if flat {
        let (t0, t1) = slab(o, u, sides.side(0).a, normal, eps)?;
        if t1 < 0.0 || t0 > tm {
            return None;
        }
        let clip = prism_clip_sides(o, u, sides, t0, t1, eps)?;
        if clip.outer.1 < 0.0 || clip.outer.0 > tm {
            return None;
        }
        if let Some((p0, p1, raised)) = clip.inner {
            if !raised && p1 >= 0.0 {
                return Some(key(p0));
            }
            span = (p0, p1);
        }
        reach = (clip.outer.0.max(0.0), clip.outer.1.min(tm));
    }
    let (scale, su) = (ray.scale, ray.unit);
    for i in 0..sides.count() {
        let side = sides.side(i);
        if flat && side_out_of_reach(o, u, &side, reach, eps) {
            continue;
        }
        if let Some(s) = ray_capsule_unit(o, su, side.a, sides.next_corner(i), eps) {
            span = (span.0.min(s.enter.value() * scale), span.1.max(s.exit.value() * scale));
        }
    }
    (span.0 <= span.1 && span.1 >= 0.0 && span.0 <= tm).then(|| key(span.0))
}

/// Whether the ray, over `reach` (the part of `[0, t_max]` that can be within ε),
/// stays at least `eps` inside the line of the side in the plane, so that the side's
/// capsule cannot be met there.
#[inline]
fn side_out_of_reach(o: DVec3, u: DVec3, side: &FaceSide, reach: (f64, f64), eps: f64) -> bool {
    let (alpha, beta) = (side.m.dot(o - side.a), side.m.dot(u));
    let margin = eps * side.len;
    if beta == 0.0 {
        return alpha > margin;
    }
    reach.0.is_finite() && reach.1.is_finite() && alpha + beta * reach.0 > margin && alpha + beta * reach.1 > margin
}

/// The ray's parameters inside the prism over the polygon (each side's plane, pushed
/// out by `eps` times the side's length for `outer`), within `[t0, t1]`.
#[inline]
fn prism_clip_sides<S: Sides + ?Sized>(o: DVec3, u: DVec3, sides: &S, t0: f64, t1: f64, eps: f64) -> Option<PrismClip> {
    let (mut p0, mut p1, mut raised, mut inner_empty) = (t0, t1, false, false);
    let (mut q0, mut q1) = (t0, t1);
    for i in 0..sides.count() {
        let side = sides.side(i);
        let alpha = side.m.dot(o - side.a);
        let beta = side.m.dot(u);
        let slack = eps * side.len;
        if beta == 0.0 {
            inner_empty |= alpha < 0.0;
            if alpha < -slack {
                return None;
            }
            continue;
        }
        let (t, t_out) = (-alpha / beta, -(alpha + slack) / beta);
        if beta > 0.0 {
            if t > p0 {
                p0 = t;
                raised = true;
            }
            q0 = q0.max(t_out);
        } else {
            p1 = p1.min(t);
            q1 = q1.min(t_out);
        }
    }
    if q0 > q1 {
        return None;
    }
    let inner = (!inner_empty && p0 <= p1).then_some((p0, p1, raised));
    Some(PrismClip { inner, outer: (q0, q1) })
}

/// The closest approach of the ray to a convex polygon, on its sides: the answer of
/// [`polygon_closest`](crate::polygon_closest).
pub(crate) fn polygon_closest_sides<S: Sides + ?Sized>(ray: &HalfLine, sides: &S, normal: DVec3) -> (f64, f64) {
    let (o, u, tm) = (ray.origin, ray.dir, ray.t_max);
    let p0 = sides.side(0).a;
    if normal != DVec3::ZERO {
        let h0 = normal.dot(o - p0);
        let hu = normal.dot(u);
        let crossing = if hu != 0.0 {
            Some((-h0 / hu, -h0 / hu))
        } else {
            (h0 == 0.0).then_some((0.0, tm))
        };
        if let Some((c0, c1)) = crossing.filter(|&(c0, c1)| c1 >= 0.0 && c0 <= tm) {
            let clip = prism_clip_sides(o, u, sides, c0.max(0.0), c1.min(tm), 0.0);
            if let Some((p, _, _)) = clip.and_then(|c| c.inner) {
                return (key(p), 0.0);
            }
        }
    }
    let mut best = (f64::INFINITY, f64::INFINITY);
    let mut consider = |t: f64, d2: f64| {
        if d2 < best.1 || (d2 == best.1 && t < best.0) {
            best = (t, d2);
        }
    };
    for i in 0..sides.count() {
        let (t, _, d2) = segment_closest(ray, sides.side(i).a, sides.next_corner(i));
        consider(t, d2);
    }
    if normal != DVec3::ZERO {
        for t in [0.0, tm] {
            let p = ray.at(t);
            let h = normal.dot(p - p0);
            if (0..sides.count())
                .map(|i| sides.side(i))
                .all(|s| s.m.dot(p - s.a) >= 0.0)
            {
                consider(t, h * h);
            }
        }
    }
    best
}
