//! Fat-ray casting on the Stanford bunny (report §7.1): the grid (default sizing), the
//! BVH baseline, on light-to-vertex rays (stand-in blocker, early exit) and on random
//! lines (every hit); ε = 1e-4 × the diagonal, single-threaded.
//!
//! `cargo bench --bench cast`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use epsvis::{
    BvhBaseline, BvhCaster, BvhScratch, CastScratch, Grid, GridCaster, GridSizing, HalfLine, LoadOptions, Scene,
    SceneElements, cast_all_hits, cast_light_to_vertices, light_above, light_to_vertex_rays, random_lines,
    stand_in_blocker,
};
use std::hint::black_box;

const BUNNY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/stanford-bunny.obj");

/// The random lines per iteration.
const RANDOM_RAYS: usize = 5000;

fn bench(c: &mut Criterion) {
    let (scene, _) = Scene::load_obj(BUNNY, &LoadOptions::default()).expect("the bunny loads");
    let elements = SceneElements::new(&scene, 1e-4 * scene.diagonal());
    let grid = Grid::build(&elements, GridSizing::default());
    let bvh = BvhBaseline::build(&elements);
    let light_rays = light_to_vertex_rays(&scene, light_above(&scene));
    let (lo, hi) = scene.bbox();
    let random: Vec<HalfLine> = random_lines(lo, hi, RANDOM_RAYS, 1);
    let mut group = c.benchmark_group("cast");
    group.sample_size(10);
    group.throughput(Throughput::Elements(light_rays.len() as u64));
    group.bench_function("grid light-to-vertex", |b| {
        let mut caster = GridCaster {
            grid: &grid,
            scratch: CastScratch::new(),
        };
        b.iter(|| {
            black_box(cast_light_to_vertices(&mut caster, &elements, &light_rays, |r, h| {
                stand_in_blocker(&elements, r, h)
            }))
        });
    });
    group.bench_function("bvh light-to-vertex", |b| {
        let mut caster = BvhCaster {
            bvh: &bvh,
            scratch: BvhScratch::default(),
        };
        b.iter(|| {
            black_box(cast_light_to_vertices(&mut caster, &elements, &light_rays, |r, h| {
                stand_in_blocker(&elements, r, h)
            }))
        });
    });
    group.throughput(Throughput::Elements(random.len() as u64));
    group.bench_function("grid random", |b| {
        let mut caster = GridCaster {
            grid: &grid,
            scratch: CastScratch::new(),
        };
        b.iter(|| black_box(cast_all_hits(&mut caster, &elements, &random)));
    });
    group.bench_function("bvh random", |b| {
        let mut caster = BvhCaster {
            bvh: &bvh,
            scratch: BvhScratch::default(),
        };
        b.iter(|| black_box(cast_all_hits(&mut caster, &elements, &random)));
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
