//! The hourglass of a light edge and a scene edge (§6.4 "ESLs enumeration", after
//! \[DDP97\]): the lines meeting both segments, clipped to a box, with the *hit-cube*
//! predicate that bounds the grid traversal of §6.4 to this volume.
//!
//! **Geometry.** For `a ∈ Es`, `b ∈ E1` the line through them is `(1 − t) a + t b`,
//! `t ∈ ℝ`. For a fixed `t` these points form the parallelogram
//! `P(t) = (1 − t) Es ⊕ t E1`, affine in `t`, so the points of the family with
//! `t ∈ [t0, t1]` lie in the convex hull of `P(t0) ∪ P(t1)` (eight points). For
//! `t ∈ [0, 1]` that hull is the tetrahedron of the four endpoints, exactly. A point of
//! the family inside a box of the bounds has `t ∈ [−T₋, T₊]` with
//! `T₋ = R_s / d`, `T₊ = 1 + R_1 / d` (`R` the farthest distance from the segment's
//! endpoints to a corner of the bounds, `d` a lower bound of the distance between the
//! segments), so the family inside the bounds is covered by finitely many such hulls:
//! `[0, 1]` and [`HOURGLASS_CHUNKS`] pieces on each side, finer near the segments.
//!
//! **Box test.** A box is rejected when it is separated from every piece's hull along
//! one of the axes: the coordinate axes, the parallelograms' normal `dEs × dE1`, the
//! normals `dEs × w`, `dE1 × w` (`w = b_j − a_i`, the hull's lateral edges) and the
//! coordinate axes crossed with `dEs`, `dE1` and each `w`. Any axis that separates
//! proves disjointness, so a subset of the full separating-axis set only costs pruning,
//! never correctness.
//!
//! **Widening.** [`Hourglass::widened`] covers the lines that pass within `reach` of
//! both segments: such a line, through `pa`, `pb` within `reach` of `a`, `b`, has its
//! point `(1 − t) pa + t pb` within `(|1 − t| + |t|) reach` of `(1 − t) a + t b`, so each
//! piece is grown by that amount at its farthest `t`, and `d` is lowered by `2 reach`.

use glam::DVec3;

use crate::casting::GridHits;
use crate::kernel::{EPS_TEST_ETA, Kernel};
use crate::lines::Line;
use crate::predicates::edge_third_points;
use crate::scene::{EdgeId, Element, Scene};
use crate::shadows::point_segment_distance;
use crate::stabbing::{Stabbing, e4};

/// Slack of every hull test, per unit of `(1 + 2|t|) · scale` (`scale` the largest
/// absolute coordinate of the bounds and segments): the hull corners
/// `(1 − t) a + t b` are computed with an error of a few ulps of `(|1 − t| + |t|)` times
/// the coordinates, and their projections on unit axes add a few more; 1e-12 is some
/// 4500 ulps, far above both, far below any geometric feature.
pub const HOURGLASS_SLACK_REL: f64 = 1e-12;

/// Relative margin taken off the lower bound of the segments' distance before it
/// bounds the parameter range: the distance is computed from endpoint distances and
/// the supporting lines' distance, each within a few ulps; 1e-9 keeps the range a
/// strict over-estimate.
pub const HOURGLASS_RANGE_REL: f64 = 1e-9;

/// Pieces of the parameter range on each side of `[0, 1]` (quadratically spaced, finer
/// near the segments where the parallelograms are small): 8 pieces keep the hulls
/// within a few parallelogram widths of the family at 17 hulls per box test.
pub const HOURGLASS_CHUNKS: usize = 8;

/// Margin on the parameters of the supporting lines' nearest points when deciding
/// whether the segments' distance may be attained inside both: a misjudged "outside"
/// would over-estimate the distance, a misjudged "inside" only lowers the bound, so the
/// margin is wide.
const INTERIOR_MARGIN: f64 = 1e-3;

