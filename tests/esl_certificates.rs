//! Certificates of the extremal stabbing lines the engine outputs (§3.2, §5.1): for
//! every valid ESL of a point or directional light on generated degenerate scenes, its
//! f64 line is checked exactly by the oracle to pass within ε(1 + η) of each native
//! generator.

use epsvis::{BruteHits, FilteredKernel, Light, Scene, esl_certified, light_esls};
use epsvis_generators as generators;
use glam::DVec3;

mod common;
use common::{Rng, sample};

/// Lights for a scene: generic positions above it, one in the plane of a face, one on
/// the extension of an edge, and a directional light.
fn lights(scene: &Scene, rng: &mut Rng) -> Vec<Light> {
    let (lo, hi) = scene.bbox();
    let c = 0.5 * (lo + hi);
    let d = scene.diagonal();
    let [a, b] = scene.edge_points(epsvis::EdgeId(0));
    let f: Vec<DVec3> = scene.face_points(epsvis::FaceId(0)).collect();
    vec![
        Light::Point(c + DVec3::new(0.1 * rng.unit(), 0.1 * rng.unit(), 1.0) * 2.0 * d),
        Light::Point(f[0] + (f[1] - f[0]) * 3.0 + (f[2] - f[0]) * 2.0), // in face 0's plane (rounded)
        Light::Point(a + (b - a) * 4.0),                                // on edge 0's line (rounded)
        Light::Directional(DVec3::new(0.3 * rng.unit(), 0.2, -1.0)),
    ]
}

#[test]
fn every_light_esl_is_within_eps_of_its_generators() {
    let k = FilteredKernel::new();
    let mut rng = Rng(23);
    let mut scenes: Vec<(generators::SceneDesc, f64)> = Vec::new();
    for c in sample(generators::degenerate_scene(), 120, 31) {
        scenes.push((c.scene, c.eps));
    }
    for s in sample(generators::closed_polyhedron(), 40, 32) {
        let d = generators::bbox_diagonal(&s.vertices);
        scenes.push((s, 1e-6 * d));
    }
    let (mut esls, mut checked, mut bad) = (0, 0, Vec::new());
    for (desc, eps) in &scenes {
        let verts = desc.vertices.iter().map(|&p| DVec3::from(p)).collect();
        let Ok(scene) = Scene::from_faces(verts, desc.faces.clone()) else {
            continue;
        };
        if scene.edge_count() > 40 {
            continue; // the brute-force SEE enumeration is quadratic in edges
        }
        for light in lights(&scene, &mut rng) {
            let hits = BruteHits {
                scene: &scene,
                kernel: &k,
            };
            for esl in light_esls(&k, &scene, &hits, light, *eps) {
                esls += 1;
                for &g in &esl.generators {
                    checked += 1;
                    if !esl_certified(&scene, esl.line, g, *eps) {
                        bad.push(format!("{:?} {:?} {g:?} eps {eps:?}", esl.kind, esl.line));
                    }
                }
            }
        }
    }
    println!(
        "{esls} valid light ESLs, {checked} generator distances certified exactly, {} failures",
        bad.len()
    );
    assert!(esls > 1000, "only {esls} ESLs");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
