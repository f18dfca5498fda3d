//! The η contract of the elementary ε-tests (definitions 7 and 8): each f64 answer is
//! the exact answer for some ε' with |ε' − ε| ≤ η·ε. Measured per family on
//! configurations whose exact distance is exactly ε (built by the oracle), on the f64
//! neighbours of ε, and on generic configurations with ε within a few ulps of the exact
//! distance, where the f64 error decides. Every disagreement is checked exactly
//! against the documented bound [`EPS_TEST_ETA`] for ε ≥ 1e-9 of the scene size.

use epsvis::{EPS_TEST_ETA, EPS_TEST_MIN_RELATIVE_EPS, FilteredKernel, Kernel, Line};
use epsvis_oracle as oracle;
use glam::DVec3;
use oracle::Rational;

mod common;
use common::{Rng, ulps};

/// What one family measured.
#[derive(Default)]
struct Tally {
    cases: u64,
    disagreements: u64,
    eta: f64,
    below_range: u64,
    violations: Vec<String>,
}

impl Tally {
    /// Record one elementary test: the engine's answer, the exact squared distance, ε,
    /// and the scene size.
    fn record(&mut self, engine: bool, d2: &Rational, eps: f64, scale: f64, what: &str) {
        if eps.is_nan() || eps <= 0.0 {
            return;
        }
        self.cases += 1;
        let exact = *d2 <= Rational::from_f64(eps).unwrap().square();
        if engine == exact {
            return;
        }
        self.disagreements += 1;
        if eps < EPS_TEST_MIN_RELATIVE_EPS * scale {
            self.below_range += 1;
            return;
        }
        self.eta = self.eta.max((oracle::dist_ratio(d2, eps) - 1.0).abs());
        if !oracle::within_band(d2, eps, EPS_TEST_ETA) {
            self.violations.push(format!("{what} eps={eps:?} scale={scale:?}"));
        }
    }

    fn report(&self, family: &str) {
        println!(
            "{family}: {} tests, {} disagreements with the exact test, measured η = {:.3e} (bound {EPS_TEST_ETA:e}), {} disagreements below ε/L = {EPS_TEST_MIN_RELATIVE_EPS:e} not judged",
            self.cases, self.disagreements, self.eta, self.below_range
        );
        assert!(
            self.violations.is_empty(),
            "{family}: η bound violated:\n{}",
            self.violations.join("\n")
        );
        assert!(self.cases >= 100_000, "{family}: only {} cases", self.cases);
    }
}

fn ol(l: Line) -> oracle::Line {
    oracle::Line::new(l.origin.to_array(), l.through.to_array())
}

fn scale_of(points: &[DVec3]) -> f64 {
    let lo = points.iter().fold(DVec3::INFINITY, |m, p| m.min(*p));
    let hi = points.iter().fold(DVec3::NEG_INFINITY, |m, p| m.max(*p));
    (hi - lo).length()
}

/// ε and its f64 neighbours, `k` steps away: ε(1 ± k·2⁻⁵²) for small k.
fn neighbours(eps: f64) -> impl Iterator<Item = f64> {
    (-4..=4).map(move |k| ulps(eps, k))
}

/// ε(1 ± 10⁻ᵏ), k = 16, 15.5, …, 5: spread so that the measured η can show the real
/// f64 error, not the spacing of the tested values.
fn spread(eps: f64) -> impl Iterator<Item = f64> {
    (10..=32).flat_map(move |k| [1.0, -1.0].map(|s| eps * (1.0 + s * 10f64.powf(-(k as f64) / 2.0))))
}

