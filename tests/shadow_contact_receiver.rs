//! Receivers in contact (§6.2, §6.5): in the Cornell box at ε = 1e-2 of the diagonal
//! (9.6 mm), the shadow of the short block's top edge e20 runs on the floor along the
//! block's bottom edge e27, which lies on the floor. The lines of its swath graze the
//! block's side face within ε and are blocked by e27, whose only face (the block has no
//! bottom) turns away from the light. The boundary is drawn on the floor, the face e27
//! lies on; without that rule the arc has no piece anywhere and is missing from the
//! subdivided mesh.

mod common;

use common::shadow::corpus_shadow_scenes;
use epsvis::{Element, FaceId, FilteredKernel, GridHits, Violation, arc_pieces, check_graph, faces_away, skeleton};

const EPS_FRACTION: f64 = 1e-2;

/// The floor.
const FLOOR: FaceId = FaceId(1);

#[test]
fn an_edge_receiver_turned_away_is_drawn_on_the_face_it_lies_on() {
    let s = corpus_shadow_scenes(200)
        .into_iter()
        .find(|s| s.name == "real/cornell-box")
        .expect("the corpus holds the Cornell box");
    let k = FilteredKernel::new();
    let eps = EPS_FRACTION * s.scene.diagonal();
    let hits = GridHits::new(&s.scene, &k, eps);
    let (mut g, _) = skeleton(&k, &hits, s.light, eps, &());
    let in_contact: Vec<usize> = (0..g.arcs.len())
        .filter(|&i| !g.arcs[i].contact_faces.is_empty())
        .collect();
    assert_eq!(in_contact.len(), 1, "one arc is received by an element turned away");
    let i = in_contact[0];
    let a = &g.arcs[i];
    let Element::Edge(e) = a.receiver else {
        panic!("the contact receiver is the block's bottom edge, not {:?}", a.receiver)
    };
    assert!(
        s.scene
            .edge_faces(e)
            .iter()
            .all(|&f| faces_away(&s.scene, f, s.light, eps))
    );
    assert_eq!(a.contact_faces, vec![FLOOR], "the edge lies on the floor");
    let pieces = arc_pieces(&s.scene, &g, a);
    assert!(
        !pieces.is_empty() && pieces.iter().all(|p| p.face == FLOOR),
        "{pieces:?}"
    );
    assert_eq!(check_graph(&s.scene, &g), Vec::<Violation>::new());
    // Without its contact faces the arc lies on no face.
    g.arcs[i].contact_faces.clear();
    assert_eq!(arc_pieces(&s.scene, &g, &g.arcs[i]), Vec::new());
}
