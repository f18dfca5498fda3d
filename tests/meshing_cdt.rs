//! The meshing layer (§6.5): constrained Delaunay triangulation of receiver faces along
//! their constraints, the regions it cuts out, and the OBJ output.
//!
//! Run with `cargo test --test meshing_cdt -- --nocapture` to see the counts.

use epsvis::{
    Constraint, ConstraintKind, FaceId, FaceMesh, MeshSummary, Scene, Shade, mesh_face, mesh_faces, write_mtl,
    write_obj, write_obj_with_mtllib,
};
use glam::{DVec2, DVec3};
use proptest::prelude::*;

/// Relative tolerance on areas (against the face's area), on top of the slack for moving
/// vertices by [`POSITION_REL_TOL`]: each triangle's area is rounded to a few ulps of the
/// face's squared size, so 10⁻⁹ is six orders of magnitude over f64 noise, yet a missing
/// or doubled triangle of a chord or crossing configuration is far larger.
const AREA_REL_TOL: f64 = 1e-9;

/// How far (in snapping tolerances) a point of an inserted constraint may be from the
/// mesh's constraint and border edges: snapping moves an endpoint by at most one
/// tolerance and splitting at vertices within one tolerance bends the chain by at most
/// one more (crossings found in later rounds are placed exactly); 4 leaves a factor 2.
const COVER_TOL_FACTOR: f64 = 4.0;

/// Position slack, relative to the largest coordinate magnitude of the face: lifting a
/// point from the face plane to 3D rounds it by a few ulps of its coordinates (≈ 10⁻¹⁶
/// each); 10⁻¹⁴ is about ninety ulps, and a tenth of the meshing's own smallest
/// tolerance (`SNAP_MAGNITUDE_FLOOR_REL`), so the checks stay finer than the mesh.
const POSITION_REL_TOL: f64 = 1e-14;

/// Relative slack for "the sample is one inradius from each side of its triangle".
const INRADIUS_REL_TOL: f64 = 1e-6;

/// The number of fuzz cases: enough for every generator branch to occur many times, and
/// the whole file runs in a few seconds.
const FUZZ_CASES: u32 = 4000;

// ---------------------------------------------------------------------------------------
// Helpers.

fn unit_square() -> Scene {
    let v = vec![
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(0.0, 1.0, 0.0),
    ];
    Scene::from_faces(v, vec![vec![0, 1, 2, 3]]).expect("valid square")
}

fn shadow(a: [f64; 3], b: [f64; 3]) -> Constraint {
    Constraint {
        a: DVec3::from_array(a),
        b: DVec3::from_array(b),
        kind: ConstraintKind::Shadow,
    }
}

fn face_vector_area(scene: &Scene, f: FaceId) -> DVec3 {
    let p: Vec<DVec3> = scene.face_points(f).collect();
    let mut n = DVec3::ZERO;
    for i in 1..p.len() - 1 {
        n += (p[i] - p[0]).cross(p[i + 1] - p[0]);
    }
    n * 0.5
}

fn triangle_vector_area(m: &FaceMesh, t: [u32; 3]) -> DVec3 {
    let [a, b, c] = t.map(|i| m.vertices[i as usize]);
    (b - a).cross(c - a) * 0.5
}

fn segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let d = b - a;
    let len2 = d.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + d * t)
}

fn region_areas(m: &FaceMesh) -> Vec<f64> {
    let mut areas = vec![0.0; m.regions.len()];
    for (t, &r) in m.triangles.iter().zip(&m.triangle_region) {
        areas[r as usize] += triangle_vector_area(m, *t).length();
    }
    areas
}

/// Every property the mesh of one face must have, whatever its constraints.
fn check_mesh(scene: &Scene, m: &FaceMesh) {
    let r = &m.report;
    assert_eq!(
        r.accounted(),
        r.constraints_given,
        "every constraint has one outcome: {r:?}"
    );
    assert_eq!(r.constraints_refused, r.refused.len());
    assert_eq!(m.inserted.len(), r.constraints_inserted);
    check_area_and_orientation(scene, m);
    check_partition(scene, m);
    check_adjacency(m);
    check_samples(scene, m);
    check_coverage(m);
}

