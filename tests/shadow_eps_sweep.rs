//! Merging as ε grows (design.md "Merging as ε grows"): scenes with features around ε
//! (slivers, tiny triangles, nearly coincident silhouettes, gaps) and the corpus scenes
//! swept over several decades of ε. At every ε the graph is consistent (zero invariant
//! violations). Across the sweep, every step where the count of nodes, arcs or loops
//! grows is reported with its cause (the nodes that appear, by generator ids) and the
//! generated scene is kept in `corpus/found/` (the report claims consistency, not
//! strict monotonicity). The counts are printed as a table per scene.

mod common;

use std::collections::{BTreeMap, BTreeSet};

use common::shadow::corpus_shadow_scenes;
use epsvis::{FilteredKernel, Generator, Graph, GridHits, Light, Scene, check_graph, skeleton};
use glam::DVec3;

/// ε as fractions of the scene diagonal: six decades.
const SWEEP: [f64; 6] = [1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2];

/// The generated scenes with one feature around ε, under a point light above them.
fn feature_scenes() -> Vec<(String, Scene, Light)> {
    let light = Light::Point(DVec3::new(0.3, 5.0, 0.2));
    common::eps_features::feature_scenes()
        .into_iter()
        .map(|(name, scene)| (name, scene, light))
        .collect()
}

fn loops(g: &Graph) -> usize {
    let ends: Vec<[usize; 2]> = g.arcs.iter().map(|a| a.ends).collect();
    common::eps_features::loops(g.nodes.len(), &ends)
}

fn node_set(g: &Graph) -> BTreeSet<Vec<Generator>> {
    g.nodes.iter().map(|n| n.generators.clone()).collect()
}

struct Step {
    eps: f64,
    counts: [usize; 3],
    nodes: BTreeSet<Vec<Generator>>,
}

fn sweep(name: &str, scene: &Scene, light: Light, violations: &mut Vec<(String, String)>) -> Vec<String> {
    let k = FilteredKernel::new();
    let mut steps: Vec<Step> = Vec::new();
    println!("{name}: eps/diag  nodes  arcs  loops  violations");
    for frac in SWEEP {
        let eps = frac * scene.diagonal();
        let hits = GridHits::new(scene, &k, eps);
        let (g, _) = skeleton(&k, &hits, light, eps, &());
        let v = check_graph(scene, &g);
        println!(
            "  {frac:8.0e}  {:5}  {:4}  {:5}  {}",
            g.nodes.len(),
            g.arcs.len(),
            loops(&g),
            v.len()
        );
        if !v.is_empty() {
            violations.push((format!("{name} @ {frac:e}"), format!("{v:?}")));
        }
        steps.push(Step {
            eps: frac,
            counts: [g.nodes.len(), g.arcs.len(), loops(&g)],
            nodes: node_set(&g),
        });
    }
    growth_events(name, &steps)
}

/// Every step whose counts grow, with the nodes that appear there.
fn growth_events(name: &str, steps: &[Step]) -> Vec<String> {
    let mut out = Vec::new();
    for w in steps.windows(2) {
        let grew = common::eps_features::grown(&w[0].counts, &w[1].counts);
        if !grew.is_empty() {
            let new: Vec<_> = w[1].nodes.difference(&w[0].nodes).take(4).collect();
            out.push(format!(
                "{name}: {} grow from eps {:e} to {:e} ({:?} -> {:?}); new nodes {new:?}",
                grew.join(", "),
                w[0].eps,
                w[1].eps,
                w[0].counts,
                w[1].counts
            ));
        }
    }
    out
}

fn keep_case(name: &str, scene: &Scene, light: Light, events: &[String]) {
    let l = match light {
        Light::Point(p) => format!("point:{:?},{:?},{:?}", p.x, p.y, p.z),
        Light::Directional(d) => format!("dir:{:?},{:?},{:?}", d.x, d.y, d.z),
    };
    let mut header = vec!["check: eps-sweep-growth".to_owned(), format!("light {l}")];
    header.extend(events.iter().cloned());
    common::eps_features::keep_case(&format!("eps-growth-{name}.obj"), &header, scene);
}

#[test]
fn graphs_stay_consistent_as_eps_grows() {
    let mut violations = Vec::new();
    let mut events: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for (name, scene, light) in feature_scenes() {
        let e = sweep(&name, &scene, light, &mut violations);
        if !e.is_empty() {
            keep_case(&name, &scene, light, &e);
        }
        events.insert(name, e);
    }
    for s in corpus_shadow_scenes(200) {
        let e = sweep(&s.name, &s.scene, s.light, &mut violations);
        events.insert(s.name.clone(), e);
    }
    common::eps_features::check_sweep(&events, violations, KNOWN_FILE);
}

/// The (scene, ε) pairs whose graphs are known to break an invariant, with the reason.
const KNOWN_FILE: &str = "known_sweep_failures.txt";
