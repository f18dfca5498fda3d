//! Shared helpers of the integration tests: conversions between the engine's, the
//! oracle's and the generators' plain types, and the corpus of counterexamples.
#![allow(dead_code)]

pub mod eps_features;
pub mod shadow;
pub mod soft_scenes;

use epsvis::{Direction, Generator, Line, Scene};
use epsvis_generators as generators;
use epsvis_oracle as oracle;
use glam::DVec3;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub fn v(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

/// The edge between vertices `a` and `b` of `scene`.
pub fn edge_between(scene: &Scene, a: u32, b: u32) -> epsvis::EdgeId {
    scene
        .edge_ids()
        .find(|&e| {
            let mut vs = scene.edge_vertices(e).map(|v| v.0);
            vs.sort_unstable();
            vs == [a.min(b), a.max(b)]
        })
        .expect("edge")
}

/// The first swath event (`SE` or `DE`, definition 18) of edge `e` in `graph`.
pub fn event_of(graph: &epsvis::Graph, e: epsvis::EdgeId) -> (usize, &epsvis::Node) {
    graph
        .nodes
        .iter()
        .enumerate()
        .find(|(_, n)| {
            matches!(n.kind, epsvis::EslKind::SE | epsvis::EslKind::DE) && n.generators == [Generator::Edge(e)]
        })
        .expect("an event of the edge")
}

/// A scene of `tests/scenes/`, by its file name without `.obj`.
pub fn test_scene(name: &str) -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/scenes/{name}.obj"));
    let text = std::fs::read_to_string(path).expect("scene");
    Scene::parse_obj(&text, name, &epsvis::LoadOptions::default())
        .expect("scene")
        .0
}

/// The oracle's name of an occluder generator (an edge by its sorted vertex ids), if
/// it is one (not on the light).
pub fn oracle_gen(scene: &Scene, g: Generator) -> Option<oracle::Gen> {
    match g {
        Generator::Vertex(v) => Some(oracle::Gen::Vertex(v.0)),
        Generator::Edge(e) => {
            let [a, b] = scene.edge_vertices(e);
            Some(oracle::Gen::Edge(a.0.min(b.0), a.0.max(b.0)))
        }
        Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => None,
    }
}

pub fn line(l: &generators::Line) -> Line {
    Line::new(v(l.origin), v(l.through))
}

pub fn oline(l: &generators::Line) -> oracle::Line {
    oracle::Line {
        origin: l.origin,
        through: l.through,
    }
}

pub fn sign(s: oracle::Sign) -> epsvis::Sign {
    match s {
        oracle::Sign::Negative => epsvis::Sign::Negative,
        oracle::Sign::Zero => epsvis::Sign::Zero,
        oracle::Sign::Positive => epsvis::Sign::Positive,
    }
}

pub fn dir(r: &generators::DirDesc) -> (Direction, oracle::Dir) {
    match *r {
        generators::DirDesc::Points(o, t) => (Direction::Points(v(o), v(t)), oracle::Dir::Points(o, t)),
        generators::DirDesc::Vector(d) => (Direction::Vector(v(d)), oracle::Dir::Vector(d)),
    }
}

/// The corpus folder of the repository.
pub fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus")
}

/// A counterexample: a scene (or a bare configuration written as one), the query line,
/// ε, the check that failed and what each side answered.
pub struct Case<'a> {
    pub check: &'a str,
    pub family: &'a str,
    pub eps: f64,
    pub line: Option<([f64; 3], [f64; 3])>,
    pub vertices: &'a [[f64; 3]],
    pub faces: &'a [Vec<u32>],
    pub engine: String,
    pub oracle: String,
    /// More header fields the replay needs (`edge`, `apex`, `viewer`, …).
    pub extra: Vec<(&'static str, String)>,
}

/// The OBJ text of a case. Coordinates are written with Rust's shortest round-trip
/// formatting, so they parse back to the same f64 bits.
pub fn case_obj(case: &Case) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# epsvis counterexample");
    let _ = writeln!(s, "# check: {}", case.check);
    let _ = writeln!(s, "# family: {}", case.family);
    let _ = writeln!(s, "# eps: {:?}", case.eps);
    if let Some((o, t)) = case.line {
        let _ = writeln!(
            s,
            "# line: {:?} {:?} {:?} {:?} {:?} {:?}",
            o[0], o[1], o[2], t[0], t[1], t[2]
        );
    }
    for (k, v) in &case.extra {
        let _ = writeln!(s, "# {k}: {v}");
    }
    let _ = writeln!(s, "# engine: {}", case.engine);
    let _ = writeln!(s, "# oracle: {}", case.oracle);
    for p in case.vertices {
        let _ = writeln!(s, "v {:?} {:?} {:?}", p[0], p[1], p[2]);
    }
    for f in case.faces {
        let idx: Vec<String> = f.iter().map(|i| (i + 1).to_string()).collect();
        let _ = writeln!(s, "f {}", idx.join(" "));
    }
    s
}

