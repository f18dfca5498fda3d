//! ns per call of each predicate family: plain f64, filtered (production) and exact
//! (the oracle), on random and on degenerate inputs.
//!
//! `cargo bench --bench predicates`

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use epsvis::predicates::{covers, face_hit_points};
use epsvis::{Direction, ExactKernel, FilteredKernel, Kernel, Line, PlainKernel};
use glam::DVec3;
use std::hint::black_box;

/// A small deterministic generator (xorshift64*), so every run measures the same inputs.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn point(&mut self) -> DVec3 {
        DVec3::new(self.next(), self.next(), self.next())
    }
}

const N: usize = 256;

/// Quadruples of points: random, or the fourth a rounded affine combination of the
/// first three (nearly coplanar: the filter's hard case).
fn quads(degenerate: bool) -> Vec<[DVec3; 4]> {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    (0..N)
        .map(|_| {
            let (a, b, c) = (rng.point(), rng.point(), rng.point());
            let d = if degenerate {
                let (s, t) = (rng.next(), rng.next());
                a + s * (b - a) + t * (c - a)
            } else {
                rng.point()
            };
            [a, b, c, d]
        })
        .collect()
}

fn kernels() -> Vec<Box<dyn Kernel>> {
    vec![
        Box::new(PlainKernel),
        Box::new(FilteredKernel::new()),
        Box::new(ExactKernel),
    ]
}

fn bench_signs(c: &mut Criterion) {
    for degenerate in [false, true] {
        let input = if degenerate { "degenerate" } else { "random" };
        let qs = quads(degenerate);
        let mut group = c.benchmark_group(format!("signs/{input}"));
        for k in kernels() {
            group.bench_function(BenchmarkId::new("orient3d", k.name()), |bench| {
                bench.iter(|| {
                    qs.iter()
                        .map(|q| k.orient3d(q[0], q[1], q[2], q[3]) as i32)
                        .sum::<i32>()
                })
            });
            group.bench_function(BenchmarkId::new("orient_dir", k.name()), |bench| {
                bench.iter(|| {
                    qs.iter()
                        .map(|q| k.orient_dir(q[0], q[1], q[2], Direction::Points(q[0], q[3])) as i32)
                        .sum::<i32>()
                })
            });
            group.bench_function(BenchmarkId::new("proj_dot", k.name()), |bench| {
                bench.iter(|| {
                    qs.iter()
                        .map(|q| k.proj_dot(q[0], q[1], q[2], Direction::Points(q[0], q[3])) as i32)
                        .sum::<i32>()
                })
            });
        }
        group.finish();
    }
}

/// Lines and elements: random, or placed at about ε from each other.
fn eps_cases(degenerate: bool) -> Vec<(Line, DVec3, DVec3, f64)> {
    let mut rng = Rng(0xD1B5_4A32_D192_ED03);
    let eps = 1e-6;
    (0..N)
        .map(|_| {
            let (o, t) = (rng.point(), rng.point());
            let line = Line::new(o, t);
            let (a, b) = if degenerate {
                let p = o + rng.next() * (t - o);
                let off = (t - o).any_orthonormal_vector() * eps * (1.0 + 1e-9 * rng.next());
                (p + off, p + off + rng.point())
            } else {
                (rng.point(), rng.point())
            };
            (line, a, b, eps)
        })
        .collect()
}

fn bench_eps(c: &mut Criterion) {
    for degenerate in [false, true] {
        let input = if degenerate { "degenerate" } else { "random" };
        let cases = eps_cases(degenerate);
        let mut group = c.benchmark_group(format!("eps/{input}"));
        for k in kernels() {
            group.bench_function(BenchmarkId::new("vertex_hit", k.name()), |bench| {
                bench.iter(|| cases.iter().filter(|(l, a, _, e)| k.vertex_hit(*a, *l, *e)).count())
            });
            group.bench_function(BenchmarkId::new("edge_hit", k.name()), |bench| {
                bench.iter(|| cases.iter().filter(|(l, a, b, e)| k.edge_hit(*a, *b, *l, *e)).count())
            });
            group.bench_function(BenchmarkId::new("face_hit", k.name()), |bench| {
                bench.iter(|| {
                    cases
                        .iter()
                        .map(|(l, a, b, e)| {
                            let tri = [*a, *b, *a + (*b - *a).cross(DVec3::Z)];
                            black_box(face_hit_points(k.as_ref(), &tri, *l, *e))
                        })
                        .count()
                })
            });
        }
        group.finish();
    }
}

/// A closed fan of n faces around a vertex seen along its axis (blocks), and the same
/// fan tilted so that the line grazes it (generates).
fn bench_coverage(c: &mut Criterion) {
    let n = 8;
    let ring: Vec<DVec3> = (0..n)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / n as f64;
            DVec3::new(a.cos(), a.sin(), -0.5)
        })
        .collect();
    let wedges: Vec<(DVec3, DVec3)> = (0..n).map(|i| (ring[i], ring[(i + 1) % n])).collect();
    let mut group = c.benchmark_group("coverage/fan8");
    for k in kernels() {
        for (name, r) in [("axis", DVec3::Z), ("grazing", DVec3::new(1.0, 0.0, 0.5))] {
            group.bench_function(BenchmarkId::new(name, k.name()), |bench| {
                bench.iter(|| covers(k.as_ref(), DVec3::ZERO, black_box(&wedges), Direction::Vector(r)))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_signs, bench_eps, bench_coverage);
criterion_main!(benches);
