//! The i-mesh of report §6.2: contacts and intersections at ε, checked on scenes whose
//! answers are known (a cube on, above, and through a floor; a tetrahedron touching it at
//! a vertex; the Cornell box with its blocks standing on the floor, and with the floor
//! split in four), with every i-vertex and i-edge checked exactly (rational distances,
//! through the oracle) to lie within ε(1 + η) of both elements it joins, and with the
//! same counts under exact symmetries of the scene.

use epsvis::{EdgeId, Element, FaceId, IEdge, IEdgeKind, IMesh, IVertexKind, LoadOptions, Scene};
use epsvis_oracle::{self as oracle, Rational};
use glam::DVec3;
use std::path::Path;

/// The relative tolerance of the exact checks: the documented η of the ε-tests.
const ETA: f64 = 1e-6;

/// ε of the synthetic scenes: a power of two, so that 0.5ε and 2ε offsets are exact.
const EPS: f64 = 1.0 / 1024.0;

// ---------------------------------------------------------------------------------------
// Scenes

/// A scene description: points and faces, before [`Scene::from_faces`].
#[derive(Clone, Debug)]
struct Desc {
    points: Vec<DVec3>,
    faces: Vec<Vec<u32>>,
}

impl Desc {
    fn scene(&self) -> Scene {
        Scene::from_faces(self.points.clone(), self.faces.clone()).expect("valid scene")
    }

    /// Appends another description.
    fn with(mut self, other: &Desc) -> Desc {
        let base = self.points.len() as u32;
        self.points.extend_from_slice(&other.points);
        self.faces
            .extend(other.faces.iter().map(|f| f.iter().map(|&i| i + base).collect()));
        self
    }
}

/// The floor: the square [-2, 2]² at z = 0, facing +z (face 0 of the scenes built on it).
fn floor() -> Desc {
    let points = [(-2.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)]
        .map(|(x, y)| DVec3::new(x, y, 0.0))
        .to_vec();
    Desc {
        points,
        faces: vec![vec![0, 1, 2, 3]],
    }
}

/// The closed unit cube [-0.5, 0.5]² × [z0, z0 + 1], faces counter-clockwise outside.
fn cube(z0: f64) -> Desc {
    let points = (0..8)
        .map(|i| {
            DVec3::new(
                f64::from(i & 1) - 0.5,
                f64::from((i >> 1) & 1) - 0.5,
                f64::from(i >> 2) + z0,
            )
        })
        .collect();
    let faces = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    Desc {
        points,
        faces: faces.iter().map(|f| f.to_vec()).collect(),
    }
}

/// A tetrahedron with its apex at height `z` above the origin, its base above.
fn tetrahedron(z: f64) -> Desc {
    let points = vec![
        DVec3::new(0.0, 0.0, z),
        DVec3::new(1.0, 0.0, 1.0),
        DVec3::new(-0.5, 0.75, 1.0),
        DVec3::new(-0.5, -0.75, 1.0),
    ];
    let faces = vec![vec![0, 2, 1], vec![0, 3, 2], vec![0, 1, 3], vec![1, 2, 3]];
    Desc { points, faces }
}

/// A closed UV sphere of radius 1 (quads, triangles at the poles).
fn sphere(rings: u32, sectors: u32) -> Desc {
    let mut points = vec![DVec3::new(0.0, 0.0, -1.0)];
    for r in 1..rings {
        let phi = std::f64::consts::PI * f64::from(r) / f64::from(rings) - std::f64::consts::FRAC_PI_2;
        for s in 0..sectors {
            let theta = std::f64::consts::TAU * f64::from(s) / f64::from(sectors);
            points.push(DVec3::new(phi.cos() * theta.cos(), phi.cos() * theta.sin(), phi.sin()));
        }
    }
    points.push(DVec3::new(0.0, 0.0, 1.0));
    let top = points.len() as u32 - 1;
    let at = |r: u32, s: u32| 1 + (r - 1) * sectors + s % sectors;
    let mut faces = Vec::new();
    for s in 0..sectors {
        faces.push(vec![0, at(1, s + 1), at(1, s)]);
        for r in 1..rings - 1 {
            faces.push(vec![at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r + 1, s)]);
        }
        faces.push(vec![at(rings - 1, s), at(rings - 1, s + 1), top]);
    }
    Desc { points, faces }
}

