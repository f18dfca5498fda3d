//! Exact real lines in Plücker coordinates `(u, v)` over `Q` or `Q(√Δ)`
//! (appendix A), with the exact side, incidence and distance tests that the
//! extremal stabbing lines of §3.2 need.
//!
//! Convention (as [`crate::side`]): the line through `p` and `q` is
//! `u = q − p`, `v = p × q`, so a point `m` is on it iff `v_m = m × u − v = 0`.

use std::cmp::Ordering;

use rug::Rational;

use crate::error::OracleError;
use crate::exact_number::{P3, Sign, V3, cross, dot, eps_squared, is_zero, point, q, sub};
use crate::qsqrt::QSqrt;

/// An exact 3-vector over `Q(√Δ)`.
pub(crate) type QV3 = [QSqrt; 3];

/// How an exact line meets a closed segment `[a, b]` that it is coplanar with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EdgeMeet {
    /// At a point strictly between `a` and `b`.
    Interior,
    /// Exactly at the endpoint `a`.
    AtA,
    /// Exactly at the endpoint `b`.
    AtB,
    /// The whole segment lies on the line.
    Contains,
}

impl EdgeMeet {
    /// Whether the line passes through an endpoint (the ESL is then really
    /// of a lower type: VV or VEE).
    pub const fn at_endpoint(self) -> bool {
        !matches!(self, Self::Interior)
    }
}

/// A real line `(u, v)`, `u ≠ 0`, `u·v = 0`, with coordinates in `Q` or in
/// one `Q(√Δ)`.
///
/// It also keeps two rational anchor points (e.g. its first and last
/// generator) whose feet on the line give [`ExactLine::to_f64_points`].
/// This is the public stabbing-line type; it is unrelated to the crate's
/// internal form of a query [`crate::Line`].
#[derive(Clone, Debug)]
pub struct ExactLine {
    u: QV3,
    v: QV3,
    anchors: [V3; 2],
    /// `(u, v)` as rationals when every coordinate is rational (fast path).
    rational: Option<[V3; 2]>,
}

/// An exact squared distance `num / den`, `den > 0`, over `Q(√Δ)`.
#[derive(Clone, Debug)]
pub struct QRatio {
    num: QSqrt,
    den: QSqrt,
}

impl QRatio {
    /// The exact value when both parts are rational.
    pub fn to_rational(&self) -> Option<Rational> {
        Some(self.num.to_rational()? / self.den.to_rational()?)
    }

    /// The exact comparison of the ratio with a rational bound
    /// (cross-multiplied by the positive denominator).
    pub fn cmp_rational(&self, bound: &Rational) -> Ordering {
        match (&self.num - &self.den.scale(bound)).sign() {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        }
    }

    /// Exactly `self ≤ bound`.
    pub fn is_at_most(&self, bound: &Rational) -> bool {
        self.cmp_rational(bound) != Ordering::Greater
    }

    /// Exactly `self ≤ (ε(1 + η))²`; ε and η finite, ε ≥ 0, 1 + η ≥ 0.
    pub fn within(&self, eps: f64, eta: f64) -> Result<bool, OracleError> {
        Ok(self.is_at_most(&inflated_eps2(eps, eta)?))
    }

    /// An f64 approximation.
    pub fn to_f64(&self) -> f64 {
        match self.num.checked_div(&self.den) {
            Some(x) => x.to_f64(),
            None => self.num.to_f64() / self.den.to_f64(),
        }
    }
}

/// The exact `(ε(1 + η))²`, the certificate bound "within ε(1 + η)".
///
/// ε must be finite and ≥ 0, η finite with `1 + η ≥ 0`.
pub fn inflated_eps2(eps: f64, eta: f64) -> Result<Rational, OracleError> {
    let e2 = eps_squared(eps)?;
    let factor = Rational::from(1) + q(eta)?;
    if factor.is_negative() {
        return Err(OracleError::NegativeEpsilon);
    }
    Ok(e2 * Rational::from(factor.square_ref()))
}

