//! Metamorphic checks: under exact symmetries (axis permutations, sign flips,
//! power-of-two scaling with ε scaled, translations by exactly representable offsets)
//! the exact signs are multiplied by the determinant of the map, and the ε-predicates
//! answer the same, except where the oracle shows a distance within η·ε of ε (both
//! answers admissible). A mirror also reverses every face's winding, so that facing
//! is preserved.

use epsvis::predicates::{FaceHit, face_hit, multiface_block, vertex_block};
use epsvis::{Direction, EPS_TEST_ETA, FaceId, FilteredKernel, Kernel, Line, Scene, Sign, VertexId};
use epsvis_generators::{self as generators, Symmetry};
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;
use common::{sample, v};

/// The symmetry fitted so that it maps the points exactly, and their images.
fn exact_images(s: &Symmetry, points: &[[f64; 3]]) -> Option<(Symmetry, Vec<[f64; 3]>)> {
    let s = s.fitted_to(points);
    let images: Option<Vec<[f64; 3]>> = points.iter().map(|&p| s.apply_exact(p)).collect();
    Some((s.clone(), images?))
}

/// How a case's direction is read back from its (mapped) points.
type DirOf = fn(&[[f64; 3]]) -> Direction;

fn times(s: Sign, det: i32) -> Sign {
    if det < 0 { s.flip() } else { s }
}

