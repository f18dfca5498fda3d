//! The geometry the i-mesh tests need (report §6.2 with the ε-criteria of §4.1–4.2): a
//! table of the faces' planes, and the f64 distances between points, segments and convex
//! polygons that the ε-tests compare with ε.

use crate::grid::scene_elements::{INFLATION_EPS_REL, INFLATION_SCENE_REL};
use crate::kernel::Sign;
use crate::kernel::signs::{Resolution, orient3d_filtered};
use crate::scene::{EdgeId, FaceId, Scene, VertexId};
use glam::DVec3;

/// A face whose Newell normal (twice its area) is below this fraction of its box
/// diagonal squared has no reliable plane: it takes part in the i-mesh through its
/// vertices and edges only (2⁻⁴⁰ ≈ 9e-13, some 4000 ulps of a unit square).
pub const IMESH_DEGENERATE_FACE_REL: f64 = 1.0 / (1u64 << 40) as f64;

/// The faces of a scene with their planes, in flat tables.
#[derive(Debug)]
pub(super) struct FaceTable {
    /// `starts[f] .. starts[f + 1]` index `points`, `vertices` and `edges` for face `f`.
    starts: Vec<u32>,
    points: Vec<DVec3>,
    vertices: Vec<VertexId>,
    /// Edge `i` of a face joins its corners `i` and `i + 1`.
    edges: Vec<EdgeId>,
    /// The endpoints of each edge of `edges`, in the order of [`Scene::edge_points`].
    edge_points: Vec<[DVec3; 2]>,
    /// Unit Newell normal (zero for a degenerate face) and centroid.
    planes: Vec<(DVec3, DVec3)>,
    /// The corners of the best-shaped fan triangle: the reference of the exact signs.
    triples: Vec<[DVec3; 3]>,
    /// Box inflated by ε, the rounding slack and the face's non-planarity.
    boxes: Vec<(DVec3, DVec3)>,
    /// That inflation radius.
    radii: Vec<f64>,
}

/// One face of a [`FaceTable`].
#[derive(Clone, Copy, Debug)]
pub(super) struct FaceView<'a> {
    pub id: FaceId,
    pub points: &'a [DVec3],
    pub vertices: &'a [VertexId],
    pub edges: &'a [EdgeId],
    pub edge_points: &'a [[DVec3; 2]],
    pub normal: DVec3,
    pub origin: DVec3,
    pub triple: [DVec3; 3],
}

impl FaceTable {
    /// The table of every face of `scene`, boxes inflated for ε (builds layer 2).
    pub(super) fn new(scene: &Scene, eps: f64) -> FaceTable {
        let (lo, hi) = scene.bbox();
        let scale = lo.abs().max(hi.abs()).max_element().max(scene.diagonal());
        let slack = eps * (1.0 + INFLATION_EPS_REL) + INFLATION_SCENE_REL * scale;
        let mut t = FaceTable {
            starts: vec![0],
            points: Vec::with_capacity(scene.corner_count()),
            vertices: Vec::with_capacity(scene.corner_count()),
            edges: Vec::with_capacity(scene.corner_count()),
            edge_points: Vec::with_capacity(scene.corner_count()),
            planes: Vec::with_capacity(scene.face_count()),
            triples: Vec::with_capacity(scene.face_count()),
            boxes: Vec::with_capacity(scene.face_count()),
            radii: Vec::with_capacity(scene.face_count()),
        };
        for f in scene.face_ids() {
            let start = t.points.len();
            t.points.extend(scene.face_points(f));
            t.vertices.extend_from_slice(scene.face(f));
            for e in scene.face_edges(f) {
                t.edges.push(e);
                t.edge_points.push(scene.edge_points(e));
            }
            t.starts.push(t.points.len() as u32);
            let pts = &t.points[start..];
            let (normal, origin, deviation) = plane_of(pts);
            t.planes.push((normal, origin));
            t.triples.push(best_triple(pts));
            let (blo, bhi) = bounds(pts);
            let r = slack + 2.0 * deviation;
            t.radii.push(r);
            t.boxes.push((blo - DVec3::splat(r), bhi + DVec3::splat(r)));
        }
        t
    }

    /// The number of faces.
    pub(super) fn len(&self) -> usize {
        self.planes.len()
    }

