//! Soft shadows of area lights (§6.4): the hourglass's hit-box predicate against
//! sampled lines of its family, the hourglass traversal against brute force, the EsEEE
//! candidates against the exact oracle and against all triples, and the sampling of
//! the EsEE swaths' traces (§6.5).

use epsvis::{
    EPS_TEST_ETA, EdgeId, FilteredKernel, GridHits, Hourglass, Kernel, Line, Scene, esee_line, esee_span, esee_spans,
    eseee_all, eseee_silhouettes, eseee_triple, hourglass_edges, is_planar, may_be_silhouette_from, quadric_polyline,
    ray_box_span,
};
use epsvis_oracle as oracle;
use glam::DVec3;
use std::collections::BTreeSet;

mod common;
use common::Rng;

/// Whether the segment comes within `d` of the line (definition 8, the kernel's test).
fn within(s: [DVec3; 2], l: Line, d: f64) -> bool {
    FilteredKernel::new().edge_hit(s[0], s[1], l, d)
}

/// Whether the line crosses the box shrunk by `margin` (so it provably crosses it).
fn crosses(o: DVec3, r: DVec3, (lo, hi): (DVec3, DVec3), margin: f64) -> bool {
    let m = DVec3::splat(margin);
    (lo + m).cmplt(hi - m).all() && ray_box_span(o, r, lo + m, hi - m).is_some_and(|(t0, t1)| t0 < t1)
}

/// A pair of segments: random, coplanar, parallel or touching.
fn segment_pair(rng: &mut Rng, i: usize) -> ([DVec3; 2], [DVec3; 2]) {
    let es = [rng.point(1.0), rng.point(1.0)];
    let e1 = match i % 4 {
        0 => [rng.point(1.0), rng.point(1.0)],
        1 => {
            // In a plane with es (through es[0], es[1] and a random point).
            let c = rng.point(1.0);
            let p = |rng: &mut Rng| es[0] + (es[1] - es[0]) * (1.5 * rng.unit()) + (c - es[0]) * (1.0 + rng.unit());
            [p(rng), p(rng)]
        }
        2 => {
            let off = rng.point(1.0);
            let d = (es[1] - es[0]) * (0.3 + rng.unit().abs());
            [off, off + d]
        }
        _ => {
            // Touching at an interior point of both.
            let x = es[0] + (es[1] - es[0]) * (0.5 + 0.4 * rng.unit());
            let d = rng.point(0.5);
            [x - d, x + d * (0.5 + rng.unit().abs())]
        }
    };
    (es, e1)
}

/// A random point of the family's line within `reach` of both segments.
fn family_line(rng: &mut Rng, es: [DVec3; 2], e1: [DVec3; 2], reach: f64) -> (DVec3, DVec3) {
    let jitter = |rng: &mut Rng| {
        let p = rng.point(1.0);
        if p.length() > 0.0 {
            p / p.length() * reach * rng.unit().abs()
        } else {
            p
        }
    };
    let a = es[0] + (es[1] - es[0]) * (0.5 + 0.5 * rng.unit()) + jitter(rng);
    let b = e1[0] + (e1[1] - e1[0]) * (0.5 + 0.5 * rng.unit()) + jitter(rng);
    (a, b - a)
}

#[test]
fn hourglass_box_test_is_conservative_and_prunes() {
    let mut rng = Rng(71);
    let bounds = (DVec3::splat(-2.0), DVec3::splat(2.0));
    let (mut crossed, mut far, mut far_rejected, mut missed) = (0usize, 0usize, 0usize, Vec::new());
    for i in 0..400 {
        let (es, e1) = segment_pair(&mut rng, i);
        let reach = if i % 3 == 0 { 0.0 } else { 0.01 };
        let Some(h) = Hourglass::widened(es, e1, bounds, reach) else {
            continue;
        };
        let lines: Vec<(DVec3, DVec3)> = (0..300).map(|_| family_line(&mut rng, es, e1, reach)).collect();
        for _ in 0..10 {
            let size = rng.log_uniform(-2.5, 0.0);
            let c = rng.point(2.0 - size);
            let b = (c - DVec3::splat(size), c + DVec3::splat(size));
            let hit = lines.iter().any(|&(o, r)| crosses(o, r, b, 1e-9));
            if hit {
                crossed += 1;
                if !h.meets_box(b.0, b.1) {
                    missed.push(format!("{es:?} {e1:?} reach {reach} box {b:?}"));
                }
            }
            let grown = (b.0 - DVec3::splat(size), b.1 + DVec3::splat(size));
            if !h.is_unbounded() && !lines.iter().any(|&(o, r)| crosses(o, r, grown, 0.0)) {
                far += 1;
                far_rejected += usize::from(!h.meets_box(b.0, b.1));
            }
        }
    }
    let rate = far_rejected as f64 / far.max(1) as f64;
    println!("boxes crossed {crossed}, far {far}, far rejected {far_rejected} ({rate:.3})");
    assert!(
        missed.is_empty(),
        "{} crossed boxes rejected: {:?}",
        missed.len(),
        &missed[..missed.len().min(5)]
    );
    assert!(crossed > 500, "too few crossed boxes: {crossed}");
    assert!(far > 500, "too few far boxes: {far}");
    assert!(rate > 0.5, "the box test prunes too little: {rate}");
}

