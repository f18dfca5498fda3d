//! The inputs of the speed–accuracy chart (issue 6, item 4): generated degenerate
//! scenes (the families of `epsvis-generators`, sampled with fixed seeds) and the real
//! scenes of the corpus, each with a point or directional light, and the fixed set of
//! queries cast on each scene by every method.

use std::path::Path;

use glam::DVec3;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use crate::grid::ray_sets::{SplitMix64, light_above};
use crate::lines::Line;
use crate::scene::{FaceId, LoadOptions, Scene, SceneError, VertexId};
use crate::stabbing::Light;
use crate::stability::step_ulps;
use epsvis_generators as generators;

/// The point light of the Cornell box: just below the centre of its lamp (the light
/// of the README's `epsvis shadow` example).
pub const CORNELL_LIGHT: DVec3 = DVec3::new(278.0, 540.0, 279.5);

/// How far past its through-point a ray query's target lies, in scene diagonals: the
/// query asks whether the ray is blocked at (or before) the vertex, edge point or
/// random point it is aimed at.
pub const TARGET_PAST_DIAGONALS: f64 = 1e-3;

/// How far from the centre of the scene's box the sources of the ray queries lie, in
/// scene diagonals.
pub const SOURCE_DISTANCE_DIAGONALS: f64 = 2.0;

/// How many ulps the second ray through each sampled vertex moves the vertex (on every
/// coordinate, towards zero): a rounded point inside the vertex's fan.
pub const VERTEX_NUDGE_ULPS: i64 = 3;

/// A landing point lies on the first face the light's ray crosses at least this far
/// (relative to the ray's length) past the vertex it goes through.
const LANDING_MIN_PAST: f64 = 1e-9;

/// What a query asks, and how it was built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum QueryKind {
    /// A ray from an outside source through a vertex (exactly, or a few ulps inside
    /// its fan): blocked before its target just past the vertex?
    Vertex,
    /// A ray from an outside source through a rounded point of an edge.
    Edge,
    /// A ray from an outside source through a random point of the scene's box.
    Random,
    /// A ground-truth sample: a random point on a face, lit by the light?
    Surface,
    /// A ground-truth sample: where the light's ray through a vertex lands on the first
    /// face behind it (a point on the vertex's shadow line), lit?
    Landing,
}

impl QueryKind {
    /// Whether the query is a ground-truth sample (a point on a receiver face lit or
    /// not) rather than a ray query.
    #[must_use]
    pub fn is_ground_truth(self) -> bool {
        matches!(self, QueryKind::Surface | QueryKind::Landing)
    }
}

/// One query: a ray and its target, the same for every method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Query {
    /// How it was built.
    pub kind: QueryKind,
    /// The ray, from its source through its aim point.
    pub line: Line,
    /// The line parameter of the target (1 for a ground-truth sample: the point).
    pub t_end: f64,
    /// The face a ground-truth sample lies on: its own elements do not shadow it.
    pub own_face: Option<FaceId>,
}

/// Whether an input is generated or a real scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InputKind {
    /// Degenerate scenes from `epsvis-generators`.
    Generated,
    /// A scene of the corpus.
    Real,
}

impl InputKind {
    /// `generated` or `real`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            InputKind::Generated => "generated",
            InputKind::Real => "real",
        }
    }
}

/// One scene of an input, with its light and its queries.
#[derive(Clone, Debug)]
pub struct ChartScene {
    /// The scene.
    pub scene: Scene,
    /// Its light (for the ground-truth samples).
    pub light: Light,
    /// Its queries, ray queries first.
    pub queries: Vec<Query>,
}

/// An input of the chart: a family of generated scenes, or one corpus scene (the
/// small shadow scenes together form one input).
#[derive(Clone, Debug)]
pub struct ChartInput {
    /// Its name in the CSV: the family (`sliver`, ...) or the scene (`cornell-box`).
    pub name: String,
    /// Generated or real.
    pub kind: InputKind,
    /// Its scenes.
    pub scenes: Vec<ChartScene>,
}

/// How large a run is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ChartSize {
    /// Scenes sampled per generated family.
    pub scenes_per_family: usize,
    /// The most queries of each kind on a generated or small scene.
    pub per_kind_small: usize,
    /// The most queries of each kind on a large real scene.
    pub per_kind_large: usize,
    /// Whether the large real scenes (the Cornell box, the bunny) are included.
    pub large_scenes: bool,
    /// Timed repetitions of each engine batch (the fastest is kept).
    pub repeats: usize,
}

