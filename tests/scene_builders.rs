//! The procedural benchmark scenes: closed, outward-oriented spheres and tori, the
//! `spheres_over_floor` family's triangle counts, and `with_floor` on the bunny.

use epsvis::{
    FLOOR_OBJECT, FaceId, LoadOptions, SPHERES_OVER_FLOOR, Scene, SceneError, floor_quad, spheres_over_floor, torus,
    uv_sphere, with_floor,
};
use glam::{DVec2, DVec3};

/// Relative tolerance on the triangle counts of `spheres_over_floor`.
const COUNT_TOLERANCE: f64 = 0.10;

fn scene((vertices, faces): (Vec<DVec3>, Vec<Vec<u32>>)) -> Scene {
    let s = Scene::from_faces(vertices, faces).expect("a valid scene");
    s.build_layers();
    s.assert_well_formed();
    s
}

/// Every edge on exactly two faces, consistently oriented.
fn assert_closed(s: &Scene) {
    assert!(s.edge_ids().all(|e| s.edge_faces(e).len() == 2));
    assert_eq!(s.boundary_edges().count(), 0);
    assert_eq!(s.non_manifold_edges().count(), 0);
    assert_eq!(s.inconsistently_oriented_edges().count(), 0);
    assert!(s.face_ids().all(|f| s.face(f).len() == 3), "triangles only");
}

fn euler(s: &Scene) -> i64 {
    s.vertex_count() as i64 - s.edge_count() as i64 + s.face_count() as i64
}

/// The signed volume enclosed (positive for outward-oriented faces).
fn signed_volume(s: &Scene) -> f64 {
    s.face_ids()
        .map(|f| {
            let p: Vec<DVec3> = s.face_points(f).collect();
            (1..p.len() - 1).map(|i| p[0].dot(p[i].cross(p[i + 1]))).sum::<f64>() / 6.0
        })
        .sum()
}

/// No two vertices at the same point (poles and seams are shared, not duplicated).
fn assert_no_duplicate_vertices(s: &Scene) {
    let mut keys: Vec<[u64; 3]> = s
        .vertices()
        .iter()
        .map(|p| p.to_array().map(|c| (c + 0.0).to_bits()))
        .collect();
    keys.sort_unstable();
    let before = keys.len();
    keys.dedup();
    assert_eq!(keys.len(), before, "duplicate vertices");
}

#[test]
fn spheres_are_closed_outward_and_of_genus_zero() {
    for (stacks, slices) in [(2, 3), (3, 4), (8, 16), (31, 7)] {
        let s = scene(uv_sphere(DVec3::new(1.0, -2.0, 0.5), 1.5, stacks, slices));
        assert_closed(&s);
        assert_no_duplicate_vertices(&s);
        assert_eq!(euler(&s), 2, "{stacks}x{slices}");
        assert_eq!(s.face_count(), (2 * slices * (stacks - 1)) as usize);
        let volume = signed_volume(&s);
        let ball = 4.0 / 3.0 * std::f64::consts::PI * 1.5f64.powi(3);
        assert!(volume > 0.0 && volume < ball, "volume {volume}");
    }
    let fine = signed_volume(&scene(uv_sphere(DVec3::ZERO, 1.0, 64, 128)));
    assert!((fine / (4.0 / 3.0 * std::f64::consts::PI) - 1.0).abs() < 0.01);
}

#[test]
fn tori_are_closed_outward_and_of_genus_one() {
    for (rings, sides) in [(3, 3), (12, 8), (40, 17)] {
        let s = scene(torus(DVec3::new(0.0, 1.0, 0.0), 2.0, 0.5, rings, sides));
        assert_closed(&s);
        assert_no_duplicate_vertices(&s);
        assert_eq!(euler(&s), 0, "{rings}x{sides}");
        assert_eq!(s.face_count(), (2 * rings * sides) as usize);
        assert!(signed_volume(&s) > 0.0);
    }
    let fine = signed_volume(&scene(torus(DVec3::ZERO, 2.0, 0.5, 200, 100)));
    let exact = 2.0 * std::f64::consts::PI.powi(2) * 2.0 * 0.25;
    assert!((fine / exact - 1.0).abs() < 0.01, "{fine} vs {exact}");
}

#[test]
fn tessellation_counts_are_clamped_not_rejected() {
    let s = scene(uv_sphere(DVec3::ZERO, 1.0, 0, 0));
    assert_closed(&s);
    assert_eq!(s.face_count(), 6);
    let t = scene(torus(DVec3::ZERO, 1.0, 0.25, 1, 0));
    assert_closed(&t);
    assert_eq!(t.face_count(), 18);
    // Degenerate sizes do not panic.
    let _ = uv_sphere(DVec3::splat(f64::NAN), -1.0, 4, 4);
    let _ = torus(DVec3::ZERO, 0.0, 0.0, 4, 4);
}

