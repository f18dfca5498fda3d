//! The plain-f64 ε-tests of a fat ray against one element, and the keys that order the
//! hits along the ray (report §7.1: "a ray is cast in the structure and returns the
//! elements it successively hit"; §7 "Basic Geometric Algorithms").
//!
//! The ray is the segment `{O + t u : 0 ≤ t ≤ t_max}` of a half-line; an element is hit
//! when its distance to that segment is at most ε. The key of a hit is
//!
//! * a vertex or an edge: the ray parameter of the closest approach;
//! * a face: the first parameter at which the ray enters the ε-neighbourhood of the face
//!   (the ε-slab over the polygon, the ε-cylinders of its edges and the ε-balls of its
//!   vertices; computed with the plane, [`ray_capsule`](crate::ray_capsule)
//!   and [`ray_sphere`](crate::ray_sphere) code).
//!
//! In every case the point `O + key·u` lies within ε of the element, hence inside its
//! ε-inflated box: the property the grid's ordered release relies on.

use super::face_probe::CornerSides;
use super::homogeneous::unit_scale;
use glam::DVec3;

/// A half-line `origin + t dir`, `0 ≤ t ≤ t_max` (`t_max` may be `+∞`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfLine {
    /// Its source.
    pub origin: DVec3,
    /// Its direction (any non-zero length; parameters are in units of it).
    pub dir: DVec3,
    /// The last parameter, `≥ 0`.
    pub t_max: f64,
}

impl HalfLine {
    /// The half-line from `origin` along `dir` up to `t_max`.
    #[must_use]
    pub fn new(origin: DVec3, dir: DVec3, t_max: f64) -> HalfLine {
        HalfLine { origin, dir, t_max }
    }

    /// The segment from `a` to `b` (`t ∈ [0, 1]`).
    #[must_use]
    pub fn segment(a: DVec3, b: DVec3) -> HalfLine {
        HalfLine {
            origin: a,
            dir: b - a,
            t_max: 1.0,
        }
    }

    /// The point at parameter `t`.
    #[inline]
    #[must_use]
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

/// A half-line prepared for many probes: its reciprocal direction, `|dir|²`, and the
/// direction scaled to unit size by a power of two for the homogeneous ray–sphere and
/// ray–cylinder code. `t_max` must be finite (a cast clips it to the elements' box).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeRay {
    /// The half-line.
    pub line: HalfLine,
    /// `1 / dir`, component-wise (infinite for zero components).
    pub inv_dir: DVec3,
    /// `|dir|²`.
    pub dir_len2: f64,
    pub(super) unit: DVec3,
    pub(super) scale: f64,
    /// Whether [`ProbeRay::box_entry`] may take its straight-line form
    /// ([`ProbeRay::box_entry_regular`]): the origin, `t_max` and every component of `dir`
    /// and of its reciprocal finite and non-zero (`dir`), so that no slab parameter is a
    /// NaN.
    regular: bool,
}

impl ProbeRay {
    /// Prepares `line`.
    #[must_use]
    pub fn new(line: HalfLine) -> ProbeRay {
        let scale = unit_scale(line.dir);
        let inv_dir = DVec3::ONE / line.dir;
        let regular = line.origin.is_finite()
            && line.t_max.is_finite()
            && line.dir.is_finite()
            && inv_dir.is_finite()
            && line.dir.cmpne(DVec3::ZERO).all();
        ProbeRay {
            line,
            inv_dir,
            dir_len2: line.dir.length_squared(),
            unit: line.dir * scale,
            scale,
            regular,
        }
    }

    /// Whether the line's origin, `t_max` and every component of its direction and of
    /// the reciprocal are finite and non-zero (the direction), so that no slab parameter
    /// `(c − origin) · inv_dir` of a box without NaNs is a NaN.
    #[inline]
    #[must_use]
    pub fn is_regular(&self) -> bool {
        self.regular
    }

    /// Whether the segment `[0, t_max]` meets the closed box `[lo, hi]`.
    #[inline]
    #[must_use]
    pub fn meets_box(&self, lo: DVec3, hi: DVec3) -> bool {
        self.box_entry(lo, hi).is_some()
    }

    /// The first parameter of `[0, t_max]` in the closed box `[lo, hi]`, if any (a zero
    /// entry may come as `-0.0` or `+0.0`). The box must hold no NaN.
    #[inline]
    #[must_use]
    pub fn box_entry(&self, lo: DVec3, hi: DVec3) -> Option<f64> {
        if self.regular {
            self.box_entry_regular(lo, hi)
        } else {
            self.box_entry_general(lo, hi)
        }
    }

