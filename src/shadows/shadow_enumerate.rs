//! Enumeration of the light's ESLs for sharp shadows (§6.3, fig. 6.4): SV (DV) ESLs
//! for the vertices on silhouette edges, and SEE (DEE) ESLs from each silhouette edge
//! and the edges that the swath-casting traversal of fig. 6.3 finds near its swath.

use glam::DVec3;
use rayon::prelude::*;

use crate::casting::{CastMode, EslCast, GridHits, HitSource, cast_esl, cast_joined, hit_of};
use crate::kernel::{Direction, Kernel};
use crate::lines::Line;
use crate::predicates::{EdgeClass, Viewer, edge_silhouette, sectors_cover, vertex_sectors};
use crate::scene::{EdgeId, Element, Scene, VertexId};
use crate::stabbing::{EslKind, Generator, Light, Stabbing, dee, vee};

/// Relative slack of the box-against-swath tests of the traversal (fig. 6.3), in units
/// of the scene's coordinate scale: the tests only prune, so rounding must never make
/// them reject a box that meets the swath; 1e-9 is far above the error of the f64 dot
/// products involved (a few ulps of the coordinate scale).
const SWATH_BOX_SLACK_REL: f64 = 1e-9;

/// The silhouette edges of the scene as seen from the light (fig. 4.9, decided exactly
/// from the input points), increasing.
#[must_use]
pub fn silhouette_edges<K: Kernel + ?Sized>(k: &K, scene: &Scene, light: Light) -> Vec<EdgeId> {
    let viewer = viewer_of(light);
    let edges: Vec<EdgeId> = scene.edge_ids().collect();
    edges
        .into_par_iter()
        .filter(|&e| edge_silhouette(k, scene, e, viewer).is_silhouette())
        .collect()
}

/// The viewer a light defines for the silhouette predicate.
#[must_use]
pub fn viewer_of(light: Light) -> Viewer {
    match light {
        Light::Point(p) => Viewer::Point(p),
        Light::Directional(d) => Viewer::Dir(Direction::Vector(d)),
    }
}

/// The vertices on silhouette edges, increasing.
#[must_use]
pub fn silhouette_vertices(scene: &Scene, silhouettes: &[EdgeId]) -> Vec<VertexId> {
    let mut vs: Vec<VertexId> = silhouettes.iter().flat_map(|&e| scene.edge_vertices(e)).collect();
    vs.sort_unstable();
    vs.dedup();
    vs
}

/// An ESL candidate of the light: its kind, native generators (sorted), root, line.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// SV/SEE (point light) or DV/DEE (directional light).
    pub kind: EslKind,
    /// The native generators, sorted.
    pub generators: Vec<Generator>,
    /// Which root, when one generator set gives two lines.
    pub root: u8,
    /// The line, from the light's side.
    pub line: Line,
}

/// The SV (DV) candidates of the silhouette vertices.
#[must_use]
pub fn vertex_candidates(scene: &Scene, light: Light, vertices: &[VertexId]) -> Vec<Candidate> {
    let kind = match light {
        Light::Point(_) => EslKind::SV,
        Light::Directional(_) => EslKind::DV,
    };
    vertices
        .iter()
        .map(|&v| Candidate {
            kind,
            generators: vec![Generator::Vertex(v)],
            root: 0,
            line: light.ray_to(scene, scene.vertex(v)),
        })
        .filter(|c| c.line.is_valid())
        .collect()
}

/// The edges near the swath of the light and edge `e` (fig. 6.3): every edge stored
/// in a grid cell that meets the swath's plane π between the planes πa and πb, that
/// itself comes within ε of π, and that shares no vertex with `e`, increasing.
#[must_use]
pub fn swath_edges<K: Kernel + ?Sized>(hits: &GridHits<'_, K>, light: Light, e: EdgeId) -> Vec<EdgeId> {
    let scene = hits.scene();
    let [a, b] = scene.edge_points(e);
    let Some(wedge) = Wedge::new(light, a, b, scene) else {
        return Vec::new();
    };
    let ends = scene.edge_vertices(e);
    let elements = hits.elements();
    let reach = hits.elements().eps() + wedge.slack;
    let mut out = Vec::new();
    let within = wedge.bounds(hits.grid().bounds());
    hits.grid()
        .visit_region_within(within, &|lo, hi| wedge.meets_box(lo, hi), &mut |cell| {
            for &i in cell {
                if let Element::Edge(x) = elements.element_of(i as usize) {
                    let vs = scene.edge_vertices(x);
                    if x != e && !vs.iter().any(|v| ends.contains(v)) && wedge.plane_meets(scene.edge_points(x), reach)
                    {
                        out.push(x);
                    }
                }
            }
        });
    out.sort_unstable();
    out.dedup();
    out
}

