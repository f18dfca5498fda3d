//! [`SceneElements`]: the bounder over all vertices, edges and faces of a [`Scene`]
//! (report §7.1, "Elements"), in one `u32` index space, each element inflated by ε.

use super::bounder::{Bounder, FatElements};
use super::box_overlap::{boxes_overlap, points_bbox, polygon_overlaps_box, segment_overlaps_box};
use super::face_probe::FaceRecords;
use super::fat_probe::{
    HalfLine, ProbeRay, point_closest, point_key, point_key_near, point_line_far, segment_closest, segment_key,
    segment_key_near, segment_lines_far,
};
use crate::scene::{Element, FaceId, Scene, VertexId};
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

/// Bits per axis of the Morton code that orders the elements in memory.
const ORDER_BITS: u32 = 10;

/// All vertices, edges and faces of a scene as fat-ray elements (report §7.1).
///
/// **Index space.** One `u32` per element: the vertices, then the edges, then the faces,
/// each kind ordered along a Morton curve of the elements' box centres (ties by id), so
/// that the elements of a cell, and their geometry, sit together in memory.
/// [`SceneElements::element_of`] and [`SceneElements::index_of`] convert.
///
/// **Inflation.** Every element's box is inflated by `ρ = ε (1 + INFLATION_EPS_REL) +
/// INFLATION_SCENE_REL · scale` (faces additionally by twice the largest deviation of a
/// face from the plane of its first vertex), and the box tests are separating-axis tests
/// against the box grown by that radius, so that a thin ray meets the cells or nodes of
/// every element within ε.
///
/// **Sizing.** The sizing rule counts the **faces** only ([`Bounder::sizing_count`]):
/// vertices and edges lie inside the boxes of their faces and add references, not
/// occupied space; this is the count of the report's bunny figure (69k polygons).
///
/// **ε-tests.** [`FatElements::probe`] uses the plain-f64 tests of
/// [`point_key`](crate::point_key), [`segment_key`](crate::segment_key) and
/// [`polygon_key`](crate::polygon_key); the engine's own kernel tests can replace them.
#[derive(Debug)]
pub struct SceneElements<'s> {
    scene: &'s Scene,
    eps: f64,
    rho: f64,
    rho_face: f64,
    order: Vec<Element>,
    inverse: [Vec<u32>; 3],
    /// The first edge and the first face index.
    first_edge: u32,
    first_face: u32,
    vertices: Vec<DVec3>,
    edges: Vec<[DVec3; 2]>,
    /// Per face (in index order): the start of its corners, then its normal, in `face_points`.
    face_starts: Vec<u32>,
    face_points: Vec<DVec3>,
    /// Per face, the record its probe reads (`face_probe`): the box it tests first,
    /// so that most misses are rejected without reading the corners, then the normal
    /// and the sides with their planes.
    face_records: FaceRecords,
    bounds: (DVec3, DVec3),
    /// Every element's inflated box, in index order (computed once: the casting tests
    /// it for every candidate the grid proposes).
    boxes: Vec<(DVec3, DVec3)>,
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
        let (normals, deviation) = face_planes(scene);
        let order = spatial_order(scene);
        let mut inverse = [
            vec![0; scene.vertex_count()],
            vec![0; scene.edge_count()],
            vec![0; scene.face_count()],
        ];
        let (mut vertices, mut edges) = (Vec::new(), Vec::new());
        let (mut face_starts, mut face_points) = (Vec::new(), Vec::new());
        for (i, &e) in order.iter().enumerate() {
            match e {
                Element::Vertex(v) => {
                    inverse[0][v.index()] = i as u32;
                    vertices.push(scene.vertex(v));
                }
                Element::Edge(x) => {
                    inverse[1][x.index()] = i as u32;
                    edges.push(scene.edge_points(x));
                }
                Element::Face(f) => {
                    inverse[2][f.index()] = i as u32;
                    face_starts.push(face_points.len() as u32);
                    face_points.extend(scene.face_points(f));
                    face_points.push(normals[f.index()]);
                }
            }
        }
        face_starts.push(face_points.len() as u32);
        let mut face_records = FaceRecords::default();
        for w in face_starts.windows(2) {
            let (s, e) = (w[0] as usize, w[1] as usize);
            face_records.push(&face_points[s..e - 1], face_points[e - 1], eps);
        }
        let first_edge = vertices.len() as u32;
        let first_face = first_edge + edges.len() as u32;
        let mut elements = SceneElements {
            scene,
            eps,
            rho,
            rho_face: rho + 2.0 * deviation,
            order,
            inverse,
            first_edge,
            first_face,
            vertices,
            edges,
            face_starts,
            face_points,
            face_records,
            bounds: (lo, hi),
            boxes: Vec::new(),
        };
        elements.boxes = (0..elements.order.len()).map(|i| elements.compute_bbox(i)).collect();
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
        self.order[i]
    }

    /// The index of an element.
    #[must_use]
    pub fn index_of(&self, e: Element) -> u32 {
        match e {
            Element::Vertex(v) => self.inverse[0][v.index()],
            Element::Edge(x) => self.inverse[1][x.index()],
            Element::Face(f) => self.inverse[2][f.index()],
        }
    }

    /// The unit normal of face `f` (zero for a face without area).
    #[must_use]
    pub fn face_normal(&self, f: FaceId) -> DVec3 {
        match self.geometry(self.inverse[2][f.index()] as usize) {
            Geometry::Polygon(_, n) => n,
            _ => unreachable!("a face index holds a polygon"),
        }
    }

    /// The closest approach of the ray (`t_max` finite) to an element: `(t, dist²)`.
    /// For vertices and edges `t` is the key; for faces it is the first parameter of
    /// smallest distance (the crossing, when the ray crosses the face), at or after the key.
    #[must_use]
    pub fn closest_approach(&self, e: Element, ray: &HalfLine) -> (f64, f64) {
        let i = self.index_of(e);
        if i >= self.first_face {
            return self.face_records.closest((i - self.first_face) as usize, ray);
        }
        match self.geometry(i as usize) {
            Geometry::Point(p) => point_closest(ray, p),
            Geometry::Segment(a, b) => {
                let (t, _, d2) = segment_closest(ray, a, b);
                (t, d2)
            }
            Geometry::Polygon(..) => unreachable!("a vertex or edge index"),
        }
    }

    /// The geometry of element `i`.
    #[inline]
    /// The inflated box of element `i`, from its geometry.
    fn compute_bbox(&self, i: usize) -> (DVec3, DVec3) {
        let grow = |(lo, hi): (DVec3, DVec3), r: f64| (lo - DVec3::splat(r), hi + DVec3::splat(r));
        match self.geometry(i) {
            Geometry::Point(p) => grow((p, p), self.rho),
            Geometry::Segment(a, b) => grow((a.min(b), a.max(b)), self.rho),
            Geometry::Polygon(pts, _) => grow(points_bbox(pts), self.rho_face),
        }
    }

    fn geometry(&self, i: usize) -> Geometry<'_> {
        let i = i as u32;
        if i < self.first_edge {
            Geometry::Point(self.vertices[i as usize])
        } else if i < self.first_face {
            let [a, b] = self.edges[(i - self.first_edge) as usize];
            Geometry::Segment(a, b)
        } else {
            let f = (i - self.first_face) as usize;
            let (s, e) = (self.face_starts[f] as usize, self.face_starts[f + 1] as usize);
            Geometry::Polygon(&self.face_points[s..e - 1], self.face_points[e - 1])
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

#[cfg(test)]
impl SceneElements<'_> {
    /// The probe of element `i` by the reference tests of `fat_probe` on its geometry
    /// (the faces' corners and normal, not their records).
    pub(crate) fn reference_probe(&self, i: usize, ray: &ProbeRay) -> Option<f64> {
        match self.geometry(i) {
            Geometry::Point(p) => super::fat_probe::point_key(ray, p, self.eps),
            Geometry::Segment(a, b) => super::fat_probe::segment_key(ray, a, b, self.eps),
            Geometry::Polygon(pts, n) => super::fat_probe::polygon_key(ray, pts, n, self.eps),
        }
    }

    /// The closest approach of the ray to face index `i` by the reference
    /// [`polygon_closest`](crate::polygon_closest).
    pub(crate) fn reference_face_closest(&self, i: usize, ray: &HalfLine) -> (f64, f64) {
        match self.geometry(i) {
            Geometry::Polygon(pts, n) => super::fat_probe::polygon_closest(ray, pts, n),
            _ => unreachable!("a face index"),
        }
    }

    /// The corners of element `i` (one for a vertex, two for an edge).
    pub(crate) fn corners(&self, i: usize) -> Vec<DVec3> {
        match self.geometry(i) {
            Geometry::Point(p) => vec![p],
            Geometry::Segment(a, b) => vec![a, b],
            Geometry::Polygon(pts, _) => pts.to_vec(),
        }
    }
}

