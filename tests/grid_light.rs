//! The light buffer (`grid_light`) against the grid: on the Stanford bunny and on a
//! degenerate lattice, every ray through the light gives the grid's hits, keys and order,
//! bit for bit (rays to every vertex, rays starting behind the light as the skeleton's
//! casts do, rays in the planes of faces and along cell boundaries); and the sharp-shadow
//! graph of a point light, whose casts go through the buffer, is the graph cast through
//! the grid alone, byte for byte, as are the soft shadows cast through the buffers of an
//! area light's vertices.

mod common;

use common::shadow::{contacts, corpus_shadow_scenes};
use epsvis::{
    AreaLight, CastScratch, FilteredKernel, Grid, GridHits, GridSizing, HalfLine, Light, LightBuffer, LightScratch,
    LoadOptions, SQUARE_LIGHT_SIDE_DIAGONALS, Scene, SceneElements, SplitMix64, VERTEX_SAMPLES_PER_SIDE, light_above,
    readable, sharp_shadows, soft_readable, soft_shadows, square_light_above,
};
use glam::DVec3;
use std::ops::ControlFlow;

type Trace = Vec<(u32, u64)>;

fn grid_trace(grid: &Grid, el: &SceneElements, ray: &HalfLine) -> Trace {
    let mut out = Vec::new();
    grid.cast_with(&mut CastScratch::new(), el, ray, |h| {
        out.push((h.index, h.t.to_bits()));
        ControlFlow::Continue(())
    });
    out
}

fn light_trace(lb: &LightBuffer, scratch: &mut LightScratch, el: &SceneElements, ray: &HalfLine) -> Option<Trace> {
    let mut out = Vec::new();
    lb.try_cast_with(scratch, el, ray, |h| {
        out.push((h.index, h.t.to_bits()));
        ControlFlow::Continue(())
    })?;
    Some(out)
}

/// Compares the two structures on `rays`; the number of hits compared.
fn compare(scene: &Scene, eps: f64, light: DVec3, rays: &[HalfLine]) -> usize {
    let el = SceneElements::new(scene, eps);
    let grid = Grid::build(&el, GridSizing::default());
    let lb = LightBuffer::build(&el, light);
    let mut scratch = LightScratch::default();
    let mut hits = 0;
    for (i, ray) in rays.iter().enumerate() {
        let want = grid_trace(&grid, &el, ray);
        let got = light_trace(&lb, &mut scratch, &el, ray);
        assert_eq!(got.as_ref(), Some(&want), "ray {i}: {ray:?}");
        hits += want.len();
    }
    assert_eq!(scratch.stats.refused, 0);
    hits
}

/// Rays from `light` to each target, and the same lines started `w` directions behind
/// the light and cast to infinity.
fn rays_through(light: DVec3, targets: &[DVec3], behind: f64) -> Vec<HalfLine> {
    let mut rays = Vec::new();
    for &p in targets {
        let d = p - light;
        rays.push(HalfLine::new(light, d, 1.0));
        rays.push(HalfLine::new(light - d * behind, d, f64::INFINITY));
    }
    rays
}

#[test]
fn bunny_rays_through_the_light_are_the_grid_rays() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/stanford-bunny.obj");
    let (scene, _) = Scene::load_obj(std::path::Path::new(path), &LoadOptions::default()).unwrap();
    let light = light_above(&scene);
    let (lo, hi) = scene.bbox();
    let mut rng = SplitMix64(3);
    let mut targets: Vec<DVec3> = scene.vertices().to_vec();
    targets.extend((0..5_000).map(|_| rng.in_box(lo, hi)));
    let hits = compare(
        &scene,
        1e-4 * scene.diagonal(),
        light,
        &rays_through(light, &targets, 0.7),
    );
    println!("bunny: {} rays, {hits} hits compared", 2 * targets.len());
    assert!(hits > 300_000, "{hits}");
    // A light inside the bunny's box, between its ears and body.
    let inside = 0.5 * (lo + hi);
    let hits = compare(
        &scene,
        1e-4 * scene.diagonal(),
        inside,
        &rays_through(inside, &targets[..20_000], 2.0),
    );
    assert!(hits > 100_000, "{hits}");
}

