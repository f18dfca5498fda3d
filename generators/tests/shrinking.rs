//! Shrinking reaches the exact degeneracy: a value tree simplified as far as it goes
//! (as when every simpler value still fails) is the exact case.

use epsvis_generators::*;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;

/// Trees drawn per strategy.
const DRAWS: usize = 24;

/// Fully shrunk values of `DRAWS` random trees.
fn shrunk<S: Strategy>(strategy: S) -> Vec<S::Value> {
    let mut runner = TestRunner::deterministic();
    (0..DRAWS)
        .map(|_| {
            let mut tree = strategy.new_tree(&mut runner).expect("tree");
            while tree.simplify() {}
            tree.current()
        })
        .collect()
}

#[test]
fn perturbation_amounts_shrink_to_exact() {
    assert!(shrunk(ulp_offset()).iter().all(|&n| n == 0));
    assert!(shrunk(offset()).iter().all(|&o| o == Offset::Exact));
    assert!(shrunk(eps_factor()).iter().all(|&f| f == 1.0));
    assert!(shrunk(sliver_factor()).iter().all(|&f| f == 0.0));
    assert!(shrunk(symmetry()).iter().all(|s| *s == Symmetry::identity()));
}

#[test]
fn orientation_cases_shrink_to_exact() {
    for c in shrunk(nearly_coplanar()) {
        assert_eq!(c.family, "exact_coplanar");
        assert_eq!(exact_orient3d(c.a, c.b, c.c, c.d), Some(0));
    }
    assert!(shrunk(orient_case()).iter().all(|c| c.family == "exact_coplanar"));
    for c in shrunk(dir_case()) {
        assert_eq!(c.family, "dir_in_plane");
        assert_eq!(exact_orient_dir(c.a, c.b, c.c, &c.r), Some(0));
    }
    for c in shrunk(proj_orthogonal()) {
        assert_eq!(c.family, "proj_orthogonal");
    }
    for c in shrunk(exact_segment_point()) {
        assert_eq!((c.t, c.p), (0.0, c.a));
    }
}

#[test]
fn scenes_shrink_to_exact() {
    for c in shrunk(t_junction()) {
        assert_eq!(c.family, "t_junction");
        let v = &c.scene.vertices;
        assert_eq!(exact_on_segment(v[0], v[1], v[3]), Some(true));
    }
    for c in shrunk(sliver()) {
        assert_eq!(c.family, "sliver");
        let v = &c.scene.vertices;
        assert_eq!(exact_collinear(v[0], v[1], v[2]), Some(true));
    }
    assert!(
        shrunk(coplanar_faces())
            .iter()
            .all(|c| c.family == "coplanar_identical")
    );
    assert!(
        shrunk(collinear_edges())
            .iter()
            .all(|c| c.family == "collinear_identical")
    );
}

#[test]
fn line_cases_shrink_to_exact() {
    for c in shrunk(point_line_case()) {
        assert_eq!(c.family, "point/through_vertex");
        assert_eq!(c.line.through, c.p);
    }
    for c in shrunk(segment_line_case()) {
        assert_eq!(c.family, "segment/along_edge");
        assert_eq!(c.line.origin, c.a);
        assert_eq!(exact_collinear(c.a, c.b, c.line.through), Some(true));
    }
    for c in shrunk(face_line_case()) {
        assert_eq!(c.family, "face/in_plane");
        let f = &c.face;
        assert_eq!(exact_orient3d(f[0], f[1], f[2], c.line.through), Some(0));
    }
    assert!(shrunk(scene_line_case()).iter().all(|c| c.family == "fan/in_plane"));
}
