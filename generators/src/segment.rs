//! Points on a segment (§4.2, fig. 4.3: the nearest point of an edge; §6.2: contact
//! vertices lying on an edge). The exact family is exactly on the segment; the
//! rounded family is only as close as one f64 evaluation of `a + t (b − a)` gets.

use crate::frame::{Placed, Plan, plan};
use crate::lattice::{I3, add, lattice_point, mul, shl, sub};
use crate::types::{P3, SegmentPointCase};
use crate::ulps::pow2;
use proptest::prelude::*;

/// Largest |coordinate| of the integer endpoints.
pub const SEGMENT_LATTICE: i64 = 512;
/// The parameter is `j / 2^m` with `m` at most this.
pub const MAX_T_BITS: u32 = 20;

/// Range of the coordinates of rounded endpoints before placement.
pub(crate) const UNIT_COORD: std::ops::Range<f64> = -1.0..1.0;

/// `a + t (b − a)` computed in f64.
pub(crate) fn lerp(a: P3, b: P3, t: f64) -> P3 {
    [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ]
}

fn exact_case(plan: &Plan, a: I3, b: I3, m: u32, j_raw: u64) -> SegmentPointCase {
    let j = (j_raw >> (MAX_T_BITS - m)) as i64;
    let (au, bu) = (shl(a, m), shl(b, m));
    let pu = add(au, mul(sub(b, a), j));
    let placed = Placed::new(plan, &[au, bu, pu]);
    SegmentPointCase {
        a: placed.p(au),
        b: placed.p(bu),
        p: placed.p(pu),
        t: j as f64 * pow2(-(m as i32)),
        family: "segment_point_exact",
    }
}

/// A point exactly on a segment: integer endpoints, `t = j / 2^m`, the whole placed by
/// an exact symmetry, so that `a + t (b − a)` evaluates without rounding to `p`.
/// Shrinks to `t = 0` (the point is the endpoint `a`).
pub fn exact_segment_point() -> impl Strategy<Value = SegmentPointCase> {
    (
        plan(),
        lattice_point(SEGMENT_LATTICE),
        lattice_point(SEGMENT_LATTICE),
        0..=MAX_T_BITS,
        0..=(1u64 << MAX_T_BITS),
    )
        .prop_map(|(plan, a, b, m, j)| {
            let b = if a == b { add(b, [1, 0, 0]) } else { b };
            exact_case(&plan, a, b, m, j)
        })
}

/// A point nearly on a segment: `a + t (b − a)` evaluated in f64 for an arbitrary
/// `t` in [0, 1) and endpoints with full mantissas, so `p` is off the segment by the
/// rounding of that evaluation only.
pub fn rounded_segment_point() -> impl Strategy<Value = SegmentPointCase> {
    let c = || UNIT_COORD;
    (plan(), [c(), c(), c()], [c(), c(), c()], 0.0f64..1.0).prop_map(|(plan, a, b, t)| {
        let sym = plan.symmetry_for(&[[0; 3], [1, 1, 1]]);
        let (a, b) = (sym.apply(a), sym.apply(b));
        SegmentPointCase {
            a,
            b,
            p: lerp(a, b, t),
            t,
            family: "segment_point_rounded",
        }
    })
}

/// Either family, exact first.
pub fn segment_point() -> impl Strategy<Value = SegmentPointCase> {
    prop_oneof![exact_segment_point(), rounded_segment_point()]
}
