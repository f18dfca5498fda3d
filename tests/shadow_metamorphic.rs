//! Metamorphic checks of sharp shadows (design.md "Metamorphic"): exact symmetries of
//! the scene and the light (axis permutations, sign flips, power-of-two scalings with ε
//! scaled; a reflection also reverses every face's vertex order) give isomorphic
//! graphs: the same nodes and arcs by generator ids. The root index of a two-line
//! generator set is left out of the comparison (a symmetry may swap the two lines).

mod common;

use common::shadow::{corpus_shadow_scenes, run};
use epsvis::{
    BruteHits, Candidate, EdgeId, Element, EslKind, FilteredKernel, Generator, Light, Line, Outcome, Scene, Stabbing,
    VertexId, arc_ids, cast_candidate, cast_joined, dee, edge_parameter, map_light_exact, map_scene_exact,
    metamorphic_symmetries, node_ids, oracle_line, oracle_mesh, vee,
};
use epsvis_oracle as oracle;
use glam::DVec3;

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

/// A campaign case (`epsvis campaign --cases 100 --seed 18`, case 75, family
/// `scene/t_junction_eps`, minimized): vertex 3 lies on edge 0 (`v0 v1`) up to the
/// rounding of its coordinates, a T-junction of faces 1 and 2 against face 0.
const T_POINTS: [[f64; 3]; 5] = [
    [-75.0, -52.5, 11.25],
    [75.0, 52.5, -11.25],
    [-9.75, 14.625, 3.25],
    [-16.406431317329407, -11.48410302400589, 2.4609979391098022],
    [9.75, -14.625, -3.25],
];
const T_FACES: [[u32; 3]; 3] = [[0, 2, 1], [1, 4, 3], [3, 4, 0]];
const T_LIGHT: [f64; 3] = [23.981829058685243, 53.49792636168246, 368.9512162874653];
const T_EPS: f64 = 0.000335693359375;

fn t_scene() -> Scene {
    let faces = T_FACES.iter().map(|f| f.to_vec()).collect();
    Scene::from_faces(T_POINTS.iter().map(|&p| DVec3::from(p)).collect(), faces).expect("a valid scene")
}

/// The one line of a stabbing, if any.
fn one_line(s: Stabbing) -> Option<Line> {
    match s {
        Stabbing::Lines(l) if l.len() == 1 => Some(l[0]),
        _ => None,
    }
}

/// The SEE line of edge 0 and edge 7 (`v3 v4`, ending on edge 0) and a DEE line of
/// the same edges are, under every symmetry of the metamorphic checks, the exact images
/// of the lines computed in the original frame: their constructions sum in an order
/// that does not depend on the axes. Summed in axis order, the permutation (z, x, y)
/// rounded the SEE line's second point 2 ulps away from the image of the original.
#[test]
fn see_and_dee_lines_are_the_exact_images_under_every_symmetry() {
    let k = FilteredKernel::new();
    let p = |i: usize| DVec3::from(T_POINTS[i]);
    let (e0, e7) = ([p(0), p(1)], [p(3), p(4)]);
    let (light, dir) = (DVec3::from(T_LIGHT), DVec3::new(0.375, 1.0, 8.0));
    let see = one_line(vee(&k, light, e0, e7, T_EPS)).expect("one SEE line");
    let dee_line = one_line(dee(&k, dir, e0, e7, T_EPS)).expect("one DEE line");
    for sym in metamorphic_symmetries() {
        let m = |q: DVec3| DVec3::from(sym.apply_exact(q.to_array()).expect("the symmetry is exact"));
        let eps = sym.scale_eps(T_EPS);
        let (f0, f7) = (e0.map(m), e7.map(m));
        let image = one_line(vee(&k, m(light), f0, f7, eps)).expect("one SEE line");
        assert_eq!(image, Line::new(m(see.origin), m(see.through)), "SEE under {sym:?}");
        // A direction maps by the linear part: no translation among these symmetries.
        let image = one_line(dee(&k, m(dir), f0, f7, eps)).expect("one DEE line");
        assert_eq!(
            image,
            Line::new(m(dee_line.origin), m(dee_line.through)),
            "DEE under {sym:?}"
        );
    }
}

