//! The checks of a campaign (issue 6, item 1), each run on one [`CampaignCase`] and
//! judged by the exact oracle or by an invariant: exact signs (definitions 1–3),
//! ε-predicates and the η contract (definitions 7–9, 12, 13), ESL certificates (§3.2),
//! graph invariants (§6.3), ground truth (design.md "Ground truth"), metamorphic
//! symmetries (design.md "Metamorphic") and merging as ε grows (design.md "Merging as
//! ε grows").

use epsvis_oracle as oracle;
use glam::DVec3;

use super::campaign_family::CampaignCase;
use super::campaign_judge::{
    ambiguous, arc_id, arc_ids, esl_certified, map_light_exact, map_scene_exact, metamorphic_symmetries, near_feature,
    node_id, node_ids, oracle_line, oracle_mesh, same_graph_ids, scene_line_agreement,
};
use crate::casting::GridHits;
use crate::imesh::IMesh;
use crate::kernel::{Direction, EPS_TEST_ETA, EPS_TEST_MIN_RELATIVE_EPS, FilteredKernel, Kernel};
use crate::meshing::Shade;
use crate::scene::{FaceId, Scene};
use crate::shadows::{Graph, check_graph, faces_away, sharp_shadows, skeleton};
use crate::stabbing::{Light, light_esls};

/// At most this many exact signs are compared per case (orient3d of each face's first
/// three vertices with every vertex, orient_dir and proj_dot with each direction).
pub const MAX_EXACT_SIGNS: usize = 2048;
/// Scenes with more edges than this skip the ESL check (its SEE enumeration is
/// quadratic in edges).
pub const MAX_ESL_EDGES: usize = 160;
/// Scenes with more faces than this skip the ground-truth check (the oracle's casting
/// of each sample is brute force).
pub const MAX_TRUTH_FACES: usize = 200;
/// At most this many ground-truth samples are judged per case.
pub const MAX_TRUTH_SAMPLES: usize = 96;
/// The barycentric points sampled on each fan triangle of a face (weights of its
/// second and third vertex).
pub const TRUTH_SAMPLES: [[f64; 2]; 3] = [[0.3125, 0.3125], [0.6, 0.2], [0.15, 0.7]];
/// The multiples of ε of the merging check.
pub const MERGE_FACTORS: [f64; 3] = [4.0, 16.0, 64.0];
/// The merging check stays at or below this fraction of the scene diagonal (the ε
/// sweep lists its known failures at 1e-2, `corpus/known_sweep_failures.txt`).
pub const MERGE_MAX_REL: f64 = 1e-3;

/// A check of the campaign.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum CampaignCheck {
    /// Exact signs: orient3d, orient_dir, proj_dot against the oracle.
    Exact,
    /// ε-predicates on the case's line against the oracle, and the η contract of the
    /// elementary ε-tests on every vertex and edge.
    Eps,
    /// Every valid light ESL passes exactly within ε(1 + η) of its generators.
    Esl,
    /// The sharp-shadow graph passes its invariants (`check_graph`).
    Graph,
    /// Sampled points: the subdivided mesh's shade equals the oracle's exact casting.
    Truth,
    /// Exact symmetries of the scene and the light give isomorphic graphs.
    Symmetry,
    /// The graph stays consistent at larger ε ([`MERGE_FACTORS`]).
    Merge,
    /// Fails on purpose on every case whose scene has at least [`PLANTED_MIN_FACES`]
    /// faces, whatever the engine answers. Not among [`CampaignCheck::ALL`]: it runs
    /// only when named (`--checks planted`), so that the campaign's exit codes,
    /// minimization, writing and interruption can be exercised without relying on a
    /// defect of the engine. Its cases minimize to [`PLANTED_MIN_FACES`] faces.
    Planted,
}

/// The planted check ([`CampaignCheck::Planted`]) fails on scenes with at least this
/// many faces: two, so that minimization has faces to remove and one to keep beside
/// the last.
pub const PLANTED_MIN_FACES: usize = 2;

/// The outcome of one check on one case.
#[derive(Clone, Debug, PartialEq)]
pub enum CheckOutcome {
    /// Everything compared agreed.
    Pass {
        /// Answers (signs, predicates, generators, samples, graphs) judged.
        judged: usize,
        /// Signs the f64 filter handed to the exact fallback.
        fallbacks: u64,
    },
    /// A disagreement.
    Fail(CheckFailure),
    /// The check does not apply to this case.
    Skipped(String),
}

