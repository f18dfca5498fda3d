//! Definitions 15 and 17: the effect of every element met by a fat ray and
//! the casting walk of an ESL candidate (§5.1, "ESL Casting", fig. 5.1).

use rug::Rational;

pub use crate::cast_depth::Elem;

use crate::cast_depth::{Met, Pad, met_elements};
use crate::cast_fan::{Fan, Slice};
use crate::coverage::{DirSector, sectors_cover};
use crate::distance::{point_line_dist2_exact, segment_line_dist2_exact};
use crate::error::OracleError;
use crate::exact_number::{P3, Sign, V3, sub};
use crate::face_hit::{FaceHit, face_hit_exact};
use crate::line::Line;
use crate::mesh::{Mesh, cycle_edges, use_follower};
use crate::multiface::Query;
use crate::silhouette::{EdgeClass, ExactViewer, classify, face_side};

/// A generator of an ESL: a vertex, or an edge by its endpoints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Gen {
    /// A mesh vertex.
    Vertex(u32),
    /// A mesh edge, by its endpoints, smaller id first.
    Edge(u32, u32),
}

/// The element that ends a cast (definition 17).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExactBlocker {
    /// The blocking element: the one that blocks by itself (definition 15)
    /// or the one whose slice closed the fan (definition 16).
    pub element: Elem,
    /// The fan's closing set, sorted; `[element]` for a blocker by itself.
    pub closing: Vec<Elem>,
    /// The contact parameter `λc` of `element`: the receiver point is
    /// `o + λc r`.
    pub contact: Rational,
}

/// The result of casting a candidate (definition 17).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExactCast {
    /// Every native generator was met (an edge also through an endpoint).
    pub valid: bool,
    /// The generators met before the blocker, in walk order.
    pub generators: Vec<Gen>,
    /// The first blocker, `None` if the walk ends without one.
    pub blocker: Option<ExactBlocker>,
    /// Every element walked, blocker included, with its `λlo`.
    pub walked: Vec<(Elem, Rational)>,
}

/// Definition 17: casts the half-line from `line.origin` through
/// `line.through` at ε on `mesh`, brute force, and validates the candidate
/// whose native generators are `natives`.
///
/// Elements are walked in the order of definition 14 until the first
/// blocker, by itself (definition 15) or by the BlockerFan (definition 16).
/// The generator that closes the fan is the blocker, not a generator met.
pub fn cast(mesh: &Mesh, line: Line, natives: &[Gen], eps: f64) -> Result<ExactCast, OracleError> {
    cast_with(mesh, line, natives, eps, false)
}

/// Definition 17 with the joined-silhouette rule of definition 15, as the sharp
/// skeleton casts its candidates and its sub-swaths' midlines: a silhouette edge
/// (not `Block`), not native, that a multiface joins to a native generator is met
/// as a generator without a slice, so it neither blocks nor closes the fan. At this
/// ε the two are one silhouette, as for a joined `Block` edge.
pub fn cast_joined(mesh: &Mesh, line: Line, natives: &[Gen], eps: f64) -> Result<ExactCast, OracleError> {
    cast_with(mesh, line, natives, eps, true)
}

fn cast_with(mesh: &Mesh, line: Line, natives: &[Gen], eps: f64, join: bool) -> Result<ExactCast, OracleError> {
    let mut query = Query::new(mesh, line, eps)?;
    query.join_silhouettes = join;
    for g in natives {
        match *g {
            Gen::Vertex(v) => {
                query.em.check_vertex(v)?;
                query.native_vertices.push(v);
            }
            Gen::Edge(a, b) => {
                query.em.check_vertex(a)?;
                query.em.check_vertex(b)?;
                query.native_edges.push((a.min(b), a.max(b)));
                query.native_ends.extend([a, b]);
            }
        }
    }
    let walk = walk(&mut query);
    let valid = natives.iter().all(|g| was_met(*g, &walk.generators));
    Ok(ExactCast {
        valid,
        generators: walk.generators,
        blocker: walk.blocker,
        walked: walk.walked,
    })
}

/// The exact lit test of a point: whether the segment from `from` to `to`
/// is blocked by the mesh strictly before `to`, i.e. whether the cast of
/// the line `(from, to)` has a blocker with contact `λc < 1 − π`, farther
/// than ε before the end.
pub fn segment_blocked(mesh: &Mesh, from: P3, to: P3, eps: f64) -> Result<bool, OracleError> {
    segment_blocked_skipping(mesh, from, to, eps, &[])
}