#[test]
fn hourglass_segment_test_is_conservative() {
    let mut rng = Rng(72);
    let bounds = (DVec3::splat(-2.0), DVec3::splat(2.0));
    let (mut near, mut missed) = (0usize, 0usize);
    for i in 0..400 {
        let (es, e1) = segment_pair(&mut rng, i);
        let Some(h) = Hourglass::new(es, e1, bounds) else {
            continue;
        };
        let lines: Vec<(DVec3, DVec3)> = (0..200).map(|_| family_line(&mut rng, es, e1, 0.0)).collect();
        for _ in 0..10 {
            let s = [rng.point(1.5), rng.point(1.5)];
            let dist = rng.log_uniform(-3.0, -1.0);
            if lines
                .iter()
                .any(|&(o, r)| within(s, Line::new(o, o + r), dist * (1.0 - 1e-5)))
            {
                near += 1;
                missed += usize::from(!h.meets_segment(s, dist));
            }
        }
    }
    println!("segments near {near}, missed {missed}");
    assert!(near > 200, "too few near segments: {near}");
    assert_eq!(missed, 0, "segments near a line of the family rejected");
}

/// Random disjoint-ish triangles in the unit cube.
fn random_scene(rng: &mut Rng, n: usize, size: f64) -> Scene {
    let mut vs = Vec::new();
    let mut fs = Vec::new();
    for i in 0..n {
        let c = rng.point(1.0);
        for _ in 0..3 {
            vs.push(c + rng.point(size));
        }
        fs.push(vec![3 * i as u32, 3 * i as u32 + 1, 3 * i as u32 + 2]);
    }
    Scene::from_faces(vs, fs).expect("random triangles")
}

#[test]
fn hourglass_edges_miss_no_edge_near_the_family() {
    let mut rng = Rng(73);
    let k = FilteredKernel::new();
    let (mut checked, mut kept, mut total, mut near) = (0usize, 0usize, 0usize, 0usize);
    for _ in 0..6 {
        let scene = random_scene(&mut rng, 40, 0.3);
        let eps = 0.01;
        let hits = GridHits::new(&scene, &k, eps);
        let es = [DVec3::new(-0.5, 2.0, -0.3), DVec3::new(0.4, 2.1, 0.5)];
        for e1 in scene.edge_ids().step_by(7) {
            let pts = scene.edge_points(e1);
            let Some(h) = Hourglass::new(es, pts, hits.grid().bounds()) else {
                continue;
            };
            let got = hourglass_edges(&hits, &h, e1);
            let lines: Vec<Line> = (0..3000)
                .map(|_| {
                    let (o, r) = family_line(&mut rng, es, pts, 0.0);
                    Line::new(o, o + r)
                })
                .collect();
            let vs = scene.edge_vertices(e1);
            for x in scene.edge_ids() {
                if x == e1 || scene.edge_vertices(x).iter().any(|v| vs.contains(v)) {
                    continue;
                }
                total += 1;
                let s = scene.edge_points(x);
                if lines.iter().any(|l| within(s, *l, eps)) {
                    near += 1;
                    assert!(got.contains(&x), "edge {x:?} within ε of the family of {e1:?} missed");
                }
            }
            assert!(got.windows(2).all(|w| w[0] < w[1]), "not increasing");
            assert!(!got.contains(&e1));
            kept += got.len();
            checked += 1;
        }
    }
    let share = kept as f64 / total.max(1) as f64;
    println!("hourglasses {checked}, kept {kept} of {total} edges ({share:.3}), near {near}");
    assert!(near > 50, "too few edges near the families: {near}");
    assert!(share < 0.6, "the traversal keeps most edges: {share}");
}

