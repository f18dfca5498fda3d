//! Certificates of the sharp skeleton's casts (§5.1, §5.2; definition 15's
//! joined-silhouette rule): every node of the graph and every sub-swath midline, cast
//! again exactly by the oracle's `cast_joined` on the same f64 line with the same
//! natives, is valid (or, for a crossing node, stopped by the same crossing element)
//! and blocked by the same element as the engine says. Admissible: a line with a
//! vertex or edge within η·ε of ε (both answers of an ε-test stand), and a depth tie
//! (the generators the engine met and the oracle did not reach lie where the oracle's
//! walk stopped, to 1e-12: the engine orders such elements by its depth-tie tolerance,
//! the oracle exactly). The scenes: the corpus shadow scenes of up to 200 faces with
//! their lights, the generated scenes with one feature around ε at three ε, and
//! generated degenerate scenes and closed polyhedra under three lights. Some of these
//! casts must be ones that the plain exact cast (without the rule) decides otherwise,
//! so that the rule is tested, not only carried.

use epsvis::{
    Element, FilteredKernel, Generator, Graph, GridHits, Light, Line, Scene, ambiguous, midline_natives, oracle_line,
    oracle_mesh, skeleton,
};
use epsvis_generators as generators;
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;
use common::sample;
use common::shadow::corpus_shadow_scenes;

/// ε as fractions of the diagonal for the generated feature scenes.
const FEATURE_EPS: [f64; 3] = [1e-6, 1e-4, 1e-2];

#[derive(Default)]
struct Tally {
    nodes: usize,
    midlines: usize,
    admissible: usize,
    ties: usize,
    plain_differs: usize,
    bad: Vec<String>,
}

fn elem_of(scene: &Scene, e: Element) -> oracle::Elem {
    match e {
        Element::Vertex(v) => oracle::Elem::Vertex(v.0),
        Element::Edge(e) => {
            let [a, b] = scene.edge_vertices(e);
            oracle::Elem::Edge(a.0.min(b.0), a.0.max(b.0))
        }
        Element::Face(f) => oracle::Elem::Face(f.0),
    }
}

/// One cast to certify: its line, natives, whether it is a crossing node, and the
/// element that blocked it in the engine.
struct Claim<'a> {
    what: String,
    line: Line,
    natives: &'a [Generator],
    /// The natives that must be met for the cast to be valid (a midline's edge only).
    required: &'a [Generator],
    crossing: bool,
    blocker: Option<Element>,
    met: &'a [Generator],
}

fn certify(t: &mut Tally, scene: &Scene, mesh: &oracle::Mesh, polys: &[Vec<[f64; 3]>], c: &Claim<'_>, eps: f64) {
    let natives: Vec<oracle::Gen> = c.natives.iter().filter_map(|&g| common::oracle_gen(scene, g)).collect();
    let ol = oracle_line(c.line);
    let Ok(x) = oracle::cast_joined(mesh, ol, &natives, eps) else {
        t.bad
            .push(format!("{}: the oracle refused the line {:?}", c.what, c.line));
        return;
    };
    let blocker = x.blocker.as_ref().map(|b| b.element);
    let same_blocker = blocker == c.blocker.map(|e| elem_of(scene, e));
    let valid = met_all(scene, &x.generators, c.required);
    let agrees = same_blocker && (valid || c.crossing);
    if agrees {
        let plain = oracle::cast(mesh, ol, &natives, eps).ok();
        t.plain_differs += usize::from(
            plain.is_none_or(|p| met_all(scene, &p.generators, c.required) != valid || p.blocker != x.blocker),
        );
    } else if ambiguous(polys, ol, eps) {
        t.admissible += 1;
    } else if depth_tie(scene, c, &x, eps) {
        t.ties += 1;
    } else {
        t.bad.push(format!(
            "{}: oracle valid {} blocker {blocker:?} generators {:?}, engine crossing {} blocker {:?} met {:?}; line {:?} eps {eps:?}",
            c.what, valid, x.generators, c.crossing, c.blocker, c.met, c.line
        ));
    }
}

/// Whether the oracle's walk met every generator of `required` (an edge also through
/// one of its endpoints, definition 17).
fn met_all(scene: &Scene, met: &[oracle::Gen], required: &[Generator]) -> bool {
    required.iter().all(|&g| {
        let through_end = match g {
            Generator::Edge(e) => scene
                .edge_vertices(e)
                .iter()
                .any(|v| met.contains(&oracle::Gen::Vertex(v.0))),
            _ => false,
        };
        through_end || common::oracle_gen(scene, g).is_some_and(|o| met.contains(&o))
    })
}

/// Two depths closer than this (relative) are a tie that rounding orders either way.
const DEPTH_TIE: f64 = 1e-12;

/// Whether every generator the engine met and the oracle did not reach lies, along the
/// line, at the depth where the oracle's walk stopped (within [`DEPTH_TIE`]): the two
/// walks then differ only by the order of elements at one depth, which the engine
/// decides by its depth-tie tolerance (definition 14, `DEPTH_TIE_ULPS`) and the oracle
/// exactly.
fn depth_tie(scene: &Scene, c: &Claim<'_>, x: &oracle::ExactCast, eps: f64) -> bool {
    let k = FilteredKernel::new();
    let Some((_, last)) = x.walked.last() else { return false };
    let last = last.to_f64();
    let pad = eps / c.line.dir().length();
    let missed: Vec<Element> = c
        .met
        .iter()
        .filter(|&&g| common::oracle_gen(scene, g).is_some_and(|o| !x.generators.contains(&o)))
        .filter_map(|&g| match g {
            Generator::Vertex(v) => Some(Element::Vertex(v)),
            Generator::Edge(e) => Some(Element::Edge(e)),
            Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => None,
        })
        .collect();
    !missed.is_empty()
        && missed.iter().all(|&e| {
            epsvis::hit_of(&k, scene, c.line, eps, e)
                .is_some_and(|h| (h.lo + pad - last).abs() <= DEPTH_TIE * last.abs().max(1.0))
        })
}

