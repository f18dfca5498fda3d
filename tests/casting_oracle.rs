//! ESL casting (§5.1, definitions 14–17) against the oracle's exact casting: on
//! generated degenerate scenes and lines, the engine and the oracle find the same
//! generators and the same first blocker, except where a distance lies within η·ε of ε
//! (both answers admissible, counted).

use epsvis::{Element, FilteredKernel, Generator, Scene};
use epsvis_generators as generators;
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;
use common::sample;

fn elem(scene: &Scene, e: Element) -> oracle::Elem {
    match e {
        Element::Vertex(v) => oracle::Elem::Vertex(v.0),
        Element::Edge(id) => {
            let [a, b] = scene.edge_vertices(id);
            oracle::Elem::Edge(a.0, b.0)
        }
        Element::Face(f) => oracle::Elem::Face(f.0),
    }
}

fn gen_of(scene: &Scene, g: Generator) -> Option<oracle::Gen> {
    match g {
        Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => None,
        Generator::Vertex(v) => Some(oracle::Gen::Vertex(v.0)),
        Generator::Edge(e) => {
            let [a, b] = scene.edge_vertices(e);
            Some(oracle::Gen::Edge(a.0, b.0))
        }
    }
}

/// Two depths closer than this (relative to the larger parameter) are a tie that
/// rounding may order either way: the engine's walk orders f64 parameters.
const DEPTH_TIE: f64 = 1e-12;

/// Whether the two walks differ only by the order of elements at the same depth: both
/// blockers (and every element on which their generator sets differ) start within
/// [`DEPTH_TIE`] of each other.
fn depth_tie(
    scene: &Scene,
    k: &FilteredKernel,
    line: epsvis::Line,
    eps: f64,
    got: &epsvis::EslCast,
    exact: &oracle::ExactCast,
) -> bool {
    let (Some(b), Some(x)) = (&got.blocker, &exact.blocker) else {
        return false;
    };
    // The oracle reports λlo before the pad; the engine's `lo` includes it.
    let pad = eps / line.dir().length();
    let lo = |e: Element| epsvis::hit_of(k, scene, line, eps, e).map(|h| h.lo + pad);
    let Some(l0) = lo(b.element) else { return false };
    let by_elem = |e: oracle::Elem| exact.walked.iter().find(|(w, _)| *w == e).map(|(_, l)| l.to_f64());
    let near = |l: f64| (l - l0).abs() <= DEPTH_TIE * l.abs().max(l0.abs()).max(1.0);
    let engine_elems: Vec<Element> = got
        .generators
        .iter()
        .filter_map(|g| match *g {
            Generator::Vertex(v) => Some(Element::Vertex(v)),
            Generator::Edge(e) => Some(Element::Edge(e)),
            Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => None,
        })
        .collect();
    let engine_only = engine_elems
        .iter()
        .filter(|e| !exact.generators.iter().any(|g| same(scene, **e, *g)));
    let exact_only = exact
        .generators
        .iter()
        .filter(|g| !engine_elems.iter().any(|e| same(scene, *e, **g)));
    by_elem(x.element).is_some_and(near)
        && engine_only.clone().all(|e| lo(*e).is_some_and(near))
        && exact_only.clone().all(|g| by_elem(gen_elem(*g)).is_some_and(near))
}

fn gen_elem(g: oracle::Gen) -> oracle::Elem {
    match g {
        oracle::Gen::Vertex(v) => oracle::Elem::Vertex(v),
        oracle::Gen::Edge(a, b) => oracle::Elem::Edge(a, b),
    }
}

fn same(scene: &Scene, e: Element, g: oracle::Gen) -> bool {
    elem(scene, e) == gen_elem(g)
}

