//! Cases for `orient_dir(a, b, c, r)` and `proj_dot(a, b, c, r)` (definitions 2 and 3):
//! directions in, or a few ulps off, the plane of the triangle (a face seen edge-on,
//! fig. 4.9b–d), along an edge, and directions after which two edges project to
//! orthogonal (or null) vectors (the projection on π of §4.2, fig. 4.7).

use crate::frame::{Placed, Plan, plan};
use crate::lattice::{I3, add, cross, is_zero, lattice_vector, mul, orthogonal_to, sub, to_f64};
use crate::orient::{LatticePlane, affine, lattice_plane};
use crate::symmetry::Symmetry;
use crate::types::{DirCase, DirDesc, P3};
use crate::ulps::{ulp_offset, ulps};
use proptest::prelude::*;

/// Largest |coefficient| of the direction in the triangle's edge basis.
pub const DIR_COEFF: i64 = 4;
/// Range of the coefficients of the rounded in-plane direction.
pub const ROUNDED_COEFF: std::ops::Range<f64> = -2.0..2.0;
/// Largest |component| of the direction and helper vectors of the `proj_dot` cases.
pub const PROJ_VECTOR: i64 = 8;
/// Largest |coefficient| of the components along `r` in the `proj_dot` cases.
pub const PROJ_ALONG: i64 = 4;

/// Shape of an exact direction before placement: the triangle and `r`, plus the
/// origin used when `r` is given as two points.
struct DirDraft {
    tri: [I3; 3],
    r: I3,
    origin: I3,
}

/// Places the draft; `as_points` chooses the two-point form; `n` ulps are added to
/// one coordinate of the vector (or of the second point).
fn place(plan: &Plan, d: &DirDraft, as_points: bool, axis: usize, n: i64) -> (P3, P3, P3, DirDesc) {
    let through = add(d.origin, d.r);
    let placed = Placed::new(plan, &[d.tri[0], d.tri[1], d.tri[2], d.origin, through]);
    let [a, b, c] = d.tri.map(|p| placed.p(p));
    let r = if as_points {
        let mut t = placed.p(through);
        t[axis % 3] = ulps(t[axis % 3], n);
        DirDesc::Points(placed.p(d.origin), t)
    } else {
        let linear = Symmetry {
            translate: [0.0; 3],
            ..placed.sym.clone()
        };
        let mut v = linear.apply(to_f64(d.r));
        v[axis % 3] = ulps(v[axis % 3], n);
        DirDesc::Vector(v)
    };
    (a, b, c, r)
}

