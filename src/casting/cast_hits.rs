//! The elements a fat ray meets, in order along it.
//!
//! Each element within ε of the line gets its *depth interval*: the range of line
//! parameters (in units of the line's direction `through − origin`, the origin at 0)
//! over which the ε-cylinder around the line touches it. Elements are delivered in
//! increasing order of the interval's start; a source may stop early.

use glam::DVec3;
use std::ops::ControlFlow;

use crate::kernel::Kernel;
use crate::lines::Line;
use crate::predicates::{FaceHit, face_hit};
use crate::scene::{EdgeId, Element, FaceId, Scene, VertexId};

/// One element met by the fat ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// The element.
    pub element: Element,
    /// Its depth interval along the line, `lo ≤ hi`.
    pub lo: f64,
    /// End of the depth interval.
    pub hi: f64,
    /// The parameter of the contact itself: the vertex's, the edge's nearest point,
    /// or where the line crosses the face's plane (within the interval).
    pub t: f64,
}

/// Something that lists the elements within ε of a half-line in order (the grid of
/// §7.1, or brute force).
pub trait HitSource {
    /// Calls `visit` for every element within ε of the half-line from `line.origin`
    /// (parameter ≥ 0) in increasing order of `lo`, until `visit` breaks.
    fn for_each_hit(&self, line: Line, eps: f64, visit: &mut dyn FnMut(Hit) -> ControlFlow<()>);
}

/// The line parameter of the point nearest `p`.
#[inline]
fn param(line: Line, p: DVec3) -> f64 {
    let r = line.dir();
    (p - line.origin).dot(r) / r.length_squared()
}

/// The hit of one element, if it is within ε of the line: its depth interval (see the
/// module documentation). A vertex spans its own parameter, an edge the parameter of
/// its point nearest the line, a fully hit face its crossing point, and any other face
/// the range of its vertices' parameters; all widened by ε.
#[must_use]
pub fn hit_of<K: Kernel + ?Sized>(k: &K, scene: &Scene, line: Line, eps: f64, e: Element) -> Option<Hit> {
    let (lo, hi, t) = match e {
        Element::Vertex(v) => {
            let p = scene.vertex(v);
            let t = param(line, p);
            k.vertex_hit(p, line, eps).then_some((t, t, t))?
        }
        Element::Edge(id) => {
            let [a, b] = scene.edge_points(id);
            let t = edge_param(line, [a, b]);
            k.edge_hit(a, b, line, eps).then_some((t, t, t))?
        }
        Element::Face(f) => match face_hit(k, scene, f, line, eps) {
            FaceHit::No => return None,
            FaceHit::Full => crossing(scene, f, line).map(|t| (t, t, t))?,
            _ => {
                let (lo, hi) = scene
                    .face_points(f)
                    .map(|p| param(line, p))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| (a.min(t), b.max(t)));
                let t = crossing(scene, f, line).map_or(0.5 * (lo + hi), |t| t.clamp(lo, hi));
                (lo, hi, t)
            }
        },
    };
    let pad = eps / line.dir().length();
    let (lo, hi) = (lo - pad, hi + pad);
    (hi >= 0.0).then_some(Hit { element: e, lo, hi, t })
}

/// The line parameter where the line crosses the face's plane (through its first
/// vertex, with the Newell normal).
fn crossing(scene: &Scene, f: FaceId, line: Line) -> Option<f64> {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    // The Newell normal from coordinates relative to the first vertex: the absolute
    // coordinates may be far larger than the face.
    let rel = |i: usize| pts[i % pts.len()] - pts[0];
    let n = (0..pts.len()).fold(DVec3::ZERO, |n, i| n + rel(i).cross(rel(i + 1)));
    let den = n.dot(line.dir());
    (den != 0.0).then(|| n.dot(pts[0] - line.origin) / den)
}

/// The line parameter of the point of the line nearest the segment: with
/// `d = o − a`, `w = b − a`, `m = w × r`, the segment parameter is
/// `s = (d × r)·m / (m·m)`, clamped to [0, 1].
fn edge_param(line: Line, [a, b]: [DVec3; 2]) -> f64 {
    let r = line.dir();
    let w = b - a;
    let m = w.cross(r);
    let mm = m.length_squared();
    if mm == 0.0 {
        return param(line, a).min(param(line, b));
    }
    let s = ((line.origin - a).cross(r).dot(m) / mm).clamp(0.0, 1.0);
    // (a − o + s w)·r / (r·r), without forming the point: its coordinates may be
    // much larger than the distances involved.
    ((a - line.origin) + s * w).dot(r) / r.length_squared()
}

/// Brute force over every element of the scene: the reference for the grid, and the
/// source for small scenes.
pub struct BruteHits<'a, K: Kernel + ?Sized> {
    /// The scene.
    pub scene: &'a Scene,
    /// The kernel deciding the ε-tests.
    pub kernel: &'a K,
}

impl<K: Kernel + ?Sized> HitSource for BruteHits<'_, K> {
    fn for_each_hit(&self, line: Line, eps: f64, visit: &mut dyn FnMut(Hit) -> ControlFlow<()>) {
        let s = self.scene;
        let elements = (0..s.vertex_count() as u32)
            .map(|v| Element::Vertex(VertexId(v)))
            .chain((0..s.edge_count() as u32).map(|e| Element::Edge(EdgeId(e))))
            .chain((0..s.face_count() as u32).map(|f| Element::Face(FaceId(f))));
        let mut hits: Vec<Hit> = elements.filter_map(|e| hit_of(self.kernel, s, line, eps, e)).collect();
        hits.sort_by(|a, b| a.lo.total_cmp(&b.lo).then(a.element.cmp(&b.element)));
        for h in hits {
            if visit(h).is_break() {
                return;
            }
        }
    }
}

/// A [`HitSource`] that forwards to `inner` without the hits on some faces: the faces
/// that support a light (contain it within ε, §6.4), which do not occlude it
/// ([`support_faces`](crate::support_faces) of an area light,
/// [`Light::support_faces`](crate::Light::support_faces) of a point light).
pub struct LightHits<'a, H: HitSource + ?Sized> {
    inner: &'a H,
    support: Vec<FaceId>,
}

impl<'a, H: HitSource + ?Sized> LightHits<'a, H> {
    /// The wrapper dropping the faces `support` (any order).
    #[must_use]
    pub fn new(inner: &'a H, mut support: Vec<FaceId>) -> LightHits<'a, H> {
        support.sort_unstable();
        support.dedup();
        LightHits { inner, support }
    }

    /// The dropped faces, increasing.
    #[must_use]
    pub fn support(&self) -> &[FaceId] {
        &self.support
    }
}

impl<H: HitSource + ?Sized> HitSource for LightHits<'_, H> {
    fn for_each_hit(&self, line: Line, eps: f64, visit: &mut dyn FnMut(Hit) -> ControlFlow<()>) {
        self.inner.for_each_hit(line, eps, &mut |h| match h.element {
            Element::Face(f) if self.support.binary_search(&f).is_ok() => ControlFlow::Continue(()),
            _ => visit(h),
        });
    }
}
