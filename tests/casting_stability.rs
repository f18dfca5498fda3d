//! Stability where methods fail (§5.1): rays through the places where naive casting
//! leaks light. For each configuration a fixed set of rays enters a surface (a closed
//! mesh, a floor with a T-junction, two coplanar faces with a gap narrower than ε, a
//! sliver). The truth is the oracle's exact ε-casting: whether the ray is blocked at
//! its entry point. A method *fails* on a ray when it disagrees: it lets through a ray
//! the oracle blocks (a leak) or blocks one the oracle lets through. The naive method
//! (ε = 0, plain f64 signs, no multiface, no BlockerFan) must fail at least once, so
//! the cases are really hard; the ε method (filtered signs) must never fail.

use epsvis::{BruteHits, CastMode, FilteredKernel, Kernel, Line, PlainKernel, Scene, cast_esl};
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;
use common::Rng;

const EPS: f64 = 1e-6;

/// A closed latitude–longitude sphere of radius 1, poles on z (triangles).
fn sphere(bands: u32, sectors: u32) -> Scene {
    epsvis::lat_long_sphere(bands, sectors).expect("a valid sphere")
}

/// Whether casting from `origin` through the surface point `entry` finds a blocker
/// at the entry (within a few ε of it).
fn blocked_at_entry<K: Kernel>(k: &K, scene: &Scene, origin: DVec3, entry: DVec3, eps: f64, mode: CastMode) -> bool {
    let line = Line::new(origin, entry);
    let out = cast_esl(k, scene, &BruteHits { scene, kernel: k }, line, &[], eps, mode);
    out.blocker
        .is_some_and(|b| (b.point - entry).length() <= 4.0 * EPS.max(eps) + 1e-12)
}

/// The oracle's exact ε-casting: blocked at the entry point.
fn truth(scene: &Scene, origin: DVec3, entry: DVec3) -> bool {
    let mesh = common::mesh_of(scene);
    let line = oracle::Line::new(origin.to_array(), entry.to_array());
    let cast = oracle::cast(&mesh, line, &[], EPS).expect("valid input");
    let dir = entry - origin;
    cast.blocker
        .is_some_and(|b| ((b.contact.to_f64() - 1.0) * dir.length()).abs() <= 4.0 * EPS)
}

/// Counts the rays on which the naive and the ε method disagree with the oracle, and
/// the rays the oracle blocks.
fn failures(scene: &Scene, rays: &[(DVec3, DVec3)]) -> (usize, usize, usize) {
    let fk = FilteredKernel::new();
    let (mut naive, mut eps, mut blocked) = (0, 0, 0);
    for &(o, p) in rays {
        let t = truth(scene, o, p);
        blocked += usize::from(t);
        naive += usize::from(blocked_at_entry(&PlainKernel, scene, o, p, 0.0, CastMode::Naive) != t);
        eps += usize::from(blocked_at_entry(&fk, scene, o, p, EPS, CastMode::Epsilon) != t);
    }
    (naive, eps, blocked)
}

fn assert_hard_and_stable(name: &str, scene: &Scene, rays: &[(DVec3, DVec3)]) {
    let (naive, eps, blocked) = failures(scene, rays);
    println!(
        "{name}: {} rays ({blocked} blocked by the oracle), naive fails {naive}, ε method fails {eps}",
        rays.len()
    );
    assert!(
        naive > 0,
        "{name}: the naive method never failed: the configuration is not hard"
    );
    assert_eq!(eps, 0, "{name}: the ε method disagrees with the oracle");
}

/// Rays from far outside towards the centre, entering near each vertex: at a rounded
/// point a few ulps off the vertex, inside its fan.
#[test]
fn rays_through_shared_vertices_of_a_closed_mesh() {
    let s = sphere(5, 7);
    let mut rng = Rng(7);
    let rays: Vec<(DVec3, DVec3)> = (0..s.vertex_count() as u32)
        .flat_map(|i| {
            let p = s.vertex(epsvis::VertexId(i));
            let origin = p * 5.0 + rng.point(0.5);
            (0..8).map(move |k| (origin, p * (1.0 - f64::EPSILON * k as f64)))
        })
        .collect();
    assert_hard_and_stable("shared vertex", &s, &rays);
}

