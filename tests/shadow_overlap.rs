//! Overlapping swaths of silhouette edges coplanar with the light (§5.2, fig. 5.8):
//! where two silhouette edges lie in one plane with the light, the lines of their
//! swaths through the overlap graze both, and each edge's own partition gives a
//! sub-swath over them. Taken per edge (the partition alone, [`sub_swaths`]), two arcs
//! cover one piece of the shadow boundary on the receiver; the graph merges them per
//! receiver into one partition, one arc per piece, with the union of the pieces kept.

mod common;

use common::shadow::{corpus_shadow_scenes, run};
use epsvis::{
    Coincident, FilteredKernel, Generator, Graph, GridHits, Kernel, Light, Midlines, Scene, Sign, arc_pieces,
    check_graph, skeleton, sub_swaths, to_json,
};
use glam::DVec3;

/// Two pieces overlap when the endpoints of one lie within this many ε of the other's
/// line (pieces of one plane through the light on one face are on one line up to
/// rounding, far below ε) and they share more than this many ε of length (more than
/// the ε-bands at their ends, so that pieces merely meeting at a node do not count).
const OVERLAP_TOL_EPS: f64 = 2.0;

/// An axis-aligned box from `lo` to `hi`, its faces turned outwards.
fn cuboid(v: &mut Vec<DVec3>, f: &mut Vec<Vec<u32>>, lo: [f64; 3], hi: [f64; 3]) {
    common::eps_features::push_box(v, f, DVec3::from(lo), DVec3::from(hi));
}

/// A floor at y = −½ and two boxes: A, x ∈ [−1, 1], height 1, z ∈ [0, 1]; behind it
/// B, x ∈ `b_x`, height ½, z ∈ [2, 3]. Their top back edges, (x, 1, 1) and
/// (x, ½, 3), lie in the plane y + z/4 = 5/4, which holds the light
/// (0, 2, −3) and the direction (¼, −1, 4): both are silhouettes (top lit, back
/// turned away), and the lines through A's edge graze B's on their way to the floor.
fn two_boxes(b_x: [f64; 2]) -> Scene {
    let (mut v, mut f) = (Vec::new(), Vec::new());
    v.extend(
        [
            [-5.0, -0.5, -5.0],
            [5.0, -0.5, -5.0],
            [5.0, -0.5, 10.0],
            [-5.0, -0.5, 10.0],
        ]
        .map(DVec3::from),
    );
    f.push(vec![0, 3, 2, 1]);
    cuboid(&mut v, &mut f, [-1.0, 0.0, 0.0], [1.0, 1.0, 1.0]);
    cuboid(&mut v, &mut f, [b_x[0], 0.0, 2.0], [b_x[1], 0.5, 3.0]);
    Scene::from_faces(v, f).expect("a valid scene")
}

const POINT: Light = Light::Point(DVec3::new(0.0, 2.0, -3.0));
const DIRECTIONAL: Light = Light::Directional(DVec3::new(0.25, -1.0, 4.0));

/// The graph of `light`, and the same nodes with the arcs of each silhouette edge's
/// own partition, one arc per key (the arcs before the merge).
fn merged_and_per_edge(scene: &Scene, light: Light) -> (Graph, Graph, epsvis::OverlapStats) {
    let eps = scene.default_eps();
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, eps);
    let (graph, stats) = skeleton(&k, &hits, light, eps, &());
    let mut per_edge = graph.clone();
    let mut arcs = sub_swaths(
        &k,
        scene,
        &hits,
        light,
        &graph.nodes,
        &graph.silhouettes,
        eps,
        (Coincident::OnePoint, Midlines::JoinedSilhouettes),
    );
    arcs.sort_by_cached_key(|a| per_edge.arc_key(a));
    arcs.dedup_by(|x, y| per_edge.arc_key(x) == per_edge.arc_key(y));
    per_edge.arcs = arcs;
    (graph, per_edge, stats.overlaps)
}

