//! Faces that are degenerate at the scale of ε (§4.3, fig. 4.10): sliver triangles
//! whose height is a multiple of ε, triangles smaller than ε, and T-junctions (a
//! vertex of one face on, or just off, the interior of another face's edge).

use crate::draft::{Built, Draft};
use crate::frame::{Plan, plan};
use crate::lattice::{I3, add, cross, is_zero, lattice_vector, mul, neg, orthogonal_to, shl, sub, to_f64};
use crate::orient::{LatticePlane, lattice_plane};
use crate::types::SceneCase;
use crate::ulps::{Offset, offset, sliver_factor, tiny_factor};
use proptest::prelude::*;

/// Largest |component| of the helper vector giving a sliver's base direction.
const HELPER_MAX: i64 = 2;
/// Range of the half-length of a sliver base or T-junction edge, in coarse units.
const EDGE_HALF: std::ops::RangeInclusive<i64> = 8..=32;
/// Largest |position| of a sliver apex along its base line, in base directions
/// (clamped to the base for strips, to twice its half-length otherwise).
const APEX_SPAN: i64 = 64;
/// Range of the height of the neighbouring faces, in coarse units.
const NEIGHBOUR_HEIGHT: std::ops::RangeInclusive<i64> = 4..=32;
/// Fraction bits of ε for tiny triangles, so that their size is resolved finely.
const TINY_FRACTION_BITS: u32 = 18;
/// Range of the size of the triangle around a tiny one, in plane steps.
const OUTER_SIZE: std::ops::RangeInclusive<i64> = 4..=16;
/// The tiny triangle's shape in plane steps (centroid at the origin, ccw).
const TINY_SHAPE: [(i64, i64); 3] = [(2, 0), (-1, 2), (-1, -2)];
/// The T-junction vertex sits at `j / 2^T_BITS` along its edge.
const T_BITS: u32 = 6;

/// Choices of a sliver case.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct SliverParams {
    k: I3,
    half: i64,
    height: i64,
    x: i64,
    factor: f64,
    strip: bool,
}

pub(crate) fn sliver_params() -> impl Strategy<Value = SliverParams> {
    (
        lattice_vector(HELPER_MAX),
        EDGE_HALF,
        NEIGHBOUR_HEIGHT,
        -APEX_SPAN..=APEX_SPAN,
        sliver_factor(),
        any::<bool>(),
    )
        .prop_map(|(k, half, height, x, factor, strip)| SliverParams {
            k,
            half,
            height,
            x,
            factor,
            strip,
        })
}

/// A sliver triangle `(a, b, s)`: base `[a, b]`, apex `s` at exactly `factor · ε`
/// from the base line (exact for the dyadic factors, zero area for 0), above the
/// base or beyond its ends; as a strip, between three neighbour faces that share its
/// edges (fig. 4.10).
pub(crate) fn build_sliver(plan: &Plan, p: &SliverParams) -> Built {
    let w = plan.pyth().0;
    let e = orthogonal_to(w, p.k);
    let l = p.half;
    let x = if p.strip {
        p.x.clamp(1 - l, l - 1)
    } else {
        p.x.clamp(-2 * l, 2 * l)
    };
    let coarse = [mul(e, -l), mul(e, l), mul(w, -p.height), mul(w, p.height), mul(e, x)];
    let used = if p.strip { &coarse[..] } else { &coarse[..2] };
    let bits = plan.coarse_shift(used);
    let [a, b, c, top, base] = coarse.map(|v| shl(v, bits));
    let s = add(base, plan.eps_offset(p.factor));
    let mut d = Draft::default();
    let [ia, ib, is] = [a, b, s].map(|v| d.vertex(v));
    d.faces.push(vec![ia, ib, is]);
    if p.strip {
        let (ic, id) = (d.vertex(c), d.vertex(top));
        d.faces.extend([vec![ia, ic, ib], vec![ia, is, id], vec![is, ib, id]]);
    }
    let plane = if p.strip { [a, b, top] } else { [a, b, s] };
    let target = Built::target_with(s, (a, b), Some(plane), &d);
    let family = if p.strip { "sliver_strip" } else { "sliver" };
    Built {
        plan: plan.clone(),
        draft: d,
        target,
        family,
        vertex_ulps: None,
    }
}

/// Choices of a tiny-triangle case.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TinyParams {
    plane: LatticePlane,
    outer: i64,
    factor: f64,
    mesh: bool,
}

pub(crate) fn tiny_params() -> impl Strategy<Value = TinyParams> {
    (lattice_plane(), OUTER_SIZE, tiny_factor(), any::<bool>()).prop_map(|(plane, outer, factor, mesh)| TinyParams {
        plane,
        outer,
        factor,
        mesh,
    })
}

/// A triangle whose diameter is about `factor · ε` (within 1 %), alone or at the
/// centre of a homothetic outer triangle joined to it by three trapezoids, all in
/// one lattice plane.
pub(crate) fn build_tiny(plan: &Plan, p: &TinyParams) -> Built {
    let plan = plan.with_fine_bits(TINY_FRACTION_BITS);
    let mut plane = p.plane.clone();
    if is_zero(cross(plane.u, plane.v)) {
        plane.v = orthogonal_to(plane.u, plane.v);
    }
    let shape = TINY_SHAPE.map(|(i, j)| add(mul(plane.u, i), mul(plane.v, j)));
    let outer = shape.map(|v| add(plane.o, mul(v, p.outer)));
    let bits = plan.coarse_shift(&outer);
    let centre = shl(plane.o, bits);
    let m = tiny_multiplier(&shape, p.factor * plan.eps_units() as f64);
    let tiny = shape.map(|v| add(centre, mul(v, m)));
    let outer = outer.map(|v| shl(v, bits));
    let mut d = Draft::default();
    let t = tiny.map(|v| d.vertex(v));
    d.faces.push(t.to_vec());
    if p.mesh {
        let o = outer.map(|v| d.vertex(v));
        for k in 0..3 {
            let k1 = (k + 1) % 3;
            d.faces.push(vec![o[k], o[k1], t[k1], t[k]]);
        }
    }
    let mut target = Built::target_with(tiny[0], (tiny[0], tiny[1]), Some(outer), &d);
    target.size = Draft {
        vertices: outer.to_vec(),
        faces: Vec::new(),
    }
    .size();
    let family = if p.mesh { "tiny_face_mesh" } else { "tiny_face" };
    Built {
        plan,
        draft: d,
        target,
        family,
        vertex_ulps: None,
    }
}