impl ExactLine {
    /// The rational line through two distinct points (`u = q − p`, `v = p × q`).
    pub fn through(p: P3, q: P3) -> Result<Self, OracleError> {
        let (p, q) = (point(p)?, point(q)?);
        let u = sub(&q, &p);
        if is_zero(&u) {
            return Err(OracleError::DegenerateLine);
        }
        Ok(Self::from_point_dir(&p, &u, [p.clone(), q]))
    }

    /// The direction `u`.
    pub fn u(&self) -> &[QSqrt; 3] {
        &self.u
    }

    /// The moment `v`.
    pub fn v(&self) -> &[QSqrt; 3] {
        &self.v
    }

    /// `Some(Δ)` when a coordinate is irrational in `Q(√Δ)`, `None` when the
    /// line is rational.
    pub fn radicand(&self) -> Option<&Rational> {
        self.u.iter().chain(&self.v).find(|c| !c.is_rational()).map(QSqrt::d)
    }

    /// Whether every coordinate is rational.
    pub fn is_rational(&self) -> bool {
        self.radicand().is_none()
    }

    /// The exact sign of the Plücker side operator with the supporting line
    /// of `[a, b]` (`u·v_ab + u_ab·v`); zero when they meet or are parallel.
    pub fn side_segment(&self, a: P3, b: P3) -> Result<Sign, OracleError> {
        let (a, b) = (point(a)?, point(b)?);
        Ok(self.side_exact(&sub(&b, &a), &cross(&a, &b)))
    }

    /// Whether `p` lies exactly on the line.
    pub fn contains(&self, p: P3) -> Result<bool, OracleError> {
        Ok(qv_is_zero(&self.v_at(&point(p)?)))
    }

    /// How the line meets the closed segment `[a, b]`, `None` when it misses
    /// it (including: not coplanar with it, or parallel to it and apart).
    pub fn meets_segment(&self, a: P3, b: P3) -> Result<Option<EdgeMeet>, OracleError> {
        let (a, b) = (point(a)?, point(b)?);
        Ok(self.meet_exact(&a, &b))
    }

    /// The exact squared distance to `p`: `|v_p|² / |u|²`.
    pub fn point_dist2(&self, p: P3) -> Result<QRatio, OracleError> {
        Ok(self.point_dist2_exact(&point(p)?))
    }

    /// The exact squared distance to the closed segment `[a, b]`.
    ///
    /// With `v(t) = v_a + t m`, `m = (b − a) × u`, the squared distance of
    /// `a + t(b − a)` is `|v(t)|² / |u|²`; the minimiser `t* = −(v_a·m)/(m·m)`
    /// is clamped to `[0, 1]` by exact comparisons, and an interior minimum is
    /// `(|v_a|² (m·m) − (v_a·m)²) / ((m·m) |u|²)`.
    pub fn segment_dist2(&self, a: P3, b: P3) -> Result<QRatio, OracleError> {
        let (a, b) = (point(a)?, point(b)?);
        Ok(self.segment_dist2_exact(&a, &b))
    }

    /// Two f64 points on the line: the feet of its two anchors (see the type
    /// doc), or the first foot and that foot plus the unit direction when the
    /// feet coincide in f64.
    pub fn to_f64_points(&self) -> (P3, P3) {
        let p = self.foot(&self.anchors[0]);
        let mut q = self.foot(&self.anchors[1]);
        if p == q {
            let u = to_f64_vec(&self.u);
            let n = u.iter().map(|c| c * c).sum::<f64>().sqrt();
            q = [0, 1, 2].map(|i| p[i] + u[i] / n);
        }
        (p, q)
    }

    /// The rational line through `p` with direction `dir ≠ 0`.
    pub(crate) fn from_point_dir(p: &V3, dir: &V3, anchors: [V3; 2]) -> Self {
        let v = cross(p, dir);
        Self::from_rational(dir, &v, anchors)
    }

    /// The rational line `(u, v)`; `u ≠ 0` and `u·v = 0` are the caller's.
    pub(crate) fn from_rational(u: &V3, v: &V3, anchors: [V3; 2]) -> Self {
        let lift = |w: &V3| w.clone().map(QSqrt::rational);
        Self::from_coords(lift(u), lift(v), anchors)
    }

