//! The planar arrangement of a face's constraints (§6.5), built before anything reaches
//! the triangulation: constraints are clipped to the face, their endpoints snapped, their
//! crossings and overlaps resolved into *pieces* that meet only at shared vertices.
//!
//! The report warns that constraint intersections are where CDT meshing loses robustness
//! ("additional vertices which need proper placement in the structure"). Here every such
//! vertex is computed and placed once, under one rule: points closer than the snapping
//! tolerance are the same point, and a vertex closer than it to a segment lies on that
//! segment. The triangulation then only receives segments that do not cross (decided with
//! exact orientation signs on the very coordinates it will see).

use glam::DVec2;
use std::collections::{BTreeMap, HashMap};

/// How many extra rounds look for crossings between pieces after the first, ε-snapped,
/// split. Snapping bends a piece by at most the tolerance, which can create a new
/// crossing only between pieces passing within the tolerance of each other; the extra
/// rounds place such crossings exactly, so each round can only create crossings within
/// rounding distance of its new vertices; one round sufficed in every fuzzed case (one
/// face in ~85 needs it at all). The bound keeps adversarial input finite: what is left is
/// refused by the triangulation and counted.
pub const MAX_ARRANGEMENT_ROUNDS: usize = 6;

/// In the exact rounds, a vertex this close to a piece lies on it (scaled units, the face
/// being of size 1 to 2): a few dozen ulps of the coordinates, the rounding of a computed
/// crossing point, and below the smallest snapping tolerance (10⁻¹²).
const EXACT_NEAR: f64 = 1e-14;

/// How crossings and nearby vertices are resolved. The first pass applies the ε rule
/// (merge within the tolerance); the later rounds, which only fix crossings created by
/// that merging, place each crossing exactly and split only there, so that they cannot
/// bend a piece by up to a tolerance again and the rounds converge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Snapping {
    /// Snap to vertices within the tolerance; split segments at vertices within it.
    Eps,
    /// A new vertex at each crossing; split segments at their crossings and at vertices
    /// within rounding distance ([`EXACT_NEAR`]).
    Exact,
}

/// Where a vertex of the arrangement lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum VertexKind {
    /// The face's own corner `i`.
    Corner(usize),
    /// On the face's side from corner `edge` to the next, at parameter `t`.
    Side { edge: usize, t: f64 },
    /// Inside the face.
    Interior,
}

/// A piece of the arrangement: a segment between two vertices that crosses no other piece.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Piece {
    /// The face's side it lies on, if it is part of the border.
    pub side: Option<usize>,
    /// The constraints it belongs to (indices into the face's constraint list, sorted).
    pub sources: Vec<usize>,
}

impl Piece {
    /// Whether it is (part of) the face's border.
    pub fn is_border(&self) -> bool {
        self.side.is_some()
    }
}

/// A segment being split: endpoints, provenance, and vertices it must pass through.
#[derive(Clone, Debug)]
struct Segment {
    a: u32,
    b: u32,
    piece: Piece,
    forced: Vec<u32>,
}

/// Counts of what the arrangement did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct ArrangeStats {
    /// Crossings found and resolved by a (possibly shared) vertex.
    pub crossings: usize,
    /// Points (endpoints and crossings) merged with an existing vertex or moved onto the
    /// border.
    pub snapped_points: usize,
    /// Rounds of crossing resolution run after the first split.
    pub rounds: usize,
    /// Crossings still present after [`MAX_ARRANGEMENT_ROUNDS`].
    pub unresolved: usize,
}

/// The arrangement of one face, in the face's scaled 2D frame.
#[derive(Clone, Debug)]
pub(crate) struct Arrangement {
    /// The snapping tolerance (scaled 2D units).
    pub tol: f64,
    /// The face polygon (counter-clockwise); its corners are the first vertices.
    pub polygon: Vec<DVec2>,
    /// Vertex positions.
    pub points: Vec<DVec2>,
    /// Where each vertex lies.
    pub kinds: Vec<VertexKind>,
    /// The pieces, keyed by (smaller vertex, larger vertex).
    pub pieces: BTreeMap<(u32, u32), Piece>,
    /// What was done.
    pub stats: ArrangeStats,
    /// Vertices bucketed by cells of side `tol` (lookups only; results are sorted).
    grid: HashMap<(i64, i64), Vec<u32>>,
}