/// The swath's planes of fig. 6.3: π through the light and the edge, and the two
/// bounding half-spaces (normals in π, pointing inwards) through each endpoint.
struct Wedge {
    origin: DVec3,
    normal: DVec3,
    sides: [(DVec3, DVec3); 2],
    slack: f64,
    /// The light, for the bounding box: `Some(source point)` for a point light.
    apex: Option<DVec3>,
    /// The edge's endpoints, and the directions the swath extends along from them.
    ends: [(DVec3, DVec3); 2],
}

impl Wedge {
    fn new(light: Light, a: DVec3, b: DVec3, scene: &Scene) -> Option<Wedge> {
        let (origin, da, db) = match light {
            Light::Point(s) => (s, a - s, b - s),
            Light::Directional(d) => (a, d, d),
        };
        let normal = match light {
            Light::Point(_) => da.cross(db),
            Light::Directional(d) => (b - a).cross(d),
        }
        .try_normalize()?;
        let na = normal.cross(da).try_normalize()?;
        let nb = normal.cross(db).try_normalize()?;
        let na = if na.dot(b - a) < 0.0 { -na } else { na };
        let nb = if nb.dot(a - b) < 0.0 { -nb } else { nb };
        let (lo, hi) = scene.bbox();
        let scale = lo.abs().max(hi.abs()).max_element().max(scene.diagonal());
        let slack = SWATH_BOX_SLACK_REL * scale;
        let apex = match light {
            Light::Point(s) => Some(s),
            Light::Directional(_) => None,
        };
        Some(Wedge {
            origin,
            normal,
            sides: [(a, na), (b, nb)],
            slack,
            apex,
            ends: [(a, da), (b, db)],
        })
    }

    /// A box holding the part of the swath inside the box `grid`: for a point light, the
    /// triangle from the light through both endpoints out to the farthest corner of
    /// `grid` (a point of the swath at distance R from the light lies at most R / d
    /// along its ray, d the edge's distance to the light); for a directional light, the
    /// strip through the endpoints, both ways, as far as the grid's diagonal; clipped
    /// to `grid`, grown by the slack.
    fn bounds(&self, grid: (DVec3, DVec3)) -> (DVec3, DVec3) {
        let diag = (grid.1 - grid.0).length();
        let mut lo = DVec3::INFINITY;
        let mut hi = DVec3::NEG_INFINITY;
        let mut add = |p: DVec3| {
            lo = lo.min(p);
            hi = hi.max(p);
        };
        match self.apex {
            Some(s) => {
                let far = [grid.0, grid.1]
                    .iter()
                    .map(|c| (*c - s).abs())
                    .fold(DVec3::ZERO, DVec3::max)
                    .length();
                let [(a, _), (b, _)] = self.ends;
                let near = point_segment_distance(s, a, b).max(f64::MIN_POSITIVE);
                let t = (far / near).max(1.0);
                add(s);
                for (p, _) in self.ends {
                    add(s + (p - s) * t);
                }
            }
            None => {
                for (p, d) in self.ends {
                    let step = d * (diag / d.length().max(f64::MIN_POSITIVE));
                    add(p - step);
                    add(p + step);
                }
            }
        }
        let grow = DVec3::splat(self.slack);
        ((lo - grow).max(grid.0), (hi + grow).min(grid.1))
    }