/// The position slack of a face: [`POSITION_REL_TOL`] of its largest coordinate.
fn position_tolerance(scene: &Scene, f: FaceId) -> f64 {
    POSITION_REL_TOL * scene.face_points(f).map(|p| p.abs().max_element()).fold(0.0, f64::max)
}

fn perimeter(m: &FaceMesh, t: [u32; 3]) -> f64 {
    let [a, b, c] = t.map(|i| m.vertices[i as usize]);
    a.distance(b) + b.distance(c) + c.distance(a)
}

/// The slack on a sum of triangle areas: [`AREA_REL_TOL`] of the face's area, plus the
/// change of each triangle's area when its corners move by the position slack (at most
/// that slack times its perimeter).
fn area_slack<'a>(scene: &Scene, m: &FaceMesh, triangles: impl Iterator<Item = &'a [u32; 3]>) -> f64 {
    let pos = position_tolerance(scene, m.face);
    AREA_REL_TOL * face_vector_area(scene, m.face).length() + pos * triangles.map(|&t| perimeter(m, t)).sum::<f64>()
}

/// The triangles tile the face: same total area, all oriented like the face.
fn check_area_and_orientation(scene: &Scene, m: &FaceMesh) {
    let face = face_vector_area(scene, m.face);
    let total: f64 = m.triangles.iter().map(|&t| triangle_vector_area(m, t).length()).sum();
    let signed: DVec3 = m.triangles.iter().map(|&t| triangle_vector_area(m, t)).sum();
    let tol = area_slack(scene, m, m.triangles.iter());
    assert!(
        (total - face.length()).abs() <= tol,
        "area {total} vs face {}",
        face.length()
    );
    assert!((signed - face).length() <= tol, "vector area {signed} vs face {face}");
    let n = face.normalize();
    for &t in &m.triangles {
        assert!(triangle_vector_area(m, t).dot(n) >= -tol, "triangle {t:?} is flipped");
    }
}

/// The regions partition the triangles; their counts and areas match the labels.
fn check_partition(scene: &Scene, m: &FaceMesh) {
    assert_eq!(m.triangle_region.len(), m.triangles.len());
    assert!(!m.regions.is_empty());
    let mut counts = vec![0usize; m.regions.len()];
    for &r in &m.triangle_region {
        counts[r as usize] += 1;
    }
    let areas = region_areas(m);
    for (i, region) in m.regions.iter().enumerate() {
        assert!(counts[i] > 0, "region {i} is empty");
        assert_eq!(counts[i], region.triangles, "region {i} count");
        let (got, want) = (region.area, areas[i]);
        let mine = m
            .triangles
            .iter()
            .zip(&m.triangle_region)
            .filter(|(_, r)| **r as usize == i);
        let tol = area_slack(scene, m, mine.map(|(t, _)| t));
        assert!((got - want).abs() <= tol, "region {i} area {got} vs triangles {want}");
    }
    assert_eq!(counts.iter().sum::<usize>(), m.triangles.len());
}

/// Two triangles sharing an edge that is neither a constraint nor the border are in the
/// same region; regions are connected (flooding from the sample triangle reaches all).
fn check_adjacency(m: &FaceMesh) {
    use std::collections::{BTreeMap, BTreeSet};
    let walls: BTreeSet<[u32; 2]> = m.constraint_edges.iter().chain(&m.border_edges).copied().collect();
    let mut by_edge: BTreeMap<[u32; 2], Vec<usize>> = BTreeMap::new();
    for (i, t) in m.triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            by_edge.entry([a.min(b), a.max(b)]).or_default().push(i);
        }
    }
    let mut neighbours = vec![Vec::new(); m.triangles.len()];
    for (edge, tris) in &by_edge {
        assert!(tris.len() <= 2, "edge {edge:?} has {} triangles", tris.len());
        if tris.len() == 2 && !walls.contains(edge) {
            let (a, b) = (tris[0], tris[1]);
            assert_eq!(
                m.triangle_region[a], m.triangle_region[b],
                "open edge {edge:?} between regions"
            );
            neighbours[a].push(b);
            neighbours[b].push(a);
        }
    }
    for (r, region) in m.regions.iter().enumerate() {
        let mut seen = BTreeSet::from([region.sample_triangle as usize]);
        let mut stack = vec![region.sample_triangle as usize];
        while let Some(t) = stack.pop() {
            for &n in &neighbours[t] {
                if seen.insert(n) {
                    stack.push(n);
                }
            }
        }
        assert_eq!(seen.len(), region.triangles, "region {r} is not connected");
    }
}

