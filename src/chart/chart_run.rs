//! Running every method of the speed–accuracy chart on every query of every input
//! (issue 6, item 4): the answers, their comparison with the exact oracle, and the
//! time each method takes.

use std::time::Instant;

use glam::DVec3;

use super::chart_inputs::{ChartInput, ChartScene, InputKind, Query, QueryKind};
use crate::casting::{CastMode, GridHits, HitSource, cast_esl};
use crate::kernel::{FilteredKernel, Kernel, PlainKernel};
use crate::lines::Line;
use crate::scene::FaceId;
use crate::scene::Scene;
use crate::shadows::{SHADE_END_MARGIN_EPS, part_of};
use crate::stability::StabilityMethod;
use crate::stability::{UntilTarget, face_spheres, mesh_of_faces};
use epsvis_oracle as oracle;

/// The values of ε of the two ε engines and of the oracle, as fractions of the
/// scene's bounding-box diagonal.
pub const CHART_EPS_FRACTIONS: [f64; 6] = [1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2];

/// How far beyond ε from a query's line a face's bounding sphere may pass for the
/// face to stay in the oracle's mesh, in units of ε: every face the line ε-hits is
/// kept, with a margin for the rounding of the spheres.
const ORACLE_MARGIN_EPS: f64 = 2.0;

/// The part of the oracle's margin that does not scale with ε, in scene diagonals (it
/// keeps the faces the line passes within rounding of at ε = 0).
const ORACLE_MARGIN_DIAGONALS: f64 = 1e-9;

/// A method's answer to one query.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Answer {
    /// Light gets through to the target.
    Passes,
    /// Something blocks the ray before the target.
    Blocked,
    /// No answer (the oracle rejected the input).
    Undecided,
}

impl Answer {
    /// How `self` compares with the reference's answer `truth`: `None` when either
    /// is undecided.
    fn against(self, truth: Answer) -> Option<Mismatch> {
        match (self, truth) {
            (Answer::Undecided, _) | (_, Answer::Undecided) => None,
            (Answer::Passes, Answer::Blocked) => Some(Mismatch::Leak),
            (Answer::Blocked, Answer::Passes) => Some(Mismatch::FalseBlock),
            _ => Some(Mismatch::Agrees),
        }
    }
}

/// A decided answer compared with the reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mismatch {
    Agrees,
    /// The method lets light through where the reference blocks it.
    Leak,
    /// The method blocks where the reference lets light through.
    FalseBlock,
}

/// Leaks, false blocks and undecided answers of a set of queries.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Queries in the set.
    pub queries: usize,
    /// The method lets light through where the reference blocks it.
    pub leaks: usize,
    /// The method blocks where the reference lets light through.
    pub false_blocks: usize,
    /// Queries without an answer from one side (not judged).
    pub undecided: usize,
}

impl Tally {
    /// Leaks and false blocks.
    #[must_use]
    pub fn mismatches(&self) -> usize {
        self.leaks + self.false_blocks
    }

    /// The mismatches over the judged queries (`None` if none is judged).
    #[must_use]
    pub fn rate(&self) -> Option<f64> {
        let judged = self.queries - self.undecided;
        (judged > 0).then(|| self.mismatches() as f64 / judged as f64)
    }

    fn add(&mut self, other: &Tally) {
        self.queries += other.queries;
        self.leaks += other.leaks;
        self.false_blocks += other.false_blocks;
        self.undecided += other.undecided;
    }

    /// The tally of `answers` against `truth` over the queries `pick` keeps.
    fn of(answers: &[Answer], truth: &[Answer], queries: &[Query], pick: impl Fn(&Query) -> bool) -> Tally {
        let mut t = Tally::default();
        for ((a, r), q) in answers.iter().zip(truth).zip(queries) {
            if !pick(q) {
                continue;
            }
            t.queries += 1;
            match a.against(*r) {
                None => t.undecided += 1,
                Some(Mismatch::Leak) => t.leaks += 1,
                Some(Mismatch::FalseBlock) => t.false_blocks += 1,
                Some(Mismatch::Agrees) => {}
            }
        }
        t
    }
}