impl Arrangement {
    /// An arrangement holding only the face's corners.
    pub fn new(polygon: &[DVec2], tol: f64) -> Arrangement {
        let polygon: Vec<DVec2> = polygon.iter().map(|&p| flush_tiny(p)).collect();
        let mut arr = Arrangement {
            tol,
            polygon: polygon.clone(),
            points: Vec::new(),
            kinds: Vec::new(),
            pieces: BTreeMap::new(),
            stats: ArrangeStats::default(),
            grid: HashMap::new(),
        };
        for (i, &p) in polygon.iter().enumerate() {
            arr.push(p, VertexKind::Corner(i));
        }
        arr
    }

    /// Builds the pieces from constraint segments already clipped to the face: returns,
    /// per segment, its snapped endpoints, or `None` when it became shorter than the
    /// tolerance.
    pub fn build(&mut self, segments: &[(usize, DVec2, DVec2)]) -> Vec<Option<(u32, u32)>> {
        let mut list = self.border_segments();
        let mut fates = Vec::with_capacity(segments.len());
        for &(source, p, q) in segments {
            let fate = self.snap_segment(p, q);
            if let Some((a, b)) = fate {
                let piece = Piece {
                    side: None,
                    sources: vec![source],
                };
                list.push(Segment {
                    a,
                    b,
                    piece,
                    forced: Vec::new(),
                });
            }
            fates.push(fate);
        }
        self.resolve_crossings(&mut list, Snapping::Eps);
        let mut pieces = self.split_all(&list, Snapping::Eps);
        for round in 0..MAX_ARRANGEMENT_ROUNDS {
            let mut segs = pieces_to_segments(&pieces);
            let found = self.resolve_crossings(&mut segs, Snapping::Exact);
            if found == 0 {
                break;
            }
            self.stats.rounds = round + 1;
            pieces = self.split_all(&segs, Snapping::Exact);
        }
        self.stats.unresolved = self.crossing_pairs(&pieces_to_segments(&pieces)).len();
        self.pieces = pieces;
        fates
    }

    /// The face's sides as segments.
    fn border_segments(&self) -> Vec<Segment> {
        let n = self.polygon.len();
        (0..n)
            .map(|i| Segment {
                a: i as u32,
                b: ((i + 1) % n) as u32,
                piece: Piece {
                    side: Some(i),
                    sources: Vec::new(),
                },
                forced: Vec::new(),
            })
            .collect()
    }

    /// Snaps both endpoints; `None` if they merge or end up closer than the tolerance.
    fn snap_segment(&mut self, p: DVec2, q: DVec2) -> Option<(u32, u32)> {
        let a = self.snap(p);
        let b = self.snap(q);
        let (pa, pb) = (self.points[a as usize], self.points[b as usize]);
        (a != b && pa.distance(pb) >= self.tol).then_some((a, b))
    }

    /// The vertex a point stands for: an existing vertex within the tolerance (the
    /// nearest), else its projection on the border if it is within the tolerance of the
    /// border or outside the face, else a new interior vertex.
    pub fn snap(&mut self, p: DVec2) -> u32 {
        if let Some(v) = self.nearest_within(p) {
            self.stats.snapped_points += 1;
            return v;
        }
        match self.nearest_side(p) {
            Some((edge, t, q, dist)) if dist <= self.tol || !self.inside(p) => {
                self.stats.snapped_points += 1;
                match self.nearest_within(q) {
                    Some(v) => v,
                    None => self.push(q, VertexKind::Side { edge, t }),
                }
            }
            _ => self.push(p, VertexKind::Interior),
        }
    }

    /// Adds a vertex.
    fn push(&mut self, p: DVec2, kind: VertexKind) -> u32 {
        let p = flush_tiny(p);
        let id = self.points.len() as u32;
        self.points.push(p);
        self.kinds.push(kind);
        self.grid.entry(self.cell(p)).or_default().push(id);
        id
    }

    /// The grid cell of a point (float-to-int casts saturate).
    fn cell(&self, p: DVec2) -> (i64, i64) {
        ((p.x / self.tol).floor() as i64, (p.y / self.tol).floor() as i64)
    }

    /// The nearest vertex closer than the tolerance (ties: the lowest id).
    fn nearest_within(&self, p: DVec2) -> Option<u32> {
        self.nearest_where(p, |_| true)
    }

