//! Completeness, both ways, and the casting certificates of the ESLs of point and
//! directional lights (§3.2, §5.1): on small generated scenes, the engine's validated
//! SV and SEE (DV and DEE) lines and
//! the oracle's brute-force exact ones (exact candidates, exact ε-casting) match one to
//! one by generator set, except events that merge because they lie within ε of each
//! other, and casts decided by a distance within η·ε of ε.
//!
//! Matching rule: an event is its kind and sorted generator set. An event found on one
//! side only is *merged* when its line passes within ε(1 + η) of a generator's endpoint
//! (an SEE within ε of the SV of that endpoint), or within 2ε(1 + η) of a line of the
//! other side at its generators; it is *admissible* when its cast is ambiguous (a
//! distance within η·ε of ε). Everything else is unmatched, and the bar is zero.
//!
//! Certificates: for every ESL the engine validates, the oracle's exact casting of the
//! same f64 line finds every native generator before the first blocker, and blocks it
//! (or not) as the engine does.

use epsvis::{BruteHits, EPS_TEST_ETA, FilteredKernel, Generator, Light, Line, Scene, light_esls};
use epsvis_generators as generators;
use epsvis_oracle::{self as oracle, Rational};
use glam::DVec3;
use std::collections::BTreeMap;

mod common;
use common::{Rng, sample};

/// An event's key: kind name and generator ids (vertex ids, or edges as vertex pairs).
type Key = (String, Vec<(u32, u32)>);

fn engine_key(scene: &Scene, kind: epsvis::EslKind, gens: &[Generator]) -> Key {
    let mut ids: Vec<(u32, u32)> = gens
        .iter()
        .filter_map(|g| match *g {
            Generator::Vertex(v) => Some((v.0, u32::MAX)),
            Generator::Edge(e) => {
                let [a, b] = scene.edge_vertices(e);
                Some((a.0, b.0))
            }
            Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => None,
        })
        .collect();
    ids.sort();
    (format!("{kind:?}"), ids)
}

fn natives(scene: &Scene, gens: &[Generator]) -> Vec<oracle::Gen> {
    gens.iter()
        .filter_map(|g| match *g {
            Generator::Vertex(v) => Some(oracle::Gen::Vertex(v.0)),
            Generator::Edge(e) => {
                let [a, b] = scene.edge_vertices(e);
                Some(oracle::Gen::Edge(a.0, b.0))
            }
            Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => None,
        })
        .collect()
}

fn bound(eps: f64, factor: f64) -> Rational {
    (Rational::from_f64(eps).unwrap() * Rational::from_f64(factor * (1.0 + EPS_TEST_ETA)).unwrap()).square()
}

fn near(p: DVec3, l: Line, b: &Rational) -> bool {
    let ol = oracle::Line::new(l.origin.to_array(), l.through.to_array());
    oracle::point_line_dist2(p.to_array(), ol).is_ok_and(|d| d <= *b)
}

/// The oracle's valid SV/SEE (DV/DEE) events, with their f64 lines from the light, and
/// the generator sets it found exactly degenerate (no isolated line), by key.
fn exact_events(scene: &Scene, mesh: &oracle::Mesh, light: Light, eps: f64) -> (BTreeMap<Key, Line>, Vec<Key>) {
    let mut out = BTreeMap::new();
    let kind = match light {
        Light::Point(l) => oracle::LightKind::Point(l.to_array()),
        Light::Directional(d) => oracle::LightKind::Directional(oracle::Dir::Vector(d.to_array())),
    };
    let Ok(en) = oracle::enumerate_candidates(mesh, Some(kind)) else {
        return (out, Vec::new());
    };
    let edges = oracle::mesh_edges(mesh).unwrap_or_default();
    let degenerate = en
        .degenerate
        .iter()
        .map(|d| exact_key(&format!("{:?}", d.kind), &d.generators, &edges))
        .collect();
    for c in &en.candidates {
        let (p, q) = c.esl.line.to_f64_points();
        let (p, q) = (DVec3::from(p), DVec3::from(q));
        let line = match light {
            Light::Point(l) => light.ray_to(scene, if (p - l).length() > (q - l).length() { p } else { q }),
            Light::Directional(_) => light.ray_to(scene, p),
        };
        let mut ids = Vec::new();
        let mut nat = Vec::new();
        for g in &c.generators {
            match *g {
                oracle::Generator::Vertex(v) => {
                    ids.push((v, u32::MAX));
                    nat.push(oracle::Gen::Vertex(v));
                }
                oracle::Generator::Edge(e) => {
                    let (a, b) = edges[e as usize];
                    ids.push((a, b));
                    nat.push(oracle::Gen::Edge(a, b));
                }
                oracle::Generator::Light => {}
            }
        }
        ids.sort();
        let ol = oracle::Line::new(line.origin.to_array(), line.through.to_array());
        if oracle::cast(mesh, ol, &nat, eps).is_ok_and(|x| x.valid) {
            out.insert((format!("{:?}", c.kind), ids), line);
        }
    }
    (out, degenerate)
}