fn corpus(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/real").join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn parse(text: &str) -> Scene {
    Scene::parse_obj(text, "cornell-box.obj", &LoadOptions::default())
        .expect("the Cornell box loads")
        .0
}

/// The Cornell box with its floor quad split into four quads around an inner point (the
/// new floor object comes last, its vertices after the file's 40).
fn split_cornell_text() -> String {
    let text = corpus("cornell-box.obj");
    assert_eq!(text.lines().filter(|l| l.starts_with("v ")).count(), 40);
    assert!(text.contains("o floor\n") && text.contains("f 5 6 7 8\n"));
    let split = "o floor\nv 276.4 0.0 0.0\nv 0.0 0.0 279.6\nv 274.8 0.0 559.2\nv 551.2 0.0 279.6\nv 276.0 0.0 279.6\n\
                 f 5 41 45 44\nf 41 6 42 45\nf 45 42 7 43\nf 44 45 43 8\n";
    text.replacen("o floor\n", "", 1).replacen("f 5 6 7 8\n", "", 1) + split
}

/// The faces of the objects whose name contains `name`.
fn object_faces(scene: &Scene, name: &str) -> Vec<FaceId> {
    scene
        .objects()
        .iter()
        .filter(|o| o.name.contains(name))
        .flat_map(|o| o.faces.clone().map(FaceId))
        .collect()
}

// ---------------------------------------------------------------------------------------
// Exact checks

type Q3 = [Rational; 3];

fn q(x: f64) -> Rational {
    Rational::from_f64(x).expect("finite")
}

fn q3(p: DVec3) -> Q3 {
    [q(p.x), q(p.y), q(p.z)]
}

fn sub(a: &Q3, b: &Q3) -> Q3 {
    [0, 1, 2].map(|i| Rational::from(&a[i] - &b[i]))
}

fn dot(a: &Q3, b: &Q3) -> Rational {
    (0..3).fold(Rational::new(), |s, i| s + Rational::from(&a[i] * &b[i]))
}

fn cross(a: &Q3, b: &Q3) -> Q3 {
    let c = |i: usize, j: usize| Rational::from(&a[i] * &b[j]) - Rational::from(&a[j] * &b[i]);
    [c(1, 2), c(2, 0), c(0, 1)]
}

/// The exact squared distance from `p` to the segment `[a, b]`: the oracle's point–line
/// distance when `p` projects inside, the distance to the nearer end otherwise.
fn segment_dist2(p: DVec3, a: DVec3, b: DVec3) -> Rational {
    let (pq, aq, bq) = (q3(p), q3(a), q3(b));
    let ab = sub(&bq, &aq);
    let t = dot(&sub(&pq, &aq), &ab);
    if t > 0 && t < dot(&ab, &ab) {
        let line = oracle::Line::new(a.to_array(), b.to_array());
        return oracle::point_line_dist2(p.to_array(), line).expect("finite");
    }
    let (da, db) = (sub(&pq, &aq), sub(&pq, &bq));
    dot(&da, &da).min(dot(&db, &db))
}

/// The exact squared distance from `p` to a planar convex polygon.
fn polygon_dist2(p: DVec3, poly: &[DVec3]) -> Rational {
    let pts: Vec<Q3> = poly.iter().map(|&c| q3(c)).collect();
    let n = cross(&sub(&pts[1], &pts[0]), &sub(&pts[2], &pts[0]));
    let pq = q3(p);
    let inside = (0..pts.len()).all(|i| {
        let side = cross(&sub(&pts[(i + 1) % pts.len()], &pts[i]), &sub(&pq, &pts[i]));
        dot(&side, &n) >= 0
    });
    if inside {
        let h = dot(&n, &sub(&pq, &pts[0]));
        return Rational::from(&h * &h) / dot(&n, &n);
    }
    (0..poly.len())
        .map(|i| segment_dist2(p, poly[i], poly[(i + 1) % poly.len()]))
        .min()
        .expect("a polygon has corners")
}

