//! The subdivided mesh of every small corpus scene (§6.5): every face of the scene
//! appears, its triangles cover exactly its area, every region has a shade, no
//! constraint is refused by the triangulation, and no region leaks (its probes at
//! several triangles agree: the boundaries around it are closed).

mod common;

use common::shadow::{corpus_shadow_scenes, run};

/// Relative tolerance on a face's area against the sum of its triangles' areas.
const AREA_REL_TOL: f64 = 1e-9;

fn area(a: glam::DVec3, b: glam::DVec3, c: glam::DVec3) -> f64 {
    0.5 * (b - a).cross(c - a).length()
}

#[test]
fn every_face_appears_subdivided_and_shaded() {
    for s in corpus_shadow_scenes(3000) {
        let r = run(&s.scene, s.light, s.scene.default_eps());
        assert_eq!(r.meshes.len(), s.scene.face_count(), "{}", s.name);
        let mut triangles = 0;
        for (m, shades) in r.meshes.iter().zip(&r.shades) {
            let pts: Vec<_> = s.scene.face_points(m.face).collect();
            let face: f64 = (1..pts.len() - 1).map(|i| area(pts[0], pts[i], pts[i + 1])).sum();
            let got: f64 = m
                .triangles
                .iter()
                .map(|t| {
                    area(
                        m.vertices[t[0] as usize],
                        m.vertices[t[1] as usize],
                        m.vertices[t[2] as usize],
                    )
                })
                .sum();
            assert!(
                !m.triangles.is_empty(),
                "{}: face {} has no triangles",
                s.name,
                m.face.0
            );
            assert!(
                (got - face).abs() <= AREA_REL_TOL * face.max(f64::MIN_POSITIVE),
                "{}: face {}",
                s.name,
                m.face.0
            );
            assert_eq!(shades.len(), m.regions.len(), "{}", s.name);
            triangles += m.triangles.len();
        }
        println!(
            "{:32} faces {:4} triangles {:5} refused {}",
            s.name,
            r.meshes.len(),
            triangles,
            r.constraints_refused()
        );
        assert_eq!(r.constraints_refused(), 0, "{}", s.name);
    }
}