    /// Whether the segment comes within `reach` of the plane π (every line of the swath
    /// lies in π, so an edge within ε of one of them does).
    fn plane_meets(&self, [p, q]: [DVec3; 2], reach: f64) -> bool {
        let (dp, dq) = (self.normal.dot(p - self.origin), self.normal.dot(q - self.origin));
        dp.min(dq) <= reach && dp.max(dq) >= -reach
    }

    /// Whether the box may meet the swath: it straddles π and is not wholly outside
    /// either bounding half-space.
    fn meets_box(&self, lo: DVec3, hi: DVec3) -> bool {
        let (c, h) = ((lo + hi) * 0.5, (hi - lo) * 0.5);
        let reach = |n: DVec3| h.dot(n.abs()) + self.slack;
        let d = self.normal.dot(c - self.origin);
        if d.abs() > reach(self.normal) {
            return false;
        }
        self.sides.iter().all(|&(p, n)| n.dot(c - p) >= -reach(n))
    }
}

/// The distance from `p` to the segment `[a, b]`.
pub(crate) use crate::scene::segment_distance as point_segment_distance;

/// The SEE (DEE) candidates from the silhouette edge `e` and the edges near its swath.
#[must_use]
pub fn edge_pair_candidates<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: Light,
    e: EdgeId,
    eps: f64,
) -> Vec<Candidate> {
    let scene = hits.scene();
    let kind = match light {
        Light::Point(_) => EslKind::SEE,
        Light::Directional(_) => EslKind::DEE,
    };
    let mut out = Vec::new();
    for x in swath_edges(hits, light, e) {
        // The pair in id order, so that both swaths of a pair give the same line.
        let (lo, hi) = (e.min(x), e.max(x));
        let (e1, e2) = (scene.edge_points(lo), scene.edge_points(hi));
        let lines = match light {
            Light::Point(l) => vee(k, l, e1, e2, eps),
            Light::Directional(d) => dee(k, d, e1, e2, eps),
        };
        let Stabbing::Lines(lines) = lines else { continue };
        let generators = vec![Generator::Edge(lo), Generator::Edge(hi)];
        for (root, line) in lines.into_iter().enumerate() {
            let line = light.ray_to(scene, line.through);
            if line.is_valid() {
                let generators = generators.clone();
                out.push(Candidate {
                    kind,
                    generators,
                    root: root as u8,
                    line,
                });
            }
        }
    }
    out
}

/// How a candidate fared.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Every native generator met before the first blocker (§5.1).
    Valid(EslCast),
    /// All natives met but one, which is the blocker itself: for an edge pair, the edge
    /// (or one of its endpoints) — the shadow of the other edge crosses the receiver's
    /// edge there (a VEE with a non-silhouette edge, §6.3 "Silhouette Elements"), the
    /// other edge met before it or at its depth (then added to the cast's generators,
    /// last); for a vertex, the vertex itself — the line through it ends on it,
    /// bounding the swaths of its silhouette edges.
    Crossing(EslCast),
    /// Not an event.
    Invalid,
}

/// Casts a candidate of the sharp skeleton (§5.1) and decides its outcome: cast with
/// the joined-silhouette rule of definition 15 ([`cast_joined`]), as the sub-swaths'
/// midlines are, so that a node and the sub-swaths it bounds see a silhouette edge
/// joined to theirs by faces seen edge-on within ε alike.
#[must_use]
pub fn cast_candidate<K, H>(k: &K, scene: &Scene, hits: &H, c: &Candidate, eps: f64) -> Outcome
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    outcome(
        k,
        scene,
        c,
        cast_joined(k, scene, hits, c.line, &c.generators, eps),
        eps,
    )
}

/// [`cast_candidate`] without the joined-silhouette rule ([`cast_esl`] in
/// [`CastMode::Epsilon`]): the soft skeleton's casts, whose sub-swaths' midlines are
/// plain casts too.
#[must_use]
pub fn cast_candidate_plain<K, H>(k: &K, scene: &Scene, hits: &H, c: &Candidate, eps: f64) -> Outcome
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let cast = cast_esl(k, scene, hits, c.line, &c.generators, eps, CastMode::Epsilon);
    outcome(k, scene, c, cast, eps)
}