/// One row of the chart: a method at one ε on one input (or on all the inputs of a
/// kind, pooled).
#[derive(Clone, Debug, PartialEq)]
pub struct ChartRow {
    /// The input's name (`generated` or `real` for the pooled rows).
    pub input: String,
    /// Generated or real.
    pub kind: InputKind,
    /// The method.
    pub method: StabilityMethod,
    /// ε as a fraction of each scene's diagonal (0 for naive and for the exact ε = 0
    /// reference).
    pub eps_fraction: f64,
    /// Scenes of the input.
    pub scenes: usize,
    /// The ray queries against the oracle's exact ε-casting at the same ε (at ε = 0
    /// for naive); `None` for the oracle itself.
    pub disagreement: Option<Tally>,
    /// The ground-truth samples against the oracle at ε = 0.
    pub ground_truth: Tally,
    /// The part of [`ChartRow::ground_truth`] on the landing samples (points on a
    /// vertex's shadow line, [`QueryKind::Landing`]).
    pub ground_truth_landing: Tally,
    /// Queries timed (ray queries and samples).
    pub timed_queries: usize,
    /// The time of the timed queries, summed over the scenes (the fastest repetition
    /// of each batch), in nanoseconds.
    pub query_nanos: u128,
    /// The time of the setup (the grid), summed over the scenes, in nanoseconds.
    pub setup_nanos: u128,
}

impl ChartRow {
    /// Time per query, in nanoseconds.
    #[must_use]
    pub fn time_per_query_ns(&self) -> f64 {
        self.query_nanos as f64 / self.timed_queries.max(1) as f64
    }

    /// Time per scene (setup and every query), in microseconds.
    #[must_use]
    pub fn time_per_scene_us(&self) -> f64 {
        (self.query_nanos + self.setup_nanos) as f64 / 1e3 / self.scenes.max(1) as f64
    }

    fn absorb(&mut self, other: &ChartRow) {
        self.scenes += other.scenes;
        if let (Some(a), Some(b)) = (self.disagreement.as_mut(), other.disagreement.as_ref()) {
            a.add(b);
        }
        self.ground_truth.add(&other.ground_truth);
        self.ground_truth_landing.add(&other.ground_truth_landing);
        self.timed_queries += other.timed_queries;
        self.query_nanos += other.query_nanos;
        self.setup_nanos += other.setup_nanos;
    }
}

/// Whether the first blocker, at line parameter `t` (`None`: no blocker), blocks
/// query `q` at ε, given whether it is part of the sample's own face: a ray query is
/// blocked when the blocker's contact is at or before its target; a ground-truth
/// sample when the blocker is not part of its face and lies farther than
/// [`SHADE_END_MARGIN_EPS`]·ε before the point (strictly before it at ε = 0), the
/// rule of [`point_shade`](crate::point_shade).
fn engine_blocks(q: &Query, t: f64, own: bool, eps: f64) -> bool {
    if q.own_face.is_none() {
        return t <= q.t_end;
    }
    !own && (1.0 - t) * q.line.dir().length() > SHADE_END_MARGIN_EPS * eps
}

/// An engine method's answer to `q`.
pub(super) fn engine_answer<K: Kernel + ?Sized, H: HitSource>(
    k: &K,
    scene: &Scene,
    hits: &H,
    q: &Query,
    eps: f64,
    mode: CastMode,
) -> Answer {
    let until = UntilTarget { hits, t_end: q.t_end };
    let cast = cast_esl(k, scene, &until, q.line, &[], eps, mode);
    match cast.blocker {
        Some(b) if engine_blocks(q, b.t, q.own_face.is_some_and(|f| part_of(scene, b.element, f)), eps) => {
            Answer::Blocked
        }
        _ => Answer::Passes,
    }
}

/// The fastest of `repeats` runs of `f`, in nanoseconds, and the last result.
fn fastest<T>(repeats: usize, mut f: impl FnMut() -> T) -> (u128, T) {
    let mut best = u128::MAX;
    let mut out = None;
    for _ in 0..repeats.max(1) {
        let start = Instant::now();
        let r = f();
        best = best.min(start.elapsed().as_nanos());
        out = Some(r);
    }
    (best, out.unwrap_or_else(f))
}

/// Answers and times of one method on one scene.
struct Measured {
    answers: Vec<Answer>,
    query_nanos: u128,
    setup_nanos: u128,
}

/// An engine method (naive, eps-plain, eps-filtered) on every query of `s` at `eps`:
/// the grid built and the batch cast `repeats` times each, the fastest kept.
fn run_engine<K: Kernel + ?Sized>(k: &K, s: &ChartScene, eps: f64, mode: CastMode, repeats: usize) -> Measured {
    let (setup_nanos, _) = fastest(repeats, || GridHits::new(&s.scene, k, eps));
    let hits = GridHits::new(&s.scene, k, eps);
    let (query_nanos, answers) = fastest(repeats, || {
        s.queries
            .iter()
            .map(|q| engine_answer(k, &s.scene, &hits, q, eps, mode))
            .collect::<Vec<_>>()
    });
    Measured {
        answers,
        query_nanos,
        setup_nanos,
    }
}

