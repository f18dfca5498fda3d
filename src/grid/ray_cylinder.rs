//! Ray–cylinder intersection, report §7 "Basic Geometric Algorithms" (figure 7.6), and
//! the ray–capsule built on it (the ε-neighbourhood of an edge).
//!
//! With `p = O − A` (the report's `OA` read from `A`), `AB = B − A`, `V = O + μu` and
//! `I` the projection of `V` on the axis, `AB² |VI|² = |(p + μu) × AB|²`, i.e.
//!
//! `AB² d² = μ² (u×AB)² + 2μ (u×AB)·(p×AB) + (p×AB)²`,
//!
//! the report's trinomial. Setting `d = r` gives `a μ² + 2 b μ + c = 0` with
//! `a = (u×AB)²`, `b = (u×AB)·(p×AB)`, `c = (p×AB)² − r² AB²`. Its reduced discriminant
//! `b² − ac` is evaluated through the identity `(u×AB)×(p×AB) = (u·(p×AB)) AB`:
//! `b² − ac = AB² (a r² − g²)` with `g = u·(p×AB)` (a triple product: `g²/a` is the squared
//! distance between the line and the axis). This removes the cancellation of `b² − ac`
//! without any division. The roots `μ = (−b ± √(b² − ac)) / a` are kept homogeneous, and
//! so is the clamp by the two end planes `(p + μu)·AB = 0` and `= AB²`, whose parameters
//! have the denominator `u·AB` (report: "clamping the results can be done with
//! homogeneous values"). The precision is measured in `tests/grid_precision.rs`.

use super::homogeneous::{RayParam, unit_scale};
use super::ray_sphere::{SphereHit, ray_sphere_unit};
use glam::DVec3;

/// An end of the cylinder `[A, B]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CylinderEnd {
    /// The disc at `A`.
    A,
    /// The disc at `B`.
    B,
}

/// Which part of the finite cylinder's boundary a crossing goes through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CylinderPart {
    /// The lateral surface.
    Side,
    /// An end disc.
    End(CylinderEnd),
}

/// Where a line `O + μu` meets the solid finite cylinder of axis `[A, B]` and radius `r`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CylinderHit {
    /// The line is farther than `r` from the axis line.
    FarFromAxis,
    /// The line is within `r` of the axis line only beyond the plane of this end.
    BeyondEnd(CylinderEnd),
    /// The line is inside the finite cylinder for `μ ∈ [enter, exit]`.
    Cross {
        /// The entry parameter.
        enter: RayParam,
        /// The exit parameter.
        exit: RayParam,
        /// Where the line enters.
        enter_part: CylinderPart,
        /// Where the line leaves.
        exit_part: CylinderPart,
    },
}

/// An interval `[enter, exit]` of line parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpan {
    /// The first parameter.
    pub enter: RayParam,
    /// The last parameter.
    pub exit: RayParam,
}

/// The intersection of the line `origin + μ dir` with the solid cylinder of axis `[a, b]`
/// and radius `radius` (report §7, figure 7.6). `dir` must be non-zero, `a ≠ b`.
#[must_use]
pub fn ray_cylinder(origin: DVec3, dir: DVec3, a: DVec3, b: DVec3, radius: f64) -> CylinderHit {
    let scale = unit_scale(dir);
    match ray_cylinder_unit(origin, dir * scale, a, b, radius) {
        CylinderHit::Cross {
            enter,
            exit,
            enter_part,
            exit_part,
        } => CylinderHit::Cross {
            enter: enter.rescaled(scale),
            exit: exit.rescaled(scale),
            enter_part,
            exit_part,
        },
        other => other,
    }
}

