//! Small polygon computations shared by the repair and degeneracy passes: Newell
//! normals and best-fit planes, sizes and widths, convexity in the best-fit plane and
//! ear clipping.

use glam::{DVec2, DVec3};

/// Twice the vector area of a polygon (Newell's method): its direction is the normal
/// of the best-fit plane, counter-clockwise vertex order seen from the front.
pub(crate) fn newell_normal(points: &[DVec3]) -> DVec3 {
    let mut n = DVec3::ZERO;
    let c = centroid(points);
    for (i, &a) in points.iter().enumerate() {
        let b = points[(i + 1) % points.len()];
        n += (a - c).cross(b - c);
    }
    n
}

/// The mean of the points.
pub(crate) fn centroid(points: &[DVec3]) -> DVec3 {
    points.iter().copied().sum::<DVec3>() / points.len().max(1) as f64
}

/// The diagonal of the points' bounding box: the size of a face.
pub(crate) fn size(points: &[DVec3]) -> f64 {
    let (lo, hi) = points
        .iter()
        .fold((points[0], points[0]), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    (hi - lo).length()
}

/// The largest distance between two of the points.
pub(crate) fn diameter(points: &[DVec3]) -> f64 {
    let mut d2 = 0.0f64;
    for (i, a) in points.iter().enumerate() {
        for b in &points[i + 1..] {
            d2 = d2.max(a.distance_squared(*b));
        }
    }
    d2.sqrt()
}

/// The distance from `p` to the line through `a` and `b` (to `a` if they coincide).
pub(crate) fn line_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let d = b - a;
    let len = d.length();
    if len == 0.0 {
        p.distance(a)
    } else {
        (p - a).cross(d).length() / len
    }
}

/// The distance from `p` to the polygon `points` (normal `n`, the polygon's vertex order
/// counter-clockwise around it): to its plane where `p` projects inside it, else to its
/// nearest side. A polygon with a zero normal is measured by its sides.
pub(crate) fn polygon_distance(points: &[DVec3], n: DVec3, p: DVec3) -> f64 {
    let count = points.len();
    let len = n.length();
    let inside = len > 0.0
        && (0..count).all(|i| {
            let (a, b) = (points[i], points[(i + 1) % count]);
            (b - a).cross(n).dot(p - a) <= 0.0
        });
    if inside {
        return (p - points[0]).dot(n).abs() / len;
    }
    sides_distance(points, p)
}

/// The distance from `p` to the nearest side of the polygon `points`.
pub(crate) fn sides_distance(points: &[DVec3], p: DVec3) -> f64 {
    let count = points.len();
    (0..count)
        .map(|i| segment_distance(p, points[i], points[(i + 1) % count]))
        .fold(f64::INFINITY, f64::min)
}

/// The distance from `p` to the segment from `a` to `b`.
pub(crate) fn segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let w = b - a;
    let s = ((p - a).dot(w) / w.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
    (a + w * s).distance(p)
}

/// The polygon's width: the smallest, over its sides, of the largest distance of a
/// vertex to the side's line (for a triangle, its smallest height).
pub(crate) fn width(points: &[DVec3]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            points.iter().map(|&p| line_distance(p, a, b)).fold(0.0, f64::max)
        })
        .fold(f64::INFINITY, f64::min)
}

/// A best-fit plane: unit normal (zero if the polygon has no area) and a point on it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Plane {
    pub normal: DVec3,
    pub origin: DVec3,
}

impl Plane {
    /// The best-fit plane of a polygon (Newell normal through the centroid).
    pub fn of_polygon(points: &[DVec3]) -> Plane {
        Plane {
            normal: newell_normal(points).normalize_or_zero(),
            origin: centroid(points),
        }
    }

    /// The unsigned distance of a point to the plane.
    pub fn distance(&self, p: DVec3) -> f64 {
        (p - self.origin).dot(self.normal).abs()
    }

    /// The largest distance of the points to the plane.
    pub fn deviation(&self, points: &[DVec3]) -> f64 {
        points.iter().map(|&p| self.distance(p)).fold(0.0, f64::max)
    }

    /// The points in an orthonormal frame of the plane, counter-clockwise around the normal.
    pub fn project(&self, points: &[DVec3]) -> Vec<DVec2> {
        let u = self.normal.any_orthonormal_vector();
        let v = self.normal.cross(u);
        points
            .iter()
            .map(|&p| DVec2::new((p - self.origin).dot(u), (p - self.origin).dot(v)))
            .collect()
    }
}