/// The exact squared distance from `p` to a scene element.
fn element_dist2(scene: &Scene, p: DVec3, e: Element) -> Rational {
    match e {
        Element::Vertex(v) => {
            let d = sub(&q3(p), &q3(scene.vertex(v)));
            dot(&d, &d)
        }
        Element::Edge(x) => {
            let [a, b] = scene.edge_points(x);
            segment_dist2(p, a, b)
        }
        Element::Face(f) => polygon_dist2(p, &scene.face_points(f).collect::<Vec<_>>()),
    }
}

/// Whether `p` is within ε(1 + η) of element `e`, exactly.
fn within(scene: &Scene, eps: f64, p: DVec3, e: Element) -> bool {
    let bound = q(eps) * (Rational::from(1) + q(ETA));
    element_dist2(scene, p, e) <= Rational::from(&bound * &bound)
}

/// Every i-vertex, and both ends of every i-edge, lie within ε(1 + η) of both elements
/// they join; every i-edge's ends are valid i-vertex ids. Returns the number checked.
fn check_exact(scene: &Scene, mesh: &IMesh) -> usize {
    let eps = mesh.eps();
    for v in mesh.vertices() {
        for e in v.elements {
            assert!(within(scene, eps, v.point, e), "{v:?} is farther than ε from {e}");
        }
    }
    for edge in mesh.edges() {
        for p in edge.points {
            for e in edge.elements {
                assert!(within(scene, eps, p, e), "{edge:?} ends farther than ε from {e}");
            }
        }
        assert!(edge.ends.iter().all(|&i| (i as usize) < mesh.vertices().len()));
        assert_ne!(edge.ends[0], edge.ends[1]);
    }
    mesh.vertices().len() + mesh.edges().len()
}

fn summary(name: &str, mesh: &IMesh) {
    let s = mesh.stats();
    println!(
        "{name}: {} i-vertices ({} contact, {} intersection), {} i-edges ({} contact on faces, {} along edges, \
         {} intersection); {} candidate / {} tested face pairs, {} unresolved, {} exact signs",
        mesh.vertices().len(),
        s.contact_vertices,
        s.intersection_vertices,
        mesh.edges().len(),
        s.contact_edges_on_faces,
        s.contact_edges_along_edges,
        s.intersection_edges,
        s.candidate_pairs,
        s.tested_pairs,
        s.unresolved_ends,
        s.exact_signs
    );
}

/// The i-edges on face `f` of one kind.
fn on_face(mesh: &IMesh, f: FaceId, kind: IEdgeKind) -> Vec<IEdge> {
    mesh.edges_on_face(f).filter(|e| e.kind == kind).copied().collect()
}

/// The four sides of the square [-0.5, 0.5]² at height z, as unordered point pairs.
fn footprint(z: f64) -> Vec<[[f64; 3]; 2]> {
    let c = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)].map(|(x, y)| [x, y, z]);
    let mut sides: Vec<[[f64; 3]; 2]> = (0..4).map(|i| sorted_pair([c[i], c[(i + 1) % 4]])).collect();
    sides.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    sides
}

fn sorted_pair(mut p: [[f64; 3]; 2]) -> [[f64; 3]; 2] {
    if p[1] < p[0] {
        p.swap(0, 1);
    }
    p
}

fn segments(edges: &[IEdge]) -> Vec<[[f64; 3]; 2]> {
    let mut s: Vec<[[f64; 3]; 2]> = edges
        .iter()
        .map(|e| sorted_pair(e.points.map(|p| p.to_array())))
        .collect();
    s.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    s
}

// ---------------------------------------------------------------------------------------
// Cube and floor

