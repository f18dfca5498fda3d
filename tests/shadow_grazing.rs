//! Receivers met at a grazing angle (§6.5): the campaign case
//! `corpus/found/campaign-truth-scene-92da754103330931.obj` (seed 17), where a face
//! turned away, folded at the vertex it shares with its neighbour f0, shadows most of
//! f0 while the light is only 8 ε from f0's plane. The swath lines of the folded face's
//! edges cross f0 deep inside it but within ε of its border along the line, so nothing
//! blocks them; f0 is still where their boundary lies, and is their arcs' receiver.

mod common;

use epsvis::{
    Element, FaceId, FilteredKernel, GridHits, Light, LoadOptions, Scene, cast_swath_midline, check_graph, skeleton,
};
use glam::DVec3;

#[test]
fn a_face_crossed_at_a_grazing_angle_receives_the_escaping_swaths() {
    let path = common::corpus_dir().join("found/campaign-truth-scene-92da754103330931.obj");
    let (scene, _) = Scene::load_obj(&path, &LoadOptions::default()).expect("the corpus case loads");
    let (k, eps) = (FilteredKernel::new(), 6.67572021484375e-6);
    let light = Light::Point(DVec3::new(
        0.0005261898040771484,
        0.0011739730834960938,
        0.00809478759765625,
    ));
    let hits = GridHits::new(&scene, &k, eps);
    let (g, _) = skeleton(&k, &hits, light, eps, &());
    assert!(!g.arcs.is_empty(), "the folded face's shadow has a boundary on f0");
    for a in &g.arcs {
        assert_eq!(a.receiver, Element::Face(FaceId(0)));
        let cast = cast_swath_midline(&k, &scene, &hits, a.midline, a.edge, eps);
        assert!(
            cast.valid && cast.blocker.is_none(),
            "nothing blocks the midline: {cast:?}"
        );
    }
    assert_eq!(check_graph(&scene, &g), Vec::new());
}