/// Each sample lies in its triangle, one inradius from its sides, and inside the face.
fn check_samples(scene: &Scene, m: &FaceMesh) {
    let corners: Vec<DVec3> = scene.face_points(m.face).collect();
    let n = face_vector_area(scene, m.face).normalize();
    let pos_tol = position_tolerance(scene, m.face);
    // Signed distance of `s` to the line `pq`, positive on the face's inner side.
    let side = |p: DVec3, q: DVec3, s: DVec3| (q - p).cross(s - p).dot(n) / (q - p).length();
    for (r, region) in m.regions.iter().enumerate() {
        let t = m.triangles[region.sample_triangle as usize];
        assert_eq!(m.triangle_region[region.sample_triangle as usize] as usize, r);
        let [a, b, c] = t.map(|i| m.vertices[i as usize]);
        let s = region.sample;
        assert!(region.inradius > 0.0, "region {r} has no inradius");
        for (p, q) in [(a, b), (b, c), (c, a)] {
            let d = side(p, q, s);
            assert!(d >= -pos_tol, "sample of region {r} outside its triangle ({d})");
            let slack = INRADIUS_REL_TOL * region.inradius + pos_tol;
            assert!(
                (d - region.inradius).abs() <= slack,
                "sample {d} from a side, inradius {}",
                region.inradius
            );
        }
        for i in 0..corners.len() {
            let d = side(corners[i], corners[(i + 1) % corners.len()], s);
            assert!(
                d >= region.inradius - pos_tol,
                "sample of region {r} too close to the face border ({d})"
            );
        }
    }
}