/// The exact contact `c` compared with the query's end: whether a blocker whose
/// contact is `c` blocks `q` at ε (the rule of [`engine_blocks`], decided exactly).
fn oracle_blocks(q: &Query, c: &oracle::Rational, own: bool, eps: f64) -> bool {
    let Some(t_end) = oracle::Rational::from_f64(q.t_end) else {
        return false;
    };
    if q.own_face.is_none() {
        return *c <= t_end;
    }
    let gap = oracle::Rational::from(&t_end - c);
    if own || !gap.is_positive() {
        return false;
    }
    let r = q.line.through - q.line.origin;
    let comps = [r.x, r.y, r.z].map(|x| oracle::Rational::from_f64(x).unwrap_or_default());
    let rr: oracle::Rational = comps.iter().map(|x| oracle::Rational::from(x * x)).sum();
    let m = oracle::Rational::from_f64(SHADE_END_MARGIN_EPS * eps).unwrap_or_default();
    oracle::Rational::from(&gap * &gap) * rr > oracle::Rational::from(&m * &m)
}

/// Whether the oracle's element `e` of the local mesh is part of local face `own`.
fn oracle_part_of(mesh: &oracle::Mesh, e: oracle::Elem, own: Option<usize>) -> bool {
    let Some(face) = own.and_then(|i| mesh.faces.get(i)) else {
        return false;
    };
    match e {
        oracle::Elem::Face(g) => own == Some(g as usize),
        oracle::Elem::Vertex(v) => face.contains(&v),
        oracle::Elem::Edge(a, b) => face.contains(&a) && face.contains(&b),
    }
}

/// The faces of the oracle's mesh for a cast along `line` (the mesh's face `i` is
/// `kept[i]`): every face whose bounding sphere comes within `margin` of the whole
/// line, and every face sharing a vertex with one of them.
///
/// A segment's neighbourhood is not enough (§4.3, definition 13): the multiface of a
/// face met before the target grows through every face the *line* ε-hits, past the
/// target too, and whether it blocks depends on its whole boundary; the class of
/// each of its edges (definition 10) depends on every face around the edge. The
/// faces ε-hit by the line and their neighbours hold all of these, so the oracle's
/// answer is that of the whole scene.
pub(crate) fn mesh_near_line(
    scene: &Scene,
    spheres: &[(DVec3, f64)],
    line: Line,
    margin: f64,
) -> (oracle::Mesh, Vec<FaceId>) {
    let (o, r) = (line.origin, line.dir());
    let rr = r.length_squared().max(f64::MIN_POSITIVE);
    let near = scene.face_ids().zip(spheres).filter(|(_, (c, radius))| {
        let w = *c - o;
        (w - r * (w.dot(r) / rr)).length() <= radius + margin
    });
    let mut kept: Vec<FaceId> = near
        .flat_map(|(f, _)| scene.face(f).iter().flat_map(|v| scene.vertex_faces(*v)))
        .copied()
        .collect();
    kept.sort_unstable();
    kept.dedup();
    (mesh_of_faces(scene, &kept), kept)
}

/// The oracle's exact ε-casting of `q`, on the faces near its line
/// ([`mesh_near_line`]).
pub(super) fn oracle_answer(scene: &Scene, spheres: &[(DVec3, f64)], q: &Query, eps: f64) -> Answer {
    let margin = ORACLE_MARGIN_EPS * eps + ORACLE_MARGIN_DIAGONALS * scene.diagonal();
    let (mesh, kept) = mesh_near_line(scene, spheres, q.line, margin);
    let own = q.own_face.and_then(|f| kept.iter().position(|k| *k == f));
    let line = oracle::Line::new(q.line.origin.to_array(), q.line.through.to_array());
    match oracle::cast(&mesh, line, &[], eps) {
        Err(_) => Answer::Undecided,
        Ok(cast) => match cast.blocker {
            Some(b) if oracle_blocks(q, &b.contact, oracle_part_of(&mesh, b.element, own), eps) => Answer::Blocked,
            _ => Answer::Passes,
        },
    }
}

/// The oracle on every query of `s` at `eps`, timed once (it is the reference, not a
/// contender; its time includes choosing the faces near each query).
fn run_oracle(s: &ChartScene, spheres: &[(DVec3, f64)], eps: f64) -> Measured {
    let start = Instant::now();
    let answers = s
        .queries
        .iter()
        .map(|q| oracle_answer(&s.scene, spheres, q, eps))
        .collect();
    Measured {
        answers,
        query_nanos: start.elapsed().as_nanos(),
        setup_nanos: 0,
    }
}

