//! Construction-level checks: the exact offsets are exactly ε multiples.

use crate::cases::{point_case, segment_case};
use crate::contact::{build_collinear, build_coplanar, collinear_params, coplanar_params};
use crate::exact::{exact_collinear, exact_on_segment, exact_orient3d, exact_point_line_cmp};
use crate::frame::plan;
use crate::lattice::{lattice_point, lattice_vector};
use crate::lines::{EDGE_KINDS, LineKind, VERTEX_KINDS, line_spec};
use crate::slivers::{build_sliver, build_t, build_tiny, sliver_params, t_params, tiny_params};
use crate::types::{Line, P3};
use crate::ulps::Offset;
use proptest::prelude::*;
use std::cmp::Ordering;

/// Factors whose ε multiple is computed exactly.
fn dyadic(f: f64) -> bool {
    [0.0, 0.5, 1.0, 2.0].contains(&f)
}

fn expected(f: f64) -> Ordering {
    f.partial_cmp(&1.0).unwrap_or(Ordering::Equal)
}

fn mid(a: P3, b: P3) -> P3 {
    [0, 1, 2].map(|k| (a[k] + b[k]) / 2.0)
}

fn line(a: P3, b: P3) -> Line {
    Line { origin: a, through: b }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]

    #[test]
    fn vertex_grazing_is_an_exact_multiple(plan in plan(), p in lattice_point(64), spec in line_spec(&VERTEX_KINDS)) {
        let c = point_case(&plan, p, &spec);
        let cmp = exact_point_line_cmp(c.p, &c.line, c.eps);
        match spec.kind {
            LineKind::GrazeVertex => prop_assert_eq!(cmp, Some(expected(spec.factor))),
            LineKind::ThroughVertex => prop_assert_eq!(exact_point_line_cmp(c.p, &c.line, 0.0), Some(Ordering::Equal)),
            _ => {}
        }
    }

    #[test]
    fn edge_grazing_is_an_exact_multiple(
        plan in plan(), c in lattice_point(64), k in lattice_vector(4), half in 2i64..=16,
        perp in any::<bool>(), spec in line_spec(&EDGE_KINDS),
    ) {
        let s = segment_case(&plan, c, k, half, perp, &spec);
        let want = Some(expected(spec.factor));
        let (da, db) = (exact_point_line_cmp(s.a, &s.line, s.eps), exact_point_line_cmp(s.b, &s.line, s.eps));
        let dm = exact_point_line_cmp(mid(s.a, s.b), &s.line, s.eps);
        match spec.kind {
            LineKind::GrazeEndpoint => {
                prop_assert_eq!(da, want);
                if dyadic(spec.factor) {
                    let d = s.eps * spec.factor;
                    prop_assert!(exact_point_line_cmp(s.b, &s.line, d) != Some(Ordering::Less));
                }
            }
            LineKind::GrazeEdge if perp || !dyadic(spec.factor) => prop_assert_eq!(dm, want),
            LineKind::ParallelEdge if perp || !dyadic(spec.factor) => {
                prop_assert_eq!(da, want);
                prop_assert_eq!(db, want);
            }
            LineKind::AlongEdge => {
                prop_assert_eq!(exact_collinear(s.a, s.b, s.line.origin), Some(true));
                prop_assert_eq!(exact_collinear(s.a, s.b, s.line.through), Some(true));
            }
            LineKind::ThroughEdgePoint => prop_assert_eq!(exact_on_segment(s.a, s.b, s.line.through), Some(true)),
            _ => {}
        }
    }

    #[test]
    fn sliver_height_is_an_exact_multiple(plan in plan(), p in sliver_params()) {
        let b = build_sliver(&plan, &p);
        let c = b.scene_case();
        let v = &c.scene.vertices;
        let cmp = exact_point_line_cmp(v[2], &line(v[0], v[1]), c.eps);
        let f = p_factor(&b);
        if f == 0.0 {
            prop_assert_eq!(exact_collinear(v[0], v[1], v[2]), Some(true));
        }
        prop_assert_eq!(cmp, Some(expected(f)));
        for q in &v[2..] {
            prop_assert_eq!(exact_orient3d(v[0], v[1], b_top(&c.scene.vertices), *q), Some(0));
        }
    }

    #[test]
    fn tiny_triangles_have_the_stated_size(plan in plan(), p in tiny_params()) {
        let b = build_tiny(&plan, &p);
        let c = b.scene_case();
        let t = c.scene.face_points(0);
        let len = |a: P3, b: P3| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
        let diam = len(t[0], t[1]).max(len(t[1], t[2])).max(len(t[2], t[0]));
        let ratio = diam / c.eps;
        prop_assert!(crate::ulps::TINY_FACTORS.iter().any(|f| (ratio / f - 1.0).abs() < 0.01), "{}", ratio);
        for q in &c.scene.vertices[3..] {
            prop_assert_eq!(exact_orient3d(t[0], t[1], t[2], *q), Some(0));
        }
    }

    #[test]
    fn t_junctions_are_on_or_off_by_the_stated_amount(plan in plan(), p in t_params()) {
        let b = build_t(&plan, &p);
        let c = b.scene_case();
        let v = &c.scene.vertices;
        let edge = line(v[0], v[1]);
        match c.family {
            "t_junction" | "t_junction_folded" => {
                prop_assert_eq!(exact_on_segment(v[0], v[1], v[3]), Some(true));
            }
            "t_junction_eps" | "t_junction_folded_eps" => {
                let Offset::Eps(f) = t_offset(&b) else { unreachable!() };
                prop_assert_eq!(exact_point_line_cmp(v[3], &edge, c.eps), Some(expected(f)));
            }
            _ => {}
        }
        if c.family == "t_junction" || c.family == "t_junction_eps" {
            for q in &v[3..] {
                prop_assert_eq!(exact_orient3d(v[0], v[1], v[2], *q), Some(0));
            }
        }
    }

    #[test]
    fn coplanar_and_collinear_contacts_are_exact(plan in plan(), p in coplanar_params(), q in collinear_params()) {
        let c = build_coplanar(&plan, &p).scene_case();
        let v = &c.scene.vertices;
        for x in &v[3..] {
            prop_assert_eq!(exact_orient3d(v[0], v[1], v[2], *x), Some(0));
        }
        let c = build_collinear(&plan, &q).scene_case();
        let v = &c.scene.vertices;
        prop_assert_eq!(exact_collinear(v[0], v[1], v[3]), Some(true));
        prop_assert_eq!(exact_collinear(v[0], v[1], v[4]), Some(true));
    }
}

