//! The precision of the ray–sphere and ray–cylinder algorithms of report §7 ("Basic
//! Geometric Algorithms") in double precision, measured against exact rational
//! arithmetic (GMP through the oracle). The report claims 1e-9 (sphere) and 1e-7
//! (cylinder) "on the distance between the sphere [cylinder] and the ray".
//!
//! Inputs are dyadic (multiples of 2⁻²⁴ in a unit scene) so that the direction
//! `u = T − O` is exact; the errors measured are those of the algorithms. For each
//! computed entry and exit parameter `λ̂`, the exact point `O + λ̂u` is formed and its
//! exact distance to the sphere's centre (to the cylinder's axis) compared with `r`:
//! `| |C(O + λ̂u)| − r |`, absolute (unit scene) and relative to `r`. Run with
//! `--nocapture` to see the table.
#![cfg(feature = "harness")]

use epsvis::{CylinderHit, CylinderPart, SphereHit, SplitMix64, ray_cylinder, ray_point_closest, ray_sphere};
use epsvis_oracle::{Line, Rational, dist_ratio, point_line_dist2};
use glam::DVec3;

type V = [Rational; 3];

fn q(x: f64) -> Rational {
    Rational::from_f64(x).expect("finite")
}
fn qv(v: DVec3) -> V {
    v.to_array().map(q)
}
fn sub(a: &V, b: &V) -> V {
    [0, 1, 2].map(|i| Rational::from(&a[i] - &b[i]))
}
fn dot(a: &V, b: &V) -> Rational {
    (0..3).fold(Rational::new(), |s, i| s + Rational::from(&a[i] * &b[i]))
}
fn cross(a: &V, b: &V) -> V {
    let c = |i: usize, j: usize| Rational::from(&a[i] * &b[j]) - Rational::from(&a[j] * &b[i]);
    [c(1, 2), c(2, 0), c(0, 1)]
}
/// `o + t u`, exactly.
fn at(o: &V, t: f64, u: &V) -> V {
    let t = q(t);
    [0, 1, 2].map(|i| &o[i] + Rational::from(&t * &u[i]))
}

/// A dyadic point of `[-1, 1]³` (24 fractional bits).
fn dyadic(rng: &mut SplitMix64, half: f64) -> DVec3 {
    let g = (1u64 << 24) as f64;
    (rng.in_box(DVec3::splat(-half), DVec3::splat(half)) * g).round() / g
}

/// Largest absolute and relative error.
#[derive(Default)]
struct Worst {
    abs: f64,
    rel: f64,
    n: usize,
}

impl Worst {
    /// Records `| sqrt(d2) − r |` through the exact ratio `sqrt(d2) / r`.
    fn record(&mut self, d2: &Rational, r: f64) {
        let e = (dist_ratio(d2, r) - 1.0).abs();
        self.rel = self.rel.max(e);
        self.abs = self.abs.max(e * r);
        self.n += 1;
    }
}

#[test]
fn ray_sphere_precision_against_exact_rationals() {
    let mut rng = SplitMix64(1);
    println!("ray–sphere (unit scene; |OC| up to ~{}):", 100);
    for (r, far) in [(1e-5, 1.0), (1e-3, 1.0), (0.1, 1.0), (1e-5, 100.0)] {
        let (mut surface, mut closest) = (Worst::default(), Worst::default());
        let mut disagreements = 0;
        for _ in 0..400 {
            let o = dyadic(&mut rng, far);
            let c = dyadic(&mut rng, 0.5);
            // Aim at a point within ~2r of the centre: near-tangent lines are common.
            let aim = c + (rng.in_box(-DVec3::ONE, DVec3::ONE)) * 1.5 * r;
            let g = (1u64 << 24) as f64;
            let t = ((aim + (aim - o) * 0.3) * g).round() / g;
            let u = t - o;
            let (qo, qu, qc) = (qv(o), qv(u), qv(c));
            let exact_d2 = point_line_dist2(c.to_array(), Line::new(o.to_array(), t.to_array())).unwrap();
            let ca = ray_point_closest(o, u, c);
            if ca.dist2 > 0.0 {
                closest.record(&exact_d2, ca.dist2.sqrt());
            }
            let exact_hit = exact_d2 <= q(r * r);
            match ray_sphere(o, u, c, r) {
                SphereHit::Cross { enter, exit } => {
                    for lam in [enter.value(), exit.value()] {
                        let p = at(&qo, lam, &qu);
                        surface.record(&dot(&sub(&p, &qc), &sub(&p, &qc)), r);
                    }
                    disagreements += usize::from(!exact_hit);
                }
                SphereHit::Miss => disagreements += usize::from(exact_hit),
            }
        }
        println!(
            "  r = {r:e}, |O| ≤ {far}: entry/exit points off the sphere by ≤ {:.2e} (rel. {:.2e}); \
             closest-approach distance error ≤ {:.2e} (rel. {:.2e}); {} hit/miss disagreements with exact, {} points",
            surface.abs, surface.rel, closest.abs, closest.rel, disagreements, surface.n
        );
        assert!(
            surface.abs < 1e-12 * far.max(1.0),
            "sphere points within 1e-12 of the surface"
        );
        assert!(closest.abs < 1e-12 * far.max(1.0), "closest approach within 1e-12");
    }
}

