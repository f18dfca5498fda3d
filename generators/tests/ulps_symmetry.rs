//! `ulps` stepping and the exact symmetries.

use epsvis_generators::*;
use proptest::prelude::*;

const TINY: f64 = f64::from_bits(1);

#[test]
fn ulps_around_zero() {
    assert_eq!(ulps(0.0, 1), TINY);
    assert_eq!(ulps(0.0, -1), -TINY);
    assert_eq!(ulps(-0.0, 1), TINY);
    assert_eq!(ulps(-0.0, -1), -TINY);
    assert_eq!(ulps(TINY, -1).to_bits(), 0.0f64.to_bits());
    assert_eq!(ulps(-TINY, 1).to_bits(), 0.0f64.to_bits());
    assert_eq!(ulps(-0.0, 0).to_bits(), (-0.0f64).to_bits());
    assert_eq!(ulps(-TINY, 2), TINY);
    assert_eq!(ulps(TINY, -3), -f64::from_bits(2));
}

#[test]
fn ulps_negative_and_powers_of_two() {
    assert_eq!(ulps(1.0, 1), 1.0 + f64::EPSILON);
    assert_eq!(ulps(1.0, -1), 1.0 - f64::EPSILON / 2.0);
    assert_eq!(ulps(-1.0, 1), -1.0 + f64::EPSILON / 2.0);
    assert_eq!(ulps(-1.0, -1), -1.0 - f64::EPSILON);
    assert_eq!(ulps(0.5, 3), 0.5 + 3.0 * f64::EPSILON / 2.0);
    assert_eq!(ulps(2.0, -2), 2.0 - 2.0 * f64::EPSILON);
    assert_eq!(ulps(ulps(1024.0, -1), 1), 1024.0);
    assert_eq!(ulps(f64::MIN_POSITIVE, -1), f64::MIN_POSITIVE - TINY);
    assert_eq!(ulps(f64::MAX, 1), f64::INFINITY);
    assert_eq!(ulps(f64::INFINITY, 5), f64::INFINITY);
    assert_eq!(ulps(f64::INFINITY, -1), f64::MAX);
    assert_eq!(ulps(f64::NEG_INFINITY, -1), f64::NEG_INFINITY);
    assert!(ulps(f64::NAN, 1).is_nan());
    assert_eq!(ulp_distance(-1.0, 1.0), Some(2 * (1.0f64.to_bits() as i64)));
}

#[test]
fn ulps_agree_with_next_up_down() {
    for x in [0.1, -0.1, 3.0, -3.0, 1e-310, -1e-310, 1e300, -2.0, 4.0] {
        let (mut up, mut down) = (x, x);
        for n in 1..=70i64 {
            up = next_up(up);
            down = next_down(down);
            assert_eq!(ulps(x, n), up, "{x} up {n}");
            assert_eq!(ulps(x, -n), down, "{x} down {n}");
            assert_eq!(ulp_distance(x, up), Some(n));
        }
    }
}

/// Reference next-up by classic bit manipulation.
fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        return TINY;
    }
    let b = x.to_bits();
    f64::from_bits(if x > 0.0 { b + 1 } else { b - 1 })
}

fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-0.0),
        (-1000i64..1000).prop_map(|k| k as f64 / 64.0),
        -1e3f64..1e3,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]

    #[test]
    fn apply_then_inverse_returns_bits(sym in symmetry(), p in [coord(), coord(), coord()]) {
        if let Some(q) = sym.apply_exact(p) {
            let back = sym.inverse().apply(q);
            for k in 0..3 {
                // A translated zero comes back as +0: compare bits otherwise.
                if sym.translate.iter().all(|&t| t == 0.0) || p[k] != 0.0 {
                    prop_assert_eq!(back[k].to_bits(), p[k].to_bits());
                } else {
                    prop_assert_eq!(back[k], p[k]);
                }
            }
        }
        let linear = Symmetry { translate: [0.0; 3], ..sym.clone() };
        let q = linear.apply_exact(p);
        prop_assert!(q.is_some());
        let back = linear.inverse().apply(q.unwrap());
        prop_assert_eq!(back.map(f64::to_bits), p.map(f64::to_bits));
    }

    #[test]
    fn determinant_matches_matrix(sym in symmetry()) {
        let m: Vec<P3> = (0..3).map(|k| {
            let mut e = [0.0; 3];
            e[k] = 1.0;
            let lin = Symmetry { translate: [0.0; 3], scale_exp: 0, ..sym.clone() };
            lin.apply(e)
        }).collect();
        let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        prop_assert_eq!(det as i32, sym.determinant_sign());
        prop_assert_eq!(sym.reverses_winding(), det < 0.0);
        prop_assert_eq!(sym.scale_eps(1.5), 1.5 * 2f64.powi(sym.scale_exp));
    }

    #[test]
    fn apply_scene_keeps_outward_facing(sym in symmetry()) {
        let cube = unit_cube();
        let Some(moved) = sym.apply_scene_exact(&cube) else { return Ok(()); };
        let inside = sym.apply([0.0; 3]);
        for f in 0..moved.faces.len() {
            let p = moved.face_points(f);
            prop_assert_eq!(exact_orient3d(p[0], p[1], p[2], inside), Some(-1));
            prop_assert_eq!(exact_orient3d(p[0], p[1], p[2], p[3]), Some(0));
        }
    }

    #[test]
    fn polyhedra_are_closed_planar_and_outward(scene in closed_polyhedron()) {
        let n = scene.vertices.len() as f64;
        let unit = 2f64.powi(bbox_diagonal(&scene.vertices).log2().floor() as i32 - 8);
        let centre = [0, 1, 2]
            .map(|k| (scene.vertices.iter().map(|v| v[k]).sum::<f64>() / n / unit).round() * unit);
        let mut edges = std::collections::HashMap::new();
        for f in 0..scene.faces.len() {
            let p = scene.face_points(f);
            prop_assert_eq!(exact_orient3d(p[0], p[1], p[2], centre), Some(-1));
            for q in &p[3..] {
                prop_assert_eq!(exact_orient3d(p[0], p[1], p[2], *q), Some(0));
            }
            let face = &scene.faces[f];
            for k in 0..face.len() {
                *edges.entry((face[k], face[(k + 1) % face.len()])).or_insert(0) += 1;
            }
        }
        // Closed and consistently wound: every directed edge once, with its reverse.
        for (&(a, b), &count) in &edges {
            prop_assert_eq!(count, 1);
            prop_assert_eq!(edges.get(&(b, a)), Some(&1));
        }
    }
}

/// The cube `[-1, 1]³` with outward counter-clockwise quads.
fn unit_cube() -> SceneDesc {
    let vertices = (0..8)
        .map(|k| [0, 1, 2].map(|a| if k & (1 << a) == 0 { -1.0 } else { 1.0 }))
        .collect();
    let faces = vec![
        vec![0, 2, 3, 1],
        vec![4, 5, 7, 6],
        vec![0, 1, 5, 4],
        vec![2, 6, 7, 3],
        vec![0, 4, 6, 2],
        vec![1, 3, 7, 5],
    ];
    SceneDesc { vertices, faces }
}
