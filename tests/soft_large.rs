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
    bunny_histogram(true);
}

/// The Stanford bunny alone under the default square light, as `bench soft` builds it:
/// [`bunny_on_floor_histogram`] without the floor.
#[test]
#[ignore = "diagnostic: the bunny's violation histogram, slow"]
fn bunny_alone_histogram() {
    bunny_histogram(false);
}

fn bunny_histogram(floor: bool) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/real/stanford-bunny.obj");
    let (bunny, _) = Scene::load_obj(&path, &epsvis::LoadOptions::default()).expect("the bunny loads");
    let scene = if floor {
        with_floor(&bunny, 0.5).expect("a floor")
    } else {
        bunny
    };
    let light = square_light_above(&scene, epsvis::SQUARE_LIGHT_SIDE_DIAGONALS).expect("a light");
    let graph = skeleton(&scene, &light);
    let v = check_soft_graph(&scene, &graph);
    let hist = histogram(&graph, &v);
    println!(
        "bunny{}: {} nodes, {} arcs, {} violations",
        if floor { " on floor" } else { "" },
        graph.nodes.len(),
        graph.arcs.len(),
        v.len()
    );
    for (k, n) in &hist {
        println!("  {n:6} {k}");
    }
    println!("  EsV arcs open at pseudo-ESLs that are not crossing, by their other end:");
    for (k, n) in &pseudo_partners(&scene, &graph, &v) {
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

/// The EsV arcs open at a pseudo-ESL that is not crossing, counted by the node at their
/// other end: a pseudo-ESL whose face shares an edge with the first one's (on the EsV
/// swath of their common vertex, the two planes crossed one after the other along the
/// light edge), any other pseudo-ESL, or the other node's kind.
fn pseudo_partners(scene: &Scene, graph: &SoftGraph, v: &[Violation]) -> BTreeMap<String, usize> {
    let mut out: BTreeMap<String, usize> = BTreeMap::new();
    for x in v {
        let Violation::OpenEnd { arc, node, .. } = *x else {
            continue;
        };
        let (a, n) = (&graph.arcs[arc], &graph.nodes[node]);
        let (epsvis::SwathKind::EsV, epsvis::EslKind::Pseudo, false, Some(f)) =
            (a.kind, n.kind, n.crossing, n.plane_face)
        else {
            continue;
        };
        let other = &graph.nodes[if a.ends[0] == node { a.ends[1] } else { a.ends[0] }];
        let adjacent = |g: epsvis::FaceId| scene.face_edges(f).any(|e| scene.edge_faces(e).contains(&g));
        let key = match (other.kind, other.plane_face) {
            (epsvis::EslKind::Pseudo, Some(g)) if adjacent(g) => "pseudo-ESL of an adjacent face".to_owned(),
            (epsvis::EslKind::Pseudo, _) => "another pseudo-ESL".to_owned(),
            (kind, _) => format!("{kind:?}"),
        };
        *out.entry(key).or_default() += 1;
    }
    out
}

/// Five faces of the bunny on its floor, cut around one of its open ends of an EsV arc
/// at a pseudo-ESL (the largest kind of `bunny_on_floor_histogram`) and reduced face by
/// face while that open end stays: the coordinates are the bunny's, the light is the
/// bunny scene's square light (`square_light_above` at `SQUARE_LIGHT_SIDE_DIAGONALS`)
/// and ε its default, written out. Face 2 is seen edge-on from the point where its
/// plane crosses light edge 1; face 4 crosses that plane at vertex 3, its edge 4
/// (vertices 3 and 5) rising 4.2 ε above it over about 300 ε. Exactly, the lines of
/// the two-plane sub-swath of edge 8 between the pseudo-ESLs of vertices 4 and 3 all
/// cross face 4, the pseudo-ESL of vertex 4 included. At this ε that pseudo-ESL
/// passes within ε of edge 4, meets it as a generator (the face is hit along that
/// edge only and passes, fig. 4.6) and lands on face 0, as the lines of the EsV
/// sub-swath of vertex 4 before it do (all within ε of edge 4); the two-plane
/// midline, a few ε from vertex 3, meets edges 4 and 6 within ε too, but there the
/// multiface of faces 4 and 1 closes the BlockerFan (and edge 6, between them, is
/// `Block`): it lands on face 4. The receiver changes between the end node and the
/// midline where the swath's line meets face 4 at ε from edge 4, which is no ESL, so
/// no node separates the two receivers, and the EsV arc's end on face 0 is closed by
/// nothing.
fn bunny_fold() -> (Scene, AreaLight, f64) {
    let points: [[f64; 3]; 12] = [
        [-0.004511, 0.078806, 0.058132],
        [-0.004504, 0.080151, 0.057723],
        [-0.005507, 0.078785, 0.057984],
        [-0.004502, 0.085656, 0.057277],
        [-0.004498, 0.087036, 0.057127],
        [-0.005501, 0.087033, 0.057134],
        [-0.005496, 0.092566, 0.056262],
        [-0.004508, 0.084274, 0.057286],
        [-0.005499, 0.085642, 0.057091],
        [-0.0035, 0.085669, 0.057293],
        [-0.006499, 0.092559, 0.056342],
        [-0.006498, 0.093928, 0.05565],
    ];
    let faces = vec![
        vec![0, 1, 2],
        vec![7, 3, 8],
        vec![3, 9, 4],
        vec![10, 6, 11],
        vec![8, 3, 5],
    ];
    let scene = from_mesh((points.iter().map(|p| DVec3::from_array(*p)).collect(), faces));
    let (y, x0, x1, z0, z1) = (
        0.472_887_521_897_682_46,
        -0.045_397_152_189_768_24,
        0.011_716_152_189_768_25,
        -0.030_093_652_189_768_24,
        0.027_019_652_189_768_248,
    );
    let light = AreaLight::new(vec![
        DVec3::new(x0, y, z0),
        DVec3::new(x1, y, z0),
        DVec3::new(x1, y, z1),
        DVec3::new(x0, y, z1),
    ])
    .expect("a light");
    (scene, light, 5.711_330_437_953_649e-6)
}

/// The reduced bunny fold ([`bunny_fold`]) has exactly its one known violation, the
/// open end of the EsV arc of vertex 4 at the pseudo-ESL of face 2 on face 0: the test
/// fails when it goes (the mechanism is fixed: update this test and the README) or
/// when another appears.
#[test]
fn bunny_fold_open_end_is_the_known_one() {
    let (scene, light, eps) = bunny_fold();
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, eps);
    let graph = soft_skeleton(&k, &hits, &light, eps, &()).0;
    let found: Vec<String> = check_soft_graph(&scene, &graph)
        .iter()
        .map(|v| entry("bunny-fold", &graph, v))
        .collect();
    assert_eq!(
        found,
        vec![
            "bunny-fold | OpenEnd EsV at Pseudo | arc [LightEdge(1), Vertex(VertexId(4)), Edge(EdgeId(4))] \
             | node [LightEdge(1), Vertex(VertexId(4))] plane Some(FaceId(2)) | face 0"
                .to_owned()
        ]
    );
}