fn finish(plan: &Plan, d: &DirDraft, opts: (bool, usize, i64), names: [&'static str; 2]) -> DirCase {
    let (a, b, c, r) = place(plan, d, opts.0, opts.1, opts.2);
    DirCase {
        a,
        b,
        c,
        r,
        family: if opts.2 == 0 { names[0] } else { names[1] },
    }
}

fn triangle(plane: &LatticePlane, ij: [(i64, i64); 3]) -> [I3; 3] {
    ij.map(|(i, j)| plane.at(i, j))
}

fn tri_coeffs() -> impl Strategy<Value = [(i64, i64); 3]> {
    let c = || (-DIR_COEFF * 4..=DIR_COEFF * 4, -DIR_COEFF * 4..=DIR_COEFF * 4);
    [c(), c(), c()]
}

fn options() -> impl Strategy<Value = (bool, usize, i64)> {
    (any::<bool>(), 0..3usize, ulp_offset())
}

/// A direction exactly in the triangle's plane (`α (b − a) + β (c − a)`), then moved
/// by `n` ulps on one coordinate, `n` shrinking to 0. Families `"dir_in_plane"` and
/// `"dir_in_plane_ulps"`.
pub fn dir_in_plane() -> impl Strategy<Value = DirCase> {
    let k = || -DIR_COEFF..=DIR_COEFF;
    (plan(), lattice_plane(), tri_coeffs(), k(), k(), options()).prop_map(|(plan, plane, ij, al, be, opts)| {
        let tri = triangle(&plane, ij);
        let (u, v) = (sub(tri[1], tri[0]), sub(tri[2], tri[0]));
        let r = add(mul(u, al), mul(v, be));
        let r = if is_zero(r) { plane.u } else { r };
        let d = DirDraft {
            tri,
            r,
            origin: plane.o,
        };
        finish(&plan, &d, opts, ["dir_in_plane", "dir_in_plane_ulps"])
    })
}

/// A direction `fl(s (b − a) + t (c − a))` for arbitrary `s`, `t`: in the plane up to
/// the rounding of one evaluation. Family `"dir_in_plane_rounded"`.
pub fn dir_in_plane_rounded() -> impl Strategy<Value = DirCase> {
    (plan(), lattice_plane(), tri_coeffs(), ROUNDED_COEFF, ROUNDED_COEFF).prop_map(|(plan, plane, ij, s, t)| {
        let d = DirDraft {
            tri: triangle(&plane, ij),
            r: plane.u,
            origin: plane.o,
        };
        let (a, b, c, _) = place(&plan, &d, false, 0, 0);
        let rounded = affine(a, b, c, s, t);
        let v = [0, 1, 2].map(|k| rounded[k] - a[k]);
        let v = if v == [0.0; 3] {
            [0, 1, 2].map(|k| b[k] - a[k])
        } else {
            v
        };
        DirCase {
            a,
            b,
            c,
            r: DirDesc::Vector(v),
            family: "dir_in_plane_rounded",
        }
    })
}

/// A direction along one edge of the triangle (`b − a`, `c − b` or `a − c`; as two
/// points it is the edge itself), then moved by `n` ulps, `n` shrinking to 0.
/// Families `"dir_along_edge"` and `"dir_along_edge_ulps"`.
pub fn dir_along_edge() -> impl Strategy<Value = DirCase> {
    (plan(), lattice_plane(), tri_coeffs(), 0..3usize, options()).prop_map(|(plan, plane, ij, e, opts)| {
        let tri = triangle(&plane, ij);
        let (from, to) = (tri[e], tri[(e + 1) % 3]);
        let r = if from == to { plane.u } else { sub(to, from) };
        let d = DirDraft { tri, r, origin: from };
        finish(&plan, &d, opts, ["dir_along_edge", "dir_along_edge_ulps"])
    })
}

/// Edges whose projections orthogonal to `r` are exactly orthogonal: `b − a =
/// r × k + κ r` and `c − a = α r × (r × k) + λ r`; then moved by `n` ulps, `n`
/// shrinking to 0. Families `"proj_orthogonal"` and `"proj_orthogonal_ulps"`.
pub fn proj_orthogonal() -> impl Strategy<Value = DirCase> {
    let k = || -PROJ_ALONG..=PROJ_ALONG;
    let v = || lattice_vector(PROJ_VECTOR);
    (plan(), v(), v(), v(), (k(), k(), k()), options()).prop_map(
        |(plan, a, r, helper, (kappa, alpha, lambda), opts)| {
            let u0 = orthogonal_to(r, helper);
            let w0 = cross(r, u0);
            let alpha = if alpha == 0 { 1 } else { alpha };
            let b = add(a, add(u0, mul(r, kappa)));
            let c = add(a, add(mul(w0, alpha), mul(r, lambda)));
            let d = DirDraft {
                tri: [a, b, c],
                r,
                origin: a,
            };
            finish(&plan, &d, opts, ["proj_orthogonal", "proj_orthogonal_ulps"])
        },
    )
}

/// An edge parallel to `r` (`b − a = κ r`, κ ≠ 0): its projection is null, so
/// `proj_dot` is exactly 0 whatever `c`. Family `"proj_parallel"`.
pub fn proj_parallel() -> impl Strategy<Value = DirCase> {
    let v = || lattice_vector(PROJ_VECTOR);
    (plan(), v(), v(), v(), 1..=PROJ_ALONG, any::<bool>()).prop_map(|(plan, a, r, w, kappa, as_points)| {
        let d = DirDraft {
            tri: [a, add(a, mul(r, kappa)), add(a, w)],
            r,
            origin: a,
        };
        finish(&plan, &d, (as_points, 0, 0), ["proj_parallel", "proj_parallel"])
    })
}

/// Any direction family, exact in-plane first.
pub fn dir_case() -> impl Strategy<Value = DirCase> {
    prop_oneof![
        dir_in_plane(),
        dir_along_edge(),
        dir_in_plane_rounded(),
        proj_orthogonal(),
        proj_parallel(),
    ]
}
