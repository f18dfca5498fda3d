//! Replays every scene of `corpus/`: each must load, and pass its predicate checks
//! against the oracle, or be listed in `corpus/known_failures.txt` with its reason.
//! A listed case that starts passing fails the replay, so the list stays true.
//!
//! - a campaign case (`# check: campaign-<check>`) re-runs that check on its case;
//! - a counterexample of an exact sign (`# check: orient3d`, `orient_dir`, `proj_dot`)
//!   re-evaluates that sign on its points;
//! - a case with a query line (`# line:`) runs every face hit, vertex and multiface
//!   block/generate of the scene on that line;
//! - any other scene gets lines through a sample of its vertices and along a sample of
//!   its edges, at the scene's default ε and at a coarse one, checked on the faces
//!   around each.

use epsvis::{Direction, FilteredKernel, Kernel, Line, LoadOptions, Scene, VertexId};
use epsvis_oracle as oracle;
use glam::DVec3;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

mod common;

fn obj_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            obj_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "obj") {
            out.push(p);
        }
    }
}

fn known_failures() -> BTreeMap<String, String> {
    common::known_list("known_failures.txt")
}

/// The `v` and `f` statements of a file written by the harness, without welding: the
/// case's own connectivity, as generated.
fn raw_faces(text: &str) -> (Vec<[f64; 3]>, Vec<Vec<u32>>) {
    let d = epsvis::raw_scene(text);
    (d.vertices, d.faces)
}

/// Re-runs a campaign case's check (`# check: campaign-<check>`) on its case.
fn replay_campaign(text: &str) -> Result<usize, String> {
    let (check, case) = epsvis::read_found(text)?;
    match check.run(&case) {
        epsvis::CheckOutcome::Pass { judged, .. } => Ok(judged),
        epsvis::CheckOutcome::Fail(f) => Err(format!(
            "{}: {}: engine {}, oracle {}",
            check.name(),
            f.what,
            f.engine,
            f.oracle
        )),
        epsvis::CheckOutcome::Skipped(why) => Err(format!("{} no longer applies: {why}", check.name())),
    }
}

/// Re-evaluates a recorded exact sign.
fn replay_sign(check: &str, pts: &[[f64; 3]]) -> Result<(), String> {
    let k = FilteredKernel::new();
    let p: Vec<DVec3> = pts.iter().map(|&q| DVec3::from(q)).collect();
    let (got, want) = match (check, p.len()) {
        ("orient3d", 4) => (
            k.orient3d(p[0], p[1], p[2], p[3]),
            oracle::orient3d(pts[0], pts[1], pts[2], pts[3]),
        ),
        ("orient_dir" | "proj_dot", 4 | 5) => {
            let (r, or) = if p.len() == 5 {
                (Direction::Points(p[3], p[4]), oracle::Dir::Points(pts[3], pts[4]))
            } else {
                (Direction::Vector(p[3]), oracle::Dir::Vector(pts[3]))
            };
            if check == "orient_dir" {
                (
                    k.orient_dir(p[0], p[1], p[2], r),
                    oracle::orient_dir(pts[0], pts[1], pts[2], or),
                )
            } else {
                (
                    k.proj_dot(p[0], p[1], p[2], r),
                    oracle::proj_dot(pts[0], pts[1], pts[2], or),
                )
            }
        }
        _ => return Err(format!("{check} with {} points cannot be replayed", p.len())),
    };
    let want = want.map(common::sign).map_err(|e| e.to_string())?;
    (got == want)
        .then_some(())
        .ok_or(format!("{check}: engine {got:?}, oracle {want:?}"))
}