/// The SEE candidate of edges 0 and 7 rounded either way: the BlockerFan's exact signs
/// decide differently for the two f64 lines 2 ulps apart (in the first, edge 0 closes
/// the fan with the multiface of faces 1 and 2; in the second, the fan stays open and
/// edge 7 blocks, a crossing), every distance of the scene to either line being far
/// from ε (vertex 3 at 1.48 ε, edge 5 at 0.956 ε): an exact decision, not one within
/// η·ε of ε, as the oracle's exact cast confirms. The skeleton of every symmetric
/// frame then has the same nodes, the five SV nodes, because the line is the image of
/// one line in every frame.
#[test]
fn a_t_junction_see_line_is_decided_alike_in_every_frame() {
    let (scene, k) = (t_scene(), FilteredKernel::new());
    let (light, mesh) = (DVec3::from(T_LIGHT), oracle_mesh(&scene));
    let brute = BruteHits {
        scene: &scene,
        kernel: &k,
    };
    let generators = vec![Generator::Edge(EdgeId(0)), Generator::Edge(EdgeId(7))];
    let natives = [oracle::Gen::Edge(0, 1), oracle::Gen::Edge(3, 4)];
    for (x, blocker) in [(-16.927660328469905, EdgeId(0)), (-16.927660328469912, EdgeId(7))] {
        let line = Line::new(light, DVec3::new(x, -12.323577775308777, -2.2733046888932904));
        let c = Candidate {
            kind: EslKind::SEE,
            generators: generators.clone(),
            root: 0,
            line,
        };
        let exact = oracle::cast_joined(&mesh, oracle_line(line), &natives, T_EPS).expect("an exact cast");
        let exact_blocker = exact.blocker.map(|b| b.element);
        let (a, b) = scene.edge_vertices(blocker).map(|v| v.0).into();
        assert_eq!(exact_blocker, Some(oracle::Elem::Edge(a, b)), "x = {x}");
        let outcome = cast_candidate(&k, &scene, &brute, &c, T_EPS);
        match (blocker, outcome) {
            (EdgeId(0), Outcome::Invalid) => {}
            (EdgeId(7), Outcome::Crossing(cast)) => {
                assert_eq!(cast.blocker.map(|b| b.element), Some(Element::Edge(EdgeId(7))));
            }
            (_, o) => panic!("x = {x}: {o:?}"),
        }
    }
    let base = run(&scene, Light::Point(light), T_EPS).graph;
    let want: Vec<_> = (0..5).map(|v| vec![Generator::Vertex(VertexId(v))]).collect();
    let got: Vec<_> = node_ids(&base).into_iter().map(|n| n.1).collect();
    assert_eq!(got, want);
    assert_alike_in_every_frame(&scene, light, T_EPS, &base);
}

/// A campaign case (`epsvis campaign --cases 100 --seed 24`, case 74, family
/// `scene_line/t_junction/graze_endpoint`, minimized): vertex 3 lies within rounding of
/// edge 0 (`v0 v1`), a T-junction of faces 1 and 2 against face 0.
const G_POINTS: [[f64; 3]; 5] = [
    [0.04943751357495785, 0.05297947861254215, -0.018068091478198767],
    [-0.04943943955004215, -0.09204005263745785, -0.04443527897819877],
    [0.014159193262457848, -0.03369044326245785, -0.006471411790698767],
    [-0.010813741013407707, -0.03539368696510792, -0.034132291097193956],
    [-0.03491307236254215, 0.005494127050042152, -0.03796555241569877],
];
const G_FACES: [[u32; 3]; 3] = [[0, 1, 2], [1, 3, 4], [3, 0, 4]];
const G_LIGHT: [f64; 3] = [0.19006443955004215, -0.025147447362542152, -0.14306472102180123];
const G_EPS: f64 = 4.291534423828125e-6;
/// The SEE node of edges 0 and 7 (`v3 v4`) along edge 0, the other end of the sub-swath
/// ending at the SV node of vertex 3.
const G_SEE_PARAMETER: f64 = 0.6093490535294753;

