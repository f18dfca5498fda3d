//! Soft shadows as ε grows (design.md "Merging as ε grows"; §6.4), as for point lights
//! in `shadow_eps_sweep`: the generated scenes with one feature around ε (slivers,
//! gaps, nearly coincident silhouettes, tiny triangles) and the corpus scenes, each
//! under a square light above it (the Cornell box under its own lamp), swept over six
//! decades of ε. At every ε the soft graph must be consistent (`check_soft_graph`),
//! except the (scene, ε) pairs listed in `corpus/known_soft_sweep_failures.txt` with
//! their reason; the test fails when an unlisted pair breaks or a listed one is
//! consistent. Every step where the count of nodes, arcs or loops grows is reported
//! with the nodes that appear there (kind and generator ids), and a generated scene
//! that grows is kept in `corpus/found/eps-growth-soft-*.obj` with its light (the
//! report claims consistency, not strict monotonicity).

mod common;

use std::collections::{BTreeMap, BTreeSet};

use common::shadow::corpus_shadow_scenes;
use epsvis::{AreaLight, FilteredKernel, GridHits, Scene, SoftGraph, Violation, check_soft_graph, soft_skeleton};

/// ε as fractions of the scene diagonal: six decades.
const SWEEP: [f64; 6] = [1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2];

/// The side of the square light above each scene, in scene diagonals (as the corpus
/// test of `soft_skeleton`).
const LIGHT_SIDE_DIAGONALS: f64 = 0.2;

/// The (scene, ε) pairs whose soft graphs are known to break an invariant.
const KNOWN: &str = "known_soft_sweep_failures.txt";

/// The scenes swept, with their lights.
fn scenes() -> Vec<(String, Scene, AreaLight)> {
    let square = |scene: &Scene| epsvis::square_light_above(scene, LIGHT_SIDE_DIAGONALS).expect("a square light");
    let mut out: Vec<(String, Scene, AreaLight)> = common::eps_features::feature_scenes()
        .into_iter()
        .map(|(name, scene)| {
            let light = square(&scene);
            (name, scene, light)
        })
        .collect();
    for s in corpus_shadow_scenes(200) {
        let light = if s.name == "real/cornell-box" {
            let lit = AreaLight::from_object(&s.scene, "light").expect("the Cornell lamp");
            out.push((s.name, lit.scene, lit.light));
            continue;
        } else {
            square(&s.scene)
        };
        out.push((s.name, s.scene, light));
    }
    out
}

fn loops(g: &SoftGraph) -> usize {
    let ends: Vec<[usize; 2]> = g.arcs.iter().map(|a| a.ends).collect();
    common::eps_features::loops(g.nodes.len(), &ends)
}

/// The nodes by kind and generator ids (and plane face, for pseudo-ESLs).
fn node_set(g: &SoftGraph) -> BTreeSet<String> {
    g.nodes
        .iter()
        .map(|n| match n.plane_face {
            Some(f) => format!("{:?}{:?} in f{}", n.kind, n.generators, f.0),
            None => format!("{:?}{:?}", n.kind, n.generators),
        })
        .collect()
}

/// The arcs by kind and generator ids, with their end nodes'.
fn arc_set(g: &SoftGraph) -> BTreeSet<String> {
    let node = |i: usize| format!("{:?}{:?}", g.nodes[i].kind, g.nodes[i].generators);
    g.arcs
        .iter()
        .map(|a| {
            format!(
                "{:?}{:?} {} – {}",
                a.kind,
                a.generators,
                node(a.ends[0]),
                node(a.ends[1])
            )
        })
        .collect()
}

/// How many of `items` start with each kind name.
fn kinds(items: &[&String]) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    for x in items {
        let kind: String = x.chars().take_while(|c| c.is_alphanumeric()).collect();
        *out.entry(kind).or_insert(0) += 1;
    }
    out
}

