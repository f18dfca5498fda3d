//! Receivers met at a grazing angle (§6.5 "compute swath–face intersections"): a
//! sub-swath whose midline is valid and that nothing blocks may still cross a face that
//! faces the light, deep inside its polygon, at so small an angle that the fat ray is
//! within ε of the face's border along the line (a special hit, fig. 4.6, which alone
//! closes no BlockerFan). The fat ray passes, but the swath surface meets that face,
//! and so do the shadow boundaries of the lines on either side of it: the face, lit on
//! one side of the swath and in shadow on the other, is the sub-swath's receiver.

use std::ops::ControlFlow;

use glam::DVec3;

use super::shadow_receiver::{face_plane, line_plane};
use super::shadow_shade::faces_away;
use crate::casting::HitSource;
use crate::kernel::EPS_TEST_ETA;
use crate::lines::Line;
use crate::scene::{EdgeId, Element, FaceId, Scene, sides_distance};
use crate::stabbing::Light;

/// The receiver of a valid midline of edge `e`'s swath that no element blocks: among the
/// faces the fat `line` hits beyond `e` (parameter above 1, the line running from the
/// light through a point of `e`) that face the light, the nearest one whose plane the
/// line crosses inside the polygon, farther than ε(1 + η) in its plane from every
/// side. `None` if there is none (the lines escape).
pub(crate) fn grazed_receiver<H>(
    scene: &Scene,
    hits: &H,
    light: Light,
    line: Line,
    e: EdgeId,
    eps: f64,
) -> Option<(FaceId, DVec3)>
where
    H: HitSource + ?Sized,
{
    let own = scene.edge_faces(e);
    let mut best: Option<(f64, FaceId, DVec3)> = None;
    hits.for_each_hit(line, eps, &mut |h| {
        if let Element::Face(f) = h.element
            && h.t > 1.0
            && !own.contains(&f)
            && !faces_away(scene, f, light, eps)
            && best.is_none_or(|(t, _, _)| h.t < t)
            && let Some(x) = crossed_inside(scene, f, line, eps)
        {
            best = Some((h.t, f, x));
        }
        ControlFlow::Continue(())
    });
    best.map(|(_, f, x)| (f, x))
}

/// Where `line` crosses the plane of face `f`, if that point lies inside the polygon
/// farther than ε(1 + η) from each of its sides.
fn crossed_inside(scene: &Scene, f: FaceId, line: Line, eps: f64) -> Option<DVec3> {
    let (p0, n) = face_plane(scene, f);
    let x = line_plane(line, (p0, n))?;
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let count = pts.len();
    let inside = (0..count).all(|i| (pts[(i + 1) % count] - pts[i]).cross(n).dot(x - pts[i]) < 0.0);
    (inside && sides_distance(&pts, x) > eps * (1.0 + EPS_TEST_ETA)).then_some(x)
}