fn certified(l: Line, segs: &[[DVec3; 2]], eps: f64) -> bool {
    let ol = oracle::Line::new(l.origin.to_array(), l.through.to_array());
    let bound = oracle::Rational::from_f64(eps * (1.0 + EPS_TEST_ETA)).unwrap().square();
    segs.iter()
        .all(|e| oracle::segment_line_dist2(e[0].to_array(), e[1].to_array(), ol).is_ok_and(|d| d <= bound))
}

#[test]
fn eseee_candidates_are_certified_and_match_all_triples() {
    let mut rng = Rng(74);
    let k = FilteredKernel::new();
    let (mut lines, mut triples_seen, mut filtered) = (0usize, 0usize, 0usize);
    for round in 0..4 {
        let scene = random_scene(&mut rng, 14, 0.6);
        let eps = 1e-9;
        let hits = GridHits::new(&scene, &k, eps);
        let es = [
            DVec3::new(-0.8, 1.6, -0.2),
            DVec3::new(0.7, 1.7 + 0.1 * round as f64, 0.4),
        ];
        let got = eseee_all(&k, &hits, es, eps).expect("valid inputs");
        let edges: Vec<EdgeId> = scene.edge_ids().collect();
        let mut brute = Vec::new();
        for (i, &a) in edges.iter().enumerate() {
            for (j, &b) in edges.iter().enumerate().skip(i + 1) {
                for &c in &edges[j + 1..] {
                    let share = |x: EdgeId, y: EdgeId| {
                        let vy = scene.edge_vertices(y);
                        scene.edge_vertices(x).iter().any(|v| vy.contains(v))
                    };
                    if share(a, b) || share(a, c) || share(b, c) {
                        continue;
                    }
                    triples_seen += 1;
                    brute.extend(eseee_triple(&k, &scene, es, [a, b, c], eps));
                }
            }
        }
        let key = |c: &epsvis::EseeeCandidate| (c.edges, c.root);
        let got_keys: BTreeSet<_> = got.iter().map(key).collect();
        let brute_keys: BTreeSet<_> = brute.iter().map(key).collect();
        assert_eq!(got_keys.len(), got.len(), "a triple came out twice");
        assert_eq!(got_keys, brute_keys, "hourglass pairs and all triples differ");
        for c in &got {
            let segs: Vec<[DVec3; 2]> = std::iter::once(es)
                .chain(c.edges.map(|e| scene.edge_points(e)))
                .collect();
            assert!(certified(c.line, &segs, eps), "uncertified {c:?}");
            let on = es[0] + c.light_param * (es[1] - es[0]);
            assert!(
                on.distance(c.line.origin) <= eps * (1.0 + EPS_TEST_ETA) + 1e-14,
                "origin off the light edge: {c:?}"
            );
            assert!((0.0..=1.0).contains(&c.light_param));
            assert!(c.edges.windows(2).all(|w| w[0] < w[1]));
        }
        // The silhouette-restricted search equals all triples of edges that can be
        // silhouettes from the light edge, and the filter keeps every edge that is a
        // silhouette seen from the line's own origin.
        let allowed = |e: EdgeId| may_be_silhouette_from(&k, &scene, e, es, eps);
        let sil: BTreeSet<_> = eseee_silhouettes(&k, &hits, es, eps)
            .expect("valid inputs")
            .iter()
            .map(key)
            .collect();
        let brute_sil: BTreeSet<_> = brute
            .iter()
            .filter(|c| c.edges.iter().all(|&e| allowed(e)))
            .map(key)
            .collect();
        assert_eq!(sil, brute_sil, "silhouette-restricted search and triples differ");
        for c in &brute {
            for &e in &c.edges {
                let seen = epsvis::predicates::edge_silhouette(
                    &k,
                    &scene,
                    e,
                    epsvis::predicates::Viewer::Point(c.line.origin),
                );
                assert!(
                    allowed(e) || !seen.is_silhouette(),
                    "{e:?} is a silhouette from {:?} but was filtered out",
                    c.line.origin
                );
            }
        }
        filtered += got.len() - sil.len();
        lines += got.len();
    }
    println!("EsEEE lines {lines} from {triples_seen} triples, {filtered} with an edge that cannot be a silhouette");
    assert!(lines > 10, "too few EsEEE lines to compare: {lines}");
}

