//! A point light on a face (§6.4: faces that contain the light within ε do not occlude
//! it): the Cornell box lit by a point at the centre of its lamp, in the ceiling's
//! plane. Every ray from that point starts on the ceiling and the lamp; unless they are
//! left out, they block every ray and the whole room is in shadow. With the rule the
//! floor is lit around the blocks' shadows, and the mesh's shades agree with the
//! oracle's exact ε-casting that skips the same faces (decided exactly), while the
//! oracle's plain casting blocks every judged point.

mod common;

use common::shadow::{corpus_shadow_scenes, run};
use epsvis::{Light, Shade, faces_away};
use epsvis_oracle as oracle;
use glam::DVec3;

/// The centre of the published Cornell box's lamp, in the ceiling's plane (y = 548.8).
const LAMP_CENTRE: [f64; 3] = [278.0, 548.8, 279.5];

/// Barycentric sample points of each fan triangle (interior, away from the edges).
const SAMPLES: [[f64; 2]; 6] = [[0.2, 0.2], [0.6, 0.2], [0.2, 0.6], [0.4, 0.4], [0.1, 0.45], [0.45, 0.1]];

#[test]
fn a_point_light_in_the_ceiling_lights_the_room() {
    let s = corpus_shadow_scenes(200)
        .into_iter()
        .find(|s| s.name == "real/cornell-box")
        .expect("the corpus holds the Cornell box");
    let (scene, eps) = (&s.scene, s.scene.default_eps());
    let light = Light::Point(DVec3::from_array(LAMP_CENTRE));
    let support = light.support_faces(scene, eps);
    let mesh = common::mesh_of(scene);
    let exact = oracle::light_support_faces(&mesh, LAMP_CENTRE, eps).expect("finite scene");
    assert_eq!(support.iter().map(|f| f.0).collect::<Vec<_>>(), exact);
    assert_eq!(support.len(), 2, "the ceiling and the lamp");

    let r = run(scene, light, eps);
    assert!(
        r.graph.arcs.len() > 4,
        "the blocks cast shadow boundaries: {} arcs",
        r.graph.arcs.len()
    );
    let (mut judged, mut lit, mut plain_blocked, mut mismatches) = (0, 0, 0, Vec::new());
    for f in scene.face_ids() {
        if faces_away(scene, f, light, eps) {
            continue;
        }
        let pts: Vec<DVec3> = scene.face_points(f).collect();
        for i in 1..pts.len() - 1 {
            for [u, w] in SAMPLES {
                let p = pts[0] + (pts[i] - pts[0]) * u + (pts[i + 1] - pts[0]) * w;
                if common::shadow::near_feature(scene, light.ray_to(scene, p).origin, p, eps) {
                    continue;
                }
                judged += 1;
                let from = LAMP_CENTRE;
                let blocked = oracle::segment_blocked_skipping(&mesh, from, p.to_array(), eps, &exact).expect("finite");
                plain_blocked += usize::from(oracle::segment_blocked(&mesh, from, p.to_array(), eps).expect("finite"));
                let truth = if blocked { Shade::Umbra } else { Shade::Lit };
                lit += usize::from(truth == Shade::Lit);
                if r.shade_at(f, p) != Some(truth) {
                    mismatches.push(format!(
                        "f{} at {p}: mesh {:?}, oracle {truth:?}",
                        f.0,
                        r.shade_at(f, p)
                    ));
                }
            }
        }
    }
    println!("{judged} points judged, {lit} lit, {} arcs", r.graph.arcs.len());
    assert!(judged >= 50 && lit >= judged / 2, "{judged} judged, {lit} lit");
    assert_eq!(plain_blocked, judged, "without the rule the ceiling blocks every ray");
    assert_eq!(mismatches, Vec::<String>::new());
}
