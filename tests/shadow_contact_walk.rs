//! A box whose face lies in the plane of another box's top face, in contact along the
//! top edge of a side face (§6.5 "swath-face intersections", the `box_contact` campaign
//! family): the swath of its edge runs on the top face (a contact), crosses the shared
//! edge and lands on the side face below. The piece on the side face must start at the
//! shared edge, not ε past it on the top face's plane (which, at the grazing angle of
//! the side face, is far more than ε down the side face): otherwise the shadow region
//! on the side face is not closed, leaks, and is shaded as its neighbour.
//!
//! The three scenes are the minimized campaign cases, with literal coordinates; each
//! sample's expected shade is the oracle's exact ε-casting of its segment to the light.

use epsvis::{
    EdgeId, Element, FaceId, FilteredKernel, GridHits, IMesh, Light, Scene, Shade, ShadowRun, arc_pieces, sharp_shadows,
};
use glam::DVec3;

/// One case: vertices, triangles, light, ε, the sample (face, point) and its shade.
struct Case {
    points: [[f64; 3]; 7],
    faces: [[u32; 3]; 3],
    light: [f64; 3],
    eps: f64,
    sample: (u32, [f64; 3]),
    shade: Shade,
}

fn run(c: &Case) -> (Scene, ShadowRun) {
    let vertices = c.points.iter().map(|&p| DVec3::from(p)).collect();
    let scene = Scene::from_faces(vertices, c.faces.iter().map(|f| f.to_vec()).collect()).expect("a valid scene");
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, c.eps);
    let contacts = IMesh::build(&scene, c.eps).segments_by_face();
    let run = sharp_shadows(&k, &hits, Light::Point(DVec3::from(c.light)), c.eps, &contacts, &());
    (scene, run)
}

fn check(c: &Case) -> (Scene, ShadowRun) {
    let (scene, run) = run(c);
    assert_eq!(run.leaking_regions, 0, "no region leaks");
    let (f, p) = c.sample;
    assert_eq!(run.shade_at(FaceId(f), DVec3::from(p)), Some(c.shade));
    (scene, run)
}

/// Side face f0 in the plane x = 32, top face f1 at z = 0 sharing its top edge, and
/// the other box's bottom face f2 at z = 0 reaching over that edge.
const SIMPLE: Case = Case {
    points: [
        [32.0, 128.0, -128.0],
        [32.0, 128.0, 0.0],
        [32.0, -32.0, 0.0],
        [-128.0, -32.0, 0.0],
        [-32.0, -128.0, 0.0],
        [-32.0, 32.0, 0.0],
        [128.0, 32.0, 0.0],
    ],
    faces: [[0, 1, 2], [2, 1, 3], [4, 5, 6]],
    light: [64.0, 128.0, 1024.0],
    eps: 0.0703125,
    sample: (0, [32.0, 16.0, -19.200000000000003]),
    shade: Shade::Umbra,
};

#[test]
fn the_side_face_below_a_contact_edge_is_in_shadow() {
    check(&SIMPLE);
}

/// How far from the shared edge the piece on the side face may start: the rounding of
/// the swath line crossed with the side face's plane, a few hundred ulps of the
/// coordinates (128, ulp 2.8e-14). The misplacement guarded against is ε = 0.07 down
/// the side face, nine orders of magnitude more.
const ROUNDING: f64 = 1e-11;

#[test]
fn the_piece_on_the_side_face_starts_at_the_shared_edge() {
    let (scene, run) = check(&SIMPLE);
    // The far edge of f2 (y = 32): on f1 from x = -32 to the shared edge e2 (x = 32,
    // z = 0), then down the side face f0. The two parts meet at the crossing node of e7
    // with the receiver edge e2 (the other box's edge crosses it exactly).
    let arcs: Vec<_> = run.graph.arcs.iter().filter(|a| a.edge == EdgeId(7)).collect();
    let receivers: Vec<_> = arcs.iter().map(|a| a.receiver).collect();
    assert_eq!(receivers, [Element::Face(FaceId(1)), Element::Face(FaceId(0))]);
    let shared = arcs[0].ends[1];
    assert_eq!(arcs[1].ends[0], shared, "the two parts meet at one node");
    let node = &run.graph.nodes[shared];
    assert!(node.crossing, "{node:?}");
    assert_eq!(node.blocker, Some(Element::Edge(EdgeId(2))));
    let pieces = arc_pieces(&scene, &run.graph, arcs[1]);
    let faces: Vec<FaceId> = pieces.iter().map(|p| p.face).collect();
    assert_eq!(faces, [FaceId(0)]);
    let start = pieces[0].points[0];
    assert_eq!(start.x, 32.0, "on the side face's plane");
    assert!(
        (start - DVec3::new(32.0, 32.0, 0.0)).length() <= ROUNDING,
        "the piece on the side face starts at the shared edge: {start}"
    );
}

#[test]
fn far_from_the_origin_the_side_face_is_in_shadow() {
    check(&Case {
        points: [
            [-10778.998901367188, 11004.003295898438, -10834.00439453125],
            [-10778.998901367188, 11004.003295898438, -10834.0],
            [-10778.998901367188, 11003.998901367188, -10834.0],
            [-10779.003295898438, 11004.003295898438, -10834.0],
            [-10779.001098632813, 11004.001098632813, -10834.0],
            [-10778.996704101563, 11004.001098632813, -10834.0],
            [-10778.996704101563, 11003.996704101563, -10834.0],
        ],
        faces: [[0, 1, 2], [2, 1, 3], [4, 5, 6]],
        light: [-10778.998332977295, 11004.003715515137, -10833.974376678467],
        eps: 4.76837158203125e-7,
        sample: (0, [-10778.998901367188, 11004.000219726562, -10834.000659179686]),
        shade: Shade::Umbra,
    });
}

#[test]
fn the_top_face_beside_the_contact_stays_lit() {
    check(&Case {
        points: [
            [10112.0205078125, 8791.033203125, -9577.0],
            [10111.958984375, 8790.9716796875, -9577.0],
            [10111.958984375, 8791.033203125, -9577.0],
            [10112.041015625, 8791.0283203125, -9577.0],
            [10112.041015625, 8791.0283203125, -9577.0615234375],
            [10111.9794921875, 8791.0283203125, -9577.0],
            [10112.041015625, 8790.966796875, -9577.0],
        ],
        faces: [[0, 1, 2], [3, 4, 5], [3, 5, 6]],
        light: [10112.021484375, 8791.046875, -9576.6767578125],
        eps: 8.195638656616211e-8,
        sample: (1, [10112.021789550781, 8791.0283203125, -9577.019226074219]),
        shade: Shade::Lit,
    });
}