/// The distance from `p` to the polyline.
fn polyline_dist(p: DVec3, pts: &[DVec3]) -> f64 {
    pts.windows(2)
        .map(|w| {
            let d = w[1] - w[0];
            let t = ((p - w[0]).dot(d) / d.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
            (w[0] + d * t).distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

fn trace(es: [DVec3; 2], e1: [DVec3; 2], e2: [DVec3; 2], s: f64, y: f64) -> Option<DVec3> {
    let l = esee_line(es, e1, e2, s)?;
    let r = l.dir();
    (r.y != 0.0).then(|| l.origin + r * ((y - l.origin.y) / r.y))
}

#[test]
fn quadric_polylines_stay_within_tolerance() {
    let mut rng = Rng(75);
    let (mut sampled, mut capped, mut worst) = (0usize, 0usize, 0.0f64);
    for _ in 0..3000 {
        let es = [
            DVec3::new(-1.0, 3.0, 0.0) + rng.point(0.3),
            DVec3::new(1.0, 3.0, 0.0) + rng.point(0.3),
        ];
        let e1 = [rng.point(1.0) + DVec3::Y * 1.5, rng.point(1.0) + DVec3::Y * 1.5];
        let e2 = [rng.point(1.0) + DVec3::Y * 1.0, rng.point(1.0) + DVec3::Y * 1.0];
        let Some(span) = esee_span(es, e1, e2, 1e-9) else {
            continue;
        };
        let tol = rng.log_uniform(-4.0, -2.0);
        let plane = (DVec3::ZERO, DVec3::Y);
        let Ok(poly) = quadric_polyline(es, e1, e2, span, plane, tol, 4000) else {
            continue;
        };
        if poly.capped {
            capped += 1;
            continue;
        }
        sampled += 1;
        for i in 0..=2000 {
            let s = span[0] + (span[1] - span[0]) * i as f64 / 2000.0;
            let Some(p) = trace(es, e1, e2, s, 0.0) else { continue };
            let d = polyline_dist(p, &poly.points) / tol;
            worst = worst.max(d);
        }
    }
    println!("sampled {sampled}, capped {capped}, worst deviation / tol {worst:.4}");
    assert!(sampled > 300, "too few swaths sampled: {sampled}");
    assert!(worst <= 1.0 + 1e-6, "curve leaves the polyline by {worst} tol");
}

#[test]
fn planar_swaths_give_straight_two_point_traces() {
    let mut rng = Rng(76);
    for _ in 0..200 {
        let es = [
            DVec3::new(-1.0, 3.0, 0.0) + rng.point(0.3),
            DVec3::new(1.0, 3.0, 0.0) + rng.point(0.3),
        ];
        // E1 and E2 through a common point O: the swath is the fan from O over Es.
        let o = rng.point(0.5) + DVec3::Y * 1.5;
        // Nearly horizontal directions: the plane of E1 and E2 (where the fan's line is
        // undefined) stays away from the light edge.
        let flat = |rng: &mut Rng| rng.point(0.5) * DVec3::new(1.0, 0.1, 1.0);
        let (d1, d2) = (flat(&mut rng), flat(&mut rng));
        let e1 = [o + d1, o - d1 * (0.2 + rng.unit().abs())];
        let e2 = [o + d2, o - d2 * (0.2 + rng.unit().abs())];
        assert!(is_planar(es, e1, e2, 1e-9));
        let poly = quadric_polyline(es, e1, e2, [0.0, 1.0], (DVec3::ZERO, DVec3::Y), 1e-6, 1000).expect("defined");
        assert_eq!(poly.points.len(), 2, "{poly:?}");
        for i in 0..=100 {
            if let Some(p) = trace(es, e1, e2, i as f64 / 100.0, 0.0) {
                assert!(polyline_dist(p, &poly.points) <= 1e-6);
            }
        }
    }
    // A generic configuration is not planar and its trace is curved.
    let es = [DVec3::new(-1.0, 3.0, 0.0), DVec3::new(1.0, 3.0, 0.0)];
    let e1 = [DVec3::new(0.0, 2.0, -1.0), DVec3::new(0.0, 2.0, 1.0)];
    let e2 = [DVec3::new(-1.0, 1.0, -1.0), DVec3::new(1.0, 1.2, 1.0)];
    assert!(!is_planar(es, e1, e2, 1e-9));
    let poly = quadric_polyline(es, e1, e2, [0.0, 1.0], (DVec3::ZERO, DVec3::Y), 1e-6, 1000).expect("defined");
    assert!(poly.points.len() > 2);
}

#[test]
fn esee_spans_end_where_the_lines_leave_the_edges() {
    let mut rng = Rng(77);
    let eps = 1e-9;
    let (mut ends, mut spans_seen) = (0usize, 0usize);
    // Within ε(1 ± 1e-5): the spans use the plain f64 test, the kernel's answers for
    // some ε' within η of ε.
    let meets = |es, e1: [DVec3; 2], e2: [DVec3; 2], s, d: f64| {
        esee_line(es, e1, e2, s).is_some_and(|l| within(e1, l, d) && within(e2, l, d))
    };
    let (wide, narrow) = (eps * (1.0 + 1e-5), eps * (1.0 - 1e-5));
    for _ in 0..2000 {
        let es = [rng.point(1.0) + DVec3::Y * 3.0, rng.point(1.0) + DVec3::Y * 3.0];
        let e1 = [rng.point(1.0) + DVec3::Y * 1.5, rng.point(1.0) + DVec3::Y * 1.5];
        let e2 = [rng.point(1.0), rng.point(1.0)];
        let spans = esee_spans(es, e1, e2, eps);
        for [lo, hi] in &spans {
            spans_seen += 1;
            for u in [0.0, 0.3, 0.5, 0.7, 1.0] {
                assert!(meets(es, e1, e2, lo + u * (hi - lo), wide), "inside span rejected");
            }
            for (x, dir) in [(*lo, -1.0), (*hi, 1.0)] {
                let out = x + dir * 1e-9;
                if (0.0..=1.0).contains(&out) {
                    ends += 1;
                    assert!(!meets(es, e1, e2, out + dir * 1e-7, narrow), "span stops early at {x}");
                }
            }
        }
        // Between spans and outside them, samples are rejected.
        for i in 0..=200 {
            let s = i as f64 / 200.0;
            if meets(es, e1, e2, s, narrow) {
                assert!(
                    spans.iter().any(|[a, b]| (a - 1e-9..=b + 1e-9).contains(&s)),
                    "accepted {s} outside spans"
                );
            }
        }
    }
    println!("spans {spans_seen}, interior ends {ends}");
    assert!(spans_seen > 100 && ends > 100);
}

#[test]
fn bad_inputs_get_typed_errors_and_results_do_not_depend_on_threads() {
    use epsvis::{EseeeError, QuadricError, eseee_candidates};
    let mut rng = Rng(78);
    let k = FilteredKernel::new();
    let scene = random_scene(&mut rng, 14, 0.6);
    let hits = GridHits::new(&scene, &k, 1e-9);
    let es = [DVec3::new(-0.8, 1.6, -0.2), DVec3::new(0.7, 1.7, 0.4)];
    let unknown = EdgeId(scene.edge_count() as u32);
    assert_eq!(
        eseee_candidates(&k, &hits, es, unknown, 1e-9),
        Err(EseeeError::UnknownEdge(unknown))
    );
    assert!(matches!(
        eseee_candidates(&k, &hits, es, EdgeId(0), 1e-3),
        Err(EseeeError::Eps { .. })
    ));
    assert_eq!(
        eseee_all(&k, &hits, [es[0], es[0]], 1e-9),
        Err(EseeeError::LightEdge([es[0], es[0]]))
    );
    assert!(Hourglass::new([es[0], es[0]], es, hits.grid().bounds()).is_none());
    assert!(Hourglass::new(es, [es[0] * 2.0 - es[1], es[1] * 2.0 - es[0]], hits.grid().bounds()).is_none());
    let (e1, e2) = (
        [DVec3::new(0.0, 2.0, -1.0), DVec3::new(0.0, 2.0, 1.0)],
        [DVec3::X, DVec3::Z],
    );
    let plane = (DVec3::ZERO, DVec3::Y);
    let q = |tol, span, plane, max| quadric_polyline(es, e1, e2, span, plane, tol, max);
    assert_eq!(q(0.0, [0.0, 1.0], plane, 10), Err(QuadricError::Tolerance(0.0)));
    assert_eq!(q(1e-3, [1.0, 0.0], plane, 10), Err(QuadricError::Span([1.0, 0.0])));
    assert_eq!(
        q(1e-3, [0.0, 1.0], (DVec3::ZERO, DVec3::ZERO), 10),
        Err(QuadricError::Plane(DVec3::ZERO, DVec3::ZERO))
    );
    assert_eq!(q(1e-3, [0.0, 1.0], plane, 1), Err(QuadricError::MaxPoints(1)));
    let capped = q(1e-12, [0.0, 1.0], plane, 5).expect("defined");
    assert!(capped.capped && capped.points.len() <= 5, "{capped:?}");
    let run = |threads| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        pool.install(|| eseee_all(&k, &hits, es, 1e-9).expect("valid"))
    };
    assert_eq!(run(1), run(2));
}

#[test]
fn the_silhouette_filter_prunes_a_closed_mesh_and_keeps_every_line() {
    let k = FilteredKernel::new();
    // A closed sphere under a small light edge: only its rim can be a silhouette.
    let (vs, fs) = epsvis::uv_sphere(DVec3::ZERO, 1.0, 5, 8);
    let sphere = Scene::from_faces(vs, fs).expect("a sphere");
    let es_far = [DVec3::new(-0.3, 2.5, -0.2), DVec3::new(0.4, 2.6, 0.3)];
    let rim = sphere
        .edge_ids()
        .filter(|&e| may_be_silhouette_from(&k, &sphere, e, es_far, 1e-9))
        .count();
    assert!(
        rim * 4 < sphere.edge_count(),
        "sphere: {rim} of {} edges kept",
        sphere.edge_count()
    );
    // Three closed bars crossing at three heights, under a light edge.
    let (mut vs, mut fs) = (Vec::new(), Vec::new());
    let bars = [
        (DVec3::new(0.0, 1.0, 0.0), DVec3::new(1.5, 0.1, 0.1)),
        (DVec3::new(0.1, 1.5, 0.0), DVec3::new(0.1, 0.1, 1.5)),
        (DVec3::new(-0.1, 2.0, 0.1), DVec3::new(1.1, 0.1, 1.1)),
    ];
    for (c, h) in bars {
        let base = vs.len() as u32;
        for i in 0..8u32 {
            let s = |b: u32| if i & b != 0 { 1.0 } else { -1.0 };
            let mut d = DVec3::new(s(1) * h.x, s(2) * h.y, s(4) * h.z);
            if h.x > 1.0 && h.z > 1.0 {
                // The third bar runs along the diagonal: a thin box turned by 45°.
                let along = s(1) * h.x;
                let across = s(4) * 0.1;
                d = DVec3::new(along + across, s(2) * h.y, along - across) * std::f64::consts::FRAC_1_SQRT_2;
            }
            vs.push(c + d);
        }
        for q in [
            [0, 4, 6, 2],
            [1, 3, 7, 5],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 2, 3, 1],
            [4, 5, 7, 6],
        ] {
            fs.push(q.iter().map(|i| base + i).collect::<Vec<u32>>());
        }
    }
    let scene = Scene::from_faces(vs, fs).expect("three bars");
    let eps = 1e-9;
    let hits = GridHits::new(&scene, &k, eps);
    let es = [DVec3::new(-0.3, 3.0, -0.2), DVec3::new(0.4, 3.1, 0.3)];
    let edges: Vec<EdgeId> = scene.edge_ids().collect();
    let kept: Vec<EdgeId> = edges
        .iter()
        .copied()
        .filter(|&e| may_be_silhouette_from(&k, &scene, e, es, eps))
        .collect();
    assert!(
        kept.len() < edges.len(),
        "{} of {} edges kept: the filter prunes",
        kept.len(),
        edges.len()
    );
    let all: BTreeSet<_> = eseee_all(&k, &hits, es, eps)
        .expect("valid")
        .into_iter()
        .filter(|c| {
            c.edges.iter().all(|&e| {
                epsvis::predicates::edge_silhouette(&k, &scene, e, epsvis::predicates::Viewer::Point(c.line.origin))
                    .is_silhouette()
            })
        })
        .map(|c| (c.edges, c.root))
        .collect();
    let sil: BTreeSet<_> = eseee_silhouettes(&k, &hits, es, eps)
        .expect("valid")
        .into_iter()
        .map(|c| (c.edges, c.root))
        .collect();
    println!(
        "bars: {} of {} edges can be silhouettes; {} lines through three silhouettes, {} found",
        kept.len(),
        edges.len(),
        all.len(),
        sil.len()
    );
    assert!(!all.is_empty(), "lines through three silhouette edges to compare");
    assert!(all.is_subset(&sil), "a line through three silhouette edges was pruned");
}