/// The outcome of candidate `c` from its cast.
fn outcome<K: Kernel + ?Sized>(k: &K, scene: &Scene, c: &Candidate, cast: EslCast, eps: f64) -> Outcome {
    if cast.valid {
        return Outcome::Valid(cast);
    }
    let Some(blocker) = &cast.blocker else {
        return Outcome::Invalid;
    };
    if let [Generator::Vertex(v)] = c.generators[..] {
        // The vertex blocks the line through it by itself (its faces cover the angle
        // around it, definition 12) while its silhouette edges' lines pass up to it:
        // the line still bounds their swaths, ending on the vertex.
        return if blocker.element == Element::Vertex(v) {
            Outcome::Crossing(cast)
        } else {
            Outcome::Invalid
        };
    }
    if c.generators.len() != 2 {
        return Outcome::Invalid;
    }
    pair_crossing(k, scene, c, &cast, eps).map_or(Outcome::Invalid, Outcome::Crossing)
}

/// The crossing cast of an edge pair blocked by one of its edges (or one of that
/// edge's endpoints), the other met before it or at its depth ([`met_at_blocker`];
/// then added to the generators, last).
fn pair_crossing<K: Kernel + ?Sized>(k: &K, scene: &Scene, c: &Candidate, cast: &EslCast, eps: f64) -> Option<EslCast> {
    let blocker = cast.blocker.as_ref()?;
    for (i, g) in c.generators.iter().enumerate() {
        let Generator::Edge(x) = *g else { continue };
        let other = c.generators[1 - i];
        let at_x = match blocker.element {
            Element::Edge(b) => b == x,
            Element::Vertex(v) => scene.edge_vertices(x).contains(&v),
            Element::Face(_) => false,
        };
        if !at_x {
            continue;
        }
        if was_met(scene, &cast.generators, other) {
            return Some(cast.clone());
        }
        if met_at_blocker(k, scene, c.line, eps, blocker, other) {
            let mut cast = cast.clone();
            cast.generators.push(other);
            return Some(cast);
        }
    }
    None
}

/// Whether the native `g` that the walk did not reach meets the line at the depth of
/// the blocker that stopped it, as a generator: `g` (an edge, or its endpoint within ε
/// when that vertex stands for it) is within ε of the line, its depth interval overlaps
/// the blocker's (definition 14: the walk orders such elements only by their starts and
/// then by id, the fan of §5.1 merges them as one depth), and it would generate there
/// (definition 15: an edge not `Block`, a vertex whose sectors do not cover). The two
/// natives then meet at one place along the line at this ε — a silhouette edge crossing
/// the receiver edge, as the contact edges of two boxes do exactly — and whether the id
/// order walks the blocker first must not decide the outcome (§6.3 "Silhouette
/// Elements": the shadow of the other edge reaches the receiver edge there).
fn met_at_blocker<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    line: Line,
    eps: f64,
    blocker: &crate::casting::Blocker,
    g: Generator,
) -> bool {
    let Generator::Edge(x) = g else { return false };
    let Some(stop) = hit_of(k, scene, line, eps, blocker.element) else {
        return false;
    };
    let r = Direction::of_line(line);
    let end = scene
        .edge_vertices(x)
        .into_iter()
        .find(|&v| k.vertex_hit(scene.vertex(v), line, eps));
    let (element, generates) = match end {
        Some(v) => (
            Element::Vertex(v),
            !sectors_cover(k, &vertex_sectors(k, scene, v, line, eps), r),
        ),
        None => (
            Element::Edge(x),
            edge_silhouette(k, scene, x, Viewer::Dir(r)) != EdgeClass::Block,
        ),
    };
    generates && hit_of(k, scene, line, eps, element).is_some_and(|h| h.lo <= stop.hi && stop.lo <= h.hi)
}

/// Whether generator `g` was met (an edge also through one of its endpoints).
#[must_use]
pub fn was_met(scene: &Scene, met: &[Generator], g: Generator) -> bool {
    match g {
        Generator::Edge(e) => {
            met.contains(&g)
                || scene
                    .edge_vertices(e)
                    .iter()
                    .any(|&v| met.contains(&Generator::Vertex(v)))
        }
        _ => met.contains(&g),
    }
}
