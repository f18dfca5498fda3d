//! Where the sub-swaths meet their receivers (§6.5 "compute swath-face intersections"):
//! each arc's segment on its receiver face, between the points where the swath lines
//! through its two ends cross the face's plane.

use glam::DVec3;

use super::shadow_graph::Arc;
use crate::lines::Line;
use crate::scene::{Element, FaceId, Scene};
use crate::stabbing::Light;

/// The plane of a face: its first vertex and its Newell normal (computed relative to
/// the first vertex, for precision).
#[must_use]
pub fn face_plane(scene: &Scene, f: FaceId) -> (DVec3, DVec3) {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let p0 = pts.first().copied().unwrap_or(DVec3::ZERO);
    let mut n = DVec3::ZERO;
    for i in 0..pts.len() {
        let (a, b) = (pts[i] - p0, pts[(i + 1) % pts.len()] - p0);
        n += a.cross(b);
    }
    (p0, n)
}

/// Where `line` crosses the plane `(p0, n)`, if it is not parallel to it.
#[must_use]
pub fn line_plane(line: Line, (p0, n): (DVec3, DVec3)) -> Option<DVec3> {
    let den = n.dot(line.dir());
    if den == 0.0 || !den.is_finite() {
        return None;
    }
    let t = n.dot(p0 - line.origin) / den;
    let p = line.origin + line.dir() * t;
    p.is_finite().then_some(p)
}

/// The swath line of `arc` at parameter `s` along its edge.
#[must_use]
pub fn swath_line(scene: &Scene, light: Light, arc: &Arc, s: f64) -> Line {
    let [a, b] = scene.edge_points(arc.edge);
    light.ray_to(scene, a + (b - a) * s)
}

/// The segment of `arc` on its receiver face: the two ends' swath lines crossed with
/// the face's plane. `None` when the receiver is not a face or a line is parallel to it.
#[must_use]
pub fn arc_segment(scene: &Scene, light: Light, arc: &Arc) -> Option<(FaceId, [DVec3; 2])> {
    let Element::Face(f) = arc.receiver else {
        return None;
    };
    let plane = face_plane(scene, f);
    let p = line_plane(swath_line(scene, light, arc, arc.span[0]), plane)?;
    let q = line_plane(swath_line(scene, light, arc, arc.span[1]), plane)?;
    Some((f, [p, q]))
}
