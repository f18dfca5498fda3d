//! Ray–sphere intersection, report §7 "Basic Geometric Algorithms" (figure 7.5), in the
//! report's division-free form.
//!
//! Solving `|CM|² = r²` for `M = O + λu` directly is not robust when `O` is far from
//! `C`: the discriminant cancels. The report instead takes the closest point of the ray
//! to the centre, `I = O + ((OC·u)/(u·u)) u`, in homogeneous coordinates, compares its
//! squared distance to the centre with `r²`, and obtains the two parameters by adding
//! and subtracting the (homogeneous) half-chord. With `w = u·u` and `s = OC·u`:
//!
//! * `w·CI = s u − w OC`, so `D = |w·CI|² = w² d²` and the ray meets the sphere iff
//!   `D ≤ w² r²` (products and sums only);
//! * `λ± = (s w ± √(w (w² r² − D))) / w²`.
//!
//! The direction is first scaled by a power of two so that its largest component lies in
//! `[1, 2)` (exact; it keeps `w³ r²` in range), and the parameters are scaled back exactly.
//! The precision is measured against exact rationals in `tests/grid_precision.rs`.

use super::homogeneous::{RayParam, unit_scale};
use glam::DVec3;

/// Where a ray (a whole line `O + λu`, `λ ∈ ℝ`) meets a solid sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SphereHit {
    /// The line is farther than the radius from the centre.
    Miss,
    /// The line is inside the ball for `λ ∈ [enter, exit]`.
    Cross {
        /// The entry parameter.
        enter: RayParam,
        /// The exit parameter.
        exit: RayParam,
    },
}

/// The closest approach of a line to a point (the point `I` of figure 7.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosestApproach {
    /// The parameter of `I`: `(OC·u) / (u·u)`.
    pub t: RayParam,
    /// `|CI|²`.
    pub dist2: f64,
}

/// The intersection of the line `origin + λ dir` with the ball of centre `center` and
/// radius `radius` (report §7, figure 7.5). `dir` must be non-zero and finite.
#[must_use]
pub fn ray_sphere(origin: DVec3, dir: DVec3, center: DVec3, radius: f64) -> SphereHit {
    let scale = unit_scale(dir);
    match ray_sphere_unit(origin, dir * scale, center, radius) {
        SphereHit::Miss => SphereHit::Miss,
        SphereHit::Cross { enter, exit } => SphereHit::Cross {
            enter: enter.rescaled(scale),
            exit: exit.rescaled(scale),
        },
    }
}

/// The closest point `I` of the line `origin + λ dir` to `p`, and `|pI|²` (report §7).
#[must_use]
pub fn ray_point_closest(origin: DVec3, dir: DVec3, p: DVec3) -> ClosestApproach {
    let scale = unit_scale(dir);
    let u = dir * scale;
    let (w, s, d) = closest_homogeneous(origin, u, p);
    ClosestApproach {
        t: RayParam::new(s, w).rescaled(scale),
        dist2: d / (w * w),
    }
}

/// [`ray_sphere`] for a direction already scaled by [`unit_scale`]; parameters refer to `u`.
#[inline]
pub(crate) fn ray_sphere_unit(origin: DVec3, u: DVec3, center: DVec3, radius: f64) -> SphereHit {
    let (w, s, d) = closest_homogeneous(origin, u, center);
    let r2w2 = radius * radius * w * w;
    if d > r2w2 {
        return SphereHit::Miss;
    }
    let h = (w * (r2w2 - d)).sqrt();
    let den = w * w;
    let sw = s * w;
    SphereHit::Cross {
        enter: RayParam { num: sw - h, den },
        exit: RayParam { num: sw + h, den },
    }
}

/// `(w, s, D)`: `w = u·u`, `s = OC·u` and `D = |s u − w OC|² = w² |CI|²`.
#[inline]
fn closest_homogeneous(origin: DVec3, u: DVec3, center: DVec3) -> (f64, f64, f64) {
    let oc = center - origin;
    let w = u.dot(u);
    let s = oc.dot(u);
    let v = u * s - oc * w;
    (w, s, v.dot(v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_aligned_crossing_and_miss() {
        let o = DVec3::new(-5.0, 0.0, 0.0);
        let u = DVec3::new(2.0, 0.0, 0.0);
        let SphereHit::Cross { enter, exit } = ray_sphere(o, u, DVec3::new(1.0, 0.6, 0.0), 1.0) else {
            panic!("the line crosses the ball")
        };
        // x = -5 + 2λ crosses the chord x = 1 ± 0.8.
        assert!((enter.value() - 2.6).abs() < 1e-15 && (exit.value() - 3.4).abs() < 1e-15);
        assert_eq!(
            ray_sphere(o, u, DVec3::new(1.0, 1.0 + 1e-12, 0.0), 1.0),
            SphereHit::Miss
        );
        let c = ray_point_closest(o, u, DVec3::new(1.0, 3.0, 4.0));
        assert_eq!((c.t.value(), c.dist2), (3.0, 25.0));
    }
}
