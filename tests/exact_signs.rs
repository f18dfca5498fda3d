//! "Exact where the report is exact": the signs the report defines without ε
//! (definitions 1–4, the edge silhouette of fig. 4.9 and the angular coverage of
//! definition 11) agree with the oracle on every generated degenerate case.
//!
//! Each family runs [`CASES`] generated cases (fixed seed; `EPSVIS_EXACT_CASES`
//! overrides) and reports how many the f64 filter could not decide and handed to the
//! exact fallback for some sign; at least a tenth must be such cases, or the inputs are too easy to
//! say anything. A disagreement is written to `corpus/found/` with its exact bits.

use epsvis::predicates::{Viewer, covers, edge_class, third_point};
use epsvis::{Direction, FilteredKernel, Kernel, PredicateFamily};
use epsvis_generators as generators;
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;
use common::{Case, sample, v, write_case};

/// Cases per family in the default run.
const CASES: usize = 100_000;

fn cases() -> usize {
    std::env::var("EPSVIS_EXACT_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(CASES)
}

/// How many signs of every family the kernel has handed to the exact fallback.
fn exact_total(k: &FilteredKernel) -> u64 {
    k.all_stats().iter().map(|(_, s)| s.exact).sum()
}

/// Counts the cases in which the filter could not decide some sign.
#[derive(Default)]
struct Fallbacks {
    before: u64,
    cases: usize,
}

impl Fallbacks {
    fn start(&mut self, k: &FilteredKernel) {
        self.before = exact_total(k);
    }
    fn end(&mut self, k: &FilteredKernel) {
        self.cases += usize::from(exact_total(k) > self.before);
    }
}

/// Reports a family's counts and asserts the contract: no disagreement, and at least
/// a tenth of the cases needing the exact fallback for some sign.
fn conclude(family: &str, n: usize, k: &FilteredKernel, fb: &Fallbacks, failures: &[String]) {
    let (signs, exact): (u64, u64) = k
        .all_stats()
        .iter()
        .fold((0, 0), |(a, b), (_, s)| (a + s.filtered + s.exact, b + s.exact));
    let share = fb.cases as f64 / n.max(1) as f64;
    println!(
        "{family}: {n} cases, {} disagreements; {} cases ({:.1}%) needed the exact fallback ({exact} of {signs} signs)",
        failures.len(),
        fb.cases,
        100.0 * share
    );
    assert!(n >= cases(), "{family}: only {n} cases generated");
    assert!(
        failures.is_empty(),
        "{family}: disagreements with the oracle:\n{}",
        failures.join("\n")
    );
    assert!(
        share >= 0.1,
        "{family}: only {:.1}% of the cases needed the exact fallback",
        100.0 * share
    );
}

fn record(check: &str, family: &str, vertices: &[[f64; 3]], engine: String, exact: String) -> String {
    let case = Case {
        check,
        family,
        eps: 0.0,
        line: None,
        vertices,
        faces: &[],
        engine,
        oracle: exact,
        extra: Vec::new(),
    };
    match write_case(&case) {
        Ok(p) => format!(
            "{family}: {} (engine {} oracle {})",
            p.display(),
            case.engine,
            case.oracle
        ),
        Err(e) => format!("{family}: could not write the case: {e}"),
    }
}

/// Records a counterexample on a scene, with the header fields its replay needs.
fn record_scene(
    check: &str,
    s: &generators::SceneDesc,
    extra: Vec<(&'static str, String)>,
    engine: String,
    exact: String,
) -> String {
    let case = Case {
        check,
        family: "fan",
        eps: 0.0,
        line: None,
        vertices: &s.vertices,
        faces: &s.faces,
        engine,
        oracle: exact,
        extra,
    };
    match write_case(&case) {
        Ok(p) => format!(
            "{check}: {} (engine {} oracle {})",
            p.display(),
            case.engine,
            case.oracle
        ),
        Err(e) => format!("{check}: could not write the case: {e}"),
    }
}

#[test]
fn orient3d_and_side_agree_with_the_oracle() {
    let k = FilteredKernel::new();
    let all = sample(generators::orient_case(), cases(), 1);
    let (mut failures, mut fb) = (Vec::new(), Fallbacks::default());
    for c in &all {
        fb.start(&k);
        let got = k.orient3d(v(c.a), v(c.b), v(c.c), v(c.d));
        fb.end(&k);
        let want = common::sign(oracle::orient3d(c.a, c.b, c.c, c.d).unwrap());
        // The side operator of the lines (a, b) and (c, d) from the oracle's Plücker
        // definition: equal to orient3d by definition 4.
        // (Skipped when a point pair coincides: no line.)
        let side = oracle::side(oracle::Line::new(c.a, c.b), oracle::Line::new(c.c, c.d));
        let side = side.map(common::sign).unwrap_or(want);
        if got != want || side != want {
            failures.push(record(
                "orient3d",
                c.family,
                &[c.a, c.b, c.c, c.d],
                format!("{got:?}"),
                format!("{want:?} side {side:?}"),
            ));
        }
    }
    conclude("orient3d", all.len(), &k, &fb, &failures);
}

#[test]
fn orient_dir_and_proj_dot_agree_with_the_oracle() {
    let all = sample(generators::dir_case(), cases(), 2);
    for (name, fam) in [
        ("orient_dir", PredicateFamily::OrientDir),
        ("proj_dot", PredicateFamily::ProjDot),
    ] {
        let k = FilteredKernel::new();
        let (mut failures, mut fb) = (Vec::new(), Fallbacks::default());
        for c in &all {
            let (r, or) = common::dir(&c.r);
            fb.start(&k);
            let (got, want) = if fam == PredicateFamily::OrientDir {
                (
                    k.orient_dir(v(c.a), v(c.b), v(c.c), r),
                    oracle::orient_dir(c.a, c.b, c.c, or),
                )
            } else {
                (
                    k.proj_dot(v(c.a), v(c.b), v(c.c), r),
                    oracle::proj_dot(c.a, c.b, c.c, or),
                )
            };
            fb.end(&k);
            let Ok(want) = want.map(common::sign) else { continue };
            if got != want {
                // Replayable: a direction of two points is kept as both points.
                let mut pts = vec![c.a, c.b, c.c];
                match c.r {
                    generators::DirDesc::Points(o, t) => pts.extend([o, t]),
                    generators::DirDesc::Vector(d) => pts.push(d),
                }
                failures.push(record(name, c.family, &pts, format!("{got:?}"), format!("{want:?}")));
            }
        }
        conclude(name, all.len(), &k, &fb, &failures);
    }
}

/// Viewers that make an edge's classification degenerate: along a face's plane, from a
/// point on a face's plane (exact or rounded), along the edge, or generic.
fn viewers(a: DVec3, b: DVec3, thirds: &[DVec3], pick: u64) -> Viewer {
    let c = thirds[(pick as usize / 7) % thirds.len()];
    let t = (pick % 1000) as f64 / 997.0;
    match pick % 7 {
        0 => Viewer::Dir(Direction::Points(a, c)),
        1 => Viewer::Dir(Direction::Points(b, a)),
        2 => Viewer::Point(a + (c - a) * 3.0),
        3 => Viewer::Point(a + t * (b - a) + (1.0 - t) * (c - a) * 5.0),
        4 => Viewer::Dir(Direction::Vector((c - a) + t * (b - a))),
        5 => Viewer::Point(c + (b - a) * 0.1),
        _ => Viewer::Dir(Direction::Vector(DVec3::new(t - 0.5, 0.25, 1.0 - t))),
    }
}

/// The edges of a scene with the adjacent faces, by brute force over indices.
fn edges(scene: &generators::SceneDesc) -> Vec<(u32, u32, Vec<usize>)> {
    let mut map = std::collections::BTreeMap::<(u32, u32), Vec<usize>>::new();
    for (fi, f) in scene.faces.iter().enumerate() {
        for i in 0..f.len() {
            let (x, y) = (f[i], f[(i + 1) % f.len()]);
            map.entry((x.min(y), x.max(y))).or_default().push(fi);
        }
    }
    map.into_iter().map(|((a, b), fs)| (a, b, fs)).collect()
}

#[test]
fn edge_silhouette_agrees_with_the_oracle() {
    let k = FilteredKernel::new();
    let mut scenes = sample(generators::vertex_fan(), 3000, 3);
    scenes.extend(sample(generators::closed_polyhedron(), 1000, 5));
    let (mut n, mut pick, mut failures, mut fb) = (0, 0u64, Vec::new(), Fallbacks::default());
    'outer: for s in &scenes {
        for (ia, ib, faces) in edges(s) {
            let (a, b) = (v(s.vertices[ia as usize]), v(s.vertices[ib as usize]));
            let mut thirds = Vec::new();
            let mut adjacent = Vec::new();
            for &fi in &faces {
                let f = &s.faces[fi];
                let pts: Vec<DVec3> = f.iter().map(|&i| v(s.vertices[i as usize])).collect();
                let pa = f.iter().position(|&x| x == ia).unwrap();
                let pb = f.iter().position(|&x| x == ib).unwrap();
                let start = if (pa + 1) % f.len() == pb { pb + 1 } else { pa + 1 };
                thirds.push(third_point(&k, a, b, &pts, start % f.len()));
                let cycle = pts.iter().map(|p| p.to_array()).collect();
                adjacent.push(oracle::AdjacentFace {
                    cycle,
                    a_index: pa,
                    b_index: pb,
                });
            }
            let candidates: Vec<DVec3> = thirds.iter().flatten().copied().collect();
            if candidates.is_empty() {
                continue;
            }
            for _ in 0..4 {
                pick = pick.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                let viewer = viewers(a, b, &candidates, pick >> 33);
                fb.start(&k);
                let got = edge_class(&k, a, b, &thirds, viewer);
                fb.end(&k);
                let want =
                    oracle::edge_silhouette(a.to_array(), b.to_array(), &adjacent, common::oracle_viewer(viewer));
                let Ok(want) = want else { continue };
                if format!("{got:?}") != format!("{want:?}") {
                    let extra = vec![("edge", format!("{ia} {ib}")), ("viewer", common::viewer_text(viewer))];
                    failures.push(record_scene(
                        "silhouette",
                        s,
                        extra,
                        format!("{got:?}"),
                        format!("{want:?}"),
                    ));
                }
                n += 1;
                if n >= cases() {
                    break 'outer;
                }
            }
        }
    }
    conclude("edge silhouette", n, &k, &fb, &failures);
}

#[test]
fn angular_coverage_agrees_with_the_oracle() {
    let k = FilteredKernel::new();
    let fans = sample(generators::vertex_fan(), 5000, 4);
    let (mut n, mut failures, mut fb) = (0, Vec::new(), Fallbacks::default());
    'outer: for (si, s) in fans.iter().enumerate() {
        // The fan's apex is the vertex shared by every face.
        let Some(apex) = (0..s.vertices.len() as u32).find(|&i| s.faces.iter().all(|f| f.contains(&i))) else {
            continue;
        };
        let c = v(s.vertices[apex as usize]);
        let wedges: Vec<(DVec3, DVec3)> = s
            .faces
            .iter()
            .map(|f| {
                let i = f.iter().position(|&x| x == apex).unwrap();
                let m = f.len();
                (
                    v(s.vertices[f[(i + m - 1) % m] as usize]),
                    v(s.vertices[f[(i + 1) % m] as usize]),
                )
            })
            .collect();
        let ow: Vec<([f64; 3], [f64; 3])> = wedges.iter().map(|(p, q)| (p.to_array(), q.to_array())).collect();
        for j in 0..40 {
            // Degenerate directions: through a ring vertex, along a ring edge, in a
            // wedge's plane; and the fan's axis.
            let (p, q) = wedges[j % wedges.len()];
            let r = match j % 5 {
                0 => Direction::Points(c, p),
                1 => Direction::Points(p, q),
                2 => Direction::Vector((p - c) + (q - c) * (j as f64 / 7.0)),
                3 => Direction::Points(c, c + DVec3::Z),
                _ => Direction::Vector(DVec3::new(0.01 * j as f64, 0.02 * si as f64 % 1.0, 1.0)),
            };
            let od = match r {
                Direction::Points(o, t) => oracle::Dir::Points(o.to_array(), t.to_array()),
                Direction::Vector(d) => oracle::Dir::Vector(d.to_array()),
            };
            let Ok(want) = oracle::covers(c.to_array(), &ow, od) else {
                continue;
            };
            fb.start(&k);
            let got = covers(&k, c, &wedges, r);
            fb.end(&k);
            if got != want {
                let extra = vec![
                    ("apex", apex.to_string()),
                    ("viewer", common::viewer_text(Viewer::Dir(r))),
                ];
                failures.push(record_scene("coverage", s, extra, format!("{got}"), format!("{want}")));
            }
            n += 1;
            if n >= cases() {
                break 'outer;
            }
        }
    }
    conclude("coverage", n, &k, &fb, &failures);
}