/// What disagreed, and what each side answered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CheckFailure {
    /// The answer that disagreed (e.g. `orient3d f0 v3`).
    pub what: String,
    /// The engine's answer.
    pub engine: String,
    /// The oracle's (or the invariant's) answer.
    pub oracle: String,
}

impl CheckOutcome {
    fn fail(what: impl Into<String>, engine: impl Into<String>, oracle: impl Into<String>) -> CheckOutcome {
        CheckOutcome::Fail(CheckFailure {
            what: what.into(),
            engine: engine.into(),
            oracle: oracle.into(),
        })
    }

    /// Whether the check failed.
    #[must_use]
    pub fn is_fail(&self) -> bool {
        matches!(self, CheckOutcome::Fail(_))
    }
}

/// Signs the kernel handed to the exact fallback so far.
fn exact_total(k: &FilteredKernel) -> u64 {
    k.all_stats().iter().map(|(_, s)| s.exact).sum()
}

/// The engine's scene of a case, or why it is not one.
pub fn case_scene(case: &CampaignCase) -> Result<Scene, String> {
    let verts = case.scene.vertices.iter().map(|&p| DVec3::from_array(p)).collect();
    Scene::from_faces(verts, case.scene.faces.clone()).map_err(|e| format!("not a valid scene: {e}"))
}

impl CampaignCheck {
    /// Every check, in table order.
    pub const ALL: [CampaignCheck; 7] = [
        CampaignCheck::Exact,
        CampaignCheck::Eps,
        CampaignCheck::Esl,
        CampaignCheck::Graph,
        CampaignCheck::Truth,
        CampaignCheck::Symmetry,
        CampaignCheck::Merge,
    ];

    /// Every check that can be named: [`CampaignCheck::ALL`], then the planted one.
    pub fn named() -> impl Iterator<Item = CampaignCheck> {
        CampaignCheck::ALL.into_iter().chain([CampaignCheck::Planted])
    }

    /// The check's name: `exact`, `eps`, `esl`, `graph`, `truth`, `symmetry`, `merge`,
    /// `planted`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            CampaignCheck::Exact => "exact",
            CampaignCheck::Eps => "eps",
            CampaignCheck::Esl => "esl",
            CampaignCheck::Graph => "graph",
            CampaignCheck::Truth => "truth",
            CampaignCheck::Symmetry => "symmetry",
            CampaignCheck::Merge => "merge",
            CampaignCheck::Planted => "planted",
        }
    }

    /// The check of a name, if any ([`CampaignCheck::named`]).
    #[must_use]
    pub fn from_name(name: &str) -> Option<CampaignCheck> {
        CampaignCheck::named().find(|c| c.name() == name)
    }

    /// Runs the check on a case.
    #[must_use]
    pub fn run(self, case: &CampaignCase) -> CheckOutcome {
        if !(case.eps > 0.0 && case.eps.is_finite()) {
            return CheckOutcome::Skipped(format!("ε = {:?} is not positive", case.eps));
        }
        match self {
            CampaignCheck::Exact => return exact_signs(case),
            CampaignCheck::Planted => return planted(case),
            _ => {}
        }
        let scene = match case_scene(case) {
            Ok(s) => s,
            Err(e) => return CheckOutcome::Skipped(e),
        };
        match self {
            CampaignCheck::Exact => exact_signs(case),
            CampaignCheck::Eps => eps_predicates(case, &scene),
            CampaignCheck::Esl => esl_certificates(case, &scene),
            CampaignCheck::Graph => graph_invariants(case, &scene),
            CampaignCheck::Truth => ground_truth(case, &scene),
            CampaignCheck::Symmetry => symmetries(case, &scene),
            CampaignCheck::Merge => merging(case, &scene),
            CampaignCheck::Planted => planted(case),
        }
    }
}

/// The planted check ([`CampaignCheck::Planted`]).
fn planted(case: &CampaignCase) -> CheckOutcome {
    let faces = case.scene.faces.len();
    if faces < PLANTED_MIN_FACES {
        return CheckOutcome::Pass {
            judged: 1,
            fallbacks: 0,
        };
    }
    CheckOutcome::fail(
        "planted failure",
        format!("{faces} faces"),
        format!("fewer than {PLANTED_MIN_FACES} faces"),
    )
}

/// Compares one sign; `None` when they agree or the oracle rejects the input.
fn sign_differs(
    what: String,
    got: crate::kernel::Sign,
    want: Result<oracle::Sign, oracle::OracleError>,
) -> Option<CheckOutcome> {
    let want = want.ok()?;
    let (g, w) = (format!("{got:?}"), format!("{want:?}"));
    (g != w).then(|| CheckOutcome::fail(what, g, w))
}

