//! Unconnected geometry in contact (§5.1, fig. 5.2; §6.2, fig. 6.1–6.2): collinear
//! edges of different faces, coplanar faces of different objects (coincident,
//! touching along an edge or at a vertex, overlapping, contained, disjoint, an ε gap
//! apart) and boxes resting against each other.

use crate::draft::{Built, Draft};
use crate::frame::{Plan, plan};
use crate::lattice::{I3, add, cross, is_zero, lattice_vector, mul, orthogonal_to, shl, to_f64};
use crate::orient::{LatticePlane, lattice_plane};
use crate::polyhedra::cuboid;
use crate::types::SceneCase;
use crate::ulps::eps_factor;
use proptest::prelude::*;

/// Largest |component| of the helper vectors.
const HELPER_MAX: i64 = 8;
/// Range of the half-length of the collinear edges, in coarse units.
const EDGE_HALF: std::ops::RangeInclusive<i64> = 4..=32;
/// Range of the sides of the coplanar parallelograms, in plane steps.
const QUAD_SIDE: std::ops::RangeInclusive<i64> = 2..=8;
/// Largest |offset| of the second parallelogram along the first's edge, in plane steps.
const QUAD_SHIFT: i64 = 8;
/// Largest |slide| of the second box across the contact face, in coarse units.
const BOX_SLIDE: i64 = 64;
/// Range of the half-size of the boxes, in coarse units.
const BOX_HALF: std::ops::RangeInclusive<i64> = 8..=64;

/// Names of the collinear-edge families, by mode.
const COLLINEAR_NAMES: [&str; 4] = [
    "collinear_identical",
    "collinear_touching",
    "collinear_overlapping",
    "collinear_contained",
];
/// Names of the coplanar-face families, by mode.
const COPLANAR_NAMES: [&str; 7] = [
    "coplanar_identical",
    "coplanar_edge_contact",
    "coplanar_vertex_contact",
    "coplanar_overlapping",
    "coplanar_contained",
    "coplanar_disjoint",
    "coplanar_eps_gap",
];

/// Choices of a collinear-edges case.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct CollinearParams {
    e: I3,
    w1: I3,
    w2: I3,
    half: i64,
    mode: usize,
    side: usize,
    flips: [bool; 2],
}

pub(crate) fn collinear_params() -> impl Strategy<Value = CollinearParams> {
    let v = || lattice_vector(HELPER_MAX);
    (
        v(),
        v(),
        v(),
        EDGE_HALF,
        0..COLLINEAR_NAMES.len(),
        0..3usize,
        [any::<bool>(), any::<bool>()],
    )
        .prop_map(|(e, w1, w2, half, mode, side, flips)| CollinearParams {
            e,
            w1,
            w2,
            half,
            mode,
            side,
            flips,
        })
}

/// Two triangles of different objects whose edges lie on one line: the same segment,
/// touching at an endpoint, overlapping or contained; the second triangle on the
/// other side of the first's plane, on the same side (overlapping coplanar faces) or
/// in another plane.
pub(crate) fn build_collinear(plan: &Plan, p: &CollinearParams) -> Built {
    let l = p.half;
    let (s3, s4) = [(-2 * l, 2 * l), (2 * l, 4 * l), (l, 3 * l), (-l, l)][p.mode % 4];
    let n1 = orthogonal_to(p.e, p.w1);
    let apex2_dir = [mul(n1, -1), n1, orthogonal_to(p.e, p.w2)][p.side % 3];
    let coarse = [
        mul(p.e, -2 * l),
        mul(p.e, 2 * l),
        n1,
        mul(p.e, s3),
        mul(p.e, s4),
        add(mul(p.e, (s3 + s4) / 2), apex2_dir),
    ];
    let b = plan.coarse_shift(&coarse);
    let u = coarse.map(|c| shl(c, b));
    let mut d = Draft::default();
    d.face_of(&[u[0], u[1], u[2]]);
    d.face_of(&[u[3], u[4], u[5]]);
    for (f, &flip) in p.flips.iter().enumerate() {
        if flip {
            d.flip_face(f);
        }
    }
    let target = Built::target_with(u[3], (u[0], u[1]), Some([u[0], u[1], u[2]]), &d);
    Built {
        plan: plan.clone(),
        draft: d,
        target,
        family: COLLINEAR_NAMES[p.mode % 4],
        vertex_ulps: None,
    }
}

/// Choices of a coplanar-faces case.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct CoplanarParams {
    plane: LatticePlane,
    sides: [i64; 4],
    shift: i64,
    mode: usize,
    factor: f64,
    opposite: bool,
}

pub(crate) fn coplanar_params() -> impl Strategy<Value = CoplanarParams> {
    let s = || QUAD_SIDE;
    (
        lattice_plane(),
        [s(), s(), s(), s()],
        -QUAD_SHIFT..=QUAD_SHIFT,
        0..COPLANAR_NAMES.len(),
        eps_factor(),
        any::<bool>(),
    )
        .prop_map(|(plane, sides, shift, mode, factor, opposite)| CoplanarParams {
            plane,
            sides,
            shift,
            mode,
            factor,
            opposite,
        })
}

/// The second parallelogram, in doubled plane steps `[i0, i1] × [j0, j1]`.
fn second_quad(p: &CoplanarParams) -> [i64; 4] {
    let [a, b, a2, b2] = p.sides.map(|s| 2 * s);
    let j0 = (2 * p.shift).clamp(2 - b2, b - 2);
    match p.mode {
        0 => [0, a, 0, b],
        1 => [a, a + a2, j0, j0 + b2],
        2 => [a, a + a2, b, b + b2],
        3 => [a / 2, a / 2 + a2, j0, j0 + b2],
        4 => [1, a - 1, 1, b - 1],
        5 => [
            a + 2 * (1 + p.shift.abs()),
            a + 2 * (1 + p.shift.abs()) + a2,
            j0,
            j0 + b2,
        ],
        _ => [a, a + a2, j0, j0 + b2],
    }
}

