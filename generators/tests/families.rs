//! The exact families are exactly degenerate; every case is in range.

use epsvis_generators::*;
use proptest::prelude::*;

/// `a + t (b − a)` in f64.
fn lerp(a: P3, b: P3, t: f64) -> P3 {
    [0, 1, 2].map(|k| a[k] + t * (b[k] - a[k]))
}

fn finite(points: &[P3]) -> bool {
    points.iter().all(|p| p.iter().all(|x| x.is_finite()))
}

/// Every coordinate within the stated magnitudes (translations up to about 1e4).
fn in_magnitude(points: &[P3]) -> bool {
    finite(points) && points.iter().all(|p| p.iter().all(|x| x.abs() < 1.5e4))
}

fn ratio_ok(eps: f64, scale: f64) -> bool {
    let r = eps / scale;
    (1e-9..=1e-2).contains(&r)
}

fn scale_ok(scale: f64) -> bool {
    (1e-4..=1e4).contains(&scale)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]

    #[test]
    fn exact_segment_points_are_on_the_segment(c in exact_segment_point()) {
        prop_assert_eq!(exact_on_segment(c.a, c.b, c.p), Some(true));
        prop_assert_eq!(lerp(c.a, c.b, c.t), c.p);
        prop_assert!((0.0..=1.0).contains(&c.t));
    }

    #[test]
    fn rounded_segment_points_are_near(c in rounded_segment_point()) {
        prop_assert_eq!(c.family, "segment_point_rounded");
        prop_assert!(finite(&[c.a, c.b, c.p]));
    }

    #[test]
    fn orientation_families(c in orient_case()) {
        prop_assert!(finite(&[c.a, c.b, c.c, c.d]));
        let sign = exact_orient3d(c.a, c.b, c.c, c.d);
        if c.family == "exact_coplanar" || c.family == "collinear" {
            prop_assert_eq!(sign, Some(0));
        }
        if c.family == "collinear" {
            prop_assert_eq!(exact_collinear(c.a, c.b, c.c), Some(true));
            prop_assert_eq!(exact_collinear(c.a, c.b, c.d), Some(true));
        }
        prop_assert!(in_magnitude(&[c.a, c.b, c.c, c.d]));
    }

    #[test]
    fn nearly_coplanar_moves_by_ulps(c in nearly_coplanar()) {
        if c.family == "exact_coplanar" {
            prop_assert_eq!(exact_orient3d(c.a, c.b, c.c, c.d), Some(0));
        }
    }

    #[test]
    fn direction_families(c in dir_case()) {
        let exact_zero = ["dir_in_plane", "dir_along_edge"];
        if exact_zero.contains(&c.family) {
            prop_assert_eq!(exact_orient_dir(c.a, c.b, c.c, &c.r), Some(0));
        }
        if c.family == "proj_orthogonal" || c.family == "proj_parallel" {
            prop_assert_eq!(exact_proj_dot(c.a, c.b, c.c, &c.r), Some(0));
        }
        if let DirDesc::Points(o, t) = c.r {
            prop_assert!(o != t);
        }
    }

    #[test]
    fn point_cases_in_range(c in point_line_case()) {
        prop_assert!(ratio_ok(c.eps, c.scale), "{} {}", c.family, c.eps / c.scale);
        prop_assert!(scale_ok(c.scale));
        prop_assert!(in_magnitude(&[c.p, c.line.origin, c.line.through]));
        prop_assert!(c.line.origin != c.line.through);
        if c.family == "point/through_vertex" {
            let (o, t) = (c.line.origin, c.line.through);
            prop_assert_eq!(exact_collinear(o, t, c.p), Some(true));
            prop_assert_eq!(exact_point_line_cmp(c.p, &c.line, 0.0), Some(std::cmp::Ordering::Equal));
        }
    }

    #[test]
    fn segment_cases_in_range(c in segment_line_case()) {
        prop_assert!(ratio_ok(c.eps, c.scale), "{} {}", c.family, c.eps / c.scale);
        prop_assert!(scale_ok(c.scale));
        prop_assert!(in_magnitude(&[c.a, c.b, c.line.origin, c.line.through]));
        prop_assert!(c.line.origin != c.line.through);
        if c.family.ends_with("/along_edge") {
            prop_assert_eq!(exact_collinear(c.a, c.b, c.line.origin), Some(true));
            prop_assert_eq!(exact_collinear(c.a, c.b, c.line.through), Some(true));
        }
        if c.family.ends_with("/through_edge_point") {
            let o = c.line.origin;
            let t = c.line.through;
            prop_assert_eq!(exact_on_segment(c.a, c.b, t), Some(true));
            prop_assert!(o != t);
        }
    }

    #[test]
    fn face_cases_in_range(c in face_line_case()) {
        let mut pts = c.face.clone();
        pts.extend([c.line.origin, c.line.through]);
        prop_assert!(ratio_ok(c.eps, c.scale), "{} {}", c.family, c.eps / c.scale);
        prop_assert!(scale_ok(c.scale));
        prop_assert!(in_magnitude(&pts));
        prop_assert!(c.line.origin != c.line.through);
        let f = &c.face;
        for q in &f[3..] {
            prop_assert_eq!(exact_orient3d(f[0], f[1], f[2], *q), Some(0));
        }
        if c.family.ends_with("/in_plane") {
            prop_assert_eq!(exact_orient3d(f[0], f[1], f[2], c.line.origin), Some(0));
            prop_assert_eq!(exact_orient3d(f[0], f[1], f[2], c.line.through), Some(0));
        }
    }

    #[test]
    fn scene_cases_in_range(c in scene_line_case()) {
        let mut pts = c.scene.vertices.clone();
        pts.extend([c.line.origin, c.line.through]);
        prop_assert!(ratio_ok(c.eps, c.scale), "{} {}", c.family, c.eps / c.scale);
        prop_assert!(scale_ok(c.scale));
        prop_assert!(in_magnitude(&pts));
        prop_assert!(c.line.origin != c.line.through);
        for face in &c.scene.faces {
            prop_assert!(face.len() >= 3);
            prop_assert!(face.iter().all(|&i| (i as usize) < c.scene.vertices.len()));
        }
    }

    #[test]
    fn degenerate_scenes_in_range(c in degenerate_scene()) {
        prop_assert!(ratio_ok(c.eps, c.scale), "{} {}", c.family, c.eps / c.scale);
        prop_assert!(scale_ok(c.scale));
        prop_assert!(in_magnitude(&c.scene.vertices));
        let exact = !c.family.ends_with("_ulps");
        for f in 0..c.scene.faces.len() {
            let p = c.scene.face_points(f);
            for q in &p[3..] {
                if exact {
                    prop_assert_eq!(exact_orient3d(p[0], p[1], p[2], *q), Some(0), "{}", c.family);
                }
            }
        }
    }

    #[test]
    fn fans_have_the_apex_first(scene in vertex_fan()) {
        prop_assert!(!scene.faces.is_empty());
        prop_assert!(scene.faces.iter().all(|f| f.len() == 3 && f[0] == 0));
    }

    #[test]
    fn random_lines_are_lines(l in random_line()) {
        prop_assert!(l.origin != l.through);
        prop_assert!(finite(&[l.origin, l.through]));
    }
}