#[test]
fn cube_resting_on_the_floor_gives_its_footprint() {
    let scene = floor().with(&cube(0.0)).scene();
    let mesh = IMesh::build(&scene, EPS);
    summary("cube on floor", &mesh);
    let contacts = on_face(&mesh, FaceId(0), IEdgeKind::Contact);
    assert_eq!(contacts.len(), 4);
    assert_eq!(mesh.segments_on_face(FaceId(0)).len(), 4);
    assert_eq!(segments(&contacts), footprint(0.0));
    for e in &contacts {
        assert!(matches!(e.elements, [Element::Edge(_), Element::Face(FaceId(0))]));
        for &end in &e.ends {
            let v = mesh.vertices()[end as usize];
            assert_eq!(v.kind, IVertexKind::Contact);
            assert!(matches!(v.elements, [Element::Vertex(_), Element::Face(FaceId(0))]));
        }
    }
    assert_eq!(mesh.stats().contact_vertices, 4);
    assert_eq!(mesh.stats().intersection_vertices, 0);
    assert_eq!(mesh.edges().len(), 4);
    assert!(check_exact(&scene, &mesh) > 0);
}

#[test]
fn cube_lifted_within_eps_still_touches_and_beyond_does_not() {
    let half = floor().with(&cube(0.5 * EPS)).scene();
    let mesh = IMesh::build(&half, EPS);
    summary("cube lifted by ε/2", &mesh);
    let contacts = on_face(&mesh, FaceId(0), IEdgeKind::Contact);
    assert_eq!(contacts.len(), 4);
    assert_eq!(segments(&contacts), footprint(0.5 * EPS));
    assert_eq!(mesh.stats().contact_vertices, 4);
    check_exact(&half, &mesh);

    let two = floor().with(&cube(2.0 * EPS)).scene();
    let mesh = IMesh::build(&two, EPS);
    summary("cube lifted by 2ε", &mesh);
    assert!(mesh.vertices().is_empty() && mesh.edges().is_empty());
    // The same scene at a larger ε touches again.
    let mesh = IMesh::build(&two, 4.0 * EPS);
    assert_eq!(on_face(&mesh, FaceId(0), IEdgeKind::Contact).len(), 4);
    check_exact(&two, &mesh);
}

#[test]
fn cube_sunk_halfway_crosses_the_floor() {
    let scene = floor().with(&cube(-0.5)).scene();
    let mesh = IMesh::build(&scene, EPS);
    summary("cube sunk halfway", &mesh);
    let crossings = on_face(&mesh, FaceId(0), IEdgeKind::Intersection);
    assert_eq!(crossings.len(), 4);
    assert!(on_face(&mesh, FaceId(0), IEdgeKind::Contact).is_empty());
    // Exactly at the floor's height, exactly the footprint.
    assert_eq!(segments(&crossings), footprint(0.0));
    assert_eq!(mesh.stats().intersection_vertices, 4);
    assert_eq!(mesh.stats().contact_vertices, 0);
    for v in mesh.vertices() {
        assert_eq!(v.kind, IVertexKind::Intersection);
        assert!(matches!(v.elements, [Element::Edge(_), Element::Face(FaceId(0))]));
        assert_eq!(v.point.z, 0.0);
    }
    // Each crossing also lies on its side face of the cube.
    for e in &crossings {
        let [Element::Face(a), Element::Face(b)] = e.elements else {
            panic!("an intersection joins two faces: {e:?}")
        };
        assert_eq!(a, FaceId(0));
        assert!(mesh.edges_on_face(b).any(|x| x == e));
    }
    check_exact(&scene, &mesh);
}

#[test]
fn tetrahedron_touching_at_a_vertex() {
    for z in [0.0, 0.75 * EPS] {
        let scene = floor().with(&tetrahedron(z)).scene();
        let mesh = IMesh::build(&scene, EPS);
        summary(&format!("tetrahedron apex at {z}"), &mesh);
        assert_eq!(mesh.vertices().len(), 1);
        let v = mesh.vertices()[0];
        assert_eq!(v.kind, IVertexKind::Contact);
        assert_eq!(
            v.elements,
            [Element::Vertex(epsvis::VertexId(4)), Element::Face(FaceId(0))]
        );
        assert_eq!(v.point, DVec3::new(0.0, 0.0, z));
        assert!(mesh.edges().is_empty());
        check_exact(&scene, &mesh);
    }
    let scene = floor().with(&tetrahedron(1.5 * EPS)).scene();
    assert!(IMesh::build(&scene, EPS).vertices().is_empty());
}

