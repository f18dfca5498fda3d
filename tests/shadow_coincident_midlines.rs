//! The midline natives of definition 15 (§5.2's degenerate swaths): two boxes whose
//! silhouettes, seen from the light, are 1e-3 or 1e-4 apart, at ε = 1e-2 of the
//! diagonal. The swath of the upper box's edge beside the lower box's silhouette passes
//! within ε of that silhouette and of the `Block` edge under it, whose faces both face
//! away from the light. Cast with the swath's edge alone as native, the sub-swath's
//! midline is received by that edge (on no light-facing face) and the floor boundary of
//! the upper box's front edge ends at its corner with nothing going on; with the
//! silhouette both end nodes met among its natives, the `Block` edge is joined to a
//! native (through the side face between them, seen edge-on within ε) and the midline
//! lands on the floor, as the lower silhouette's own lines do. The graph is then
//! consistent.

mod common;

use epsvis::{
    Element, FaceId, FilteredKernel, GridHits, Light, cast_swath_midline, check_graph, faces_away, midline_natives,
    skeleton,
};
use glam::DVec3;

#[test]
fn coincident_silhouettes_midlines_land_on_the_floor() {
    let k = FilteredKernel::new();
    let light = Light::Point(DVec3::new(0.3, 5.0, 0.2));
    let mut decided = 0;
    for (name, scene) in common::eps_features::feature_scenes() {
        if !name.starts_with("coincident-silhouettes") {
            continue;
        }
        let eps = 1e-2 * scene.diagonal();
        let hits = GridHits::new(&scene, &k, eps);
        let (g, _) = skeleton(&k, &hits, light, eps, &());
        let v = check_graph(&scene, &g);
        assert!(v.is_empty(), "{name}: {v:?}");
        for a in &g.arcs {
            let natives = midline_natives(&k, &scene, light, a.edge, a.ends.map(|i| &g.nodes[i]));
            let alone = cast_swath_midline(&k, &scene, &hits, a.midline, a.edge, eps);
            let hidden_edge = match alone.blocker.map(|b| b.element) {
                Some(Element::Edge(e)) => scene.edge_faces(e).iter().all(|&f| faces_away(&scene, f, light, eps)),
                _ => false,
            };
            if natives.len() > 1 && hidden_edge {
                assert_eq!(a.receiver, Element::Face(FaceId(0)), "{name}: arc of e{}", a.edge.0);
                decided += 1;
            }
        }
    }
    assert!(decided >= 2, "the midline natives decided {decided} midlines");
}