/// Re-decides a recorded edge silhouette (fig. 4.9) on its scene, as generated (no
/// welding).
fn replay_silhouette(
    vs: &[[f64; 3]],
    fs: &[Vec<u32>],
    edge: Option<String>,
    viewer: Option<String>,
) -> Result<(), String> {
    let ids: Vec<u32> = edge
        .unwrap_or_default()
        .split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect();
    let viewer = viewer.as_deref().and_then(common::parse_viewer).ok_or("no viewer")?;
    let [ia, ib] = ids[..] else {
        return Err("no edge".into());
    };
    let scene =
        Scene::from_faces(vs.iter().map(|&p| DVec3::from(p)).collect(), fs.to_vec()).map_err(|e| e.to_string())?;
    let e = scene
        .edge_between(VertexId(ia), VertexId(ib))
        .ok_or("the edge is not in the scene")?;
    let got = epsvis::predicates::edge_silhouette(&FilteredKernel::new(), &scene, e, viewer);
    let (a, b) = (vs[ia.min(ib) as usize], vs[ia.max(ib) as usize]);
    let adjacent = common::adjacent_faces(vs, fs, ia.min(ib), ia.max(ib));
    let want = oracle::edge_silhouette(a, b, &adjacent, common::oracle_viewer(viewer)).map_err(|e| e.to_string())?;
    let same = format!("{got:?}") == format!("{want:?}");
    same.then_some(())
        .ok_or(format!("silhouette: engine {got:?}, oracle {want:?}"))
}

/// Re-decides a recorded angular coverage (definition 11) around a fan's apex.
fn replay_coverage(
    vs: &[[f64; 3]],
    fs: &[Vec<u32>],
    apex: Option<String>,
    viewer: Option<String>,
) -> Result<(), String> {
    let apex: u32 = apex.and_then(|a| a.parse().ok()).ok_or("no apex")?;
    let Some(epsvis::predicates::Viewer::Dir(r)) = viewer.as_deref().and_then(common::parse_viewer) else {
        return Err("no direction".into());
    };
    let wedges = common::wedges_around(vs, fs, apex);
    let c = DVec3::from(vs[apex as usize]);
    let got = epsvis::predicates::covers(&FilteredKernel::new(), c, &wedges, r);
    let ow: Vec<([f64; 3], [f64; 3])> = wedges.iter().map(|(p, q)| (p.to_array(), q.to_array())).collect();
    let od = match r {
        Direction::Points(o, t) => oracle::Dir::Points(o.to_array(), t.to_array()),
        Direction::Vector(d) => oracle::Dir::Vector(d.to_array()),
    };
    let want = oracle::covers(c.to_array(), &ow, od).map_err(|e| e.to_string())?;
    (got == want)
        .then_some(())
        .ok_or(format!("coverage: engine {got}, oracle {want}"))
}

fn failures_of(out: common::Outcome) -> Result<usize, String> {
    if out.failures.is_empty() {
        Ok(out.judged)
    } else {
        Err(out
            .failures
            .iter()
            .map(|(w, g, o)| format!("{w}: engine {g}, oracle {o}"))
            .collect::<Vec<_>>()
            .join("; "))
    }
}

/// The faces around a vertex as a scene of their own (vertices renumbered), and the
/// oracle's mesh of it: both sides judge the same local configuration.
fn patch(scene: &Scene, faces: &[u32]) -> Option<(Scene, oracle::Mesh)> {
    let mut index = BTreeMap::new();
    let mut verts: Vec<[f64; 3]> = Vec::new();
    let mut fs = Vec::new();
    for &f in faces {
        let cycle = scene.face(epsvis::FaceId(f)).iter().map(|v| {
            *index.entry(v.0).or_insert_with(|| {
                verts.push(scene.vertex(*v).to_array());
                verts.len() as u32 - 1
            })
        });
        fs.push(cycle.collect::<Vec<u32>>());
    }
    let local = Scene::from_faces(verts.iter().map(|&p| DVec3::from(p)).collect(), fs.clone()).ok()?;
    Some((
        local,
        oracle::Mesh {
            vertices: verts,
            faces: fs,
        },
    ))
}