/// Writes a failing case into `corpus/found/` atomically (temporary file, then
/// rename) and returns its path. The name is a hash of the content, so the same case
/// is written once.
pub fn write_case(case: &Case) -> std::io::Result<PathBuf> {
    let text = case_obj(case);
    let name = format!("{}-{:016x}.obj", case.check, epsvis::fnv1a(text.as_bytes()));
    epsvis::write_atomic(&corpus_dir().join("found"), &name, &text)
}

/// The header fields of a corpus case (`# key: value` lines).
#[allow(unused_imports)]
pub use epsvis::corpus_header as header;

/// The query line of a case header.
pub fn header_line(text: &str) -> Option<Line> {
    let (_, l) = header(text).into_iter().find(|(k, _)| k == "line")?;
    let x: Vec<f64> = l.split_whitespace().filter_map(|t| t.parse().ok()).collect();
    (x.len() == 6).then(|| Line::new(DVec3::new(x[0], x[1], x[2]), DVec3::new(x[3], x[4], x[5])))
}

/// The ε of a case header.
pub fn header_eps(text: &str) -> Option<f64> {
    header(text)
        .into_iter()
        .find(|(k, _)| k == "eps")
        .and_then(|(_, e)| e.parse().ok())
}

/// A small deterministic generator (xorshift64*), for test inputs that must not depend
/// on a strategy's evolution.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [-1, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    pub fn point(&mut self, scale: f64) -> DVec3 {
        DVec3::new(self.unit(), self.unit(), self.unit()) * scale
    }
    /// 10^x for x uniform in [lo, hi].
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(lo + (hi - lo) * (self.unit() * 0.5 + 0.5))
    }
}

/// The representable value `n` steps from `x`.
pub fn ulps(x: f64, n: i64) -> f64 {
    epsvis_generators::ulps(x, n)
}

#[allow(unused_imports)]
pub use epsvis::{Agreement as Outcome, ambiguous};

/// Every face hit, multiface and vertex block/generate of the scene on the line, by
/// the production kernel and by the oracle ([`epsvis::scene_line_agreement`]).
pub fn check_scene_line(
    scene: &epsvis::Scene,
    mesh: &oracle::Mesh,
    line: Line,
    eps: f64,
    faces: Option<&[u32]>,
) -> Outcome {
    epsvis::scene_line_agreement(&epsvis::FilteredKernel::new(), scene, mesh, line, eps, faces)
}

/// The oracle's mesh of a scene.
#[allow(unused_imports)]
pub use epsvis::oracle_mesh as mesh_of;

/// `n` values of a strategy, deterministically (a fixed ChaCha seed per test).
pub fn sample<S: proptest::strategy::Strategy>(s: S, n: usize, seed: u8) -> Vec<S::Value> {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]);
    let mut r = TestRunner::new_with_rng(Config::default(), rng);
    (0..n)
        .filter_map(|_| s.new_tree(&mut r).ok().map(|t| t.current()))
        .collect()
}

/// The engine's ε casting of a line by brute force over the scene (production kernel).
pub fn brute_cast(k: &epsvis::FilteredKernel, scene: &epsvis::Scene, line: Line, eps: f64) -> epsvis::EslCast {
    let hits = epsvis::BruteHits { scene, kernel: k };
    epsvis::cast_esl(k, scene, &hits, line, &[], eps, epsvis::CastMode::Epsilon)
}

/// A viewer (definition 10) as header text with exact f64 bits, and back.
pub fn viewer_text(v: epsvis::predicates::Viewer) -> String {
    use epsvis::predicates::Viewer;
    let f = |p: DVec3| format!("{:?} {:?} {:?}", p.x, p.y, p.z);
    match v {
        Viewer::Dir(Direction::Points(o, t)) => format!("points {} {}", f(o), f(t)),
        Viewer::Dir(Direction::Vector(d)) => format!("vector {}", f(d)),
        Viewer::Point(p) => format!("point {}", f(p)),
    }
}

/// The viewer of [`viewer_text`].
pub fn parse_viewer(s: &str) -> Option<epsvis::predicates::Viewer> {
    use epsvis::predicates::Viewer;
    let mut it = s.split_whitespace();
    let kind = it.next()?;
    let x: Vec<f64> = it.filter_map(|t| t.parse().ok()).collect();
    let p = |i: usize| DVec3::new(x[i], x[i + 1], x[i + 2]);
    match (kind, x.len()) {
        ("points", 6) => Some(Viewer::Dir(Direction::Points(p(0), p(3)))),
        ("vector", 3) => Some(Viewer::Dir(Direction::Vector(p(0)))),
        ("point", 3) => Some(Viewer::Point(p(0))),
        _ => None,
    }
}