/// Below this `sin²` of the angle between the segments their supporting lines count
/// as parallel (their nearest points are then ill-conditioned, and the lines' distance
/// is used as the lower bound).
const NEAR_PARALLEL_SIN2: f64 = 1e-6;

/// Relative `sin θ` below which the two segments count as collinear.
const COLLINEAR_REL: f64 = 1e-14;

/// One piece of the parameter range: the spans of its hull on each axis.
#[derive(Clone, Debug)]
struct Chunk {
    /// The parameter range `[t0, t1]`.
    t: [f64; 2],
    /// The hull's span on each of the hourglass's axes.
    spans: Vec<[f64; 2]>,
    /// How far beyond the hull the covered set reaches (widening and slack).
    grow: f64,
    /// The hull's bounding box.
    bbox: (DVec3, DVec3),
}

/// The lines meeting a light edge `Es` and a scene edge `E1` (or passing within a
/// reach of both), clipped to a box (§6.4, \[DDP97\]).
#[derive(Clone, Debug)]
pub struct Hourglass {
    es: [DVec3; 2],
    e1: [DVec3; 2],
    axes: Vec<DVec3>,
    /// Empty when the family is unbounded in the box.
    chunks: Vec<Chunk>,
    unbounded: bool,
    bounds: (DVec3, DVec3),
    bbox: (DVec3, DVec3),
    slack: f64,
}

impl Hourglass {
    /// The hourglass of `es` and `e1` inside `bounds` (§6.4). `None` for a degenerate
    /// pair: a non-finite point, a zero-length segment, or collinear segments (their
    /// family is not a two-parameter set of lines: only the common line, or every line
    /// through their overlap). Segments that touch give an unbounded hourglass, which
    /// meets every box of the bounds.
    #[must_use]
    pub fn new(es: [DVec3; 2], e1: [DVec3; 2], bounds: (DVec3, DVec3)) -> Option<Hourglass> {
        Hourglass::widened(es, e1, bounds, 0.0)
    }

    /// [`Hourglass::new`] covering also the lines that pass within `reach` (≥ 0) of
    /// both segments.
    #[must_use]
    pub fn widened(es: [DVec3; 2], e1: [DVec3; 2], bounds: (DVec3, DVec3), reach: f64) -> Option<Hourglass> {
        let finite = es.iter().chain(&e1).all(|p| p.is_finite()) && bounds.0.is_finite() && bounds.1.is_finite();
        let (du, dv) = (es[1] - es[0], e1[1] - e1[0]);
        if !(finite && reach >= 0.0 && reach.is_finite()) || du == DVec3::ZERO || dv == DVec3::ZERO {
            return None;
        }
        let collinear = |p: DVec3| du.cross(p - es[0]).length() <= COLLINEAR_REL * du.length() * (p - es[0]).length();
        if collinear(e1[0]) && collinear(e1[1]) {
            return None;
        }
        let scale = [es[0], es[1], e1[0], e1[1], bounds.0, bounds.1]
            .iter()
            .map(|p| p.abs().max_element())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let slack = HOURGLASS_SLACK_REL * scale;
        let mut h = Hourglass {
            es,
            e1,
            axes: axes(du, dv, es, e1),
            chunks: Vec::new(),
            unbounded: false,
            bounds,
            bbox: bounds,
            slack,
        };
        let d = segments_distance_lower(es, e1) * (1.0 - HOURGLASS_RANGE_REL) - slack - 2.0 * reach;
        let far = |s: [DVec3; 2]| s.iter().map(|p| farthest_corner(*p, bounds)).fold(0.0, f64::max);
        let (t_minus, t_plus) = ((far(es) + reach) / d, 1.0 + (far(e1) + reach) / d);
        if !(d > 0.0 && t_minus.is_finite() && t_plus.is_finite()) {
            h.unbounded = true;
            return Some(h);
        }
        for [t0, t1] in pieces(t_minus, t_plus) {
            h.chunks.push(h.chunk(t0, t1, reach));
        }
        let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
        for c in &h.chunks {
            lo = lo.min(c.bbox.0 - DVec3::splat(c.grow));
            hi = hi.max(c.bbox.1 + DVec3::splat(c.grow));
        }
        h.bbox = (lo.max(bounds.0), hi.min(bounds.1));
        Some(h)
    }