/// Whether a counter-clockwise planar polygon is convex and simple: no corner turns
/// clockwise by more than `tolerance` (the sine of the turn, relative to the sides'
/// lengths) and the turns add up to one full turn.
pub(crate) fn is_convex(points: &[DVec2], tolerance: f64) -> bool {
    /// How far from one full turn the sum of the turns may be (radians).
    const TURN_SUM_SLACK: f64 = 1e-6;
    let n = points.len();
    let mut total = 0.0;
    for i in 0..n {
        let e1 = points[(i + 1) % n] - points[i];
        let e2 = points[(i + 2) % n] - points[(i + 1) % n];
        let cross = e1.perp_dot(e2);
        if cross < -tolerance * e1.length() * e2.length() {
            return false;
        }
        total += cross.atan2(e1.dot(e2));
    }
    (total - std::f64::consts::TAU).abs() < TURN_SUM_SLACK
}

/// Ear clipping of a counter-clockwise polygon: `n − 2` triangles of corner indices,
/// counter-clockwise. Where no ear is found (self-intersecting input) the most convex
/// corner is clipped, so the loop always terminates.
pub(crate) fn ear_clip(points: &[DVec2]) -> Vec<[usize; 3]> {
    let mut ring: Vec<usize> = (0..points.len()).collect();
    let mut triangles = Vec::with_capacity(points.len().saturating_sub(2));
    while ring.len() > 3 {
        let m = ring.len();
        let corner = |i: usize| (ring[(i + m - 1) % m], ring[i], ring[(i + 1) % m]);
        let ear = (0..m).find(|&i| is_ear(points, &ring, corner(i))).unwrap_or_else(|| {
            (0..m)
                .max_by(|&i, &j| turn(points, corner(i)).total_cmp(&turn(points, corner(j))))
                .unwrap_or(0)
        });
        let (a, b, c) = corner(ear);
        triangles.push([a, b, c]);
        ring.remove(ear);
    }
    if ring.len() == 3 {
        triangles.push([ring[0], ring[1], ring[2]]);
    }
    triangles
}

/// The turn (cross product) at corner `b` of `a → b → c`.
fn turn(points: &[DVec2], (a, b, c): (usize, usize, usize)) -> f64 {
    (points[b] - points[a]).perp_dot(points[c] - points[b])
}

/// A strictly convex corner whose triangle holds no other remaining corner.
fn is_ear(points: &[DVec2], ring: &[usize], (a, b, c): (usize, usize, usize)) -> bool {
    if turn(points, (a, b, c)) <= 0.0 {
        return false;
    }
    let (pa, pb, pc) = (points[a], points[b], points[c]);
    ring.iter().all(|&k| {
        let p = points[k];
        k == a || k == b || k == c || p == pa || p == pb || p == pc || !in_triangle(p, pa, pb, pc)
    })
}

/// Whether `p` is inside or on the counter-clockwise triangle `abc`.
fn in_triangle(p: DVec2, a: DVec2, b: DVec2, c: DVec2) -> bool {
    (b - a).perp_dot(p - a) >= 0.0 && (c - b).perp_dot(p - b) >= 0.0 && (a - c).perp_dot(p - c) >= 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ear_clip_of_an_l_shape_covers_its_area() {
        let l = [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)].map(|(x, y)| DVec2::new(x, y));
        let tris = ear_clip(&l);
        assert_eq!(tris.len(), 4);
        let area: f64 = tris
            .iter()
            .map(|t| 0.5 * (l[t[1]] - l[t[0]]).perp_dot(l[t[2]] - l[t[0]]))
            .sum();
        assert!((area - 3.0).abs() < 1e-12);
        assert!(!is_convex(&l, 1e-12));
    }

    #[test]
    fn a_pentagram_is_not_convex() {
        let star: Vec<DVec2> = (0..5)
            .map(|i| {
                let a = std::f64::consts::TAU * (2 * i) as f64 / 5.0;
                DVec2::new(a.cos(), a.sin())
            })
            .collect();
        assert!(!is_convex(&star, 1e-12));
        let square = [(0., 0.), (1., 0.), (1., 1.), (0., 1.)].map(|(x, y)| DVec2::new(x, y));
        assert!(is_convex(&square, 1e-12));
    }
}
