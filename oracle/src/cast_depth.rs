//! Definition 14: the depth of the elements a fat ray meets, and the walk
//! order along it (§5.1, "ESL Casting", "BlockerFan", fig. 5.3–5.4).
//!
//! Every parameter is rational. The pad `π = ε / |r|` is irrational but the
//! same for every element of one line, so every comparison that involves it
//! is made exactly on squares (see [`Pad`]).

use std::collections::BTreeSet;

use rug::Rational;

use crate::distance::{point_line_dist2_exact, segment_line_dist2_exact};
use crate::exact_number::{V3, cross, dot, newell, sub};
use crate::face_hit::{FaceHit, face_hit_exact};
use crate::line::ExactLine;
use crate::mesh::{ExactMesh, cycle_edges};

/// A mesh element met by a fat ray (definition 14).
///
/// The derived order is the tie order of the walk: vertices before edges
/// before faces, then by id (an edge by its endpoint pair, smaller first).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Elem {
    /// A mesh vertex, by index in `Mesh::vertices`.
    Vertex(u32),
    /// A mesh edge, by its endpoints, smaller id first.
    Edge(u32, u32),
    /// A mesh face, by index in `Mesh::faces`.
    Face(u32),
}

/// The depth parameters of definition 14, before padding: the interval is
/// `[lo − π, hi + π]`, the contact is `c`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Depth {
    pub(crate) lo: Rational,
    pub(crate) hi: Rational,
    pub(crate) c: Rational,
}

impl Depth {
    fn at(x: Rational) -> Self {
        Self {
            lo: x.clone(),
            hi: x.clone(),
            c: x,
        }
    }
}

/// An element within ε of the line, with its depth; `hit` is the face hit
/// (definition 9) of a face, `None` for a vertex or an edge.
#[derive(Clone, Debug)]
pub(crate) struct Met {
    pub(crate) elem: Elem,
    pub(crate) depth: Depth,
    pub(crate) hit: Option<FaceHit>,
}

/// The pad `π = ε / |r|`, held as `r·r` and `ε²` for exact comparisons.
pub(crate) struct Pad {
    rr: Rational,
    eps2: Rational,
}

impl Pad {
    pub(crate) fn new(line: &ExactLine, eps2: &Rational) -> Self {
        Self {
            rr: dot(&line.r, &line.r),
            eps2: eps2.clone(),
        }
    }

    /// `x ≤ k·π`, for `x ≥ 0` and `k > 0`: `x²·(r·r) ≤ k²ε²`.
    fn within(&self, x: &Rational, k: u32) -> bool {
        Rational::from(x * x) * &self.rr <= Rational::from(&self.eps2 * (k * k))
    }

    /// The half-line condition `hi + π ≥ 0`.
    pub(crate) fn on_half_line(&self, hi: &Rational) -> bool {
        !hi.is_negative() || self.within(hi, 1)
    }

    /// Whether the interval ending at `end + π` ends before the one starting
    /// at `start − π`: `start − end > 2π`.
    pub(crate) fn ends_before(&self, end: &Rational, start: &Rational) -> bool {
        *start > *end && !self.within(&Rational::from(start - end), 2)
    }

    /// `c < 1 − π`: farther than ε before the point of parameter 1.
    pub(crate) fn before_end(&self, c: &Rational) -> bool {
        let gap = Rational::from(1) - c;
        gap.is_positive() && !self.within(&gap, 1)
    }
}

/// `λ(p) = (p − o)·r / (r·r)`.
pub(crate) fn param(p: &V3, l: &ExactLine) -> Rational {
    dot(&sub(p, &l.o), &l.r) / dot(&l.r, &l.r)
}

/// The unique undirected edges of the mesh, smaller id first, sorted.
pub(crate) fn mesh_edge_set(em: &ExactMesh<'_>) -> BTreeSet<(u32, u32)> {
    em.faces().flat_map(|(_, c)| cycle_edges(c)).collect()
}

/// Definition 14: every element within ε of `l` whose padded interval meets
/// the half-line (`hi + π ≥ 0`), in walk order (`lo`, then [`Elem`] order), but the
/// faces `skip` (increasing).
pub(crate) fn met_elements(em: &ExactMesh<'_>, l: &ExactLine, eps2: &Rational, skip: &[u32]) -> Vec<Met> {
    let mut met: Vec<Met> = Vec::new();
    for (v, p) in (0u32..).zip(&em.points) {
        if point_line_dist2_exact(p, l) <= *eps2 {
            met.push(plain(Elem::Vertex(v), Depth::at(param(p, l))));
        }
    }
    for (a, b) in mesh_edge_set(em) {
        let (pa, pb) = (em.point(a), em.point(b));
        if segment_line_dist2_exact(pa, pb, l) <= *eps2 {
            met.push(plain(Elem::Edge(a, b), Depth::at(edge_param(pa, pb, l))));
        }
    }
    for (f, cycle) in em.faces().filter(|(f, _)| skip.binary_search(f).is_err()) {
        let pts = em.face_points(cycle);
        let hit = face_hit_exact(&pts, l, eps2);
        if hit != FaceHit::No {
            let depth = face_depth(&pts, hit, l);
            met.push(Met {
                elem: Elem::Face(f),
                depth,
                hit: Some(hit),
            });
        }
    }
    let pad = Pad::new(l, eps2);
    met.retain(|m| pad.on_half_line(&m.depth.hi));
    met.sort_by(|x, y| x.depth.lo.cmp(&y.depth.lo).then(x.elem.cmp(&y.elem)));
    met
}