    fn chunk(&self, t0: f64, t1: f64, reach: f64) -> Chunk {
        let pts = hull_points(self.es, self.e1, [t0, t1]);
        let spans = self
            .axes
            .iter()
            .map(|n| {
                let ps = pts.iter().map(|p| n.dot(*p));
                ps.fold([f64::INFINITY, f64::NEG_INFINITY], |[l, h], x| [l.min(x), h.max(x)])
            })
            .collect();
        let tmax = t0.abs().max(t1.abs());
        let widen = [t0, t1].iter().map(|t| (1.0 - t).abs() + t.abs()).fold(0.0, f64::max);
        let grow = reach * widen + self.slack * (1.0 + 2.0 * tmax);
        let bbox = pts.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(l, h), p| {
            (l.min(*p), h.max(*p))
        });
        Chunk {
            t: [t0, t1],
            spans,
            grow,
            bbox,
        }
    }

    /// The light edge.
    #[must_use]
    pub fn light_edge(&self) -> [DVec3; 2] {
        self.es
    }

    /// The scene edge.
    #[must_use]
    pub fn scene_edge(&self) -> [DVec3; 2] {
        self.e1
    }

    /// Whether the segments come so close (or touch) that the family is not bounded
    /// inside the box: every box then meets it.
    #[must_use]
    pub fn is_unbounded(&self) -> bool {
        self.unbounded
    }

    /// A box holding every point of the family inside the bounds (grown by the slack,
    /// clipped to the bounds).
    #[must_use]
    pub fn bbox(&self) -> (DVec3, DVec3) {
        self.bbox
    }

    /// The *hit-cube* predicate of §6.4: false only when no line of the family meets
    /// the box `[lo, hi]` inside the bounds (conservative: it may accept more).
    #[must_use]
    pub fn meets_box(&self, lo: DVec3, hi: DVec3) -> bool {
        if self.unbounded {
            return boxes_meet((lo, hi), self.bounds, self.slack);
        }
        let (c, h) = ((lo + hi) * 0.5, (hi - lo) * 0.5);
        self.chunks.iter().any(|k| {
            boxes_meet((lo, hi), k.bbox, k.grow)
                && self.axes.iter().zip(&k.spans).all(|(n, s)| {
                    let (m, r) = (n.dot(c), h.dot(n.abs()));
                    m + r >= s[0] - k.grow && m - r <= s[1] + k.grow
                })
        })
    }

    /// Whether the segment `[p, q]` may come within `dist` of a line of the family
    /// inside the bounds (conservative: false only when it provably does not): the
    /// segment against each piece's hull, on the hourglass's axes and on the segment's
    /// direction crossed with the hull's edge directions.
    #[must_use]
    pub fn meets_segment(&self, [p, q]: [DVec3; 2], dist: f64) -> bool {
        if self.unbounded {
            return boxes_meet((p.min(q), p.max(q)), self.bounds, self.slack + dist);
        }
        let dx = q - p;
        let extra: Vec<DVec3> = edge_dirs(self.es, self.e1)
            .iter()
            .filter_map(|w| dx.cross(*w).try_normalize())
            .collect();
        self.chunks.iter().any(|k| {
            let grow = k.grow + dist;
            let seg_box = (p.min(q), p.max(q));
            if !boxes_meet(seg_box, k.bbox, grow) {
                return false;
            }
            let on_axes = self.axes.iter().zip(&k.spans).all(|(n, s)| {
                let (a, b) = (n.dot(p), n.dot(q));
                a.max(b) >= s[0] - grow && a.min(b) <= s[1] + grow
            });
            on_axes && extra.iter().all(|n| self.chunk_meets_on(k, *n, p, q, grow))
        })
    }

    /// The separating-axis test of the segment and a piece's hull on one axis.
    fn chunk_meets_on(&self, k: &Chunk, n: DVec3, p: DVec3, q: DVec3, grow: f64) -> bool {
        let [lo, hi] = hull_span(self.es, self.e1, k.t, n);
        let (a, b) = (n.dot(p), n.dot(q));
        a.max(b) >= lo - grow && a.min(b) <= hi + grow
    }
}

