//! The grid's fat-ray cast (report §7.1) against brute force: the same elements within ε
//! of the half-line, with the same keys, in the same order, each once; early exit; on
//! random scenes and on degenerate configurations (rays along cell boundaries and axes,
//! through vertices, in the plane of faces, with zero direction components, starting
//! inside and outside the grid). The BVH baseline must agree too.

use epsvis::{
    BatchOutcome, Bounder, BvhBaseline, BvhCaster, BvhScratch, CastEnd, CastScratch, CellIndexKind, Element,
    FatElements, Grid, GridCaster, GridOptions, GridSizing, HalfLine, LightBuffer, LightCaster, LightScratch,
    LoadOptions, ProbeRay, RayHit, Scene, SceneElements, SplitMix64, brute_hits, cast_all_hits, cast_brute,
    cast_light_to_vertices, light_above, light_to_vertex_rays, polygon_key, random_lines, stand_in_blocker,
};
use glam::DVec3;
use std::ops::ControlFlow;

fn v(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

/// Random triangles of varied sizes in the unit cube.
fn triangle_soup(n: usize, seed: u64) -> Scene {
    let mut rng = SplitMix64(seed);
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    for i in 0..n {
        let c = rng.in_box(DVec3::ZERO, DVec3::ONE);
        let size = [0.02, 0.1, 0.4][i % 3];
        for _ in 0..3 {
            vertices.push(c + (rng.in_box(DVec3::ZERO, DVec3::ONE) - 0.5) * size);
        }
        let b = 3 * i as u32;
        faces.push(vec![b, b + 1, b + 2]);
    }
    Scene::from_faces(vertices, faces).unwrap()
}

/// An `n × n` axis-aligned square lattice in the plane `z = 0` (quads), with a second
/// sheet of triangles at `z = 1` and a vertical quad at `x = 0.5`.
fn lattice(n: u32) -> Scene {
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            vertices.push(v(f64::from(i) / f64::from(n), f64::from(j) / f64::from(n), 0.0));
        }
    }
    let id = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            faces.push(vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let base = vertices.len() as u32;
    for j in 0..=n {
        for i in 0..=n {
            vertices.push(v(f64::from(i) / f64::from(n), f64::from(j) / f64::from(n), 1.0));
        }
    }
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            faces.push(vec![base + a, base + b, base + c]);
            faces.push(vec![base + a, base + c, base + d]);
        }
    }
    let w = vertices.len() as u32;
    vertices.extend([v(0.5, 0.0, 0.0), v(0.5, 1.0, 0.0), v(0.5, 1.0, 1.0), v(0.5, 0.0, 1.0)]);
    faces.push(vec![w, w + 1, w + 2, w + 3]);
    Scene::from_faces(vertices, faces).unwrap()
}

/// The grid's hits, checked as they come: increasing `(t, index)`, each element once.
fn grid_hits(grid: &Grid, elements: &SceneElements, ray: &HalfLine) -> Vec<RayHit<Element>> {
    let mut out: Vec<RayHit<Element>> = Vec::new();
    let mut scratch = CastScratch::new();
    let end = grid.cast_with(&mut scratch, elements, ray, |h| {
        out.push(h);
        ControlFlow::Continue(())
    });
    assert_eq!(end, CastEnd::Exhausted);
    out
}

fn bvh_hits(bvh: &BvhBaseline, elements: &SceneElements, ray: &HalfLine) -> Vec<RayHit<Element>> {
    let mut out = Vec::new();
    bvh.cast_with(&mut BvhScratch::default(), elements, ray, |h| {
        out.push(h);
        ControlFlow::Continue(())
    });
    out
}

fn assert_ordered_once(hits: &[RayHit<Element>], what: &str) {
    for w in hits.windows(2) {
        assert!(
            (w[0].t, w[0].index) < (w[1].t, w[1].index),
            "{what}: out of order {w:?}"
        );
    }
    let mut ids: Vec<u32> = hits.iter().map(|h| h.index).collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), hits.len(), "{what}: an element reported twice");
}

/// The sizings every case is checked with: the default, the report's, one cell, and a
/// fine grid.
fn sizings() -> [GridSizing; 5] {
    [
        GridSizing::default(),
        GridSizing::Report,
        GridSizing::Bits(0),
        GridSizing::Bits(15),
        GridSizing::TargetPerCell(2.0),
    ]
}

