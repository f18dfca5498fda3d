//! The outcome of casting every perturbed ray of a configuration (issue 6, item 5):
//! one panel per method, each pixel `passes`, `blocked` or `generator` (§5.1), and the
//! disagreements of each method with the exact oracle.

use std::ops::ControlFlow;

use rayon::prelude::*;

use super::stability_configs::{PerturbationUnit, STABILITY_SIZES, StabilityConfig};
use crate::casting::{BruteHits, CastMode, Hit, HitSource, cast_esl};
use crate::kernel::{FilteredKernel, Kernel, PlainKernel};
use crate::lines::Line;

/// A way of casting a ray (the panels of a map, left to right).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum StabilityMethod {
    /// Naive f64: ε = 0, plain f64 signs, no multiface, no BlockerFan
    /// ([`CastMode::Naive`]).
    Naive,
    /// The ε method (§5.1) with plain f64 signs.
    EpsPlain,
    /// The ε method with the filtered exact signs: the production engine.
    EpsFiltered,
    /// The oracle's exact ε-casting (rational arithmetic): the reference.
    #[cfg(feature = "harness")]
    Exact,
}

impl StabilityMethod {
    /// Every method built in, in panel order.
    pub const ALL: &'static [StabilityMethod] = &[
        StabilityMethod::Naive,
        StabilityMethod::EpsPlain,
        StabilityMethod::EpsFiltered,
        #[cfg(feature = "harness")]
        StabilityMethod::Exact,
    ];

    /// The name in pictures and tables: `naive`, `eps-plain`, `eps-filtered`, `exact`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            StabilityMethod::Naive => "naive",
            StabilityMethod::EpsPlain => "eps-plain",
            StabilityMethod::EpsFiltered => "eps-filtered",
            #[cfg(feature = "harness")]
            StabilityMethod::Exact => "exact",
        }
    }

    /// Whether this is the reference the other panels are judged against.
    #[must_use]
    pub fn is_reference(self) -> bool {
        match self {
            #[cfg(feature = "harness")]
            StabilityMethod::Exact => true,
            _ => false,
        }
    }
}

/// What happens to one ray before its target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum RayOutcome {
    /// Nothing blocks it and it meets no generator: light gets through.
    Passes,
    /// A blocker (by itself or a closed BlockerFan, §5.1) stops it before the target.
    Blocked,
    /// It passes, but grazes a vertex or an edge that generates (§5.1): light gets
    /// through along a shadow boundary.
    Generator,
    /// The method gave no answer (the oracle rejected the input).
    Undecided,
}

impl RayOutcome {
    /// Whether light gets through (`passes` or `generator`).
    #[must_use]
    pub fn lets_through(self) -> bool {
        matches!(self, RayOutcome::Passes | RayOutcome::Generator)
    }

    /// How this outcome compares with the reference's.
    #[must_use]
    pub fn against(self, reference: RayOutcome) -> Verdict {
        if self == RayOutcome::Undecided || reference == RayOutcome::Undecided {
            Verdict::Agrees
        } else if self.lets_through() && reference == RayOutcome::Blocked {
            Verdict::Leak
        } else if self == RayOutcome::Blocked && reference.lets_through() {
            Verdict::FalseBlock
        } else {
            Verdict::Agrees
        }
    }
}

/// A method's answer on one ray compared with the exact oracle's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Both let light through, or both block (or one of them is undecided).
    Agrees,
    /// The method lets light through where the oracle blocks it: a leak.
    Leak,
    /// The method blocks where the oracle lets light through.
    FalseBlock,
}

/// The counts of one panel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PanelCounts {
    /// Rays that pass.
    pub passes: usize,
    /// Rays blocked before the target.
    pub blocked: usize,
    /// Rays that pass through a generator.
    pub generator: usize,
    /// Rays without an answer.
    pub undecided: usize,
    /// Leaks: the method lets through a ray the oracle blocks.
    pub leaks: usize,
    /// False blocks: the method blocks a ray the oracle lets through.
    pub false_blocks: usize,
}

