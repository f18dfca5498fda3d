//! Receivers in contact (§6.2, §6.5): a sub-swath whose midline is blocked by an edge or a
//! vertex none of whose own faces faces the light (the bottom edge of a block standing on
//! a floor, reached by lines that graze the block's back side within ε) has no face of
//! its receiver to be drawn on, yet at this ε it lands on the floor: the element lies on
//! the floor within ε, a contact i-edge or i-vertex of the i-mesh (§6.2). The boundary
//! is drawn on the faces its receiver lies on, which the fat midline touches there.

use std::ops::ControlFlow;

use glam::DVec3;

use super::shadow_receiver::face_plane;
use super::shadow_shade::faces_away;
use crate::casting::{Blocker, HitSource};
use crate::kernel::EPS_TEST_ETA;
use crate::lines::Line;
use crate::scene::{Element, FaceId, Scene, polygon_distance};
use crate::stabbing::Light;

/// How far past the blocking contact, in ε along the line, the hits are searched for a
/// face the receiver lies on. The blocking contact is within ε of the receiver, the
/// receiver within ε(1 + η) of the face, so the face is within 2ε(1 + η) of the line
/// at the blocker's depth and its ε-hit interval starts before that depth plus
/// 2ε(1 + η) along a line that crosses it at 30° or more; 4ε leaves a margin for
/// steeper approaches (a face met at a grazing angle starts its interval earlier).
pub const CONTACT_DEPTH_EPS: f64 = 4.0;

/// The light-facing faces that the receiver of a blocked line lies on (§6.2 contacts),
/// when none of the receiver's own faces faces the light: every face the fat `line`
/// hits up to [`CONTACT_DEPTH_EPS`]·ε past the blocking contact that holds the
/// receiver (a vertex, or both endpoints of an edge) within ε(1 + η) of its plane, with
/// the blocking point within 2ε(1 + η) of its polygon. Empty for a face receiver, for
/// an element with a light-facing face, and when no such face exists.
pub(crate) fn contact_faces<H>(
    scene: &Scene,
    hits: &H,
    light: Light,
    line: Line,
    blocker: &Blocker,
    eps: f64,
) -> Vec<FaceId>
where
    H: HitSource + ?Sized,
{
    let (own, points): (&[FaceId], Vec<DVec3>) = match blocker.element {
        Element::Face(_) => return Vec::new(),
        Element::Edge(e) => (scene.edge_faces(e), scene.edge_points(e).to_vec()),
        Element::Vertex(v) => (scene.vertex_faces(v), vec![scene.vertex(v)]),
    };
    if own.iter().any(|&f| !faces_away(scene, f, light, eps)) {
        return Vec::new();
    }
    let until = blocker.t + CONTACT_DEPTH_EPS * eps / line.dir().length();
    let mut out = Vec::new();
    hits.for_each_hit(line, eps, &mut |h| {
        if h.lo > until {
            return ControlFlow::Break(());
        }
        if let Element::Face(f) = h.element
            && !own.contains(&f)
            && !faces_away(scene, f, light, eps)
            && lies_on(scene, f, &points, blocker.point, eps)
        {
            out.push(f);
        }
        ControlFlow::Continue(())
    });
    out.sort_unstable();
    out.dedup();
    out
}

/// Whether the element with `points` lies on face `f` within ε(1 + η) (§6.2 contact: its
/// points within that distance of the plane) at `at` (within 2ε(1 + η) of the polygon).
fn lies_on(scene: &Scene, f: FaceId, points: &[DVec3], at: DVec3, eps: f64) -> bool {
    let (p0, n) = face_plane(scene, f);
    let len = n.length();
    if len == 0.0 || !len.is_finite() {
        return false;
    }
    let wide = eps * (1.0 + EPS_TEST_ETA);
    let plane = |p: DVec3| (p - p0).dot(n).abs() / len;
    points.iter().all(|&p| plane(p) <= wide)
        && polygon_distance(&scene.face_points(f).collect::<Vec<_>>(), n, at) <= 2.0 * wide
}