/// The eight corners of the hull of `P(t0) ∪ P(t1)`.
fn hull_points(es: [DVec3; 2], e1: [DVec3; 2], [t0, t1]: [f64; 2]) -> [DVec3; 8] {
    std::array::from_fn(|k| {
        let t = if k < 4 { t0 } else { t1 };
        (1.0 - t) * es[k & 1] + t * e1[(k >> 1) & 1]
    })
}

/// The span of the hull of `P(t0) ∪ P(t1)` on the axis `n`.
fn hull_span(es: [DVec3; 2], e1: [DVec3; 2], t: [f64; 2], n: DVec3) -> [f64; 2] {
    hull_points(es, e1, t)
        .iter()
        .map(|p| n.dot(*p))
        .fold([f64::INFINITY, f64::NEG_INFINITY], |[l, h], x| [l.min(x), h.max(x)])
}

/// The hull's edge directions: both segments' and the four `b_j − a_i`.
fn edge_dirs(es: [DVec3; 2], e1: [DVec3; 2]) -> [DVec3; 6] {
    [
        es[1] - es[0],
        e1[1] - e1[0],
        e1[0] - es[0],
        e1[0] - es[1],
        e1[1] - es[0],
        e1[1] - es[1],
    ]
}

/// The hourglass's separating axes (unit): the parallelograms' normal, the lateral
/// face normals `dEs × w`, `dE1 × w`, and the coordinate axes crossed with every edge
/// direction (the coordinate axes themselves are the bounding-box test).
fn axes(du: DVec3, dv: DVec3, es: [DVec3; 2], e1: [DVec3; 2]) -> Vec<DVec3> {
    let dirs = edge_dirs(es, e1);
    let mut out = vec![du.cross(dv)];
    for w in &dirs[2..] {
        out.push(du.cross(*w));
        out.push(dv.cross(*w));
    }
    for e in [DVec3::X, DVec3::Y, DVec3::Z] {
        out.extend(dirs.iter().map(|w| e.cross(*w)));
    }
    out.into_iter().filter_map(DVec3::try_normalize).collect()
}

/// The parameter pieces covering `[−t_minus, t_plus]`: `[0, 1]` and
/// [`HOURGLASS_CHUNKS`] quadratically spaced pieces on each side.
fn pieces(t_minus: f64, t_plus: f64) -> Vec<[f64; 2]> {
    let n = HOURGLASS_CHUNKS;
    let f = |k: usize| (k as f64 / n as f64).powi(2);
    let mut out: Vec<[f64; 2]> = (0..n).rev().map(|k| [-t_minus * f(k + 1), -t_minus * f(k)]).collect();
    out.push([0.0, 1.0]);
    let beyond = t_plus - 1.0;
    out.extend((0..n).map(|k| [1.0 + beyond * f(k), 1.0 + beyond * f(k + 1)]));
    out
}

/// Whether two boxes meet once the second is grown by `grow`.
fn boxes_meet(a: (DVec3, DVec3), b: (DVec3, DVec3), grow: f64) -> bool {
    (0..3).all(|i| a.0[i] <= b.1[i] + grow && a.1[i] >= b.0[i] - grow)
}

/// The distance from `p` to the farthest corner of the box.
fn farthest_corner(p: DVec3, (lo, hi): (DVec3, DVec3)) -> f64 {
    (lo - p).abs().max((hi - p).abs()).length()
}

