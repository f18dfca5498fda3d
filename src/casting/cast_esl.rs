//! The ESL casting walk (§5.1, fig. 5.1).

use std::ops::ControlFlow;

use super::cast_fan::{BlockerFan, Slice};
use super::cast_hits::{Hit, HitSource};
use crate::kernel::{Direction, Kernel, Sign};
use crate::lines::Line;
use crate::predicates::{
    EdgeClass, FaceHit, Sector, Viewer, edge_silhouette, edge_third_points, face_hit, multiface, multiface_sectors,
    sectors_cover, side_of, vertex_sectors,
};
use crate::scene::{EdgeId, Element, FaceId, Scene, VertexId};
use crate::stabbing::Generator;
use glam::DVec3;

/// How much of the method to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CastMode {
    /// The full ε method: multiface for special hits, BlockerFan for partial blockers.
    Epsilon,
    /// The naive baseline: special hits are ignored (no multiface) and partial
    /// blockers never combine (no BlockerFan). Run it with ε = 0 and plain signs.
    Naive,
}

/// What stopped the ray (§5.1).
#[derive(Clone, Debug, PartialEq)]
pub struct Blocker {
    /// The element that blocked, or that closed the BlockerFan.
    pub element: Element,
    /// The elements whose slices closed the fan (the element alone when it blocks by
    /// itself; the multiface's faces for a blocking multiface). §5.1: only ε-accurate.
    pub closing: Vec<Element>,
    /// The line parameter of the blocking contact ([`Hit::t`]).
    pub t: f64,
    /// The receiver point, `origin + t (through − origin)`.
    pub point: DVec3,
}

/// The result of casting an ESL candidate.
#[derive(Clone, Debug, PartialEq)]
pub struct EslCast {
    /// Whether every native generator was met before the first blocker.
    pub valid: bool,
    /// The generators met, in order along the ray.
    pub generators: Vec<Generator>,
    /// The first blocker, if the ray does not escape.
    pub blocker: Option<Blocker>,
}

/// Casts the fat ray `line` (from `line.origin` towards `line.through`) and decides
/// whether the candidate with the `natives` generators is valid (fig. 5.1). A native
/// edge also counts as met when the ray meets it at one of its endpoints (the vertex
/// stands for the edge there, as in the face-hit rule of fig. 4.6).
pub fn cast_esl<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    line: Line,
    natives: &[Generator],
    eps: f64,
    mode: CastMode,
) -> EslCast
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    cast_walk(k, scene, hits, (line, natives, eps), mode, false)
}

/// Casts the ray `line` as [`cast_esl`] in [`CastMode::Epsilon`], with the
/// joined-silhouette rule of definition 15: a silhouette edge within ε of the line,
/// not native, that a multiface joins to a face of a native generator (faces within ε
/// of the line between them, definition 13) is met without adding a partial blocker.
/// At this ε the two are one silhouette (the rule that keeps such a `Block` edge from
/// blocking): their half-pies (fig. 5.3), with the strip's faces between them, would
/// close the fan and make the joined edge the receiver of lines that, like the line
/// through the silhouette's vertex (whose fan holds the vertex's own sectors, the
/// wedges of its faces around it, with a gap), pass it. The joined edge is still met,
/// so it enriches the arcs (a merged boundary). The sharp skeleton casts its
/// candidates and its sub-swaths' midlines so; the oracle's `cast_joined` is the same
/// rule exactly.
pub fn cast_joined<K, H>(k: &K, scene: &Scene, hits: &H, line: Line, natives: &[Generator], eps: f64) -> EslCast
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    cast_walk(k, scene, hits, (line, natives, eps), CastMode::Epsilon, true)
}

/// Casts the midline of a sub-swath of the silhouette edge `edge` (§5.2):
/// [`cast_joined`] with `edge` the native.
pub fn cast_swath_midline<K, H>(k: &K, scene: &Scene, hits: &H, line: Line, edge: EdgeId, eps: f64) -> EslCast
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    cast_joined(k, scene, hits, line, &[Generator::Edge(edge)], eps)
}

/// The walk of [`cast_esl`]; `join_silhouettes` as in [`cast_joined`].
fn cast_walk<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    (line, natives, eps): (Line, &[Generator], f64),
    mode: CastMode,
    join_silhouettes: bool,
) -> EslCast
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let mut walk = Walk {
        k,
        scene,
        line,
        eps,
        mode,
        r: Direction::of_line(line),
        fan: BlockerFan::new(),
        met: Vec::new(),
        blocker: None,
        natives,
        join_silhouettes,
    };
    let mut ties = TieRun::new();
    hits.for_each_hit(line, eps, &mut |h| ties.push(h, &mut |h| walk.visit(h)));
    let _ = ties.flush(&mut |h| walk.visit(h));
    let valid = natives.iter().all(|g| walk.is_met(*g));
    EslCast {
        valid,
        generators: walk.met,
        blocker: walk.blocker,
    }
}