/// Rays entering at rounded points of shared edges (f64 interpolation, so the point is
/// only nearly on the edge).
#[test]
fn rays_along_shared_edges_of_a_closed_mesh() {
    let s = sphere(5, 7);
    let mut rng = Rng(11);
    let rays: Vec<(DVec3, DVec3)> = (0..s.edge_count() as u32)
        .flat_map(|e| {
            let [a, b] = s.edge_points(epsvis::EdgeId(e));
            let ts: Vec<f64> = (0..6).map(|_| 0.5 + 0.45 * rng.unit()).collect();
            let origin = (a + b) * 3.0 + rng.point(0.3);
            ts.into_iter().map(move |t| (origin, a + t * (b - a)))
        })
        .collect();
    assert_hard_and_stable("shared edge", &s, &rays);
}

/// A floor made of one big triangle and two small ones whose shared vertex lies on
/// the big triangle's edge (a T-junction, no connectivity across it).
#[test]
fn rays_through_a_t_junction() {
    let v = vec![
        DVec3::new(0., 0., 0.),
        DVec3::new(2., 0., 0.),
        DVec3::new(1., 2., 0.),
        DVec3::new(1., 0., 0.), // on the edge (0, 1): the T-junction
        DVec3::new(0., -2., 0.),
        DVec3::new(2., -2., 0.),
    ];
    let f = vec![vec![0, 1, 2], vec![0, 4, 3], vec![3, 4, 5], vec![3, 5, 1]];
    let s = Scene::from_faces(v, f).unwrap();
    let t = DVec3::new(1., 0., 0.);
    let mut rng = Rng(13);
    let rays: Vec<(DVec3, DVec3)> = (0..64)
        .map(|i| {
            let origin = DVec3::new(rng.unit(), rng.unit(), 3.0 + rng.unit());
            let off = DVec3::new(0.0, f64::EPSILON * (i % 8) as f64 - 4.0 * f64::EPSILON, 0.0);
            (origin, t + off)
        })
        .collect();
    assert_hard_and_stable("T-junction", &s, &rays);
}

/// Two coplanar squares, unconnected, with a gap narrower than ε between them.
#[test]
fn rays_through_a_gap_narrower_than_eps() {
    let g = 0.25 * EPS;
    let v = vec![
        DVec3::new(-1., -1., 0.),
        DVec3::new(0., -1., 0.),
        DVec3::new(0., 1., 0.),
        DVec3::new(-1., 1., 0.),
        DVec3::new(g, -1., 0.),
        DVec3::new(1., -1., 0.),
        DVec3::new(1., 1., 0.),
        DVec3::new(g, 1., 0.),
    ];
    let s = Scene::from_faces(v, vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7]]).unwrap();
    let mut rng = Rng(17);
    let rays: Vec<(DVec3, DVec3)> = (0..64)
        .map(|_| {
            let entry = DVec3::new(g * (0.5 + 0.4 * rng.unit()), 0.8 * rng.unit(), 0.0);
            (DVec3::new(rng.unit(), rng.unit(), 2.0), entry)
        })
        .collect();
    assert_hard_and_stable("coplanar gap", &s, &rays);
}

/// A closed sphere in which one triangle is replaced by a sliver and its partner,
/// so that a vertex sits a hair (below ε) off the edge it splits.
#[test]
fn rays_grazing_a_sliver() {
    // Square pyramid, base split along its diagonal with a vertex pushed a hair off
    // the diagonal: the two base triangles become a sliver and its complement.
    let s = epsvis::sliver_pyramid(0.1 * EPS).expect("a valid pyramid");
    s.assert_well_formed();
    let mut rng = Rng(19);
    let rays: Vec<(DVec3, DVec3)> = (0..64)
        .map(|_| {
            let t = 0.5 + 0.45 * rng.unit();
            let entry = DVec3::new(-1., -1., 0.) + t * DVec3::new(2., 2., 0.);
            (DVec3::new(rng.unit() * 0.2, rng.unit() * 0.2, -3.0), entry)
        })
        .collect();
    assert_hard_and_stable("sliver", &s, &rays);
}
