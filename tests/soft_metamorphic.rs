//! Soft shadows under exact symmetries (design.md "Metamorphic"; §6.4). Axis
//! permutations, sign flips and power-of-two scalings with ε scaled (those of the
//! sharp-shadow check, mirrors among them, and two plain scalings) map every input coordinate exactly; a mirror also reverses every face's
//! winding and the light's vertex order, so the light emits towards the image of its
//! side. The graphs, keyed by generator ids only (the light's renamed back), must be the
//! same, with the same boundary tags and orders of discontinuity, except the listed
//! pairs, whose differences are classified and partly certified by the oracle. The
//! sweep over ε is `soft_eps_sweep`.

mod common;

use epsvis::{
    AreaLight, EslKind, FaceId, FilteredKernel, Generator, GridHits, Scene, SoftGraph, SoftNode, SoftNodeKey,
    VERTEX_SAMPLES_PER_SIDE, map_scene_exact, metamorphic_symmetries, oracle_mesh, soft_shadows, support_faces,
};
use epsvis_generators::Symmetry;
use epsvis_oracle as oracle;
use glam::DVec3;
use std::collections::BTreeMap;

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

/// What an item of a graph's identity involves: the nodes (itself, or an arc's two
/// ends) and, for an arc, its generators.
struct Item {
    nodes: Vec<SoftNodeKey>,
    generators: Vec<Generator>,
}

/// The graph's identity, with the light's generators renamed by `rename`: node keys,
/// arc keys (ends as an unordered pair) with their tags.
fn identity(g: &SoftGraph, rename: &dyn Fn(Generator) -> Generator) -> BTreeMap<String, Item> {
    let key = |n: &SoftNode| renamed(n.key(), rename);
    let nodes = g.nodes.iter().map(|n| {
        let item = Item {
            nodes: vec![key(n)],
            generators: Vec::new(),
        };
        (format!("{:?}", key(n)), item)
    });
    let arcs = g.arcs.iter().map(|a| {
        let mut generators: Vec<Generator> = a.generators.iter().copied().map(rename).collect();
        generators.sort();
        let mut ends = a.ends.map(|i| key(&g.nodes[i]));
        ends.sort();
        let what = format!(
            "{:?}",
            (a.kind, &generators, &ends, a.receiver, a.boundary, a.discontinuity)
        );
        let item = Item {
            nodes: ends.to_vec(),
            generators,
        };
        (what, item)
    });
    nodes.chain(arcs).collect()
}

fn renamed(mut k: SoftNodeKey, rename: &dyn Fn(Generator) -> Generator) -> SoftNodeKey {
    k.generators = k.generators.into_iter().map(rename).collect();
    k.generators.sort();
    k
}

/// Whether `n` is an EsVE node whose vertex and edge lie on one face: its line then
/// lies exactly in that face's plane (it is the face's pseudo-ESL, fig. 5.9), and the
/// edge's class (definition 15) on the rounded line depends on the rounding of the
/// line's constructed point on the light edge.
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

/// The (scene, symmetry) pairs whose graphs differ, and whether every difference is
/// explained by EsVE lines lying in a face's plane ([`in_face_plane`]): such a node, or
/// an arc ending at it, or an arc of a swath it splits. On the Cornell box these are on
/// the floor behind the blocks: the line from a lamp edge through a block's bottom
/// vertex and an edge of a side face through it lies in that face's plane; the engine
/// agrees with the exact oracle on each rounded line (checked below), and the rounded
/// lines of the two scenes are not images of each other, so one is valid and the other
/// is blocked by its own edge. Not explained yet: under the mirror x → −x, the
/// Cornell box's pseudo-ESLs and two-plane swaths in the plane of the tall block's face
/// 7 (7 items), and on the two boxes the EsV sub-swaths of light edge 2 through
/// vertices 8 and 11 (D1, an edge coplanar with the light edge), whose ends are paired
/// differently among nodes at one light vertex (a VsV and a VsEE there) when the
/// mirror reverses the light edge's direction (6 items).
const KNOWN_ASYMMETRIC: &[(&str, &str, bool)] = &[
    (
        "Cornell box",
        "perm [2, 0, 1] flips [false, false, false] scale 2^0",
        true,
    ),
    (
        "Cornell box",
        "perm [0, 1, 2] flips [true, false, false] scale 2^0",
        false,
    ),
    (
        "Cornell box",
        "perm [0, 2, 1] flips [true, true, true] scale 2^-2",
        true,
    ),
    (
        "two boxes",
        "perm [0, 1, 2] flips [true, false, false] scale 2^0",
        false,
    ),
];

