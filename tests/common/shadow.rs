//! Shadow scenes of the corpus and the sharp-shadow run the tests share.

use std::collections::BTreeMap;
use std::path::PathBuf;

use epsvis::{FaceId, FilteredKernel, GridHits, IMesh, Light, LoadOptions, Scene, ShadowRun, sharp_shadows};
use glam::DVec3;

/// The point light of the Cornell box for sharp shadows: below the centre of its lamp.
pub const CORNELL_POINT_LIGHT: [f64; 3] = [278.0, 540.0, 279.5];

/// A corpus scene with its light.
pub struct ShadowScene {
    /// Its name (file stem, with its folder).
    pub name: String,
    /// The scene.
    pub scene: Scene,
    /// Its light.
    pub light: Light,
}

pub use epsvis::header_light;

/// Every corpus scene with faces and at most `max_faces` of them, with its light: the
/// header's, the Cornell point light, or a point light above the scene.
pub fn corpus_shadow_scenes(max_faces: usize) -> Vec<ShadowScene> {
    let root = super::corpus_dir();
    let mut files: Vec<PathBuf> = ["shadow", "found", "real"]
        .iter()
        .filter_map(|d| std::fs::read_dir(root.join(d)).ok())
        .flatten()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "obj"))
        .collect();
    files.sort();
    files
        .into_iter()
        .filter_map(|path| {
            let text = std::fs::read_to_string(&path).ok()?;
            let (scene, _) = Scene::parse_obj(&text, &path.to_string_lossy(), &LoadOptions::default()).ok()?;
            if scene.face_count() == 0 || scene.face_count() > max_faces {
                return None;
            }
            let stem = path.file_stem()?.to_string_lossy().into_owned();
            if stem.starts_with("eps-growth-") || stem.starts_with(epsvis::CHECK_PREFIX) {
                // Kept by the ε sweep, which replays its own scenes, and by the
                // campaigns, which the corpus replay runs by their check.
                return None;
            }
            let folder = path.parent()?.file_name()?.to_string_lossy().into_owned();
            let light = header_light(&text).unwrap_or_else(|| default_light(&stem, &scene));
            Some(ShadowScene {
                name: format!("{folder}/{stem}"),
                scene,
                light,
            })
        })
        .collect()
}

fn default_light(stem: &str, scene: &Scene) -> Light {
    if stem == "cornell-box" {
        Light::Point(DVec3::from_array(CORNELL_POINT_LIGHT))
    } else {
        Light::Point(epsvis::light_above(scene))
    }
}

/// The i-edges of each face, as the shadow pipeline takes them.
pub fn contacts(scene: &Scene, eps: f64) -> BTreeMap<FaceId, Vec<[DVec3; 2]>> {
    IMesh::build(scene, eps).segments_by_face()
}

/// The sharp shadows of `light` at `eps`, with the production kernel and the grid.
pub fn run(scene: &Scene, light: Light, eps: f64) -> ShadowRun {
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, eps);
    sharp_shadows(&k, &hits, light, eps, &contacts(scene, eps), &())
}

/// The ground truth's exclusion rule.
#[allow(unused_imports)]
pub use epsvis::near_feature;

/// The bunny's ε (1e-5 of its bounding-box diagonal, `Scene::default_eps`).
pub const BUNNY_EPS: f64 = 2.5024663121209046e-6;

/// The Stanford bunny of the corpus and its sharp skeleton under `light`, at its ε.
pub fn bunny_skeleton(light: Light) -> (Scene, epsvis::Graph) {
    let path = super::corpus_dir().join("real/stanford-bunny.obj");
    let (scene, _) = Scene::load_obj(&path, &LoadOptions::default()).expect("the bunny loads");
    assert_eq!(scene.default_eps(), BUNNY_EPS);
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, BUNNY_EPS);
    let graph = epsvis::skeleton(&k, &hits, light, BUNNY_EPS, &()).0;
    (scene, graph)
}

/// The swath event (`DE`, definition 18) of edge `e` whose lines met edge `g`.
pub fn event_meeting(graph: &epsvis::Graph, e: epsvis::EdgeId, g: epsvis::EdgeId) -> (usize, &epsvis::Node) {
    graph
        .nodes
        .iter()
        .enumerate()
        .find(|(_, n)| {
            n.kind == epsvis::EslKind::DE
                && n.generators == [epsvis::Generator::Edge(e)]
                && n.met.contains(&epsvis::Generator::Edge(g))
        })
        .expect("the event of e meeting g")
}

/// The `DV` node of vertex `v`.
pub fn vertex_node(graph: &epsvis::Graph, v: epsvis::VertexId) -> (usize, &epsvis::Node) {
    graph
        .nodes
        .iter()
        .enumerate()
        .find(|(_, x)| x.kind == epsvis::EslKind::DV && x.generators == [epsvis::Generator::Vertex(v)])
        .expect("the vertex's node")
}

/// Whether the invariant check finds an open arc end at node `n` of `graph`.
pub fn open_at(scene: &Scene, graph: &epsvis::Graph, n: usize) -> bool {
    epsvis::check_graph(scene, graph)
        .iter()
        .any(|v| matches!(v, epsvis::Violation::OpenEnd { node, .. } if *node == n))
}

/// The oracle's exact cast of `line` with the native generators `natives`, at `eps`,
/// over the faces of `scene` near it ([`super::faces_near_line`]), and the face of
/// `scene` its blocker is, if a face.
pub fn exact_cast_near(
    scene: &Scene,
    line: epsvis::Line,
    natives: &[epsvis::Generator],
    eps: f64,
) -> (epsvis_oracle::ExactCast, Option<FaceId>) {
    use epsvis_oracle as oracle;
    let (mesh, ids, faces) = super::faces_near_line(scene, line, 2.0 * eps);
    let at = |v: epsvis::VertexId| ids.binary_search(&v.0).expect("a kept vertex") as u32;
    let exact: Vec<oracle::Gen> = natives
        .iter()
        .filter_map(|g| match *g {
            epsvis::Generator::Vertex(v) => Some(oracle::Gen::Vertex(at(v))),
            epsvis::Generator::Edge(e) => {
                let [a, b] = scene.edge_vertices(e);
                Some(oracle::Gen::Edge(at(a), at(b)))
            }
            _ => None,
        })
        .collect();
    let cast = oracle::cast_joined(&mesh, epsvis::oracle_line(line), &exact, eps).expect("exact");
    let face = match cast.blocker.as_ref().map(|b| &b.element) {
        Some(&oracle::Elem::Face(f)) => Some(faces[f as usize]),
        _ => None,
    };
    (cast, face)
}

/// The sharp skeleton of `scene` under `light` at `eps`, checked to break no invariant.
pub fn consistent_skeleton(scene: &Scene, light: Light, eps: f64) -> (epsvis::Graph, epsvis::SkeletonStats) {
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, eps);
    let (graph, stats) = epsvis::skeleton(&k, &hits, light, eps, &());
    let violations = epsvis::check_graph(scene, &graph);
    assert!(violations.is_empty(), "{violations:?}");
    (graph, stats)
}