impl PanelCounts {
    /// Leaks and false blocks together: the disagreements with the oracle.
    #[must_use]
    pub fn disagreements(&self) -> usize {
        self.leaks + self.false_blocks
    }
}

/// One panel: a method's outcome on every ray of the grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// The method.
    pub method: StabilityMethod,
    /// The outcomes, row by row from the top (see [`StabilityConfig::offsets`]).
    pub outcomes: Vec<RayOutcome>,
    /// The verdicts against the reference, in the same order; all
    /// [`Verdict::Agrees`] when there is no reference.
    pub verdicts: Vec<Verdict>,
    /// The counts.
    pub counts: PanelCounts,
}

/// The stability map of one configuration in one unit: a panel per method.
#[derive(Clone, Debug)]
pub struct StabilityMap {
    /// The configuration's name.
    pub config: &'static str,
    /// Its title.
    pub title: &'static str,
    /// The perturbation unit.
    pub unit: PerturbationUnit,
    /// The side of the grid.
    pub size: usize,
    /// The names of the two perturbation axes.
    pub axes: [&'static str; 2],
    /// ε of the configuration.
    pub eps: f64,
    /// The panels, in [`StabilityMethod::ALL`] order.
    pub panels: Vec<Panel>,
    /// Whether an exact panel judged the others.
    pub judged: bool,
}

/// A hit source that ends the walk at the ray's target: elements met past the line
/// parameter `t_end` are not visited.
pub(crate) struct UntilTarget<'a, H: HitSource + ?Sized> {
    /// The hit source walked.
    pub(crate) hits: &'a H,
    /// The line parameter of the target.
    pub(crate) t_end: f64,
}

impl<H: HitSource + ?Sized> HitSource for UntilTarget<'_, H> {
    fn for_each_hit(&self, line: Line, eps: f64, visit: &mut dyn FnMut(Hit) -> ControlFlow<()>) {
        let t_end = self.t_end;
        self.hits.for_each_hit(line, eps, &mut |h| {
            if h.lo > t_end { ControlFlow::Break(()) } else { visit(h) }
        });
    }
}

/// The outcome of a blocker at parameter `blocker` (if any) and of the generators met.
fn outcome(blocker: Option<f64>, met_generator: bool, t_end: f64) -> RayOutcome {
    if blocker.is_some_and(|t| t <= t_end) {
        RayOutcome::Blocked
    } else if met_generator {
        RayOutcome::Generator
    } else {
        RayOutcome::Passes
    }
}

/// Casts `line` with the engine: brute force over the scene, up to the target.
fn engine_outcome<K: Kernel>(k: &K, cfg: &StabilityConfig, line: Line, eps: f64, mode: CastMode) -> RayOutcome {
    let brute = BruteHits {
        scene: &cfg.scene,
        kernel: k,
    };
    let hits = UntilTarget {
        hits: &brute,
        t_end: cfg.t_end,
    };
    let cast = cast_esl(k, &cfg.scene, &hits, line, &[], eps, mode);
    outcome(cast.blocker.map(|b| b.t), !cast.generators.is_empty(), cfg.t_end)
}

#[cfg(feature = "harness")]
pub(crate) mod exact {
    //! The oracle's exact ε-casting of the perturbed rays.

    use std::collections::BTreeMap;

    use glam::DVec3;

    use super::{RayOutcome, StabilityConfig, outcome};
    use crate::lines::Line;
    use crate::scene::{FaceId, Scene};
    use epsvis_oracle as oracle;

