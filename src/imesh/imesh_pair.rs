//! The interactions of one pair of faces that share no vertex (report §6.2): the
//! contacts of each face's vertices with the other face, the crossings of each face's
//! edges through the other, the edges lying on the other face, the edge–edge
//! interactions and the crossing of the two faces.
//!
//! Which side of a plane a vertex lies on is an ε-decision first ("an object at a
//! distance below ε of another is said to hit it", §6.2): a vertex within ε of the plane
//! is *on* it; otherwise its side is the exact orientation sign (§4.1), so that the
//! topology of the crossings never depends on rounding.

use super::imesh_edges::edge_edge;
use super::imesh_faces::face_face;
use super::imesh_geometry::{FaceView, lerp, point_segment_dist2};
use super::imesh_keys::{Ctx, EdgeRef, Key, edge_point_key, vertex_contact};
use crate::kernel::Sign;
use crate::scene::{Element, FaceId};
use glam::DVec3;

/// A candidate i-edge, its ends named by their i-vertex keys.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct EdgeRecord {
    pub elements: Key,
    pub ends: [Key; 2],
    pub points: [DVec3; 2],
}

/// Everything found on some face pairs.
#[derive(Debug, Default)]
pub(super) struct Found {
    pub vertices: Vec<Key>,
    pub edges: Vec<EdgeRecord>,
    pub exact_signs: usize,
    pub unresolved_ends: usize,
}

impl Found {
    /// Records an i-edge between the i-vertices `k0` and `k1`: dropped when the two are
    /// the same i-vertex (the contact or intersection is a point), counted as unresolved
    /// when one end has none.
    pub(super) fn edge(&mut self, elements: Key, k0: Option<Key>, k1: Option<Key>, points: [DVec3; 2]) {
        match (k0, k1) {
            (Some(a), Some(b)) if a != b => {
                self.vertices.extend([a, b]);
                self.edges.push(EdgeRecord {
                    elements,
                    ends: [a, b],
                    points,
                });
            }
            (Some(_), Some(_)) => {}
            _ => self.unresolved_ends += 1,
        }
    }

    /// Appends another set of findings.
    pub(super) fn append(&mut self, mut other: Found) {
        self.vertices.append(&mut other.vertices);
        self.edges.append(&mut other.edges);
        self.exact_signs += other.exact_signs;
        self.unresolved_ends += other.unresolved_ends;
    }
}

/// The corners of one face relative to the plane of another.
#[derive(Debug)]
pub(super) struct Sides {
    /// Whether the other face has a plane (otherwise nothing else is filled in).
    pub plane: bool,
    /// Within ε of the plane.
    pub on: Vec<bool>,
    /// The exact orientation sign.
    pub sign: Vec<Sign>,
}

impl Sides {
    /// The sides of `a`'s corners relative to `b`'s plane, or `None` when every corner
    /// lies farther than ε on the same side (then no point of `a` is within ε of `b`).
    fn of(ctx: &Ctx<'_>, a: &FaceView<'_>, b: &FaceView<'_>, exact: &mut usize) -> Option<Sides> {
        if !b.has_plane() {
            return Some(Sides {
                plane: false,
                on: Vec::new(),
                sign: Vec::new(),
            });
        }
        let eps = ctx.eps;
        let d: Vec<f64> = a.points.iter().map(|&p| b.signed_distance(p)).collect();
        if d.iter().all(|&x| x > eps) || d.iter().all(|&x| x < -eps) {
            return None;
        }
        let on: Vec<bool> = d.iter().map(|x| x.abs() <= eps).collect();
        let sign = a
            .points
            .iter()
            .map(|&p| {
                let (s, went_exact) = b.exact_side(p);
                *exact += usize::from(went_exact);
                s
            })
            .collect();
        Some(Sides { plane: true, on, sign })
    }

    /// Whether corner `i` is off the plane (beyond ε) with exact sign `s`.
    #[inline]
    pub(super) fn off(&self, i: usize, s: Sign) -> bool {
        !self.on[i] && self.sign[i] == s
    }

    /// Whether the face reaches beyond ε on both sides of the plane.
    pub(super) fn straddles(&self) -> bool {
        let n = self.on.len();
        self.plane && (0..n).any(|i| self.off(i, Sign::Positive)) && (0..n).any(|i| self.off(i, Sign::Negative))
    }
}

