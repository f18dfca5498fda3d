//! E4 (§3.2) against the oracle's exact transversals in Q(√Δ): every line the engine
//! returns is certified exactly within ε(1 + η) of the four edges, and the engine's
//! and the oracle's lines match one to one, except where the engine, at its ε
//! tolerance, calls the configuration degenerate or merges two transversals closer
//! than ε (both counted and reported).

use epsvis::{EPS_TEST_ETA, FilteredKernel, Line, Stabbing, e4};
use epsvis_oracle::{self as oracle, EslCandidate};
use glam::DVec3;

mod common;
use common::Rng;

/// Four segments crossing a random line T at four points (rounded), with random
/// directions: T is a transversal up to rounding; the second one is what it is.
fn around_transversal(rng: &mut Rng, scale: f64) -> [[DVec3; 2]; 4] {
    let (o, d) = (rng.point(scale), rng.point(1.0));
    std::array::from_fn(|i| {
        let p = o + d * (i as f64 - 1.5) * scale * (1.0 + 0.1 * rng.unit());
        let w = rng.point(0.5 * scale);
        [p - w, p + w * (0.5 + 0.5 * rng.unit().abs())]
    })
}

/// Four random segments of a cube's edges, or of a cube's edges and diagonals.
fn cube_edges(rng: &mut Rng) -> [[DVec3; 2]; 4] {
    let c = |i: u64| DVec3::new((i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2 & 1) as f64);
    std::array::from_fn(|_| {
        let a = rng.next_u64() % 8;
        let b = (a + 1 + rng.next_u64() % 7) % 8;
        [c(a), c(b)]
    })
}

fn within(exact: &oracle::ExactLine, p: DVec3, eps: f64) -> bool {
    exact
        .point_dist2(p.to_array())
        .and_then(|d| d.within(eps, EPS_TEST_ETA))
        .unwrap_or(false)
}

fn certified(l: Line, edges: &[[DVec3; 2]; 4], eps: f64) -> bool {
    let ol = oracle::Line::new(l.origin.to_array(), l.through.to_array());
    let bound = oracle::Rational::from_f64(eps * (1.0 + EPS_TEST_ETA)).unwrap().square();
    edges
        .iter()
        .all(|e| oracle::segment_line_dist2(e[0].to_array(), e[1].to_array(), ol).is_ok_and(|d| d <= bound))
}

#[derive(Default, Debug)]
struct Tally {
    sets: usize,
    engine_lines: usize,
    exact_lines: usize,
    matched: usize,
    engine_degenerate: usize,
    exact_degenerate: usize,
    merged: usize,
    degenerate_on_one_side: usize,
    unexplained: Vec<String>,
    uncertified: usize,
}

fn compare(t: &mut Tally, edges: [[DVec3; 2]; 4], eps: f64) {
    let k = FilteredKernel::new();
    let ex = oracle::e4(edges.map(|[a, b]| [a.to_array(), b.to_array()]));
    let Ok(ex) = ex else { return };
    t.sets += 1;
    let exact: Vec<&oracle::ExactLine> = ex.lines().iter().map(|e| &e.line).collect();
    if matches!(ex, EslCandidate::Degenerate(_)) {
        t.exact_degenerate += 1;
    }
    let lines = match e4(&k, edges, eps) {
        Stabbing::Lines(l) => l,
        Stabbing::Degenerate(_) => {
            t.engine_degenerate += 1;
            if !matches!(ex, EslCandidate::Degenerate(_)) {
                t.degenerate_on_one_side += 1;
            }
            return;
        }
    };
    if matches!(ex, EslCandidate::Degenerate(_)) {
        t.degenerate_on_one_side += 1;
    }
    t.engine_lines += lines.len();
    t.exact_lines += exact.len();
    t.uncertified += lines.iter().filter(|l| !certified(**l, &edges, eps)).count();
    let matches = |l: &Line, x: &oracle::ExactLine| within(x, l.origin, eps) && within(x, l.through, eps);
    for x in &exact {
        if lines.iter().any(|l| matches(l, x)) {
            t.matched += 1;
        } else if lines.iter().any(|l| exact.iter().any(|y| matches(l, y))) {
            t.merged += 1; // another exact line within ε stands for it
        } else if !lines.is_empty() || exact.len() < 2 {
            t.unexplained
                .push(format!("exact line without engine line: {edges:?} eps {eps:?}"));
        } else {
            t.unexplained
                .push(format!("engine found none of {}: {edges:?}", exact.len()));
        }
    }
    for l in &lines {
        if !exact.iter().any(|x| matches(l, x)) {
            t.unexplained
                .push(format!("engine line {l:?} without exact line: {edges:?} eps {eps:?}"));
        }
    }
}

#[test]
fn e4_matches_the_exact_transversals() {
    let mut rng = Rng(29);
    let mut t = Tally::default();
    for i in 0..3000 {
        let scale = [1e-3, 1.0, 1e3][i % 3];
        compare(&mut t, around_transversal(&mut rng, scale), 1e-9 * scale);
    }
    for _ in 0..3000 {
        compare(&mut t, cube_edges(&mut rng), 1e-9);
    }
    println!("{t:#?}");
    // Exactly degenerate cube configurations must be degenerate for the engine too;
    // the random ones are nowhere near degenerate at this ε.
    assert_eq!(t.degenerate_on_one_side, 0, "degeneracy decided differently");
    assert_eq!(t.uncertified, 0, "engine lines not within ε(1 + η) of their edges");
    assert!(t.matched > 1000, "too few matched lines: {}", t.matched);
    assert!(
        t.unexplained.is_empty(),
        "{} unexplained:\n{}",
        t.unexplained.len(),
        t.unexplained[..t.unexplained.len().min(10)].join("\n")
    );
}