/// Checks the grid (every sizing, every index) and the BVH against brute force.
fn check(scene: &Scene, eps: f64, rays: &[HalfLine]) -> usize {
    let elements = SceneElements::new(scene, eps);
    let bvh = BvhBaseline::build(&elements);
    let mut grids = Vec::new();
    for sizing in sizings() {
        for index in [CellIndexKind::Auto, CellIndexKind::Hash, CellIndexKind::Sorted] {
            grids.push(Grid::build_with(&elements, &GridOptions { sizing, index }));
        }
    }
    let mut total = 0;
    for (r, ray) in rays.iter().enumerate() {
        let expect = brute_hits(&elements, ray);
        assert_ordered_once(&expect, "brute");
        total += expect.len();
        for grid in &grids {
            let got = grid_hits(grid, &elements, ray);
            assert_eq!(got, expect, "ray {r} {ray:?}, grid {:?}", grid.stats().bits);
        }
        assert_eq!(bvh_hits(&bvh, &elements, ray), expect, "ray {r} {ray:?}, bvh");
    }
    total
}

#[test]
fn random_soups_random_rays() {
    let mut hits = 0;
    for seed in 0..4 {
        let scene = triangle_soup(150, seed);
        let (lo, hi) = scene.bbox();
        let mut rays = random_lines(lo, hi, 150, seed + 100);
        // Half-lines starting inside the box, bounded and not.
        let mut rng = SplitMix64(seed + 200);
        for i in 0..100 {
            let o = rng.in_box(lo, hi);
            let d = rng.in_box(-DVec3::ONE, DVec3::ONE);
            rays.push(HalfLine::new(
                o,
                d,
                if i % 2 == 0 { f64::INFINITY } else { rng.next_f64() },
            ));
        }
        for eps in [1e-3, 2e-2] {
            hits += check(&scene, eps, &rays);
        }
    }
    assert!(hits > 1000, "the rays meet the scenes ({hits} hits)");
}

#[test]
fn degenerate_rays_on_a_lattice() {
    let scene = lattice(8);
    let eps = 1e-3;
    let elements = SceneElements::new(&scene, eps);
    let grid = Grid::build(&elements, GridSizing::Bits(12));
    let (lo, _) = grid.bounds();
    let cs = grid.cell_size();
    let mut rays = Vec::new();
    // Along cell boundaries (both coordinates on boundary planes), along each axis.
    for k in 0..6 {
        let x = lo.x + f64::from(k) * cs.x;
        let y = lo.y + f64::from(k + 1) * cs.y;
        let z = lo.z + f64::from(k) * cs.z;
        rays.push(HalfLine::new(v(x, y, -1.0), v(0., 0., 1.), f64::INFINITY));
        rays.push(HalfLine::new(v(-1.0, y, z), v(1., 0., 0.), f64::INFINITY));
        rays.push(HalfLine::new(v(x, 2.0, z), v(0., -3., 0.), f64::INFINITY));
    }
    // Through lattice vertices, along axes and obliquely; from a vertex itself.
    for (i, j) in [(0, 0), (3, 5), (8, 8), (4, 0)] {
        let p = v(f64::from(i) / 8.0, f64::from(j) / 8.0, 0.0);
        rays.push(HalfLine::new(p + v(0., 0., 2.), v(0., 0., -1.), f64::INFINITY));
        rays.push(HalfLine::new(p + v(-1., -1., 1.), v(1., 1., -1.), 1.0));
        rays.push(HalfLine::new(p, v(0.3, 0.2, 1.0), 5.0));
        rays.push(HalfLine::new(p + v(-2.0, 0.0, 0.0), v(1.0, 0.0, 0.0), f64::INFINITY));
    }
    // In the plane of the faces, and just within ε above them; parallel to the vertical quad.
    for h in [0.0, 0.5 * eps, eps, 1.0 - 0.99 * eps, 1.0] {
        rays.push(HalfLine::new(v(-0.5, 0.31, h), v(1.0, 0.13, 0.0), f64::INFINITY));
        rays.push(HalfLine::new(v(0.27, -0.5, h), v(0.0, 1.0, 0.0), f64::INFINITY));
    }
    rays.push(HalfLine::new(
        v(0.5 + 0.5 * eps, -1.0, 0.5),
        v(0.0, 1.0, 0.0),
        f64::INFINITY,
    ));
    rays.push(HalfLine::new(v(0.5, -1.0, -1.0), v(0.0, 1.0, 1.0), f64::INFINITY));
    // Starting inside, pointing out; missing the box; ending before reaching anything.
    rays.push(HalfLine::new(v(0.4, 0.4, 0.5), v(0.0, 0.0, 1.0), f64::INFINITY));
    rays.push(HalfLine::new(v(3.0, 3.0, 3.0), v(1.0, 1.0, 1.0), f64::INFINITY));
    rays.push(HalfLine::new(v(0.3, 0.3, 0.5), v(0.0, 0.0, 1.0), 0.1));
    let hits = check(&scene, eps, &rays);
    assert!(hits > 200, "{hits}");
}