/// The depth-tie tolerance of the walk (definition 14), in units of f64 rounding: two
/// start parameters closer than `DEPTH_TIE_ULPS · u · (|λ| + 1)` (`u` the unit
/// roundoff) are one depth. The parameters are computed from differences of the input
/// points, each rounded relative to itself, so this bounds, with a margin, their
/// rounding for points that coincide exactly (a vertex on an edge, collinear edges),
/// which differs between exactly symmetric scenes (the sums are grouped differently
/// when the axes are permuted); such ties are then decided by the coordinate-free rule
/// of definition 14 (vertices, edges, faces, then by id), as an exact tie is. Far
/// below the pad `ε / |r|`: elements this close overlap in depth anyway.
pub const DEPTH_TIE_ULPS: f64 = 256.0;

/// Hits whose start parameters `lo` agree within the depth-tie tolerance
/// ([`DEPTH_TIE_ULPS`]; consecutive gaps, in the order the source delivers them),
/// held until the run ends and then walked in the order of definition 14's ties.
struct TieRun {
    run: Vec<Hit>,
}

impl TieRun {
    fn new() -> TieRun {
        TieRun { run: Vec::new() }
    }

    /// The tolerance at parameter `t`.
    fn tolerance(t: f64) -> f64 {
        DEPTH_TIE_ULPS * f64::EPSILON * (t.abs() + 1.0)
    }

    /// Adds `h`; walks the run before it first if `h` starts a new one.
    fn push(&mut self, h: Hit, visit: &mut dyn FnMut(Hit) -> ControlFlow<()>) -> ControlFlow<()> {
        if let Some(last) = self.run.last()
            && h.lo - last.lo > TieRun::tolerance(h.lo)
        {
            self.flush(visit)?;
        }
        self.run.push(h);
        ControlFlow::Continue(())
    }

    /// Walks the held run in tie order.
    fn flush(&mut self, visit: &mut dyn FnMut(Hit) -> ControlFlow<()>) -> ControlFlow<()> {
        self.run.sort_by_key(|a| a.element);
        for h in self.run.drain(..) {
            visit(h)?;
        }
        ControlFlow::Continue(())
    }
}

struct Walk<'a, K: Kernel + ?Sized> {
    k: &'a K,
    scene: &'a Scene,
    line: Line,
    eps: f64,
    mode: CastMode,
    r: Direction,
    fan: BlockerFan,
    met: Vec<Generator>,
    blocker: Option<Blocker>,
    natives: &'a [Generator],
    /// Whether a silhouette edge joined to a native is met without a partial blocker
    /// ([`cast_joined`]).
    join_silhouettes: bool,
}

/// What one element does to the ray.
enum Effect {
    /// Nothing (a face hit only through a vertex or an edge, an edge at a hit vertex).
    Pass,
    /// A generator, with its partial-blocker sectors.
    Generates(Option<Generator>, Vec<Sector>, Vec<Element>),
    /// A blocker by itself.
    Blocks(Vec<Element>),
    /// A generator adding no partial blocker (a silhouette edge joined to a native,
    /// [`cast_joined`]).
    Joined(Generator),
}