/// The directions of the exact check at a face whose first vertex is `a`: the light's
/// ray to it and the case's own direction.
fn directions(case: &CampaignCase, a: DVec3) -> Vec<Direction> {
    let light = match case.light {
        Light::Point(l) => Direction::Points(l, a),
        Light::Directional(d) => Direction::Vector(d),
    };
    std::iter::once(light).chain(case.dir).collect()
}

fn oracle_dir(d: Direction) -> oracle::Dir {
    match d {
        Direction::Points(o, t) => oracle::Dir::Points(o.to_array(), t.to_array()),
        Direction::Vector(v) => oracle::Dir::Vector(v.to_array()),
    }
}

/// Exact signs (definitions 1–3) on every face triangle of the case.
fn exact_signs(case: &CampaignCase) -> CheckOutcome {
    let k = FilteredKernel::new();
    let s = &case.scene;
    let mut judged = 0;
    for (fi, face) in s.faces.iter().enumerate() {
        let pts: Option<Vec<[f64; 3]>> = face
            .iter()
            .take(3)
            .map(|&i| s.vertices.get(i as usize).copied())
            .collect();
        let Some(&[a, b, c]) = pts.as_deref() else { continue };
        let (va, vb, vc) = (DVec3::from(a), DVec3::from(b), DVec3::from(c));
        for (vi, &d) in s.vertices.iter().enumerate() {
            if face.iter().take(3).any(|&i| i as usize == vi) {
                continue; // orient3d(a, b, c, a) is zero by definition: nothing to judge
            }
            let got = k.orient3d(va, vb, vc, DVec3::from(d));
            if let Some(f) = sign_differs(format!("orient3d f{fi} v{vi}"), got, oracle::orient3d(a, b, c, d)) {
                return f;
            }
            judged += 1;
        }
        for r in directions(case, va) {
            let or = oracle_dir(r);
            let got = k.orient_dir(va, vb, vc, r);
            if let Some(f) = sign_differs(format!("orient_dir f{fi} {r:?}"), got, oracle::orient_dir(a, b, c, or)) {
                return f;
            }
            let got = k.proj_dot(va, vb, vc, r);
            if let Some(f) = sign_differs(format!("proj_dot f{fi} {r:?}"), got, oracle::proj_dot(a, b, c, or)) {
                return f;
            }
            judged += 2;
        }
        if judged >= MAX_EXACT_SIGNS {
            break;
        }
    }
    CheckOutcome::Pass {
        judged,
        fallbacks: exact_total(&k),
    }
}

/// The diagonal of the scene's and the line's points.
fn case_scale(case: &CampaignCase) -> f64 {
    let mut pts = case.scene.vertices.clone();
    pts.extend([case.line.origin.to_array(), case.line.through.to_array()]);
    epsvis_generators::bbox_diagonal(&pts)
}

/// Whether an elementary ε-test's f64 answer keeps the η contract: it is the exact
/// answer, or ε is below the contract's range, or the distance lies within η·ε of ε.
fn keeps_eta(engine: bool, d2: &oracle::Rational, eps: f64, scale: f64) -> bool {
    let Some(e) = oracle::Rational::from_f64(eps) else {
        return true;
    };
    engine == (*d2 <= e.square())
        || eps < EPS_TEST_MIN_RELATIVE_EPS * scale
        || oracle::within_band(d2, eps, EPS_TEST_ETA)
}

/// The composite ε-predicates on the case's line, then the η contract of the
/// elementary tests on every vertex and edge of the scene.
fn eps_predicates(case: &CampaignCase, scene: &Scene) -> CheckOutcome {
    let k = FilteredKernel::new();
    let (line, eps) = (case.line, case.eps);
    if !line.is_valid() {
        return CheckOutcome::Skipped("the query line has coincident points".into());
    }
    let mesh = oracle_mesh(scene);
    let agreement = scene_line_agreement(&k, scene, &mesh, line, eps, None);
    if let Some((what, got, want)) = agreement.failures.into_iter().next() {
        return CheckOutcome::fail(what, got, want);
    }
    let (ol, scale) = (oracle_line(line), case_scale(case));
    let mut judged = agreement.judged;
    for (i, p) in scene.vertices().iter().enumerate() {
        let Ok(d2) = oracle::point_line_dist2(p.to_array(), ol) else {
            continue;
        };
        let got = k.vertex_hit(*p, line, eps);
        if !keeps_eta(got, &d2, eps, scale) {
            return CheckOutcome::fail(format!("vertex_hit v{i}"), got.to_string(), (!got).to_string());
        }
        judged += 1;
    }
    for e in scene.edge_ids() {
        let [a, b] = scene.edge_points(e);
        let Ok(d2) = oracle::segment_line_dist2(a.to_array(), b.to_array(), ol) else {
            continue;
        };
        let got = k.edge_hit(a, b, line, eps);
        if !keeps_eta(got, &d2, eps, scale) {
            return CheckOutcome::fail(format!("edge_hit e{}", e.0), got.to_string(), (!got).to_string());
        }
        judged += 1;
    }
    CheckOutcome::Pass {
        judged,
        fallbacks: exact_total(&k),
    }
}