impl ChartSize {
    /// The full chart.
    pub const FULL: ChartSize = ChartSize {
        scenes_per_family: 6,
        per_kind_small: 24,
        per_kind_large: 40,
        large_scenes: true,
        repeats: 3,
    };
    /// A small run for tests: one scene per family, no large scene.
    pub const QUICK: ChartSize = ChartSize {
        scenes_per_family: 1,
        per_kind_small: 8,
        per_kind_large: 0,
        large_scenes: false,
        repeats: 1,
    };
}

/// Scenes of more faces than this are "large": their queries are capped at
/// [`ChartSize::per_kind_large`].
pub const LARGE_SCENE_FACES: usize = 1000;

/// The seed of the generated families (a fixed ChaCha seed).
const FAMILY_SEED: u8 = 0x4c;

/// `n` values of a strategy, deterministically.
fn sample<S: Strategy>(s: S, n: usize) -> Vec<S::Value> {
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[FAMILY_SEED; 32]);
    let mut runner = TestRunner::new_with_rng(Config::default(), rng);
    (0..n)
        .filter_map(|_| s.new_tree(&mut runner).ok().map(|t| t.current()))
        .collect()
}

/// A scene from the generators' plain description (`None` if the loader refuses it).
fn scene_of(desc: &generators::SceneDesc) -> Option<Scene> {
    let v = desc.vertices.iter().map(|p| DVec3::from_array(*p)).collect();
    Scene::from_faces(v, desc.faces.clone()).ok()
}

/// The generated families, `n` scenes each (fewer if the loader refuses one).
fn generated(n: usize) -> Vec<(&'static str, Vec<Scene>)> {
    let case = |cases: Vec<generators::SceneCase>| cases.iter().filter_map(|c| scene_of(&c.scene)).collect();
    let desc = |descs: Vec<generators::SceneDesc>| descs.iter().filter_map(scene_of).collect();
    vec![
        ("sliver", case(sample(generators::sliver(), n))),
        ("tiny-triangle", case(sample(generators::tiny_triangle(), n))),
        ("t-junction", case(sample(generators::t_junction(), n))),
        ("collinear-edges", case(sample(generators::collinear_edges(), n))),
        ("coplanar-faces", case(sample(generators::coplanar_faces(), n))),
        ("box-contact", case(sample(generators::box_contact(), n))),
        ("closed-polyhedron", desc(sample(generators::closed_polyhedron(), n))),
        ("vertex-fan", desc(sample(generators::vertex_fan(), n))),
    ]
}

/// The light named by a `# light point:X,Y,Z` or `# light dir:X,Y,Z` header line of
/// an OBJ text (the shadow scenes of the corpus name their light so).
#[must_use]
pub fn header_light(text: &str) -> Option<Light> {
    let line = text.lines().find_map(|l| l.strip_prefix("# light "))?;
    let (kind, rest) = line.trim().split_once(':')?;
    let v: Vec<f64> = rest.split(',').map(|c| c.trim().parse().ok()).collect::<Option<_>>()?;
    let p = DVec3::new(*v.first()?, *v.get(1)?, *v.get(2)?);
    match kind {
        "point" => Some(Light::Point(p)),
        "dir" => Some(Light::Directional(p)),
        _ => None,
    }
}

/// A corpus scene and its light: the header's, the Cornell light, or a point light
/// above the scene.
fn corpus_scene(path: &Path) -> Result<(Scene, Light), SceneError> {
    let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let (scene, _) = Scene::parse_obj(&text, &path.to_string_lossy(), &LoadOptions::default())?;
    let light = match header_light(&text) {
        Some(l) => l,
        None if path.file_stem().is_some_and(|s| s == "cornell-box") => Light::Point(CORNELL_LIGHT),
        None => Light::Point(light_above(&scene)),
    };
    Ok((scene, light))
}

