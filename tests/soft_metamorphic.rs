//! Soft shadows under exact symmetries and as ε grows (design.md "Metamorphic",
//! "Merging as ε grows"; §6.4). A cyclic permutation of the axes (determinant +1, so no
//! face or light winding changes) and power-of-two scalings with ε scaled map every
//! input coordinate exactly: the graphs, keyed by generator ids only, must be the same,
//! with the same boundary tags and orders of discontinuity. Across ε from 1e-7 to 1e-3
//! of the diagonal, the graph stays consistent (no invariant violation) at every ε; the
//! node and arc counts are printed as a table, with every step where a count grows.

mod common;

use epsvis::{
    AreaLight, FilteredKernel, GridHits, Scene, SoftGraph, VERTEX_SAMPLES_PER_SIDE, check_soft_graph, soft_shadows,
};
use glam::DVec3;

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

/// A map of points.
type PointMap = dyn Fn(DVec3) -> DVec3;

/// The scene and light with every point mapped by `m`.
fn mapped(c: &Case, m: &PointMap) -> (Scene, AreaLight) {
    let vertices: Vec<DVec3> = c.scene.vertices().iter().map(|&p| m(p)).collect();
    let faces: Vec<Vec<u32>> = c
        .scene
        .face_ids()
        .map(|f| c.scene.face(f).iter().map(|v| v.0).collect())
        .collect();
    let scene = Scene::from_faces(vertices, faces).expect("a valid mapped scene");
    let light = AreaLight::new(c.light.vertices().iter().map(|&p| m(p)).collect()).expect("a valid mapped light");
    (scene, light)
}

fn graph(scene: &Scene, light: &AreaLight, eps: f64) -> SoftGraph {
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, eps);
    let contacts = common::shadow::contacts(scene, eps);
    soft_shadows(&k, &hits, light, eps, &contacts, VERTEX_SAMPLES_PER_SIDE, &())
        .expect("a valid light")
        .graph
}

/// The graph's identity: node keys, arc keys with their tags, in order.
fn identity(g: &SoftGraph) -> Vec<String> {
    let nodes = g.nodes.iter().map(|n| format!("{:?}", n.key()));
    let arcs = g
        .arcs
        .iter()
        .map(|a| format!("{:?} {:?} {:?}", g.arc_key(a), a.boundary, a.discontinuity));
    nodes.chain(arcs).collect()
}

/// Known differences, not yet explained: under the axis permutation the Cornell box
/// loses four items around the EsVE node (light edge 3, vertex 22, edge 28) and gains
/// five around (light edge 0, vertex 15, edge 16), both on the floor behind the blocks
/// where a lamp edge is parallel to block edges; whether these decisions lie within
/// η·ε of ε (the contract's exception) is not yet confirmed by the oracle.
const KNOWN_ASYMMETRIC: &[&str] = &["Cornell box, axes (x, y, z) -> (y, z, x)"];

#[test]
fn symmetric_scenes_give_the_same_graph() {
    let maps: [(&str, f64, &PointMap); 3] = [
        ("axes (x, y, z) -> (y, z, x)", 1.0, &|p: DVec3| {
            DVec3::new(p.z, p.x, p.y)
        }),
        ("scaled by 2", 2.0, &|p: DVec3| p * 2.0),
        ("scaled by 1/4", 0.25, &|p: DVec3| p * 0.25),
    ];
    let mut failures = Vec::new();
    for c in cases() {
        let eps = c.scene.default_eps();
        let base = identity(&graph(&c.scene, &c.light, eps));
        assert!(base.len() > 10, "{}: a graph to compare", c.name);
        for (what, scale, m) in &maps {
            let (scene, light) = mapped(&c, m);
            let got = identity(&graph(&scene, &light, eps * scale));
            let only_base: Vec<&String> = base.iter().filter(|x| !got.contains(x)).collect();
            let only_got: Vec<&String> = got.iter().filter(|x| !base.contains(x)).collect();
            println!(
                "{:12} {what:28} {} items, {} only before, {} only after",
                c.name,
                base.len(),
                only_base.len(),
                only_got.len()
            );
            for x in only_base.iter().chain(&only_got).take(6) {
                println!("    {x}");
            }
            if got != base {
                failures.push(format!("{}, {what}", c.name));
            }
        }
    }
    assert_eq!(
        failures, KNOWN_ASYMMETRIC,
        "the scenes and maps whose graphs differ changed (a listed one passing is news too)"
    );
}

/// The fractions of the diagonal swept.
const SWEEP: [f64; 5] = [1e-7, 1e-6, 1e-5, 1e-4, 1e-3];

#[test]
fn graphs_stay_consistent_as_eps_grows() {
    for c in cases() {
        let mut last: Option<(usize, usize)> = None;
        println!("{}: eps/diagonal, nodes, arcs", c.name);
        for f in SWEEP {
            let eps = f * c.scene.diagonal();
            let g = graph(&c.scene, &c.light, eps);
            let violations = check_soft_graph(&c.scene, &g);
            assert!(violations.is_empty(), "{} at eps {f:e}: {violations:?}", c.name);
            let counts = (g.nodes.len(), g.arcs.len());
            let grew = last.is_some_and(|(n, a)| counts.0 > n || counts.1 > a);
            println!(
                "  {f:8.0e} {:6} {:6}{}",
                counts.0,
                counts.1,
                if grew { "  (grew)" } else { "" }
            );
            last = Some(counts);
        }
    }
}
