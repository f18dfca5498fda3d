//! Repairs applied by the OBJ loader, each one reported (never silent): repeated
//! consecutive vertices are collapsed, pinched faces (a vertex visited twice) are split
//! into simple loops, faces with (numerically) no area are dropped, non-planar convex
//! faces are fanned and non-convex faces are ear-clipped in their best-fit plane.
//! [`Scene::from_faces`](super::Scene::from_faces) applies none of these.

use super::geometry::{Plane, ear_clip, is_convex, newell_normal, size};
use glam::DVec3;
use serde::Serialize;
use std::fmt;

/// Default of [`LoadOptions::nonplanar_tolerance`](super::LoadOptions): a face is
/// non-planar when a vertex is farther than this fraction of the face's size (its
/// bounding-box diagonal) from its best-fit plane. f64 noise is ~10⁻¹⁶ and data written
/// with 7 significant digits ~10⁻⁷; the Cornell box's left wall is off by 1.02·10⁻³ (0.80 mm over 783 mm).
/// At 10⁻⁶ even a face as large as the scene stays within ε/10 of a plane at the
/// default ε ([`DEFAULT_EPS_FRACTION`](super::DEFAULT_EPS_FRACTION)).
pub const NONPLANAR_REL_TOLERANCE: f64 = 1e-6;

/// Default of [`LoadOptions::degenerate_tolerance`](super::LoadOptions): a face is
/// degenerate (dropped) when twice its area is below this fraction of its size squared,
/// i.e. when its width is at the rounding level of its own coordinates.
pub const DEGENERATE_REL_TOLERANCE: f64 = 1e-12;

/// Default of [`LoadOptions::convexity_tolerance`](super::LoadOptions): a corner is
/// reflex when the sine of its clockwise turn exceeds this (collinear corners with
/// rounding noise stay convex).
pub const CONVEXITY_TOLERANCE: f64 = 1e-12;

/// The kinds of repair of [`Repair`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RepairKind {
    /// Repeated consecutive vertices were collapsed (`measure`: how many were removed).
    RepeatedVertices,
    /// A face visiting a vertex twice was split there (`measure`: the number of loops).
    Pinched,
    /// A face with no area was dropped (`measure`: twice its area over its size squared).
    Degenerate,
    /// A non-planar convex face was fanned into triangles (`measure`: its deviation
    /// from its best-fit plane over its size).
    NonPlanar,
    /// A non-convex face was ear-clipped in its best-fit plane (`measure`: its
    /// deviation from that plane over its size).
    NonConvex,
}

impl fmt::Display for RepairKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RepairKind::RepeatedVertices => "repeated consecutive vertices collapsed",
            RepairKind::Pinched => "pinched face split at its repeated vertex",
            RepairKind::Degenerate => "face without area dropped",
            RepairKind::NonPlanar => "non-planar face fanned into triangles",
            RepairKind::NonConvex => "non-convex face ear-clipped",
        })
    }
}

/// One repair made by the loader.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Repair {
    /// The OBJ line of the face.
    pub line: usize,
    /// The index of the face's object in [`Scene::objects`](super::Scene::objects).
    pub object: usize,
    /// What was done.
    pub kind: RepairKind,
    /// The number of vertices of the face (or loop) repaired.
    pub arity: usize,
    /// A measure of the defect (see [`RepairKind`]).
    pub measure: f64,
    /// The number of faces it became (0 when dropped).
    pub faces_out: usize,
}

/// The tolerances of the repair pass.
#[derive(Clone, Copy, Debug)]
pub(super) struct Tolerances {
    pub nonplanar: f64,
    pub degenerate: f64,
    pub convexity: f64,
}

/// A repair event before it is given its line and object.
pub(super) type Event = (RepairKind, usize, f64, usize);

/// Repairs one face: appends the resulting faces to `out` and what was done to `events`.
pub(super) fn repair_face(
    points: &[DVec3],
    face: &[u32],
    tol: Tolerances,
    out: &mut Vec<Vec<u32>>,
    events: &mut Vec<Event>,
) {
    let loop_ = collapse_repeats(face);
    if loop_.len() < face.len() {
        events.push((
            RepairKind::RepeatedVertices,
            face.len(),
            (face.len() - loop_.len()) as f64,
            1,
        ));
    }
    if loop_.len() < 3 {
        events.push((RepairKind::Degenerate, loop_.len(), 0.0, 0));
        return;
    }
    if let Some((i, j)) = first_pinch(&loop_) {
        let inner = loop_[i..j].to_vec();
        let outer: Vec<u32> = loop_[j..].iter().chain(&loop_[..i]).copied().collect();
        events.push((RepairKind::Pinched, loop_.len(), 2.0, 2));
        repair_face(points, &inner, tol, out, events);
        repair_face(points, &outer, tol, out, events);
        return;
    }
    repair_simple(points, loop_, tol, out, events);
}

/// The face without repeated consecutive vertices (cyclically).
fn collapse_repeats(face: &[u32]) -> Vec<u32> {
    let mut loop_: Vec<u32> = Vec::with_capacity(face.len());
    for &v in face {
        if loop_.last() != Some(&v) {
            loop_.push(v);
        }
    }
    while loop_.len() > 1 && loop_.first() == loop_.last() {
        loop_.pop();
    }
    loop_
}