    /// How far beyond a face's bounding sphere the segment from the source to the
    /// target may pass for the face to stay in the exact panel's mesh: far more than ε
    /// plus the largest perturbation at the target (a few ε), far less than a face.
    const LOCAL_MARGIN: f64 = 1e-3;
    /// The reach in units of ε·max(1, t_end) that the margin never falls below, for
    /// configurations with a large ε: the fat ray's ε plus the ±2ε (times √2 on the
    /// diagonal) of the ε maps at the target, with room to spare.
    const LOCAL_EPS_REACH: f64 = 16.0;

    /// The distance from `p` to the segment `[a, b]`.
    fn segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
        let ab = b - a;
        let s = if ab.length_squared() > 0.0 {
            ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (a + s * ab - p).length()
    }

    /// The bounding sphere of every face: the mean of its vertices and the largest
    /// distance from it to a vertex.
    pub(crate) fn face_spheres(scene: &Scene) -> Vec<(DVec3, f64)> {
        scene
            .face_ids()
            .map(|f| {
                let pts: Vec<DVec3> = scene.face_points(f).collect();
                let centre = pts.iter().copied().sum::<DVec3>() / pts.len().max(1) as f64;
                let radius = pts.iter().map(|p| (*p - centre).length()).fold(0.0, f64::max);
                (centre, radius)
            })
            .collect()
    }

    /// The oracle's mesh of the faces whose bounding sphere (from [`face_spheres`])
    /// comes within `margin` of the segment `[a, b]`, with only the vertices they use,
    /// and the scene's id of each kept face (the mesh's face `i` is `kept[i]`).
    pub(crate) fn mesh_near_segment(
        scene: &Scene,
        spheres: &[(DVec3, f64)],
        a: DVec3,
        b: DVec3,
        margin: f64,
    ) -> (oracle::Mesh, Vec<FaceId>) {
        let kept: Vec<FaceId> = scene
            .face_ids()
            .zip(spheres)
            .filter(|(_, (centre, radius))| segment_distance(*centre, a, b) <= radius + margin)
            .map(|(f, _)| f)
            .collect();
        (mesh_of_faces(scene, &kept), kept)
    }

    /// The oracle's mesh of the faces `kept` of `scene` (the mesh's face `i` is
    /// `kept[i]`), with only the vertices they use.
    pub(crate) fn mesh_of_faces(scene: &Scene, kept: &[FaceId]) -> oracle::Mesh {
        let mut index: BTreeMap<u32, u32> = BTreeMap::new();
        let mut mesh = oracle::Mesh::default();
        for &f in kept {
            let cycle = scene
                .face(f)
                .iter()
                .map(|v| {
                    *index.entry(v.0).or_insert_with(|| {
                        mesh.vertices.push(scene.vertex(*v).to_array());
                        u32::try_from(mesh.vertices.len() - 1).unwrap_or(u32::MAX)
                    })
                })
                .collect();
            mesh.faces.push(cycle);
        }
        mesh
    }

    /// The oracle's mesh of the faces a perturbed ray can meet before its target:
    /// those whose bounding sphere (about the vertex mean) comes within
    /// [`LOCAL_MARGIN`] (or [`LOCAL_EPS_REACH`] ε) of the segment from the source to the target, with only the
    /// vertices they use. Every element within ε of a ray before its target belongs to
    /// a kept face, but not always every face of its multiface: a multiface grows
    /// along the line through faces met only past the target, and cut short it may
    /// stop blocking (the chart's oracle, `mesh_near_line` in `src/chart/`, keeps the
    /// faces near the whole line for that reason). Whether this neighbourhood changes
    /// any map is not checked.
    pub(super) fn local_mesh(cfg: &StabilityConfig) -> oracle::Mesh {
        let (a, b) = (cfg.origin, cfg.origin + cfg.t_end * (cfg.through - cfg.origin));
        let margin = LOCAL_MARGIN.max(LOCAL_EPS_REACH * cfg.eps * cfg.t_end.abs().max(1.0));
        mesh_near_segment(&cfg.scene, &face_spheres(&cfg.scene), a, b, margin).0
    }