/// The violations, open ends named by their arc's and node's kinds and generators.
fn described(g: &SoftGraph, v: &[Violation]) -> String {
    let one = |x: &Violation| match *x {
        Violation::OpenEnd { arc, node, face } => {
            let (a, n) = (&g.arcs[arc], &g.nodes[node]);
            format!(
                "open end of {:?}{:?} at {:?}{:?} on f{}",
                a.kind, a.generators, n.kind, n.generators, face.0
            )
        }
        ref other => format!("{other:?}"),
    };
    v.iter().map(one).collect::<Vec<_>>().join("; ")
}

struct Step {
    eps: f64,
    counts: [usize; 3],
    nodes: BTreeSet<String>,
    arcs: BTreeSet<String>,
}

/// Sweeps one scene: prints its table, records its violations, returns its growth
/// events.
fn sweep(name: &str, scene: &Scene, light: &AreaLight, violations: &mut Vec<(String, String)>) -> Vec<String> {
    let k = FilteredKernel::new();
    let mut steps = Vec::new();
    println!("{name}: eps/diag  nodes  arcs  loops  violations");
    for frac in SWEEP {
        let eps = frac * scene.diagonal();
        let hits = GridHits::new(scene, &k, eps);
        let (g, _) = soft_skeleton(&k, &hits, light, eps, &());
        let v = check_soft_graph(scene, &g);
        let counts = [g.nodes.len(), g.arcs.len(), loops(&g)];
        println!(
            "  {frac:8.0e}  {:5}  {:4}  {:5}  {}",
            counts[0],
            counts[1],
            counts[2],
            v.len()
        );
        if !v.is_empty() {
            violations.push((format!("{name} @ {frac:e}"), described(&g, &v)));
        }
        steps.push(Step {
            eps: frac,
            counts,
            nodes: node_set(&g),
            arcs: arc_set(&g),
        });
    }
    growth_events(name, &steps)
}

/// Every step whose counts grow, with the nodes and arcs that appear there (counted by
/// kind, the first few named).
fn growth_events(name: &str, steps: &[Step]) -> Vec<String> {
    let mut out = Vec::new();
    for w in steps.windows(2) {
        let grew = common::eps_features::grown(&w[0].counts, &w[1].counts);
        if grew.is_empty() {
            continue;
        }
        let new: Vec<&String> = w[1].nodes.difference(&w[0].nodes).collect();
        let new_arcs: Vec<&String> = w[1].arcs.difference(&w[0].arcs).collect();
        out.push(format!(
            "{name}: {} grow from eps {:e} to {:e} ({:?} -> {:?}); new nodes by kind {:?}, first {:?}; new arcs by kind {:?}, first {:?}",
            grew.join(", "),
            w[0].eps,
            w[1].eps,
            w[0].counts,
            w[1].counts,
            kinds(&new),
            &new[..new.len().min(3)],
            kinds(&new_arcs),
            &new_arcs[..new_arcs.len().min(2)]
        ));
    }
    out
}

/// Keeps a generated scene that grows, with its light and events.
fn keep_case(name: &str, scene: &Scene, light: &AreaLight, events: &[String]) {
    let corners: Vec<String> = light
        .vertices()
        .iter()
        .map(|p| format!("{:?},{:?},{:?}", p.x, p.y, p.z))
        .collect();
    let mut header = vec![
        "check: soft-eps-sweep-growth".to_owned(),
        format!("light area:{}", corners.join(";")),
    ];
    header.extend(events.iter().cloned());
    common::eps_features::keep_case(&format!("eps-growth-soft-{name}.obj"), &header, scene);
}

#[test]
fn soft_graphs_stay_consistent_as_eps_grows() {
    let generated: BTreeSet<String> = common::eps_features::feature_scenes()
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    let mut violations = Vec::new();
    let mut events: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let all = scenes();
    assert!(all.len() >= 12, "the generated and corpus scenes");
    for (name, scene, light) in &all {
        let e = sweep(name, scene, light, &mut violations);
        if !e.is_empty() && generated.contains(name) {
            keep_case(name, scene, light, &e);
        }
        events.insert(name.clone(), e);
    }
    common::eps_features::check_sweep(&events, violations, KNOWN);
}