#[test]
fn closed_meshes_alone_have_no_contacts() {
    for (name, desc) in [("cube", cube(0.0)), ("sphere", sphere(24, 48)), ("floor", floor())] {
        let scene = desc.scene();
        for eps in [EPS, scene.default_eps(), 0.0] {
            let mesh = IMesh::build(&scene, eps);
            summary(name, &mesh);
            assert!(mesh.vertices().is_empty() && mesh.edges().is_empty(), "{name} at {eps}");
            assert!(mesh.stats().candidate_pairs > 0 || scene.face_count() == 1);
        }
    }
}

#[test]
fn bad_eps_gives_an_empty_mesh() {
    let scene = floor().with(&cube(0.0)).scene();
    for eps in [f64::NAN, -1.0, f64::INFINITY] {
        let mesh = IMesh::build(&scene, eps);
        assert!(mesh.vertices().is_empty() && mesh.edges().is_empty());
    }
}

/// A description moved by `offset` and rotated by `rotation` about the origin first.
fn moved(desc: &Desc, rotation: glam::DQuat, offset: DVec3) -> Desc {
    Desc {
        points: desc.points.iter().map(|&p| rotation * p + offset).collect(),
        faces: desc.faces.clone(),
    }
}

#[test]
fn cubes_side_by_side_touch_along_their_edges() {
    let b = moved(&cube(0.0), glam::DQuat::IDENTITY, DVec3::X);
    let scene = cube(0.0).with(&b).scene();
    let mesh = IMesh::build(&scene, EPS);
    summary("cubes side by side", &mesh);
    let s = mesh.stats();
    assert_eq!(s.contact_vertices, 4);
    assert_eq!(s.contact_edges_along_edges, 4);
    assert_eq!(
        s.contact_edges_on_faces + s.intersection_edges + s.intersection_vertices,
        0
    );
    assert!(
        mesh.vertices()
            .iter()
            .all(|v| matches!(v.elements, [Element::Vertex(_), Element::Vertex(_)]))
    );
    assert!(scene.face_ids().all(|f| mesh.segments_on_face(f).is_empty()));
    check_exact(&scene, &mesh);
}

#[test]
fn cubes_offset_touch_over_part_of_a_face() {
    let b = moved(&cube(0.0), glam::DQuat::IDENTITY, DVec3::new(1.0, 0.5, 0.0));
    let scene = cube(0.0).with(&b).scene();
    let mesh = IMesh::build(&scene, EPS);
    summary("cubes offset", &mesh);
    let s = mesh.stats();
    assert_eq!(s.contact_vertices, 4);
    assert_eq!(s.contact_edges_on_faces, 2);
    assert_eq!(s.contact_edges_along_edges, 2);
    assert_eq!(s.intersection_edges + s.intersection_vertices, 0);
    // The right face of the first cube (face 5) holds the vertical edge of the second at
    // y = 0, and the left face of the second (face 6 + 4) that of the first at y = 0.5.
    let right = mesh.segments_on_face(FaceId(5));
    let left = mesh.segments_on_face(FaceId(10));
    assert_eq!(right, vec![[DVec3::new(0.5, 0.0, 0.0), DVec3::new(0.5, 0.0, 1.0)]]);
    assert_eq!(left, vec![[DVec3::new(0.5, 0.5, 0.0), DVec3::new(0.5, 0.5, 1.0)]]);
    assert!(
        mesh.vertices()
            .iter()
            .all(|v| matches!(v.elements, [Element::Vertex(_), Element::Edge(_)]))
    );
    check_exact(&scene, &mesh);
}