#[test]
fn casting_agrees_with_the_oracle() {
    let k = FilteredKernel::new();
    let (mut judged, mut admissible, mut ties, mut blocked, mut failures) = (0, 0, 0, 0, Vec::new());
    for c in sample(generators::scene_line_case(), 4000, 41) {
        let verts = c.scene.vertices.iter().map(|&p| DVec3::from(p)).collect();
        let Ok(scene) = Scene::from_faces(verts, c.scene.faces.clone()) else {
            continue;
        };
        let mesh = oracle::Mesh {
            vertices: c.scene.vertices.clone(),
            faces: c.scene.faces.clone(),
        };
        let line = common::line(&c.line);
        let Ok(exact) = oracle::cast(&mesh, common::oline(&c.line), &[], c.eps) else {
            continue;
        };
        let got = common::brute_cast(&k, &scene, line, c.eps);
        // Generators as sets: elements at the same depth may be met in either order.
        let mut gens: Vec<oracle::Gen> = got.generators.iter().filter_map(|g| gen_of(&scene, *g)).collect();
        gens.sort();
        let mut want_gens = exact.generators.clone();
        want_gens.sort();
        let blocker = got.blocker.as_ref().map(|b| elem(&scene, b.element));
        let want_blocker = exact.blocker.as_ref().map(|b| b.element);
        blocked += usize::from(want_blocker.is_some());
        if gens == want_gens && blocker == want_blocker {
            judged += 1;
            continue;
        }
        let polys: Vec<Vec<[f64; 3]>> = (0..c.scene.faces.len()).map(|f| c.scene.face_points(f)).collect();
        if common::ambiguous(&polys, common::oline(&c.line), c.eps) {
            admissible += 1;
            continue;
        }
        if depth_tie(&scene, &k, line, c.eps, &got, &exact) {
            ties += 1;
            continue;
        }
        judged += 1;
        failures.push(format!(
            "{}: engine {gens:?} / {blocker:?}, oracle {:?} / {want_blocker:?}\n  {:?} eps {:?}",
            c.family, exact.generators, c.line, c.eps
        ));
    }
    println!(
        "casting: {judged} judged ({blocked} blocked), {admissible} within η·ε of ε, {ties} depth ties, {} disagreements",
        failures.len()
    );
    assert!(judged > 3000);
    assert!(
        failures.is_empty(),
        "{}\n{}",
        failures.len(),
        failures[..failures.len().min(8)].join("\n")
    );
}

/// The faces that make up the closing set's contributions: a face itself, and the
/// faces around a closing vertex or edge (their wedges and half-turns).
fn closing_faces(scene: &Scene, closing: &[Element]) -> Vec<u32> {
    let mut faces: Vec<u32> = closing
        .iter()
        .flat_map(|e| match *e {
            Element::Vertex(v) => scene.vertex_faces(v).iter().map(|f| f.0).collect::<Vec<_>>(),
            Element::Edge(id) => scene.edge_faces(id).iter().map(|f| f.0).collect(),
            Element::Face(f) => vec![f.0],
        })
        .collect();
    faces.sort_unstable();
    faces.dedup();
    faces
}

/// §5.1: the set of elements that closed the BlockerFan blocks the ray by itself: the
/// oracle's exact casting against only the faces of the closing set blocks it too.
#[test]
fn the_closing_set_alone_blocks_exactly() {
    let k = FilteredKernel::new();
    let (mut closed, mut admissible, mut failures) = (0, 0, Vec::new());
    for c in sample(generators::scene_line_case(), 4000, 43) {
        let verts = c.scene.vertices.iter().map(|&p| DVec3::from(p)).collect();
        let Ok(scene) = Scene::from_faces(verts, c.scene.faces.clone()) else {
            continue;
        };
        let line = common::line(&c.line);
        let got = common::brute_cast(&k, &scene, line, c.eps);
        let Some(b) = got.blocker.filter(|b| b.closing.len() > 1) else {
            continue;
        };
        closed += 1;
        let faces = closing_faces(&scene, &b.closing);
        let mesh = oracle::Mesh {
            vertices: c.scene.vertices.clone(),
            faces: faces.iter().map(|&f| c.scene.faces[f as usize].clone()).collect(),
        };
        let blocked = oracle::cast(&mesh, common::oline(&c.line), &[], c.eps).is_ok_and(|x| x.blocker.is_some());
        if blocked {
            continue;
        }
        let polys: Vec<Vec<[f64; 3]>> = mesh
            .faces
            .iter()
            .map(|f| f.iter().map(|&i| mesh.vertices[i as usize]).collect())
            .collect();
        if common::ambiguous(&polys, common::oline(&c.line), c.eps) {
            admissible += 1;
        } else {
            failures.push(format!(
                "{}: closing {:?} does not block {:?} eps {:?}",
                c.family, b.closing, c.line, c.eps
            ));
        }
    }
    println!(
        "closing sets: {closed} fans closed by several elements, {admissible} within η·ε of ε, {} not blocking",
        failures.len()
    );
    assert!(closed > 100, "only {closed} closed fans");
    assert!(failures.is_empty(), "{}", failures[..failures.len().min(8)].join("\n"));
}