/// [`edge_parameter`] with its dot products summed in axis order, as it was.
fn edge_parameter_axis_order(line: Line, a: DVec3, b: DVec3) -> f64 {
    let (d, w) = (line.dir(), b - a);
    let n = d.cross(w);
    ((a - line.origin).cross(d).dot(n) / n.length_squared()).clamp(0.0, 1.0)
}

/// The sub-swath of edge 0 between the SEE node of edges 0 and 7 and the SV node of
/// vertex 3 has its midline at the mean of the two nodes' parameters along edge 0.
/// Summed in axis order, vertex 3's parameter rounded 1 ulp lower under the permutation
/// (z, x, y), and the two midlines 1 ulp apart decide differently: exact decisions (the
/// oracle's exact casts agree with the engine's for both lines; vertex 3, the nearest
/// vertex, is at 1.0995 ε), the first closed by edge 0's fan with faces 1 and 2, the
/// second valid with edge 7 the receiver, one arc more in that frame. Summed in canonical
/// order, the parameter and so the midline are the images of the original frame's in
/// every symmetric frame, and every frame's skeleton has the same nodes and arcs.
#[test]
fn a_sub_swath_midline_is_placed_alike_in_every_frame() {
    let faces = G_FACES.iter().map(|f| f.to_vec()).collect();
    let scene = Scene::from_faces(G_POINTS.iter().map(|&p| DVec3::from(p)).collect(), faces).expect("a valid scene");
    let (k, light, mesh) = (FilteredKernel::new(), DVec3::from(G_LIGHT), oracle_mesh(&scene));
    let [a, b] = scene.edge_points(EdgeId(0));
    let v3 = DVec3::from(G_POINTS[3]);
    let s3 = edge_parameter(Line::new(light, v3), a, b);
    let mut axis_order = Vec::new();
    for sym in metamorphic_symmetries() {
        let m = |q: DVec3| DVec3::from(sym.apply_exact(q.to_array()).expect("the symmetry is exact"));
        let (line, fa, fb) = (Line::new(m(light), m(v3)), m(a), m(b));
        assert_eq!(edge_parameter(line, fa, fb), s3, "under {sym:?}");
        axis_order.push(edge_parameter_axis_order(line, fa, fb));
    }
    assert!(axis_order.iter().any(|&s| s != s3), "{s3} {axis_order:?}");
    let brute = BruteHits {
        scene: &scene,
        kernel: &k,
    };
    let mut valid = Vec::new();
    for s in [s3, s3.next_down()] {
        let line = Line::new(light, a + (b - a) * (0.5 * (G_SEE_PARAMETER + s)));
        let cast = cast_joined(&k, &scene, &brute, line, &[Generator::Edge(EdgeId(0))], G_EPS);
        let exact = oracle::cast_joined(&mesh, oracle_line(line), &[oracle::Gen::Edge(0, 1)], G_EPS).expect("exact");
        assert_eq!(cast.valid, exact.valid, "s = {s}");
        valid.push(cast.valid);
    }
    assert_eq!(valid, [false, true], "the two midlines decide differently");
    let base = run(&scene, Light::Point(light), G_EPS).graph;
    // The midline every frame now shares is the first, invalid: no such sub-swath.
    let sub_swath = |x: &epsvis::Arc| x.edge == EdgeId(0) && x.span == [G_SEE_PARAMETER, s3];
    assert!(!base.arcs.iter().any(sub_swath), "{:?}", base.arcs);
    assert_alike_in_every_frame(&scene, light, G_EPS, &base);
}

/// Asserts that the graph of `scene` lit by the point `light` at `eps` has the nodes and
/// arcs of `base` (by generator ids) under every exact symmetry.
fn assert_alike_in_every_frame(scene: &Scene, light: DVec3, eps: f64, base: &epsvis::Graph) {
    for sym in metamorphic_symmetries() {
        let s = map_scene_exact(&sym, scene).expect("exact");
        let l = map_light_exact(&sym, Light::Point(light)).expect("exact");
        let g = run(&s, l, sym.scale_eps(eps)).graph;
        assert_eq!(node_ids(&g), node_ids(base), "under {sym:?}");
        assert_eq!(arc_ids(&g), arc_ids(base), "under {sym:?}");
    }
}