    /// Face `f`.
    #[inline]
    pub(super) fn face(&self, f: FaceId) -> FaceView<'_> {
        let (s, e) = (self.starts[f.index()] as usize, self.starts[f.index() + 1] as usize);
        let (normal, origin) = self.planes[f.index()];
        FaceView {
            id: f,
            points: &self.points[s..e],
            vertices: &self.vertices[s..e],
            edges: &self.edges[s..e],
            edge_points: &self.edge_points[s..e],
            normal,
            origin,
            triple: self.triples[f.index()],
        }
    }

    /// The inflated box of face `f`.
    #[inline]
    pub(super) fn bbox(&self, f: usize) -> (DVec3, DVec3) {
        self.boxes[f]
    }

    /// The inflation radius of face `f`.
    #[inline]
    pub(super) fn radius(&self, f: usize) -> f64 {
        self.radii[f]
    }

    /// The corners of face `f`.
    #[inline]
    pub(super) fn points(&self, f: usize) -> &[DVec3] {
        &self.points[self.starts[f] as usize..self.starts[f + 1] as usize]
    }

    /// The unit normal of face `f` (zero when degenerate).
    #[inline]
    pub(super) fn normal(&self, f: usize) -> DVec3 {
        self.planes[f].0
    }

    /// Whether faces `f` and `g` share a vertex (report §6.2: connectivity, not contact).
    pub(super) fn share_vertex(&self, f: FaceId, g: FaceId) -> bool {
        let a = self.face(f).vertices;
        let b = self.face(g).vertices;
        a.iter().any(|v| b.contains(v))
    }
}

impl FaceView<'_> {
    /// Whether the face has a reliable plane.
    #[inline]
    pub(super) fn has_plane(&self) -> bool {
        self.normal != DVec3::ZERO
    }

    /// The signed distance of `p` to the face's plane (zero for a degenerate face).
    #[inline]
    pub(super) fn signed_distance(&self, p: DVec3) -> f64 {
        self.normal.dot(p - self.origin)
    }

    /// The exact side of `p` relative to the plane of the reference triple (the orient3d
    /// of [`FilteredKernel`](crate::FilteredKernel): its f64 filter and exact fallback,
    /// counted by the caller rather than in shared counters), and whether the filter had
    /// to go exact.
    #[inline]
    pub(super) fn exact_side(&self, p: DVec3) -> (Sign, bool) {
        let [a, b, c] = self.triple;
        let (s, r) = orient3d_filtered(a, b, c, p);
        (s, r == Resolution::Exact)
    }

    /// The squared distance from `p` to the (convex, planar) polygon.
    pub(super) fn dist2(&self, p: DVec3) -> f64 {
        if self.has_plane() && self.over_polygon(p) {
            let d = self.signed_distance(p);
            return d * d;
        }
        self.boundary_dist2(p)
    }

    /// Whether the projection of `p` on the plane lies in the closed polygon.
    pub(super) fn over_polygon(&self, p: DVec3) -> bool {
        (0..self.points.len()).all(|i| self.inward(i, p) >= 0.0)
    }

    /// `m_i · (p − g_i)` with `m_i = n × (g_{i+1} − g_i)`: positive on the inner side of
    /// edge `i` (the polygon turns counter-clockwise about its normal).
    #[inline]
    pub(super) fn inward(&self, i: usize, p: DVec3) -> f64 {
        let a = self.points[i];
        let b = self.points[(i + 1) % self.points.len()];
        self.normal.cross(b - a).dot(p - a)
    }

    /// The squared distance from `p` to the polygon's boundary.
    pub(super) fn boundary_dist2(&self, p: DVec3) -> f64 {
        self.edge_points
            .iter()
            .map(|&[a, b]| point_segment_dist2(p, a, b))
            .fold(f64::INFINITY, f64::min)
    }

    /// The corner nearest `p` (first on ties): its index and squared distance.
    pub(super) fn nearest_corner(&self, p: DVec3) -> (usize, f64) {
        nearest(self.points.iter().map(|&q| (q - p).length_squared()))
    }

    /// The edge nearest `p` (first on ties): its index and squared distance.
    pub(super) fn nearest_edge(&self, p: DVec3) -> (usize, f64) {
        nearest(self.edge_points.iter().map(|&[a, b]| point_segment_dist2(p, a, b)))
    }

    /// The point where the segment `[p, q]` meets the plane, by interpolation of the
    /// signed distances (the midpoint when they are equal).
    pub(super) fn crossing(&self, p: DVec3, q: DVec3) -> DVec3 {
        let (dp, dq) = (self.signed_distance(p), self.signed_distance(q));
        if dp == dq {
            return 0.5 * (p + q);
        }
        let t = (dp / (dp - dq)).clamp(0.0, 1.0);
        p + t * (q - p)
    }
}

