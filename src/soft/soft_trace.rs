//! The density of the quadric arcs' traces (§6.5) by the change of visible light: an
//! EsEE arc inside the penumbra ([`Boundary::Inner`]) is sampled, beyond the chord
//! tolerance of [`quadric_polyline`](super::quadric_polyline), until the visible
//! fraction of the light changes by at most [`QUADRIC_FRACTION_STEP`] between
//! consecutive points, so that the mesh's vertices along it (whose colours are
//! interpolated across the triangles) follow the light as well as the curve.
//!
//! Arcs bounding the umbra or the lit region are not refined this way: the fraction is
//! 0 (or 1) all along them, the value of the side they bound.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use glam::DVec3;
use rayon::prelude::*;

use super::soft_esee::{ESEE_MAX_TRACE_POINTS, esee_trace};
use super::soft_graph::{Boundary, SoftArc, SoftGraph, SwathKind};
use super::soft_light::AreaLight;
use super::soft_quadric::{QuadricPolyline, trace_point};
use crate::scene::{Element, FaceId, Scene};
use crate::shadows::face_plane;
use crate::stabbing::Generator;

/// The largest change of the visible fraction of the light between consecutive points
/// of an inner EsEE arc's trace: an eighth of the light. The vertex fractions are
/// sampled on [`VERTEX_SAMPLES_PER_SIDE`](super::VERTEX_SAMPLES_PER_SIDE)² sub-triangles
/// per triangle of the light's fan (32 samples for a quad, a step of 1/32), so a change
/// of 1/8 is four sample steps: a real change of the light, not the samples' noise.
pub const QUADRIC_FRACTION_STEP: f64 = 0.125;

/// A piece of a trace between two of its points, with the change of the fraction
/// across it.
struct Step {
    s: [f64; 2],
    ends: [(DVec3, f64); 2],
}

impl Step {
    fn change(&self) -> f64 {
        (self.ends[1].1 - self.ends[0].1).abs()
    }
}