#[test]
fn exact_signs_follow_the_determinant() {
    let k = FilteredKernel::new();
    let syms = sample(generators::symmetry(), 20_000, 21);
    let (mut n, mut bad) = (0, Vec::new());
    for (c, s) in sample(generators::orient_case(), 20_000, 22).iter().zip(&syms) {
        let Some((s, img)) = exact_images(s, &[c.a, c.b, c.c, c.d]) else {
            continue;
        };
        let det = s.determinant_sign();
        let before = k.orient3d(v(c.a), v(c.b), v(c.c), v(c.d));
        let after = k.orient3d(v(img[0]), v(img[1]), v(img[2]), v(img[3]));
        n += 1;
        if after != times(before, det) {
            bad.push(format!("orient3d {c:?} under {s:?}: {before:?} → {after:?}"));
        }
    }
    for (c, s) in sample(generators::dir_case(), 20_000, 23).iter().zip(&syms) {
        let (pts, dir_of): (Vec<[f64; 3]>, DirOf) = match c.r {
            generators::DirDesc::Points(o, t) => (vec![c.a, c.b, c.c, o, t], |p| Direction::Points(v(p[3]), v(p[4]))),
            generators::DirDesc::Vector(d) => (vec![c.a, c.b, c.c, d], |p| Direction::Vector(v(p[3]))),
        };
        // A vector maps by the linear part only.
        let s = match c.r {
            generators::DirDesc::Vector(_) => Symmetry {
                translate: [0.0; 3],
                ..s.clone()
            },
            _ => s.clone(),
        };
        let Some((s, img)) = exact_images(&s, &pts) else {
            continue;
        };
        let det = s.determinant_sign();
        let (r0, r1) = (dir_of(&pts), dir_of(&img));
        let od = (
            k.orient_dir(v(c.a), v(c.b), v(c.c), r0),
            k.orient_dir(v(img[0]), v(img[1]), v(img[2]), r1),
        );
        let pd = (
            k.proj_dot(v(c.a), v(c.b), v(c.c), r0),
            k.proj_dot(v(img[0]), v(img[1]), v(img[2]), r1),
        );
        n += 1;
        if od.1 != times(od.0, det) || pd.1 != pd.0 {
            bad.push(format!("orient_dir/proj_dot {c:?} under {s:?}: {od:?} {pd:?}"));
        }
    }
    println!("exact signs under symmetries: {n} cases, {} violations", bad.len());
    assert!(n > 20_000, "only {n} exactly mapped cases");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn eps_tests_are_invariant_but_within_eta() {
    let k = FilteredKernel::new();
    let syms = sample(generators::symmetry(), 20_000, 24);
    let (mut n, mut admissible, mut bad) = (0, 0, Vec::new());
    for (c, s) in sample(generators::point_line_case(), 20_000, 25).iter().zip(&syms) {
        let Some((s, img)) = exact_images(s, &[c.p, c.line.origin, c.line.through]) else {
            continue;
        };
        let eps2 = s.scale_eps(c.eps);
        let before = k.vertex_hit(v(c.p), common::line(&c.line), c.eps);
        let after = k.vertex_hit(v(img[0]), Line::new(v(img[1]), v(img[2])), eps2);
        n += 1;
        if before != after {
            let d2 = oracle::point_line_dist2(c.p, common::oline(&c.line)).unwrap();
            if oracle::within_band(&d2, c.eps, EPS_TEST_ETA) {
                admissible += 1;
            } else {
                bad.push(format!("vertex_hit {c:?} under {s:?}"));
            }
        }
    }
    println!(
        "vertex ε-hit under symmetries: {n} cases, {admissible} within η·ε of ε, {} violations",
        bad.len()
    );
    assert!(n > 10_000);
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// Face-hit indices after reversing a cycle while keeping its first vertex first.
fn mirrored(h: FaceHit, n: usize) -> FaceHit {
    match h {
        FaceHit::Vertex(i) => FaceHit::Vertex((n - i) % n),
        FaceHit::Edge(i) => FaceHit::Edge(n - 1 - i),
        other => other,
    }
}

fn answers(k: &FilteredKernel, scene: &Scene, line: Line, eps: f64, mirror: bool) -> Vec<String> {
    let mut out = Vec::new();
    for f in 0..scene.face_count() as u32 {
        let h = face_hit(k, scene, FaceId(f), line, eps);
        let n = scene.face(FaceId(f)).len();
        out.push(format!("face {f}: {:?}", if mirror { mirrored(h, n) } else { h }));
        if h == FaceHit::Special {
            out.push(format!(
                "multiface {f}: {:?}",
                multiface_block(k, scene, FaceId(f), line, eps)
            ));
        }
    }
    for i in 0..scene.vertex_count() as u32 {
        if k.vertex_hit(scene.vertex(VertexId(i)), line, eps) {
            out.push(format!(
                "vertex {i}: {:?}",
                vertex_block(k, scene, VertexId(i), line, eps)
            ));
        }
    }
    out
}

#[test]
fn scene_predicates_are_invariant_under_symmetries() {
    let k = FilteredKernel::new();
    let syms = sample(generators::symmetry(), 3_000, 26);
    let (mut n, mut admissible, mut bad) = (0, 0, Vec::new());
    for (c, s) in sample(generators::scene_line_case(), 3_000, 27).iter().zip(&syms) {
        let mut pts = c.scene.vertices.clone();
        pts.extend([c.line.origin, c.line.through]);
        let Some((s, img)) = exact_images(s, &pts) else {
            continue;
        };
        let m = img.len();
        let faces = s.apply_scene(&c.scene).faces;
        let verts = |p: &[[f64; 3]]| p.iter().map(|&q| v(q)).collect::<Vec<DVec3>>();
        let (Ok(a), Ok(b)) = (
            Scene::from_faces(verts(&c.scene.vertices), c.scene.faces.clone()),
            Scene::from_faces(verts(&img[..m - 2]), faces),
        ) else {
            continue;
        };
        let before = answers(&k, &a, common::line(&c.line), c.eps, s.reverses_winding());
        let after = answers(
            &k,
            &b,
            Line::new(v(img[m - 2]), v(img[m - 1])),
            s.scale_eps(c.eps),
            false,
        );
        n += 1;
        if before != after {
            let polys: Vec<Vec<[f64; 3]>> = (0..c.scene.faces.len()).map(|f| c.scene.face_points(f)).collect();
            if common::ambiguous(&polys, common::oline(&c.line), c.eps) {
                admissible += 1;
            } else {
                bad.push(format!("{} under {s:?}:\n  {before:?}\n  {after:?}", c.family));
            }
        }
    }
    println!(
        "scene predicates under symmetries: {n} scenes, {admissible} within η·ε of ε, {} violations",
        bad.len()
    );
    assert!(n > 1_000, "only {n} exactly mapped scenes");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