#[test]
fn tilted_cube_through_the_floor_closes_a_loop() {
    for (k, angle) in [0.3f64, 0.7, 1.1, 2.0].into_iter().enumerate() {
        let axis = DVec3::new(1.0, 2.0 + k as f64, 3.0).normalize();
        let rotation = glam::DQuat::from_axis_angle(axis, angle);
        let solid = moved(&cube(-0.5), rotation, DVec3::new(0.1, -0.2, 0.05));
        let scene = floor().with(&solid).scene();
        let mesh = IMesh::build(&scene, EPS);
        summary(&format!("tilted cube {angle}"), &mesh);
        let crossing_faces = solid
            .faces
            .iter()
            .filter(|f| {
                let z: Vec<f64> = f.iter().map(|&i| solid.points[i as usize].z).collect();
                z.iter().any(|&h| h > EPS) && z.iter().any(|&h| h < -EPS)
            })
            .count();
        let loop_edges = on_face(&mesh, FaceId(0), IEdgeKind::Intersection);
        assert!(crossing_faces >= 3);
        assert_eq!(loop_edges.len(), crossing_faces);
        let mut uses = std::collections::BTreeMap::<u32, usize>::new();
        for e in &loop_edges {
            for &end in &e.ends {
                *uses.entry(end).or_default() += 1;
            }
            let [_, Element::Face(g)] = e.elements else {
                panic!("{e:?}")
            };
            assert!(mesh.edges_on_face(g).any(|x| x == e));
        }
        assert!(uses.values().all(|&n| n == 2), "a closed loop: {uses:?}");
        assert_eq!(uses.len(), crossing_faces);
        assert!(check_exact(&scene, &mesh) > 0);
    }
}

/// A small deterministic generator (SplitMix64).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// Triangles and quads with corners on a coarse lattice nudged by multiples of ε/4, so
/// that coincident, coplanar, collinear and just-within / just-beyond ε configurations are
/// frequent.
fn lattice_soup(rng: &mut Rng, faces: usize) -> Desc {
    let mut desc = Desc {
        points: Vec::new(),
        faces: Vec::new(),
    };
    let coordinate = |rng: &mut Rng| rng.below(5) as f64 / 4.0 + (rng.below(9) as f64 - 4.0) * EPS / 4.0;
    while desc.faces.len() < faces {
        let corners: Vec<DVec3> = (0..3)
            .map(|_| DVec3::new(coordinate(rng), coordinate(rng), coordinate(rng)))
            .collect();
        if (corners[1] - corners[0]).cross(corners[2] - corners[0]).length() < 1e-3 {
            continue;
        }
        let base = desc.points.len() as u32;
        desc.points.extend_from_slice(&corners);
        desc.faces.push(vec![base, base + 1, base + 2]);
    }
    desc
}

#[test]
fn lattice_soups_are_exact_and_deterministic() {
    let mut rng = Rng(2004);
    let mut totals = [0usize; 6];
    let mut unresolved = 0;
    for _ in 0..150 {
        let scene = lattice_soup(&mut rng, 10).scene();
        let mesh = IMesh::build(&scene, EPS);
        check_exact(&scene, &mesh);
        assert_eq!(mesh, IMesh::build(&scene, EPS));
        for (t, c) in totals.iter_mut().zip(counts(&mesh)) {
            *t += c;
        }
        unresolved += mesh.stats().unresolved_ends;
    }
    println!("lattice soups: counts {totals:?}, {unresolved} unresolved ends");
    assert!(totals[0] > 0 && totals[1] > 0 && totals[2] > 0 && totals[4] > 0);
}

// ---------------------------------------------------------------------------------------
// Cornell box

/// The contact i-edges of the block edges on the floor faces, checked to lie on a floor
/// face and to come from a bottom edge of a block.
fn floor_contacts(scene: &Scene, mesh: &IMesh) -> Vec<(EdgeId, IEdge)> {
    let floor = object_faces(scene, "floor");
    let blocks = object_faces(scene, "block");
    let mut found = Vec::new();
    for &f in &floor {
        assert!(on_face(mesh, f, IEdgeKind::Intersection).is_empty());
        for e in on_face(mesh, f, IEdgeKind::Contact) {
            let [Element::Edge(edge), Element::Face(g)] = e.elements else {
                panic!("a contact on a face joins an edge and the face: {e:?}")
            };
            assert_eq!(g, f);
            assert!(scene.edge_faces(edge).iter().all(|x| blocks.contains(x)));
            assert!(scene.edge_points(edge).iter().all(|p| p.y == 0.0));
            for p in e.points {
                assert!(p.y.abs() <= mesh.eps());
                assert!(within(scene, mesh.eps(), p, Element::Face(f)));
            }
            found.push((edge, e));
        }
    }
    found
}