impl SceneElements<'_> {
    /// [`point_key`] of vertex `v` past its first rejection (out of line: the geometry
    /// is read again from its array rather than passed through the stack).
    #[inline(never)]
    fn vertex_key_near(&self, v: usize, ray: &ProbeRay) -> Option<f64> {
        point_key_near(ray, self.vertices[v], self.eps)
    }

    /// [`segment_key`] of edge `x` past its first rejection (out of line, as
    /// [`SceneElements::vertex_key_near`]).
    #[inline(never)]
    fn edge_key_near(&self, x: usize, ray: &ProbeRay) -> Option<f64> {
        let [a, b] = self.edges[x];
        segment_key_near(ray, a, b, self.eps)
    }
}

/// The points of an element.
enum Geometry<'a> {
    Point(DVec3),
    Segment(DVec3, DVec3),
    /// Corners and unit normal.
    Polygon(&'a [DVec3], DVec3),
}

/// All elements: vertices, edges, faces, each ordered by the Morton code of their box
/// centre over the scene's box ([`ORDER_BITS`] per axis), ties by id.
fn spatial_order(scene: &Scene) -> Vec<Element> {
    let (lo, hi) = scene.bbox();
    let cells = f64::from(1u32 << ORDER_BITS);
    let inv = DVec3::splat(cells) / (hi - lo).max(DVec3::splat(f64::MIN_POSITIVE));
    let morton = |c: DVec3| {
        let q = ((c - lo) * inv)
            .to_array()
            .map(|x| (x.max(0.0) as u64).min((1 << ORDER_BITS) - 1));
        (0..ORDER_BITS).fold(0u64, |m, b| {
            m | (((q[0] >> b) & 1) << (3 * b)) | (((q[1] >> b) & 1) << (3 * b + 1)) | (((q[2] >> b) & 1) << (3 * b + 2))
        })
    };
    let centre = |pts: &[DVec3]| {
        let (a, b) = points_bbox(pts);
        0.5 * (a + b)
    };
    let mut keyed: Vec<(u8, u64, Element)> =
        Vec::with_capacity(scene.vertex_count() + scene.edge_count() + scene.face_count());
    keyed.extend(
        (0..scene.vertex_count() as u32).map(|v| (0, morton(scene.vertex(VertexId(v))), Element::Vertex(VertexId(v)))),
    );
    keyed.extend(
        scene
            .edge_ids()
            .map(|e| (1, morton(centre(&scene.edge_points(e))), Element::Edge(e))),
    );
    keyed.extend(scene.face_ids().map(|f| {
        let pts: Vec<DVec3> = scene.face_points(f).collect();
        (2, morton(centre(&pts)), Element::Face(f))
    }));
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, _, e)| e).collect()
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
            let n = pts.iter().enumerate().fold(DVec3::ZERO, |n, (i, &a)| {
                n + (a - c).cross(pts[(i + 1) % pts.len()] - c)
            });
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
        self.order.len()
    }

    fn bbox(&self, i: usize) -> (DVec3, DVec3) {
        self.boxes.get(i).copied().unwrap_or_else(|| self.compute_bbox(i))
    }

    fn intersects_box(&self, i: usize, lo: DVec3, hi: DVec3) -> bool {
        match self.geometry(i) {
            Geometry::Point(p) => {
                let r = DVec3::splat(self.rho);
                boxes_overlap(p - r, p + r, lo, hi)
            }
            Geometry::Segment(a, b) => {
                let r = DVec3::splat(self.rho);
                segment_overlaps_box(a, b, lo - r, hi + r)
            }
            Geometry::Polygon(pts, n) => {
                let r = DVec3::splat(self.rho_face);
                polygon_overlaps_box(pts, n, lo - r, hi + r)
            }
        }
    }

    fn sizing_count(&self) -> usize {
        self.inverse[2].len()
    }

    fn class(&self, i: usize) -> usize {
        usize::from(i as u32 >= self.first_edge) + usize::from(i as u32 >= self.first_face)
    }

    fn bounds(&self) -> (DVec3, DVec3) {
        self.bounds
    }
}

