//! Ground truth on a real scene (design.md "Ground truth"): the Stanford bunny standing
//! on a floor, point light above. Sample points on random light-facing faces and on the
//! floor are judged by the oracle's exact ε-casting of their segment to the light, run
//! on the faces near that segment's line only (every face whose box, grown by 2ε, the
//! half-line from the light meets: the others are farther than ε and cannot take part
//! in the walk). A point is excluded when the segment passes within ε(1+η) of an edge
//! or a vertex, as in `shadow_ground_truth`. Slow (a release build takes about a
//! minute): `cargo test --release --test shadow_ground_truth_large -- --ignored --nocapture`.

mod common;

use common::Rng;
use common::shadow::run;
use epsvis::{FaceId, Light, LoadOptions, Scene, Shade, faces_away, light_above, with_floor};
use epsvis_oracle as oracle;
use glam::DVec3;

/// Random light-facing faces sampled, one point each.
const FACE_SAMPLES: usize = 400;

/// Points on the floor (the last face), at random.
const FLOOR_SAMPLES: usize = 200;

/// The faces near the half-line from `o` through `p` (boxes grown by `grow`), their
/// vertices renumbered: the oracle's mesh and the same as a scene.
fn near_mesh(scene: &Scene, o: DVec3, p: DVec3, grow: f64) -> Option<(oracle::Mesh, Scene)> {
    let d = p - o;
    let mut ids: Vec<u32> = Vec::new();
    let mut faces: Vec<Vec<u32>> = Vec::new();
    for f in scene.face_ids() {
        let pts: Vec<DVec3> = scene.face_points(f).collect();
        let lo = pts.iter().fold(DVec3::INFINITY, |a, b| a.min(*b)) - DVec3::splat(grow);
        let hi = pts.iter().fold(DVec3::NEG_INFINITY, |a, b| a.max(*b)) + DVec3::splat(grow);
        if !half_line_meets_box(o, d, lo, hi) {
            continue;
        }
        let face = scene
            .face(f)
            .iter()
            .map(|v| match ids.iter().position(|w| *w == v.0) {
                Some(i) => i as u32,
                None => {
                    ids.push(v.0);
                    (ids.len() - 1) as u32
                }
            })
            .collect();
        faces.push(face);
    }
    let vertices: Vec<[f64; 3]> = ids.iter().map(|&v| scene.vertices()[v as usize].to_array()).collect();
    let sub = Scene::from_faces(vertices.iter().map(|p| DVec3::from_array(*p)).collect(), faces.clone()).ok()?;
    Some((oracle::Mesh { vertices, faces }, sub))
}

/// Slab test of the half-line `o + t d`, `t ≥ 0`, against a box.
fn half_line_meets_box(o: DVec3, d: DVec3, lo: DVec3, hi: DVec3) -> bool {
    let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
    for a in 0..3 {
        if d[a] == 0.0 {
            if o[a] < lo[a] || o[a] > hi[a] {
                return false;
            }
            continue;
        }
        let (u, v) = ((lo[a] - o[a]) / d[a], (hi[a] - o[a]) / d[a]);
        t0 = t0.max(u.min(v));
        t1 = t1.min(u.max(v));
    }
    t0 <= t1
}

fn point_on(scene: &Scene, f: FaceId, rng: &mut Rng) -> DVec3 {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let i = 1 + (rng.next_u64() as usize) % (pts.len() - 2);
    let (mut u, mut v) = (0.5 + 0.5 * rng.unit(), 0.5 + 0.5 * rng.unit());
    if u + v > 1.0 {
        (u, v) = (1.0 - u, 1.0 - v);
    }
    pts[0] + (pts[i] - pts[0]) * u + (pts[i + 1] - pts[0]) * v
}

#[test]
#[ignore = "slow: run in release with --ignored"]
fn bunny_on_a_floor_agrees_with_exact_casting() {
    let path = common::corpus_dir().join("real/stanford-bunny.obj");
    let (bunny, _) = Scene::load_obj(&path, &LoadOptions::default()).expect("the bunny loads");
    let scene = with_floor(&bunny, 0.5).expect("a floor");
    let eps = scene.default_eps();
    let light = Light::Point(light_above(&scene));
    let shadows = run(&scene, light, eps);
    let floor = FaceId(scene.face_count() as u32 - 1);
    let mut rng = Rng(0x5eed_0b0b);
    let mut picks: Vec<(FaceId, DVec3)> = Vec::new();
    while picks.len() < FACE_SAMPLES {
        let f = FaceId((rng.next_u64() % (scene.face_count() as u64 - 1)) as u32);
        if !faces_away(&scene, f, light, eps) {
            picks.push((f, point_on(&scene, f, &mut rng)));
        }
    }
    picks.extend((0..FLOOR_SAMPLES).map(|_| (floor, point_on(&scene, floor, &mut rng))));
    let (mut judged, mut excluded, mut mismatches) = (0, 0, Vec::new());
    for &(f, p) in &picks {
        let o = light.ray_to(&scene, p).origin;
        let Some((mesh, sub)) = near_mesh(&scene, o, p, 2.0 * eps) else {
            continue;
        };
        if common::shadow::near_feature(&sub, o, p, eps) {
            excluded += 1;
            continue;
        }
        judged += 1;
        let blocked = oracle::segment_blocked(&mesh, o.to_array(), p.to_array(), eps).expect("finite");
        let truth = if blocked { Shade::Umbra } else { Shade::Lit };
        let got = shadows.shade_at(f, p);
        if got != Some(truth) {
            mismatches.push(format!("f{} at {p}: mesh {got:?}, oracle {truth:?}", f.0));
        }
    }
    println!(
        "bunny on a floor: {} samples, {judged} judged, {excluded} excluded ({:.1}%), {} mismatches ({:.2}% of judged)",
        picks.len(),
        100.0 * excluded as f64 / picks.len() as f64,
        mismatches.len(),
        100.0 * mismatches.len() as f64 / judged.max(1) as f64
    );
    for m in mismatches.iter().take(10) {
        println!("  {m}");
    }
    assert!(judged >= picks.len() / 2, "most samples are judged");
    assert!(mismatches.is_empty(), "{} mismatches with the oracle", mismatches.len());
}