#[test]
fn cornell_box_blocks_stand_on_the_floor() {
    let scene = parse(&corpus("cornell-box.obj"));
    let mesh = IMesh::build(&scene, scene.default_eps());
    summary("Cornell box", &mesh);
    let contacts = floor_contacts(&scene, &mesh);
    assert_eq!(contacts.len(), 8);
    // Each block edge lies whole on the one floor face.
    for (edge, e) in &contacts {
        let mut ends = e.points;
        ends.sort_by(|a, b| a.to_array().partial_cmp(&b.to_array()).expect("finite"));
        let mut want = scene.edge_points(*edge);
        want.sort_by(|a, b| a.to_array().partial_cmp(&b.to_array()).expect("finite"));
        assert_eq!(ends, want);
    }
    let short = object_faces(&scene, "short_block");
    let from_short = contacts
        .iter()
        .filter(|(x, _)| short.contains(&scene.edge_faces(*x)[0]))
        .count();
    assert_eq!(from_short, 4);
    // The light lies in the ceiling: its four edges are contacts on the ceiling.
    let ceiling = object_faces(&scene, "ceiling");
    let on_ceiling: usize = ceiling.iter().map(|&f| mesh.segments_on_face(f).len()).sum();
    assert_eq!(on_ceiling, 4);
    println!(
        "Cornell box: {} contact i-edges on the floor, {on_ceiling} on the ceiling",
        contacts.len()
    );
    assert_eq!(mesh.stats().intersection_edges, 0);
    assert_eq!(mesh.stats().unresolved_ends, 0);
    check_exact(&scene, &mesh);
}

#[test]
fn cornell_box_on_a_split_floor_clips_each_edge_to_each_face() {
    let scene = parse(&split_cornell_text());
    assert_eq!(object_faces(&scene, "floor").len(), 4);
    let mesh = IMesh::build(&scene, scene.default_eps());
    summary("Cornell box, floor in four", &mesh);
    let contacts = floor_contacts(&scene, &mesh);
    assert!(contacts.len() > 8, "some block edges cross the seams");
    let mut edges: Vec<EdgeId> = contacts.iter().map(|(e, _)| *e).collect();
    edges.sort_unstable();
    edges.dedup();
    assert_eq!(edges.len(), 8);
    println!("split floor: {} contact i-edges for the 8 bottom edges", contacts.len());
    // The pieces of each edge abut at shared i-vertices and cover it.
    for edge in edges {
        let [p, q] = scene.edge_points(edge);
        let t = |x: DVec3| (x - p).dot(q - p) / (q - p).length_squared();
        let mut pieces: Vec<(f64, f64, [u32; 2])> = contacts
            .iter()
            .filter(|(e, _)| *e == edge)
            .map(|(_, e)| (t(e.points[0]), t(e.points[1]), e.ends))
            .collect();
        pieces.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(pieces[0].0, 0.0);
        assert_eq!(pieces[pieces.len() - 1].1, 1.0);
        for w in pieces.windows(2) {
            assert!((w[0].1 - w[1].0).abs() < 1e-9, "{edge}: {pieces:?}");
            assert_eq!(w[0].2[1], w[1].2[0], "consecutive pieces share their i-vertex");
            let v = mesh.vertices()[w[1].2[0] as usize];
            assert_eq!(v.kind, IVertexKind::Intersection);
        }
    }
    check_exact(&scene, &mesh);
}

// ---------------------------------------------------------------------------------------
// Determinism and symmetries

/// An exact symmetry: `x'_i = sign_i · x_{perm_i}`.
#[derive(Clone, Copy, Debug)]
struct Symmetry {
    perm: [usize; 3],
    sign: [f64; 3],
}

impl Symmetry {
    fn apply(&self, p: DVec3) -> DVec3 {
        let a = p.to_array();
        DVec3::from_array([0, 1, 2].map(|i| self.sign[i] * a[self.perm[i]]))
    }

    fn reverses(&self) -> bool {
        let odd = [(0, 1), (0, 2), (1, 2)]
            .iter()
            .filter(|&&(i, j)| self.perm[i] > self.perm[j])
            .count()
            % 2
            == 1;
        odd != (self.sign.iter().filter(|&&s| s < 0.0).count() % 2 == 1)
    }

