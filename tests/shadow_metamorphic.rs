//! Metamorphic checks of sharp shadows (design.md "Metamorphic"): exact symmetries of
//! the scene and the light (axis permutations, sign flips, power-of-two scalings with ε
//! scaled; a reflection also reverses every face's vertex order) give isomorphic
//! graphs: the same nodes and arcs by generator ids. The root index of a two-line
//! generator set is left out of the comparison (a symmetry may swap the two lines).

mod common;

use std::collections::BTreeSet;

use common::shadow::{corpus_shadow_scenes, run};
use epsvis::{Element, EslKind, Generator, Graph, Light, Scene};
use epsvis_generators::Symmetry;
use glam::DVec3;

type NodeId = (EslKind, Vec<Generator>, bool, Option<Element>);

fn node_ids(g: &Graph) -> Vec<NodeId> {
    let mut v: Vec<NodeId> = g
        .nodes
        .iter()
        .map(|n| (n.kind, n.generators.clone(), n.crossing, n.blocker))
        .collect();
    v.sort();
    v
}

fn arc_ids(g: &Graph) -> BTreeSet<(Vec<Generator>, Vec<NodeId>, Element)> {
    let id = |i: usize| {
        let n = &g.nodes[i];
        (n.kind, n.generators.clone(), n.crossing, n.blocker)
    };
    g.arcs
        .iter()
        .map(|a| {
            let mut ends = vec![id(a.ends[0]), id(a.ends[1])];
            ends.sort();
            (a.generators.clone(), ends, a.receiver)
        })
        .collect()
}

fn symmetries() -> Vec<Symmetry> {
    let s = |perm, flips, scale_exp| Symmetry {
        perm,
        flips,
        scale_exp,
        translate: [0.0; 3],
    };
    vec![
        s([2, 0, 1], [false; 3], 0),
        s([0, 1, 2], [true, false, false], 0),
        s([1, 0, 2], [false, false, true], 3),
        s([0, 2, 1], [true, true, true], -2),
    ]
}

fn map_scene(sym: &Symmetry, scene: &Scene) -> Scene {
    let desc = epsvis_generators::SceneDesc {
        vertices: scene.vertices().iter().map(|p| p.to_array()).collect(),
        faces: scene
            .face_ids()
            .map(|f| scene.face(f).iter().map(|v| v.0).collect())
            .collect(),
    };
    let out = sym
        .apply_scene_exact(&desc)
        .expect("the symmetry is exact on the corpus");
    Scene::from_faces(out.vertices.iter().map(|p| DVec3::from_array(*p)).collect(), out.faces).expect("a valid scene")
}

fn map_light(sym: &Symmetry, light: Light) -> Light {
    match light {
        Light::Point(p) => Light::Point(DVec3::from_array(sym.apply_exact(p.to_array()).expect("exact"))),
        Light::Directional(d) => Light::Directional(DVec3::from_array(sym.apply_exact(d.to_array()).expect("exact"))),
    }
}

#[test]
fn symmetric_scenes_give_isomorphic_graphs() {
    let mut compared = 0;
    let mut differences = Vec::new();
    for s in corpus_shadow_scenes(200) {
        let eps = s.scene.default_eps();
        let base = run(&s.scene, s.light, eps).graph;
        for sym in symmetries() {
            let scene = map_scene(&sym, &s.scene);
            let g = run(&scene, map_light(&sym, s.light), sym.scale_eps(eps)).graph;
            compared += 1;
            if node_ids(&g) != node_ids(&base) || arc_ids(&g) != arc_ids(&base) {
                let (a, b) = (node_ids(&base), node_ids(&g));
                let only_a: Vec<_> = a.iter().filter(|x| !b.contains(x)).collect();
                let only_b: Vec<_> = b.iter().filter(|x| !a.contains(x)).collect();
                let (x, y) = (arc_ids(&base), arc_ids(&g));
                println!("{}: nodes only before {only_a:?}\n   only after {only_b:?}", s.name);
                println!(
                    "   arcs only before {:?}\n   only after {:?}",
                    x.difference(&y).collect::<Vec<_>>(),
                    y.difference(&x).collect::<Vec<_>>()
                );
                differences.push(format!(
                    "{} under {sym:?}: nodes {} vs {}, arcs {} vs {}",
                    s.name,
                    base.nodes.len(),
                    g.nodes.len(),
                    base.arcs.len(),
                    g.arcs.len()
                ));
            }
        }
    }
    println!("{compared} symmetric pairs compared, {} differ", differences.len());
    for d in &differences {
        println!("  {d}");
    }
    assert!(compared >= 24);
    assert!(differences.is_empty(), "graphs differ under exact symmetries");
}