/// Every piece of every arc: (arc, face, segment).
fn pieces(scene: &Scene, g: &Graph) -> Vec<(usize, epsvis::FaceId, [DVec3; 2])> {
    let mut out = Vec::new();
    for (i, a) in g.arcs.iter().enumerate() {
        out.extend(arc_pieces(scene, g, a).into_iter().map(|p| (i, p.face, p.points)));
    }
    out
}

/// The length over which `q` runs along `p` within `tol` of its line (0 if it
/// leaves the line).
fn shared_length([a, b]: [DVec3; 2], [c, d]: [DVec3; 2], tol: f64) -> f64 {
    let Some(dir) = (b - a).try_normalize() else {
        return 0.0;
    };
    let off = |z: DVec3| ((z - a) - dir * (z - a).dot(dir)).length();
    if off(c) > tol || off(d) > tol {
        return 0.0;
    }
    let (u0, u1) = ((c - a).dot(dir), (d - a).dot(dir));
    (b - a).length().min(u0.max(u1)) - u0.min(u1).max(0.0)
}

/// The pairs of distinct arcs with pieces on one face overlapping along one line.
fn overlapping_arcs(scene: &Scene, g: &Graph) -> Vec<(usize, usize)> {
    let tol = OVERLAP_TOL_EPS * g.eps;
    let all = pieces(scene, g);
    let mut out = Vec::new();
    for (x, &(i, f, p)) in all.iter().enumerate() {
        for &(j, h, q) in &all[x + 1..] {
            if i != j && f == h && shared_length(p, q, tol) > tol {
                out.push((i.min(j), i.max(j)));
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// Whether every piece of `a` is covered by pieces of `b` on its face: its two ends
/// and its middle lie within `OVERLAP_TOL_EPS` ε of one of them.
fn covered_by(scene: &Scene, a: &Graph, b: &Graph) -> bool {
    let tol = OVERLAP_TOL_EPS * a.eps;
    let near = |f, z: DVec3| {
        pieces(scene, b).iter().any(|&(_, h, [p, q])| {
            let w = q - p;
            let s = ((z - p).dot(w) / w.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
            h == f && (p + w * s).distance(z) <= tol
        })
    };
    pieces(scene, a)
        .iter()
        .all(|&(_, f, [p, q])| near(f, p) && near(f, q) && near(f, 0.5 * (p + q)))
}

/// The arcs of the graph whose generators hold both edges.
fn joint_arcs(g: &Graph, e: epsvis::EdgeId, f: epsvis::EdgeId) -> usize {
    let has = |a: &epsvis::Arc, x| a.generators.contains(&Generator::Edge(x));
    g.arcs.iter().filter(|a| has(a, e) && has(a, f)).count()
}

/// A's and B's top back edges.
fn top_back_edges(scene: &Scene) -> (epsvis::EdgeId, epsvis::EdgeId) {
    let edge = |p: [f64; 3], q: [f64; 3]| {
        let (p, q) = (DVec3::from(p), DVec3::from(q));
        scene
            .edge_ids()
            .find(|&e| {
                let [a, b] = scene.edge_points(e);
                (a == p && b == q) || (a == q && b == p)
            })
            .expect("the edge")
    };
    (edge([-1.0, 1.0, 1.0], [1.0, 1.0, 1.0]), edge_b(scene, &edge))
}

fn edge_b(scene: &Scene, edge: &dyn Fn([f64; 3], [f64; 3]) -> epsvis::EdgeId) -> epsvis::EdgeId {
    let xs: Vec<f64> = scene
        .vertices()
        .iter()
        .filter(|p| p.z == 3.0 && p.y == 0.5)
        .map(|p| p.x)
        .collect();
    let (lo, hi) = (
        xs.iter().copied().fold(f64::INFINITY, f64::min),
        xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    edge([lo, 0.5, 3.0], [hi, 0.5, 3.0])
}

#[test]
fn the_two_top_edges_are_exactly_coplanar_with_the_light() {
    let scene = two_boxes([-2.0, 2.0]);
    let (a, b) = top_back_edges(&scene);
    let k = FilteredKernel::new();
    let ([p, q], [r, s]) = (scene.edge_points(a), scene.edge_points(b));
    let Light::Point(l) = POINT else { unreachable!() };
    let Light::Directional(d) = DIRECTIONAL else {
        unreachable!()
    };
    for x in [r, s] {
        assert_eq!(k.orient3d(l, p, q, x), Sign::Zero);
        assert_eq!(k.orient_dir(p, q, x, epsvis::Direction::Vector(d)), Sign::Zero);
    }
    // A light off the plane: not coplanar.
    assert_ne!(k.orient3d(l + DVec3::Y * 1e-3, p, q, r), Sign::Zero);
}

/// Each scene: B's edge covering A's shadow edge, or only part of it.
const B_SPANS: [[f64; 2]; 2] = [[-2.0, 2.0], [0.0, 2.0]];

#[test]
fn two_boxes_give_one_arc_per_piece_of_their_common_boundary() {
    for b_x in B_SPANS {
        for light in [POINT, DIRECTIONAL] {
            let scene = two_boxes(b_x);
            let (graph, per_edge, stats) = merged_and_per_edge(&scene, light);
            let (a, b) = top_back_edges(&scene);
            let what = format!("B over {b_x:?}, {light:?}");
            assert!(
                graph.silhouettes.contains(&a) && graph.silhouettes.contains(&b),
                "{what}"
            );
            assert_eq!(check_graph(&scene, &graph), [], "{what}");
            assert_eq!(overlapping_arcs(&scene, &graph), [], "{what}");
            assert!(stats.merged_groups >= 1, "{what}: {stats:?}");
            assert!(stats.arcs_after < stats.arcs_before, "{what}: {stats:?}");
            // The overlap is one arc enriched with both edges.
            assert_eq!(joint_arcs(&graph, a, b), 1, "{what}");
            assert!(covered_by(&scene, &per_edge, &graph), "{what}: a piece was lost");
            assert!(covered_by(&scene, &graph, &per_edge), "{what}: a piece was added");
            assert_eq!(
                check_graph(&scene, &common::shadow::run(&scene, light, scene.default_eps()).graph),
                []
            );
        }
    }
}

#[test]
fn the_t_junction_had_overlapping_arcs_and_has_none_merged() {
    let s = corpus_shadow_scenes(100)
        .into_iter()
        .find(|s| s.name == "shadow/t-junction")
        .expect("the corpus scene");
    let (graph, per_edge, stats) = merged_and_per_edge(&s.scene, s.light);
    // Per edge, the box's edges in the planes x = 0 and z = 0 (with the floor's
    // T-junction edges in x = 0) give several arcs over one piece of the floor, some
    // from swaths traversed in opposite directions (reversed ends, distinct keys).
    assert!(!overlapping_arcs(&s.scene, &per_edge).is_empty());
    assert_eq!(overlapping_arcs(&s.scene, &graph), []);
    // One group per plane: x = 0 on the floor edge e6, z = 0 on the floor face f0.
    assert_eq!(stats.merged_groups, 2, "{stats:?}");
    assert!(graph.arcs.len() < per_edge.arcs.len());
    assert!(stats.arcs_after < stats.arcs_before, "{stats:?}");
    assert!(covered_by(&s.scene, &per_edge, &graph), "a piece was lost");
    assert!(covered_by(&s.scene, &graph, &per_edge), "a piece was added");
    assert_eq!(check_graph(&s.scene, &graph), []);
}

#[test]
fn the_merge_is_the_same_on_one_and_two_threads() {
    let scene = two_boxes([0.0, 2.0]);
    for light in [POINT, DIRECTIONAL] {
        let json = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a thread pool");
            pool.install(|| to_json(&run(&scene, light, scene.default_eps()).graph).to_string())
        };
        assert_eq!(json(1), json(2));
    }
}

#[test]
fn no_corpus_scene_has_overlapping_arcs() {
    for s in corpus_shadow_scenes(3000) {
        let r = run(&s.scene, s.light, s.scene.default_eps());
        assert_eq!(overlapping_arcs(&s.scene, &r.graph), [], "{}", s.name);
    }
}