/// The first pair of positions `i < j` holding the same vertex.
fn first_pinch(loop_: &[u32]) -> Option<(usize, usize)> {
    (1..loop_.len()).find_map(|j| loop_[..j].iter().position(|&v| v == loop_[j]).map(|i| (i, j)))
}

/// Repairs a loop of pairwise distinct vertices: drop, keep, fan or ear-clip.
fn repair_simple(points: &[DVec3], loop_: Vec<u32>, tol: Tolerances, out: &mut Vec<Vec<u32>>, events: &mut Vec<Event>) {
    let pts: Vec<DVec3> = loop_.iter().map(|&v| points[v as usize]).collect();
    let s = size(&pts);
    let area2 = newell_normal(&pts).length();
    if area2 <= tol.degenerate * s * s {
        events.push((
            RepairKind::Degenerate,
            loop_.len(),
            if s > 0.0 { area2 / (s * s) } else { 0.0 },
            0,
        ));
        return;
    }
    if loop_.len() == 3 {
        out.push(loop_);
        return;
    }
    let plane = Plane::of_polygon(&pts);
    let deviation = plane.deviation(&pts) / s;
    let convex = is_convex(&plane.project(&pts), tol.convexity);
    let triangles = match (convex, deviation > tol.nonplanar) {
        (true, false) => {
            out.push(loop_);
            return;
        }
        (true, true) => fan(&pts, tol).map(|t| (RepairKind::NonPlanar, t)),
        (false, _) => None,
    };
    let (kind, triangles) = triangles.unwrap_or_else(|| (RepairKind::NonConvex, ear_clip(&plane.project(&pts))));
    let before = out.len();
    for t in triangles {
        let tri: Vec<u32> = t.iter().map(|&k| loop_[k]).collect();
        repair_simple(points, tri, tol, out, events);
    }
    events.push((kind, loop_.len(), deviation, out.len() - before));
}

/// A fan from the first corner whose triangles all have area, if there is one.
fn fan(pts: &[DVec3], tol: Tolerances) -> Option<Vec<[usize; 3]>> {
    let n = pts.len();
    let s = size(pts);
    (0..n).find_map(|apex| {
        let tris: Vec<[usize; 3]> = (1..n - 1).map(|i| [apex, (apex + i) % n, (apex + i + 1) % n]).collect();
        let ok = tris.iter().all(|t| {
            let a2 = (pts[t[1]] - pts[t[0]]).cross(pts[t[2]] - pts[t[0]]).length();
            a2 > tol.degenerate * s * s
        });
        ok.then_some(tris)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOL: Tolerances = Tolerances {
        nonplanar: NONPLANAR_REL_TOLERANCE,
        degenerate: DEGENERATE_REL_TOLERANCE,
        convexity: CONVEXITY_TOLERANCE,
    };

    fn run(points: &[DVec3], face: &[u32]) -> (Vec<Vec<u32>>, Vec<RepairKind>) {
        let (mut out, mut events) = (Vec::new(), Vec::new());
        repair_face(points, face, TOL, &mut out, &mut events);
        (out, events.into_iter().map(|e| e.0).collect())
    }

    fn square() -> Vec<DVec3> {
        [(0., 0., 0.), (1., 0., 0.), (1., 1., 0.), (0., 1., 0.), (0.3, 0.3, 0.)]
            .map(DVec3::from)
            .to_vec()
    }

    #[test]
    fn planar_convex_faces_are_kept() {
        assert_eq!(run(&square(), &[0, 1, 2, 3]), (vec![vec![0, 1, 2, 3]], vec![]));
    }

    #[test]
    fn repeats_are_collapsed_and_empty_loops_dropped() {
        assert_eq!(run(&square(), &[0, 1, 1, 2, 3, 0]).0, vec![vec![0, 1, 2, 3]]);
        let (out, kinds) = run(&square(), &[0, 1, 1, 0]);
        assert!(out.is_empty());
        assert_eq!(kinds, vec![RepairKind::RepeatedVertices, RepairKind::Degenerate]);
    }

    #[test]
    fn pinched_faces_are_split() {
        let (out, kinds) = run(&square(), &[0, 1, 4, 2, 3, 4]);
        assert_eq!(out.len(), 2);
        assert_eq!(kinds[0], RepairKind::Pinched);
    }

    #[test]
    fn non_convex_faces_are_ear_clipped() {
        let (out, kinds) = run(&square(), &[0, 1, 4, 3]);
        assert!(out.iter().all(|t| t.len() == 3));
        assert_eq!(out.len(), 2);
        assert_eq!(kinds, vec![RepairKind::NonConvex]);
    }

    #[test]
    fn collinear_faces_are_dropped() {
        let pts = [(0., 0., 0.), (1., 0., 0.), (2., 0., 0.)].map(DVec3::from);
        assert_eq!(run(&pts, &[0, 1, 2]).1, vec![RepairKind::Degenerate]);
    }
}
