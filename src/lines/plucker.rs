//! Plücker coordinates (appendix A) on glam's `DVec3`.

use glam::DVec3;

/// A query line through two distinct points, `origin` and `through`.
///
/// The two points are the line's exact definition: every exact predicate reads them
/// as given, so a line built from f64 points is the same line for the f64 engine and
/// for the exact oracle. The direction is `through − origin`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Line {
    /// The first point (a light's position, a ray's source).
    pub origin: DVec3,
    /// A second, distinct point of the line.
    pub through: DVec3,
}

impl Line {
    /// The line through `origin` and `through`.
    #[inline]
    #[must_use]
    pub fn new(origin: DVec3, through: DVec3) -> Line {
        Line { origin, through }
    }

    /// The direction `through − origin`, rounded to f64.
    #[inline]
    #[must_use]
    pub fn dir(self) -> DVec3 {
        self.through - self.origin
    }

    /// Whether the two points are distinct and finite, so that the line exists.
    #[inline]
    #[must_use]
    pub fn is_valid(self) -> bool {
        self.origin.is_finite() && self.through.is_finite() && self.origin != self.through
    }

    /// Its Plücker coordinates.
    #[inline]
    #[must_use]
    pub fn plucker(self) -> PluckerLine {
        PluckerLine::from_points(self.origin, self.through)
    }
}

/// A plane `n · x = d`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// The normal (unit for the formulas of appendix A that say so).
    pub normal: DVec3,
    /// The signed distance to the origin times `|normal|`.
    pub d: f64,
}

impl Plane {
    /// The plane through three points, with a unit normal following the right-hand
    /// rule; `None` when the points are (numerically) collinear.
    #[must_use]
    pub fn through(a: DVec3, b: DVec3, c: DVec3) -> Option<Plane> {
        let n = (b - a).cross(c - a).try_normalize()?;
        Some(Plane { normal: n, d: n.dot(a) })
    }
}

/// A line in Plücker coordinates `(u, v)`: `u` the direction, `v = P × Q` the moment
/// (appendix A, "Parametrisation"). A real line has `u · v = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PluckerLine {
    /// Direction vector.
    pub u: DVec3,
    /// Moment vector.
    pub v: DVec3,
}

impl PluckerLine {
    /// The line from `p` to `q`: `(q − p, p × q)`.
    #[inline]
    #[must_use]
    pub fn from_points(p: DVec3, q: DVec3) -> PluckerLine {
        PluckerLine {
            u: q - p,
            v: p.cross(q),
        }
    }

    /// The Plücker bilinear form (side operator) `u1 · v2 + u2 · v1`: zero when the
    /// lines meet or are parallel; its sign tells how one turns around the other.
    /// This is the plain f64 value; exact signs come from the kernels.
    #[inline]
    #[must_use]
    pub fn side(self, other: PluckerLine) -> f64 {
        self.u.dot(other.v) + other.u.dot(self.v)
    }

    /// The line scaled to a unit direction, `None` for a zero direction.
    #[inline]
    #[must_use]
    pub fn normalized(self) -> Option<PluckerLine> {
        let len = self.u.length();
        (len > 0.0 && len.is_finite()).then(|| PluckerLine {
            u: self.u / len,
            v: self.v / len,
        })
    }

    /// The point of the line nearest the coordinate origin, `Ω = u × v / |u|²`
    /// (appendix A, "Intrinsic Line Parametrisation").
    #[inline]
    #[must_use]
    pub fn omega(self) -> DVec3 {
        self.u.cross(self.v) / self.u.length_squared()
    }

    /// The point `Ω + λ û` at intrinsic parameter `λ` (û the unit direction).
    #[inline]
    #[must_use]
    pub fn point_at(self, lambda: f64) -> DVec3 {
        self.omega() + lambda * self.u.normalize_or_zero()
    }

    /// The intrinsic parameter of the point of the line nearest `p`: `(p − Ω) · û`.
    #[inline]
    #[must_use]
    pub fn parameter_of(self, p: DVec3) -> f64 {
        (p - self.omega()).dot(self.u.normalize_or_zero())
    }

