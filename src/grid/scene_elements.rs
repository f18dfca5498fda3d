//! [`SceneElements`]: the bounder over all vertices, edges and faces of a [`Scene`]
//! (report §7.1, "Elements"), in one `u32` index space, each element inflated by ε.

use super::bounder::{Bounder, FatElements};
use super::box_overlap::{boxes_overlap, points_bbox, polygon_overlaps_box, segment_overlaps_box};
use super::fat_probe::{HalfLine, point_closest, point_key, polygon_closest, polygon_key, segment_closest, segment_key};
use crate::scene::{EdgeId, Element, FaceId, Scene, VertexId};
use glam::DVec3;

/// The relative part of the inflation slack: element boxes are inflated by
/// `ε (1 + INFLATION_EPS_REL) + INFLATION_SCENE_REL · scale` rather than ε, so that the
/// rounding of the ε-tests, of the keys and of the traversal can never move a hit out of
/// the cells or nodes that hold it (2⁻²⁰ ≈ 9.5e-7: far above the 1e-8 relative error of
/// an entry parameter near tangency, far below any use of ε).
pub const INFLATION_EPS_REL: f64 = 1.0 / (1u64 << 20) as f64;

/// The absolute part of the inflation slack, relative to the scene's scale (its largest
/// absolute coordinate or diagonal, whichever is larger): 2⁻⁴⁰ ≈ 9.1e-13, some 4000 ulps
/// of the coordinates.
pub const INFLATION_SCENE_REL: f64 = 1.0 / (1u64 << 40) as f64;

/// The largest face arity kept on the stack by the ε-tests (larger faces use the heap).
const STACK_FACE: usize = 8;

/// All vertices, edges and faces of a scene as fat-ray elements (report §7.1).
///
/// Index space: vertices `0..V`, then edges `V..V+E`, then faces `V+E..V+E+F`. Every
/// element's box is inflated by `ρ = ε (1 + INFLATION_EPS_REL) + INFLATION_SCENE_REL ·
/// scale` (faces additionally by twice the largest deviation of a face from the plane of
/// its first vertex), and the box tests are separating-axis tests against the box grown
/// by that radius, so that a thin ray meets the cells or nodes of every element within ε.
///
/// The sizing rule counts the **faces** only ([`Bounder::sizing_count`]): vertices and
/// edges lie inside the boxes of their faces and add references, not occupied space;
/// this is the count of the report's bunny figure (69k polygons).
///
/// The ε-tests ([`FatElements::probe`]) are the plain-f64 ones of
/// [`fat_probe`](super::fat_probe); the engine's own kernel tests can replace them.
#[derive(Debug)]
pub struct SceneElements<'s> {
    scene: &'s Scene,
    eps: f64,
    rho: f64,
    rho_face: f64,
    nv: u32,
    ne: u32,
    edges: Vec<[u32; 2]>,
    normals: Vec<DVec3>,
    bounds: (DVec3, DVec3),
}

impl<'s> SceneElements<'s> {
    /// The elements of `scene` for rays of radius `eps` (> 0, finite); builds layer 2 of
    /// the scene (the edges).
    #[must_use]
    pub fn new(scene: &'s Scene, eps: f64) -> SceneElements<'s> {
        assert!(eps.is_finite() && eps > 0.0, "ε must be positive and finite");
        let (lo, hi) = scene.bbox();
        let scale = lo.abs().max(hi.abs()).max_element().max(scene.diagonal());
        let rho = eps * (1.0 + INFLATION_EPS_REL) + INFLATION_SCENE_REL * scale;
        let edges = scene.edge_ids().map(|e| scene.edge_vertices(e).map(|v| v.0)).collect();
        let (normals, deviation) = face_planes(scene);
        let nv = scene.vertex_count() as u32;
        let ne = scene.edge_count() as u32;
        let mut elements = SceneElements {
            scene,
            eps,
            rho,
            rho_face: rho + 2.0 * deviation,
            nv,
            ne,
            edges,
            normals,
            bounds: (lo, hi),
        };
        elements.bounds = elements.union_of_boxes();
        elements
    }

    /// The scene.
    #[must_use]
    pub fn scene(&self) -> &'s Scene {
        self.scene
    }

    /// ε.
    #[must_use]
    pub fn eps(&self) -> f64 {
        self.eps
    }

    /// The inflation radius of vertex and edge boxes (ε plus the slack).
    #[must_use]
    pub fn inflation(&self) -> f64 {
        self.rho
    }

    /// The element of index `i`.
    #[must_use]
    pub fn element_of(&self, i: usize) -> Element {
        let i = i as u32;
        if i < self.nv {
            Element::Vertex(VertexId(i))
        } else if i < self.nv + self.ne {
            Element::Edge(EdgeId(i - self.nv))
        } else {
            Element::Face(FaceId(i - self.nv - self.ne))
        }
    }

    /// The index of an element.
    #[must_use]
    pub fn index_of(&self, e: Element) -> u32 {
        match e {
            Element::Vertex(v) => v.0,
            Element::Edge(x) => self.nv + x.0,
            Element::Face(f) => self.nv + self.ne + f.0,
        }
    }

    /// The unit normal of face `f` (zero for a face without area).
    #[must_use]
    pub fn face_normal(&self, f: FaceId) -> DVec3 {
        self.normals[f.index()]
    }

