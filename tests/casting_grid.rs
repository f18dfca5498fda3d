//! Casting through the sparse grid (§7.1) gives exactly the casts of brute force over
//! every element: the same generators, the same blocker, the same receiver point.

use epsvis::{BruteHits, CastMode, FilteredKernel, GridHits, Line, LoadOptions, Scene, VertexId, cast_esl};
use epsvis_generators as generators;
use glam::DVec3;

mod common;
use common::sample;

#[test]
fn grid_casts_equal_brute_force_casts_on_degenerate_scenes() {
    let k = FilteredKernel::new();
    let mut n = 0;
    for c in sample(generators::scene_line_case(), 1500, 71) {
        let verts = c.scene.vertices.iter().map(|&p| DVec3::from(p)).collect();
        let Ok(scene) = Scene::from_faces(verts, c.scene.faces.clone()) else {
            continue;
        };
        let line = common::line(&c.line);
        let grid = GridHits::new(&scene, &k, c.eps);
        let brute = BruteHits {
            scene: &scene,
            kernel: &k,
        };
        for mode in [CastMode::Epsilon, CastMode::Naive] {
            let a = cast_esl(&k, &scene, &grid, line, &[], c.eps, mode);
            let b = cast_esl(&k, &scene, &brute, line, &[], c.eps, mode);
            assert_eq!(a, b, "{} {:?} eps {:?}", c.family, c.line, c.eps);
            n += 1;
        }
    }
    assert!(n > 2000);
}

#[test]
fn grid_casts_equal_brute_force_casts_on_the_bunny() {
    let path = common::corpus_dir().join("real/stanford-bunny.obj");
    let (scene, _) = Scene::load_obj(&path, &LoadOptions::default()).unwrap();
    let k = FilteredKernel::new();
    let eps = 1e-4 * scene.diagonal();
    let grid = GridHits::new(&scene, &k, eps);
    let brute = BruteHits {
        scene: &scene,
        kernel: &k,
    };
    let (lo, hi) = scene.bbox();
    let light = 0.5 * (lo + hi) + DVec3::new(0.0, 1.0, 0.0) * scene.diagonal();
    let mut blocked = 0;
    for i in (0..scene.vertex_count()).step_by(scene.vertex_count() / 40) {
        let line = Line::new(light, scene.vertex(VertexId(i as u32)));
        let a = cast_esl(&k, &scene, &grid, line, &[], eps, CastMode::Epsilon);
        let b = cast_esl(&k, &scene, &brute, line, &[], eps, CastMode::Epsilon);
        assert_eq!(a, b, "ray to vertex {i}");
        blocked += usize::from(a.blocker.is_some());
    }
    assert!(blocked > 10, "only {blocked} blocked rays");
}
