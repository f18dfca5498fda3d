//! Edge–edge interactions (report §6.2): an edge passing within ε of another edge is an
//! intersection i-vertex ("in the middle of the two edges nearest points in the
//! edge-edge configuration"), and an edge running along another one within ε is a
//! contact i-edge ("contact of edges on faces or edges").

use super::imesh_geometry::{FaceView, lerp, point_line_dist2, point_segment_dist2, segment_segment};
use super::imesh_keys::{Ctx, EdgeRef, edge_pair, vertex_edge_contact};
use super::imesh_pair::Found;
use crate::scene::Element;

/// Every edge of `a` against every edge of `b` (the faces share no vertex, so neither do
/// their edges).
pub(super) fn edge_edge(ctx: &Ctx<'_>, a: &FaceView<'_>, b: &FaceView<'_>, out: &mut Found) {
    for ka in 0..a.points.len() {
        for kb in 0..b.points.len() {
            let (e, h) = (EdgeRef::of(a, ka), EdgeRef::of(b, kb));
            let (lo, hi) = if e.id < h.id { (e, h) } else { (h, e) };
            edge_pair_test(ctx, &lo, &hi, out);
        }
    }
}

/// Edges `lo < hi`: nothing beyond ε; a contact i-edge when one runs along the other;
/// nothing more when an endpoint of one is within ε of the other (that is a vertex
/// contact, found with the vertices); else an intersection i-vertex.
fn edge_pair_test(ctx: &Ctx<'_>, lo: &EdgeRef, hi: &EdgeRef, out: &mut Found) {
    let ([p1, q1], [p2, q2]) = (lo.points, hi.points);
    let (_, _, d2) = segment_segment(p1, q1, p2, q2);
    if d2 > ctx.eps2 {
        return;
    }
    let within_line = |x: &EdgeRef, y: &EdgeRef| {
        let [u, w] = y.points;
        x.points.iter().all(|&p| point_line_dist2(p, u, w) <= ctx.eps2)
    };
    if within_line(lo, hi) || within_line(hi, lo) {
        along(ctx, lo, hi, out);
        return;
    }
    let end_on = |x: &EdgeRef, y: &EdgeRef| {
        let [u, w] = y.points;
        x.points.iter().any(|&p| point_segment_dist2(p, u, w) <= ctx.eps2)
    };
    if end_on(lo, hi) || end_on(hi, lo) {
        return;
    }
    out.vertices.push(edge_pair(lo.id, hi.id));
}

/// Edge `lo` along edge `hi` (one within ε of the other's line): the contact i-edge of
/// the part of `lo` whose projection on `hi` falls within `hi`, bounded by the contacts
/// of the endpoints that bound it.
fn along(ctx: &Ctx<'_>, lo: &EdgeRef, hi: &EdgeRef, out: &mut Found) {
    let [a, b] = hi.points;
    let ab = b - a;
    let ll = ab.length_squared();
    if ll <= 0.0 {
        return;
    }
    let [p, q] = lo.points;
    let (u0, u1) = ((p - a).dot(ab) / ll, (q - a).dot(ab) / ll);
    let (mut t0, mut t1) = (0.0, 1.0);
    let (mut w0, mut w1) = (None, None);
    if u0 == u1 {
        if !(0.0..=1.0).contains(&u0) {
            return;
        }
    } else {
        for (target, end) in [(0.0, 0usize), (1.0, 1usize)] {
            let t = (target - u0) / (u1 - u0);
            if (u1 > u0) == (end == 0) {
                if t > t0 {
                    (t0, w0) = (t, Some(end));
                }
            } else if t < t1 {
                (t1, w1) = (t, Some(end));
            }
        }
    }
    if t0 >= t1 {
        return;
    }
    let key_at = |own: usize, bound: Option<usize>| match bound {
        None => vertex_edge_contact(ctx, lo.ends[own], lo.points[own], hi),
        Some(end) => vertex_edge_contact(ctx, hi.ends[end], hi.points[end], lo),
    };
    let (k0, k1) = (key_at(0, w0), key_at(1, w1));
    let elements = [Element::Edge(lo.id), Element::Edge(hi.id)];
    out.edge(elements, k0, k1, [lerp(p, q, t0), lerp(p, q, t1)]);
}