/// The top neighbour of a sliver strip, or the apex when alone (same plane).
fn b_top(v: &[P3]) -> P3 {
    if v.len() > 4 { v[4] } else { v[2] }
}

/// The distance from `p` to the line through `a` and `b`, over ε, in f64.
fn offset_factor(a: crate::lattice::I3, b: crate::lattice::I3, p: crate::lattice::I3, eps_units: i64) -> f64 {
    let (a, b, p) = (
        crate::lattice::to_f64(a),
        crate::lattice::to_f64(b),
        crate::lattice::to_f64(p),
    );
    let (u, w) = ([0, 1, 2].map(|k| b[k] - a[k]), [0, 1, 2].map(|k| p[k] - a[k]));
    let n = [
        u[1] * w[2] - u[2] * w[1],
        u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0],
    ];
    let norm = |v: [f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    norm(n) / norm(u) / eps_units as f64
}

/// The entry of `factors` nearest to `f`.
fn nearest(factors: &[f64], f: f64) -> f64 {
    *factors
        .iter()
        .min_by(|x, y| (*x - f).abs().total_cmp(&(*y - f).abs()))
        .unwrap_or(&1.0)
}

/// The height factor of a built sliver.
fn p_factor(b: &crate::draft::Built) -> f64 {
    let v = &b.draft.vertices;
    nearest(
        &crate::ulps::SLIVER_FACTORS,
        offset_factor(v[0], v[1], v[2], b.plan.eps_units()),
    )
}

/// The ε offset of a built T-junction.
fn t_offset(b: &crate::draft::Built) -> Offset {
    let v = &b.draft.vertices;
    Offset::Eps(nearest(
        &crate::ulps::EPS_FACTORS,
        offset_factor(v[0], v[1], v[3], b.plan.eps_units()),
    ))
}