/// Cases at exactly ε (oracle::cases), in 216 general directions, several scales and
/// translations, and the f64 neighbours of ε.
fn exact_eps_cases(kind: &str) -> Vec<oracle::cases::EpsCase> {
    let offsets = [
        [0.0, 0.0, 0.0],
        [1024.0, -512.0, 256.0],
        [0.5, 0.25, -0.125],
        [-3.0, 7.0, 11.0],
    ];
    let mut out = Vec::new();
    for quad in 0..oracle::cases::DIRECTION_COUNT {
        for k in [2, 10, 20, 30] {
            for (i, off) in offsets.iter().enumerate() {
                let s = [1, -2, 3, 5][i];
                let c = match kind {
                    "vertex" => oracle::cases::vertex_at_eps(quad, k, *off, s),
                    "edge" => oracle::cases::edge_at_eps(quad, k, *off, s),
                    _ => oracle::cases::edge_endpoint_at_eps(quad, k, *off, s),
                };
                out.extend(c);
            }
        }
    }
    out
}

/// A generic configuration: a random line, a point at relative distance in
/// [1e-9, 1e-2] of the scene size, ε set within a few ulps of the exact distance.
fn generic_point(rng: &mut Rng) -> (Line, DVec3, DVec3, f64) {
    let size = rng.log_uniform(-3.0, 3.0);
    let spread = size * rng.log_uniform(-1.0, 1.0);
    let centre = rng.point(spread);
    let (o, t) = (centre + rng.point(size), centre + rng.point(size));
    let r = t - o;
    let n = r.any_orthonormal_vector();
    let along = o + rng.unit() * 2.0 * r;
    let delta = size * rng.log_uniform(-9.0, -2.0);
    let e = rng.point(size);
    (Line::new(o, t), along + delta * n, e, size)
}

#[test]
fn vertex_hit_eta() {
    let k = FilteredKernel::new();
    let mut tally = Tally::default();
    for c in exact_eps_cases("vertex") {
        let (line, p) = (Line::new(c.line.origin.into(), c.line.through.into()), DVec3::from(c.a));
        let d2 = oracle::point_line_dist2(c.a, c.line).unwrap();
        let scale = scale_of(&[line.origin, line.through, p]);
        for eps in neighbours(c.eps) {
            tally.record(k.vertex_hit(p, line, eps), &d2, eps, scale, &format!("{c:?}"));
        }
    }
    let mut rng = Rng(0x5DEE_CE66_D1CE_4E5B);
    for _ in 0..20_000 {
        let (line, p, _, _) = generic_point(&mut rng);
        let d2 = oracle::point_line_dist2(p.to_array(), ol(line)).unwrap();
        let scale = scale_of(&[line.origin, line.through, p]);
        let d = oracle::dist_ratio(&d2, 1.0);
        for eps in neighbours(d).chain(spread(d)) {
            tally.record(k.vertex_hit(p, line, eps), &d2, eps, scale, &format!("{line:?} {p:?}"));
        }
    }
    tally.report("vertex_hit");
}

#[test]
fn edge_hit_eta() {
    let k = FilteredKernel::new();
    let mut tally = Tally::default();
    for kind in ["edge", "endpoint"] {
        for c in exact_eps_cases(kind) {
            let line = Line::new(c.line.origin.into(), c.line.through.into());
            let (a, b) = (DVec3::from(c.a), DVec3::from(c.b));
            let d2 = oracle::segment_line_dist2(c.a, c.b, c.line).unwrap();
            let scale = scale_of(&[line.origin, line.through, a, b]);
            for eps in neighbours(c.eps) {
                tally.record(k.edge_hit(a, b, line, eps), &d2, eps, scale, &format!("{c:?}"));
            }
        }
    }
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    for i in 0..20_000 {
        let (line, p, e, _) = generic_point(&mut rng);
        // Alternate segments crossing near the line and segments leaving from p.
        let (a, b) = if i % 2 == 0 { (p - e, p + e) } else { (p, p + e) };
        let d2 = oracle::segment_line_dist2(a.to_array(), b.to_array(), ol(line)).unwrap();
        let scale = scale_of(&[line.origin, line.through, a, b]);
        let d = oracle::dist_ratio(&d2, 1.0);
        for eps in neighbours(d).chain(spread(d)) {
            tally.record(
                k.edge_hit(a, b, line, eps),
                &d2,
                eps,
                scale,
                &format!("{line:?} {a:?} {b:?}"),
            );
        }
    }
    tally.report("edge_hit");
}