/// [`segment_blocked`] with the faces `skip` (any order) left out of the walk: the faces
/// supporting a point light at `from` ([`light_support_faces`](crate::light_support_faces)).
pub fn segment_blocked_skipping(mesh: &Mesh, from: P3, to: P3, eps: f64, skip: &[u32]) -> Result<bool, OracleError> {
    let mut query = Query::new(mesh, Line::new(from, to), eps)?;
    query.skip_faces = skip.to_vec();
    query.skip_faces.sort_unstable();
    query.skip_faces.dedup();
    let pad = Pad::new(&query.line, &query.eps2);
    let walk = walk(&mut query);
    Ok(walk.blocker.is_some_and(|b| pad.before_end(&b.contact)))
}

/// Whether a native generator was met: a vertex among the generators, an
/// edge itself or through one of its endpoints.
fn was_met(native: Gen, met: &[Gen]) -> bool {
    match native {
        Gen::Vertex(v) => met.contains(&Gen::Vertex(v)),
        Gen::Edge(a, b) => {
            let (a, b) = (a.min(b), a.max(b));
            [Gen::Edge(a, b), Gen::Vertex(a), Gen::Vertex(b)]
                .iter()
                .any(|g| met.contains(g))
        }
    }
}

/// What a walked element does (definition 15).
enum Effect {
    /// No effect.
    Nothing,
    /// It blocks the ray by itself.
    Blocks,
    /// A generator with its sectors.
    Generates(Gen, Vec<DirSector>),
    /// A special face whose multiface does not block: its virtual sectors.
    Contributes(Vec<DirSector>),
    /// A generator adding no slice: a silhouette edge joined to a native generator
    /// ([`cast_joined`]).
    Joined(Gen),
}

/// The walk of definition 17.
struct Walk {
    generators: Vec<Gen>,
    blocker: Option<ExactBlocker>,
    walked: Vec<(Elem, Rational)>,
}

fn walk(query: &mut Query<'_>) -> Walk {
    let met = met_elements(&query.em, &query.line, &query.eps2, &query.skip_faces);
    let mut fan = Fan::new(Pad::new(&query.line, &query.eps2), query.line.r.clone());
    let mut out = Walk {
        generators: Vec::new(),
        blocker: None,
        walked: Vec::new(),
    };
    for m in met {
        out.walked.push((m.elem, m.depth.lo.clone()));
        let (generator, sectors) = match effect(query, &m) {
            Effect::Nothing => continue,
            Effect::Blocks => {
                out.blocker = Some(blocker(&m, vec![m.elem]));
                break;
            }
            Effect::Generates(g, s) => (Some(g), s),
            Effect::Contributes(s) => (None, s),
            Effect::Joined(g) => {
                out.generators.push(g);
                continue;
            }
        };
        if let Some(closing) = add_slice(&mut fan, &m, sectors) {
            out.blocker = Some(blocker(&m, closing));
            break;
        }
        out.generators.extend(generator);
    }
    out
}

fn blocker(m: &Met, closing: Vec<Elem>) -> ExactBlocker {
    ExactBlocker {
        element: m.elem,
        closing,
        contact: m.depth.c.clone(),
    }
}

/// Definition 16: every generator and every non-blocking special face adds a slice,
/// possibly without sectors (its depth interval still bridges the slices it overlaps).
fn add_slice(fan: &mut Fan, m: &Met, sectors: Vec<DirSector>) -> Option<Vec<Elem>> {
    fan.add(Slice {
        lo: m.depth.lo.clone(),
        hi: m.depth.hi.clone(),
        sectors,
        members: vec![m.elem],
    })
}

/// Definition 15 for one element.
fn effect(query: &mut Query<'_>, m: &Met) -> Effect {
    match (m.elem, m.hit) {
        (Elem::Vertex(v), _) => vertex_effect(query, v),
        (Elem::Edge(a, b), _) => edge_effect(query, a, b),
        (Elem::Face(_), Some(FaceHit::Full)) => Effect::Blocks,
        (Elem::Face(f), Some(FaceHit::Special)) => special_effect(query, f),
        (Elem::Face(_), _) => Effect::Nothing,
    }
}

/// A vertex: the sectors of definition 12's wedges around it.
fn vertex_effect(query: &Query<'_>, v: u32) -> Effect {
    let em = &query.em;
    let r = &query.line.r;
    let mut sectors = Vec::new();
    for (_, cycle) in em.faces().filter(|(_, c)| c.contains(&v)) {
        let pts = em.face_points(cycle);
        if let FaceHit::Vertex(i) = face_hit_exact(&pts, &query.line, &query.eps2) {
            let n = cycle.len();
            if cycle[i] == v {
                let (prev, next) = (pts[(i + n - 1) % n], pts[(i + 1) % n]);
                sectors.extend(DirSector::of_wedge(em.point(v), prev, next, r));
            }
        }
    }
    if sectors_cover(&sectors, r) {
        Effect::Blocks
    } else {
        Effect::Generates(Gen::Vertex(v), sectors)
    }
}

