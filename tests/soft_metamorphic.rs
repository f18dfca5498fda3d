//! Soft shadows under exact symmetries (design.md "Metamorphic"; §6.4). Axis
//! permutations, sign flips and power-of-two scalings with ε scaled (those of the
//! sharp-shadow check, mirrors among them, and two plain scalings) map every input
//! coordinate exactly; a mirror also reverses every face's winding and the light's
//! vertex order, so the light emits towards the image of its side. The graphs, keyed
//! by generator ids only (the light's renamed back), must be the same, with the same
//! boundary tags and orders of discontinuity, except the listed pairs. The sweep over
//! ε is `soft_eps_sweep`.

mod common;

use epsvis::{
    AreaLight, EslKind, FilteredKernel, Generator, GridHits, Scene, SoftGraph, SoftNode, SoftNodeKey,
    VERTEX_SAMPLES_PER_SIDE, map_scene_exact, metamorphic_symmetries, soft_shadows,
};
use epsvis_generators::Symmetry;
use glam::DVec3;
use std::collections::BTreeSet;

/// A scene and its light, as built from the corpus.
struct Case {
    name: &'static str,
    scene: Scene,
    light: AreaLight,
}

fn load(path: &str) -> Scene {
    let path = common::corpus_dir().join(path);
    Scene::load_obj(&path, &epsvis::LoadOptions::default())
        .expect("the corpus scene loads")
        .0
}

fn cases() -> Vec<Case> {
    let cornell = AreaLight::from_object(&load("real/cornell-box.obj"), "light").expect("the lamp");
    let boxes = load("shadow/two-boxes.obj");
    let c = |x: f64, z: f64| DVec3::new(x, 6.0, z);
    let light = AreaLight::new(vec![c(-1.6, -0.1), c(-1.0, -0.1), c(-1.0, 0.5), c(-1.6, 0.5)]).expect("a square");
    vec![
        Case {
            name: "Cornell box",
            scene: cornell.scene,
            light: cornell.light,
        },
        Case {
            name: "two boxes",
            scene: boxes,
            light,
        },
    ]
}

/// The scene and light under `sym`. A reflection reverses the light's vertex order
/// (keeping vertex 0 first), so that it emits towards the image of its side; the
/// light's generator ids are then renamed back by [`light_ids_back`].
fn mapped(c: &Case, sym: &Symmetry) -> (Scene, AreaLight) {
    let scene = map_scene_exact(sym, &c.scene).expect("the symmetry is exact on the scene");
    let map = |p: &DVec3| DVec3::from_array(sym.apply_exact(p.to_array()).expect("exact on the light"));
    let mut vertices: Vec<DVec3> = c.light.vertices().iter().map(map).collect();
    if sym.determinant_sign() < 0 {
        vertices[1..].reverse();
    }
    (scene, AreaLight::new(vertices).expect("a valid mapped light"))
}

/// The light generator of the mapped light named as in the original one: after the
/// reversal of [`mapped`], vertex `i` was vertex `(n − i) mod n` and edge `j` was edge
/// `(n − 1 − j) mod n`.
fn light_ids_back(g: Generator, n: u32, reflected: bool) -> Generator {
    match g {
        Generator::LightVertex(i) if reflected => Generator::LightVertex((n - i) % n),
        Generator::LightEdge(j) if reflected => Generator::LightEdge((n - 1 - j) % n),
        other => other,
    }
}

fn graph(scene: &Scene, light: &AreaLight, eps: f64) -> SoftGraph {
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, eps);
    let contacts = common::shadow::contacts(scene, eps);
    soft_shadows(&k, &hits, light, eps, &contacts, VERTEX_SAMPLES_PER_SIDE, &())
        .expect("a valid light")
        .graph
}

/// The graph's identity, with the light's generators renamed by `rename`: node keys,
/// arc keys (ends as an unordered pair) with their tags.
fn identity(g: &SoftGraph, rename: &dyn Fn(Generator) -> Generator) -> BTreeSet<String> {
    let key = |n: &SoftNode| renamed(n.key(), rename);
    let nodes = g.nodes.iter().map(|n| format!("{:?}", key(n)));
    let arcs = g.arcs.iter().map(|a| {
        let mut generators: Vec<Generator> = a.generators.iter().copied().map(rename).collect();
        generators.sort();
        let mut ends = a.ends.map(|i| key(&g.nodes[i]));
        ends.sort();
        format!(
            "{:?}",
            (a.kind, &generators, &ends, a.receiver, a.boundary, a.discontinuity)
        )
    });
    nodes.chain(arcs).collect()
}