#[test]
fn the_floor_quad_faces_up() {
    let s = scene(floor_quad(DVec2::new(-1.0, -2.0), DVec2::new(3.0, 1.0), 0.25));
    assert_eq!(s.face_count(), 1);
    let p: Vec<DVec3> = s.face_points(FaceId(0)).collect();
    let n = (p[1] - p[0]).cross(p[2] - p[0]);
    assert!(n.y > 0.0 && n.x == 0.0 && n.z == 0.0);
    assert!(p.iter().all(|q| q.y == 0.25));
}

#[test]
fn spheres_over_floor_hits_the_target_counts() {
    for target in [1_000, 2_000, 5_000, 10_000, 20_000, 50_000, 100_000] {
        let s = spheres_over_floor(target);
        let count = s.face_count() as f64;
        let error = (count / target as f64 - 1.0).abs();
        assert!(error < COUNT_TOLERANCE, "target {target}: {count} faces");
        let names: Vec<&str> = s.objects().iter().map(|o| o.name.as_str()).collect();
        assert_eq!(names, ["sphere0", "sphere1", "sphere2", "sphere3", FLOOR_OBJECT]);
        assert_eq!(s.objects()[4].faces.len(), 1);
        assert_eq!(s.bbox().0.y, 0.0, "the floor is the lowest part");
    }
}

#[test]
fn spheres_over_floor_is_closed_spheres_above_a_floor() {
    let s = spheres_over_floor(3_000);
    s.build_layers();
    s.assert_well_formed();
    assert_eq!(s.inconsistently_oriented_edges().count(), 0);
    assert_eq!(s.non_manifold_edges().count(), 0);
    assert_eq!(s.boundary_edges().count(), 4, "only the floor's sides are boundary");
    for (o, (c, r)) in s.objects().iter().zip(SPHERES_OVER_FLOOR) {
        let lowest = o
            .faces
            .clone()
            .flat_map(|f| s.face_points(FaceId(f)).collect::<Vec<_>>())
            .fold(f64::INFINITY, |m, p| m.min(p.y));
        assert!((lowest - (c[1] - r)).abs() < 1e-12, "{} reaches its south pole", o.name);
        assert!(lowest > 0.0, "{} floats above the floor", o.name);
    }
    for target in [0, 1, 48] {
        assert!(spheres_over_floor(target).face_count() >= 49);
    }
}

fn bunny() -> Scene {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/stanford-bunny.obj");
    Scene::load_obj(path, &LoadOptions::default())
        .expect("the bunny loads")
        .0
}

#[test]
fn the_bunny_stands_on_a_floor() {
    let b = bunny();
    let lowest = b.vertices().iter().fold(f64::INFINITY, |m, p| m.min(p.y));
    let s = with_floor(&b, 0.5).expect("a floor");
    assert_eq!(s.face_count(), b.face_count() + 1);
    assert_eq!(s.vertex_count(), b.vertex_count() + 4);
    assert_eq!(&s.vertices()[..b.vertex_count()], b.vertices());
    assert_eq!(&s.objects()[..b.objects().len()], b.objects());
    let floor = s.objects().last().expect("objects");
    assert_eq!(floor.name, FLOOR_OBJECT);
    assert_eq!(floor.faces.len(), 1);
    let p: Vec<DVec3> = s.face_points(FaceId(floor.faces.start)).collect();
    assert!(
        p.iter().all(|q| q.y == lowest),
        "the floor's plane touches the lowest vertex"
    );
    assert!((p[1] - p[0]).cross(p[2] - p[0]).y > 0.0, "facing up");
    let (lo, hi) = b.bbox();
    let pad = 0.5 * b.diagonal();
    let (flo, fhi) = (s.bbox().0, s.bbox().1);
    assert!((flo.x - (lo.x - pad)).abs() < 1e-12 && (fhi.z - (hi.z + pad)).abs() < 1e-12);
    assert_eq!(s.bbox().1.y, hi.y);
}

#[test]
fn with_floor_rejects_bad_margins() {
    let s = scene(uv_sphere(DVec3::ZERO, 1.0, 4, 6));
    for margin in [-0.1, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            with_floor(&s, margin),
            Err(SceneError::InvalidTolerance { .. })
        ));
    }
    assert!(matches!(
        with_floor(&s, 1e200),
        Err(SceneError::CoordinateOutOfRange { .. })
    ));
    let flat = with_floor(&s, 0.0).expect("a zero margin is the footprint");
    assert_eq!(flat.bbox(), s.bbox());
}