    /// [`ProbeRay::box_entry`] for a regular ray, each slab's two parameters ordered by
    /// one comparison and a swap ([`ProbeRay::box_entry_slabs`]).
    #[inline]
    fn box_entry_regular(&self, lo: DVec3, hi: DVec3) -> Option<f64> {
        self.box_entry_slabs(lo, hi, ordered)
    }

    /// [`ProbeRay::box_entry`] with each slab's two parameters ordered as a minimum and a
    /// maximum (two branch-free instructions) instead of one comparison and a swap: the
    /// same answer (up to the sign of a zero entry), and the form that suits a tree
    /// walk, which tests two boxes per node whose slabs are entered in no predictable
    /// order; the BVH baseline's node test ([`BvhBaseline`](crate::BvhBaseline)). The
    /// grid's face probes keep [`ProbeRay::box_entry`], which is cheaper there.
    #[inline]
    #[must_use]
    pub fn box_entry_min_max(&self, lo: DVec3, hi: DVec3) -> Option<f64> {
        if self.regular {
            self.box_entry_slabs(lo, hi, |a, b| (smaller(a, b), larger(a, b)))
        } else {
            self.box_entry_general(lo, hi)
        }
    }

    /// The box entry of a regular ray, without branches on the axes, each slab's two
    /// parameters put in increasing order by `order`: every slab parameter
    /// `(lo − o) · (1/u)` is a product of a non-NaN number and a finite non-zero one,
    /// never a NaN, so the comparisons below pick the same minima and maxima as
    /// `f64::min` and `f64::max` in [`ProbeRay::box_entry_general`] (up to the sign of
    /// a zero, which compares equal), over the axes in any order.
    #[inline(always)]
    fn box_entry_slabs(&self, lo: DVec3, hi: DVec3, order: impl Fn(f64, f64) -> (f64, f64)) -> Option<f64> {
        let (o, inv) = (self.line.origin, self.inv_dir);
        let (x0, x1) = order((lo.x - o.x) * inv.x, (hi.x - o.x) * inv.x);
        let (y0, y1) = order((lo.y - o.y) * inv.y, (hi.y - o.y) * inv.y);
        let (z0, z1) = order((lo.z - o.z) * inv.z, (hi.z - o.z) * inv.z);
        let t0 = larger(larger(0.0, x0), larger(y0, z0));
        let t1 = smaller(smaller(self.line.t_max, x1), smaller(y1, z1));
        (t0 <= t1).then_some(t0)
    }

    /// [`ProbeRay::box_entry`] for any ray: per axis, a zero component keeps the line in
    /// that slab for every parameter or for none.
    #[inline]
    pub(crate) fn box_entry_general(&self, lo: DVec3, hi: DVec3) -> Option<f64> {
        let (o, u) = (self.line.origin, self.line.dir);
        let (mut t0, mut t1) = (0.0f64, self.line.t_max);
        for a in 0..3 {
            if u[a] == 0.0 {
                if o[a] < lo[a] || o[a] > hi[a] {
                    return None;
                }
                continue;
            }
            let (x, y) = ((lo[a] - o[a]) * self.inv_dir[a], (hi[a] - o[a]) * self.inv_dir[a]);
            t0 = t0.max(x.min(y));
            t1 = t1.min(x.max(y));
        }
        (t0 <= t1).then_some(t0)
    }
}

impl std::ops::Deref for ProbeRay {
    type Target = HalfLine;

    fn deref(&self) -> &HalfLine {
        &self.line
    }
}

/// `(a, b)` in increasing order (for numbers that are not NaN).
#[inline]
fn ordered(a: f64, b: f64) -> (f64, f64) {
    if a < b { (a, b) } else { (b, a) }
}