    /// The line `(u, v)` over `Q(√Δ)`; `u ≠ 0` and `u·v = 0` are the caller's.
    pub(crate) fn from_coords(u: QV3, v: QV3, anchors: [V3; 2]) -> Self {
        debug_assert!(!qv_is_zero(&u), "line at infinity");
        debug_assert!(qdot(&u, &v).is_zero(), "imaginary line");
        let rational = u.iter().chain(&v).all(QSqrt::is_rational).then(|| {
            let a = |w: &QV3| w.clone().map(|c| c.a().clone());
            [a(&u), a(&v)]
        });
        Self {
            u,
            v,
            anchors,
            rational,
        }
    }

    /// Exact side operator with the line `(lu, lv)`.
    pub(crate) fn side_exact(&self, lu: &V3, lv: &V3) -> Sign {
        if let Some([u, v]) = &self.rational {
            return Sign::of(&(dot(u, lv) + dot(lu, v)));
        }
        (&qdot_r(&self.u, lv) + &qdot_r(&self.v, lu)).sign()
    }

    /// `v_m = m × u − v`, zero iff `m` is on the line.
    pub(crate) fn v_at(&self, m: &V3) -> QV3 {
        let mxu = rcross_q(m, &self.u);
        [0, 1, 2].map(|i| &mxu[i] - &self.v[i])
    }

    /// The on-edge test of fig. 3.4 after checking that the line and
    /// `[a, b]` are coplanar (side zero).
    pub(crate) fn meet_exact(&self, a: &V3, b: &V3) -> Option<EdgeMeet> {
        if self.side_exact(&sub(b, a), &cross(a, b)) != Sign::Zero {
            return None;
        }
        self.meet_coplanar(a, b)
    }

    /// The on-edge test of fig. 3.4, `v_a · v_b ≤ 0`, for a segment known to
    /// be coplanar with the line (a parallel one gives `v_a = v_b`).
    pub(crate) fn meet_coplanar(&self, a: &V3, b: &V3) -> Option<EdgeMeet> {
        let (za, zb, dot_sign) = match &self.rational {
            Some([u, v]) => {
                let va = sub(&cross(a, u), v);
                let vb = sub(&cross(b, u), v);
                (is_zero(&va), is_zero(&vb), Sign::of(&dot(&va, &vb)))
            }
            None => {
                let (va, vb) = (self.v_at(a), self.v_at(b));
                (qv_is_zero(&va), qv_is_zero(&vb), qdot(&va, &vb).sign())
            }
        };
        match (za, zb) {
            (true, true) => Some(EdgeMeet::Contains),
            (true, false) => Some(EdgeMeet::AtA),
            (false, true) => Some(EdgeMeet::AtB),
            (false, false) => (dot_sign == Sign::Negative).then_some(EdgeMeet::Interior),
        }
    }

    /// Exact squared point distance.
    pub(crate) fn point_dist2_exact(&self, p: &V3) -> QRatio {
        let vp = self.v_at(p);
        QRatio {
            num: qdot(&vp, &vp),
            den: qdot(&self.u, &self.u),
        }
    }

    /// Exact squared segment distance (see [`ExactLine::segment_dist2`]).
    pub(crate) fn segment_dist2_exact(&self, a: &V3, b: &V3) -> QRatio {
        let va = self.v_at(a);
        let m = rcross_q(&sub(b, a), &self.u);
        let mm = qdot(&m, &m);
        let vam = qdot(&va, &m);
        if mm.is_zero() || vam.sign() != Sign::Negative {
            return self.point_dist2_exact(a); // t* ≤ 0 (or constant)
        }
        if (&vam + &mm).sign() != Sign::Positive {
            return self.point_dist2_exact(b); // t* = −vam/mm ≥ 1
        }
        let num = &(&qdot(&va, &va) * &mm) - &(&vam * &vam);
        QRatio {
            num,
            den: &mm * &qdot(&self.u, &self.u),
        }
    }

    /// The foot of `p`, `(p |u|² + v_p × u) / |u|²`, divided exactly when
    /// `|u|²` has a non-zero norm, then rounded.
    fn foot(&self, p: &V3) -> P3 {
        let uu = qdot(&self.u, &self.u);
        let s = qcross(&self.v_at(p), &self.u);
        [0, 1, 2].map(|i| {
            let num = &uu.scale(&p[i]) + &s[i];
            match num.checked_div(&uu) {
                Some(x) => x.to_f64(),
                None => num.to_f64() / uu.to_f64(),
            }
        })
    }
}