/// The differing items not explained by an EsVE line in a face's plane.
fn unexplained<'a>(scene: &Scene, differing: &[(&'a String, &Item)]) -> Vec<&'a String> {
    let coplanar: Vec<&SoftNodeKey> = differing
        .iter()
        .flat_map(|(_, item)| &item.nodes)
        .filter(|n| in_face_plane(scene, n))
        .collect();
    let split_by = |item: &Item| {
        !item.generators.is_empty()
            && coplanar
                .iter()
                .any(|n| item.generators.iter().all(|g| n.generators.contains(g)))
    };
    differing
        .iter()
        .filter(|(_, item)| !item.nodes.iter().any(|n| in_face_plane(scene, n)) && !split_by(item))
        .map(|(x, _)| *x)
        .collect()
}

/// The oracle's exact cast of every EsVE node of `g` lying in a face's plane and named
/// in `differing`, with the light's support faces left out as in the engine: it must
/// be valid, as the engine found it.
fn assert_oracle_agrees(scene: &Scene, light: &AreaLight, g: &SoftGraph, eps: f64, differing: &[SoftNodeKey]) -> usize {
    let support = support_faces(scene, light, eps);
    let mut mesh = oracle_mesh(scene);
    mesh.faces = (mesh.faces.into_iter().enumerate())
        .filter(|(i, _)| support.binary_search(&FaceId(*i as u32)).is_err())
        .map(|(_, f)| f)
        .collect();
    let mut checked = 0;
    for n in g.nodes.iter().filter(|n| !n.crossing && in_face_plane(scene, &n.key())) {
        if !differing.contains(&n.key()) {
            continue;
        }
        let [_, Generator::Vertex(v), Generator::Edge(x)] = n.generators[..] else {
            unreachable!("an EsVE node")
        };
        let [a, b] = scene.edge_vertices(x);
        let natives = [oracle::Gen::Vertex(v.0), oracle::Gen::Edge(a.0.min(b.0), a.0.max(b.0))];
        let line = oracle::Line::new(n.line.origin.to_array(), n.line.through.to_array());
        let exact = oracle::cast(&mesh, line, &natives, eps).expect("finite inputs");
        assert!(exact.valid, "the oracle blocks {:?}: {:?}", n.key(), exact.blocker);
        checked += 1;
    }
    checked
}

#[test]
fn symmetric_scenes_give_the_same_graph() {
    let mut failures = Vec::new();
    let mut oracle_checked = 0;
    for c in cases() {
        let eps = c.scene.default_eps();
        let n = c.light.len() as u32;
        let base_graph = graph(&c.scene, &c.light, eps);
        let base = identity(&base_graph, &|g| g);
        assert!(base.len() > 10, "{}: a graph to compare", c.name);
        for sym in symmetries() {
            let (scene, light) = mapped(&c, &sym);
            let reflected = sym.determinant_sign() < 0;
            let rename = |g| light_ids_back(g, n, reflected);
            let got_graph = graph(&scene, &light, sym.scale_eps(eps));
            let got = identity(&got_graph, &rename);
            let only_base: Vec<(&String, &Item)> = base.iter().filter(|(x, _)| !got.contains_key(*x)).collect();
            let only_got: Vec<(&String, &Item)> = got.iter().filter(|(x, _)| !base.contains_key(*x)).collect();
            println!(
                "{:12} {}: {} items, {} only before, {} only after",
                c.name,
                name(&sym),
                base.len(),
                only_base.len(),
                only_got.len()
            );
            if only_base.is_empty() && only_got.is_empty() {
                continue;
            }
            let differing: Vec<(&String, &Item)> = only_base.iter().chain(&only_got).copied().collect();
            let unexplained = unexplained(&c.scene, &differing);
            for x in differing.iter().map(|(x, _)| x).take(6) {
                println!("    {x}");
            }
            println!("    unexplained: {}", unexplained.len());
            for x in unexplained.iter().take(6) {
                println!("      unexplained {x}");
            }
            let keys = |items: &[(&String, &Item)]| items.iter().flat_map(|(_, i)| i.nodes.clone()).collect::<Vec<_>>();
            oracle_checked += assert_oracle_agrees(&c.scene, &c.light, &base_graph, eps, &keys(&only_base));
            let mapped_keys: Vec<SoftNodeKey> = keys(&only_got);
            let got_renamed = SoftGraph {
                nodes: got_graph
                    .nodes
                    .iter()
                    .cloned()
                    .map(|mut n| {
                        n.generators = renamed(n.key(), &rename).generators;
                        n
                    })
                    .collect(),
                ..got_graph.clone()
            };
            oracle_checked += assert_oracle_agrees(&scene, &light, &got_renamed, sym.scale_eps(eps), &mapped_keys);
            failures.push((c.name, name(&sym), unexplained.is_empty()));
        }
    }
    println!("{oracle_checked} EsVE nodes in a face's plane certified by the oracle");
    let known: Vec<(&str, String, bool)> = KNOWN_ASYMMETRIC
        .iter()
        .map(|(a, b, e)| (*a, b.to_string(), *e))
        .collect();
    assert_eq!(
        failures, known,
        "the scenes and maps whose graphs differ changed (a listed one passing is news too)"
    );
    assert!(
        oracle_checked > 0,
        "the explained differences have EsVE nodes to certify"
    );
}