    /// The nearest vertex closer than the tolerance whose kind passes `keep`.
    fn nearest_where(&self, p: DVec2, keep: impl Fn(VertexKind) -> bool) -> Option<u32> {
        let (cx, cy) = self.cell(p);
        let mut best: Option<(f64, u32)> = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                let key = (cx.saturating_add(dx), cy.saturating_add(dy));
                for &v in self.grid.get(&key).map_or(&[][..], Vec::as_slice) {
                    let d = self.points[v as usize].distance(p);
                    if d < self.tol && keep(self.kinds[v as usize]) && best.is_none_or(|(bd, bv)| (d, v) < (bd, bv)) {
                        best = Some((d, v));
                    }
                }
            }
        }
        best.map(|(_, v)| v)
    }

    /// The nearest point of the border: (side, parameter, point, distance).
    fn nearest_side(&self, p: DVec2) -> Option<(usize, f64, DVec2, f64)> {
        let n = self.polygon.len();
        let mut best: Option<(usize, f64, DVec2, f64)> = None;
        for i in 0..n {
            let (a, b) = (self.polygon[i], self.polygon[(i + 1) % n]);
            let (t, q) = closest_on_segment(p, a, b);
            let d = q.distance(p);
            if best.is_none_or(|(_, _, _, bd)| d < bd) {
                best = Some((i, t, q, d));
            }
        }
        best
    }

    /// Whether a point is inside the (convex, counter-clockwise) face or on its border.
    fn inside(&self, p: DVec2) -> bool {
        let n = self.polygon.len();
        (0..n).all(|i| orient(self.polygon[i], self.polygon[(i + 1) % n], p) >= 0.0)
    }

    /// The vertex of side `side` a point on it stands for: an existing vertex of that side
    /// (its corners included) within the tolerance, else a new one. The border is never
    /// moved: only its own vertices split a side.
    fn snap_on_side(&mut self, p: DVec2, side: usize) -> u32 {
        let n = self.polygon.len();
        let (a, b) = (self.polygon[side % n], self.polygon[(side + 1) % n]);
        let (t, q) = closest_on_segment(p, a, b);
        let on_side = |kind: VertexKind| match kind {
            VertexKind::Corner(c) => c == side % n || c == (side + 1) % n,
            VertexKind::Side { edge, .. } => edge == side,
            VertexKind::Interior => false,
        };
        match self.nearest_where(q, on_side) {
            Some(v) => v,
            None => self.push(q, VertexKind::Side { edge: side, t }),
        }
    }

    /// A new vertex at the point of side `side` closest to `p`.
    fn push_on_side(&mut self, p: DVec2, side: usize) -> u32 {
        let n = self.polygon.len();
        let (t, q) = closest_on_segment(p, self.polygon[side % n], self.polygon[(side + 1) % n]);
        self.push(q, VertexKind::Side { edge: side, t })
    }

    /// Finds proper crossings between the segments, gives each one a vertex (on the side,
    /// when one of them is the border) and forces both segments through it. Returns the
    /// number found.
    fn resolve_crossings(&mut self, segs: &mut [Segment], snapping: Snapping) -> usize {
        let pairs = self.crossing_pairs(segs);
        for &(i, j) in &pairs {
            let (a, b) = (self.points[segs[i].a as usize], self.points[segs[i].b as usize]);
            let (c, d) = (self.points[segs[j].a as usize], self.points[segs[j].b as usize]);
            let x = crossing_point(a, b, c, d);
            let side = segs[i].piece.side.or(segs[j].piece.side);
            let w = match (side, snapping) {
                (Some(side), Snapping::Eps) => self.snap_on_side(x, side),
                (None, Snapping::Eps) => self.snap(x),
                (Some(side), Snapping::Exact) => self.push_on_side(x, side),
                (None, Snapping::Exact) => self.push(x, VertexKind::Interior),
            };
            segs[i].forced.push(w);
            segs[j].forced.push(w);
        }
        self.stats.crossings += pairs.len();
        pairs.len()
    }

    /// The pairs of segments that cross properly (interiors meet at one point), decided
    /// with exact orientation signs; segments sharing a vertex are skipped.
    fn crossing_pairs(&self, segs: &[Segment]) -> Vec<(usize, usize)> {
        let ends = |s: &Segment| (self.points[s.a as usize], self.points[s.b as usize]);
        let mut order: Vec<usize> = (0..segs.len()).collect();
        let min_x = |i: usize| {
            let (a, b) = ends(&segs[i]);
            a.x.min(b.x)
        };
        order.sort_by(|&i, &j| min_x(i).total_cmp(&min_x(j)).then(i.cmp(&j)));
        let mut pairs = Vec::new();
        for (k, &i) in order.iter().enumerate() {
            let (a, b) = ends(&segs[i]);
            let max_x = a.x.max(b.x);
            for &j in &order[k + 1..] {
                if min_x(j) > max_x {
                    break;
                }
                let s = &segs[j];
                let shared = [segs[i].a, segs[i].b].iter().any(|v| *v == s.a || *v == s.b);
                if shared || (segs[i].piece.side.is_some() && s.piece.side.is_some()) {
                    continue;
                }
                let (c, d) = ends(s);
                if properly_cross(a, b, c, d) {
                    pairs.push((i.min(j), i.max(j)));
                }
            }
        }
        pairs.sort_unstable();
        pairs
    }

    /// Splits every segment at the vertices it must pass through and at every vertex
    /// within the tolerance of it (for a side of the face, only at the vertices of that
    /// side: the border is not moved), merging pieces that join the same two vertices.
    fn split_all(&self, segs: &[Segment], snapping: Snapping) -> BTreeMap<(u32, u32), Piece> {
        let mut by_x: Vec<u32> = (0..self.points.len() as u32).collect();
        by_x.sort_by(|&i, &j| {
            self.points[i as usize]
                .x
                .total_cmp(&self.points[j as usize].x)
                .then(i.cmp(&j))
        });
        let mut pieces: BTreeMap<(u32, u32), Piece> = BTreeMap::new();
        for s in segs {
            let near = match snapping {
                Snapping::Eps => self.tol,
                Snapping::Exact => EXACT_NEAR.min(self.tol),
            };
            let chain = self.chain(s, &by_x, near);
            for w in chain.windows(2) {
                if w[0] == w[1] {
                    continue;
                }
                let entry = pieces.entry((w[0].min(w[1]), w[0].max(w[1]))).or_default();
                entry.side = entry.side.or(s.piece.side);
                entry.sources.extend_from_slice(&s.piece.sources);
            }
        }
        for piece in pieces.values_mut() {
            piece.sources.sort_unstable();
            piece.sources.dedup();
        }
        pieces
    }

    /// The vertices a segment passes through, in order from `a` to `b`: its forced
    /// vertices and those within `near` of it.
    fn chain(&self, s: &Segment, by_x: &[u32], near: f64) -> Vec<u32> {
        let (a, b) = (self.points[s.a as usize], self.points[s.b as usize]);
        let (lo, hi) = (a.x.min(b.x) - near, a.x.max(b.x) + near);
        let start = by_x.partition_point(|&v| self.points[v as usize].x < lo);
        let near = by_x[start..]
            .iter()
            .take_while(|&&v| self.points[v as usize].x <= hi)
            .copied()
            .filter(|&v| match (s.piece.side, self.kinds[v as usize]) {
                (Some(side), VertexKind::Side { edge, .. }) => edge == side,
                (Some(_), _) => false,
                (None, _) => true,
            })
            .filter(|&v| {
                let (t, q) = closest_on_segment(self.points[v as usize], a, b);
                t > 0.0 && t < 1.0 && q.distance(self.points[v as usize]) <= near
            });
        let inner = near.chain(s.forced.iter().copied()).filter(|&v| v != s.a && v != s.b);
        self.ordered_chain(s, a, b, inner)
    }

    /// `a`, the inner vertices sorted along `ab`, `b`. A vertex whose projection falls on
    /// an endpoint or beyond is left out: passing through it would fold the chain back.
    fn ordered_chain(&self, s: &Segment, a: DVec2, b: DVec2, inner: impl Iterator<Item = u32>) -> Vec<u32> {
        let mut inner: Vec<(f64, u32)> = inner
            .map(|v| (closest_on_segment(self.points[v as usize], a, b).0, v))
            .filter(|&(t, _)| t > 0.0 && t < 1.0)
            .collect();
        inner.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        inner.dedup_by_key(|x| x.1);
        let mut chain = Vec::with_capacity(inner.len() + 2);
        chain.push(s.a);
        chain.extend(inner.iter().map(|x| x.1));
        chain.push(s.b);
        chain
    }
}