/// The inputs of a run: the generated families, then the small shadow scenes of
/// `corpus/shadow/` (one input), then (full runs) `corpus/real/cornell-box.obj` and
/// `corpus/real/stanford-bunny.obj`.
///
/// # Errors
/// A [`SceneError`] if a corpus scene is missing or does not load.
pub fn chart_inputs(corpus: &Path, size: ChartSize) -> Result<Vec<ChartInput>, SceneError> {
    let mut inputs = Vec::new();
    for (k, (name, scenes)) in generated(size.scenes_per_family).into_iter().enumerate() {
        let scenes = scenes
            .into_iter()
            .enumerate()
            .map(|(i, s)| chart_scene(s, None, size, seed(k, i)))
            .collect();
        inputs.push(ChartInput {
            name: name.to_owned(),
            kind: InputKind::Generated,
            scenes,
        });
    }
    let shadow_dir = corpus.join("shadow");
    let mut files: Vec<_> = std::fs::read_dir(&shadow_dir)
        .map_err(|source| SceneError::Io {
            path: shadow_dir.clone(),
            source,
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "obj"))
        .collect();
    files.sort();
    let mut small = Vec::new();
    for (i, path) in files.iter().enumerate() {
        let (scene, light) = corpus_scene(path)?;
        small.push(chart_scene(scene, Some(light), size, seed(100, i)));
    }
    inputs.push(ChartInput {
        name: "corpus-shadow".to_owned(),
        kind: InputKind::Real,
        scenes: small,
    });
    if size.large_scenes {
        for (i, name) in ["cornell-box", "stanford-bunny"].iter().enumerate() {
            let (scene, light) = corpus_scene(&corpus.join("real").join(format!("{name}.obj")))?;
            inputs.push(ChartInput {
                name: (*name).to_owned(),
                kind: InputKind::Real,
                scenes: vec![chart_scene(scene, Some(light), size, seed(200, i))],
            });
        }
    }
    Ok(inputs)
}

/// The seed of scene `i` of input `k`.
fn seed(k: usize, i: usize) -> u64 {
    0x6368_6172_7400_0000 ^ ((k as u64) << 16) ^ i as u64
}

/// A scene with its light (a point light above it if none) and its queries.
fn chart_scene(scene: Scene, light: Option<Light>, size: ChartSize, seed: u64) -> ChartScene {
    let light = light.unwrap_or_else(|| Light::Point(light_above(&scene)));
    let cap = if scene.face_count() > LARGE_SCENE_FACES {
        size.per_kind_large
    } else {
        size.per_kind_small
    };
    let queries = scene_queries(&scene, light, cap, seed);
    ChartScene { scene, light, queries }
}

/// `min(n, cap)` indices spread evenly over `0..n`.
fn spread(n: usize, cap: usize) -> Vec<usize> {
    let m = n.min(cap);
    (0..m).map(|k| k * n / m.max(1)).collect()
}

/// A random point on the sphere of [`SOURCE_DISTANCE_DIAGONALS`] around the box.
fn source(rng: &mut SplitMix64, centre: DVec3, radius: f64) -> DVec3 {
    loop {
        let p = rng.in_box(DVec3::splat(-1.0), DVec3::ONE);
        let l = p.length();
        if l > 0.1 && l <= 1.0 {
            return centre + p * (radius / l);
        }
    }
}

/// A ray query from `o` through `p`, its target [`TARGET_PAST_DIAGONALS`] past `p`.
fn ray_query(kind: QueryKind, o: DVec3, p: DVec3, diagonal: f64) -> Query {
    let len = (p - o).length().max(f64::MIN_POSITIVE);
    Query {
        kind,
        line: Line::new(o, p),
        t_end: 1.0 + TARGET_PAST_DIAGONALS * diagonal / len,
        own_face: None,
    }
}