    /// The element of the walk that a generator is.
    fn elem_of(g: oracle::Gen) -> oracle::Elem {
        match g {
            oracle::Gen::Vertex(v) => oracle::Elem::Vertex(v),
            oracle::Gen::Edge(a, b) => oracle::Elem::Edge(a, b),
        }
    }

    /// The exact outcome: blocked when the blocker's contact is before the target, a
    /// generator when one was walked before the target.
    pub(super) fn outcome_of(mesh: &oracle::Mesh, line: Line, eps: f64, t_end: f64) -> RayOutcome {
        let ol = oracle::Line::new(line.origin.to_array(), line.through.to_array());
        let Ok(cast) = oracle::cast(mesh, ol, &[], eps) else {
            return RayOutcome::Undecided;
        };
        let blocker = cast.blocker.as_ref().map(|b| b.contact.to_f64());
        let met = cast.generators.iter().any(|&g| {
            let e = elem_of(g);
            cast.walked.iter().any(|(w, lo)| *w == e && lo.to_f64() <= t_end)
        });
        outcome(blocker, met, t_end)
    }
}

/// What every method needs to cast one ray of a configuration.
struct Casters<'a> {
    cfg: &'a StabilityConfig,
    filtered: FilteredKernel,
    #[cfg(feature = "harness")]
    mesh: &'a epsvis_oracle::Mesh,
}

impl Casters<'_> {
    /// Every method's outcome on each ray of row `j` of a map of side `n`.
    fn row(&self, unit: PerturbationUnit, n: usize, j: usize) -> Vec<Vec<RayOutcome>> {
        (0..n)
            .map(|i| {
                let line = self.cfg.perturbed(unit, n, i, j);
                StabilityMethod::ALL.iter().map(|&m| self.cast(m, line)).collect()
            })
            .collect()
    }

    fn cast(&self, method: StabilityMethod, line: Line) -> RayOutcome {
        let cfg = self.cfg;
        match method {
            StabilityMethod::Naive => engine_outcome(&PlainKernel, cfg, line, 0.0, CastMode::Naive),
            StabilityMethod::EpsPlain => engine_outcome(&PlainKernel, cfg, line, cfg.eps, CastMode::Epsilon),
            StabilityMethod::EpsFiltered => engine_outcome(&self.filtered, cfg, line, cfg.eps, CastMode::Epsilon),
            #[cfg(feature = "harness")]
            StabilityMethod::Exact => exact::outcome_of(self.mesh, line, cfg.eps, cfg.t_end),
        }
    }
}

/// The stability map of `cfg` in `unit` over a `size`×`size` grid; `size` is clamped
/// to [`STABILITY_SIZES`]. Rows are cast in parallel; the result does not depend on
/// the number of threads.
#[must_use]
pub fn stability_map(cfg: &StabilityConfig, unit: PerturbationUnit, size: usize) -> StabilityMap {
    stability_map_with(cfg, unit, size, &|| {})
}

/// [`stability_map`], calling `row_done` once per row of the grid (for a progress
/// bar).
#[must_use]
pub fn stability_map_with(
    cfg: &StabilityConfig,
    unit: PerturbationUnit,
    size: usize,
    row_done: &(dyn Fn() + Sync),
) -> StabilityMap {
    let n = size.clamp(*STABILITY_SIZES.start(), *STABILITY_SIZES.end());
    let methods = StabilityMethod::ALL;
    #[cfg(feature = "harness")]
    let mesh = exact::local_mesh(cfg);
    let rows: Vec<Vec<Vec<RayOutcome>>> = (0..n)
        .into_par_iter()
        .map(|j| {
            let casters = Casters {
                cfg,
                filtered: FilteredKernel::new(),
                #[cfg(feature = "harness")]
                mesh: &mesh,
            };
            let row = casters.row(unit, n, j);
            row_done();
            row
        })
        .collect();
    let pixels: Vec<&Vec<RayOutcome>> = rows.iter().flatten().collect();
    let reference = methods.iter().position(|m| m.is_reference());
    let panels = methods
        .iter()
        .enumerate()
        .map(|(k, &method)| panel(method, pixels.iter().map(|p| p[k]).collect(), &pixels, reference))
        .collect();
    StabilityMap {
        config: cfg.name,
        title: cfg.title,
        unit,
        size: n,
        axes: cfg.axis_names(),
        eps: cfg.eps,
        panels,
        judged: reference.is_some(),
    }
}