/// An edge: nothing with an ε-hit endpoint; else its class (definition 10)
/// decides — a `Block` edge blocks, unless it shares an endpoint with one of the
/// candidate's native edges or a multiface joins it to a native generator (then
/// nothing); with the joined-silhouette rule ([`cast_joined`]) a silhouette edge so
/// joined is a generator without sectors; any other generator gets one half-turn per
/// face of side σ ≠ 0.
fn edge_effect(query: &mut Query<'_>, a: u32, b: u32) -> Effect {
    let em = &query.em;
    let (pa, pb) = (em.point(a), em.point(b));
    let hit = |p: &V3| point_line_dist2_exact(p, &query.line) <= query.eps2;
    if hit(pa) || hit(pb) {
        return Effect::Nothing;
    }
    let sigmas = edge_sigmas(query, a, b);
    if classify(&sigmas) == EdgeClass::Block {
        let native = query.native_edges.contains(&(a.min(b), a.max(b)));
        if !native && (query.native_ends.contains(&a) || query.native_ends.contains(&b)) {
            // It shares an endpoint with a native edge: within ε of the line, the two
            // are one silhouette at this ε and it does not block.
            return Effect::Nothing;
        }
        if !native && joins_native(query, a, b) {
            // A multiface joins it to a face of a native generator: the strip of faces
            // between them is within ε of the line, seen edge-on, and one silhouette.
            return Effect::Nothing;
        }
        return Effect::Blocks;
    }
    let (ab, ba) = (sub(pb, pa), sub(pa, pb));
    let native = query.native_edges.contains(&(a.min(b), a.max(b)));
    if query.join_silhouettes && !native && joins_native(query, a, b) {
        return Effect::Joined(Gen::Edge(a, b));
    }
    let sectors = sigmas
        .iter()
        .filter_map(|s| match s {
            Sign::Positive => Some(DirSector::half_turn(ab.clone())),
            Sign::Negative => Some(DirSector::half_turn(ba.clone())),
            Sign::Zero => None,
        })
        .collect();
    Effect::Generates(Gen::Edge(a, b), sectors)
}

/// Whether the multiface grown from a face containing the edge `(a, b)` holds a face
/// bounded by a native edge or containing a native vertex (definition 15).
fn joins_native(query: &mut Query<'_>, a: u32, b: u32) -> bool {
    if query.native_edges.is_empty() && query.native_vertices.is_empty() {
        return false;
    }
    let faces: Vec<u32> = query.em.edge_uses(a.min(b), a.max(b)).iter().map(|u| u.face).collect();
    faces.into_iter().any(|f| {
        let mf = query.multiface(f);
        mf.into_iter().any(|g| {
            let cycle = &query.em.mesh.faces[g as usize];
            cycle_edges(cycle).any(|e| query.native_edges.contains(&e))
                || cycle.iter().any(|v| query.native_vertices.contains(v))
        })
    })
}

/// σF of every face containing the edge `(a, b)`, along the line direction.
fn edge_sigmas(query: &Query<'_>, a: u32, b: u32) -> Vec<Sign> {
    let em = &query.em;
    let viewer = ExactViewer::Dir(query.line.r.clone());
    em.edge_uses(a, b)
        .iter()
        .map(|u| {
            let cycle = &em.mesh.faces[u.face as usize];
            let pts = em.face_points(cycle);
            let start = use_follower(cycle.len(), u);
            face_side(em.point(a), em.point(b), &pts, start, &viewer)
        })
        .collect()
}

/// A special face: its multiface blocks when the virtual wedges of the
/// boundary edges that are not ε-hit cover around `o` (definition 13); else
/// the face contributes those virtual sectors.
fn special_effect(query: &mut Query<'_>, f: u32) -> Effect {
    let mf = query.multiface(f);
    let boundary = query.boundary(&mf);
    let (em, line) = (&query.em, &query.line);
    let sectors: Vec<DirSector> = boundary
        .iter()
        .map(|&(a, b)| (em.point(a), em.point(b)))
        .filter(|(pa, pb)| segment_line_dist2_exact(pa, pb, line) > query.eps2)
        .filter_map(|(pa, pb)| DirSector::of_wedge(&line.o, pa, pb, &line.r))
        .collect();
    if sectors_cover(&sectors, &line.r) {
        Effect::Blocks
    } else {
        Effect::Contributes(sectors)
    }
}