/// A lower bound of the distance between two segments: the smallest endpoint-to-
/// segment distance, lowered to the supporting lines' distance when the nearest
/// points of the lines may lie inside both segments (or the lines are nearly
/// parallel). The true distance is one of those two, so the smaller is a bound.
#[must_use]
pub(crate) fn segments_distance_lower(s: [DVec3; 2], e: [DVec3; 2]) -> f64 {
    let ends = [
        point_segment_distance(s[0], e[0], e[1]),
        point_segment_distance(s[1], e[0], e[1]),
        point_segment_distance(e[0], s[0], s[1]),
        point_segment_distance(e[1], s[0], s[1]),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min);
    let (u, v, w) = (s[1] - s[0], e[1] - e[0], s[0] - e[0]);
    let (a, b, c, d, f) = (u.dot(u), u.dot(v), v.dot(v), u.dot(w), v.dot(w));
    let den = a * c - b * b;
    let n = u.cross(v);
    let lines = if den <= NEAR_PARALLEL_SIN2 * a * c {
        // Parallel: the distance from the line of `e` to a point of `s`'s line.
        (w.cross(v).length() / c.sqrt()).min(ends)
    } else {
        (n.dot(w).abs() / n.length()).min(ends)
    };
    let interior = |x: f64| (-INTERIOR_MARGIN..=1.0 + INTERIOR_MARGIN).contains(&x);
    let (ps, pe) = ((b * f - c * d) / den, (a * f - b * d) / den);
    if den <= NEAR_PARALLEL_SIN2 * a * c || (interior(ps) && interior(pe)) {
        lines
    } else {
        ends
    }
}

/// The scene edges near the hourglass (§6.4): every edge stored in a grid cell that
/// the hourglass meets and that itself may come within the grid's ε of a line of the
/// family ([`Hourglass::meets_segment`]), increasing, deduplicated, without `skip` and
/// the edges sharing a vertex with it (an unknown `skip` removes nothing). The hourglass must have been built with the
/// grid's bounds (or larger ones); the grid's cells hold every edge within ε of their
/// box, so no edge within ε of a line of the family is missed.
#[must_use]
pub fn hourglass_edges<K: Kernel + ?Sized>(hits: &GridHits<'_, K>, hourglass: &Hourglass, skip: EdgeId) -> Vec<EdgeId> {
    let scene = hits.scene();
    let elements = hits.elements();
    let ends: Vec<_> = if skip.index() < scene.edge_count() {
        scene.edge_vertices(skip).to_vec()
    } else {
        Vec::new()
    };
    let reach = elements.eps();
    let mut out = Vec::new();
    hits.grid()
        .visit_region_within(hourglass.bbox(), &|lo, hi| hourglass.meets_box(lo, hi), &mut |cell| {
            for &i in cell {
                if let Element::Edge(x) = elements.element_of(i as usize) {
                    let vs = scene.edge_vertices(x);
                    if x != skip && !vs.iter().any(|v| ends.contains(v)) {
                        out.push(x);
                    }
                }
            }
        });
    out.sort_unstable();
    out.dedup();
    out.retain(|&x| hourglass.meets_segment(scene.edge_points(x), reach));
    out
}

/// An EsEEE extremal stabbing line candidate of an area light (§6.4 "ESLs
/// enumeration", §3.2 E4): a line through the light edge and three scene edges.
#[derive(Clone, Debug, PartialEq)]
pub struct EseeeCandidate {
    /// The three scene edges, increasing.
    pub edges: [EdgeId; 3],
    /// Which root of [`e4`] on `[Es, edges[0], edges[1], edges[2]]`, when it gives two.
    pub root: u8,
    /// The line, from its point nearest the light edge (`origin`, within ε of it) into
    /// the scene: `through` is its point nearest the farthest of the three edges.
    pub line: Line,
    /// The parameter in `[0, 1]` of the light edge's point nearest the line.
    pub light_param: f64,
}