fn check_graph_casts(t: &mut Tally, name: &str, scene: &Scene, g: &Graph, eps: f64) {
    let k = FilteredKernel::new();
    let mesh = oracle_mesh(scene);
    let polys: Vec<Vec<[f64; 3]>> = mesh
        .faces
        .iter()
        .map(|f| f.iter().map(|&v| mesh.vertices[v as usize]).collect())
        .collect();
    for n in &g.nodes {
        t.nodes += 1;
        let claim = Claim {
            what: format!("{name} node {:?}{:?}", n.kind, n.generators),
            line: n.line,
            natives: &n.generators,
            required: &n.generators,
            crossing: n.crossing,
            blocker: n.blocker,
            met: &n.met,
        };
        certify(t, scene, &mesh, &polys, &claim, eps);
    }
    for a in &g.arcs {
        t.midlines += 1;
        // The midline's natives: its edge and the silhouette edges both end nodes met.
        let ends = a.ends.map(|i| &g.nodes[i]);
        let natives = midline_natives(&k, scene, g.light, a.edge, ends);
        let required = [Generator::Edge(a.edge)];
        let claim = Claim {
            what: format!("{name} midline of e{} {:?}", a.edge.0, a.span),
            line: a.midline,
            natives: &natives,
            required: &required,
            crossing: false,
            blocker: Some(a.receiver),
            met: &a.generators,
        };
        certify(t, scene, &mesh, &polys, &claim, eps);
    }
}

/// Generated degenerate scenes and closed polyhedra (at most 40 edges), each under a
/// point light above it, one in the plane of its face 0 and a directional light.
fn generated_runs() -> Vec<(String, Scene, Light, f64)> {
    let mut descs: Vec<(generators::SceneDesc, f64)> = Vec::new();
    for c in sample(generators::degenerate_scene(), 60, 61) {
        descs.push((c.scene, c.eps));
    }
    for s in sample(generators::closed_polyhedron(), 40, 62) {
        let d = generators::bbox_diagonal(&s.vertices);
        descs.push((s, 1e-6 * d));
    }
    let mut out = Vec::new();
    for (i, (desc, eps)) in descs.into_iter().enumerate() {
        let verts = desc.vertices.iter().map(|&p| DVec3::from(p)).collect();
        let Ok(scene) = Scene::from_faces(verts, desc.faces.clone()) else {
            continue;
        };
        if scene.edge_count() > 40 {
            continue;
        }
        let (lo, hi) = scene.bbox();
        let f: Vec<DVec3> = scene.face_points(epsvis::FaceId(0)).collect();
        let lights = [
            Light::Point(0.5 * (lo + hi) + DVec3::new(0.07, 0.05, 2.0) * scene.diagonal()),
            Light::Point(f[0] + (f[1] - f[0]) * 3.0 + (f[2] - f[0]) * 2.0),
            Light::Directional(DVec3::new(0.3, 0.2, -1.0)),
        ];
        for (j, light) in lights.into_iter().enumerate() {
            out.push((format!("generated {i} light {j}"), scene.clone(), light, eps));
        }
    }
    out
}

#[test]
fn the_sharp_skeletons_casts_are_certified_by_the_oracle_with_the_joined_rule() {
    let k = FilteredKernel::new();
    let mut t = Tally::default();
    let mut runs: Vec<(String, Scene, Light, f64)> = corpus_shadow_scenes(200)
        .into_iter()
        .map(|s| {
            let eps = s.scene.default_eps();
            (s.name, s.scene, s.light, eps)
        })
        .collect();
    for (name, scene) in common::eps_features::feature_scenes() {
        for frac in FEATURE_EPS {
            let light = Light::Point(DVec3::new(0.3, 5.0, 0.2));
            runs.push((
                format!("{name} @ {frac:e}"),
                scene.clone(),
                light,
                frac * scene.diagonal(),
            ));
        }
    }
    runs.extend(generated_runs());
    for (name, scene, light, eps) in &runs {
        let hits = GridHits::new(scene, &k, *eps);
        let (g, _) = skeleton(&k, &hits, *light, *eps, &());
        check_graph_casts(&mut t, name, scene, &g, *eps);
    }
    println!(
        "{} scenes: {} nodes and {} midlines cast exactly, {} admissible (a distance within η·ε of ε), \
         {} depth ties ordered by rounding, {} where the plain exact cast differs, {} failures",
        runs.len(),
        t.nodes,
        t.midlines,
        t.admissible,
        t.ties,
        t.plain_differs,
        t.bad.len()
    );
    assert!(
        t.nodes > 1000 && t.midlines > 200,
        "too few casts: {} nodes, {} midlines",
        t.nodes,
        t.midlines
    );
    assert!(
        t.plain_differs > 0,
        "the joined-silhouette rule decided none of these casts"
    );
    assert!(t.bad.is_empty(), "{}", t.bad.join("\n"));
}