/// The oracle's form of a viewer.
pub fn oracle_viewer(viewer: epsvis::predicates::Viewer) -> oracle::Viewer {
    use epsvis::predicates::Viewer;
    match viewer {
        Viewer::Dir(Direction::Points(o, t)) => oracle::Viewer::Dir(oracle::Dir::Points(o.to_array(), t.to_array())),
        Viewer::Dir(Direction::Vector(d)) => oracle::Viewer::Dir(oracle::Dir::Vector(d.to_array())),
        Viewer::Point(p) => oracle::Viewer::Point(p.to_array()),
    }
}

/// The faces of an indexed face set around the edge `(ia, ib)`, as the oracle's
/// adjacent faces (each cycle with the positions of both endpoints).
pub fn adjacent_faces(vs: &[[f64; 3]], fs: &[Vec<u32>], ia: u32, ib: u32) -> Vec<oracle::AdjacentFace> {
    fs.iter()
        .filter_map(|f| {
            let n = f.len();
            let pa = f.iter().position(|&x| x == ia)?;
            let pb = f.iter().position(|&x| x == ib)?;
            ((pa + 1) % n == pb || (pb + 1) % n == pa).then(|| oracle::AdjacentFace {
                cycle: f.iter().map(|&i| vs[i as usize]).collect(),
                a_index: pa,
                b_index: pb,
            })
        })
        .collect()
}

/// The wedges `(previous, next)` of the faces around vertex `apex`.
pub fn wedges_around(vs: &[[f64; 3]], fs: &[Vec<u32>], apex: u32) -> Vec<(DVec3, DVec3)> {
    fs.iter()
        .filter_map(|f| {
            let i = f.iter().position(|&x| x == apex)?;
            let m = f.len();
            Some((v(vs[f[(i + m - 1) % m] as usize]), v(vs[f[(i + 1) % m] as usize])))
        })
        .collect()
}

/// A known-failures list of the corpus (`<key> | <reason>` lines, `#` comments): key to
/// reason.
pub fn known_list(file: &str) -> std::collections::BTreeMap<String, String> {
    let text = std::fs::read_to_string(corpus_dir().join(file)).unwrap_or_default();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split_once('|'))
        .map(|(k, r)| (k.trim().to_owned(), r.trim().to_owned()))
        .collect()
}

/// The faces of `scene` whose bounding boxes, grown by `grow`, meet `line`, as the
/// oracle's mesh, with the sorted ids of the scene's vertices it keeps (vertex `i` of
/// the mesh is `ids[i]`) and the faces it keeps (face `j` of the mesh is `faces[j]`). With `grow` above ε it holds every vertex, edge and face
/// within ε of the line, the only elements an exact cast of it meets (the slab test's
/// rounding, some 1e-16 of the scene's size along the line, is far below `grow − ε`).
pub fn faces_near_line(scene: &Scene, line: Line, grow: f64) -> (oracle::Mesh, Vec<u32>, Vec<epsvis::FaceId>) {
    let (o, d) = (line.origin, line.dir());
    let meets = |lo: DVec3, hi: DVec3| {
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        for k in 0..3 {
            if d[k] == 0.0 {
                if o[k] < lo[k] || o[k] > hi[k] {
                    return false;
                }
                continue;
            }
            let (u, v) = ((lo[k] - o[k]) / d[k], (hi[k] - o[k]) / d[k]);
            (t0, t1) = (t0.max(u.min(v)), t1.min(u.max(v)));
        }
        t0 <= t1
    };
    let near: Vec<epsvis::FaceId> = scene
        .face_ids()
        .filter(|&f| {
            let pts: Vec<DVec3> = scene.face_points(f).collect();
            let lo = pts.iter().fold(DVec3::INFINITY, |m, p| m.min(*p)) - DVec3::splat(grow);
            let hi = pts.iter().fold(DVec3::NEG_INFINITY, |m, p| m.max(*p)) + DVec3::splat(grow);
            meets(lo, hi)
        })
        .collect();
    let mut ids: Vec<u32> = near.iter().flat_map(|&f| scene.face(f).iter().map(|v| v.0)).collect();
    ids.sort_unstable();
    ids.dedup();
    let at = |v: u32| ids.binary_search(&v).expect("a kept vertex") as u32;
    let faces = near
        .iter()
        .map(|&f| scene.face(f).iter().map(|v| at(v.0)).collect())
        .collect();
    let vertices = ids.iter().map(|&v| scene.vertices()[v as usize].to_array()).collect();
    (oracle::Mesh { vertices, faces }, ids, near)
}
