//! The quadric part of the soft skeleton (§6.4) on thin crossing bars: EsEE swaths
//! sampled on their receivers, EsEEE nodes at their ends, and the inner traces refined
//! by the change of visible light (§6.5).

mod common;

use common::soft_scenes::{crossing_bars, print_kinds, skeleton, square_light, three_bars};
use epsvis::{Boundary, EslKind, FilteredKernel, Generator, GridHits, SwathKind, check_soft_graph, soft_readable};
use glam::DVec3;

#[test]
fn crossing_bars_give_quadric_swaths_sampled_on_their_receivers() {
    let scene = crossing_bars();
    let light = square_light(1.0, 3.0);
    let (g, stats) = skeleton(&scene, &light);
    println!("{stats:?}");
    print_kinds(&g);
    let violations = check_soft_graph(&scene, &g);
    assert!(violations.is_empty(), "{violations:?}\n{}", soft_readable(&g));
    let quadric: Vec<_> = g.arcs.iter().filter(|a| a.kind == SwathKind::EsEE).collect();
    assert!(!quadric.is_empty(), "no EsEE arc");
    // Each bar's shadow crosses the other's: some EsEE swath has an edge of each bar
    // (the upper bar's vertices are 0..8, the lower's 8..16).
    let bar = |e: epsvis::EdgeId| scene.edge_vertices(e)[0].0 / 8;
    assert!(quadric.iter().any(|a| match a.swath[..] {
        [_, Generator::Edge(x), Generator::Edge(y)] => bar(x) != bar(y),
        _ => false,
    }));
    for a in quadric {
        let [Generator::LightEdge(j), Generator::Edge(x), Generator::Edge(y)] = a.swath[..] else {
            panic!("{a:?}")
        };
        // A quadric: the light edge and the two scene edges pairwise skew.
        let eps = scene.default_eps();
        assert!(!epsvis::is_planar(
            light.edge(j as usize),
            scene.edge_points(x),
            scene.edge_points(y),
            eps
        ));
        // Its end nodes lie on the swath: on the light edge or at one of its vertices.
        for n in a.ends {
            let gens = &g.nodes[n].generators;
            let on = [
                Generator::LightEdge(j),
                Generator::LightVertex(j),
                Generator::LightVertex((j + 1) % 4),
            ];
            assert!(gens.iter().any(|x| on.contains(x)), "{gens:?}");
        }
        if let epsvis::Element::Face(f) = a.receiver
            && a.span[1] > a.span[0]
        {
            assert!(a.samples.len() >= 2, "{a:?}");
            let (p0, n) = epsvis::face_plane(&scene, f);
            let n = n.normalize();
            for p in &a.samples {
                assert!((*p - p0).dot(n).abs() <= 1e-9 * scene.diagonal(), "{p} off f{}", f.0);
            }
        }
    }
}

#[test]
fn three_crossing_bars_give_eseee_nodes_on_quadric_arcs() {
    let scene = three_bars();
    let light = square_light(1.0, 3.0);
    let (g, stats) = skeleton(&scene, &light);
    println!("{stats:?}");
    print_kinds(&g);
    let violations = check_soft_graph(&scene, &g);
    assert!(violations.is_empty(), "{violations:?}");
    let k = FilteredKernel::new();
    let eps = scene.default_eps();
    let bar = |e: epsvis::EdgeId| scene.edge_vertices(e)[0].0 / 8;
    let mut three_bars = 0;
    for (i, n) in g.nodes.iter().enumerate().filter(|(_, n)| n.kind == EslKind::EsEEE) {
        let [
            Generator::LightEdge(j),
            Generator::Edge(a),
            Generator::Edge(b),
            Generator::Edge(c),
        ] = n.generators[..]
        else {
            panic!("{n:?}")
        };
        let [p, q] = light.edge(j as usize);
        assert!(epsvis::Kernel::edge_hit(&k, p, q, n.line, eps), "{n:?}");
        for e in [a, b, c] {
            let [x, y] = scene.edge_points(e);
            assert!(epsvis::Kernel::edge_hit(&k, x, y, n.line, eps), "{n:?}");
        }
        three_bars += usize::from(bar(a) != bar(b) && bar(b) != bar(c) && bar(a) != bar(c));
        assert!(g.arcs.iter().any(|x| x.ends.contains(&i)), "n{i} ends no arc");
    }
    assert!(three_bars > 0, "no EsEEE through the three bars");
}

/// The inner EsEE arcs of the crossing bars (inside the penumbra, where the visible
/// fraction changes along them) are sampled until the fraction changes by at most
/// [`QUADRIC_FRACTION_STEP`] between consecutive points (§6.5), or to the point cap;
/// the chord-refined points are kept.
#[test]
fn inner_quadric_traces_follow_the_visible_light() {
    use epsvis::{
        ESEE_MAX_TRACE_POINTS, IMesh, LightHits, LightSamples, QUADRIC_FRACTION_STEP, VERTEX_SAMPLES_PER_SIDE,
        soft_shadows, visible_fraction,
    };
    let scene = crossing_bars();
    let light = square_light(1.0, 3.0);
    let (k, eps) = (FilteredKernel::new(), scene.default_eps());
    let hits = GridHits::new(&scene, &k, eps);
    let contacts = IMesh::build(&scene, eps).segments_by_face();
    let run = soft_shadows(&k, &hits, &light, eps, &contacts, VERTEX_SAMPLES_PER_SIDE, &()).expect("a light");
    let (plain, _) = skeleton(&scene, &light);
    let samples = LightSamples::new(light.vertices(), VERTEX_SAMPLES_PER_SIDE).expect("a light");
    let lhits = LightHits::new(&hits, run.graph.support.clone());
    let inner: Vec<&epsvis::SoftArc> = run
        .graph
        .arcs
        .iter()
        .filter(|a| a.kind == SwathKind::EsEE && a.boundary == Some(Boundary::Inner))
        .collect();
    assert!(!inner.is_empty(), "no inner EsEE arc");
    println!(
        "{} inner EsEE arcs, {} trace points added",
        inner.len(),
        run.trace_points_added
    );
    assert!(run.trace_points_added > 0, "nothing to refine on the crossing bars");
    for a in inner {
        let epsvis::Element::Face(f) = a.receiver else { continue };
        let fraction = |p: DVec3| visible_fraction(&k, &scene, &lhits, &samples, f, p, eps);
        let capped = a.samples.len() >= ESEE_MAX_TRACE_POINTS;
        for w in a.samples.windows(2) {
            let change = (fraction(w[1]) - fraction(w[0])).abs();
            assert!(capped || change <= QUADRIC_FRACTION_STEP, "{change} on {a:?}");
        }
        let before = plain
            .arcs
            .iter()
            .find(|b| b.swath == a.swath && b.span == a.span)
            .expect("same arc");
        assert!(before.samples.iter().all(|p| a.samples.contains(p)), "{a:?}");
    }
}
