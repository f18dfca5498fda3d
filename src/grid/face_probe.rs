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

    /// The key of face `f` for the ray: [`polygon_key`](crate::polygon_key) of its
    /// corners and normal, bit for bit. Kept out of line, so that the probe of a vertex
    /// or an edge stays a short function (one percent fewer instructions per cast).
    #[inline(never)]
    pub(crate) fn probe(&self, f: usize, ray: &ProbeRay, eps: f64) -> Option<f64> {
        if !self.meets_probe_box(f, ray) {
            return None;
        }
        let (sides, normal) = self.face(f);
        polygon_key_sides(ray, sides, normal, eps)
    }

    /// The test that [`FaceRecords::probe`] makes first: whether the ray meets face
    /// `f`'s probe box.
    #[inline(always)]
    pub(crate) fn meets_probe_box(&self, f: usize, ray: &ProbeRay) -> bool {
        let h = &self.heads[f];
        ray.meets_box(h.lo, h.hi)
    }

    /// [`FaceRecords::probe`] for a ray that meets face `f`'s probe box (the same body
    /// after the box test; out of line, for the batches of
    /// [`FatElements::probe_batch`](crate::FatElements::probe_batch)).
    #[inline(never)]
    pub(crate) fn probe_in_box(&self, f: usize, ray: &ProbeRay, eps: f64) -> Option<f64> {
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
/// of [`polygon_key`](crate::polygon_key). Inlined into each caller (the face probe
/// of one element and that of a batch), as it was into the only one before.
#[inline(always)]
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
    let (alpha, beta) = side_dots(o, u, side);
    let margin = eps * side.len;
    if beta == 0.0 {
        return alpha > margin;
    }
    reach.0.is_finite() && reach.1.is_finite() && alpha + beta * reach.0 > margin && alpha + beta * reach.1 > margin
}

/// `(α, β) = (m·(O − a), m·u)`: the ray's line against the plane of side `[a, b]`,
/// `α + β t` being `|b − a|` times the signed distance of the point at `t` inside it.
#[inline]
fn side_dots(o: DVec3, u: DVec3, side: &FaceSide) -> (f64, f64) {
    (side.m.dot(o - side.a), side.m.dot(u))
}