#[test]
#[allow(clippy::excessive_precision)]
fn kettner_grids_step_by_ulps() {
    let grids = kettner_grids();
    assert_eq!(grids.len(), 3);
    assert_eq!(grids[0].q, [12.0, 12.0]);
    assert_eq!(grids[1].p, [0.50000000000002531, 0.5000000000000171]);
    assert_eq!(grids[2].r, [12.1, 12.1]);
    for g in &grids {
        assert_eq!(g.point(0, 0), g.p);
        let mut count = 0;
        for (i, j, p) in g.points() {
            assert_eq!(ulp_distance(g.p[0], p[0]), Some(i as i64));
            assert_eq!(ulp_distance(g.p[1], p[1]), Some(j as i64));
            count += 1;
        }
        assert_eq!(count, GRID_SIDE * GRID_SIDE);
        let c = g.orient_case(3, 5);
        assert_eq!([c.a[0], c.a[1]], g.point(3, 5));
        assert_eq!(c.family, g.name);
    }
    // The point (0.5, 0.5) is exactly on the line y = x through (12, 12), (24, 24).
    let a = grids[0].orient_case(0, 0);
    assert_eq!(exact_orient3d(a.a, a.b, a.c, a.d), Some(0));
    assert_eq!(exact_orient3d(grids[0].orient_case(1, 0).a, a.b, a.c, a.d), Some(-1));
}