#[test]
fn early_exit_is_honoured() {
    let scene = triangle_soup(200, 7);
    let elements = SceneElements::new(&scene, 5e-3);
    let grid = Grid::build(&elements, GridSizing::default());
    let (lo, hi) = scene.bbox();
    let mut checked = 0;
    for ray in random_lines(lo, hi, 100, 9) {
        let all = brute_hits(&elements, &ray);
        for stop in [0, 1, all.len() / 2] {
            if stop >= all.len() {
                continue;
            }
            let mut seen = Vec::new();
            let end = grid.cast(&elements, ray.origin, ray.dir, ray.t_max, |h| {
                seen.push(h);
                if seen.len() > stop {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(())
                }
            });
            assert_eq!(end, CastEnd::Stopped);
            assert_eq!(seen, all[..=stop]);
            let mut brute = 0;
            let end = cast_brute(&elements, ray.origin, ray.dir, ray.t_max, |_| {
                brute += 1;
                if brute > stop {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(())
                }
            });
            assert_eq!((end, brute), (CastEnd::Stopped, stop + 1));
            checked += 1;
        }
    }
    assert!(checked > 50);
}

#[test]
fn the_release_waits_for_the_order() {
    // A long face grazed early and a small one crossed later, both in one cell column:
    // the hits still come in key order, and the walk stops early when told to.
    let vertices = vec![
        v(0.0, 0.0, 0.0),
        v(1.0, 0.0, 0.0),
        v(1.0, 0.002, 1.0),
        v(0.5, -0.1, 0.5),
        v(0.6, 0.1, 0.5),
        v(0.5, 0.1, 0.6),
    ];
    let scene = Scene::from_faces(vertices, vec![vec![0, 1, 2], vec![3, 4, 5]]).unwrap();
    let elements = SceneElements::new(&scene, 0.01);
    let rays = [HalfLine::new(v(0.55, -1.0, 0.53), v(0.0, 1.0, 0.0), f64::INFINITY)];
    check(&scene, 0.01, &rays);
    let grid = Grid::build(&elements, GridSizing::Bits(9));
    let mut scratch = CastScratch::new();
    let mut first = None;
    grid.cast_with(&mut scratch, &elements, &rays[0], |h| {
        first = Some(h.element);
        ControlFlow::Break(())
    });
    assert!(first.is_some());
}

#[test]
fn face_keys_are_the_first_point_within_eps() {
    // Independent check of the key by sampling the distance along the ray.
    let mut rng = SplitMix64(5);
    let eps = 0.05;
    let mut hits = 0;
    for _ in 0..300 {
        let tri = [0, 1, 2].map(|_| rng.in_box(-DVec3::ONE, DVec3::ONE));
        let n = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalize();
        let o = rng.in_box(-DVec3::ONE * 2.0, DVec3::ONE * 2.0);
        let target = rng.in_box(-DVec3::ONE * 0.7, DVec3::ONE * 0.7);
        let ray = HalfLine::new(o, target - o, 2.0);
        let dist = |t: f64| point_triangle_distance(ray.at(t), &tri);
        let key = polygon_key(&ProbeRay::new(ray), &tri, n, eps);
        let samples = 20_000;
        let first = (0..=samples)
            .map(|i| 2.0 * f64::from(i) / f64::from(samples))
            .find(|&t| dist(t) <= eps);
        let step = 2.0 / f64::from(samples);
        match (key, first) {
            (Some(k), Some(f)) => {
                hits += 1;
                assert!(dist(k) <= eps * (1.0 + 1e-9), "the key's point is within ε");
                assert!(k <= f + 1e-12 && k >= f - step - 1e-12, "key {k} vs sampled {f}");
            }
            (None, None) => {}
            (Some(k), None) => assert!(dist(k) <= eps * (1.0 + 1e-9), "a hit between samples"),
            (None, Some(f)) => panic!("missed a hit at {f}: {}", dist(f)),
        }
    }
    assert!(hits > 30, "{hits}");
}