/// The point with coordinates below spade's smallest accepted magnitude
/// (`spade::MIN_ALLOWED_VALUE`, 2⁻¹⁴²) set to zero: the face's frame is scaled to a size
/// of about 1 and the tolerance is at least 10⁻¹² of it, so the move is far below it.
fn flush_tiny(p: DVec2) -> DVec2 {
    let flush = |x: f64| if x.abs() < spade::MIN_ALLOWED_VALUE { 0.0 } else { x };
    DVec2::new(flush(p.x), flush(p.y))
}

/// The pieces as segments for a new round.
fn pieces_to_segments(pieces: &BTreeMap<(u32, u32), Piece>) -> Vec<Segment> {
    pieces
        .iter()
        .map(|(&(a, b), piece)| Segment {
            a,
            b,
            piece: piece.clone(),
            forced: Vec::new(),
        })
        .collect()
}

/// Clips a segment to a convex counter-clockwise polygon grown by `tol` on every side
/// (Cyrus–Beck). `None` if nothing is left.
pub(crate) fn clip_to_polygon(polygon: &[DVec2], p: DVec2, q: DVec2, tol: f64) -> Option<(DVec2, DVec2)> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let d = q - p;
    let n = polygon.len();
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let side = b - a;
        let len = side.length();
        if len.is_nan() || len <= 0.0 {
            continue;
        }
        let outward = DVec2::new(side.y, -side.x) / len;
        // Inside when outward·(p + t d − a) − tol ≤ 0.
        let f0 = outward.dot(p - a) - tol;
        let fd = outward.dot(d);
        if fd == 0.0 {
            if f0 > 0.0 {
                return None;
            }
        } else if fd > 0.0 {
            t1 = t1.min(-f0 / fd);
        } else {
            t0 = t0.max(-f0 / fd);
        }
        if t0 > t1 {
            return None;
        }
    }
    Some((p + d * t0, p + d * t1))
}

