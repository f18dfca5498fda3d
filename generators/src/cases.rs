//! The line cases: a vertex, an edge, a face or a scene with a query line aimed at a
//! degenerate feature of it. Families are named `"<geometry>/<line kind>"`, e.g.
//! `"t_junction/through_vertex"` or `"sliver/graze_edge"`.

use crate::contact::{box_params, build_boxes, build_collinear, build_coplanar, collinear_params, coplanar_params};
use crate::draft::Built;
use crate::frame::{Placed, Plan, plan};
use crate::lattice::{I3, add, lattice_point, lattice_vector, mul, orthogonal_to, shl, sub, to_f64};
use crate::lines::{ALL_KINDS, EDGE_KINDS, LineSpec, Target, VERTEX_KINDS, line_spec};
use crate::names::{Geometry, family};
use crate::polyhedra::{FAN_SIDES, POLYHEDRON_KINDS, SPHERE_BANDS, build_fan, build_polyhedron, fan_params};
use crate::slivers::{build_sliver, build_t, build_tiny, sliver_params, t_params, tiny_params};
use crate::types::{FaceLineCase, P3, PointLineCase, SceneLineCase, SegmentLineCase, bbox_diagonal};
use proptest::prelude::*;

/// Largest |coordinate| of a vertex or segment centre, in coarse units.
const CENTRE_MAX: i64 = 64;
/// Half-size of the coarse box that sets the size of a point case.
const POINT_BOX: i64 = 64;
/// Largest |component| of a segment's coarse direction.
const SEGMENT_DIR: i64 = 4;
/// Range of a segment's half-length, in multiples of its direction.
const SEGMENT_HALF: std::ops::RangeInclusive<i64> = 2..=16;

fn scale_of(points: &[P3], line: &crate::types::Line) -> f64 {
    let mut all = points.to_vec();
    all.extend([line.origin, line.through]);
    bbox_diagonal(&all)
}

pub(crate) fn point_case(plan: &Plan, p: I3, spec: &LineSpec) -> PointLineCase {
    let corner = [POINT_BOX; 3];
    let bits = plan.coarse_shift(&[sub(p, corner), add(p, corner)]);
    let v = shl(p, bits);
    let size = bbox_diagonal(&[to_f64(shl(sub(p, corner), bits)), to_f64(shl(add(p, corner), bits))]);
    let target = Target {
        v,
        edge: (v, v),
        plane: None,
        size,
    };
    let line = spec.build(&target, plan);
    let placed = Placed::new(plan, &[v, line.origin, line.through]);
    let (p, line) = (placed.p(v), line.finish(&placed));
    let scale = scale_of(&[p], &line);
    PointLineCase {
        p,
        line,
        eps: placed.eps,
        scale,
        family: family(Geometry::Point, spec.kind),
    }
}

/// A vertex and a line through it (exactly, with the vertex as `through` or strictly
/// inside), a few ulps off, through a rounded point, grazing it at an ε multiple
/// (exactly ε at factor 1), or random near it (§4.2, fig. 4.3).
pub fn point_line_case() -> impl Strategy<Value = PointLineCase> {
    (plan(), lattice_point(CENTRE_MAX), line_spec(&VERTEX_KINDS))
        .prop_map(|(plan, p, spec)| point_case(&plan, p, &spec))
}

pub(crate) fn segment_case(plan: &Plan, c: I3, k: I3, half: i64, perp: bool, spec: &LineSpec) -> SegmentLineCase {
    let e = if perp { orthogonal_to(plan.pyth().0, k) } else { k };
    let (a, b) = (sub(c, mul(e, half)), add(c, mul(e, half)));
    let bits = plan.coarse_shift(&[a, b]);
    let (a, b) = (shl(a, bits), shl(b, bits));
    let size = bbox_diagonal(&[to_f64(a), to_f64(b)]);
    let target = Target {
        v: a,
        edge: (a, b),
        plane: None,
        size,
    };
    let line = spec.build(&target, plan);
    let placed = Placed::new(plan, &[a, b, line.origin, line.through]);
    let (a, b, line) = (placed.p(a), placed.p(b), line.finish(&placed));
    let scale = scale_of(&[a, b], &line);
    let geometry = if perp {
        Geometry::Segment
    } else {
        Geometry::SegmentOblique
    };
    SegmentLineCase {
        a,
        b,
        line,
        eps: placed.eps,
        scale,
        family: family(geometry, spec.kind),
    }
}