impl<K: Kernel + ?Sized> Walk<'_, K> {
    fn visit(&mut self, h: Hit) -> ControlFlow<()> {
        let t = h.t;
        match self.effect(h.element) {
            Effect::Pass => ControlFlow::Continue(()),
            Effect::Joined(g) => {
                self.met.push(g);
                ControlFlow::Continue(())
            }
            Effect::Blocks(closing) => self.stop(h.element, closing, t),
            Effect::Generates(g, sectors, members) => {
                if self.mode == CastMode::Epsilon {
                    let slice = Slice {
                        lo: h.lo,
                        hi: h.hi,
                        sectors,
                        members,
                    };
                    // A generator's sectors, or a non-blocking multiface's, do not
                    // cover by themselves (tested in `effect`, or an edge's half-turns
                    // all on one side).
                    if let Some(closing) = self.fan.add_open(self.k, self.r, slice) {
                        // The element that closes the fan is the blocker, not a
                        // generator met before it (definition 17).
                        return self.stop(h.element, closing, t);
                    }
                }
                self.met.extend(g);
                ControlFlow::Continue(())
            }
        }
    }

    fn stop(&mut self, element: Element, closing: Vec<Element>, t: f64) -> ControlFlow<()> {
        let point = self.line.origin + t * self.line.dir();
        self.blocker = Some(Blocker {
            element,
            closing,
            t,
            point,
        });
        ControlFlow::Break(())
    }

    fn effect(&self, e: Element) -> Effect {
        match e {
            Element::Vertex(v) => self.vertex_effect(v),
            Element::Edge(id) => self.edge_effect(id),
            Element::Face(f) => self.face_effect(f),
        }
    }

    fn vertex_effect(&self, v: VertexId) -> Effect {
        let sectors = vertex_sectors(self.k, self.scene, v, self.line, self.eps);
        if sectors_cover(self.k, &sectors, self.r) {
            Effect::Blocks(vec![Element::Vertex(v)])
        } else {
            Effect::Generates(Some(Generator::Vertex(v)), sectors, vec![Element::Vertex(v)])
        }
    }

    fn edge_effect(&self, e: EdgeId) -> Effect {
        let [a, b] = self.scene.edge_points(e);
        if self.k.vertex_hit(a, self.line, self.eps) || self.k.vertex_hit(b, self.line, self.eps) {
            return Effect::Pass; // the hit vertex stands for the edge (fig. 4.6)
        }
        if edge_silhouette(self.k, self.scene, e, Viewer::Dir(self.r)) == EdgeClass::Block {
            if self.beside_native(e) || self.joins_native(e) {
                // Within ε of the line and sharing an endpoint with a native edge, or
                // joined to one by a multiface, the two are one silhouette at this ε
                // (definition 15): no effect.
                return Effect::Pass;
            }
            return Effect::Blocks(vec![Element::Edge(e)]);
        }
        if self.join_silhouettes && self.joins_native(e) {
            return Effect::Joined(Generator::Edge(e));
        }
        Effect::Generates(
            Some(Generator::Edge(e)),
            self.edge_sectors(e, a, b),
            vec![Element::Edge(e)],
        )
    }

    /// Whether `e` is not a native edge but shares an endpoint with one.
    fn beside_native(&self, e: EdgeId) -> bool {
        let ends = self.scene.edge_vertices(e);
        self.natives.iter().any(|g| match *g {
            Generator::Edge(n) => n != e && self.scene.edge_vertices(n).iter().any(|v| ends.contains(v)),
            _ => false,
        })
    }

    /// Whether `e`, not a native edge, is an edge of a face of the multiface (definition
    /// 13) grown from one of its faces, and that multiface holds a face bounded by a
    /// native edge or incident to a native vertex: the strip of faces between them is
    /// within ε of the line, seen edge-on.
    fn joins_native(&self, e: EdgeId) -> bool {
        if self.natives.contains(&Generator::Edge(e)) {
            return false;
        }
        let touches_native = |g: FaceId| {
            self.natives.iter().any(|n| match *n {
                Generator::Edge(x) => self.scene.face_edges(g).any(|y| y == x),
                Generator::Vertex(v) => self.scene.face(g).contains(&v),
                Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => false,
            })
        };
        self.scene.edge_faces(e).iter().any(|&f| {
            multiface(self.k, self.scene, f, self.line, self.eps)
                .into_iter()
                .any(touches_native)
        })
    }

    /// The half-pie on the side of each adjacent face (fig. 5.3): from `b − a`
    /// counter-clockwise to `a − b` when the face lies counter-clockwise of the edge.
    fn edge_sectors(&self, e: EdgeId, a: DVec3, b: DVec3) -> Vec<Sector> {
        let (ab, ba) = (Direction::Points(a, b), Direction::Points(b, a));
        edge_third_points(self.k, self.scene, e)
            .into_iter()
            .flatten()
            .filter_map(|c| match side_of(self.k, a, b, c, Viewer::Dir(self.r)) {
                Sign::Positive => Some(Sector { from: ab, to: ba }),
                Sign::Negative => Some(Sector { from: ba, to: ab }),
                Sign::Zero => None,
            })
            .collect()
    }

    fn face_effect(&self, f: FaceId) -> Effect {
        match face_hit(self.k, self.scene, f, self.line, self.eps) {
            FaceHit::Full => Effect::Blocks(vec![Element::Face(f)]),
            FaceHit::Special if self.mode == CastMode::Epsilon => {
                let (sectors, mf) = multiface_sectors(self.k, self.scene, f, self.line, self.eps);
                let members: Vec<Element> = mf.into_iter().map(Element::Face).collect();
                if sectors_cover(self.k, &sectors, self.r) {
                    Effect::Blocks(members)
                } else {
                    Effect::Generates(None, sectors, members)
                }
            }
            _ => Effect::Pass,
        }
    }

    /// Whether a native generator was met: the light (or the area light's vertex or
    /// edge the ray starts on) is the source; an edge is also met through one of its
    /// endpoints.
    fn is_met(&self, g: Generator) -> bool {
        match g {
            Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => true,
            Generator::Vertex(_) => self.met.contains(&g),
            Generator::Edge(e) => {
                self.met.contains(&g) || {
                    let [a, b] = self.scene.edge_vertices(e);
                    self.met.contains(&Generator::Vertex(a)) || self.met.contains(&Generator::Vertex(b))
                }
            }
        }
    }
}