/// One measured (method, ε) of one scene, before the rows are summed.
struct Cell {
    method: StabilityMethod,
    eps_fraction: f64,
    measured: Measured,
    /// The index in `references` of the oracle's answers at the same ε (`None` for
    /// the oracle itself).
    reference: Option<usize>,
}

/// Every method on one scene: the cells, and the oracle's answers at ε = 0 followed
/// by those at each of [`CHART_EPS_FRACTIONS`].
fn run_scene(s: &ChartScene, repeats: usize) -> Vec<Cell> {
    let spheres = face_spheres(&s.scene);
    let d = s.scene.diagonal();
    let filtered = FilteredKernel::new();
    let mut cells = vec![Cell {
        method: StabilityMethod::Exact,
        eps_fraction: 0.0,
        measured: run_oracle(s, &spheres, 0.0),
        reference: None,
    }];
    cells.push(Cell {
        method: StabilityMethod::Naive,
        eps_fraction: 0.0,
        measured: run_engine(&PlainKernel, s, 0.0, CastMode::Naive, repeats),
        reference: Some(0),
    });
    for &f in &CHART_EPS_FRACTIONS {
        let eps = f * d;
        let at = cells.len();
        cells.push(Cell {
            method: StabilityMethod::Exact,
            eps_fraction: f,
            measured: run_oracle(s, &spheres, eps),
            reference: None,
        });
        for (method, kernel) in [
            (StabilityMethod::EpsPlain, &PlainKernel as &dyn Kernel),
            (StabilityMethod::EpsFiltered, &filtered),
        ] {
            cells.push(Cell {
                method,
                eps_fraction: f,
                measured: run_engine(kernel, s, eps, CastMode::Epsilon, repeats),
                reference: Some(at),
            });
        }
    }
    cells
}

/// The rows of one input: its cells summed over its scenes, in a fixed order.
fn input_rows(input: &ChartInput, repeats: usize, scene_done: &dyn Fn()) -> Vec<ChartRow> {
    let mut rows: Vec<ChartRow> = Vec::new();
    for s in &input.scenes {
        let cells = run_scene(s, repeats);
        let truth = &cells[0].measured.answers;
        for (k, cell) in cells.iter().enumerate() {
            let rays = |q: &Query| !q.kind.is_ground_truth();
            let samples = |q: &Query| q.kind.is_ground_truth();
            let landing = |q: &Query| q.kind == QueryKind::Landing;
            let a = &cell.measured.answers;
            let row = ChartRow {
                input: input.name.clone(),
                kind: input.kind,
                method: cell.method,
                eps_fraction: cell.eps_fraction,
                scenes: 1,
                disagreement: cell
                    .reference
                    .map(|r| Tally::of(a, &cells[r].measured.answers, &s.queries, rays)),
                ground_truth: Tally::of(a, truth, &s.queries, samples),
                ground_truth_landing: Tally::of(a, truth, &s.queries, landing),
                timed_queries: s.queries.len(),
                query_nanos: cell.measured.query_nanos,
                setup_nanos: cell.measured.setup_nanos,
            };
            match rows.get_mut(k) {
                Some(r) => r.absorb(&row),
                None => rows.push(row),
            }
        }
        scene_done();
    }
    rows
}

/// Every method on every input, single-threaded (the times are those of one core):
/// the rows of each input, then the pooled rows of each kind (`generated`, `real`).
/// `scene_done` is called after each scene with the input's name (for a progress
/// bar).
#[must_use]
pub fn chart_rows(inputs: &[ChartInput], repeats: usize, scene_done: &dyn Fn(&str)) -> Vec<ChartRow> {
    let mut rows: Vec<ChartRow> = inputs
        .iter()
        .flat_map(|input| input_rows(input, repeats, &|| scene_done(&input.name)))
        .collect();
    for kind in [InputKind::Generated, InputKind::Real] {
        rows.extend(pooled(&rows, kind));
    }
    rows
}

/// The rows of every input of `kind` summed per (method, ε), named after the kind.
#[must_use]
pub fn pooled(rows: &[ChartRow], kind: InputKind) -> Vec<ChartRow> {
    let mut out: Vec<ChartRow> = Vec::new();
    for r in rows.iter().filter(|r| r.kind == kind && r.input != kind.name()) {
        match out
            .iter_mut()
            .find(|o| o.method == r.method && o.eps_fraction == r.eps_fraction)
        {
            Some(o) => o.absorb(r),
            None => out.push(ChartRow {
                input: kind.name().to_owned(),
                ..r.clone()
            }),
        }
    }
    out
}