/// `x · y` over `Q(√Δ)`.
pub(crate) fn qdot(x: &QV3, y: &QV3) -> QSqrt {
    let s = &(&x[0] * &y[0]) + &(&x[1] * &y[1]);
    &s + &(&x[2] * &y[2])
}

/// `x · r` with `r` rational.
fn qdot_r(x: &QV3, r: &V3) -> QSqrt {
    let s = &x[0].scale(&r[0]) + &x[1].scale(&r[1]);
    &s + &x[2].scale(&r[2])
}

/// `x × y` over `Q(√Δ)`.
fn qcross(x: &QV3, y: &QV3) -> QV3 {
    [
        &(&x[1] * &y[2]) - &(&x[2] * &y[1]),
        &(&x[2] * &y[0]) - &(&x[0] * &y[2]),
        &(&x[0] * &y[1]) - &(&x[1] * &y[0]),
    ]
}

/// `r × y` with `r` rational.
fn rcross_q(r: &V3, y: &QV3) -> QV3 {
    [
        &y[2].scale(&r[1]) - &y[1].scale(&r[2]),
        &y[0].scale(&r[2]) - &y[2].scale(&r[0]),
        &y[1].scale(&r[0]) - &y[0].scale(&r[1]),
    ]
}

/// Whether every component is exactly zero.
pub(crate) fn qv_is_zero(x: &QV3) -> bool {
    x.iter().all(QSqrt::is_zero)
}