/// Points of every inserted constraint lie on constraint or border edges.
fn check_coverage(m: &FaceMesh) {
    let tol = COVER_TOL_FACTOR * m.report.snap_tolerance;
    let edges: Vec<(DVec3, DVec3)> = m
        .constraint_edges
        .iter()
        .chain(&m.border_edges)
        .map(|e| (m.vertices[e[0] as usize], m.vertices[e[1] as usize]))
        .collect();
    for c in &m.inserted {
        for f in [0.0, 0.25, 0.5, 0.75, 1.0] {
            let p = c.a.lerp(c.b, f);
            let d = edges
                .iter()
                .map(|&(a, b)| segment_distance(p, a, b))
                .fold(f64::INFINITY, f64::min);
            assert!(
                d <= tol,
                "constraint {} at {f}: {d} from the constraint edges (tol {tol})",
                c.index
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// (a)–(d): fixed cases.

#[test]
fn face_without_constraints_is_one_region() {
    let scene = unit_square();
    let m = mesh_face(&scene, FaceId(0), &[], 1e-6);
    check_mesh(&scene, &m);
    assert_eq!(m.regions.len(), 1);
    assert!((m.regions[0].area - 1.0).abs() <= AREA_REL_TOL);
    assert!(m.constraint_edges.is_empty());
    assert_eq!(m.border_edges.len(), 4);
    println!(
        "no constraints: {} triangles, 1 region, sample {:?}",
        m.triangles.len(),
        m.regions[0].sample
    );
}

#[test]
fn one_chord_splits_a_square_in_two() {
    let scene = unit_square();
    let m = mesh_face(&scene, FaceId(0), &[shadow([0.3, 0.0, 0.0], [0.3, 1.0, 0.0])], 1e-6);
    check_mesh(&scene, &m);
    assert_eq!(m.regions.len(), 2);
    let mut areas = region_areas(&m);
    areas.sort_by(f64::total_cmp);
    assert!((areas[0] - 0.3).abs() <= AREA_REL_TOL && (areas[1] - 0.7).abs() <= AREA_REL_TOL);
    assert!((areas[0] + areas[1] - 1.0).abs() <= AREA_REL_TOL);
    assert_eq!(m.report.constraints_inserted, 1);
    println!("one chord: areas {areas:?}, {} triangles", m.triangles.len());
}

#[test]
fn crossing_chords_give_four_regions() {
    let scene = unit_square();
    let x = [
        shadow([0.0, 0.0, 0.0], [1.0, 1.0, 0.0]),
        shadow([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ];
    let m = mesh_face(&scene, FaceId(0), &x, 1e-6);
    check_mesh(&scene, &m);
    assert_eq!(m.regions.len(), 4);
    assert_eq!(m.report.crossings, 1);
    for a in region_areas(&m) {
        assert!((a - 0.25).abs() <= AREA_REL_TOL, "quarter {a}");
    }
    // A plus sign across the X: 8 regions, 5 crossings through one point plus none more.
    let plus = [
        x[0],
        x[1],
        shadow([0.5, -0.5, 0.0], [0.5, 1.5, 0.0]),
        shadow([-1.0, 0.5, 0.0], [2.0, 0.5, 0.0]),
    ];
    let m = mesh_face(&scene, FaceId(0), &plus, 1e-6);
    check_mesh(&scene, &m);
    assert_eq!(m.regions.len(), 8);
    println!(
        "X: 4 regions; X + plus: {} regions, {} crossings",
        m.regions.len(),
        m.report.crossings
    );
}

/// Meshes the square with `constraints` at ε = 10⁻⁶ and checks the mesh.
fn square_with(constraints: &[Constraint]) -> FaceMesh {
    let scene = unit_square();
    let m = mesh_face(&scene, FaceId(0), constraints, 1e-6);
    check_mesh(&scene, &m);
    m
}

#[test]
fn overlapping_and_nearly_coincident_constraints() {
    let eps = 1e-6;
    let chord = shadow([0.0, 0.5, 0.0], [1.0, 0.5, 0.0]);
    let same = square_with(&[chord, chord]);
    assert_eq!((same.regions.len(), same.report.constraints_inserted), (2, 2));
    let near = square_with(&[chord, shadow([0.2, 0.5 + 0.1 * eps, 0.0], [0.8, 0.5 + 0.1 * eps, 0.0])]);
    assert_eq!(near.regions.len(), 2, "0.1ε apart is the same line");
    let apart = square_with(&[
        chord,
        shadow([0.0, 0.5 + 10.0 * eps, 0.0], [1.0, 0.5 + 10.0 * eps, 0.0]),
    ]);
    assert_eq!(apart.regions.len(), 3, "10ε apart leaves a sliver region");
    let tilted = square_with(&[chord, shadow([0.0, 0.5 - 0.5 * eps, 0.0], [1.0, 0.5 + 0.5 * eps, 0.0])]);
    assert_eq!(tilted.regions.len(), 2, "crossing at a grazing angle within ε");
    let partial = square_with(&[
        shadow([0.0, 0.5, 0.0], [0.7, 0.5, 0.0]),
        shadow([0.3, 0.5, 0.0], [1.0, 0.5, 0.0]),
    ]);
    assert_eq!(partial.regions.len(), 2, "collinear overlapping pieces");
    let t = square_with(&[chord, shadow([0.4, 0.0, 0.0], [0.4, 0.5 - 0.5 * eps, 0.0])]);
    assert_eq!(t.regions.len(), 3, "a T-junction closed within ε");
    for m in [&same, &near, &apart, &tilted, &partial, &t] {
        assert_eq!(m.report.constraints_refused, 0);
    }
    println!(
        "overlaps: same {} / 0.1ε {} / 10ε {} / tilted {} / partial {} / T {} regions",
        same.regions.len(),
        near.regions.len(),
        apart.regions.len(),
        tilted.regions.len(),
        partial.regions.len(),
        t.regions.len()
    );
}

#[test]
fn degenerate_constraints_are_counted() {
    let eps = 1e-6;
    let border = square_with(&[
        shadow([0.2, 0.0, 0.0], [0.8, 0.0, 0.0]),
        shadow([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ]);
    assert_eq!((border.regions.len(), border.report.constraints_inserted), (1, 2));
    assert!(
        border.constraint_edges.is_empty(),
        "constraints on the border are border edges"
    );
    let near_border = square_with(&[shadow([0.2, 0.3 * eps, 0.0], [0.8, -0.3 * eps, 0.0])]);
    assert_eq!(near_border.regions.len(), 1);
    let touching = square_with(&[shadow([0.5, 0.0, 0.0], [0.5, 0.5, 0.0])]);
    assert_eq!(touching.regions.len(), 1, "a dangling constraint cuts nothing off");
    let zero = square_with(&[
        shadow([0.5, 0.5, 0.0], [0.5, 0.5, 0.0]),
        shadow([0.5, 0.5, 0.0], [0.5, 0.5 + 0.5 * eps, 0.0]),
    ]);
    assert_eq!(zero.report.constraints_snapped_short, 2);
    let outside = square_with(&[
        shadow([-1.0, 0.5, 0.0], [2.0, 0.5, 0.0]),
        shadow([2.0, 2.0, 0.0], [3.0, 2.5, 0.0]),
    ]);
    assert_eq!((outside.regions.len(), outside.report.constraints_clipped_away), (2, 1));
    let nan = f64::NAN;
    let bad = square_with(&[
        shadow([nan, 0.5, 0.0], [1.0, 0.5, 0.0]),
        shadow([0.0, f64::INFINITY, 0.0], [1.0, 0.5, 0.0]),
        shadow([0.0, 0.5, 1e300], [1.0, 0.5, -1e300]),
        shadow([0.0, 0.5, 1.0], [1.0, 0.5, 1.0]),
        shadow([0.0, 0.5, 2.0 * eps], [1.0, 0.5, -2.0 * eps]),
    ]);
    assert_eq!(bad.report.constraints_non_finite, 2);
    assert_eq!(bad.report.constraints_off_plane, 2);
    assert_eq!((bad.report.constraints_inserted, bad.regions.len()), (1, 2));
    let scene = unit_square();
    let missing = mesh_face(&scene, FaceId(7), &[shadow([0.0; 3], [1.0; 3])], eps);
    assert!(missing.triangles.is_empty() && missing.report.flat_face);
    assert_eq!(missing.report.accounted(), 1);
    let wild = mesh_face(&scene, FaceId(0), &[shadow([0.0, 0.5, 0.0], [1.0, 0.5, 0.0])], f64::NAN);
    check_mesh(&scene, &wild);
    assert_eq!(wild.regions.len(), 2, "a non-finite ε counts as zero");
    println!("degenerate: bad {:?}", bad.report);
}

#[test]
fn flat_face_is_one_fan_region() {
    let v = vec![DVec3::ZERO, DVec3::new(1.0, 0.0, 0.0), DVec3::new(2.0, 1e-300, 0.0)];
    let scene = Scene::from_faces(v, vec![vec![0, 1, 2]]).expect("scene");
    let m = mesh_face(&scene, FaceId(0), &[shadow([0.5, 0.0, 0.0], [1.5, 0.0, 0.0])], 1e-6);
    assert!(m.report.flat_face);
    assert_eq!(
        (m.triangles.len(), m.regions.len(), m.report.constraints_on_flat_face),
        (1, 1, 1)
    );
}

#[test]
fn obj_groups_triangles_by_shade_and_round_trips_vertices() {
    let v = vec![
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(0.0, 1.0, 0.0),
        DVec3::new(0.1, 0.2, 1.0 / 3.0),
    ];
    let scene = Scene::from_faces(v, vec![vec![0, 1, 2, 3], vec![0, 1, 4]]).expect("scene");
    let constraints = vec![vec![shadow([0.3, 0.0, 0.0], [0.3, 1.0, 0.0])], Vec::new()];
    let meshes = mesh_faces(&scene, &constraints, 1e-6);
    let shades = vec![vec![Shade::Umbra, Shade::Lit], vec![Shade::Penumbra]];
    let mut obj = Vec::new();
    write_obj_with_mtllib(&mut obj, &meshes, &shades, Some("mesh.mtl")).expect("obj");
    let text = String::from_utf8(obj).expect("utf8");
    let vertices: Vec<DVec3> = text
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let c: Vec<f64> = l.split(' ').map(|x| x.parse().expect("number")).collect();
            DVec3::new(c[0], c[1], c[2])
        })
        .collect();
    let all: Vec<DVec3> = meshes.iter().flat_map(|m| m.vertices.clone()).collect();
    assert_eq!(vertices, all, "vertices round-trip exactly");
    let materials: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("usemtl ")).collect();
    assert_eq!(materials, ["lit", "penumbra", "umbra"]);
    let faces = text.lines().filter(|l| l.starts_with("f ")).count();
    assert_eq!(faces, meshes.iter().map(|m| m.triangles.len()).sum::<usize>());
    assert!(text.contains("mtllib mesh.mtl"));
    let summary = MeshSummary::new(&meshes, &shades);
    assert_eq!(summary.faces, 2);
    assert_eq!(
        summary.triangles_lit + summary.triangles_penumbra + summary.triangles_umbra,
        faces
    );
    assert_eq!(summary.triangles_penumbra, meshes[1].triangles.len());
    let mut mtl = Vec::new();
    write_mtl(&mut mtl).expect("mtl");
    assert_eq!(String::from_utf8(mtl).expect("utf8").matches("newmtl").count(), 3);
    let mut sink = Vec::new();
    assert!(
        write_obj(&mut sink, &meshes, &shades[..1]).is_err(),
        "a mesh without shades is an error"
    );
    assert!(sink.is_empty());
    println!("obj: {summary:?}");
}

// ---------------------------------------------------------------------------------------
// (e): fuzz.

/// A constraint as the fuzz describes it, in the face's own 2D frame.
#[derive(Clone, Debug)]
enum Spec {
    /// Any chord between two points of the face's bounding box grown by half (often
    /// crossing others, endpoints often outside).
    Chord(DVec2, DVec2),
    /// A copy of an earlier constraint: parameter range along it, in-plane offset in ε,
    /// small rotation.
    Copy {
        of: usize,
        t0: f64,
        t1: f64,
        offset: f64,
        turn: f64,
    },
    /// From a corner to a point.
    Corner(usize, DVec2),
    /// Along a side, between two parameters.
    Side(usize, f64, f64),
    /// A zero-length or sub-ε constraint.
    Dot(DVec2, f64),
    /// Through the case's hub point at an angle, from `-l0` to `l1` (many of these make
    /// near-concurrent crossings, the classic trouble spot).
    Through { angle: f64, l0: f64, l1: f64 },
}

/// A random convex face (on an ellipse), a frame in 3D, ε and constraints.
#[derive(Clone, Debug)]
struct Case {
    corners: Vec<DVec2>,
    origin: DVec3,
    axes: (DVec3, DVec3),
    scale: f64,
    eps_rel: f64,
    hub: DVec2,
    specs: Vec<(Spec, f64)>,
}

fn point() -> impl Strategy<Value = DVec2> {
    (-1.2f64..1.2, -1.2f64..1.2).prop_map(|(x, y)| DVec2::new(x, y))
}

fn spec() -> impl Strategy<Value = Spec> {
    let offsets = prop::sample::select(vec![0.0, 0.1, 0.5, 0.99, 1.01, 2.0, 10.0, -0.1, -10.0]);
    prop_oneof![
        4 => (point(), point()).prop_map(|(a, b)| Spec::Chord(a, b)),
        3 => (0usize..16, -0.3f64..1.3, -0.3f64..1.3, offsets, prop::sample::select(vec![0.0, 0.0, 1e-15, 1e-12, 1e-9, 1e-4]))
            .prop_map(|(of, t0, t1, offset, turn)| Spec::Copy { of, t0, t1, offset, turn }),
        1 => (0usize..4, point()).prop_map(|(c, p)| Spec::Corner(c, p)),
        1 => (0usize..4, -0.2f64..1.2, -0.2f64..1.2).prop_map(|(s, a, b)| Spec::Side(s, a, b)),
        1 => (point(), prop::sample::select(vec![0.0, 0.3, 0.9])).prop_map(|(p, l)| Spec::Dot(p, l)),
        6 => (0.0f64..std::f64::consts::PI, 0.0f64..2.0, 0.0f64..2.0)
            .prop_map(|(angle, l0, l1)| Spec::Through { angle, l0, l1 }),
    ]
}

fn case() -> impl Strategy<Value = Case> {
    // Corners on an ellipse at increasing angles (so the polygon is convex), each gap a
    // share of the turn between 1/(1 + 2.5 (n − 1)) and 2.5/(2.5 + n − 1).
    let corners = (
        3usize..=4,
        prop::collection::vec(1.0f64..2.5, 4),
        0.0f64..1.0,
        0.2f64..2.0,
        0.2f64..2.0,
    )
        .prop_map(|(n, weights, start, a, b)| {
            let total: f64 = weights[..n].iter().sum();
            let tau = std::f64::consts::TAU;
            let mut at = start;
            let mut out = Vec::with_capacity(n);
            for w in &weights[..n] {
                out.push(DVec2::new(a * (tau * at).cos(), b * (tau * at).sin()));
                at += w / total;
            }
            out
        });
    let v3 = || (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0).prop_map(|(x, y, z)| DVec3::new(x, y, z));
    let frame = (v3(), v3()).prop_filter_map("degenerate frame", |(a, b)| {
        let u = a.try_normalize()?;
        let w = b - u * b.dot(u);
        (a.length() > 0.2 && w.length() > 0.2).then(|| (u, w.normalize()))
    });
    let origin = (-1e5f64..1e5, -1e5f64..1e5, -1e5f64..1e5).prop_map(|(x, y, z)| DVec3::new(x, y, z));
    (
        corners,
        origin,
        frame,
        -3i32..=3,
        -15i32..=-1,
        (-0.9f64..0.9, -0.9f64..0.9),
        prop::collection::vec((spec(), -2.0f64..2.0), 0..32),
    )
        .prop_map(|(corners, origin, axes, s, e, hub, specs)| Case {
            corners,
            origin,
            axes,
            scale: 10f64.powi(s),
            eps_rel: 10f64.powi(e),
            hub: DVec2::new(hub.0, hub.1),
            specs,
        })
}

/// The case's 2D segments (face frame, unit size) and the height of each above the plane
/// in ε.
fn segments(case: &Case, eps2: f64) -> Vec<(DVec2, DVec2, f64)> {
    let c = &case.corners;
    let n = c.len();
    // Free points are taken in the face's bounding box (grown by a quarter by `point()`).
    let (lo, hi) = c.iter().fold((c[0], c[0]), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    let at = |p: DVec2| (lo + hi) * 0.5 + p * (hi - lo) * (0.5 / 1.2);
    let hub = at(case.hub);
    let mut out: Vec<(DVec2, DVec2, f64)> = Vec::new();
    for (spec, lift) in &case.specs {
        let seg = match *spec {
            Spec::Chord(a, b) => (at(a), at(b)),
            Spec::Copy {
                of,
                t0,
                t1,
                offset,
                turn,
            } if !out.is_empty() => {
                let (a, b, _) = out[of % out.len()];
                let d = b - a;
                let normal = d.perp().normalize_or_zero() * offset * eps2;
                let (p, q) = (a + d * t0 + normal, a + d * t1 + normal);
                let m = (p + q) * 0.5;
                let rot = DVec2::from_angle(turn);
                (m + rot.rotate(p - m), m + rot.rotate(q - m))
            }
            Spec::Copy { t0, t1, .. } => (c[0].lerp(c[1 % n], t0), c[0].lerp(c[1 % n], t1)),
            Spec::Corner(i, p) => (c[i % n], at(p)),
            Spec::Side(i, a, b) => (c[i % n].lerp(c[(i + 1) % n], a), c[i % n].lerp(c[(i + 1) % n], b)),
            Spec::Dot(p, l) => (at(p), at(p) + DVec2::new(l * eps2, 0.0)),
            Spec::Through { angle, l0, l1 } => {
                let d = DVec2::from_angle(angle) * (hi - lo).length() * 0.5;
                (hub - d * l0, hub + d * l1)
            }
        };
        out.push((seg.0, seg.1, *lift));
    }
    out
}

/// Builds the scene and constraints of a case and meshes it.
fn run_case(case: &Case) -> (Scene, Vec<Constraint>, FaceMesh) {
    let (u, v) = case.axes;
    let w = u.cross(v);
    let to3 = |p: DVec2| case.origin + (u * p.x + v * p.y) * case.scale;
    let vertices: Vec<DVec3> = case.corners.iter().map(|&p| to3(p)).collect();
    let face: Vec<u32> = (0..vertices.len() as u32).collect();
    let scene = Scene::from_faces(vertices, vec![face]).expect("valid face");
    let eps = case.eps_rel * case.scale;
    let constraints: Vec<Constraint> = segments(case, case.eps_rel)
        .into_iter()
        .enumerate()
        .map(|(i, (a, b, lift))| Constraint {
            a: to3(a) + w * lift * eps,
            b: to3(b) - w * lift * eps,
            kind: if i % 3 == 0 {
                ConstraintKind::Contact
            } else {
                ConstraintKind::Shadow
            },
        })
        .collect();
    let mesh = mesh_face(&scene, FaceId(0), &constraints, eps);
    (scene, constraints, mesh)
}

#[derive(Default, Debug)]
struct Totals {
    cases: usize,
    constraints: usize,
    inserted: usize,
    refused: usize,
    clipped_away: usize,
    snapped_short: usize,
    crossings: usize,
    rounds: usize,
    max_rounds: usize,
    regions: usize,
    triangles: usize,
}

proptest! {
    #![proptest_config(ProptestConfig { cases: FUZZ_CASES, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn fuzz_mesh_face(case in case()) {
        let (scene, constraints, mesh) = run_case(&case);
        check_mesh(&scene, &mesh);
        let r = &mesh.report;
        prop_assert!(!r.flat_face);
        prop_assert_eq!(r.constraints_given, constraints.len());
        prop_assert_eq!(r.constraints_non_finite + r.constraints_off_plane, 0);
        prop_assert_eq!(r.constraints_refused, 0, "refused: {:?}", r);
        let again = mesh_face(&scene, FaceId(0), &constraints, case.eps_rel * case.scale);
        prop_assert_eq!(&again, &mesh, "meshing is deterministic");
        record(&mesh);
    }
}

static TOTALS: std::sync::Mutex<Option<Totals>> = std::sync::Mutex::new(None);

/// Adds a case to the totals and prints them every hundred cases.
fn record(m: &FaceMesh) {
    let Ok(mut guard) = TOTALS.lock() else { return };
    let t = guard.get_or_insert_with(Totals::default);
    let r = &m.report;
    t.cases += 1;
    t.constraints += r.constraints_given;
    t.inserted += r.constraints_inserted;
    t.refused += r.constraints_refused;
    t.clipped_away += r.constraints_clipped_away;
    t.snapped_short += r.constraints_snapped_short;
    t.crossings += r.crossings;
    t.rounds += r.arrangement_rounds;
    t.max_rounds = t.max_rounds.max(r.arrangement_rounds);
    t.regions += m.regions.len();
    t.triangles += m.triangles.len();
    if t.cases % 1000 == 0 {
        println!("fuzz after {} cases: {t:?}", t.cases);
    }
}