/// Distance from a point to a triangle, by the textbook case split.
fn point_triangle_distance(p: DVec3, t: &[DVec3; 3]) -> f64 {
    let n = (t[1] - t[0]).cross(t[2] - t[0]);
    let inside = (0..3).all(|i| n.cross(t[(i + 1) % 3] - t[i]).dot(p - t[i]) >= 0.0);
    if inside {
        return (p - t[0]).dot(n).abs() / n.length();
    }
    (0..3)
        .map(|i| {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            let s = ((p - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
            (a + (b - a) * s - p).length()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn inflated_boxes_contain_the_key_points() {
    // The invariant of the ordered release: ray.at(key) lies in the element's box.
    let scene = triangle_soup(100, 3);
    let elements = SceneElements::new(&scene, 1e-2);
    let (lo, hi) = scene.bbox();
    let mut n = 0;
    for ray in random_lines(lo, hi, 200, 4) {
        for h in brute_hits(&elements, &ray) {
            let (blo, bhi) = elements.bbox(h.index as usize);
            let p = ray.at(h.t);
            assert!(p.cmpge(blo).all() && p.cmple(bhi).all(), "{h:?}");
            assert_eq!(elements.element(h.index as usize), h.element);
            n += 1;
        }
    }
    assert!(n > 100);
}

/// The random lines of [`bench_random_lines_through_grid_and_bvh`]: the first 20,000 of
/// the 100,000 of `epsvis bench cast` (same seed), a fifth, to keep callgrind runs short.
const BENCH_RANDOM_PREFIX: usize = 20_000;

/// The Stanford bunny of `epsvis bench cast`, its elements for ε = 1e-4 of the
/// diagonal, the default grid and the BVH.
fn bench_setup(run: impl FnOnce(&Scene, &SceneElements, &Grid, &BvhBaseline)) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/stanford-bunny.obj");
    let (scene, _) = Scene::load_obj(path, &LoadOptions::default()).expect("the bunny loads");
    let elements = SceneElements::new(&scene, 1e-4 * scene.diagonal());
    let grid = Grid::build(&elements, GridSizing::default());
    run(&scene, &elements, &grid, &BvhBaseline::build(&elements));
}

/// The light-to-vertex rays of `epsvis bench cast` (stand-in blocker, early exit),
/// cast once through the default grid, then through the BVH and the light buffer: the
/// same outcome. Under
/// callgrind, the driver of the instruction counts of the README ("Speed of fat-ray
/// casting"): `cargo test --release --test grid_cast --no-run`, then
/// `valgrind --tool=callgrind --toggle-collect='*Grid*cast_with*'
/// target/release/deps/grid_cast-… --ignored --exact bench_light_rays_through_grid_and_bvh`
/// counts the grid's casts alone (`'*BvhBaseline*cast_with*'` the BVH's and
/// `'*LightBuffer*try_cast_with*'` the light buffer's).
#[test]
#[ignore = "the whole bunny bench set: run with --release"]
fn bench_light_rays_through_grid_and_bvh() {
    bench_setup(|scene, elements, grid, bvh| {
        let rays = light_to_vertex_rays(scene, light_above(scene));
        let blocker = |r: &HalfLine, h: &RayHit<Element>| stand_in_blocker(elements, r, h);
        let mut g = GridCaster {
            grid,
            scratch: CastScratch::new(),
        };
        let through_grid: BatchOutcome = cast_light_to_vertices(&mut g, elements, &rays, blocker);
        let mut b = BvhCaster {
            bvh,
            scratch: BvhScratch::default(),
        };
        assert_eq!(through_grid, cast_light_to_vertices(&mut b, elements, &rays, blocker));
        let buffer = LightBuffer::build(elements, light_above(scene));
        let mut l = LightCaster {
            buffer: &buffer,
            scratch: LightScratch::default(),
        };
        assert_eq!(through_grid, cast_light_to_vertices(&mut l, elements, &rays, blocker));
        assert_eq!(l.scratch.stats.refused, 0);
        assert!(
            through_grid.blocked > 0 && through_grid.blocked < rays.len(),
            "{through_grid:?}"
        );
    });
}

/// [`bench_light_rays_through_grid_and_bvh`] for the random lines (every hit).
#[test]
#[ignore = "a fifth of the bunny bench set: run with --release"]
fn bench_random_lines_through_grid_and_bvh() {
    bench_setup(|scene, elements, grid, bvh| {
        let (lo, hi) = scene.bbox();
        let rays = random_lines(lo, hi, BENCH_RANDOM_PREFIX, 1);
        let mut g = GridCaster {
            grid,
            scratch: CastScratch::new(),
        };
        let through_grid = cast_all_hits(&mut g, elements, &rays);
        let mut b = BvhCaster {
            bvh,
            scratch: BvhScratch::default(),
        };
        assert_eq!(through_grid, cast_all_hits(&mut b, elements, &rays));
        assert!(through_grid.hits > 0, "{through_grid:?}");
    });
}
