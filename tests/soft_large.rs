//! The soft skeleton (§6.4) on tessellated scenes of a few hundred faces under a square
//! light: the invariant violations by kind, and the regression test that pins them to
//! the list in `corpus/known_soft_large_failures.txt`.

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

/// The violations counted by [`kind_of`].
fn histogram(graph: &SoftGraph, v: &[Violation]) -> BTreeMap<String, usize> {
    let mut hist: BTreeMap<String, usize> = BTreeMap::new();
    for x in v {
        *hist.entry(kind_of(graph, x)).or_default() += 1;
    }
    hist
}

/// Prints the arcs at node `n` and, for a pseudo-ESL, the other nodes of its light edge
/// and plane with the arcs at each.
fn print_around(graph: &SoftGraph, n: usize) {
    let node = &graph.nodes[n];
    let arcs_at = |i: usize| -> Vec<usize> {
        (0..graph.arcs.len())
            .filter(|&a| graph.arcs[a].ends.contains(&i))
            .collect()
    };
    println!(
        "      node {n} plane {:?} root {} line {:?}",
        node.plane_face, node.root, node.line
    );
    for a in arcs_at(n) {
        let arc = &graph.arcs[a];
        println!(
            "      arc {a} {:?} {:?} on {:?} ends {:?}",
            arc.kind, arc.generators, arc.receiver, arc.ends
        );
    }
    let same = |m: &&epsvis::SoftNode| {
        node.plane_face.is_some() && m.plane_face == node.plane_face && m.generators.first() == node.generators.first()
    };
    for (i, m) in graph.nodes.iter().enumerate().filter(|(_, m)| same(m)) {
        println!(
            "      same plane: node {i} {:?} crossing {} met {:?} blocker {:?} arcs {:?}",
            m.generators,
            m.crossing,
            m.met,
            m.blocker,
            arcs_at(i)
        );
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
        let hist = histogram(&graph, &v);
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
            if let Violation::OpenEnd { node, .. } = *x {
                print_around(&graph, node);
            }
        }
    }
}

/// One violation as a line of the known list: the scene, its kind, and the generators
/// of its arc and node (ids only, never floats).
fn entry(name: &str, graph: &SoftGraph, v: &Violation) -> String {
    match *v {
        Violation::OpenEnd { arc, node, face } => {
            let (a, n) = (&graph.arcs[arc], &graph.nodes[node]);
            format!(
                "{name} | {} | arc {:?} | node {:?} plane {:?} | face {}",
                kind_of(graph, v),
                a.generators,
                n.generators,
                n.plane_face,
                face.0
            )
        }
        ref other => format!("{name} | {} | {other:?}", kind_of(graph, v)),
    }
}

/// The known list's header: its format and the mechanisms of its entries.
const HEADER: &str = "\
# Soft-skeleton invariant violations of tests/soft_large.rs (the scenes under a square
# light of side 0.2 diagonals), one a line:
#   <scene> | <kind> at <end node kind> | arc <generators> | node <generators> plane <face> | face <receiver>
# The test fails when a listed line disappears or an unlisted one appears
# (EPSVIS_BLESS=1 rewrites this file). None is left: the torus standing on the floor had
# 54, open ends at pseudo-ESLs through saddle vertices, which a quad of the surface seen
# edge-on leaves blocked by the vertex itself. The two-plane swath of the quad's front
# edge is cut at the pseudo-ESLs of the quad's other vertices (its lines leave the quad
# through one back edge or the other); lines in a face's plane that rounding alone had
# blocked (or received) by an element of that plane are decided by the line tilted off
# the plane; and a two-plane swath whose other end's pseudo-ESL is blocked runs from
# its one end.
";

fn known_list() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/known_soft_large_failures.txt")
}

/// The violations of the tessellated scenes are exactly those listed (none is listed:
/// the spheres over a floor, the sphere and the torus standing on one are well formed):
/// the test fails when a listed one disappears or an unlisted one appears, and whenever
/// a sphere scene has one. `EPSVIS_BLESS=1` rewrites the list.
#[test]
fn violations_are_the_known_ones() {
    let mut found: Vec<String> = Vec::new();
    for (name, scene) in scenes() {
        let light = square_light_above(&scene, 0.2).expect("a light");
        let graph = skeleton(&scene, &light);
        found.extend(check_soft_graph(&scene, &graph).iter().map(|v| entry(name, &graph, v)));
    }
    found.sort();
    if std::env::var_os("EPSVIS_BLESS").is_some() {
        let mut text = String::from(HEADER);
        text.extend(found.iter().map(|l| format!("{l}\n")));
        std::fs::write(known_list(), text).expect("the known list is writable");
    }
    let text = std::fs::read_to_string(known_list()).expect("the known list exists");
    let known: Vec<&str> = text.lines().filter(|l| !l.starts_with('#') && !l.is_empty()).collect();
    let new: Vec<&String> = found.iter().filter(|l| !known.contains(&l.as_str())).collect();
    let gone: Vec<&&str> = known.iter().filter(|l| !found.iter().any(|f| f == **l)).collect();
    assert!(
        new.is_empty() && gone.is_empty(),
        "violations not listed: {new:#?}\nlisted but gone: {gone:#?}"
    );
    assert!(
        !found
            .iter()
            .any(|l| l.starts_with("spheres |") || l.starts_with("sphere-on-floor |")),
        "the sphere scenes must stay well formed"
    );
}

/// The Stanford bunny standing on a floor (margin 0.5 diagonals) under the default
/// square light (`SQUARE_LIGHT_SIDE_DIAGONALS`), as `bench soft --floor` builds it:
/// prints its violation histogram and a few examples of its largest kind (a minute or
/// two).
#[test]
#[ignore = "diagnostic: the bunny's violation histogram, slow"]
fn bunny_on_floor_histogram() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/real/stanford-bunny.obj");
    let (bunny, _) = Scene::load_obj(&path, &epsvis::LoadOptions::default()).expect("the bunny loads");
    let scene = with_floor(&bunny, 0.5).expect("a floor");
    let light = square_light_above(&scene, epsvis::SQUARE_LIGHT_SIDE_DIAGONALS).expect("a light");
    let graph = skeleton(&scene, &light);
    let v = check_soft_graph(&scene, &graph);
    let hist = histogram(&graph, &v);
    println!(
        "bunny on floor: {} nodes, {} arcs, {} violations",
        graph.nodes.len(),
        graph.arcs.len(),
        v.len()
    );
    for (k, n) in &hist {
        println!("  {n:6} {k}");
    }
    let Some((largest, _)) = hist.iter().max_by_key(|(k, n)| (**n, std::cmp::Reverse(*k))) else {
        return;
    };
    println!("  examples of {largest}:");
    for x in v.iter().filter(|x| &kind_of(&graph, x) == largest).take(6) {
        println!("    {}", describe(&graph, x));
        if let Violation::OpenEnd { node, .. } = *x {
            print_around(&graph, node);
        }
    }
}