/// A lattice of quads at z = 0, a sheet of triangles at z = 1 and a wall at x = 0.5,
/// with the light on a vertex of the lattice, on the wall, and in the planes of the
/// sheets: rays along the faces' planes, through vertices and along edges.
#[test]
fn degenerate_rays_through_the_light_are_the_grid_rays() {
    let n = 8u32;
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    let step = 1.0 / f64::from(n);
    for z in [0.0, 1.0] {
        let base = vertices.len() as u32;
        for j in 0..=n {
            for i in 0..=n {
                vertices.push(DVec3::new(f64::from(i) * step, f64::from(j) * step, z));
            }
        }
        let id = |i: u32, j: u32| base + j * (n + 1) + i;
        for j in 0..n {
            for i in 0..n {
                if z == 0.0 {
                    faces.push(vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
                } else {
                    faces.push(vec![id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                    faces.push(vec![id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
                }
            }
        }
    }
    let w = vertices.len() as u32;
    vertices.extend([
        DVec3::new(0.5, 0.0, 0.0),
        DVec3::new(0.5, 1.0, 0.0),
        DVec3::new(0.5, 1.0, 1.0),
        DVec3::new(0.5, 0.0, 1.0),
    ]);
    faces.push(vec![w, w + 1, w + 2, w + 3]);
    let scene = Scene::from_faces(vertices, faces).unwrap();
    let targets: Vec<DVec3> = scene.vertices().to_vec();
    let lights = [
        DVec3::new(0.25, 0.375, 0.0),
        DVec3::new(0.5, 0.5, 0.5),
        DVec3::new(-0.5, 0.5, 1.0),
        DVec3::new(0.3, -2.0, 0.0),
    ];
    let mut hits = 0;
    for light in lights {
        let rays: Vec<HalfLine> = rays_through(light, &targets, 0.5)
            .into_iter()
            .filter(|r| r.dir != DVec3::ZERO)
            .collect();
        hits += compare(&scene, 1e-3, light, &rays);
    }
    assert!(hits > 5_000, "{hits}");
}

/// The sharp graphs of the corpus scenes under a point light, computed with the light
/// buffer (which the skeleton builds for a point light) and with the grid alone.
#[test]
fn sharp_graphs_are_the_same_through_the_light_buffer() {
    let mut compared = 0;
    for s in corpus_shadow_scenes(3000) {
        let Light::Point(_) = s.light else { continue };
        let eps = s.scene.default_eps();
        let k = FilteredKernel::new();
        let contacts = contacts(&s.scene, eps);
        let with = GridHits::new(&s.scene, &k, eps);
        let run = sharp_shadows(&k, &with, s.light, eps, &contacts, &());
        assert!(with.light_buffer().is_some(), "{}: no light buffer", s.name);
        let without = GridHits::new(&s.scene, &k, eps).grid_only();
        let reference = sharp_shadows(&k, &without, s.light, eps, &contacts, &());
        assert!(without.light_buffer().is_none());
        assert_eq!(readable(&run.graph), readable(&reference.graph), "{}", s.name);
        assert_eq!(run.shades, reference.shades, "{}", s.name);
        compared += 1;
    }
    assert!(compared >= 6, "{compared} scenes");
}

/// The soft shadows of the Cornell box under its lamp and of the bunny's corpus scenes
/// under a square light, with the light buffers of the light's vertices (which the soft
/// skeleton builds) and with the grid alone: the same graph, shades and vertex
/// fractions.
#[test]
fn soft_shadows_are_the_same_through_the_light_buffers() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/cornell-box.obj");
    let (scene, _) = Scene::load_obj(std::path::Path::new(path), &LoadOptions::default()).unwrap();
    let lo = AreaLight::from_object(&scene, "light").unwrap();
    let mut cases = vec![("cornell-box".to_string(), lo.scene, lo.light)];
    for s in corpus_shadow_scenes(600) {
        let light = square_light_above(&s.scene, SQUARE_LIGHT_SIDE_DIAGONALS).unwrap();
        cases.push((s.name, s.scene, light));
    }
    let mut compared = 0;
    for (name, scene, light) in &cases {
        let eps = scene.default_eps();
        let k = FilteredKernel::new();
        let contacts = contacts(scene, eps);
        let with = GridHits::new(scene, &k, eps);
        let Ok(run) = soft_shadows(&k, &with, light, eps, &contacts, VERTEX_SAMPLES_PER_SIDE, &()) else {
            continue;
        };
        assert!(with.light_buffer().is_some(), "{name}: no light buffer");
        let without = GridHits::new(scene, &k, eps).grid_only();
        let reference = soft_shadows(&k, &without, light, eps, &contacts, VERTEX_SAMPLES_PER_SIDE, &()).unwrap();
        assert_eq!(soft_readable(&run.graph), soft_readable(&reference.graph), "{name}");
        assert_eq!(run.shades, reference.shades, "{name}");
        let bits = |f: &[Vec<f64>]| f.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&run.fractions), bits(&reference.fractions), "{name}");
        compared += 1;
    }
    assert!(compared >= 5, "{compared} scenes");
}