/// The index and value of the smallest item (first on ties; `(0, ∞)` when empty).
fn nearest(values: impl Iterator<Item = f64>) -> (usize, f64) {
    values.enumerate().fold(
        (0, f64::INFINITY),
        |best, (i, d)| if d < best.1 { (i, d) } else { best },
    )
}

/// Unit Newell normal (zero if degenerate), centroid, and the largest distance of a
/// corner from the plane.
fn plane_of(pts: &[DVec3]) -> (DVec3, DVec3, f64) {
    let c = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
    let n = pts.iter().enumerate().fold(DVec3::ZERO, |n, (i, &a)| {
        n + (a - c).cross(pts[(i + 1) % pts.len()] - c)
    });
    let (lo, hi) = bounds(pts);
    let size2 = (hi - lo).length_squared();
    if n.length() <= IMESH_DEGENERATE_FACE_REL * size2 {
        return (DVec3::ZERO, c, 0.0);
    }
    let n = n.normalize();
    let deviation = pts.iter().map(|&p| n.dot(p - c).abs()).fold(0.0, f64::max);
    (n, c, deviation)
}

/// The fan triangle `(p0, pi, pi+1)` of largest area (first on ties).
fn best_triple(pts: &[DVec3]) -> [DVec3; 3] {
    let (i, _) = nearest((1..pts.len() - 1).map(|i| -(pts[i] - pts[0]).cross(pts[i + 1] - pts[0]).length_squared()));
    [pts[0], pts[i + 1], pts[i + 2]]
}

/// The bounding box of a non-empty point set.
pub(super) fn bounds(pts: &[DVec3]) -> (DVec3, DVec3) {
    pts.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &p| {
        (lo.min(p), hi.max(p))
    })
}

/// Whether two closed boxes overlap.
#[inline]
pub(super) fn boxes_overlap(a: (DVec3, DVec3), b: (DVec3, DVec3)) -> bool {
    a.0.cmple(b.1).all() && b.0.cmple(a.1).all()
}

/// The squared distance from `p` to the segment `[a, b]`.
#[inline]
pub(super) fn point_segment_dist2(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    (p - lerp(a, b, segment_param(p, a, b))).length_squared()
}

/// The parameter in `[0, 1]` of the point of `[a, b]` nearest `p`.
#[inline]
pub(super) fn segment_param(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let ab = b - a;
    let ll = ab.length_squared();
    if ll > 0.0 {
        ((p - a).dot(ab) / ll).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// The squared distance from `p` to the line through `a` and `b` (to `a` if `a = b`).
#[inline]
pub(super) fn point_line_dist2(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let ab = b - a;
    let ll = ab.length_squared();
    if ll > 0.0 {
        (p - a).cross(ab).length_squared() / ll
    } else {
        (p - a).length_squared()
    }
}

/// `a + t (b − a)`.
#[inline]
pub(super) fn lerp(a: DVec3, b: DVec3, t: f64) -> DVec3 {
    a + t * (b - a)
}

/// The nearest points of the segments `[p1, q1]` and `[p2, q2]` (Ericson, *Real-Time
/// Collision Detection* §5.1.9; parallel segments take the first admissible pair) and
/// their squared distance.
pub(super) fn segment_segment(p1: DVec3, q1: DVec3, p2: DVec3, q2: DVec3) -> (DVec3, DVec3, f64) {
    let (d1, d2, r) = (q1 - p1, q2 - p2, p1 - p2);
    let (a, e, f) = (d1.length_squared(), d2.length_squared(), d2.dot(r));
    let (s, t) = if a <= 0.0 && e <= 0.0 {
        (0.0, 0.0)
    } else if a <= 0.0 {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(r);
        if e <= 0.0 {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(d2);
            let denom = a * e - b * b;
            let s = if denom > 0.0 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let t = (b * s + f) / e;
            if t < 0.0 {
                ((-c / a).clamp(0.0, 1.0), 0.0)
            } else if t > 1.0 {
                (((b - c) / a).clamp(0.0, 1.0), 1.0)
            } else {
                (s, t)
            }
        }
    };
    let (c1, c2) = (p1 + s * d1, p2 + t * d2);
    (c1, c2, (c1 - c2).length_squared())
}
