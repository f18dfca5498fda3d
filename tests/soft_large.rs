//! The soft skeleton (§6.4) on tessellated scenes of a few hundred to a few thousand
//! faces under a square light: the invariant violations by kind.

use std::collections::BTreeMap;

use epsvis::{
    AreaLight, FilteredKernel, GridHits, Scene, SoftGraph, Violation, check_soft_graph, soft_skeleton,
    spheres_over_floor, square_light_above, torus, uv_sphere, with_floor,
};
use glam::DVec3;

fn skeleton(scene: &Scene, light: &AreaLight) -> SoftGraph {
    let k = FilteredKernel::new();
    let eps = scene.default_eps();
    let hits = GridHits::new(scene, &k, eps);
    soft_skeleton(&k, &hits, light, eps, &()).0
}

fn from_mesh((vertices, faces): (Vec<DVec3>, Vec<Vec<u32>>)) -> Scene {
    Scene::from_faces(vertices, faces).expect("a valid scene")
}

fn scenes() -> Vec<(&'static str, Scene)> {
    let sphere = from_mesh(uv_sphere(DVec3::new(0.0, 1.0, 0.0), 1.0, 12, 24));
    let ring = from_mesh(torus(DVec3::new(0.0, 0.5, 0.0), 1.0, 0.4, 24, 12));
    vec![
        ("spheres", spheres_over_floor(800)),
        ("sphere-on-floor", with_floor(&sphere, 0.5).expect("a floor")),
        ("torus-on-floor", with_floor(&ring, 0.5).expect("a floor")),
    ]
}

fn describe(graph: &SoftGraph, v: &Violation) -> String {
    let node = |n: usize| {
        graph.nodes.get(n).map_or("missing".to_owned(), |n| {
            format!(
                "{:?}{} {:?} met {:?} blocker {:?}",
                n.kind,
                if n.crossing { " crossing" } else { "" },
                n.generators,
                n.met,
                n.blocker
            )
        })
    };
    match *v {
        Violation::OpenEnd { arc, node: n, face } => {
            let a = &graph.arcs[arc];
            format!(
                "open end: arc {:?} {:?} receiver {:?} on {face:?} at node {}",
                a.kind,
                a.generators,
                a.receiver,
                node(n)
            )
        }
        Violation::DuplicateWithinEps { a, b } => format!("duplicate: {} / {}", node(a), node(b)),
        ref other => format!("{other:?}"),
    }
}

fn kind_of(graph: &SoftGraph, v: &Violation) -> String {
    match *v {
        Violation::OpenEnd { arc, node, .. } => {
            let n = &graph.nodes[node];
            format!(
                "OpenEnd {:?} at {:?}{}",
                graph.arcs[arc].kind,
                n.kind,
                if n.crossing { " crossing" } else { "" }
            )
        }
        Violation::DuplicateWithinEps { a, .. } => format!("DuplicateWithinEps {:?}", graph.nodes[a].kind),
        ref other => format!("{other:?}").split(' ').next().unwrap_or("").to_owned(),
    }
}

/// Prints the violations of each scene by kind, with a few examples.
#[test]
#[ignore = "diagnostic: prints the violation histogram of each tessellated scene"]
fn violation_histogram() {
    for (name, scene) in scenes() {
        let light = square_light_above(&scene, 0.2).expect("a light");
        let start = std::time::Instant::now();
        let graph = skeleton(&scene, &light);
        let v = check_soft_graph(&scene, &graph);
        let mut hist: BTreeMap<String, usize> = BTreeMap::new();
        for x in &v {
            *hist.entry(kind_of(&graph, x)).or_default() += 1;
        }
        println!(
            "{name}: {} faces, {} nodes, {} arcs, {} violations in {:.1?}",
            scene.face_count(),
            graph.nodes.len(),
            graph.arcs.len(),
            v.len(),
            start.elapsed()
        );
        for (k, n) in &hist {
            println!("  {n:6} {k}");
        }
        for x in v.iter().take(12) {
            println!("    {}", describe(&graph, x));
        }
    }
}