/// A panel from its outcomes, judged against the reference column of `pixels`.
fn panel(
    method: StabilityMethod,
    outcomes: Vec<RayOutcome>,
    pixels: &[&Vec<RayOutcome>],
    reference: Option<usize>,
) -> Panel {
    let verdicts: Vec<Verdict> = match reference {
        Some(r) => outcomes.iter().zip(pixels).map(|(o, p)| o.against(p[r])).collect(),
        None => vec![Verdict::Agrees; outcomes.len()],
    };
    let mut counts = PanelCounts::default();
    for o in &outcomes {
        match o {
            RayOutcome::Passes => counts.passes += 1,
            RayOutcome::Blocked => counts.blocked += 1,
            RayOutcome::Generator => counts.generator += 1,
            RayOutcome::Undecided => counts.undecided += 1,
        }
    }
    counts.leaks = verdicts.iter().filter(|v| **v == Verdict::Leak).count();
    counts.false_blocks = verdicts.iter().filter(|v| **v == Verdict::FalseBlock).count();
    Panel {
        method,
        outcomes,
        verdicts,
        counts,
    }
}

impl StabilityMap {
    /// The panel of `method`, if the map has one.
    #[must_use]
    pub fn panel(&self, method: StabilityMethod) -> Option<&Panel> {
        self.panels.iter().find(|p| p.method == method)
    }

    /// The file name of the map's picture: `stability-<config>-<unit>.png`.
    #[must_use]
    pub fn file_name(&self) -> String {
        format!("stability-{}-{}.png", self.config, self.unit.name())
    }
}

/// The header of [`stability_csv`].
const CSV_HEADER: &str = "config,unit,size,method,passes,blocked,generator,undecided,leaks,false_blocks,disagreements";

/// The CSV behind the maps: one line per map and panel, with its counts. Without an
/// exact panel the disagreement columns are empty.
#[must_use]
pub fn stability_csv(maps: &[StabilityMap]) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for m in maps {
        for p in &m.panels {
            let c = &p.counts;
            let judged = |x: usize| if m.judged { x.to_string() } else { String::new() };
            out.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{}\n",
                m.config,
                m.unit.name(),
                m.size,
                p.method.name(),
                c.passes,
                c.blocked,
                c.generator,
                c.undecided,
                judged(c.leaks),
                judged(c.false_blocks),
                judged(c.disagreements()),
            ));
        }
    }
    out
}

/// The summary table of the maps, one aligned line per map and panel.
#[must_use]
pub fn stability_table(maps: &[StabilityMap]) -> String {
    let mut out = format!(
        "{:<11} {:<5} {:<13} {:>8} {:>8} {:>9} {:>9} {:>7} {:>12}\n",
        "config", "unit", "method", "passes", "blocked", "generator", "undecided", "leaks", "false blocks"
    );
    for m in maps {
        for p in &m.panels {
            let c = &p.counts;
            let judged = |x: usize| if m.judged { x.to_string() } else { "-".to_owned() };
            out.push_str(&format!(
                "{:<11} {:<5} {:<13} {:>8} {:>8} {:>9} {:>9} {:>7} {:>12}\n",
                m.config,
                m.unit.name(),
                p.method.name(),
                c.passes,
                c.blocked,
                c.generator,
                c.undecided,
                judged(c.leaks),
                judged(c.false_blocks),
            ));
        }
    }
    out
}