/// The key of an oracle generator set.
fn exact_key(kind: &str, generators: &[oracle::Generator], edges: &[(u32, u32)]) -> Key {
    let mut ids: Vec<(u32, u32)> = generators
        .iter()
        .filter_map(|g| match *g {
            oracle::Generator::Vertex(v) => Some((v, u32::MAX)),
            oracle::Generator::Edge(e) => edges.get(e as usize).copied(),
            oracle::Generator::Light => None,
        })
        .collect();
    ids.sort();
    (kind.to_owned(), ids)
}

/// The points where an event's line touches its generators: the vertex itself, or the
/// point of the edge nearest the line.
fn anchors(scene: &Scene, key: &Key, line: Line) -> Vec<DVec3> {
    let r = line.dir();
    key.1
        .iter()
        .map(|&(a, b)| {
            let pa = scene.vertex(epsvis::VertexId(a));
            if b == u32::MAX {
                return pa;
            }
            let w = scene.vertex(epsvis::VertexId(b)) - pa;
            let m = w.cross(r);
            let s = if m.length_squared() > 0.0 {
                (line.origin - pa).cross(r).dot(m) / m.length_squared()
            } else {
                0.0
            };
            pa + s.clamp(0.0, 1.0) * w
        })
        .collect()
}

/// Whether an event found on one side only merges with its neighbours within ε: an
/// SEE passing within ε(1 + η) of an endpoint of one of its edges (it is then the SV
/// of that endpoint, to within ε), or a line of the other side passing within
/// 2ε(1 + η) of all the points where this event touches its generators.
fn merged(scene: &Scene, key: &Key, line: Line, others: &BTreeMap<Key, Line>, eps: f64) -> bool {
    let (one, two) = (bound(eps, 1.0), bound(eps, 2.0));
    let endpoints = key.1.iter().filter(|(_, b)| *b != u32::MAX).flat_map(|&(a, b)| [a, b]);
    let near_endpoint = endpoints
        .clone()
        .any(|v| near(scene.vertex(epsvis::VertexId(v)), line, &one));
    let touch = anchors(scene, key, line);
    (key.0 == "SEE" && near_endpoint) || others.values().any(|&o| touch.iter().all(|&p| near(p, o, &two)))
}

/// Whether the engine's own f64 line for an event the oracle validates is, by the
/// oracle's exact casting too, not valid: the two lines differ only by rounding, and
/// the configuration is degenerate enough (the line in a face's plane, where an exact
/// silhouette sign of fig. 4.9 is zero) for rounding to decide. Both casts are then
/// right about their own lines.
fn engine_line_invalid_too(scene: &Scene, mesh: &oracle::Mesh, key: &Key, light: Light, eps: f64) -> bool {
    let k = FilteredKernel::new();
    let edge = |&(a, b): &(u32, u32)| scene.edge_between(epsvis::VertexId(a), epsvis::VertexId(b));
    let (line, nat) = match (key.0.as_str(), key.1.as_slice()) {
        ("SV" | "DV", [(v, _)]) => (
            light.ray_to(scene, scene.vertex(epsvis::VertexId(*v))),
            vec![oracle::Gen::Vertex(*v)],
        ),
        ("SEE" | "DEE", [e1, e2]) => {
            let (Some(i), Some(j)) = (edge(e1), edge(e2)) else {
                return false;
            };
            let (a, b) = (scene.edge_points(i), scene.edge_points(j));
            let lines = match light {
                Light::Point(l) => epsvis::vee(&k, l, a, b, eps),
                Light::Directional(d) => epsvis::dee(&k, d, a, b, eps),
            };
            let epsvis::Stabbing::Lines(ls) = lines else {
                return true; // degenerate for the engine's exact tests
            };
            let Some(&l) = ls.first() else { return true };
            (
                light.ray_to(scene, l.through),
                vec![oracle::Gen::Edge(e1.0, e1.1), oracle::Gen::Edge(e2.0, e2.1)],
            )
        }
        _ => return false,
    };
    let ol = oracle::Line::new(line.origin.to_array(), line.through.to_array());
    oracle::cast(mesh, ol, &nat, eps).is_ok_and(|x| !x.valid)
}

