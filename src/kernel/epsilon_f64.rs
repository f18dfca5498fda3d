//! The elementary ε-tests in f64 (definitions 7 and 8), shared by the plain and the
//! filtered kernels.
//!
//! ## Their η
//!
//! Each test compares `D = dist² · |r|²` with `ε² |r|²`. With `U = 2^-53`, `L` the
//! scene size (bounding-box diagonal of the points involved) and the base point of the
//! line chosen as the nearer of its two points:
//!
//! - the differences `p − o` and `t − o` are rounded with relative error `U` per
//!   component, moving the point by at most `√3·U·L` and the direction by `√3·U`
//!   relative;
//! - the cross product `w = (p − o) × r` has absolute error at most about
//!   `2U |p − o| |r|` per component; the segment test adds the same for
//!   `m = (b − a) × r` and the error of `t*`, which only enters to second order;
//! - so the computed distance is within about `c·U·L` of the exact one, `c ≤ 8`.
//!
//! A disagreement with the exact test therefore needs the exact distance within
//! `c·U·L` of ε, that is, the answer is the exact one for some ε' with
//! `|ε' − ε| ≤ η ε`, `η = c·U·L/ε`. For `ε ≥ 1e-9·L` that is at most
//! `8 · 1.1e-16 · 1e9 ≈ 9e-7`: the documented bound is [`EPS_TEST_ETA`] `= 1e-6`, for
//! `ε/L ≥` [`EPS_TEST_MIN_RELATIVE_EPS`]. The harness measures the real η per family
//! on cases built at and within a few ulps of ε.

use glam::DVec3;

use crate::lines::{Line, point_line_dist2_scaled, segment_line_dist2_scaled};

/// The documented relative tolerance of the elementary ε-tests: each answers as the
/// exact test would for some ε' with `|ε' − ε| ≤ EPS_TEST_ETA · ε`, whenever
/// `ε ≥ EPS_TEST_MIN_RELATIVE_EPS · L`.
pub const EPS_TEST_ETA: f64 = 1e-6;

/// The smallest ε, relative to the scene size, for which [`EPS_TEST_ETA`] holds.
pub const EPS_TEST_MIN_RELATIVE_EPS: f64 = 1e-9;

/// Definition 7 in f64: `dist(p, ℓ) ≤ ε`.
#[inline]
#[must_use]
pub fn vertex_hit_f64(p: DVec3, line: Line, eps: f64) -> bool {
    let (d, rr) = point_line_dist2_scaled(p, line);
    d <= eps * eps * rr
}

/// Definition 8 in f64: `dist([a, b], ℓ) ≤ ε`.
#[inline]
#[must_use]
pub fn edge_hit_f64(a: DVec3, b: DVec3, line: Line, eps: f64) -> bool {
    let (d, rr) = segment_line_dist2_scaled(a, b, line);
    d <= eps * eps * rr
}