fn plain(elem: Elem, depth: Depth) -> Met {
    Met { elem, depth, hit: None }
}

/// The parameter of the point of `[a, b]` nearest ℓ: `a + s(b − a)` with `s`
/// the clamped minimiser of definition 8; for a segment parallel to ℓ (or
/// reduced to a point), the smaller endpoint parameter.
pub(crate) fn edge_param(a: &V3, b: &V3, l: &ExactLine) -> Rational {
    let (la, lb) = (param(a, l), param(b, l));
    let w = cross(&sub(a, &l.o), &l.r);
    let m = cross(&sub(b, a), &l.r);
    let mm = dot(&m, &m);
    if mm.is_zero() {
        return la.min(lb);
    }
    let s = (-dot(&w, &m) / mm).clamp(&Rational::from(0), &Rational::from(1));
    let step = Rational::from(&lb - &la) * s;
    la + step
}

/// Where ℓ crosses the plane through `p0` with the Newell normal `n`:
/// `n·(p0 − o) / n·r`, or `None` when `n·r = 0`.
fn plane_crossing(pts: &[&V3], l: &ExactLine) -> Option<Rational> {
    let n = newell(pts);
    let nr = dot(&n, &l.r);
    if nr.is_zero() {
        return None;
    }
    Some(dot(&n, &sub(pts[0], &l.o)) / nr)
}

/// Definition 14 for a face with a non-`No` hit. A `Full` face whose
/// Newell normal is orthogonal to `r` (only possible for a non-planar or
/// degenerate face) takes the vertex-range rule of the other hits.
fn face_depth(pts: &[&V3], hit: FaceHit, l: &ExactLine) -> Depth {
    let params: Vec<Rational> = pts.iter().map(|p| param(p, l)).collect();
    let crossing = plane_crossing(pts, l);
    if let (FaceHit::Full, Some(x)) = (hit, &crossing) {
        return Depth::at(x.clone());
    }
    let lo = params.iter().min().cloned().unwrap_or_default();
    let hi = params.iter().max().cloned().unwrap_or_default();
    let c = match crossing {
        Some(x) => x.clamp(&lo, &hi),
        None => Rational::from(&lo + &hi) / 2u32,
    };
    Depth { lo, hi, c }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact_number::point;
    use crate::line::Line;

    fn line(o: [f64; 3], t: [f64; 3]) -> ExactLine {
        ExactLine::new(Line::new(o, t)).expect("valid")
    }

    fn q(n: i32, d: u32) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn parameters_of_points_and_edges() {
        let l = line([0.0, 0.0, 0.0], [0.0, 0.0, 2.0]);
        let p = |x: [f64; 3]| point(x).expect("finite");
        assert_eq!(param(&p([5.0, 1.0, 3.0]), &l), q(3, 2));
        // Crossing edge: nearest point at z = 1 (s = 1/2).
        let (a, b) = (p([-1.0, 0.5, 0.0]), p([1.0, 0.5, 2.0]));
        assert_eq!(edge_param(&a, &b, &l), q(1, 2));
        // Clamped: nearest point is the endpoint a.
        let (a, b) = (p([1.0, 0.0, 4.0]), p([3.0, 0.0, -4.0]));
        assert_eq!(edge_param(&a, &b, &l), Rational::from(2));
        // Parallel: the endpoint of smaller parameter.
        let (a, b) = (p([0.1, 0.0, 6.0]), p([0.1, 0.0, -2.0]));
        assert_eq!(edge_param(&a, &b, &l), Rational::from(-1));
    }

    #[test]
    fn face_depths() {
        let l = line([0.25, 0.25, 4.0], [0.25, 0.25, 0.0]);
        let pts: Vec<V3> = [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.0, 1.0, 3.0]]
            .iter()
            .map(|&x| point(x).expect("finite"))
            .collect();
        let refs: Vec<&V3> = pts.iter().collect();
        // The plane z = 1 + 2y meets the line at z = 3/2.
        let full = face_depth(&refs, FaceHit::Full, &l);
        assert_eq!(full, Depth::at(q(5, 8)));
        let special = face_depth(&refs, FaceHit::Special, &l);
        assert_eq!((special.lo, special.hi, special.c), (q(1, 4), q(3, 4), q(5, 8)));
    }

    #[test]
    fn pad_comparisons_are_exact() {
        // |r| = 2 and ε = 1/2: π = 1/4.
        let l = line([0.0; 3], [0.0, 0.0, 2.0]);
        let pad = Pad::new(&l, &q(1, 4));
        assert!(pad.on_half_line(&q(-1, 4)));
        assert!(!pad.on_half_line(&q(-257, 1024)));
        assert!(!pad.ends_before(&Rational::from(1), &q(3, 2)));
        assert!(pad.ends_before(&Rational::from(1), &q(1537, 1024)));
        assert!(!pad.ends_before(&Rational::from(2), &Rational::from(1)));
        assert!(pad.before_end(&(q(3, 4) - q(1, 1024))));
        assert!(!pad.before_end(&q(3, 4)));
    }
}
