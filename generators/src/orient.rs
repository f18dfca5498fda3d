//! Cases for `orient3d(a, b, c, d)` (definitions 1 and 4: the Plücker side operator is
//! the same sign): exactly coplanar points, points a few ulps off their plane, the
//! rounded fourth point of the classic hard case, collinear points, and the grids of
//! Kettner et al. lifted to 3D. These are the orientation tests behind the face hit
//! (fig. 4.6) and the silhouette test (fig. 4.9).

use crate::frame::{Placed, Plan, plan};
use crate::kettner::{GRID_SIDE, kettner_grids};
use crate::lattice::{I3, add, lattice_point, lattice_vector, mul};
use crate::types::{OrientCase, P3};
use crate::ulps::{ulp_offset, ulps};
use proptest::prelude::*;

/// Largest |coordinate| of a plane's integer origin.
pub const PLANE_ORIGIN: i64 = 256;
/// Largest |component| of a plane's integer basis vectors.
pub const PLANE_BASIS: i64 = 16;
/// Largest |coefficient| of a point in a plane's basis.
pub const PLANE_COEFF: i64 = 32;

/// Number of configurations of [`kettner_grids`].
const KETTNER_CONFIGURATIONS: usize = 3;
/// Range of the affine coefficients of the rounded fourth point.
pub const AFFINE_COEFF: std::ops::Range<f64> = -1.0..2.0;

/// An integer lattice plane `o + i u + j v`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LatticePlane {
    pub(crate) o: I3,
    pub(crate) u: I3,
    pub(crate) v: I3,
}

impl LatticePlane {
    pub(crate) fn at(&self, i: i64, j: i64) -> I3 {
        add(self.o, add(mul(self.u, i), mul(self.v, j)))
    }
}

/// A random lattice plane (its basis may be parallel: the plane is then a line).
pub(crate) fn lattice_plane() -> impl Strategy<Value = LatticePlane> {
    (
        lattice_point(PLANE_ORIGIN),
        lattice_vector(PLANE_BASIS),
        lattice_vector(PLANE_BASIS),
    )
        .prop_map(|(o, u, v)| LatticePlane { o, u, v })
}

fn coeffs() -> impl Strategy<Value = [(i64, i64); 4]> {
    let c = || (-PLANE_COEFF..=PLANE_COEFF, -PLANE_COEFF..=PLANE_COEFF);
    [c(), c(), c(), c()]
}

fn placed_four(plan: &Plan, pts: [I3; 4], family: &'static str) -> OrientCase {
    let placed = Placed::new(plan, &pts);
    let [a, b, c, d] = pts.map(|p| placed.p(p));
    OrientCase { a, b, c, d, family }
}

fn coplanar_case(plan: &Plan, plane: &LatticePlane, ij: [(i64, i64); 4]) -> OrientCase {
    placed_four(plan, ij.map(|(i, j)| plane.at(i, j)), "exact_coplanar")
}

/// Four exactly coplanar points: lattice points of a random lattice plane, scaled by a
/// power of two and translated by exact offsets (the face planes of §4.2).
pub fn exact_coplanar() -> impl Strategy<Value = OrientCase> {
    (plan(), lattice_plane(), coeffs()).prop_map(|(plan, plane, ij)| coplanar_case(&plan, &plane, ij))
}

/// Four coplanar points with `d` moved by `n` ulps on one axis, `n` in −64..=64,
/// shrinking to 0 (family `"exact_coplanar"` when `n = 0`).
pub fn nearly_coplanar() -> impl Strategy<Value = OrientCase> {
    (plan(), lattice_plane(), coeffs(), 0..3usize, ulp_offset()).prop_map(|(plan, plane, ij, axis, n)| {
        let mut case = coplanar_case(&plan, &plane, ij);
        case.d[axis] = ulps(case.d[axis], n);
        case.family = if n == 0 { "exact_coplanar" } else { "nearly_coplanar" };
        case
    })
}

/// The classic hard case: `d = a + s (b − a) + t (c − a)` evaluated in f64 for
/// arbitrary `s`, `t`, so `d` is off the plane by rounding only.
pub fn rounded_coplanar() -> impl Strategy<Value = OrientCase> {
    (plan(), lattice_plane(), coeffs(), AFFINE_COEFF, AFFINE_COEFF).prop_map(|(plan, plane, ij, s, t)| {
        let mut case = coplanar_case(&plan, &plane, ij);
        case.d = affine(case.a, case.b, case.c, s, t);
        case.family = "rounded_coplanar";
        case
    })
}

/// `a + s (b − a) + t (c − a)` in f64.
pub(crate) fn affine(a: P3, b: P3, c: P3, s: f64, t: f64) -> P3 {
    [0, 1, 2].map(|k| a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]))
}

/// Four points on one lattice line (some may coincide): every orientation is 0.
pub fn collinear_points() -> impl Strategy<Value = OrientCase> {
    let i = || -PLANE_COEFF..=PLANE_COEFF;
    (plan(), lattice_plane(), [i(), i(), i(), i()])
        .prop_map(|(plan, plane, is)| placed_four(&plan, is.map(|i| plane.at(i, 0)), "collinear"))
}

/// Kettner et al.'s 2D orientation grids lifted to 3D: `a, b, c` are `p_ij, q, r` on
/// `z = 0` and `d = (0, 0, 1)`, so the sign is `orient2d(p_ij, q, r)`. Families
/// `"kettner_a"`, `"kettner_b"`, `"kettner_c"`; shrinks to the grid's base point.
pub fn kettner_orient() -> impl Strategy<Value = OrientCase> {
    (0..KETTNER_CONFIGURATIONS, 0..GRID_SIDE, 0..GRID_SIDE).prop_map(|(g, i, j)| {
        let grids = kettner_grids();
        grids[g % grids.len()].orient_case(i, j)
    })
}

/// Any orientation family: exact coplanar first, then nearly, rounded, collinear and
/// Kettner.
pub fn orient_case() -> impl Strategy<Value = OrientCase> {
    prop_oneof![
        exact_coplanar(),
        nearly_coplanar(),
        rounded_coplanar(),
        collinear_points(),
        kettner_orient(),
    ]
}