/// The fixed queries of a scene: up to `cap` of each kind (vertex rays twice: through
/// the vertex and through it moved [`VERTEX_NUDGE_ULPS`]), from a generator seeded
/// by `seed`.
fn scene_queries(scene: &Scene, light: Light, cap: usize, seed: u64) -> Vec<Query> {
    let mut rng = SplitMix64(seed);
    let (lo, hi) = scene.bbox();
    let (centre, d) = (0.5 * (lo + hi), scene.diagonal().max(f64::MIN_POSITIVE));
    let radius = SOURCE_DISTANCE_DIAGONALS * d;
    let mut out = Vec::new();
    for i in spread(scene.vertex_count(), cap) {
        let v = scene.vertex(VertexId(i as u32));
        let o = source(&mut rng, centre, radius);
        let nudged = DVec3::new(
            step_ulps(v.x, -VERTEX_NUDGE_ULPS * v.x.signum() as i64),
            step_ulps(v.y, -VERTEX_NUDGE_ULPS * v.y.signum() as i64),
            step_ulps(v.z, -VERTEX_NUDGE_ULPS * v.z.signum() as i64),
        );
        out.push(ray_query(QueryKind::Vertex, o, v, d));
        out.push(ray_query(QueryKind::Vertex, o, nudged, d));
    }
    for e in spread(scene.edge_count(), cap) {
        let [a, b] = scene.edge_points(crate::scene::EdgeId(e as u32));
        let t = 0.1 + 0.8 * rng.next_f64();
        let o = source(&mut rng, centre, radius);
        out.push(ray_query(QueryKind::Edge, o, a + t * (b - a), d));
    }
    for _ in 0..cap {
        let o = source(&mut rng, centre, radius);
        let p = rng.in_box(lo, hi);
        out.push(ray_query(QueryKind::Random, o, p, d));
    }
    out.extend(surface_samples(scene, light, cap, &mut rng));
    out.extend(landing_samples(scene, light, cap));
    out
}

/// A ground-truth sample at `p` on face `f`.
fn sample_query(kind: QueryKind, scene: &Scene, light: Light, f: FaceId, p: DVec3) -> Query {
    Query {
        kind,
        line: light.ray_to(scene, p),
        t_end: 1.0,
        own_face: Some(f),
    }
}

/// `cap` random points on random faces (uniform in a random fan triangle).
fn surface_samples(scene: &Scene, light: Light, cap: usize, rng: &mut SplitMix64) -> Vec<Query> {
    let n = scene.face_count() as u64;
    if n == 0 {
        return Vec::new();
    }
    (0..cap)
        .map(|_| {
            let f = FaceId((rng.next_u64() % n) as u32);
            let pts: Vec<DVec3> = scene.face_points(f).collect();
            let i = 1 + (rng.next_u64() as usize) % pts.len().saturating_sub(2).max(1);
            let (mut u, mut v) = (rng.next_f64(), rng.next_f64());
            if u + v > 1.0 {
                (u, v) = (1.0 - u, 1.0 - v);
            }
            let (a, b, c) = (pts[0], pts[i.min(pts.len() - 1)], pts[(i + 1).min(pts.len() - 1)]);
            sample_query(QueryKind::Surface, scene, light, f, a + (b - a) * u + (c - a) * v)
        })
        .collect()
}

/// For up to `cap` vertices, the point where the light's ray through the vertex first
/// crosses a face behind it (f64 ray–triangle crossing over the fan triangles of the
/// faces not around the vertex); vertices whose ray crosses nothing give no sample.
fn landing_samples(scene: &Scene, light: Light, cap: usize) -> Vec<Query> {
    let mut out = Vec::new();
    for i in spread(scene.vertex_count(), cap) {
        let v = VertexId(i as u32);
        let line = light.ray_to(scene, scene.vertex(v));
        let (o, r) = (line.origin, line.through - line.origin);
        let around = scene.vertex_faces(v);
        let best = scene
            .face_ids()
            .filter(|f| !around.contains(f))
            .filter_map(|f| crossing(scene, f, o, r).map(|t| (t, f)))
            .filter(|(t, _)| *t > 1.0 + LANDING_MIN_PAST)
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((t, f)) = best {
            out.push(sample_query(QueryKind::Landing, scene, light, f, o + t * r));
        }
    }
    out
}

/// The line parameter where `o + t r` crosses face `f` (Möller–Trumbore on its fan
/// triangles), if it does.
fn crossing(scene: &Scene, f: FaceId, o: DVec3, r: DVec3) -> Option<f64> {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    (1..pts.len().saturating_sub(1)).find_map(|i| {
        let (a, b, c) = (pts[0], pts[i], pts[i + 1]);
        let (e1, e2) = (b - a, c - a);
        let p = r.cross(e2);
        let det = e1.dot(p);
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let s = o - a;
        let u = s.dot(p) / det;
        let q = s.cross(e1);
        let w = r.dot(q) / det;
        ((0.0..=1.0).contains(&u) && w >= 0.0 && u + w <= 1.0).then(|| e2.dot(q) / det)
    })
}
