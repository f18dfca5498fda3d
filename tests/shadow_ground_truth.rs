//! Ground truth for sharp shadows (design.md "Ground truth"): points sampled on every
//! receiver face, stratified, are classified lit or in shadow by the oracle's exact
//! ε-casting of their segment to the light, independently of the engine's output; a
//! point is excluded only when that segment passes within ε(1+η) of an edge or a
//! vertex (decided exactly). The rest must agree with the subdivided mesh's shade.

mod common;

use common::Rng;
use common::shadow::{ShadowScene, corpus_shadow_scenes, run};
use epsvis::{FaceId, Light, Scene, Shade, faces_away};
use epsvis_oracle as oracle;
use glam::DVec3;

/// Samples per scene, at least: each fan triangle of each face gets an n × n
/// stratification of the unit square (jittered, folded onto the triangle), with n the
/// smallest that reaches this count and at least [`MIN_STRATA`].
const MIN_SAMPLES_PER_SCENE: usize = 400;

/// The coarsest stratification of a triangle.
const MIN_STRATA: usize = 4;

fn strata(scene: &Scene) -> usize {
    let triangles: usize = scene.face_ids().map(|f| scene.face(f).len().saturating_sub(2)).sum();
    let per = MIN_SAMPLES_PER_SCENE.div_ceil(triangles.max(1)) as f64;
    (per.sqrt().ceil() as usize).max(MIN_STRATA)
}

/// Scenes up to this many faces are judged (the oracle's casting is brute force).
const MAX_FACES: usize = 200;

/// Stratified points on face `f`.
fn samples(scene: &Scene, f: FaceId, n: usize, rng: &mut Rng) -> Vec<DVec3> {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let mut out = Vec::new();
    for i in 1..pts.len().saturating_sub(1) {
        let (a, b, c) = (pts[0], pts[i], pts[i + 1]);
        for sx in 0..n {
            for sy in 0..n {
                let mut u = (sx as f64 + 0.5 + 0.5 * rng.unit()) / n as f64;
                let mut v = (sy as f64 + 0.5 + 0.5 * rng.unit()) / n as f64;
                if u + v > 1.0 {
                    (u, v) = (1.0 - u, 1.0 - v);
                }
                out.push(a + (b - a) * u + (c - a) * v);
            }
        }
    }
    out
}

#[derive(Default, Debug)]
struct Tally {
    samples: usize,
    excluded: usize,
    away: usize,
    judged: usize,
    mismatches: Vec<String>,
}

fn judge(s: &ShadowScene, tally: &mut Tally) {
    let eps = s.scene.default_eps();
    let run = run(&s.scene, s.light, eps);
    let mesh = common::mesh_of(&s.scene);
    let support = match s.light {
        Light::Point(l) => oracle::light_support_faces(&mesh, l.to_array(), eps).expect("finite scene"),
        Light::Directional(_) => Vec::new(),
    };
    let mut rng = Rng(0x5eed_0001);
    let n = strata(&s.scene);
    for f in s.scene.face_ids() {
        for p in samples(&s.scene, f, n, &mut rng) {
            tally.samples += 1;
            let o = s.light.ray_to(&s.scene, p).origin;
            if faces_away(&s.scene, f, s.light, eps) {
                tally.away += 1;
                if run.shade_at(f, p) != Some(Shade::Umbra) {
                    tally
                        .mismatches
                        .push(format!("{}: f{} at {p} faces away but is not umbra", s.name, f.0));
                }
                continue;
            }
            if common::shadow::near_feature(&s.scene, o, p, eps) {
                tally.excluded += 1;
                continue;
            }
            tally.judged += 1;
            let blocked = oracle::segment_blocked_skipping(&mesh, o.to_array(), p.to_array(), eps, &support)
                .expect("finite scene");
            let truth = if blocked { Shade::Umbra } else { Shade::Lit };
            let got = run.shade_at(f, p);
            if got != Some(truth) {
                tally
                    .mismatches
                    .push(format!("{}: f{} at {p}: mesh {got:?}, oracle {truth:?}", s.name, f.0));
            }
        }
    }
}

#[test]
fn mesh_shades_agree_with_exact_casting() {
    let scenes = corpus_shadow_scenes(MAX_FACES);
    assert!(scenes.len() >= 6, "the corpus has its shadow scenes");
    let mut total = Tally::default();
    for s in &scenes {
        let mut t = Tally::default();
        judge(s, &mut t);
        let light = match s.light {
            Light::Point(_) => "point",
            Light::Directional(_) => "dir",
        };
        println!(
            "{:32} {light:5} samples {:5}  away {:5}  excluded {:5} ({:4.1}%)  judged {:5}  mismatches {}",
            s.name,
            t.samples,
            t.away,
            t.excluded,
            100.0 * t.excluded as f64 / t.samples.max(1) as f64,
            t.judged,
            t.mismatches.len()
        );
        assert!(
            t.samples >= MIN_SAMPLES_PER_SCENE,
            "{}: at least a few hundred samples",
            s.name
        );
        total.samples += t.samples;
        total.excluded += t.excluded;
        total.judged += t.judged;
        total.mismatches.extend(t.mismatches);
    }
    println!(
        "total: {} samples, {} judged, {} excluded ({:.1}%), {} mismatches",
        total.samples,
        total.judged,
        total.excluded,
        100.0 * total.excluded as f64 / total.samples as f64,
        total.mismatches.len()
    );
    for m in total.mismatches.iter().take(20) {
        println!("  {m}");
    }
    assert!(
        total.mismatches.is_empty(),
        "{} mismatches with the oracle",
        total.mismatches.len()
    );
}