    /// The closest approach of the ray (`t_max` finite) to an element: `(t, dist²)`.
    /// For vertices and edges `t` is the key; for faces it is the first parameter of
    /// smallest distance (the crossing, when the ray crosses the face), at or after the key.
    #[must_use]
    pub fn closest_approach(&self, e: Element, ray: &HalfLine) -> (f64, f64) {
        match e {
            Element::Vertex(v) => point_closest(ray, self.scene.vertex(v)),
            Element::Edge(x) => {
                let [a, b] = self.edge_points(x);
                let (t, _, d2) = segment_closest(ray, a, b);
                (t, d2)
            }
            Element::Face(f) => self.with_face_points(f, |pts| polygon_closest(ray, pts, self.normals[f.index()])),
        }
    }

    /// The endpoints of an edge.
    #[inline]
    fn edge_points(&self, e: EdgeId) -> [DVec3; 2] {
        let v = self.scene.vertices();
        let [a, b] = self.edges[e.index()];
        [v[a as usize], v[b as usize]]
    }

    /// Calls `f` with the points of face `face`, gathered on the stack when small.
    #[inline]
    fn with_face_points<R>(&self, face: FaceId, f: impl FnOnce(&[DVec3]) -> R) -> R {
        let ids = self.scene.face(face);
        let v = self.scene.vertices();
        if ids.len() <= STACK_FACE {
            let mut buf = [DVec3::ZERO; STACK_FACE];
            for (slot, id) in buf.iter_mut().zip(ids) {
                *slot = v[id.index()];
            }
            f(&buf[..ids.len()])
        } else {
            let pts: Vec<DVec3> = ids.iter().map(|id| v[id.index()]).collect();
            f(&pts)
        }
    }

    /// The exact union of the inflated boxes.
    fn union_of_boxes(&self) -> (DVec3, DVec3) {
        (0..self.count()).fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), i| {
            let (a, b) = self.bbox(i);
            (lo.min(a), hi.max(b))
        })
    }
}

/// The unit Newell normal of every face, and the largest distance of a face vertex to the
/// plane through the face's first vertex.
fn face_planes(scene: &Scene) -> (Vec<DVec3>, f64) {
    let mut deviation: f64 = 0.0;
    let normals = scene
        .face_ids()
        .map(|f| {
            let pts: Vec<DVec3> = scene.face_points(f).collect();
            let c = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
            let n = pts
                .iter()
                .enumerate()
                .fold(DVec3::ZERO, |n, (i, &a)| n + (a - c).cross(pts[(i + 1) % pts.len()] - c));
            let n = n.normalize_or_zero();
            for p in &pts {
                deviation = deviation.max(n.dot(*p - pts[0]).abs());
            }
            n
        })
        .collect();
    (normals, deviation)
}

impl Bounder for SceneElements<'_> {
    fn count(&self) -> usize {
        (self.nv + self.ne) as usize + self.normals.len()
    }

    fn bbox(&self, i: usize) -> (DVec3, DVec3) {
        let grow = |(lo, hi): (DVec3, DVec3), r: f64| (lo - DVec3::splat(r), hi + DVec3::splat(r));
        match self.element_of(i) {
            Element::Vertex(v) => grow((self.scene.vertex(v), self.scene.vertex(v)), self.rho),
            Element::Edge(e) => {
                let [a, b] = self.edge_points(e);
                grow((a.min(b), a.max(b)), self.rho)
            }
            Element::Face(f) => grow(self.with_face_points(f, points_bbox), self.rho_face),
        }
    }

    fn intersects_box(&self, i: usize, lo: DVec3, hi: DVec3) -> bool {
        match self.element_of(i) {
            Element::Vertex(v) => {
                let p = self.scene.vertex(v);
                let r = DVec3::splat(self.rho);
                boxes_overlap(p - r, p + r, lo, hi)
            }
            Element::Edge(e) => {
                let [a, b] = self.edge_points(e);
                let r = DVec3::splat(self.rho);
                segment_overlaps_box(a, b, lo - r, hi + r)
            }
            Element::Face(f) => {
                let r = DVec3::splat(self.rho_face);
                let n = self.normals[f.index()];
                self.with_face_points(f, |pts| polygon_overlaps_box(pts, n, lo - r, hi + r))
            }
        }
    }

    fn sizing_count(&self) -> usize {
        self.normals.len()
    }

    fn class(&self, i: usize) -> usize {
        match self.element_of(i) {
            Element::Vertex(_) => 0,
            Element::Edge(_) => 1,
            Element::Face(_) => 2,
        }
    }

    fn bounds(&self) -> (DVec3, DVec3) {
        self.bounds
    }
}

impl FatElements for SceneElements<'_> {
    type Element = Element;

    #[inline]
    fn element(&self, i: usize) -> Element {
        self.element_of(i)
    }

    #[inline]
    fn probe(&self, i: usize, ray: &HalfLine) -> Option<f64> {
        match self.element_of(i) {
            Element::Vertex(v) => point_key(ray, self.scene.vertex(v), self.eps),
            Element::Edge(e) => {
                let [a, b] = self.edge_points(e);
                segment_key(ray, a, b, self.eps)
            }
            Element::Face(f) => {
                let n = self.normals[f.index()];
                self.with_face_points(f, |pts| polygon_key(ray, pts, n, self.eps))
            }
        }
    }
}