    fn scene(&self, scene: &Scene) -> Scene {
        let points = scene.vertices().iter().map(|&p| self.apply(p)).collect();
        let faces = scene
            .face_ids()
            .map(|f| {
                let mut c: Vec<u32> = scene.face(f).iter().map(|v| v.0).collect();
                if self.reverses() {
                    c.reverse();
                }
                c
            })
            .collect();
        Scene::from_faces(points, faces).expect("an image of a valid scene")
    }
}

fn symmetries() -> Vec<Symmetry> {
    let perms = [[0, 1, 2], [1, 2, 0], [2, 0, 1], [1, 0, 2], [0, 2, 1], [2, 1, 0]];
    let mut out = Vec::new();
    for (k, perm) in perms.into_iter().enumerate() {
        for signs in [0u32, 5, 2, 7] {
            let sign = [0, 1, 2].map(|i| if (signs + k as u32) >> i & 1 == 1 { -1.0 } else { 1.0 });
            out.push(Symmetry { perm, sign });
        }
    }
    out
}

/// The counts that must not change under a symmetry.
fn counts(mesh: &IMesh) -> [usize; 6] {
    let s = mesh.stats();
    [
        s.contact_vertices,
        s.intersection_vertices,
        s.contact_edges_on_faces,
        s.contact_edges_along_edges,
        s.intersection_edges,
        s.unresolved_ends,
    ]
}

#[test]
fn exact_symmetries_keep_the_counts() {
    let scenes = [
        ("resting", floor().with(&cube(0.0)).scene(), EPS),
        ("lifted", floor().with(&cube(0.5 * EPS)).scene(), EPS),
        ("sunk", floor().with(&cube(-0.5)).scene(), EPS),
        ("tetrahedron", floor().with(&tetrahedron(0.0)).scene(), EPS),
        ("cornell", parse(&corpus("cornell-box.obj")), 0.01),
        ("split cornell", parse(&split_cornell_text()), 0.01),
    ];
    for (name, scene, eps) in &scenes {
        let mesh = IMesh::build(scene, *eps);
        let want = counts(&mesh);
        assert!(want.iter().sum::<usize>() > 0, "{name}");
        for s in symmetries() {
            let image = s.scene(scene);
            let got = IMesh::build(&image, *eps);
            assert_eq!(counts(&got), want, "{name} under {s:?}");
            let keys: Vec<_> = got.vertices().iter().map(|v| v.elements).collect();
            let original: Vec<_> = mesh.vertices().iter().map(|v| v.elements).collect();
            assert_eq!(keys, original, "{name} under {s:?}: same element pairs");
        }
        println!("{name}: counts {want:?} under {} symmetries", symmetries().len());
    }
}

#[test]
fn builds_are_deterministic() {
    let scene = parse(&split_cornell_text());
    let a = IMesh::build(&scene, scene.default_eps());
    let b = IMesh::build(&scene, scene.default_eps());
    assert_eq!(a, b);
    let sunk = floor().with(&cube(-0.5)).with(&tetrahedron(0.0)).scene();
    assert_eq!(IMesh::build(&sunk, EPS), IMesh::build(&sunk, EPS));
}

// ---------------------------------------------------------------------------------------
// The bunny

/// The Stanford bunny (69k triangles): the build is deterministic, and at 10ε and 100ε
/// (where its nearly touching parts give i-vertices) every i-element is exact. Its time
/// is part of the setup phase of `epsvis bench shadow`.
#[test]
fn bunny_contacts_are_exact_and_deterministic() {
    let text = corpus("stanford-bunny.obj");
    let (scene, _) = Scene::parse_obj(&text, "stanford-bunny.obj", &LoadOptions::default()).expect("the bunny loads");
    let eps = scene.default_eps();
    assert_eq!(IMesh::build(&scene, eps), IMesh::build(&scene, eps));
    for factor in [10.0, 100.0] {
        let wide = IMesh::build(&scene, factor * eps);
        summary(&format!("bunny at {factor} ε"), &wide);
        check_exact(&scene, &wide);
    }
}
