//! Axis-aligned box tests for the bounder (report §7.1, "Elements": "the boolean query of
//! intersection between an object and an axis-aligned box") and the slab clip of rays.
//!
//! The element tests are separating-axis tests: they answer `false` only when an axis
//! separates the element from the box, so they never drop a box the element meets. A
//! caller inflates the box (rather than the element) by its radius: `element ⊕ cube(ρ)`
//! contains `element ⊕ ball(ρ)`, so the answer stays conservative for the
//! ρ-neighbourhood of the element.

use glam::DVec3;

/// The parameters `[t0, t1]` for which `origin + t dir` lies in the closed box `[lo, hi]`
/// (whole line, `t ∈ ℝ`), or `None`. A zero component of `dir` keeps the line inside
/// that slab for every `t` or for none.
#[inline]
#[must_use]
pub fn ray_box_span(origin: DVec3, dir: DVec3, lo: DVec3, hi: DVec3) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for axis in 0..3 {
        let (o, u) = (origin[axis], dir[axis]);
        if u == 0.0 {
            if o < lo[axis] || o > hi[axis] {
                return None;
            }
            continue;
        }
        let inv = 1.0 / u;
        let (a, b) = ((lo[axis] - o) * inv, (hi[axis] - o) * inv);
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        t0 = t0.max(a);
        t1 = t1.min(b);
    }
    (t0 <= t1).then_some((t0, t1))
}

/// [`ray_box_span`] with `inv = 1 / dir` given (component-wise, as `DVec3::ONE / dir`):
/// the same answer, without the three divisions.
#[inline]
#[must_use]
pub fn ray_box_meets_inv(origin: DVec3, dir: DVec3, inv: DVec3, lo: DVec3, hi: DVec3) -> bool {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for axis in 0..3 {
        let o = origin[axis];
        if dir[axis] == 0.0 {
            if o < lo[axis] || o > hi[axis] {
                return false;
            }
            continue;
        }
        let (a, b) = ((lo[axis] - o) * inv[axis], (hi[axis] - o) * inv[axis]);
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        t0 = t0.max(a);
        t1 = t1.min(b);
    }
    t0 <= t1
}

/// Whether two closed boxes overlap.
#[inline]
#[must_use]
pub fn boxes_overlap(alo: DVec3, ahi: DVec3, blo: DVec3, bhi: DVec3) -> bool {
    alo.cmple(bhi).all() && blo.cmple(ahi).all()
}

/// Whether the segment `[a, b]` meets the closed box `[lo, hi]`.
#[must_use]
pub fn segment_overlaps_box(a: DVec3, b: DVec3, lo: DVec3, hi: DVec3) -> bool {
    match ray_box_span(a, b - a, lo, hi) {
        Some((t0, t1)) => t0 <= 1.0 && t1 >= 0.0,
        None => false,
    }
}

/// Whether the convex hull of the polygon `points` (with normal `normal`, any length,
/// possibly zero for a degenerate polygon) meets the closed box `[lo, hi]`: the
/// separating-axis test on the three box axes, the normal and the nine-per-edge cross
/// products of the polygon's sides with the box axes.
#[must_use]
pub fn polygon_overlaps_box(points: &[DVec3], normal: DVec3, lo: DVec3, hi: DVec3) -> bool {
    let (plo, phi) = points_bbox(points);
    if !boxes_overlap(plo, phi, lo, hi) {
        return false;
    }
    let center = 0.5 * (lo + hi);
    let half = 0.5 * (hi - lo);
    if normal != DVec3::ZERO && separates(points, normal, center, half) {
        return false;
    }
    for (i, &p) in points.iter().enumerate() {
        let e = points[(i + 1) % points.len()] - p;
        for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
            let n = e.cross(axis);
            if n != DVec3::ZERO && separates(points, n, center, half) {
                return false;
            }
        }
    }
    true
}

/// Whether the axis `n` separates the points from the box of centre `center` and half
/// extents `half`.
#[inline]
fn separates(points: &[DVec3], n: DVec3, center: DVec3, half: DVec3) -> bool {
    let r = half.dot(n.abs());
    let c = center.dot(n);
    let (mut pmin, mut pmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for &p in points {
        let x = p.dot(n);
        pmin = pmin.min(x);
        pmax = pmax.max(x);
    }
    pmin > c + r || pmax < c - r
}

/// The bounding box of a non-empty point set.
#[inline]
#[must_use]
pub fn points_bbox(points: &[DVec3]) -> (DVec3, DVec3) {
    points
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    #[test]
    fn slab_clip_with_zero_components() {
        let (lo, hi) = (v(0., 0., 0.), v(1., 1., 1.));
        assert_eq!(ray_box_span(v(-1., 0.5, 0.5), v(1., 0., 0.), lo, hi), Some((1.0, 2.0)));
        assert_eq!(ray_box_span(v(-1., 1.5, 0.5), v(1., 0., 0.), lo, hi), None);
        // On the boundary plane y = 1: inside (closed box).
        assert_eq!(ray_box_span(v(-1., 1.0, 0.5), v(1., 0., 0.), lo, hi), Some((1.0, 2.0)));
    }

    #[test]
    fn triangle_box_separating_axes() {
        let (lo, hi) = (v(0., 0., 0.), v(1., 1., 1.));
        let tri = [v(2., 0., 0.), v(0., 2., 0.), v(0., 0., 2.)];
        let n = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
        assert!(polygon_overlaps_box(&tri, n, lo, hi));
        // The plane x + y + z = 3.2 passes beyond the corner (1, 1, 1).
        let far = tri.map(|p| p * 1.6);
        assert!(!polygon_overlaps_box(&far, n, lo, hi));
        // Its bounding box overlaps the unit box, only an edge axis separates this one.
        let sliver = [v(1.5, -0.6, 0.5), v(-0.6, 1.5, 0.5), v(1.6, -0.5, 0.6)];
        let n = (sliver[1] - sliver[0]).cross(sliver[2] - sliver[0]);
        assert!(!polygon_overlaps_box(&sliver, n, v(0.0, 0.0, 0.0), v(0.4, 0.4, 1.0)));
        assert!(segment_overlaps_box(v(-1., -1., 0.5), v(2., 2., 0.5), lo, hi));
        assert!(!segment_overlaps_box(v(-1., 0.5, 0.5), v(-0.1, 0.5, 0.5), lo, hi));
    }
}