/// Every valid light ESL is certified exactly against its generators.
fn esl_certificates(case: &CampaignCase, scene: &Scene) -> CheckOutcome {
    if scene.edge_count() > MAX_ESL_EDGES {
        return CheckOutcome::Skipped(format!("{} edges > {MAX_ESL_EDGES}", scene.edge_count()));
    }
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, case.eps);
    let mut judged = 0;
    for esl in light_esls(&k, scene, &hits, case.light, case.eps) {
        for &g in &esl.generators {
            if !esl_certified(scene, esl.line, g, case.eps) {
                let what = format!("{:?} {:?}", esl.kind, esl.generators);
                return CheckOutcome::fail(
                    what,
                    format!("{:?} valid", esl.line),
                    format!("{g:?} farther than ε(1+η)"),
                );
            }
            judged += 1;
        }
    }
    CheckOutcome::Pass {
        judged,
        fallbacks: exact_total(&k),
    }
}

/// The sharp-shadow graph of the case at `eps`, with the production kernel.
fn graph_at(k: &FilteredKernel, scene: &Scene, light: Light, eps: f64) -> Graph {
    let hits = GridHits::new(scene, k, eps);
    skeleton(k, &hits, light, eps, &()).0
}

/// The graph's invariants, or a failure naming the first violations.
fn invariants(scene: &Scene, g: &Graph, what: String) -> Result<usize, CheckOutcome> {
    let v = check_graph(scene, g);
    if v.is_empty() {
        return Ok(g.nodes.len() + g.arcs.len());
    }
    let first: Vec<String> = v.iter().take(3).map(|x| format!("{x:?}")).collect();
    Err(CheckOutcome::fail(
        what,
        format!("{} violations: {}", v.len(), first.join("; ")),
        "no violation",
    ))
}

fn graph_invariants(case: &CampaignCase, scene: &Scene) -> CheckOutcome {
    let k = FilteredKernel::new();
    let g = graph_at(&k, scene, case.light, case.eps);
    match invariants(scene, &g, "graph invariants".into()) {
        Ok(judged) => CheckOutcome::Pass {
            judged,
            fallbacks: exact_total(&k),
        },
        Err(f) => f,
    }
}

/// The ground-truth sample points of a face: [`TRUTH_SAMPLES`] on each fan triangle.
fn truth_points(scene: &Scene, f: FaceId) -> Vec<DVec3> {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    (1..pts.len().saturating_sub(1))
        .flat_map(|i| {
            let (a, b, c) = (pts[0], pts[i], pts[i + 1]);
            TRUTH_SAMPLES.map(|[u, w]| a + (b - a) * u + (c - a) * w)
        })
        .collect()
}

fn ground_truth(case: &CampaignCase, scene: &Scene) -> CheckOutcome {
    if scene.face_count() > MAX_TRUTH_FACES {
        return CheckOutcome::Skipped(format!("{} faces > {MAX_TRUTH_FACES}", scene.face_count()));
    }
    let (k, eps, light) = (FilteredKernel::new(), case.eps, case.light);
    let hits = GridHits::new(scene, &k, eps);
    let run = sharp_shadows(&k, &hits, light, eps, &IMesh::build(scene, eps).segments_by_face(), &());
    let mesh = oracle_mesh(scene);
    let support = match light {
        Light::Point(l) => oracle::light_support_faces(&mesh, l.to_array(), eps).unwrap_or_default(),
        Light::Directional(_) => Vec::new(),
    };
    let mut judged = 0;
    for f in scene.face_ids() {
        for p in truth_points(scene, f) {
            if judged >= MAX_TRUTH_SAMPLES {
                break;
            }
            let got = run.shade_at(f, p);
            let truth = if faces_away(scene, f, light, eps) {
                Shade::Umbra
            } else {
                let o = light.ray_to(scene, p).origin;
                if near_feature(scene, o, p, eps) {
                    continue;
                }
                match oracle::segment_blocked_skipping(&mesh, o.to_array(), p.to_array(), eps, &support) {
                    Ok(true) => Shade::Umbra,
                    Ok(false) => Shade::Lit,
                    Err(_) => continue,
                }
            };
            judged += 1;
            if got != Some(truth) {
                return CheckOutcome::fail(
                    format!("shade of f{} at {p:?}", f.0),
                    format!("{got:?}"),
                    format!("{truth:?}"),
                );
            }
        }
    }
    CheckOutcome::Pass {
        judged,
        fallbacks: exact_total(&k),
    }
}

