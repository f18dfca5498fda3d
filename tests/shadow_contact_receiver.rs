//! Receivers in contact (§6.2, §6.5): in the corpus scene `shadow/two-boxes` at ε = 1e-2
//! of the diagonal (0.116), the shadow line of the floating box's top edge runs on the
//! floor 0.014 from the standing box's front face. Over the standing box's width the
//! fat lines graze that face and are blocked by its bottom edge, which lies on the floor
//! and whose own faces (the box's bottom and front) both turn away from the light. The
//! boundary is then drawn on the floor, the face that edge lies on, so that the floor's
//! boundary runs on across the box's front; without it the two arcs beside it end open
//! on the floor and a region of the floor leaks.

mod common;

use common::shadow::corpus_shadow_scenes;
use epsvis::{
    Element, FaceId, FilteredKernel, GridHits, IMesh, ShadowRun, Violation, arc_pieces, check_graph, faces_away,
    sharp_shadows, skeleton,
};

const EPS_FRACTION: f64 = 1e-2;

fn two_boxes() -> common::shadow::ShadowScene {
    corpus_shadow_scenes(200)
        .into_iter()
        .find(|s| s.name == "shadow/two-boxes")
        .expect("the corpus holds shadow/two-boxes")
}

/// The floor face under the standing box's front edge.
const FLOOR: FaceId = FaceId(1);

#[test]
fn an_edge_receiver_turned_away_is_drawn_on_the_face_it_lies_on() {
    let s = two_boxes();
    let k = FilteredKernel::new();
    let eps = EPS_FRACTION * s.scene.diagonal();
    let hits = GridHits::new(&s.scene, &k, eps);
    let (mut g, _) = skeleton(&k, &hits, s.light, eps, &());
    let in_contact: Vec<usize> = (0..g.arcs.len())
        .filter(|&i| !g.arcs[i].contact_faces.is_empty())
        .collect();
    assert!(!in_contact.is_empty(), "some arc is received by an element turned away");
    for &i in &in_contact {
        let a = &g.arcs[i];
        let Element::Edge(e) = a.receiver else {
            panic!(
                "arc {i}: a contact receiver here is the box's bottom edge, not {:?}",
                a.receiver
            )
        };
        assert!(
            s.scene
                .edge_faces(e)
                .iter()
                .all(|&f| faces_away(&s.scene, f, s.light, eps)),
            "arc {i}: the receiver's own faces turn away"
        );
        assert_eq!(a.contact_faces, vec![FLOOR], "arc {i}: the edge lies on the floor");
        let pieces = arc_pieces(&s.scene, &g, a);
        assert!(
            !pieces.is_empty() && pieces.iter().all(|p| p.face == FLOOR),
            "arc {i}: {pieces:?}"
        );
    }
    assert_eq!(check_graph(&s.scene, &g), Vec::<Violation>::new());
    // Without the contact faces the arcs are nowhere on the floor: the floor's
    // boundaries beside them end open there.
    for &i in &in_contact {
        g.arcs[i].contact_faces.clear();
    }
    let open: Vec<Violation> = check_graph(&s.scene, &g)
        .into_iter()
        .filter(|v| matches!(v, Violation::OpenEnd { face, .. } if *face == FLOOR))
        .collect();
    assert_eq!(open.len(), 2, "{open:?}");
}

#[test]
fn the_floor_no_longer_leaks() {
    let s = two_boxes();
    let k = FilteredKernel::new();
    let eps = EPS_FRACTION * s.scene.diagonal();
    let hits = GridHits::new(&s.scene, &k, eps);
    let contacts = IMesh::build(&s.scene, eps).segments_by_face();
    let run: ShadowRun = sharp_shadows(&k, &hits, s.light, eps, &contacts, &());
    assert_eq!(run.leaking_regions, 0);
    assert_eq!(check_graph(&s.scene, &run.graph), Vec::<Violation>::new());
}