#[derive(Default)]
struct Tally {
    scenes: usize,
    matched: usize,
    merged: usize,
    admissible: usize,
    rounding: usize,
    unmatched: Vec<String>,
    certified: usize,
    uncertified: Vec<String>,
}

fn check(t: &mut Tally, desc: &generators::SceneDesc, light: Light, eps: f64) {
    let k = FilteredKernel::new();
    let verts = desc.vertices.iter().map(|&p| DVec3::from(p)).collect();
    let Ok(scene) = Scene::from_faces(verts, desc.faces.clone()) else {
        return;
    };
    if scene.edge_count() > 24 {
        return;
    }
    t.scenes += 1;
    let mesh = oracle::Mesh {
        vertices: desc.vertices.clone(),
        faces: desc.faces.clone(),
    };
    let polys: Vec<Vec<[f64; 3]>> = (0..desc.faces.len()).map(|f| desc.face_points(f)).collect();
    let hits = BruteHits {
        scene: &scene,
        kernel: &k,
    };
    let mut engine = BTreeMap::new();
    let mut tied = Vec::new();
    for esl in light_esls(&k, &scene, &hits, light, eps) {
        let key = engine_key(&scene, esl.kind, &esl.generators);
        if !certify(t, &scene, &mesh, &polys, &esl, eps) {
            tied.push(key.clone());
        }
        engine.insert(key, esl.line);
    }
    let (exact, degenerate) = exact_events(&scene, &mesh, light, eps);
    for (side, mine, theirs) in [("engine", &engine, &exact), ("oracle", &exact, &engine)] {
        for (key, &line) in mine {
            let ol = oracle::Line::new(line.origin.to_array(), line.through.to_array());
            if theirs.contains_key(key) {
                t.matched += usize::from(side == "engine");
            } else if side == "engine" && tied.contains(key) {
                // already counted: its exact cast is decided by a tie or a distance
                // within η·ε of ε
            } else if side == "oracle" && engine_line_invalid_too(&scene, &mesh, key, light, eps) {
                t.rounding += 1;
            } else if side == "engine" && degenerate.contains(key) {
                // Exactly, these generators define no isolated line (a family: the
                // light's direction in both edges' planes); the engine's rounded line,
                // certified above by exact casting, is one line of that family.
                t.rounding += 1;
            } else if merged(&scene, key, line, theirs, eps) {
                t.merged += 1;
            } else if common::ambiguous(&polys, ol, eps) {
                t.admissible += 1;
            } else {
                t.unmatched.push(format!(
                    "{side} only: {key:?} {line:?} eps {eps:?} light {light:?}\n  scene {desc:?}"
                ));
            }
        }
    }
}

/// The oracle's exact casting of the engine's own line; false when it is admissible
/// only (a tie, or a distance within η·ε of ε).
fn certify(
    t: &mut Tally,
    scene: &Scene,
    mesh: &oracle::Mesh,
    polys: &[Vec<[f64; 3]>],
    esl: &epsvis::Esl,
    eps: f64,
) -> bool {
    let ol = oracle::Line::new(esl.line.origin.to_array(), esl.line.through.to_array());
    let Ok(x) = oracle::cast(mesh, ol, &natives(scene, &esl.generators), eps) else {
        return true;
    };
    let same_blocking = x.blocker.is_some() == esl.cast.blocker.is_some();
    if x.valid && same_blocking {
        t.certified += 1;
        return true;
    }
    if common::ambiguous(polys, ol, eps) || depth_tie(scene, esl, &x, eps) {
        t.admissible += 1;
        return false;
    }
    {
        let walked: Vec<(oracle::Elem, f64)> = x.walked.iter().map(|(e, l)| (*e, l.to_f64())).collect();
        t.uncertified.push(format!(
            "{:?} {:?}: oracle valid {} blocker {:?}\n  engine {:?}\n  walked {walked:?}\n  line {:?} eps {eps:?}",
            esl.kind, esl.generators, x.valid, x.blocker, esl.cast, esl.line
        ));
    }
    true
}