/// The parameter of the point of segment `ab` closest to `p`, and that point.
pub(crate) fn closest_on_segment(p: DVec2, a: DVec2, b: DVec2) -> (f64, DVec2) {
    let d = b - a;
    let len2 = d.length_squared();
    if len2.is_nan() || len2 <= 0.0 {
        return (0.0, a);
    }
    let t = ((p - a).dot(d) / len2).clamp(0.0, 1.0);
    (t, a + d * t)
}

/// The exact orientation sign of `(a, b, c)`: positive when counter-clockwise.
pub(crate) fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let coord = |p: DVec2| robust::Coord { x: p.x, y: p.y };
    robust::orient2d(coord(a), coord(b), coord(c))
}

/// Whether segments `ab` and `cd` cross at one point interior to both.
fn properly_cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    opposite(o1, o2) && opposite(o3, o4)
}

/// Whether two orientation values have strictly opposite signs (compared as signs, so
/// that tiny values cannot underflow to a zero product).
fn opposite(x: f64, y: f64) -> bool {
    (x > 0.0 && y < 0.0) || (x < 0.0 && y > 0.0)
}

/// The crossing point of two properly crossing segments. On `ab` it is
/// `a + (b − a)·o₃/(o₃ − o₄)` with the orientations of `a` and `b` against `cd`, which
/// have opposite signs, so the denominator does not cancel; likewise on `cd`. When the
/// segments cross at a grazing angle the position along them is ill-conditioned and the
/// two estimates differ; the one closer to the other segment is kept, so that the point
/// lies within both segments' extents.
fn crossing_point(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> DVec2 {
    let on = |a: DVec2, b: DVec2, c: DVec2, d: DVec2| {
        let (o3, o4) = (orient(c, d, a), orient(c, d, b));
        let t = (o3 / (o3 - o4)).clamp(0.0, 1.0);
        if t.is_finite() { a + (b - a) * t } else { (a + b) * 0.5 }
    };
    let (x, y) = (on(a, b, c, d), on(c, d, a, b));
    let miss = |p: DVec2, a: DVec2, b: DVec2| closest_on_segment(p, a, b).1.distance(p);
    if miss(y, a, b) < miss(x, c, d) { y } else { x }
}
