//! Face–face intersections (report §6.2, "intersection i-edges from intersection
//! originate at the intersection of two faces"): the segment where two crossing faces
//! meet, "bounded by intersection i-vertices or contact i-vertices".
//!
//! Each face crossing the other's plane meets it along a chord, found on its boundary by
//! the exact signs of its corners; the intersection segment is the overlap of the two
//! chords on the common line, and each of its ends is named by the element that bounds
//! it (an edge crossing the other face, or a corner on the other face's plane).

use super::imesh_geometry::FaceView;
use super::imesh_keys::{Ctx, EdgeRef, Key, edge_point_key, vertex_contact};
use super::imesh_pair::{Found, Sides};
use crate::kernel::Sign;
use crate::scene::Element;
use glam::DVec3;

/// Where a chord of a face ends on its boundary.
#[derive(Clone, Copy, Debug)]
enum Bound {
    /// At corner `i`, exactly on the other plane.
    Corner(usize),
    /// On edge `k`, at its crossing with the other plane.
    Edge(usize),
}

/// One end of a chord: what bounds it, where, and its parameter along the common line.
#[derive(Clone, Copy, Debug)]
struct ChordEnd {
    bound: Bound,
    point: DVec3,
    s: f64,
}

/// The intersection i-edge of faces `a` and `b` (`a < b`), when each reaches beyond ε
/// on both sides of the other's plane and their chords overlap.
pub(super) fn face_face(ctx: &Ctx<'_>, a: &FaceView<'_>, b: &FaceView<'_>, sa: &Sides, sb: &Sides, out: &mut Found) {
    if !(sa.straddles() && sb.straddles()) {
        return;
    }
    let dir = a.normal.cross(b.normal);
    let (Some(ca), Some(cb)) = (chord(a, b, &sa.sign, dir), chord(b, a, &sb.sign, dir)) else {
        return;
    };
    let lower = if ca[0].s >= cb[0].s {
        (a, b, ca[0])
    } else {
        (b, a, cb[0])
    };
    let upper = if ca[1].s <= cb[1].s {
        (a, b, ca[1])
    } else {
        (b, a, cb[1])
    };
    if lower.2.s > upper.2.s {
        return;
    }
    let k0 = end_key(ctx, lower.0, lower.1, &lower.2);
    let k1 = end_key(ctx, upper.0, upper.1, &upper.2);
    let elements = [Element::Face(a.id), Element::Face(b.id)];
    out.edge(elements, k0, k1, [lower.2.point, upper.2.point]);
}

/// The chord of `a` on the plane of `b`: its boundary points on that plane (corners of
/// exact sign zero, edges whose ends have opposite exact signs), the first and last
/// along `dir`.
fn chord(a: &FaceView<'_>, b: &FaceView<'_>, signs: &[Sign], dir: DVec3) -> Option<[ChordEnd; 2]> {
    let n = a.points.len();
    let mut ends: Option<[ChordEnd; 2]> = None;
    for i in 0..n {
        let j = (i + 1) % n;
        let found = if signs[i] == Sign::Zero {
            Some((Bound::Corner(i), a.points[i]))
        } else if signs[i].as_i32() * signs[j].as_i32() < 0 {
            let [p, q] = a.edge_points[i];
            Some((Bound::Edge(i), b.crossing(p, q)))
        } else {
            None
        };
        let Some((bound, point)) = found else { continue };
        let end = ChordEnd {
            bound,
            point,
            s: dir.dot(point),
        };
        ends = Some(match ends {
            None => [end, end],
            Some([lo, hi]) => [if end.s < lo.s { end } else { lo }, if end.s > hi.s { end } else { hi }],
        });
    }
    ends
}

/// The i-vertex at a chord end of `own`, named against the `other` face.
fn end_key(ctx: &Ctx<'_>, own: &FaceView<'_>, other: &FaceView<'_>, end: &ChordEnd) -> Option<Key> {
    match end.bound {
        Bound::Corner(i) => vertex_contact(ctx, own.vertices[i], own.points[i], other),
        Bound::Edge(k) => edge_point_key(ctx, &EdgeRef::of(own, k), end.point, other, None),
    }
}