impl FatElements for SceneElements<'_> {
    type Element = Element;

    #[inline]
    fn element(&self, i: usize) -> Element {
        self.order[i]
    }

    #[inline]
    fn probe(&self, i: usize, ray: &ProbeRay) -> Option<f64> {
        let i = i as u32;
        if i < self.first_edge {
            point_key(ray, self.vertices[i as usize], self.eps)
        } else if i < self.first_face {
            let [a, b] = self.edges[(i - self.first_edge) as usize];
            segment_key(ray, a, b, self.eps)
        } else {
            self.face_records.probe((i - self.first_face) as usize, ray, self.eps)
        }
    }

    /// The probes of [`FatElements::probe`], with the rejection each makes first
    /// (`point_line_far`, `segment_lines_far`, the face's probe box) inline in one
    /// loop and the rest of the test out of line, so that the many elements a cell's
    /// list offers and the ray misses cost no call: the same operations on the same
    /// numbers, so the same hits and keys. Inlined into the caller's loop (the grid's
    /// walk), so that its set-up is made once per cast.
    #[inline(always)]
    fn probe_batch(&self, ids: &[u32], ray: &ProbeRay, hit: &mut dyn FnMut(u32, f64)) {
        let (eps, eps2) = (self.eps, self.eps * self.eps);
        for &i in ids {
            let key = if i < self.first_edge {
                if point_line_far(ray, self.vertices[i as usize], eps2) {
                    continue;
                }
                self.vertex_key_near(i as usize, ray)
            } else if i < self.first_face {
                let x = (i - self.first_edge) as usize;
                let [a, b] = self.edges[x];
                if segment_lines_far(ray, a, b, eps2) {
                    continue;
                }
                self.edge_key_near(x, ray)
            } else {
                let f = (i - self.first_face) as usize;
                if !self.face_records.meets_probe_box(f, ray) {
                    continue;
                }
                self.face_records.probe_in_box(f, ray, eps)
            };
            if let Some(t) = key {
                hit(i, t);
            }
        }
    }
}