/// The ray's parameters inside the prism over the polygon (each side's plane, pushed
/// out by `eps` times the side's length for `outer`), within `[t0, t1]`.
#[inline]
fn prism_clip_sides<S: Sides + ?Sized>(o: DVec3, u: DVec3, sides: &S, t0: f64, t1: f64, eps: f64) -> Option<PrismClip> {
    let (mut p0, mut p1, mut raised, mut inner_empty) = (t0, t1, false, false);
    let (mut q0, mut q1) = (t0, t1);
    for i in 0..sides.count() {
        let side = sides.side(i);
        let (alpha, beta) = side_dots(o, u, &side);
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

/// Whether the ray's crossing of the polygon's plane at parameter `c` (in `[0, t_max]`)
/// lies inside the polygon: the inner clip of [`prism_clip_sides`] over `[c, c]` with
/// `eps = 0`, decided with its quotients and comparisons, one division per side instead
/// of two. Over an interval of one point the clip keeps its start (and is non-empty)
/// exactly when no side with `β > 0` has `−α/β > c`, none with `β < 0` has `−α/β < c`
/// and none with `β = 0` has `α < 0` (a NaN quotient or `β` is ignored by the clip's
/// comparisons, `f64::min` and `f64::max`, and here); its outer clip, whose quotients
/// `−(α + 0)/β` equal these, is then `[c, c]`, never empty.
#[inline]
fn crossing_inside<S: Sides + ?Sized>(o: DVec3, u: DVec3, sides: &S, c: f64) -> bool {
    let excludes = |i: usize| {
        let (alpha, beta) = side_dots(o, u, &sides.side(i));
        if beta > 0.0 {
            -alpha / beta > c
        } else if beta < 0.0 {
            -alpha / beta < c
        } else {
            alpha < 0.0
        }
    };
    !(0..sides.count()).any(excludes)
}

/// The closest approach of the ray to a convex polygon, on its sides: the answer of
/// [`polygon_closest`](crate::polygon_closest).
pub(crate) fn polygon_closest_sides<S: Sides + ?Sized>(ray: &HalfLine, sides: &S, normal: DVec3) -> (f64, f64) {
    let (o, u, tm) = (ray.origin, ray.dir, ray.t_max);
    let p0 = sides.side(0).a;
    if normal != DVec3::ZERO {
        let h0 = normal.dot(o - p0);
        let hu = normal.dot(u);
        if hu != 0.0 {
            let c = -h0 / hu;
            if c >= 0.0 && c <= tm && crossing_inside(o, u, sides, c) {
                return (key(c), 0.0);
            }
        } else if h0 == 0.0
            && let Some((p, _, _)) = prism_clip_sides(o, u, sides, 0.0, tm, 0.0).and_then(|c| c.inner)
        {
            return (key(p), 0.0);
        }
    }
    closest_off_crossing(ray, sides, normal)
}

/// The closest approach of a ray that does not cross the polygon (or crosses it
/// outside `[0, t_max]`): the nearest of its sides' closest approaches and of the ends
/// of the ray over the polygon.
fn closest_off_crossing<S: Sides + ?Sized>(ray: &HalfLine, sides: &S, normal: DVec3) -> (f64, f64) {
    let tm = ray.t_max;
    let p0 = sides.side(0).a;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::ray_sets::SplitMix64;

    /// The closest approach as computed before [`crossing_inside`]: the crossing's
    /// clip by [`prism_clip_sides`] over `[c, c]`, the reference it must equal.
    fn closest_by_clip(ray: &HalfLine, sides: &CornerSides, normal: DVec3) -> (f64, f64) {
        let (o, u, tm) = (ray.origin, ray.dir, ray.t_max);
        if normal != DVec3::ZERO {
            let p0 = sides.side(0).a;
            let (h0, hu) = (normal.dot(o - p0), normal.dot(u));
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
        // Past the crossing both run the same code.
        closest_off_crossing(ray, sides, normal)
    }

    /// A polygon: a random triangle, a sliver, an axis-aligned square or a triangle
    /// with collinear corners (zero normal).
    fn polygon(k: usize, rng: &mut SplitMix64) -> (Vec<DVec3>, DVec3) {
        let c = rng.in_box(DVec3::ZERO, DVec3::ONE);
        let mut p: Vec<DVec3> = (0..3)
            .map(|_| c + rng.in_box(DVec3::splat(-0.2), DVec3::splat(0.2)))
            .collect();
        match k % 4 {
            1 => p[2] = p[0].lerp(p[1], 0.3) + rng.in_box(DVec3::splat(-1e-9), DVec3::splat(1e-9)),
            2 => {
                p = [(0.0, 0.0), (0.25, 0.0), (0.25, 0.5), (0.0, 0.5)]
                    .map(|(x, y)| c + DVec3::new(x, y, 0.0))
                    .to_vec();
            }
            3 => p[2] = p[0].lerp(p[1], 0.5),
            _ => {}
        }
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        (p, n)
    }

    /// A point of the polygon's plane where the tests are hard: a corner, a point of a
    /// side, moved off it in the plane by a few ulps or by `1e-12` relative, or inside.
    fn target(p: &[DVec3], n: DVec3, rng: &mut SplitMix64) -> DVec3 {
        let i = (rng.next_u64() % p.len() as u64) as usize;
        let (a, b) = (p[i], p[(i + 1) % p.len()]);
        let out = n.cross(b - a).normalize_or_zero();
        let off = [0.0, 1e-16, -1e-16, 1e-12, -1e-12, 1e-3][(rng.next_u64() % 6) as usize];
        match rng.next_u64() % 3 {
            0 => a + out * off,
            1 => a.lerp(b, rng.next_f64()) + out * off,
            _ => p.iter().fold(DVec3::ZERO, |s, &q| s + q) / p.len() as f64,
        }
    }

    /// A ray through `q`: at random, nearly parallel to the plane, in the plane, or
    /// starting or ending on it.
    fn ray_through(q: DVec3, n: DVec3, k: usize, rng: &mut SplitMix64) -> HalfLine {
        let mut d = rng.in_box(DVec3::NEG_ONE, DVec3::ONE).normalize_or(DVec3::X);
        match k % 5 {
            1 => d = (d - n * d.dot(n)) + n * 1e-13,
            2 if n.z.abs() == 1.0 => d.z = 0.0,
            _ => {}
        }
        let s = 0.5 + rng.next_f64();
        match k % 7 {
            0 => HalfLine::new(q, d, s),
            1 => HalfLine::new(q - d * s, d, s),
            _ => HalfLine::new(q - d * s, d, 2.0 * s),
        }
    }

    /// The crossing test of the closest approach gives the clip's answer, bit for bit,
    /// on rays through corners and sides (and a few ulps or `1e-12` off them), nearly
    /// parallel to the face, in its plane, and starting or ending on it; both of its
    /// answers are exercised.
    #[test]
    fn crossing_inside_equals_the_clip() {
        let mut rng = SplitMix64(5);
        let (mut crossed, mut not_crossed) = (0, 0);
        for k in 0..40_000 {
            let (p, n) = polygon(k, &mut rng);
            let q = target(&p, n, &mut rng);
            let ray = ray_through(q, n, k / 4, &mut rng);
            let sides = CornerSides(&p, n);
            let got = polygon_closest_sides(&ray, &sides, n);
            let want = closest_by_clip(&ray, &sides, n);
            assert_eq!(
                (got.0.to_bits(), got.1.to_bits()),
                (want.0.to_bits(), want.1.to_bits()),
                "{p:?} {ray:?}"
            );
            if got.1 == 0.0 && n != DVec3::ZERO {
                crossed += 1;
            } else {
                not_crossed += 1;
            }
        }
        assert!(
            crossed > 10_000 && not_crossed > 10_000,
            "{crossed} crossed, {not_crossed} not"
        );
    }
}