fn renamed(mut k: SoftNodeKey, rename: &dyn Fn(Generator) -> Generator) -> SoftNodeKey {
    k.generators = k.generators.into_iter().map(rename).collect();
    k.generators.sort();
    k
}

/// Whether `n` is an EsVE node whose vertex and edge lie on one face: its line would
/// lie exactly in that face's plane, where the edge's class (definition 15) on the
/// rounded line follows the rounding of the line's constructed point on the light edge.
/// The engine leaves that event to the face's pseudo-ESL (fig. 5.9); before it did,
/// such nodes made the Cornell box's graph differ under the cyclic permutation and
/// under three flips with a swap (the engine agreeing with the oracle's exact cast on
/// each rounded line).
fn in_face_plane(scene: &Scene, n: &SoftNodeKey) -> bool {
    let (EslKind::EsVE, [_, Generator::Vertex(v), Generator::Edge(x)]) = (n.kind, &n.generators[..]) else {
        return false;
    };
    let around = scene.vertex_faces(*v);
    scene.edge_faces(*x).iter().any(|f| around.contains(f))
}

/// The symmetries compared: those of the sharp-shadow check (axis permutations, sign
/// flips, power-of-two scalings, mirrors among them) and two plain scalings.
fn symmetries() -> Vec<Symmetry> {
    let scaled = |scale_exp| Symmetry {
        scale_exp,
        ..Symmetry::identity()
    };
    let mut all = metamorphic_symmetries();
    all.extend([scaled(1), scaled(-2)]);
    all
}

/// A symmetry's short name.
fn name(sym: &Symmetry) -> String {
    format!("perm {:?} flips {:?} scale 2^{}", sym.perm, sym.flips, sym.scale_exp)
}

/// The (scene, symmetry) pairs whose graphs differ: none. Under the mirror x → −x the
/// Cornell box's graph differed in the plane of the short block's face 7 (whose bottom
/// edge lies on the floor): a pseudo-ESL from a light-edge point through the face's top
/// and bottom edges, both in the plane of the pencil (so their crossing point is not
/// defined and rounding made one), and the bottom edge's two-plane sub-swath, blocked by
/// rounding in one scene; both are decided off the plane now (`two_plane_candidates`,
/// the tilted midlines). The two boxes under that mirror differed while nodes within ε
/// at one point of an EsV swath were taken in key order with zero-length sub-swaths
/// between them: the mirror reverses the light edge, not that order, so its sub-swaths
/// through vertices 8 and 11 paired other ends there; the point is one node now.
const KNOWN_ASYMMETRIC: &[(&str, &str)] = &[];

#[test]
fn symmetric_scenes_give_the_same_graph() {
    let mut failures = Vec::new();
    for c in cases() {
        let eps = c.scene.default_eps();
        let n = c.light.len() as u32;
        let base_graph = graph(&c.scene, &c.light, eps);
        assert!(!base_graph.nodes.iter().any(|x| in_face_plane(&c.scene, &x.key())));
        let base = identity(&base_graph, &|g| g);
        assert!(base.len() > 10, "{}: a graph to compare", c.name);
        for sym in symmetries() {
            let (scene, light) = mapped(&c, &sym);
            let reflected = sym.determinant_sign() < 0;
            let got = identity(&graph(&scene, &light, sym.scale_eps(eps)), &|g| {
                light_ids_back(g, n, reflected)
            });
            let only_base: Vec<&String> = base.difference(&got).collect();
            let only_got: Vec<&String> = got.difference(&base).collect();
            println!(
                "{:12} {}: {} items, {} only before, {} only after",
                c.name,
                name(&sym),
                base.len(),
                only_base.len(),
                only_got.len()
            );
            for x in only_base.iter().chain(&only_got).take(6) {
                println!("    {x}");
            }
            if !(only_base.is_empty() && only_got.is_empty()) {
                failures.push((c.name, name(&sym)));
            }
        }
    }
    let known: Vec<(&str, String)> = KNOWN_ASYMMETRIC.iter().map(|(a, b)| (*a, b.to_string())).collect();
    assert_eq!(
        failures, known,
        "the scenes and maps whose graphs differ changed (a listed one passing is news too)"
    );
}