/// Component-wise f64 approximation.
fn to_f64_vec(x: &QV3) -> P3 {
    [0, 1, 2].map(|i| x[i].to_f64())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn qs(a: i64, b: i64, d: i64) -> QSqrt {
        QSqrt::new(a.into(), b.into(), d.into()).expect("d >= 0")
    }

    /// The line x = √2 + t, y = 0... built by hand: u = (1, 0, 0) and the
    /// point (0, √2, 1): v = p × u = (0, 1, −√2).
    fn sqrt2_line() -> ExactLine {
        let u = [qs(1, 0, 2), qs(0, 0, 2), qs(0, 0, 2)];
        let v = [qs(0, 0, 2), qs(1, 0, 2), qs(0, -1, 2)];
        let o = [0, 0, 0].map(Rational::from);
        ExactLine::from_coords(u, v, [o.clone(), o])
    }

    #[test]
    fn rational_line_tests() {
        let l = ExactLine::through([0.0; 3], [0.0, 0.0, 2.0]).expect("distinct");
        assert!(l.is_rational());
        assert_eq!(l.contains([0.0, 0.0, -7.0]), Ok(true));
        assert_eq!(l.contains([0.0, 1.0, -7.0]), Ok(false));
        let d = l.point_dist2([3.0, 4.0, 1.0]).expect("finite");
        assert_eq!(d.to_rational(), Some(Rational::from(25)));
        let d = l.segment_dist2([1.0, 2.0, 5.0], [3.0, 2.0, -5.0]).expect("finite");
        assert_eq!(d.to_rational(), Some(Rational::from(5)));
        let d = l.segment_dist2([-1.0, 2.0, 5.0], [1.0, 2.0, 5.0]).expect("finite");
        assert_eq!(d.to_rational(), Some(Rational::from(4)));
        assert!(d.within(2.0, 0.0).expect("finite"));
        assert!(!d.within(1.5, 0.3).expect("finite")); // 1.95² < 4
        assert!(d.within(1.5, 0.5).expect("finite"));
        assert_eq!(
            l.meets_segment([-1.0, 0.0, 3.0], [1.0, 0.0, 3.0]),
            Ok(Some(EdgeMeet::Interior))
        );
        assert_eq!(
            l.meets_segment([0.0, 0.0, 3.0], [1.0, 0.0, 3.0]),
            Ok(Some(EdgeMeet::AtA))
        );
        assert_eq!(l.meets_segment([1.0, 0.0, 3.0], [2.0, 0.0, 3.0]), Ok(None));
        assert_eq!(
            l.meets_segment([0.0, 0.0, 3.0], [0.0, 0.0, 4.0]),
            Ok(Some(EdgeMeet::Contains))
        );
        assert_eq!(l.meets_segment([1.0, 0.0, 3.0], [1.0, 0.0, 4.0]), Ok(None)); // parallel
        assert_eq!(l.meets_segment([-1.0, 1.0, 3.0], [1.0, 1.0, 3.0]), Ok(None)); // skew
        let (a, b) = ([-1.0, 1.0, 3.0], [1.0, 1.0, 3.0]);
        let want = crate::side(crate::Line::new([0.0; 3], [0.0, 0.0, 2.0]), crate::Line::new(a, b));
        assert_eq!(l.side_segment(a, b), want);
        assert_ne!(want, Ok(Sign::Zero));
        assert_eq!(
            ExactLine::through([1.0; 3], [1.0; 3]).err(),
            Some(OracleError::DegenerateLine)
        );
        let (p, q) = l.to_f64_points();
        assert_eq!((p, q), ([0.0; 3], [0.0, 0.0, 2.0]));
    }

    #[test]
    fn irrational_line_tests() {
        let l = sqrt2_line(); // points (t, √2, 1)
        assert_eq!(l.radicand(), Some(&Rational::from(2)));
        // Distance² from the origin: 2 + 1 = 3.
        let d = l.point_dist2_exact(&[0, 0, 0].map(Rational::from));
        assert_eq!(d.cmp_rational(&Rational::from(3)), Ordering::Equal);
        // Segment [(0,1,1), (0,2,1)] crosses y = √2 at x = 0: distance 0, interior.
        let (a, b) = ([0.0, 1.0, 1.0], [0.0, 2.0, 1.0]);
        assert_eq!(l.meets_segment(a, b), Ok(Some(EdgeMeet::Interior)));
        assert!(l.segment_dist2(a, b).expect("finite").is_at_most(&Rational::new()));
        // [(0,0,1),(0,1,1)] stops at y = 1: distance² (√2 − 1)² = 3 − 2√2 ≈ 0.1716.
        let d = l.segment_dist2([0.0, 0.0, 1.0], [0.0, 1.0, 1.0]).expect("finite");
        assert_eq!(d.cmp_rational(&Rational::from((1715, 10000))), Ordering::Greater);
        assert_eq!(d.cmp_rational(&Rational::from((1716, 10000))), Ordering::Less);
        assert_eq!(l.meets_segment([0.0, 0.0, 1.0], [0.0, 1.0, 1.0]), Ok(None));
        // A segment parallel to the line, at distance 1 below it.
        let d = l.segment_dist2([0.0, 0.0, 0.0], [5.0, 0.0, 0.0]).expect("finite");
        assert!((d.to_f64() - 3.0).abs() < 1e-15);
        // Oblique segment whose closest point is interior: from (0,0,0) to (0,4,2):
        // points (0, 2s, s); dist² to (t, √2, 1) = (2s − √2)² + (s − 1)², min at s = (2√2+1)/5.
        let d = l.segment_dist2([0.0, 0.0, 0.0], [0.0, 4.0, 2.0]).expect("finite");
        let s = (2.0 * 2f64.sqrt() + 1.0) / 5.0;
        let want = (2.0 * s - 2f64.sqrt()).powi(2) + (s - 1.0).powi(2);
        assert!((d.to_f64() - want).abs() < 1e-15);
        let (p, q) = l.to_f64_points();
        assert!((p[1] - 2f64.sqrt()).abs() < 1e-15 && p[2] == 1.0);
        assert!((q[0] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn inflated_bound() {
        assert_eq!(inflated_eps2(2.0, 0.5), Ok(Rational::from(9)));
        assert_eq!(inflated_eps2(-1.0, 0.0), Err(OracleError::NegativeEpsilon));
        assert_eq!(inflated_eps2(1.0, -2.0), Err(OracleError::NegativeEpsilon));
        assert_eq!(inflated_eps2(1.0, f64::NAN), Err(OracleError::NonFinite));
    }
}