fn quad(plane: &LatticePlane, r: [i64; 4]) -> [I3; 4] {
    [(r[0], r[2]), (r[1], r[2]), (r[1], r[3]), (r[0], r[3])].map(|(i, j)| plane.at(i, j))
}

/// Two parallelograms of different objects in one lattice plane, by mode: coincident,
/// sharing part of an edge, touching at a corner, overlapping, one inside the other,
/// disjoint, or an ε multiple apart (the gap is rounded to the lattice unit); the
/// second faces the other way when `opposite` (a box resting on a floor).
pub(crate) fn build_coplanar(plan: &Plan, p: &CoplanarParams) -> Built {
    let mut plane = p.plane.clone();
    if is_zero(cross(plane.u, plane.v)) {
        plane.v = orthogonal_to(plane.u, plane.v);
    }
    let [a, b] = [2 * p.sides[0], 2 * p.sides[1]];
    let (qa, qb) = (quad(&plane, [0, a, 0, b]), quad(&plane, second_quad(p)));
    let coarse: Vec<I3> = qa.iter().chain(qb.iter()).copied().collect();
    let bits = plan.coarse_shift(&coarse);
    let ua = qa.map(|c| shl(c, bits));
    let gap = if p.mode == 6 {
        eps_gap(plan, &plane, p.factor)
    } else {
        [0; 3]
    };
    let ub = qb.map(|c| add(shl(c, bits), gap));
    let mut d = Draft::default();
    d.face_of(&ua);
    d.face_of(&ub);
    if p.opposite {
        d.flip_face(1);
    }
    let target = Built::target_with(ub[0], (ua[1], ua[2]), Some([ua[0], ua[1], ua[2]]), &d);
    let family = COPLANAR_NAMES[p.mode % COPLANAR_NAMES.len()];
    Built {
        plan: plan.clone(),
        draft: d,
        target,
        family,
        vertex_ulps: None,
    }
}

/// The in-plane shift along `u` that opens a gap of `factor · ε` across lines of
/// direction `v` (rounded to whole units).
fn eps_gap(plan: &Plan, plane: &LatticePlane, factor: f64) -> I3 {
    let v = to_f64(plane.v);
    let n = to_f64(cross(plane.u, plane.v));
    let len = |x: [f64; 3]| (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    let g = factor * plan.eps_units() as f64 * len(v) / len(n);
    mul(plane.u, g.round().max(1.0) as i64)
}

/// Choices of a box-contact case.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct BoxParams {
    half: i64,
    dy: i64,
    dz: i64,
    gap: bool,
    factor: f64,
}

pub(crate) fn box_params() -> impl Strategy<Value = BoxParams> {
    (
        BOX_HALF,
        -BOX_SLIDE..=BOX_SLIDE,
        -BOX_SLIDE..=BOX_SLIDE,
        any::<bool>(),
        eps_factor(),
    )
        .prop_map(|(half, dy, dz, gap, factor)| BoxParams {
            half,
            dy,
            dz,
            gap,
            factor,
        })
}

/// Two cubes, unconnected, the second resting against the first's `+x` face (face
/// to face with opposite normals, partly overlapping), or an ε multiple away along x
/// (exact for the dyadic multiples).
pub(crate) fn build_boxes(plan: &Plan, p: &BoxParams) -> Built {
    let s = p.half;
    let (dy, dz) = (p.dy.clamp(-s, s), p.dz.clamp(-s, s));
    let first = cuboid([-s; 3], [s; 3]);
    let second = cuboid([s, -s + dy, -s + dz], [3 * s, s + dy, s + dz]);
    let mut coarse = first.clone();
    coarse.append(&second);
    let bits = plan.coarse_shift(&coarse.vertices);
    let gap = if p.gap {
        (p.factor * plan.eps_units() as f64).round() as i64
    } else {
        0
    };
    let mut d = first.shifted(bits);
    let mut moved = second.shifted(bits);
    moved.vertices.iter_mut().for_each(|v| v[0] += gap);
    d.append(&moved);
    let contact = d.face_points(5);
    let plane = [contact[0], contact[1], contact[2]];
    let target = Built::target_with(moved.vertices[0], (contact[0], contact[1]), Some(plane), &d);
    let family = if p.gap { "box_eps_gap" } else { "box_contact" };
    Built {
        plan: plan.clone(),
        draft: d,
        target,
        family,
        vertex_ulps: None,
    }
}

/// Two triangles of different objects with edges on one line (identical, touching,
/// overlapping or contained segments), coplanar or not (§5.1, fig. 5.2).
pub fn collinear_edges() -> impl Strategy<Value = SceneCase> {
    (plan(), collinear_params()).prop_map(|(plan, p)| build_collinear(&plan, &p).scene_case())
}

/// Two faces of different objects in one plane: coincident, edge or vertex contact,
/// overlapping, contained, disjoint, or an ε multiple apart; same or opposite facing.
pub fn coplanar_faces() -> impl Strategy<Value = SceneCase> {
    (plan(), coplanar_params()).prop_map(|(plan, p)| build_coplanar(&plan, &p).scene_case())
}

/// Two unconnected cubes in face contact, or an ε multiple apart (§6.2, contacts).
pub fn box_contact() -> impl Strategy<Value = SceneCase> {
    (plan(), box_params()).prop_map(|(plan, p)| build_boxes(&plan, &p).scene_case())
}