/// The intersection of the line `origin + μ dir` with the capsule of axis `[a, b]` and
/// radius `radius` (the finite cylinder and the two balls at its ends: the points within
/// `radius` of the segment), or `None`. Built from [`ray_cylinder`] and the ray–sphere
/// test: a ball matters only at an end whose disc the line crosses, or beyond whose plane
/// the line alone comes within `radius` of the axis.
#[must_use]
pub fn ray_capsule(origin: DVec3, dir: DVec3, a: DVec3, b: DVec3, radius: f64) -> Option<ParamSpan> {
    let scale = unit_scale(dir);
    ray_capsule_unit(origin, dir * scale, a, b, radius).map(|s| ParamSpan {
        enter: s.enter.rescaled(scale),
        exit: s.exit.rescaled(scale),
    })
}

/// [`ray_capsule`] for a direction already scaled by [`unit_scale`].
pub(crate) fn ray_capsule_unit(origin: DVec3, u: DVec3, a: DVec3, b: DVec3, radius: f64) -> Option<ParamSpan> {
    let ball = |end: CylinderEnd| {
        let c = if end == CylinderEnd::A { a } else { b };
        match ray_sphere_unit(origin, u, c, radius) {
            SphereHit::Miss => None,
            SphereHit::Cross { enter, exit } => Some(ParamSpan { enter, exit }),
        }
    };
    match ray_cylinder_unit(origin, u, a, b, radius) {
        CylinderHit::FarFromAxis => None,
        CylinderHit::BeyondEnd(end) => ball(end),
        CylinderHit::Cross {
            enter,
            exit,
            enter_part,
            exit_part,
        } => {
            let mut span = ParamSpan { enter, exit };
            for part in [enter_part, exit_part] {
                let CylinderPart::End(end) = part else { continue };
                if let Some(s) = ball(end) {
                    span = ParamSpan {
                        enter: span.enter.min(s.enter),
                        exit: span.exit.max(s.exit),
                    };
                }
            }
            Some(span)
        }
    }
}

/// The lateral interval: `Some(None)` when the line is parallel to the axis and inside
/// the infinite cylinder (all parameters), `None` when it is farther than `r`.
type Lateral = Option<Option<(RayParam, RayParam)>>;

/// The slab between the end planes: the first and last parameters and the end crossed
/// first, or the whole line (`Ok(None)`), or the end beyond which the line lies (`Err`).
type Slab = Result<Option<(RayParam, RayParam, CylinderEnd)>, CylinderEnd>;

/// [`ray_cylinder`] for a direction already scaled by [`unit_scale`].
pub(crate) fn ray_cylinder_unit(origin: DVec3, u: DVec3, a: DVec3, b: DVec3, radius: f64) -> CylinderHit {
    let ab = b - a;
    let p = origin - a;
    let Some(lateral) = lateral_interval(u, p, ab, radius) else {
        return CylinderHit::FarFromAxis;
    };
    let slab = match end_slab(u, p, ab) {
        Err(end) => return CylinderHit::BeyondEnd(end),
        Ok(slab) => slab,
    };
    combine(lateral, slab)
}

/// The roots of the report's trinomial, homogeneous with denominator `a = (u×AB)²`.
fn lateral_interval(u: DVec3, p: DVec3, ab: DVec3, radius: f64) -> Lateral {
    let l = ab.dot(ab);
    let m = u.cross(ab);
    let q = p.cross(ab);
    let qa = m.dot(m);
    let r2 = radius * radius;
    if qa == 0.0 {
        // Parallel to the axis: inside for every μ, or never.
        return if q.dot(q) <= r2 * l { Some(None) } else { None };
    }
    let g = u.dot(q);
    let reduced = qa * r2 - g * g;
    if reduced < 0.0 {
        return None;
    }
    let root = (l * reduced).sqrt();
    let b = m.dot(q);
    Some(Some((
        RayParam {
            num: -b - root,
            den: qa,
        },
        RayParam {
            num: -b + root,
            den: qa,
        },
    )))
}

