//! Metamorphic checks of sharp shadows (design.md "Metamorphic"): exact symmetries of
//! the scene and the light (axis permutations, sign flips, power-of-two scalings with ε
//! scaled; a reflection also reverses every face's vertex order) give isomorphic
//! graphs: the same nodes and arcs by generator ids. The root index of a two-line
//! generator set is left out of the comparison (a symmetry may swap the two lines).

mod common;

use common::shadow::{corpus_shadow_scenes, run};
use epsvis::{arc_ids, map_light_exact, map_scene_exact, metamorphic_symmetries, node_ids};

#[test]
fn symmetric_scenes_give_isomorphic_graphs() {
    let mut compared = 0;
    let mut differences = Vec::new();
    for s in corpus_shadow_scenes(200) {
        let eps = s.scene.default_eps();
        let base = run(&s.scene, s.light, eps).graph;
        for sym in metamorphic_symmetries() {
            let scene = map_scene_exact(&sym, &s.scene).expect("the symmetry is exact on the corpus");
            let light = map_light_exact(&sym, s.light).expect("exact");
            let g = run(&scene, light, sym.scale_eps(eps)).graph;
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