/// Why [`eseee_candidates`] could not run.
#[derive(Clone, Debug, PartialEq)]
pub enum EseeeError {
    /// The light edge has a non-finite point or zero length.
    LightEdge([DVec3; 2]),
    /// The scene has no such edge.
    UnknownEdge(EdgeId),
    /// ε is not positive and finite, or ε(1 + η) is above the ε the grid was built
    /// for (its cells would not hold every edge within ε of a line).
    Eps {
        /// The ε asked for.
        eps: f64,
        /// The grid's ε.
        grid_eps: f64,
    },
}

/// The EsEEE candidates of the light edge `es` and the scene edge `e1` (§6.4): for the
/// pairs `E2 < E3` of [`hourglass_edges`] of the hourglass of `(Es, E1)` widened by
/// ε(1 + η) (the ε-tests' documented tolerance),
/// both above `e1` and sharing no vertex, the [`eseee_triple`] lines.
///
/// **Once per triple.** A triple is emitted only from its smallest edge: the line of
/// an EsEEE candidate passes within ε of `Es` and of that edge, so the other two lie
/// in its widened hourglass; calling this for every scene edge as `e1` (as
/// [`eseee_all`] does) yields every triple's lines exactly once.
///
/// **Cost.** One hourglass traversal of the grid, then `h(h − 1)/2` E4 solves for the
/// `h` edges it keeps: `Σ_{E1} h(E1)²` over the scene, instead of `n³` for all triples.
///
/// # Errors
/// [`EseeeError::LightEdge`] for a degenerate light edge, [`EseeeError::UnknownEdge`]
/// for an `e1` not in the scene, [`EseeeError::Eps`] for an ε the grid cannot serve. A scene edge collinear with the light edge has no candidate
/// (E4 is degenerate on it).
pub fn eseee_candidates<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    es: [DVec3; 2],
    e1: EdgeId,
    eps: f64,
) -> Result<Vec<EseeeCandidate>, EseeeError> {
    candidates_among(k, hits, es, e1, eps, None)
}

/// [`eseee_candidates`] with the pairs taken only among the edges `allowed` (sorted),
/// when given.
fn candidates_among<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    es: [DVec3; 2],
    e1: EdgeId,
    eps: f64,
    allowed: Option<&[EdgeId]>,
) -> Result<Vec<EseeeCandidate>, EseeeError> {
    check_inputs(hits, es, eps)?;
    let scene = hits.scene();
    if e1.index() >= scene.edge_count() {
        return Err(EseeeError::UnknownEdge(e1));
    }
    // The kernel's ε-tests answer for some ε' ≤ ε (1 + η): widen by that.
    let reach = eps * (1.0 + EPS_TEST_ETA);
    let Some(h) = Hourglass::widened(es, scene.edge_points(e1), hits.grid().bounds(), reach) else {
        return Ok(Vec::new());
    };
    let near: Vec<EdgeId> = hourglass_edges(hits, &h, e1)
        .into_iter()
        .filter(|&x| x > e1 && allowed.is_none_or(|a| a.binary_search(&x).is_ok()))
        .collect();
    let mut out = Vec::new();
    for (i, &e2) in near.iter().enumerate() {
        let v2 = scene.edge_vertices(e2);
        for &e3 in &near[i + 1..] {
            if scene.edge_vertices(e3).iter().any(|v| v2.contains(v)) {
                continue;
            }
            out.extend(eseee_triple(k, scene, es, [e1, e2, e3], eps));
        }
    }
    Ok(out)
}

/// [`eseee_candidates`] for every scene edge as `e1`, in parallel, in the order of
/// `e1` (deterministic for any thread count): every triple's lines once.
///
/// # Errors
/// As [`eseee_candidates`].
pub fn eseee_all<K: Kernel + Sync + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    es: [DVec3; 2],
    eps: f64,
) -> Result<Vec<EseeeCandidate>, EseeeError> {
    use rayon::prelude::*;
    check_inputs(hits, es, eps)?;
    let edges: Vec<EdgeId> = hits.scene().edge_ids().collect();
    let parts: Result<Vec<Vec<EseeeCandidate>>, EseeeError> = edges
        .into_par_iter()
        .map(|e1| eseee_candidates(k, hits, es, e1, eps))
        .collect();
    Ok(parts?.into_iter().flatten().collect())
}

