//! The frame in which a receiver face is meshed (§6.5): an orthonormal basis of the face's
//! plane, the face polygon in it, and the way back to 3D.
//!
//! The 2D coordinates are taken relative to the face's first vertex (small differences
//! keep their low bits) and multiplied by a power of two that brings the face's size to
//! about 1: the scaling is exact, and the coordinates stay far inside the range spade
//! accepts whatever the scene's units.

use glam::{DVec2, DVec3};

/// A face is flat (has no area at f64 precision) when twice its projected area is at most
/// this fraction of its squared diameter. The area is a sum of `n` cross products of
/// differences of size ≤ diameter, each rounded to ½ ulp (≈ 1.1·10⁻¹⁶) of diameter²;
/// 10⁻¹⁴ is about a hundred such roundings, so a face below it has an area that is only
/// noise.
pub const FLAT_FACE_REL: f64 = 1e-14;

/// The plane frame of one face.
#[derive(Clone, Debug)]
pub(crate) struct FacePlane {
    /// The face's first vertex: the origin of the frame.
    pub origin: DVec3,
    /// First axis (unit, in the plane).
    pub u: DVec3,
    /// Second axis (unit, `normal × u`), so that the face's own order is counter-clockwise.
    pub v: DVec3,
    /// The unit Newell normal.
    pub normal: DVec3,
    /// The exact power of two applied to the 2D coordinates.
    pub scale: f64,
    /// The face's corners in 3D, in the face's order.
    pub corners3: Vec<DVec3>,
    /// The corners in scaled 2D coordinates.
    pub corners2: Vec<DVec2>,
    /// The largest distance of a corner to the plane (non-planar faces are legal up to a
    /// load tolerance).
    pub deviation: f64,
    /// The diameter of the corners (3D units).
    pub diameter: f64,
    /// The largest absolute coordinate of the corners.
    pub magnitude: f64,
    /// Whether the face has no area at f64 precision ([`FLAT_FACE_REL`]).
    pub flat: bool,
}

impl FacePlane {
    /// The frame of a polygon. Never panics: a flat or non-finite polygon gets a frame
    /// with `flat` set (and arbitrary axes).
    pub fn new(corners3: Vec<DVec3>) -> FacePlane {
        let origin = corners3.first().copied().unwrap_or(DVec3::ZERO);
        let newell = newell_normal(&corners3);
        let normal = newell.normalize_or_zero();
        let (u, v) = plane_axes(&corners3, normal);
        let diameter = diameter(&corners3);
        let magnitude = corners3.iter().map(|p| p.abs().max_element()).fold(0.0, f64::max);
        let scale = power_of_two_scale(diameter);
        let corners2: Vec<DVec2> = corners3
            .iter()
            .map(|&p| DVec2::new((p - origin).dot(u), (p - origin).dot(v)) * scale)
            .collect();
        let deviation = corners3
            .iter()
            .map(|&p| (p - origin).dot(normal).abs())
            .fold(0.0, f64::max);
        let area2 = polygon_area2(&corners2);
        let finite = corners2.iter().all(|p| p.is_finite()) && diameter.is_finite();
        let flat = !finite
            || normal == DVec3::ZERO
            || corners3.len() < 3
            || area2 <= FLAT_FACE_REL * (diameter * scale).powi(2);
        FacePlane {
            origin,
            u,
            v,
            normal,
            scale,
            corners3,
            corners2,
            deviation,
            diameter,
            magnitude,
            flat,
        }
    }

    /// A 3D point in scaled plane coordinates (its height above the plane is dropped).
    pub fn project(&self, p: DVec3) -> DVec2 {
        let d = p - self.origin;
        DVec2::new(d.dot(self.u), d.dot(self.v)) * self.scale
    }

    /// The distance of a 3D point to the plane.
    pub fn height(&self, p: DVec3) -> f64 {
        (p - self.origin).dot(self.normal).abs()
    }

    /// The 3D point of the plane at scaled coordinates `q`.
    pub fn lift(&self, q: DVec2) -> DVec3 {
        let q = q / self.scale;
        self.origin + self.u * q.x + self.v * q.y
    }

    /// The 3D point at parameter `t` of the face's side `edge` (from corner `edge` to the
    /// next one): points on the border stay exactly on the scene's own edges.
    pub fn lift_on_side(&self, edge: usize, t: f64) -> DVec3 {
        let n = self.corners3.len();
        match (self.corners3.get(edge), self.corners3.get((edge + 1) % n.max(1))) {
            (Some(&a), Some(&b)) => a + (b - a) * t,
            _ => self.origin,
        }
    }
}

/// Twice the vector area of a polygon (Newell's method), accumulated relative to the
/// first vertex so that the differences, not the absolute coordinates, set the precision.
pub(crate) fn newell_normal(points: &[DVec3]) -> DVec3 {
    let Some(&p0) = points.first() else {
        return DVec3::ZERO;
    };
    points.windows(2).skip(1).map(|w| (w[0] - p0).cross(w[1] - p0)).sum()
}

/// Twice the signed area of a 2D polygon (positive when counter-clockwise).
pub(crate) fn polygon_area2(points: &[DVec2]) -> f64 {
    let Some(&p0) = points.first() else {
        return 0.0;
    };
    points.windows(2).skip(1).map(|w| (w[0] - p0).perp_dot(w[1] - p0)).sum()
}

/// In-plane axes: `u` toward the corner farthest from the first one (the best-conditioned
/// direction available), `v = normal × u`.
fn plane_axes(points: &[DVec3], normal: DVec3) -> (DVec3, DVec3) {
    let p0 = points.first().copied().unwrap_or(DVec3::ZERO);
    let far = points.iter().map(|&p| p - p0).fold(DVec3::ZERO, |best, d| {
        if d.length_squared() > best.length_squared() {
            d
        } else {
            best
        }
    });
    let u = (far - normal * far.dot(normal)).normalize_or_zero();
    let u = if u == DVec3::ZERO {
        normal.any_orthonormal_vector()
    } else {
        u
    };
    let u = if u.is_finite() { u } else { DVec3::X };
    (u, normal.cross(u))
}

/// The largest distance between two of the points.
fn diameter(points: &[DVec3]) -> f64 {
    let mut d2 = 0.0f64;
    for (i, a) in points.iter().enumerate() {
        for b in &points[i + 1..] {
            d2 = d2.max(a.distance_squared(*b));
        }
    }
    d2.sqrt()
}

/// The power of two `2^-e` with `2^e ≤ size < 2^(e+1)` (1 for a zero or non-finite size).
/// Multiplying by it is exact.
fn power_of_two_scale(size: f64) -> f64 {
    if !(size.is_finite() && size > 0.0) {
        return 1.0;
    }
    let e = size.log2().floor();
    // |e| ≤ 1100 for finite positive f64; powi of 2 is exact within the normal range.
    let s = 2f64.powi(-(e as i32));
    if s.is_finite() && s > 0.0 { s } else { 1.0 }
}