/// Two depths closer than this (relative) are a tie that rounding orders either way.
const DEPTH_TIE: f64 = 1e-12;

/// Whether the engine met, at the depth of the oracle's blocker (a tie), the
/// generators the oracle did not reach: the two walks then differ only by the order of
/// elements at one depth.
fn depth_tie(scene: &Scene, esl: &epsvis::Esl, x: &oracle::ExactCast, eps: f64) -> bool {
    let k = FilteredKernel::new();
    let Some((_, last)) = x.walked.last() else { return false };
    let last = last.to_f64();
    let pad = eps / esl.line.dir().length();
    let reached = natives(scene, &esl.cast.generators);
    esl.cast
        .generators
        .iter()
        .zip(reached)
        .filter(|(_, g)| !x.generators.contains(g))
        .all(|(g, _)| {
            let e = match *g {
                Generator::Vertex(v) => epsvis::Element::Vertex(v),
                Generator::Edge(e) => epsvis::Element::Edge(e),
                Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => return true,
            };
            epsvis::hit_of(&k, scene, esl.line, eps, e)
                .is_some_and(|h| (h.lo + pad - last).abs() <= DEPTH_TIE * last.abs().max(1.0))
        })
}

fn scenes() -> Vec<(generators::SceneDesc, f64)> {
    let mut out: Vec<(generators::SceneDesc, f64)> = Vec::new();
    for c in sample(generators::degenerate_scene(), 60, 51) {
        out.push((c.scene, c.eps));
    }
    for s in sample(generators::closed_polyhedron(), 30, 52) {
        let d = generators::bbox_diagonal(&s.vertices);
        out.push((s, 1e-6 * d));
    }
    for s in sample(generators::vertex_fan(), 30, 53) {
        let d = generators::bbox_diagonal(&s.vertices);
        out.push((s, 1e-6 * d));
    }
    out
}

#[test]
fn light_esls_match_the_oracle_both_ways() {
    let mut t = Tally::default();
    let mut rng = Rng(61);
    for (desc, eps) in scenes() {
        let d = generators::bbox_diagonal(&desc.vertices);
        let c = desc.vertices.iter().fold(DVec3::ZERO, |s, p| s + DVec3::from(*p)) / desc.vertices.len() as f64;
        let light = c + DVec3::new(0.3 * rng.unit(), 0.2 * rng.unit(), 1.0) * 2.0 * d;
        check(&mut t, &desc, Light::Point(light), eps);
        // A light on the line of an edge: SEE and SV events at grazing incidence.
        let e = &desc.faces[0];
        let (a, b) = (
            DVec3::from(desc.vertices[e[0] as usize]),
            DVec3::from(desc.vertices[e[1] as usize]),
        );
        check(&mut t, &desc, Light::Point(a + (b - a) * 3.0), eps);
        // A directional light, generic and along a face's edge.
        check(
            &mut t,
            &desc,
            Light::Directional(DVec3::new(0.3 * rng.unit(), -1.0, 0.2 * rng.unit())),
            eps,
        );
        check(&mut t, &desc, Light::Directional(b - a), eps);
    }
    println!(
        "{} scenes: {} events matched, {} merged within ε, {} admissible (a depth tie, or a distance within η·ε of ε), {} decided by the rounding of a degenerate line, {} unmatched; {} ESLs certified by exact casting, {} not",
        t.scenes,
        t.matched,
        t.merged,
        t.admissible,
        t.rounding,
        t.unmatched.len(),
        t.certified,
        t.uncertified.len()
    );
    assert!(t.matched > 500, "too few events: {}", t.matched);
    let show = |v: &[String]| v[..v.len().min(8)].join("\n");
    assert!(t.uncertified.is_empty(), "uncertified:\n{}", show(&t.uncertified));
    assert!(t.unmatched.is_empty(), "unmatched:\n{}", show(&t.unmatched));
}
