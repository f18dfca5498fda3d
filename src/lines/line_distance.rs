//! The distances measured by the elementary ε-tests (definitions 7 and 8), in f64.
//!
//! Both return the squared distance multiplied by `|r|²` (`r` the rounded direction of
//! the line), which the ε-tests compare with `ε² |r|²`: no division, no square root.
//! The base point of the line is whichever of its two defining points is nearer the
//! element, so that the cross products multiply the shortest available vectors.

use glam::DVec3;

use super::Line;

/// `dist²(p, ℓ) · |r|²` and `|r|²`.
#[inline]
#[must_use]
pub fn point_line_dist2_scaled(p: DVec3, line: Line) -> (f64, f64) {
    let r = line.dir();
    let w = (p - base_point(line, p)).cross(r);
    (w.length_squared(), r.length_squared())
}

/// `dist²([a, b], ℓ) · |r|²` and `|r|²`: the squared distance from `a + t(b − a)` to
/// the line is `|w + t m|² / |r|²` with `w = (a − o) × r`, `m = (b − a) × r`; it is
/// minimised over `t ∈ [0, 1]` (definition 8).
#[inline]
#[must_use]
pub fn segment_line_dist2_scaled(a: DVec3, b: DVec3, line: Line) -> (f64, f64) {
    let r = line.dir();
    let o = base_point(line, 0.5 * (a + b));
    let w = (a - o).cross(r);
    let m = (b - a).cross(r);
    let mm = m.length_squared();
    let t = if mm > 0.0 {
        (-w.dot(m) / mm).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((w + t * m).length_squared(), r.length_squared())
}

#[inline]
fn base_point(line: Line, near: DVec3) -> DVec3 {
    let (a, b) = (near - line.origin, near - line.through);
    if a.abs().max_element() <= b.abs().max_element() {
        line.origin
    } else {
        line.through
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    #[test]
    fn distances_on_axis_aligned_cases() {
        let l = Line::new(v(0., 0., 0.), v(2., 0., 0.));
        let (d, rr) = point_line_dist2_scaled(v(5., 3., 4.), l);
        assert_eq!(d / rr, 25.0);
        // Segment crossing above the line at height 2.
        let (d, rr) = segment_line_dist2_scaled(v(1., -1., 2.), v(1., 1., 2.), l);
        assert_eq!(d / rr, 4.0);
        // Segment whose nearest point is an endpoint.
        let (d, rr) = segment_line_dist2_scaled(v(1., 1., 0.), v(1., 5., 0.), l);
        assert_eq!(d / rr, 1.0);
        // Parallel segment.
        let (d, rr) = segment_line_dist2_scaled(v(-7., 0., 3.), v(9., 0., 3.), l);
        assert_eq!(d / rr, 9.0);
    }
}