/// The larger of two numbers that are not NaN (one instruction, where `f64::max` needs
/// the NaN cases).
#[inline]
fn larger(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// The smaller of two numbers that are not NaN.
#[inline]
fn smaller(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

/// `t` as a key: positive values as they are, anything else (including `-0.0`) as `+0.0`,
/// so that keys compare by their bit patterns.
#[inline]
#[must_use]
pub(crate) fn key(t: f64) -> f64 {
    if t > 0.0 { t } else { 0.0 }
}

/// The closest approach of the ray (clamped to `[0, t_max]`) to `p`: `(t, dist²)`.
#[inline]
#[must_use]
pub fn point_closest(ray: &HalfLine, p: DVec3) -> (f64, f64) {
    let (o, u) = (ray.origin, ray.dir);
    let op = p - o;
    let w = u.dot(u);
    let t = (op.dot(u) / w).clamp(0.0, ray.t_max);
    let t = key(t);
    let d = if t > 0.0 && t < ray.t_max {
        op.cross(u).length_squared() / w
    } else {
        (o + u * t - p).length_squared()
    };
    (t, d)
}

/// The key of a vertex `p`: its closest approach, when within `eps`. A point farther
/// than `eps` from the whole line is rejected first, without a division.
#[inline]
#[must_use]
pub fn point_key(ray: &ProbeRay, p: DVec3, eps: f64) -> Option<f64> {
    if point_line_far(ray, p, eps * eps) {
        return None;
    }
    point_key_near(ray, p, eps)
}

/// The rejection that [`point_key`] makes first: whether `p` is farther than ε from
/// the ray's whole line, `|(p − O) × u|² > ε² |u|²` (`eps2` = `eps * eps`).
#[inline(always)]
pub(crate) fn point_line_far(ray: &ProbeRay, p: DVec3, eps2: f64) -> bool {
    let c = (p - ray.origin).cross(ray.dir);
    c.length_squared() > eps2 * ray.dir_len2
}

/// [`point_key`] past its rejection by [`point_line_far`].
#[inline]
pub(crate) fn point_key_near(ray: &ProbeRay, p: DVec3, eps: f64) -> Option<f64> {
    let (t, d2) = point_closest(ray, p);
    (d2 <= eps * eps).then_some(t)
}

/// The closest approach of the ray (clamped to `[0, t_max]`, finite) to the segment
/// `[a, b]`: `(t, s, dist²)` with `s ∈ [0, 1]` the parameter on the segment (Ericson's
/// clamped closest points of two segments; for parallel segments one of the closest
/// pairs).
#[must_use]
pub fn segment_closest(ray: &HalfLine, a: DVec3, b: DVec3) -> (f64, f64, f64) {
    let (o, u, tm) = (ray.origin, ray.dir, ray.t_max);
    let e = b - a;
    let w0 = o - a;
    let (aa, bb, cc) = (u.dot(u), u.dot(e), e.dot(e));
    let (d, f) = (u.dot(w0), e.dot(w0));
    let denom = u.cross(e).length_squared();
    let mut t = if denom > 0.0 {
        ((bb * f - cc * d) / denom).clamp(0.0, tm)
    } else {
        0.0
    };
    let mut s = (bb * t + f) / cc;
    if s < 0.0 {
        s = 0.0;
        t = (-d / aa).clamp(0.0, tm);
    } else if s > 1.0 {
        s = 1.0;
        t = ((bb - d) / aa).clamp(0.0, tm);
    }
    let t = key(t);
    (t, s, (o + u * t - (a + e * s)).length_squared())
}

/// The key of an edge `[a, b]`: its closest approach, when within `eps`. A segment
/// whose line is farther than `eps` from the ray's line is rejected first, without a
/// division: `((o − a)·n)² > ε² |n|²` with `n = dir × (b − a)`.
#[inline]
#[must_use]
pub fn segment_key(ray: &ProbeRay, a: DVec3, b: DVec3, eps: f64) -> Option<f64> {
    if segment_lines_far(ray, a, b, eps * eps) {
        return None;
    }
    segment_key_near(ray, a, b, eps)
}

/// The rejection that [`segment_key`] makes first: whether the line of `[a, b]` is
/// farther than ε from the ray's line, `((O − a)·n)² > ε² |n|²` with `n = u × (b − a)`
/// (`eps2` = `eps * eps`).
#[inline(always)]
pub(crate) fn segment_lines_far(ray: &ProbeRay, a: DVec3, b: DVec3, eps2: f64) -> bool {
    let n = ray.dir.cross(b - a);
    let s = (ray.origin - a).dot(n);
    s * s > eps2 * n.length_squared()
}

/// [`segment_key`] past its rejection by [`segment_lines_far`].
#[inline]
pub(crate) fn segment_key_near(ray: &ProbeRay, a: DVec3, b: DVec3, eps: f64) -> Option<f64> {
    let (t, _, d2) = segment_closest(ray, a, b);
    (d2 <= eps * eps).then_some(t)
}

/// The key of a convex polygon (unit `normal` following the vertex order, or zero for a
/// degenerate polygon, then only its sides count): the first parameter in `[0, t_max]`
/// at which the ray is within `eps` of the polygon, when there is one.
///
/// The ε-neighbourhood is the union of the prism `{|h| ≤ ε, projection inside}` (`h` the
/// height over the plane of `points[0]`) and of the capsules of the sides. It lies in the
/// ε-slab and in every side's half-space pushed out by ε: clipping the ray by those
/// (Cyrus–Beck) rejects most misses at once. When the slab's entry is already inside the
/// prism it is the key; otherwise the capsules of the sides that the clipped ray comes
/// within ε of (in the plane) decide. The polygon's box grown by `eps` is tested first (by the
/// general slab test of [`ProbeRay`], the reference of its straight-line form).
#[must_use]
pub fn polygon_key(ray: &ProbeRay, points: &[DVec3], normal: DVec3, eps: f64) -> Option<f64> {
    let (lo, hi) = polygon_probe_box(points, eps);
    ray.box_entry_general(lo, hi)?;
    polygon_key_in_box(ray, points, normal, eps)
}

/// The box that [`polygon_key`] tests first: the polygon's box grown by `eps`. A caller
/// that keeps it (computed here, hence bit for bit the same) can test it itself and
/// call [`polygon_key_in_box`] for the rest.
#[inline]
#[must_use]
pub(crate) fn polygon_probe_box(points: &[DVec3], eps: f64) -> (DVec3, DVec3) {
    let (lo, hi) = super::box_overlap::points_bbox(points);
    (lo - DVec3::splat(eps), hi + DVec3::splat(eps))
}

/// [`polygon_key`] for a ray known to meet [`polygon_probe_box`]: the same answer.
#[must_use]
pub(crate) fn polygon_key_in_box(ray: &ProbeRay, points: &[DVec3], normal: DVec3, eps: f64) -> Option<f64> {
    super::face_probe::polygon_key_sides(ray, &CornerSides(points, normal), normal, eps)
}

/// The parameters for which the line is within `eps` of the plane through `p0` with unit
/// normal `n`: `None` when never, `(-∞, +∞)` when always.
#[inline]
pub(super) fn slab(o: DVec3, u: DVec3, p0: DVec3, n: DVec3, eps: f64) -> Option<(f64, f64)> {
    let h0 = n.dot(o - p0);
    let hu = n.dot(u);
    if hu == 0.0 {
        return (h0.abs() <= eps).then_some((f64::NEG_INFINITY, f64::INFINITY));
    }
    let (a, b) = ((-eps - h0) / hu, (eps - h0) / hu);
    Some(if a <= b { (a, b) } else { (b, a) })
}

/// The clip of a slab interval by the side planes of a polygon.
pub(super) struct PrismClip {
    /// By the side planes themselves: `(start, end, whether the start moved)`, or `None`.
    pub(super) inner: Option<(f64, f64, bool)>,
    /// By the side planes pushed out by ε (non-empty).
    pub(super) outer: (f64, f64),
}

/// The closest approach of the ray (clamped to `[0, t_max]`, finite) to a convex
/// polygon: `(t, dist²)`, the first such parameter when the ray crosses or lies on the
/// polygon.
#[must_use]
pub fn polygon_closest(ray: &HalfLine, points: &[DVec3], normal: DVec3) -> (f64, f64) {
    super::face_probe::polygon_closest_sides(ray, &CornerSides(points, normal), normal)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    #[test]
    fn keys_of_simple_configurations() {
        let ray = ProbeRay::new(HalfLine::new(v(0., 0., 10.), v(0., 0., -1.), 20.0));
        let eps = 0.1;
        assert_eq!(point_key(&ray, v(0.05, 0., 3.), eps), Some(7.0));
        assert_eq!(point_key(&ray, v(0.2, 0., 3.), eps), None);
        // Behind the source: closest approach is the source itself.
        assert_eq!(point_key(&ray, v(0.0, 0.05, 10.05), eps), Some(0.0));
        assert_eq!(segment_key(&ray, v(-1., 0.05, 2.), v(1., 0.05, 2.), eps), Some(8.0));
        // A square crossing the ray at z = 1, orthogonal: the key is the slab entry.
        let sq = [v(-1., -1., 1.), v(1., -1., 1.), v(1., 1., 1.), v(-1., 1., 1.)];
        let k = polygon_key(&ray, &sq, v(0., 0., 1.), eps).unwrap();
        assert!((k - 8.9).abs() < 1e-12, "{k}");
        assert_eq!(polygon_closest(&ray, &sq, v(0., 0., 1.)), (9.0, 0.0));
        // The same square moved aside: the ray passes 0.05 from its side x = 1 edge.
        let side = sq.map(|p| p + v(-1.05, 0., 0.));
        let k = polygon_key(&ray, &side, v(0., 0., 1.), eps).unwrap();
        let expect = 9.0 - (eps * eps - 0.05 * 0.05).sqrt();
        assert!((k - expect).abs() < 1e-12, "{k} vs {expect}");
        let (t, d2) = polygon_closest(&ray, &side, v(0., 0., 1.));
        assert!((t - 9.0).abs() < 1e-12 && (d2 - 0.0025).abs() < 1e-15);
        assert_eq!(
            polygon_key(&ray, &sq.map(|p| p + v(-2.2, 0., 0.)), v(0., 0., 1.), eps),
            None
        );
    }
}