impl PartialEq for Step {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Step {}
impl PartialOrd for Step {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Step {
    /// Largest change first, then the smallest parameter (deterministic).
    fn cmp(&self, o: &Self) -> Ordering {
        self.change().total_cmp(&o.change()).then(o.s[0].total_cmp(&self.s[0]))
    }
}

/// `poly` refined by halving (in the light-edge parameter) the piece of largest change
/// of `value` until every change is at most `step` or the polyline has `max_points`
/// points (`capped`, as [`quadric_polyline`](super::quadric_polyline) does); `trace`
/// gives the point at a parameter. Halving a piece of a conic arc keeps each chord
/// within the tolerance the piece met. Deterministic; the input's points are kept.
#[must_use]
pub fn refine_by_value(
    poly: &QuadricPolyline,
    trace: impl Fn(f64) -> Option<DVec3>,
    value: impl Fn(DVec3) -> f64,
    step: f64,
    max_points: usize,
) -> QuadricPolyline {
    let ends: Vec<(DVec3, f64)> = poly.points.iter().map(|&p| (p, value(p))).collect();
    let mut heap: BinaryHeap<Step> = (1..ends.len().min(poly.params.len()))
        .map(|i| Step {
            s: [poly.params[i - 1], poly.params[i]],
            ends: [ends[i - 1], ends[i]],
        })
        .collect();
    let (mut done, mut count, mut capped) = (Vec::new(), poly.points.len(), poly.capped);
    while let Some(p) = heap.pop() {
        if p.change() <= step {
            done.push(p);
            continue;
        }
        let mid = 0.5 * (p.s[0] + p.s[1]);
        let room = count < max_points && p.s[0] < mid && mid < p.s[1];
        match trace(mid).filter(|_| room) {
            Some(m) => {
                let mid_end = (m, value(m));
                heap.push(Step {
                    s: [p.s[0], mid],
                    ends: [p.ends[0], mid_end],
                });
                heap.push(Step {
                    s: [mid, p.s[1]],
                    ends: [mid_end, p.ends[1]],
                });
                count += 1;
            }
            None => {
                capped = true;
                done.push(p);
            }
        }
    }
    if done.is_empty() {
        return poly.clone();
    }
    done.sort_by(|a, b| a.s[0].total_cmp(&b.s[0]));
    let mut points: Vec<DVec3> = done.iter().map(|p| p.ends[0].0).collect();
    points.extend(done.last().map(|p| p.ends[1].0));
    let mut params: Vec<f64> = done.iter().map(|p| p.s[0]).collect();
    params.extend(done.last().map(|p| p.s[1]));
    QuadricPolyline { points, params, capped }
}

/// Refines the trace of every inner EsEE arc of `graph` ([`refine_by_value`] with the
/// visible fraction `fraction` at a point of a face, [`QUADRIC_FRACTION_STEP`], at most
/// [`ESEE_MAX_TRACE_POINTS`] points). Returns the number of points added. Parallel over
/// arcs; the result is the same for any thread count.
pub fn refine_inner_traces(
    scene: &Scene,
    light: &AreaLight,
    graph: &mut SoftGraph,
    eps: f64,
    fraction: &(dyn Fn(FaceId, DVec3) -> f64 + Sync),
) -> usize {
    let added: Vec<usize> = graph
        .arcs
        .par_iter_mut()
        .filter(|a| a.kind == SwathKind::EsEE && a.boundary == Some(Boundary::Inner))
        .map(|a| refine_arc(scene, light, a, eps, fraction))
        .collect();
    added.into_iter().sum()
}

/// Refines one arc's samples; the points added.
fn refine_arc(
    scene: &Scene,
    light: &AreaLight,
    arc: &mut SoftArc,
    eps: f64,
    fraction: &(dyn Fn(FaceId, DVec3) -> f64 + Sync),
) -> usize {
    let (Some(poly), Element::Face(f)) = (esee_trace(scene, light, arc, eps), arc.receiver) else {
        return 0;
    };
    let [Generator::LightEdge(j), Generator::Edge(x), Generator::Edge(y)] = arc.swath[..] else {
        return 0;
    };
    let (es, e1, e2) = (light.edge(j as usize), scene.edge_points(x), scene.edge_points(y));
    let plane = face_plane(scene, f);
    let trace = |s: f64| trace_point(es, e1, e2, s, plane);
    let refined = refine_by_value(
        &poly,
        trace,
        |p| fraction(f, p),
        QUADRIC_FRACTION_STEP,
        ESEE_MAX_TRACE_POINTS,
    );
    let added = refined.points.len().saturating_sub(poly.points.len());
    arc.samples = refined.points;
    added
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A straight "trace" along x with a value that jumps: the refinement puts points
    /// until each step of the value is at most the bound, keeps the input's points, and
    /// stops at the cap.
    #[test]
    fn refinement_bounds_the_change_and_keeps_the_points() {
        let poly = QuadricPolyline {
            points: vec![DVec3::ZERO, DVec3::new(0.5, 0.0, 0.0), DVec3::X],
            params: vec![0.0, 0.5, 1.0],
            capped: false,
        };
        let trace = |s: f64| Some(DVec3::new(s, 0.0, 0.0));
        let value = |p: DVec3| (4.0 * p.x).clamp(0.0, 1.0);
        let r = refine_by_value(&poly, trace, value, 0.125, 64);
        assert!(!r.capped);
        assert_eq!(r.points.len(), r.params.len());
        for w in r.points.windows(2) {
            assert!(w[0].x < w[1].x);
            assert!((value(w[1]) - value(w[0])).abs() <= 0.125, "{w:?}");
        }
        for p in &poly.points {
            assert!(r.points.contains(p));
        }
        // Only [0, 0.25] changes: 8 steps of 1/32 there, none added past 0.5.
        assert_eq!(r.points.iter().filter(|p| p.x > 0.5).count(), 1);
        let capped = refine_by_value(&poly, trace, value, 0.125, 5);
        assert!(capped.capped);
        assert_eq!(capped.points.len(), 5);
    }

    /// A value that no halving can smooth (a step at an irrational parameter) stops at
    /// the cap instead of looping, and a trace that is undefined at a midpoint stops
    /// that piece.
    #[test]
    fn refinement_stops_at_a_jump_and_an_undefined_trace() {
        let poly = QuadricPolyline {
            points: vec![DVec3::ZERO, DVec3::X],
            params: vec![0.0, 1.0],
            capped: false,
        };
        let jump = |p: DVec3| {
            if p.x < std::f64::consts::FRAC_1_SQRT_2 {
                0.0
            } else {
                1.0
            }
        };
        let r = refine_by_value(&poly, |s| Some(DVec3::new(s, 0.0, 0.0)), jump, 0.125, 20);
        assert!(r.capped && r.points.len() == 20);
        let r = refine_by_value(&poly, |_| None, jump, 0.125, 20);
        assert!(r.capped && r.points.len() == 2);
    }
}