/// Lines through sampled vertices (from a point outside the scene) and along sampled
/// edges, each checked on the patch of faces around the element.
fn sweep(scene: &Scene) -> Result<usize, String> {
    let (lo, hi) = scene.bbox();
    let outside = hi + (hi - lo) * 0.37 + DVec3::new(0.1, 0.2, 0.3) * scene.diagonal();
    let n = scene.vertex_count();
    let step = (n / 64).max(1);
    let mut judged = 0;
    for eps in [scene.default_eps(), 1e-3 * scene.diagonal()] {
        for i in (0..n).step_by(step) {
            let vid = VertexId(i as u32);
            let p = scene.vertex(vid);
            let Some((local, mesh)) = patch(scene, &around(scene, vid)) else {
                continue;
            };
            judged += failures_of(common::check_scene_line(
                &local,
                &mesh,
                Line::new(outside, p),
                eps,
                None,
            ))?;
            if let Some(&w) = scene.vertex_neighbors(vid).first() {
                let edge_line = Line::new(p, scene.vertex(w));
                judged += failures_of(common::check_scene_line(&local, &mesh, edge_line, eps, None))?;
            }
        }
    }
    Ok(judged)
}

/// The faces around a vertex and around its neighbours.
fn around(scene: &Scene, v: VertexId) -> Vec<u32> {
    let mut faces: Vec<u32> = std::iter::once(v)
        .chain(scene.vertex_neighbors(v).iter().copied())
        .flat_map(|w| scene.vertex_faces(w).iter().map(|f| f.0))
        .collect();
    faces.sort_unstable();
    faces.dedup();
    faces
}

/// Loads and checks one corpus file; `Ok` carries how many answers were compared.
/// Counterexamples of an exact sign are bare point sets and are read raw; every other
/// file must load as a scene.
fn replay(path: &Path) -> Result<usize, String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let header = common::header(&text);
    let check = header.iter().find(|(k, _)| k == "check").map(|(_, v)| v.as_str());
    let (vs, fs) = raw_faces(&text);
    if check.is_some_and(|c| c.starts_with(epsvis::CHECK_PREFIX)) {
        return replay_campaign(&text);
    }
    if let Some(c @ ("orient3d" | "orient_dir" | "proj_dot")) = check {
        return replay_sign(c, &vs).map(|()| 1);
    }
    let field = |key: &str| header.iter().find(|(k, _)| k == key).map(|(_, v)| v.clone());
    match check {
        Some("silhouette") => return replay_silhouette(&vs, &fs, field("edge"), field("viewer")).map(|()| 1),
        Some("coverage") => return replay_coverage(&vs, &fs, field("apex"), field("viewer")).map(|()| 1),
        _ => {}
    }
    let (scene, _) = Scene::load_obj(path, &LoadOptions::default()).map_err(|e| format!("does not load: {e}"))?;
    scene.validate().map_err(|e| format!("not well formed: {e}"))?;
    match (common::header_line(&text), common::header_eps(&text)) {
        (Some(line), Some(eps)) => {
            let verts = vs.iter().map(|&p| DVec3::from(p)).collect();
            let raw = Scene::from_faces(verts, fs.clone()).map_err(|e| e.to_string())?;
            let mesh = oracle::Mesh {
                vertices: vs,
                faces: fs,
            };
            failures_of(common::check_scene_line(&raw, &mesh, line, eps, None))
        }
        _ => sweep(&scene),
    }
}

#[test]
fn corpus_replays() {
    let root = common::corpus_dir();
    let mut files = Vec::new();
    obj_files(&root, &mut files);
    files.sort();
    let known = known_failures();
    let mut problems = Vec::new();
    for path in &files {
        let rel = path
            .strip_prefix(&root)
            .unwrap_or(path)
            .to_string_lossy()
            .replace('\\', "/");
        let result = replay(path);
        match (&result, known.get(&rel)) {
            (Ok(n), None) => println!("pass  {rel} ({n} answers compared)"),
            (Err(e), Some(reason)) => println!("known {rel}: {e} [listed: {reason}]"),
            (Ok(_), Some(reason)) => problems.push(format!(
                "{rel} passes but is listed as a known failure ({reason}): take it off"
            )),
            (Err(e), None) => problems.push(format!("{rel} fails: {e}")),
        }
    }
    for rel in known.keys() {
        if !root.join(rel).exists() {
            problems.push(format!("{rel} is listed as a known failure but does not exist"));
        }
    }
    println!("{} corpus scenes, {} known failures", files.len(), known.len());
    assert!(files.len() >= 2, "the corpus is missing its real scenes");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