/// Relative slack of [`may_be_silhouette_from`]'s side tests, per unit of the third
/// point's distance from the edge: far above the rounding of the f64 triple products
/// (a few ulps), so that rounding never drops an edge; the test only prunes.
pub const SILHOUETTE_FILTER_SLACK_REL: f64 = 1e-9;

/// Whether edge `e` can be a silhouette, within ε, seen from some point of the light
/// edge `es` (fig. 4.9 in its orientation-free form: both faces on one side of the
/// plane through the viewpoint and the edge, or a face seen edge-on): a boundary or
/// non-manifold edge always can; otherwise the side of each face's third point is a
/// linear function of the viewpoint along `es`, so the edge can be a silhouette iff a
/// face's plane crosses `es` (or passes within ε of an endpoint's plane test) or both
/// third points keep one common side. An edge that cannot is not a generator of any
/// line from `es` (it blocks or is crossed), so the EsEEE search skips it.
#[must_use]
pub fn may_be_silhouette_from<K: Kernel + ?Sized>(k: &K, scene: &Scene, e: EdgeId, es: [DVec3; 2], eps: f64) -> bool {
    let [a, b] = scene.edge_points(e);
    let thirds = edge_third_points(k, scene, e);
    let [Some(c1), Some(c2)] = thirds[..] else {
        return true;
    };
    let (n0, n1) = ((b - a).cross(es[0] - a), (b - a).cross(es[1] - a));
    let nmax = n0.length().max(n1.length());
    let side = |c: DVec3| {
        let (f0, f1) = (n0.dot(c - a), n1.dot(c - a));
        let d = (eps + SILHOUETTE_FILTER_SLACK_REL * (c - a).length()) * nmax;
        if f0.abs() <= d || f1.abs() <= d || (f0 > 0.0) != (f1 > 0.0) {
            0
        } else if f0 > 0.0 {
            1
        } else {
            -1
        }
    };
    let (s1, s2) = (side(c1), side(c2));
    s1 == 0 || s2 == 0 || s1 == s2
}

/// [`eseee_all`] among the edges that can be silhouettes from `es`
/// ([`may_be_silhouette_from`]): §6.4's enumeration, which takes E1 "which can be
/// silhouette for Es" and the pairs from its hourglass, all three among those edges
/// (so the smallest-edge rule still lists each triple once). On a large closed mesh
/// under a small light this keeps a few percent of the edges.
///
/// # Errors
/// As [`eseee_candidates`].
pub fn eseee_silhouettes<K: Kernel + Sync + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    es: [DVec3; 2],
    eps: f64,
) -> Result<Vec<EseeeCandidate>, EseeeError> {
    use rayon::prelude::*;
    check_inputs(hits, es, eps)?;
    let scene = hits.scene();
    let edges: Vec<EdgeId> = scene.edge_ids().collect();
    let allowed: Vec<EdgeId> = edges
        .into_par_iter()
        .filter(|&e| may_be_silhouette_from(k, scene, e, es, eps))
        .collect();
    let parts: Result<Vec<Vec<EseeeCandidate>>, EseeeError> = allowed
        .par_iter()
        .map(|&e1| candidates_among(k, hits, es, e1, eps, Some(&allowed)))
        .collect();
    Ok(parts?.into_iter().flatten().collect())
}

fn check_inputs<K: Kernel + ?Sized>(hits: &GridHits<'_, K>, es: [DVec3; 2], eps: f64) -> Result<(), EseeeError> {
    if !(es[0].is_finite() && es[1].is_finite()) || es[0] == es[1] {
        return Err(EseeeError::LightEdge(es));
    }
    let grid_eps = hits.elements().eps();
    if !(eps > 0.0 && eps.is_finite() && eps * (1.0 + EPS_TEST_ETA) <= grid_eps) {
        return Err(EseeeError::Eps { eps, grid_eps });
    }
    Ok(())
}