/// The lines of the nodes and arcs of `g` whose generator ids are not in `other`.
fn lines_not_in(g: &Graph, other: &Graph) -> Vec<crate::lines::Line> {
    let (nodes, arcs) = (node_ids(other), arc_ids(other));
    let new_nodes = (0..g.nodes.len())
        .filter(|&i| !nodes.contains(&node_id(g, i)))
        .map(|i| g.nodes[i].line);
    let new_arcs = (0..g.arcs.len())
        .filter(|&i| !arcs.contains(&arc_id(g, i)))
        .map(|i| g.arcs[i].midline);
    new_nodes.chain(new_arcs).collect()
}

/// Whether some vertex or edge of the scene lies within η·ε of ε from the line: there
/// the ε-tests may answer either way (the η contract), and so may the graph.
fn eta_ambiguous(scene: &Scene, line: crate::lines::Line, eps: f64) -> bool {
    let polys: Vec<Vec<[f64; 3]>> = scene
        .face_ids()
        .map(|f| scene.face_points(f).map(|p| p.to_array()).collect())
        .collect();
    ambiguous(&polys, oracle_line(line), eps)
}

/// Whether every difference between the graph of the scene and that of its image is
/// admissible: each node or arc found on one side only has a line within η·ε of ε
/// from some element of its scene.
fn admissible_difference(scene: (&Scene, &Graph), image: (&Scene, &Graph), eps: (f64, f64)) -> bool {
    lines_not_in(scene.1, image.1)
        .into_iter()
        .all(|l| eta_ambiguous(scene.0, l, eps.0))
        && lines_not_in(image.1, scene.1)
            .into_iter()
            .all(|l| eta_ambiguous(image.0, l, eps.1))
}

/// Exact symmetries of the scene and the light give graphs isomorphic by generator
/// ids, except where a line of the difference is within η·ε of ε from an element
/// (counted as admissible, not judged).
fn symmetries(case: &CampaignCase, scene: &Scene) -> CheckOutcome {
    let k = FilteredKernel::new();
    let base = graph_at(&k, scene, case.light, case.eps);
    let (mut judged, mut exact_maps) = (0, 0);
    for sym in metamorphic_symmetries() {
        let (Some(s), Some(l)) = (map_scene_exact(&sym, scene), map_light_exact(&sym, case.light)) else {
            continue;
        };
        exact_maps += 1;
        let eps = sym.scale_eps(case.eps);
        let g = graph_at(&k, &s, l, eps);
        if same_graph_ids(&base, &g) {
            judged += 1;
        } else if !admissible_difference((scene, &base), (&s, &g), (case.eps, eps)) {
            let count = |g: &Graph| format!("{} nodes, {} arcs", g.nodes.len(), g.arcs.len());
            let only: Vec<_> = node_ids(&g)
                .into_iter()
                .filter(|n| !node_ids(&base).contains(n))
                .take(2)
                .collect();
            return CheckOutcome::fail(
                format!("under {sym:?}"),
                format!("{}; new nodes {only:?}", count(&g)),
                format!("isomorphic to the original: {}", count(&base)),
            );
        }
    }
    if exact_maps == 0 {
        return CheckOutcome::Skipped("no symmetry is exact on this scene".into());
    }
    CheckOutcome::Pass {
        judged,
        fallbacks: exact_total(&k),
    }
}

fn merging(case: &CampaignCase, scene: &Scene) -> CheckOutcome {
    let k = FilteredKernel::new();
    let cap = MERGE_MAX_REL * scene.diagonal();
    let mut judged = 0;
    for f in MERGE_FACTORS {
        let eps = case.eps * f;
        if eps > cap {
            break;
        }
        let g = graph_at(&k, scene, case.light, eps);
        match invariants(scene, &g, format!("graph invariants at {f} ε")) {
            Ok(_) => judged += 1,
            Err(fail) => return fail,
        }
    }
    if judged == 0 {
        return CheckOutcome::Skipped(format!("{} ε > {MERGE_MAX_REL:e} of the diagonal", MERGE_FACTORS[0]));
    }
    CheckOutcome::Pass {
        judged,
        fallbacks: exact_total(&k),
    }
}