/// All interactions of faces `f < g`, which share no vertex.
pub(super) fn process_pair(ctx: &Ctx<'_>, f: FaceId, g: FaceId, out: &mut Found) {
    let (a, b) = (ctx.faces.face(f), ctx.faces.face(g));
    let Some(sa) = Sides::of(ctx, &a, &b, &mut out.exact_signs) else {
        return;
    };
    let Some(sb) = Sides::of(ctx, &b, &a, &mut out.exact_signs) else {
        return;
    };
    directed(ctx, &a, &b, &sa, out);
    directed(ctx, &b, &a, &sb, out);
    edge_edge(ctx, &a, &b, out);
    face_face(ctx, &a, &b, &sa, &sb, out);
}

/// The vertices and edges of `a` against face `b`.
fn directed(ctx: &Ctx<'_>, a: &FaceView<'_>, b: &FaceView<'_>, sides: &Sides, out: &mut Found) {
    let n = a.points.len();
    for i in 0..n {
        let near = !sides.plane || sides.on[i];
        out.vertices.extend(
            near.then(|| vertex_contact(ctx, a.vertices[i], a.points[i], b))
                .flatten(),
        );
    }
    if !sides.plane {
        return;
    }
    for k in 0..n {
        let j = (k + 1) % n;
        let e = EdgeRef::of(a, k);
        if sides.on[k] && sides.on[j] {
            lying(ctx, &e, b, out);
        } else if sides.sign[k].as_i32() * sides.sign[j].as_i32() < 0 {
            crossing(ctx, &e, b, out);
        }
    }
}

/// Edge `e` crossing the plane of `b` (exact signs of its ends opposite, not both within
/// ε of the plane): an intersection i-vertex if the crossing point is within ε of `b`.
fn crossing(ctx: &Ctx<'_>, e: &EdgeRef, b: &FaceView<'_>, out: &mut Found) {
    let x = b.crossing(e.points[0], e.points[1]);
    if b.dist2(x) > ctx.eps2 {
        return;
    }
    if let Some(key) = edge_point_key(ctx, e, x, b, None) {
        out.vertices.push(key);
    }
}

/// Edge `e` lying on the plane of `b` (both ends within ε of it): the contact i-edge of
/// its part over the polygon of `b` (§6.2: "contact of edges on faces"), clipped to the
/// prism over the polygon so that the parts over faces sharing an edge abut. A part
/// within ε of a single edge of `b` is an edge along an edge ([`edge_edge`]) instead.
fn lying(ctx: &Ctx<'_>, e: &EdgeRef, b: &FaceView<'_>, out: &mut Found) {
    let [p, q] = e.points;
    let (mut t0, mut t1) = (0.0, 1.0);
    let (mut h0, mut h1) = (None, None);
    for i in 0..b.points.len() {
        let (fp, fq) = (b.inward(i, p), b.inward(i, q));
        if fp < 0.0 && fq < 0.0 {
            return;
        }
        if fp < 0.0 || fq < 0.0 {
            let t = fp / (fp - fq);
            if fp < 0.0 && t > t0 {
                (t0, h0) = (t, Some(i));
            }
            if fq < 0.0 && t < t1 {
                (t1, h1) = (t, Some(i));
            }
        }
    }
    if t0 >= t1 {
        return;
    }
    let (x0, x1) = (lerp(p, q, t0), lerp(p, q, t1));
    let along_one_edge = b
        .edge_points
        .iter()
        .any(|&[u, w]| point_segment_dist2(x0, u, w) <= ctx.eps2 && point_segment_dist2(x1, u, w) <= ctx.eps2);
    if along_one_edge {
        return;
    }
    let k0 = match h0 {
        None => vertex_contact(ctx, e.ends[0], p, b),
        Some(_) => edge_point_key(ctx, e, x0, b, h0),
    };
    let k1 = match h1 {
        None => vertex_contact(ctx, e.ends[1], q, b),
        Some(_) => edge_point_key(ctx, e, x1, b, h1),
    };
    out.edge([Element::Edge(e.id), Element::Face(b.id)], k0, k1, [x0, x1]);
}