/// The EsEEE lines of one triple of scene edges (§3.2 E4 on `[Es, E_a, E_b, E_c]`, the
/// edges sorted): each E4 line, re-rooted at its point nearest the light edge and
/// oriented into the scene, kept when the kernel finds it within ε of all four
/// segments. Empty for a degenerate E4 system or an edge id not in the scene.
#[must_use]
pub fn eseee_triple<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    es: [DVec3; 2],
    mut edges: [EdgeId; 3],
    eps: f64,
) -> Vec<EseeeCandidate> {
    edges.sort_unstable();
    if edges.iter().any(|e| e.index() >= scene.edge_count()) {
        return Vec::new();
    }
    let pts = edges.map(|e| scene.edge_points(e));
    let Stabbing::Lines(lines) = e4(k, [es, pts[0], pts[1], pts[2]], eps) else {
        return Vec::new();
    };
    lines
        .into_iter()
        .enumerate()
        .filter_map(|(root, l)| {
            let (line, light_param) = rooted(l, es, &pts)?;
            let all = std::iter::once(es).chain(pts).all(|[a, b]| k.edge_hit(a, b, line, eps));
            all.then_some(EseeeCandidate {
                edges,
                root: root as u8,
                line,
                light_param,
            })
        })
        .collect()
}

/// The line `l` from its point nearest the light edge towards the scene edges: the
/// orientation makes the mean of the edges' contact parameters positive, `through` is
/// the farthest contact. Also returns the light edge's parameter there.
fn rooted(l: Line, es: [DVec3; 2], edges: &[[DVec3; 2]; 3]) -> Option<(Line, f64)> {
    let (o, r) = (l.origin, l.dir());
    let s = segment_param_nearest(es, o, r);
    let light = es[0] + s * (es[1] - es[0]);
    let origin = o + r * ((light - o).dot(r) / r.length_squared());
    Some((oriented_from(origin, r, edges)?, s))
}

/// The line through `origin` with direction `±r`, oriented so that the mean of the
/// edges' contact parameters is positive, `through` at the farthest contact (one `r`
/// away when every contact is at the origin).
pub(crate) fn oriented_from(origin: DVec3, r: DVec3, edges: &[[DVec3; 2]]) -> Option<Line> {
    let ts: Vec<f64> = edges.iter().map(|e| line_contact(origin, r, *e)).collect();
    let sign = if ts.iter().sum::<f64>() < 0.0 { -1.0 } else { 1.0 };
    let reach = ts.iter().map(|t| t * sign).fold(0.0, f64::max);
    let reach = if reach > 0.0 && reach.is_finite() { reach } else { 1.0 };
    let line = Line::new(origin, origin + sign * reach * r);
    line.is_valid().then_some(line)
}

/// The parameter on the line `o + t r` of its point nearest the segment's supporting
/// line (nearest the segment's midpoint when parallel).
fn line_contact(o: DVec3, r: DVec3, [a, b]: [DVec3; 2]) -> f64 {
    let v = b - a;
    let w = o - a;
    let (rr, rv, vv, rw, vw) = (r.dot(r), r.dot(v), v.dot(v), r.dot(w), v.dot(w));
    let den = rr * vv - rv * rv;
    if den > NEAR_PARALLEL_SIN2 * rr * vv {
        (rv * vw - vv * rw) / den
    } else {
        (0.5 * (a + b) - o).dot(r) / rr
    }
}

/// The parameter in `[0, 1]` of the segment's point nearest the line `o + t r`.
fn segment_param_nearest([a, b]: [DVec3; 2], o: DVec3, r: DVec3) -> f64 {
    let v = b - a;
    // The distance² from a + s v to the line is |(a + s v − o) × r|² / |r|², a
    // quadratic in s; its minimum over [0, 1].
    let (w, m) = ((a - o).cross(r), v.cross(r));
    let mm = m.length_squared();
    if mm > 0.0 {
        (-w.dot(m) / mm).clamp(0.0, 1.0)
    } else {
        0.0
    }
}
