//! The OBJ loader: errors with their line numbers, welding, repairs, the real scenes.

use epsvis::{LoadOptions, NONPLANAR_REL_TOLERANCE, ObjErrorKind, RepairKind, Scene, SceneError};
use glam::DVec3;

const CORNELL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/cornell-box.obj");
const BUNNY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/stanford-bunny.obj");

fn parse(text: &str) -> Result<(Scene, epsvis::LoadReport), SceneError> {
    Scene::parse_obj(text, "test.obj", &LoadOptions::default())
}

fn parse_error(text: &str) -> (usize, ObjErrorKind) {
    match parse(text) {
        Err(SceneError::Parse { file, line, kind }) => {
            assert_eq!(file, "test.obj");
            (line, kind)
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}

const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

#[test]
fn each_error_kind_names_its_line() {
    assert_eq!(
        parse_error("# c\nv 1 2\n"),
        (
            2,
            ObjErrorKind::MissingNumbers {
                statement: "v",
                expected: 3,
                found: 2
            }
        )
    );
    let (line, kind) = parse_error("v 0 0 0\n\nv nan 0 0\n");
    assert_eq!(line, 3);
    assert!(matches!(kind, ObjErrorKind::NonFiniteCoordinate { value } if value.is_nan()));
    assert_eq!(parse_error("v 0 0 0\nv inf 0 0\n").0, 2);
    assert_eq!(
        parse_error(&format!("{TRIANGLE}f 1 2 99\n")),
        (4, ObjErrorKind::IndexOutOfRange { index: 99, count: 3 })
    );
    assert_eq!(
        parse_error(&format!("{TRIANGLE}f 1 2 -4\n")),
        (4, ObjErrorKind::IndexOutOfRange { index: -4, count: 3 })
    );
    assert_eq!(
        parse_error(&format!("{TRIANGLE}f 1 2\n")),
        (4, ObjErrorKind::TooFewFaceVertices { count: 2 })
    );
    assert_eq!(
        parse_error("v 0 x 0\n"),
        (1, ObjErrorKind::BadNumber { token: "x".into() })
    );
    assert_eq!(
        parse_error(&format!("{TRIANGLE}f 1 2 3a\n")),
        (4, ObjErrorKind::BadReference { token: "3a".into() })
    );
    let message = parse(&format!("{TRIANGLE}f 1 2 99\n")).unwrap_err().to_string();
    assert!(message.starts_with("test.obj:4: "), "{message}");
}

#[test]
fn empty_and_unreadable_inputs_are_errors() {
    assert!(matches!(parse(""), Err(SceneError::Empty { .. })));
    assert!(matches!(
        parse("# only a comment\nv 0 0 0\n"),
        Err(SceneError::Empty { .. })
    ));
    let missing = "/nonexistent/dir/scene.obj";
    match Scene::load_obj(missing, &LoadOptions::default()) {
        Err(e @ SceneError::Io { .. }) => assert!(e.to_string().contains(missing)),
        other => panic!("expected an I/O error, got {other:?}"),
    }
}

#[test]
fn invalid_utf8_names_its_line() {
    let path = std::env::temp_dir().join(format!("epsvis-utf8-{}.obj", std::process::id()));
    std::fs::write(&path, b"v 0 0 0\nv 1 0 0\nv 0 \xff 0\n").unwrap();
    let result = Scene::load_obj(&path, &LoadOptions::default());
    std::fs::remove_file(&path).unwrap();
    assert!(matches!(
        result,
        Err(SceneError::Parse {
            line: 3,
            kind: ObjErrorKind::InvalidUtf8,
            ..
        })
    ));
}

#[test]
fn identical_coordinates_are_welded_across_objects() {
    let text = "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no b\nv 1 0 0\nv -0.0 1 0\nv 1 1 0\nv 1 1 1e-300\nf 4 6 5\n";
    let (scene, report) = parse(text).unwrap();
    assert_eq!(
        (
            scene.vertex_count(),
            report.welded_vertices,
            report.unreferenced_vertices
        ),
        (4, 2, 1)
    );
    assert_eq!(
        scene.objects().iter().map(|o| o.name.as_str()).collect::<Vec<_>>(),
        ["a", "b"]
    );
    assert_eq!(scene.face_object(epsvis::FaceId(1)), 1);
    let shared = scene
        .edge_between(epsvis::VertexId(1), epsvis::VertexId(2))
        .expect("the welded edge");
    assert_eq!(scene.edge_faces(shared).len(), 2);
    scene.assert_well_formed();
}

#[test]
fn ignored_statements_are_counted_and_relative_indices_resolved() {
    let text = "mtllib x.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\ns off\nl 1 2 3\nf -3/1/1 -2/1/1 -1//1\n";
    let (scene, report) = parse(text).unwrap();
    assert_eq!(scene.face_count(), 1);
    assert_eq!(report.ignored_statements.values().sum::<usize>(), 6);
    assert_eq!(report.ignored_statements["l"], 1);
}

#[test]
fn repairs_are_reported() {
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.3 0.3 0\nv 2 0 0\n\
                f 1 2 2 3 4\nf 1 2 5 4\nf 1 2 6\n";
    let (scene, report) = parse(text).unwrap();
    let kinds: Vec<(usize, RepairKind)> = report.repairs.iter().map(|r| (r.line, r.kind)).collect();
    assert_eq!(
        kinds,
        [
            (7, RepairKind::RepeatedVertices),
            (8, RepairKind::NonConvex),
            (9, RepairKind::Degenerate)
        ]
    );
    assert_eq!(scene.face_count(), 3);
    let strict = LoadOptions {
        repair: false,
        ..LoadOptions::default()
    };
    assert!(matches!(
        Scene::parse_obj(text, "t", &strict),
        Err(SceneError::RepeatedVertex { .. })
    ));
}

/// Deviation from the best-fit plane over the face's size (bounding-box diagonal).
fn planarity(points: &[DVec3]) -> f64 {
    let c = points.iter().copied().sum::<DVec3>() / points.len() as f64;
    let n = (0..points.len())
        .map(|i| (points[i] - c).cross(points[(i + 1) % points.len()] - c))
        .sum::<DVec3>()
        .normalize();
    let (lo, hi) = points
        .iter()
        .fold((points[0], points[0]), |(l, h), &p| (l.min(p), h.max(p)));
    points.iter().map(|&p| (p - c).dot(n).abs()).fold(0.0, f64::max) / (hi - lo).length()
}

#[test]
fn the_cornell_box_loads_and_its_warped_wall_is_fanned() {
    let (scene, report) = Scene::load_obj(CORNELL, &LoadOptions::default()).unwrap();
    scene.assert_well_formed();
    let names: Vec<&str> = scene.objects().iter().map(|o| o.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "light",
            "floor",
            "ceiling",
            "back_wall",
            "right_wall",
            "left_wall",
            "short_block",
            "tall_block"
        ]
    );
    assert_eq!(report.repairs.len(), 1, "{:?}", report.repairs);
    let wall = &report.repairs[0];
    assert_eq!(
        (wall.line, wall.kind, wall.object, wall.faces_out),
        (41, RepairKind::NonPlanar, 5, 2)
    );
    assert!(wall.measure > 100.0 * NONPLANAR_REL_TOLERANCE, "{}", wall.measure);
    // The other quads are planar up to rounding, far below the tolerance.
    let noise = scene
        .face_ids()
        .filter(|&f| scene.face(f).len() == 4)
        .map(|f| planarity(&scene.face_points(f).collect::<Vec<_>>()));
    let noise = noise.fold(0.0, f64::max);
    println!(
        "left wall {:.4e} of its size; worst other quad {noise:.3e}",
        wall.measure
    );
    assert!(noise < 1e-3 * NONPLANAR_REL_TOLERANCE);
    assert_eq!(
        (scene.vertex_count(), scene.face_count(), report.welded_vertices),
        (28, 17, 12)
    );
}

#[test]
fn the_bunny_loads_with_its_holes() {
    let (scene, report) = Scene::load_obj(BUNNY, &LoadOptions::default()).unwrap();
    assert_eq!((report.vertex_records, report.face_records), (35_947, 69_451));
    // 1,113 `v` statements are used by no face; no two used ones coincide.
    assert_eq!((report.unreferenced_vertices, report.welded_vertices), (1_113, 0));
    assert_eq!((scene.vertex_count(), scene.face_count()), (34_834, 69_451));
    assert!(report.repairs.is_empty());
    assert_eq!(scene.edge_count(), 104_288);
    assert_eq!(scene.boundary_edges().count(), 223);
    assert_eq!(scene.non_manifold_edges().count(), 0);
    assert_eq!(scene.components().count, 1);
    scene.build_layers();
    scene.assert_well_formed();
}