    /// The intersection line of two planes (appendix A, "Line From Two Planes"),
    /// written for planes of any normal length: `u = e × f`,
    /// `v = (f_d e − e_d f)` with the scale that makes `Ω` lie on both planes.
    /// `None` for parallel planes.
    #[must_use]
    pub fn from_planes(e: Plane, f: Plane) -> Option<PluckerLine> {
        let u = e.normal.cross(f.normal);
        let uu = u.length_squared();
        if uu == 0.0 || !uu.is_finite() {
            return None;
        }
        // The point x = (d_e (f × u) + d_f (u × e)) / |u|² lies on both planes, and the
        // moment of the line through x with direction u is x × u.
        let x = (e.d * f.normal.cross(u) + f.d * u.cross(e.normal)) / uu;
        Some(PluckerLine { u, v: x.cross(x + u) })
    }

    /// The intrinsic parameters `(λ, μ)` of the nearest points of two lines
    /// (appendix A, "Parameters of Nearest Points"), for lines normalised to unit
    /// directions; `None` when they are parallel.
    #[must_use]
    pub fn nearest_parameters(self, other: PluckerLine) -> Option<(f64, f64)> {
        let (a, b) = (self.normalized()?, other.normalized()?);
        let (oa, ob) = (a.omega(), b.omega());
        let s = a.u.dot(b.u);
        let den = 1.0 - s * s;
        if den <= 0.0 {
            return None;
        }
        // Solve (Ωa + λua − Ωb − μub) ⟂ ua, ub.
        let w = oa - ob;
        let (p, q) = (w.dot(a.u), w.dot(b.u));
        let lambda = (s * q - p) / den;
        let mu = (q - s * p) / den;
        Some((lambda, mu))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    #[test]
    fn real_lines_have_zero_self_form() {
        let l = PluckerLine::from_points(v(1., 2., 3.), v(-4., 0.5, 2.));
        assert!(l.u.dot(l.v).abs() < 1e-12);
        assert_eq!(l.side(l), 2.0 * l.u.dot(l.v));
    }

    #[test]
    fn side_is_zero_for_meeting_lines_and_signed_otherwise() {
        let x = PluckerLine::from_points(v(0., 0., 0.), v(1., 0., 0.));
        let through_x = PluckerLine::from_points(v(0.5, -1., 0.), v(0.5, 1., 0.));
        assert_eq!(x.side(through_x), 0.0);
        let above = PluckerLine::from_points(v(0.5, -1., 1.), v(0.5, 1., 1.));
        let below = PluckerLine::from_points(v(0.5, -1., -1.), v(0.5, 1., -1.));
        assert!(x.side(above) * x.side(below) < 0.0);
    }

    #[test]
    fn omega_and_parameters() {
        let l = PluckerLine::from_points(v(0., 1., 0.), v(2., 1., 0.));
        assert!((l.omega() - v(0., 1., 0.)).length() < 1e-15);
        assert!((l.point_at(3.0) - v(3., 1., 0.)).length() < 1e-15);
        assert!((l.parameter_of(v(5., 7., -2.)) - 5.0).abs() < 1e-15);
    }

    #[test]
    fn line_from_two_planes_lies_on_both() {
        let e = Plane::through(v(0., 0., 1.), v(1., 0., 1.), v(0., 1., 1.)).unwrap(); // z = 1
        let f = Plane::through(v(2., 0., 0.), v(2., 1., 0.), v(2., 0., 1.)).unwrap(); // x = 2
        let l = PluckerLine::from_planes(e, f).unwrap();
        for lambda in [-3.0, 0.0, 2.5] {
            let p = l.point_at(lambda);
            assert!((p.z - 1.0).abs() < 1e-14 && (p.x - 2.0).abs() < 1e-14, "{p}");
        }
    }

    #[test]
    fn nearest_points_of_skew_lines() {
        let a = PluckerLine::from_points(v(0., 0., 0.), v(1., 0., 0.));
        let b = PluckerLine::from_points(v(3., -1., 2.), v(3., 1., 2.));
        let (l, m) = a.nearest_parameters(b).unwrap();
        let (pa, pb) = (a.point_at(l), b.point_at(m));
        assert!((pa - v(3., 0., 0.)).length() < 1e-14);
        assert!((pb - v(3., 0., 2.)).length() < 1e-14);
        assert!(a.nearest_parameters(a).is_none());
    }
}