/// The report's trinomial as printed, with the discriminant `b² − ac` evaluated
/// directly (the form the production code replaces by a triple product).
fn printed_cylinder_roots(o: DVec3, u: DVec3, a: DVec3, b: DVec3, r: f64) -> Option<(f64, f64)> {
    let ab = b - a;
    let p = o - a;
    let (m, qq) = (u.cross(ab), p.cross(ab));
    let (qa, qb, qc) = (m.dot(m), m.dot(qq), qq.dot(qq) - r * r * ab.dot(ab));
    let disc = qb * qb - qa * qc;
    (disc >= 0.0 && qa > 0.0).then(|| ((-qb - disc.sqrt()) / qa, (-qb + disc.sqrt()) / qa))
}

#[test]
fn ray_cylinder_precision_against_exact_rationals() {
    let mut rng = SplitMix64(2);
    println!("ray–cylinder (unit scene):");
    for (r, far) in [(1e-5, 1.0), (1e-3, 1.0), (0.1, 1.0), (1e-5, 100.0)] {
        let (mut side, mut printed, mut ends) = (Worst::default(), Worst::default(), 0.0f64);
        for _ in 0..400 {
            let a = dyadic(&mut rng, 0.5);
            let b = dyadic(&mut rng, 0.5);
            let s = 0.2 + 0.6 * rng.next_f64();
            let axis = b - a;
            let perp = axis.any_orthonormal_vector();
            let aim = a + axis * s + perp * r * (2.0 * rng.next_f64());
            let o = dyadic(&mut rng, far);
            let g = (1u64 << 24) as f64;
            let t = ((aim + (aim - o) * 0.3) * g).round() / g;
            let u = t - o;
            let (qo, qu, qa, qab) = (qv(o), qv(u), qv(a), qv(axis));
            let l2 = dot(&qab, &qab);
            let axis_d2 = |lam: f64| {
                let w = cross(&sub(&at(&qo, lam, &qu), &qa), &qab);
                dot(&w, &w) / &l2
            };
            if let CylinderHit::Cross {
                enter,
                exit,
                enter_part,
                exit_part,
            } = ray_cylinder(o, u, a, b, r)
            {
                for (lam, part) in [(enter.value(), enter_part), (exit.value(), exit_part)] {
                    if part == CylinderPart::Side {
                        side.record(&axis_d2(lam), r);
                    } else {
                        // On an end plane: its distance to the plane, exactly.
                        let rel = sub(&at(&qo, lam, &qu), &qa);
                        let h = dot(&rel, &qab) / l2.clone();
                        let off = if part == CylinderPart::End(epsvis::CylinderEnd::A) {
                            h
                        } else {
                            h - 1u32
                        };
                        ends = ends.max(off.to_f64().abs() * axis.length());
                    }
                }
            }
            if let Some((m1, m2)) = printed_cylinder_roots(o, u, a, b, r) {
                for lam in [m1, m2] {
                    printed.record(&axis_d2(lam), r);
                }
            }
        }
        println!(
            "  r = {r:e}, |O| ≤ {far}: side entry/exit points off the cylinder by ≤ {:.2e} (rel. {:.2e}, {} points); \
             end-disc points off their plane by ≤ {:.2e}; the printed discriminant b² − ac: ≤ {:.2e} (rel. {:.2e})",
            side.abs, side.rel, side.n, ends, printed.abs, printed.rel
        );
        assert!(
            side.abs < 1e-12 * far.max(1.0),
            "cylinder points within 1e-12 of the surface"
        );
        assert!(ends < 1e-12 * far.max(1.0));
    }
}