/// The integer homothety ratio giving `shape` a diameter closest to `diameter`.
fn tiny_multiplier(shape: &[I3; 3], diameter: f64) -> i64 {
    let len = |v: I3| to_f64(v).iter().map(|x| x * x).sum::<f64>().sqrt();
    let diam = (0..3)
        .map(|k| len(sub(shape[k], shape[(k + 1) % 3])))
        .fold(0.0, f64::max);
    (diameter / diam.max(1.0)).round().max(1.0) as i64
}

/// Choices of a T-junction case.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TParams {
    k: I3,
    half: i64,
    height: i64,
    j: i64,
    folded: bool,
    offset: Offset,
    axis: usize,
    away: bool,
}

pub(crate) fn t_params() -> impl Strategy<Value = TParams> {
    let j = 1..(1i64 << T_BITS);
    (
        lattice_vector(HELPER_MAX),
        EDGE_HALF,
        NEIGHBOUR_HEIGHT,
        j,
        any::<bool>(),
        offset(),
        0..3usize,
        any::<bool>(),
    )
        .prop_map(|(k, half, height, j, folded, offset, axis, away)| TParams {
            k,
            half,
            height,
            j,
            folded,
            offset,
            axis,
            away,
        })
}

/// Names of the T-junction families by offset kind (exact, ulps, ε) and folding.
const T_NAMES: [[&str; 2]; 3] = [
    ["t_junction", "t_junction_folded"],
    ["t_junction_ulps", "t_junction_folded_ulps"],
    ["t_junction_eps", "t_junction_folded_eps"],
];

/// A T-junction: face `A = (p, q, r)` and, across the edge `pq`, two faces
/// `(q, t, s)`, `(t, p, s)` sharing `p` and `q` with `A` and a vertex `t` exactly at
/// `j / 64` along `pq`, or moved by a few ulps, or by an ε multiple (exact for the
/// dyadic multiples) into or away from `A`; the two faces are in `A`'s plane or
/// folded out of it.
pub(crate) fn build_t(plan: &Plan, p: &TParams) -> Built {
    let w = plan.pyth().0;
    let e = orthogonal_to(w, p.k);
    let fold = if p.folded { cross(e, w) } else { [0; 3] };
    let (l, h) = (p.half, p.height);
    let coarse = [mul(e, -l), mul(e, l), mul(w, h), add(mul(w, -h), fold)];
    let bits = plan.coarse_shift(&coarse);
    let [a, b, r, s] = coarse.map(|v| shl(v, bits));
    let (step, j) = if bits >= T_BITS {
        (shl(sub(coarse[1], coarse[0]), bits - T_BITS), p.j)
    } else {
        (shl(sub(coarse[1], coarse[0]), bits), p.j >> (T_BITS - bits))
    };
    let mut t = add(a, mul(step, j));
    let (kind, vertex_ulps) = match p.offset {
        Offset::Exact => (0, None),
        Offset::Ulps(n) => (1, Some((3u32, p.axis, n))),
        Offset::Eps(f) => {
            let off = plan.eps_offset(f);
            t = add(t, if p.away { neg(off) } else { off });
            (2, None)
        }
    };
    let mut d = Draft::default();
    let [ia, ib, ir, it, is] = [a, b, r, t, s].map(|v| d.vertex(v));
    d.faces.extend([vec![ia, ib, ir], vec![ib, it, is], vec![it, ia, is]]);
    let target = Built::target_with(t, (a, b), Some([a, b, r]), &d);
    let family = T_NAMES[kind][usize::from(p.folded)];
    Built {
        plan: plan.clone(),
        draft: d,
        target,
        family,
        vertex_ulps,
    }
}

/// A sliver triangle of height `factor · ε`, factor from [0, 0.1, 0.5, 0.99, 1.01, 2]
/// (shrinking to 0), alone or in a strip of neighbours (§4.3, fig. 4.10).
pub fn sliver() -> impl Strategy<Value = SceneCase> {
    (plan(), sliver_params()).prop_map(|(plan, p)| build_sliver(&plan, &p).scene_case())
}

/// A triangle smaller than ε (diameter `factor · ε`) at the centre of a mesh of
/// three trapezoids (§4.3, fig. 4.10); the mesh keeps ε/scale in range.
pub fn tiny_triangle() -> impl Strategy<Value = SceneCase> {
    (plan(), tiny_params()).prop_map(|(plan, p)| build_tiny(&plan, &TinyParams { mesh: true, ..p }).scene_case())
}

/// A T-junction, exact or a few ulps / ε multiples off, flat or folded (§6.2,
/// fig. 6.1: a vertex in contact with an edge); shrinks to the exact flat one.
pub fn t_junction() -> impl Strategy<Value = SceneCase> {
    (plan(), t_params()).prop_map(|(plan, p)| build_t(&plan, &p).scene_case())
}

/// The same tiny-triangle choices with the surrounding mesh.
pub(crate) fn with_mesh(p: TinyParams) -> TinyParams {
    TinyParams { mesh: true, ..p }
}
