//! The midline natives of definition 15 in soft casts (§5.2's degenerate swaths, §6.4):
//! the two boxes whose outlines, seen from a light edge, are within ε of each other
//! (the upper box offset by the feature size s from the lower one's outline, at
//! ε = s/10 of the diagonal, where ε is just below the offset). The lines from a light
//! edge grazing the upper box's side pass the lower box's top edge within ε, run
//! along its side face (seen edge-on within ε) and pass its bottom edge, `Block`
//! along them (both its faces turn away from the light). Cast with the swath's own
//! natives alone, such a midline is received by that bottom edge (on no light-facing
//! face), or, for the EsEE swath of that bottom edge and the upper box's vertical
//! edge, is invalid; the floor boundaries of the upper box's corners then end at EsVE
//! nodes with nothing going on. With the top edge, which both end nodes met, among
//! the natives, the bottom edge is joined to it and the midlines land on the floor.
//! The EsEE swaths of the upper box's vertical edge with the lower box's top and
//! bottom edges are kept although the edges are coplanar within ε: their lines pass
//! farther than ε apart ([`ee_swath`]). The graphs are then consistent.

mod common;

use epsvis::{
    CastMode, Element, FaceId, FilteredKernel, Generator, GridHits, SwathKind, cast_esl, check_soft_graph,
    coplanar_edges, ee_swath, soft_skeleton,
};

/// The side of the square light above each scene, in scene diagonals (as the soft ε
/// sweep).
const LIGHT_SIDE_DIAGONALS: f64 = 0.2;

/// ε as a fraction of the feature size s (then of the diagonal, s being a length): just
/// below the offset between the two outlines, as the sweep's step at the feature's scale.
const EPS_PER_FEATURE: f64 = 0.1;

#[test]
fn coincident_silhouettes_soft_midlines_land_on_the_floor() {
    let k = FilteredKernel::new();
    let floor = Element::Face(FaceId(0));
    for (name, s) in [
        ("coincident-silhouettes-1e-3", 1e-3),
        ("coincident-silhouettes-1e-4", 1e-4),
    ] {
        let scene = common::eps_features::feature_scenes()
            .into_iter()
            .find(|(n, _)| n == name)
            .expect("the generated scene")
            .1;
        let light = epsvis::square_light_above(&scene, LIGHT_SIDE_DIAGONALS).expect("a square light");
        let eps = EPS_PER_FEATURE * s * scene.diagonal();
        let hits = GridHits::new(&scene, &k, eps);
        let (g, _) = soft_skeleton(&k, &hits, &light, eps, &());
        let v = check_soft_graph(&scene, &g);
        assert!(v.is_empty(), "{name}: {v:?}");
        let c = light.centroid();
        let hidden = |e| {
            scene.edge_faces(e).iter().all(|&f| {
                let (p0, n) = epsvis::face_plane(&scene, f);
                n.dot(c - p0) < 0.0
            })
        };
        let (mut ev, mut ee, mut coplanar) = (0, 0, 0);
        for a in g.arcs.iter().filter(|a| a.receiver == floor) {
            let natives: Vec<Generator> = a
                .swath
                .iter()
                .copied()
                .filter(|g| !matches!(g, Generator::LightEdge(_)))
                .collect();
            let alone = cast_esl(&k, &scene, &hits, a.midline, &natives, eps, CastMode::Epsilon);
            let blocker = alone.blocker.map(|b| b.element);
            match a.kind {
                SwathKind::EsV if alone.valid && matches!(blocker, Some(Element::Edge(e)) if hidden(e)) => ev += 1,
                SwathKind::EsEE if !alone.valid => ee += 1,
                _ => {}
            }
            if let [Generator::LightEdge(j), Generator::Edge(x), Generator::Edge(y)] = a.swath[..] {
                let (es, e1, e2) = (light.edge(j as usize), scene.edge_points(x), scene.edge_points(y));
                if coplanar_edges(e1, e2, eps) {
                    assert!(ee_swath(es, e1, e2, eps), "{name}: an arc of a dropped swath");
                    coplanar += 1;
                }
            }
        }
        println!("{name}: EsV arcs on the floor by the rule {ev}, EsEE {ee}, EsEE of coplanar edges {coplanar}");
        assert!(
            ev >= 1,
            "{name}: no EsV arc lands on the floor only by the midline natives"
        );
        assert!(ee >= 1, "{name}: no EsEE arc is valid only by the midline natives");
        assert!(coplanar >= 1, "{name}: no EsEE arc of edges coplanar within eps");
    }
}
