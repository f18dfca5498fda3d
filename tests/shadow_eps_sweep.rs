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

/// The number of loops: connected components of the arcs (through shared nodes).
fn loops(g: &Graph) -> usize {
    let mut parent: Vec<usize> = (0..g.nodes.len()).collect();
    fn find(p: &mut [usize], x: usize) -> usize {
        let mut r = x;
        while p[r] != r {
            r = p[r];
        }
        p[x] = r;
        r
    }
    for a in &g.arcs {
        let (x, y) = (find(&mut parent, a.ends[0]), find(&mut parent, a.ends[1]));
        parent[x] = y;
    }
    let used: BTreeSet<usize> = g.arcs.iter().flat_map(|a| a.ends).collect();
    used.iter()
        .map(|&n| find(&mut parent, n))
        .collect::<BTreeSet<_>>()
        .len()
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
        let grew: Vec<&str> = ["nodes", "arcs", "loops"]
            .iter()
            .zip(w[0].counts.iter().zip(&w[1].counts))
            .filter(|(_, (a, b))| b > a)
            .map(|(n, _)| *n)
            .collect();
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
    let path = common::corpus_dir()
        .join("found")
        .join(format!("eps-growth-{name}.obj"));
    if path.exists() {
        return;
    }
    let mut text = String::from("# check: eps-sweep-growth\n");
    let l = match light {
        Light::Point(p) => format!("point:{:?},{:?},{:?}", p.x, p.y, p.z),
        Light::Directional(d) => format!("dir:{:?},{:?},{:?}", d.x, d.y, d.z),
    };
    text.push_str(&format!("# light {l}\n"));
    for e in events {
        text.push_str(&format!("# {e}\n"));
    }
    for p in scene.vertices() {
        text.push_str(&format!("v {:?} {:?} {:?}\n", p.x, p.y, p.z));
    }
    for f in scene.face_ids() {
        let idx: Vec<String> = scene.face(f).iter().map(|v| (v.0 + 1).to_string()).collect();
        text.push_str(&format!("f {}\n", idx.join(" ")));
    }
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text)
        .and_then(|()| std::fs::rename(&tmp, &path))
        .expect("corpus is writable");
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
    let total: usize = events.values().map(Vec::len).sum();
    println!("{total} growth events:");
    for e in events.values().flatten() {
        println!("  {e}");
    }
    let known = known_failures();
    let failing: BTreeMap<String, String> = violations.into_iter().collect();
    let unlisted: Vec<_> = failing.iter().filter(|(k, _)| !known.contains_key(*k)).collect();
    let fixed: Vec<_> = known.keys().filter(|k| !failing.contains_key(*k)).collect();
    println!(
        "{} (scene, ε) pairs with violations, {} of them listed as known",
        failing.len(),
        failing.len() - unlisted.len()
    );
    assert!(
        unlisted.is_empty(),
        "invariant violations not in {KNOWN}: {unlisted:#?}"
    );
    assert!(
        fixed.is_empty(),
        "listed in {KNOWN} but consistent now (take them off): {fixed:?}"
    );
}

/// The (scene, ε) pairs whose graphs are known to break an invariant, with the reason.
const KNOWN: &str = "corpus/known_sweep_failures.txt";

fn known_failures() -> BTreeMap<String, String> {
    common::known_list("known_sweep_failures.txt")
}
