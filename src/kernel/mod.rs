//! The predicate vocabulary and its kernels.
//!
//! [`Kernel`] is the one vocabulary of elementary predicates (definitions 1–8 of
//! [`crate::predicates`]): exact signs and elementary ε-tests, taking plain f64 inputs.
//! Every higher-level predicate and algorithm is written once, generic over a kernel,
//! and runs on any of them:
//!
//! - [`PlainKernel`]: signs in plain f64, the naive method (with ε = 0) and the
//!   "ε engine with plain f64 signs";
//! - [`FilteredKernel`]: the production kernel: f64 filters with proven error bounds,
//!   exact evaluation where the filter cannot decide, counting both;
//! - `ExactKernel` (feature `harness`): the exact oracle's elementary predicates, in
//!   rational arithmetic.

pub(crate) mod arith_bounded;
pub(crate) mod arith_dyadic;
mod epsilon_f64;
mod kernel_filtered;
mod kernel_plain;
pub(crate) mod signs;

#[cfg(feature = "harness")]
mod kernel_exact;

use glam::DVec3;

use crate::lines::Line;

pub use epsilon_f64::{EPS_TEST_ETA, EPS_TEST_MIN_RELATIVE_EPS};
#[cfg(feature = "harness")]
pub use kernel_exact::ExactKernel;
pub use kernel_filtered::{FilterStats, FilteredKernel, PredicateFamily};
pub use kernel_plain::PlainKernel;
pub use signs::Resolution;

/// The sign of an exactly defined quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
pub enum Sign {
    /// Strictly negative.
    Negative,
    /// Exactly zero.
    Zero,
    /// Strictly positive.
    Positive,
}

impl Sign {
    /// The sign of an f64 (NaN reads as zero).
    #[inline]
    #[must_use]
    pub fn of(x: f64) -> Sign {
        if x > 0.0 {
            Sign::Positive
        } else if x < 0.0 {
            Sign::Negative
        } else {
            Sign::Zero
        }
    }

    /// −1, 0 or +1.
    #[inline]
    #[must_use]
    pub fn as_i32(self) -> i32 {
        match self {
            Sign::Negative => -1,
            Sign::Zero => 0,
            Sign::Positive => 1,
        }
    }

    /// The opposite sign.
    #[inline]
    #[must_use]
    pub fn flip(self) -> Sign {
        match self {
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
            Sign::Positive => Sign::Negative,
        }
    }
}

/// A direction, exact: the difference of two points, or a vector given directly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Direction {
    /// `t − o`, taken exactly.
    Points(DVec3, DVec3),
    /// A vector (a directional light's direction).
    Vector(DVec3),
}

impl Direction {
    /// The direction of a query line.
    #[inline]
    #[must_use]
    pub fn of_line(line: Line) -> Direction {
        Direction::Points(line.origin, line.through)
    }

    /// The direction rounded to f64.
    #[inline]
    #[must_use]
    pub fn plain(self) -> DVec3 {
        match self {
            Direction::Points(o, t) => t - o,
            Direction::Vector(v) => v,
        }
    }
}

/// The elementary predicates (definitions 1–8), evaluated by one kernel.
///
/// Inputs are finite f64 values, read exactly. Query lines must be valid
/// ([`Line::is_valid`]).
pub trait Kernel: Sync {
    /// A short name for reports (`plain`, `filtered`, `exact`).
    fn name(&self) -> &'static str;
    /// Whether the signs are exact (filtered or exact arithmetic): a certified f64
    /// pre-filter built on them then gives the same answers as the signs themselves.
    /// `false` for plain f64 signs, whose rounding errors the filters must not mend.
    fn exact_signs(&self) -> bool {
        true
    }
    /// Definition 1: `sign det[b − a; c − a; d − a]`.
    fn orient3d(&self, a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign;
    /// Definition 2 for three directions: `sign det[x; y; r]`.
    fn orient_dirs(&self, x: Direction, y: Direction, r: Direction) -> Sign;
    /// Definition 3 for three directions: the sign of the dot product of `x` and `y`
    /// projected on the plane orthogonal to `r`.
    fn proj_dot_dirs(&self, x: Direction, y: Direction, r: Direction) -> Sign;
    /// Whether `(b − a) × (c − a) = 0`.
    fn collinear(&self, a: DVec3, b: DVec3, c: DVec3) -> bool;
    /// Definition 7: `dist(p, ℓ) ≤ ε`.
    fn vertex_hit(&self, p: DVec3, line: Line, eps: f64) -> bool;
    /// Definition 8: `dist([a, b], ℓ) ≤ ε`.
    fn edge_hit(&self, a: DVec3, b: DVec3, line: Line, eps: f64) -> bool;

    /// Definition 2: `sign det[b − a; c − a; r]`.
    fn orient_dir(&self, a: DVec3, b: DVec3, c: DVec3, r: Direction) -> Sign {
        self.orient_dirs(Direction::Points(a, b), Direction::Points(a, c), r)
    }

    /// Definition 3: the sign of the projected dot product of `b − a` and `c − a`.
    fn proj_dot(&self, a: DVec3, b: DVec3, c: DVec3, r: Direction) -> Sign {
        self.proj_dot_dirs(Direction::Points(a, b), Direction::Points(a, c), r)
    }

    /// Definition 4: the sign of the Plücker side operator, which equals
    /// `orient3d(p, q, r, s)` for lines through `(p, q)` and `(r, s)`.
    fn side(&self, l1: Line, l2: Line) -> Sign {
        self.orient3d(l1.origin, l1.through, l2.origin, l2.through)
    }

    /// Definition 5: the line meets the closed triangle `abc` (not through its
    /// boundary alone while lying in its plane).
    fn crosses_triangle(&self, line: Line, a: DVec3, b: DVec3, c: DVec3) -> bool {
        let s = [(a, b), (b, c), (c, a)].map(|(p, q)| self.side(line, Line::new(p, q)));
        let pos = s.contains(&Sign::Positive);
        let neg = s.contains(&Sign::Negative);
        (pos || neg) && !(pos && neg)
    }

    /// Definition 6: the line crosses one of the fan triangles `(p0, pi, pi+1)`.
    fn crosses_polygon(&self, line: Line, poly: &[DVec3]) -> bool {
        (1..poly.len().saturating_sub(1)).any(|i| self.crosses_triangle(line, poly[0], poly[i], poly[i + 1]))
    }
}