/// The parameters of the end planes `(p + μu)·AB = 0` (at `A`) and `= AB²` (at `B`).
fn end_slab(u: DVec3, p: DVec3, ab: DVec3) -> Slab {
    let l = ab.dot(ab);
    let e = u.dot(ab);
    let pa = p.dot(ab);
    if e == 0.0 {
        return if pa < 0.0 {
            Err(CylinderEnd::A)
        } else if pa > l {
            Err(CylinderEnd::B)
        } else {
            Ok(None)
        };
    }
    let at_a = RayParam::new(-pa, e);
    let at_b = RayParam::new(l - pa, e);
    Ok(Some(if e > 0.0 {
        (at_a, at_b, CylinderEnd::A)
    } else {
        (at_b, at_a, CylinderEnd::B)
    }))
}

/// Intersects the lateral interval with the slab (at least one of them is bounded,
/// since `u ≠ 0` cannot be both parallel and orthogonal to the axis).
fn combine(lateral: Option<(RayParam, RayParam)>, slab: Option<(RayParam, RayParam, CylinderEnd)>) -> CylinderHit {
    let other = |end: CylinderEnd| {
        if end == CylinderEnd::A {
            CylinderEnd::B
        } else {
            CylinderEnd::A
        }
    };
    match (lateral, slab) {
        (Some((m1, m2)), None) => CylinderHit::Cross {
            enter: m1,
            exit: m2,
            enter_part: CylinderPart::Side,
            exit_part: CylinderPart::Side,
        },
        (None, Some((s1, s2, first))) => CylinderHit::Cross {
            enter: s1,
            exit: s2,
            enter_part: CylinderPart::End(first),
            exit_part: CylinderPart::End(other(first)),
        },
        (Some((m1, m2)), Some((s1, s2, first))) => {
            if m2.lt(s1) {
                return CylinderHit::BeyondEnd(first);
            }
            if s2.lt(m1) {
                return CylinderHit::BeyondEnd(other(first));
            }
            let side_in = !m1.lt(s1);
            let side_out = !s2.lt(m2);
            CylinderHit::Cross {
                enter: if side_in { m1 } else { s1 },
                exit: if side_out { m2 } else { s2 },
                enter_part: if side_in {
                    CylinderPart::Side
                } else {
                    CylinderPart::End(first)
                },
                exit_part: if side_out {
                    CylinderPart::Side
                } else {
                    CylinderPart::End(other(first))
                },
            }
        }
        (None, None) => unreachable!("a non-zero direction is not both parallel and orthogonal to the axis"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    #[test]
    fn side_end_and_beyond() {
        let (a, b) = (v(0., 0., 0.), v(4., 0., 0.));
        // Across the side, orthogonal to the axis.
        let CylinderHit::Cross {
            enter,
            exit,
            enter_part,
            exit_part,
        } = ray_cylinder(v(1., -3., 0.), v(0., 1., 0.), a, b, 1.0)
        else {
            panic!()
        };
        assert_eq!((enter.value(), exit.value()), (2.0, 4.0));
        assert_eq!((enter_part, exit_part), (CylinderPart::Side, CylinderPart::Side));
        // Along the axis: through both discs.
        let CylinderHit::Cross {
            enter,
            exit,
            enter_part,
            ..
        } = ray_cylinder(v(-2., 0.5, 0.), v(1., 0., 0.), a, b, 1.0)
        else {
            panic!()
        };
        assert_eq!(
            (enter.value(), exit.value(), enter_part),
            (2.0, 6.0, CylinderPart::End(CylinderEnd::A))
        );
        // Orthogonal, beyond B.
        assert_eq!(
            ray_cylinder(v(5., -3., 0.), v(0., 1., 0.), a, b, 1.0),
            CylinderHit::BeyondEnd(CylinderEnd::B)
        );
        assert_eq!(
            ray_cylinder(v(1., -3., 1.5), v(0., 1., 0.), a, b, 1.0),
            CylinderHit::FarFromAxis
        );
        // The capsule still has the ball at B there.
        let s = ray_capsule(v(4.5, -3., 0.), v(0., 1., 0.), a, b, 1.0).unwrap();
        let h = (1.0f64 - 0.25).sqrt();
        assert!((s.enter.value() - (3.0 - h)).abs() < 1e-15 && (s.exit.value() - (3.0 + h)).abs() < 1e-15);
    }
}