/// An edge and a line along its supporting line (exactly, or a few ulps off), through
/// an endpoint or an exact interior point, grazing its interior or an endpoint at an
/// ε multiple, parallel to it at an ε multiple, or random (§4.2, fig. 4.3). For the
/// `"segment/…"` families the offsets are exact (ε exactly at factor 1); for
/// `"segment_oblique/…"` the edge direction is arbitrary and interior grazing offsets
/// are rounded to the lattice unit.
pub fn segment_line_case() -> impl Strategy<Value = SegmentLineCase> {
    (
        plan(),
        (
            lattice_point(CENTRE_MAX),
            lattice_vector(SEGMENT_DIR),
            SEGMENT_HALF,
            any::<bool>(),
        ),
        line_spec(&EDGE_KINDS),
    )
        .prop_map(|(plan, (c, k, half, oblique), spec)| segment_case(&plan, c, k, half, !oblique, &spec))
}

fn face_case(b: &Built, geometry: Geometry, spec: &LineSpec) -> FaceLineCase {
    let line = spec.build(&b.target, &b.plan);
    let (placed, scene) = b.place(&[line.origin, line.through]);
    let face = scene.face_points(0);
    let line = line.finish(&placed);
    let scale = scale_of(&face, &line);
    FaceLineCase {
        face,
        line,
        eps: placed.eps,
        scale,
        family: family(geometry, spec.kind),
    }
}

/// A convex face and a line: inside its plane (exactly or a few ulps off), through a
/// vertex, along an edge, through an edge point, grazing, parallel to an edge, or
/// random. Faces: a lattice parallelogram (`"face/…"`), a sliver of height
/// `factor · ε` (`"sliver/…"`), a triangle smaller than ε (`"tiny_face/…"`)
/// (§4.2, fig. 4.4–4.6; §4.3, fig. 4.10).
pub fn face_line_case() -> impl Strategy<Value = FaceLineCase> {
    let spec = || line_spec(&ALL_KINDS);
    prop_oneof![
        (plan(), coplanar_params(), spec()).prop_map(|(plan, p, s)| face_case(
            &build_coplanar(&plan, &p),
            Geometry::Face,
            &s
        )),
        (plan(), sliver_params(), spec()).prop_map(|(plan, p, s)| face_case(
            &build_sliver(&plan, &p),
            Geometry::Sliver,
            &s
        )),
        (plan(), tiny_params(), spec()).prop_map(|(plan, p, s)| face_case(
            &build_tiny(&plan, &p),
            Geometry::TinyFace,
            &s
        )),
    ]
}

fn scene_case(b: &Built, geometry: Geometry, spec: &LineSpec) -> SceneLineCase {
    let line = spec.build(&b.target, &b.plan);
    let (placed, scene) = b.place(&[line.origin, line.through]);
    let line = line.finish(&placed);
    let scale = scale_of(&scene.vertices, &line);
    SceneLineCase {
        scene,
        line,
        eps: placed.eps,
        scale,
        family: family(geometry, spec.kind),
    }
}

/// A scene and a line aimed at its degenerate feature: a fan's apex (closed, open,
/// flat, saddle, partly flipped), a polyhedron's first face, collinear edges,
/// coplanar faces, boxes in contact, a sliver strip, a tiny face in its mesh, a
/// T-junction vertex (§4.2–4.3, §5.1). The line kinds are those of
/// [`face_line_case`].
pub fn scene_line_case() -> impl Strategy<Value = SceneLineCase> {
    let spec = || line_spec(&ALL_KINDS);
    let shapes = (0..POLYHEDRON_KINDS, FAN_SIDES, SPHERE_BANDS);
    prop_oneof![
        (plan(), fan_params(), spec()).prop_map(|(plan, p, s)| scene_case(&build_fan(&plan, &p), Geometry::Fan, &s)),
        (plan(), shapes, spec()).prop_map(|(plan, (k, n, bands), s)| {
            scene_case(&build_polyhedron(&plan, k, n, bands), Geometry::Polyhedron, &s)
        }),
        (plan(), collinear_params(), spec()).prop_map(|(plan, p, s)| scene_case(
            &build_collinear(&plan, &p),
            Geometry::CollinearEdges,
            &s
        )),
        (plan(), coplanar_params(), spec()).prop_map(|(plan, p, s)| scene_case(
            &build_coplanar(&plan, &p),
            Geometry::CoplanarFaces,
            &s
        )),
        (plan(), box_params(), spec()).prop_map(|(plan, p, s)| scene_case(
            &build_boxes(&plan, &p),
            Geometry::BoxContact,
            &s
        )),
        (plan(), sliver_params(), spec()).prop_map(|(plan, p, s)| scene_case(
            &build_sliver(&plan, &p),
            Geometry::Sliver,
            &s
        )),
        (plan(), tiny_params(), spec()).prop_map(|(plan, p, s)| {
            let mesh = crate::slivers::with_mesh(p);
            scene_case(&build_tiny(&plan, &mesh), Geometry::TinyFace, &s)
        }),
        (plan(), t_params(), spec()).prop_map(|(plan, p, s)| scene_case(&build_t(&plan, &p), Geometry::TJunction, &s)),
    ]
}
