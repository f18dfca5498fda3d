//! How much of a convex polygonal area light a receiver point sees (§6.4 soft shadows,
//! §6.5 the shade of a region): a stratified estimate of the visible fraction from fat
//! rays cast from sample points of the light, and an exact-enough decision of whether
//! the whole light is visible, from a grid region query over the pyramid spanned by
//! the point and the light.
//!
//! The light is a convex planar polygon given by its vertices; it emits on the side
//! of the right-hand normal of the vertex order.

use glam::DVec3;

use crate::casting::{CastMode, GridHits, HitSource, cast_esl};
use crate::grid::box_overlap::{points_bbox, polygon_overlaps_box};
use crate::kernel::{Kernel, Sign};
use crate::lines::Line;
use crate::meshing::Shade;
use crate::scene::{Element, FaceId, Scene};
use crate::shadows::{SHADE_END_MARGIN_EPS, face_plane, part_of, point_shade};
use crate::stabbing::Light;

/// The default stratification density: each fan triangle of the light is cut into
/// `8² = 64` congruent sub-triangles (a quadrilateral light gets 128 samples). The
/// estimate's error is then at most `(3·8 − 2)/8² ≈ 0.34` per straight piece of the
/// shadow boundary crossing the light ([`LightSamples::error_bound`]), and in practice
/// far less: only the sub-triangles that piece actually crosses count.
pub const DEFAULT_SAMPLES_PER_SIDE: u32 = 8;

/// The planarity tolerance of a light polygon, relative to its diameter: every vertex
/// lies within this distance (times the diameter) of the plane of the fan's normal
/// through vertex 0. Above f64 rounding of the input coordinates (some 1e-16) by a wide
/// margin, far below any geometric feature: a light beyond it is not planar.
pub const LIGHT_PLANARITY_REL: f64 = 1e-9;

/// The convexity tolerance of a light polygon: the turn at each vertex, as the sine of
/// the angle between the incoming and the outgoing edge, may be this negative (f64
/// rounding of a straight angle) and no more.
pub const LIGHT_CONVEXITY_SIN: f64 = 1e-9;

/// Why a light polygon was refused.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum LightError {
    /// Fewer than three vertices.
    #[error("a light polygon needs 3 vertices, {len} given")]
    TooFewVertices {
        /// The number of vertices given.
        len: usize,
    },
    /// A vertex with a NaN or infinite coordinate.
    #[error("light vertex {vertex} is not finite")]
    NonFinite {
        /// The vertex index.
        vertex: usize,
    },
    /// The polygon has no area.
    #[error("the light polygon has no area")]
    NoArea,
    /// A vertex farther from the light's plane than [`LIGHT_PLANARITY_REL`] allows.
    #[error("light vertex {vertex} lies off the light's plane")]
    NotPlanar {
        /// The vertex index.
        vertex: usize,
    },
    /// A vertex where the polygon turns the wrong way ([`LIGHT_CONVEXITY_SIN`]).
    #[error("the light polygon is not convex at vertex {vertex}")]
    NotConvex {
        /// The vertex index.
        vertex: usize,
    },
    /// A stratification density of zero.
    #[error("the sample density must be at least 1")]
    NoSamples,
}

/// A checked light polygon: its vertices and unit normal (right-hand rule).
#[derive(Clone, Debug, PartialEq)]
struct LightPolygon {
    vertices: Vec<DVec3>,
    normal: DVec3,
}

impl LightPolygon {
    /// Checks that `polygon` is finite, planar, convex, with area (§6.4: a convex
    /// polygonal light).
    fn new(polygon: &[DVec3]) -> Result<LightPolygon, LightError> {
        if polygon.len() < 3 {
            return Err(LightError::TooFewVertices { len: polygon.len() });
        }
        if let Some(vertex) = polygon.iter().position(|v| !v.is_finite()) {
            return Err(LightError::NonFinite { vertex });
        }
        let o = polygon[0];
        let n = polygon
            .windows(2)
            .skip(1)
            .fold(DVec3::ZERO, |n, w| n + (w[0] - o).cross(w[1] - o));
        let normal = n.normalize_or_zero();
        if normal == DVec3::ZERO {
            return Err(LightError::NoArea);
        }
        let (lo, hi) = points_bbox(polygon);
        let size = (hi - lo).length();
        if let Some(vertex) = polygon
            .iter()
            .position(|v| (*v - o).dot(normal).abs() > LIGHT_PLANARITY_REL * size)
        {
            return Err(LightError::NotPlanar { vertex });
        }
        let k = polygon.len();
        for i in 0..k {
            let (a, b, c) = (polygon[(i + k - 1) % k], polygon[i], polygon[(i + 1) % k]);
            let (u, w) = (b - a, c - b);
            let turn = u.cross(w).dot(normal);
            if turn < -LIGHT_CONVEXITY_SIN * u.length() * w.length() {
                return Err(LightError::NotConvex { vertex: i });
            }
        }
        Ok(LightPolygon {
            vertices: polygon.to_vec(),
            normal,
        })
    }

    /// Whether `p` is in front of the light's plane, by more than `eps`.
    fn in_front(&self, p: DVec3, eps: f64) -> bool {
        self.normal.dot(p - self.vertices[0]) > eps
    }
}

/// Deterministic stratified sample points over a light polygon (§6.4: the light's
/// visible part, estimated by sampling).
///
/// **Layout.** The polygon is fan-triangulated from vertex 0; each of its `k − 2`
/// triangles is cut into `n²` congruent sub-triangles (`n` = `per_side`: `n` steps
/// along two sides, `n(n+1)/2` upright and `n(n−1)/2` inverted ones); the sample of a
/// sub-triangle is its centroid and its weight the sub-triangle's area over the
/// polygon's. So there are `(k − 2)·n²` samples, weights summing to 1.
///
/// **Error.** The estimate [`visible_fraction`] differs from the exact visible fraction
/// only through the sub-triangles the boundary of the visible part crosses: each other
/// sub-triangle is wholly visible or wholly hidden, as its centroid is (as long as the
/// ε-fuzz of the fat rays, projected on the light, stays below the sub-triangles'
/// inradius). The error is therefore at most the total weight of the crossed
/// sub-triangles; a straight piece of boundary crosses at most `3n − 2` sub-triangles
/// of each fan triangle, so at most `(3n − 2)/n²` of the weight
/// ([`LightSamples::error_bound`]).
#[derive(Clone, Debug, PartialEq)]
pub struct LightSamples {
    light: LightPolygon,
    per_side: u32,
    points: Vec<DVec3>,
    weights: Vec<f64>,
    cells: Vec<[DVec3; 3]>,
}

impl LightSamples {
    /// Whether `p` of face `f` can see the light at all: `p` in front of the light's
    /// plane and some light vertex in front of `f`, both by more than ε.
    fn sees_light(&self, scene: &Scene, f: FaceId, p: DVec3, eps: f64) -> bool {
        self.light.in_front(p, eps) && !faces_away_from(scene, f, self.vertices(), eps)
    }

    /// The samples of the convex planar `polygon` at `per_side` subdivisions per fan
    /// triangle side (see the type's documentation; [`DEFAULT_SAMPLES_PER_SIDE`]).
    ///
    /// # Errors
    /// [`LightError`] if the polygon is not a finite convex planar polygon with area,
    /// or `per_side` is zero.
    pub fn new(polygon: &[DVec3], per_side: u32) -> Result<LightSamples, LightError> {
        let light = LightPolygon::new(polygon)?;
        if per_side == 0 {
            return Err(LightError::NoSamples);
        }
        let v = &light.vertices;
        let cells: Vec<[DVec3; 3]> = (1..v.len() - 1)
            .flat_map(|i| sub_triangles([v[0], v[i], v[i + 1]], per_side))
            .collect();
        let areas: Vec<f64> = cells.iter().map(|c| triangle_area(*c)).collect();
        let total: f64 = areas.iter().sum();
        if !(total > 0.0 && total.is_finite()) {
            return Err(LightError::NoArea);
        }
        Ok(LightSamples {
            light,
            per_side,
            points: cells.iter().map(|c| (c[0] + c[1] + c[2]) / 3.0).collect(),
            weights: areas.iter().map(|a| a / total).collect(),
            cells,
        })
    }

    /// The number of samples, `(k − 2)·per_side²`.
    #[must_use]
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether there are no samples (never, for a valid light).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The subdivisions per fan triangle side.
    #[must_use]
    pub fn per_side(&self) -> u32 {
        self.per_side
    }

    /// The sample points (sub-triangle centroids), fan triangle by fan triangle.
    #[must_use]
    pub fn points(&self) -> &[DVec3] {
        &self.points
    }

    /// The weights (sub-triangle area over light area), in the order of the points.
    #[must_use]
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The sub-triangle of each sample, in the order of the points.
    #[must_use]
    pub fn cells(&self) -> &[[DVec3; 3]] {
        &self.cells
    }

    /// The light's vertices.
    #[must_use]
    pub fn vertices(&self) -> &[DVec3] {
        &self.light.vertices
    }

    /// The light's unit normal: it emits on this side.
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.light.normal
    }

    /// The documented bound of the estimate's error when the visible part's boundary
    /// inside the light consists of `boundary_pieces` straight pieces:
    /// `min(1, pieces · (3n − 2)/n²)` (see the type's documentation).
    #[must_use]
    pub fn error_bound(&self, boundary_pieces: usize) -> f64 {
        let n = f64::from(self.per_side);
        (boundary_pieces as f64 * (3.0 * n - 2.0) / (n * n)).min(1.0)
    }
}

/// The `n²` congruent sub-triangles of `[a, b, c]`, upright then inverted per row.
fn sub_triangles([a, b, c]: [DVec3; 3], n: u32) -> Vec<[DVec3; 3]> {
    let step = 1.0 / f64::from(n);
    let at = |i: u32, j: u32| a + (b - a) * (f64::from(i) * step) + (c - a) * (f64::from(j) * step);
    let mut out = Vec::with_capacity((n * n) as usize);
    for j in 0..n {
        for i in 0..n - j {
            out.push([at(i, j), at(i + 1, j), at(i, j + 1)]);
            if i + j + 1 < n {
                out.push([at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
            }
        }
    }
    out
}

/// The area of a triangle.
fn triangle_area([a, b, c]: [DVec3; 3]) -> f64 {
    0.5 * (b - a).cross(c - a).length()
}

/// Whether the front side of face `f` (its plane's normal side, by more than `eps`)
/// contains no light vertex: then it sees none of the light (§6.4, as a face turned
/// away from a point light).
#[must_use]
fn faces_away_from(scene: &Scene, f: FaceId, vertices: &[DVec3], eps: f64) -> bool {
    let (p0, n) = face_plane(scene, f);
    let len = n.length();
    if len == 0.0 || !len.is_finite() {
        return true;
    }
    vertices.iter().all(|&l| n.dot(l - p0) / len <= eps)
}

/// The visible fraction of the light at point `p` of face `f` (§6.4), estimated on the
/// samples: the total weight of the samples `q` that light `p` as a point light would
/// ([`point_shade`]: `q` on the front side of `f` by more than ε, and the fat ray from
/// `q` to `p`, cast in [`CastMode::Epsilon`], not blocked farther than
/// [`SHADE_END_MARGIN_EPS`]·ε before `p` by an element that is not part of `f`).
/// 0 when `p` is not in front of the light's plane by more than ε, or when `f`'s front
/// side holds no light vertex. The error bound is [`LightSamples`]'s. Generic over the
/// hit source, so that a wrapper ignoring some faces can be passed.
pub fn visible_fraction<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    samples: &LightSamples,
    f: FaceId,
    p: DVec3,
    eps: f64,
) -> f64
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    if !samples.sees_light(scene, f, p, eps) {
        return 0.0;
    }
    let mut sum = 0.0;
    for (&q, &w) in samples.points.iter().zip(&samples.weights) {
        if point_shade(k, scene, hits, Light::Point(q), f, p, eps) == Shade::Lit {
            sum += w;
        }
    }
    sum.min(1.0)
}

/// Whether some point of the light is visible from `p` of face `f`, by the rule of
/// [`visible_fraction`] for each point, stopping at the first one: the cheap test
/// between umbra and penumbra. The points tried are the light's vertices, then
/// `per_side` points along each of its edges (the centres of the sample cells' sides
/// there), then the samples: the part of the light seen from the penumbra of one
/// convex occluder always reaches the light's boundary, and near the umbra it is a
/// thin wedge at a light vertex or along a light edge that no interior sample meets
/// (a region between the VsE boundaries of two light vertices through one edge).
pub fn light_partly_visible<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    samples: &LightSamples,
    f: FaceId,
    p: DVec3,
    eps: f64,
) -> bool
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    if !samples.sees_light(scene, f, p, eps) {
        return false;
    }
    let ls = samples.vertices();
    let n = samples.per_side().max(1);
    let on_edges = (0..ls.len()).flat_map(|i| {
        let (a, b) = (ls[i], ls[(i + 1) % ls.len()]);
        (0..n).map(move |j| a + (b - a) * ((f64::from(j) + 0.5) / f64::from(n)))
    });
    ls.iter()
        .copied()
        .chain(on_edges)
        .chain(samples.points.iter().copied())
        .any(|q| point_shade(k, scene, hits, Light::Point(q), f, p, eps) == Shade::Lit)
}

/// The shade of a point from its light visibility (§6.5): [`Shade::Lit`] iff the whole
/// light is visible (`full`, from [`light_fully_visible`]); [`Shade::Umbra`] iff the
/// fraction is 0 (or not a number) — the fraction is sampled, so a visible part smaller
/// than every sample's cell may be missed; [`Shade::Penumbra`] otherwise.
#[must_use]
pub fn shade_of_fraction(full: bool, fraction: f64) -> Shade {
    if full {
        Shade::Lit
    } else if fraction > 0.0 {
        Shade::Penumbra
    } else {
        Shade::Umbra
    }
}

/// Whether point `p` of face `f` sees the whole light (§6.4: outside every penumbra):
/// `p` is in front of the light's plane and every light vertex in front of `f`, both by
/// more than ε, and no scene element other than `f` and its edges and vertices comes
/// within ε of the pyramid spanned by `p` and the light (the solid of the segments from
/// `p` to the light's points).
///
/// The candidates come from a grid region query over the pyramid's box (the traversal
/// bounded to a volume by a hit-cube predicate, as §6.4 does with the hourglass), cells
/// kept by a conservative box–pyramid test (each pyramid face against the box, by separating
/// axes, or the box's centre inside the pyramid). Each candidate is decided by its
/// contact with the pyramid, by exact orientations (a corner inside, an edge through a
/// boundary triangle, a pyramid edge through one of its triangles), or else by the f64
/// closest-point distances between its corners, edges and triangles and the pyramid's
/// boundary triangles, edges and corners, against ε. **Tolerance:** those distances err
/// by a few ulps of the coordinates' magnitude `L` (Ericson's formulas; not certified,
/// more for sliver triangles), so the answer is the exact one for some ε' within about
/// `8·u·L` of ε, below `EPS_TEST_ETA·ε` when `ε ≥ EPS_TEST_MIN_RELATIVE_EPS·L` (the
/// bound of the kernel's ε-tests, which the ground truth's exclusion at ε(1 + η) uses).
/// Unlike the sampled rule there is no margin at `p`: an element within ε of
/// `p` itself (another face through a vertex of `f` near which `p` lies) hides part of
/// the light here. First, the fat rays from the light's vertices to `p`: an element
/// blocking one is confirmed by the same test, so this shortcut changes no answer.
///
/// # Errors
/// [`LightError`] if `polygon` is not a light polygon.
pub fn light_fully_visible<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    hits: &GridHits<'_, K>,
    polygon: &[DVec3],
    f: FaceId,
    p: DVec3,
    eps: f64,
) -> Result<bool, LightError> {
    light_fully_visible_ignoring(k, scene, hits, polygon, f, p, eps, &[])
}

/// [`light_fully_visible`], with the faces `ignore` (sorted) taken out of the scene:
/// the faces that contain the light within ε ([`support_faces`](super::support_faces)),
/// which do not occlude it (§6.4: the Cornell box's lamp lies in its ceiling).
///
/// # Errors
/// [`LightError`] if `polygon` is not a light polygon.
#[allow(clippy::too_many_arguments)]
pub fn light_fully_visible_ignoring<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    hits: &GridHits<'_, K>,
    polygon: &[DVec3],
    f: FaceId,
    p: DVec3,
    eps: f64,
    ignore: &[FaceId],
) -> Result<bool, LightError> {
    let skip = |e: Element| part_of(scene, e, f) || matches!(e, Element::Face(g) if ignore.binary_search(&g).is_ok());
    let light = LightPolygon::new(polygon)?;
    if !light.in_front(p, eps) || !p.is_finite() {
        return Ok(false);
    }
    let (p0, n) = face_plane(scene, f);
    let len = n.length();
    if len == 0.0 || !len.is_finite() || light.vertices.iter().any(|&l| n.dot(l - p0) / len <= eps) {
        return Ok(false);
    }
    let pyramid = Pyramid::new(k, p, &light.vertices);
    if let Some(e) = vertex_ray_blocker(k, scene, hits, &light.vertices, f, p, eps)
        && !skip(e)
        && element_near_pyramid(k, scene, &pyramid, e, eps)
    {
        return Ok(false);
    }
    Ok(!pyramid_candidates(hits, &pyramid, eps)
        .into_iter()
        .map(|i| hits.elements().element_of(i as usize))
        .any(|e| !skip(e) && element_near_pyramid(k, scene, &pyramid, e, eps)))
}

/// The element blocking a fat ray from a light vertex to `p` (the rule of
/// [`point_shade`]), if any.
fn vertex_ray_blocker<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    vertices: &[DVec3],
    f: FaceId,
    p: DVec3,
    eps: f64,
) -> Option<Element>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    vertices.iter().find_map(|&l| {
        let line = Line::new(l, p);
        let b = cast_esl(k, scene, hits, line, &[], eps, CastMode::Epsilon).blocker?;
        let before = (1.0 - b.t) * line.dir().length() > SHADE_END_MARGIN_EPS * eps;
        (before && !part_of(scene, b.element, f)).then_some(b.element)
    })
}

/// The grid's elements in the cells that may meet the ε-neighbourhood of the pyramid,
/// sorted, without repeats.
fn pyramid_candidates<K: Kernel + ?Sized>(hits: &GridHits<'_, K>, pyramid: &Pyramid, eps: f64) -> Vec<u32> {
    // The grid stores each element in every cell its ε-inflated box meets, so the cells
    // meeting the pyramid itself hold every element within ε of it; the box is padded
    // by ε more against rounding of the separating-axis tests.
    let pad = DVec3::splat(eps);
    let (lo, hi) = points_bbox(&pyramid.corners);
    let keep = |a: DVec3, b: DVec3| pyramid.meets_box(a - pad, b + pad);
    let mut out = Vec::new();
    hits.grid()
        .visit_region_within((lo - pad, hi + pad), &keep, &mut |cell| out.extend_from_slice(cell));
    out.sort_unstable();
    out.dedup();
    out
}

/// The pyramid spanned by an apex and a convex light polygon: its boundary triangles
/// (the sides `(p, lᵢ, lᵢ₊₁)` and the base fan `(l₀, lᵢ, lᵢ₊₁)`), each with the side
/// the interior lies on.
struct Pyramid {
    corners: Vec<DVec3>,
    faces: Vec<[DVec3; 3]>,
    inner: Vec<Sign>,
    /// The pyramid's edges (with the base fan's diagonals, which lie inside it).
    edges: Vec<[DVec3; 2]>,
}

impl Pyramid {
    fn new<K: Kernel + ?Sized>(k: &K, p: DVec3, light: &[DVec3]) -> Pyramid {
        let n = light.len();
        let mut faces: Vec<[DVec3; 3]> = (0..n).map(|i| [p, light[i], light[(i + 1) % n]]).collect();
        faces.extend((1..n - 1).map(|i| [light[0], light[i], light[i + 1]]));
        let centre = 0.5 * (p + light.iter().sum::<DVec3>() / n as f64);
        let inner = faces.iter().map(|t| k.orient3d(t[0], t[1], t[2], centre)).collect();
        let mut edges: Vec<[DVec3; 2]> = (0..n)
            .flat_map(|i| [[p, light[i]], [light[i], light[(i + 1) % n]]])
            .collect();
        edges.extend((2..n - 1).map(|i| [light[0], light[i]]));
        let mut corners = vec![p];
        corners.extend_from_slice(light);
        Pyramid {
            corners,
            faces,
            inner,
            edges,
        }
    }

    /// Whether `x` lies in the closed pyramid (exact orientations).
    fn contains<K: Kernel + ?Sized>(&self, k: &K, x: DVec3) -> bool {
        self.faces.iter().zip(&self.inner).all(|(t, &s)| {
            let side = k.orient3d(t[0], t[1], t[2], x);
            side == Sign::Zero || side == s
        })
    }

    /// Conservatively, whether the box meets the pyramid: some face meets it (separating
    /// axes) or its centre is inside (a box inside the pyramid meets no face).
    fn meets_box(&self, lo: DVec3, hi: DVec3) -> bool {
        let c = 0.5 * (lo + hi);
        self.faces.iter().any(|t| {
            let n = (t[1] - t[0]).cross(t[2] - t[0]);
            polygon_overlaps_box(t, n, lo, hi)
        }) || self.contains_plain(c)
    }

    /// [`Pyramid::contains`] in plain f64, for the box test (the box is padded).
    fn contains_plain(&self, x: DVec3) -> bool {
        self.faces.iter().zip(&self.inner).all(|(t, &s)| {
            let d = (t[1] - t[0]).cross(t[2] - t[0]).dot(x - t[0]);
            Sign::of(d) == s || d == 0.0
        })
    }
}

/// Whether element `e` comes within ε of the pyramid: it meets it (a corner inside, one
/// of its edges crossing a boundary triangle, or a pyramid edge crossing one of its
/// triangles, all by exact orientations), or the closest-point distance from one of its
/// corners, edges or triangles to a boundary triangle, edge or corner is at most ε
/// (f64; see [`light_fully_visible`]).
fn element_near_pyramid<K: Kernel + ?Sized>(k: &K, scene: &Scene, pyramid: &Pyramid, e: Element, eps: f64) -> bool {
    let eps2 = eps * eps;
    match e {
        Element::Vertex(v) => {
            let x = scene.vertex(v);
            pyramid.contains(k, x) || pyramid.faces.iter().any(|t| point_triangle_dist2(x, *t) <= eps2)
        }
        Element::Edge(id) => segment_near_pyramid(k, pyramid, scene.edge_points(id), eps2),
        Element::Face(g) => {
            let pts: Vec<DVec3> = scene.face_points(g).collect();
            (1..pts.len().saturating_sub(1))
                .any(|i| triangle_near_pyramid(k, pyramid, [pts[0], pts[i], pts[i + 1]], eps2))
        }
    }
}

/// [`element_near_pyramid`] for a segment.
fn segment_near_pyramid<K: Kernel + ?Sized>(k: &K, pyramid: &Pyramid, [a, b]: [DVec3; 2], eps2: f64) -> bool {
    pyramid.contains(k, a)
        || pyramid.faces.iter().any(|t| segment_crosses_triangle(k, [a, b], *t))
        || pyramid.faces.iter().any(|t| {
            point_triangle_dist2(a, *t) <= eps2
                || point_triangle_dist2(b, *t) <= eps2
                || (0..3).any(|i| segment_segment_dist2([a, b], [t[i], t[(i + 1) % 3]]) <= eps2)
        })
}

/// [`element_near_pyramid`] for a triangle.
fn triangle_near_pyramid<K: Kernel + ?Sized>(k: &K, pyramid: &Pyramid, tri: [DVec3; 3], eps2: f64) -> bool {
    let sides = [[tri[0], tri[1]], [tri[1], tri[2]], [tri[2], tri[0]]];
    sides.iter().any(|s| segment_near_pyramid(k, pyramid, *s, eps2))
        || pyramid.edges.iter().any(|s| segment_crosses_triangle(k, *s, tri))
        || pyramid.corners.iter().any(|&c| point_triangle_dist2(c, tri) <= eps2)
}

/// Whether the closed segment meets the closed triangle, by exact orientations; `false`
/// when they are coplanar (the distance tests decide that case).
fn segment_crosses_triangle<K: Kernel + ?Sized>(k: &K, [a, b]: [DVec3; 2], [u, v, w]: [DVec3; 3]) -> bool {
    let (sa, sb) = (k.orient3d(u, v, w, a), k.orient3d(u, v, w, b));
    if sa == sb {
        return false;
    }
    let s = [k.orient3d(a, b, u, v), k.orient3d(a, b, v, w), k.orient3d(a, b, w, u)];
    !(s.contains(&Sign::Positive) && s.contains(&Sign::Negative))
}

/// The squared distance from `x` to the closed triangle (Ericson, *Real-Time Collision
/// Detection* §5.1.5, by Voronoi regions).
fn point_triangle_dist2(x: DVec3, [a, b, c]: [DVec3; 3]) -> f64 {
    let (ab, ac, ax) = (b - a, c - a, x - a);
    let (d1, d2) = (ab.dot(ax), ac.dot(ax));
    if d1 <= 0.0 && d2 <= 0.0 {
        return ax.length_squared();
    }
    let bx = x - b;
    let (d3, d4) = (ab.dot(bx), ac.dot(bx));
    if d3 >= 0.0 && d4 <= d3 {
        return bx.length_squared();
    }
    let cx = x - c;
    let (d5, d6) = (ab.dot(cx), ac.dot(cx));
    if d6 >= 0.0 && d5 <= d6 {
        return cx.length_squared();
    }
    let (vc, vb, va) = (d1 * d4 - d3 * d2, d5 * d2 - d1 * d6, d3 * d6 - d5 * d4);
    let closest = if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        a + ab * (d1 / (d1 - d3))
    } else if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        a + ac * (d2 / (d2 - d6))
    } else if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))
    } else {
        let den = va + vb + vc;
        if den == 0.0 || !den.is_finite() {
            // A triangle without area: its sides hold every point.
            return [[a, b], [b, c], [c, a]]
                .iter()
                .map(|s| point_segment_dist2(x, *s))
                .fold(f64::INFINITY, f64::min);
        }
        a + ab * (vb / den) + ac * (vc / den)
    };
    (x - closest).length_squared()
}

/// The squared distance from `x` to the closed segment.
fn point_segment_dist2(x: DVec3, [a, b]: [DVec3; 2]) -> f64 {
    let d = b - a;
    let ll = d.length_squared();
    let t = if ll > 0.0 {
        ((x - a).dot(d) / ll).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (x - (a + t * d)).length_squared()
}

/// The squared distance between two closed segments: the least of the four
/// endpoint–segment distances and, when the segments' lines cross between both
/// segments' ends, the distance of the lines there.
fn segment_segment_dist2([a, b]: [DVec3; 2], [c, d]: [DVec3; 2]) -> f64 {
    let ends = point_segment_dist2(a, [c, d])
        .min(point_segment_dist2(b, [c, d]))
        .min(point_segment_dist2(c, [a, b]))
        .min(point_segment_dist2(d, [a, b]));
    let (u, v, w) = (b - a, d - c, a - c);
    let (uu, uv, vv, uw, vw) = (u.dot(u), u.dot(v), v.dot(v), u.dot(w), v.dot(w));
    let den = uu * vv - uv * uv;
    if den <= 0.0 || den.is_nan() {
        return ends;
    }
    let (s, t) = ((uv * vw - vv * uw) / den, (uu * vw - uv * uw) / den);
    if (0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t) {
        ends.min(((a + s * u) - (c + t * v)).length_squared())
    } else {
        ends
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::FilteredKernel;
    use crate::scene::{VertexId, spheres_over_floor};

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    #[test]
    fn samples_tile_the_light() {
        let quad = [v(0., 2., 0.), v(1., 2., 0.), v(1., 2., 1.), v(0., 2., 1.)];
        for n in [1, 2, 5] {
            let s = LightSamples::new(&quad, n).expect("a valid light");
            assert_eq!(s.len(), 2 * (n * n) as usize);
            let sum: f64 = s.weights().iter().sum();
            assert!((sum - 1.0).abs() < 1e-12, "weights sum to {sum}");
            let area: f64 = s.cells().iter().map(|c| triangle_area(*c)).sum();
            assert!((area - 1.0).abs() < 1e-12, "cells cover area {area}");
            assert!(s.points().iter().all(|p| p.y == 2.0 && (0.0..=1.0).contains(&p.x)));
        }
        // Counter-clockwise seen from below: emits downwards.
        let s = LightSamples::new(&quad, 1).expect("a valid light");
        assert_eq!(s.normal(), v(0., -1., 0.));
    }

    #[test]
    fn bad_lights_are_refused() {
        let a = [v(0., 0., 0.), v(1., 0., 0.)];
        assert_eq!(LightSamples::new(&a, 4), Err(LightError::TooFewVertices { len: 2 }));
        let line = [v(0., 0., 0.), v(1., 0., 0.), v(2., 0., 0.)];
        assert_eq!(LightSamples::new(&line, 4), Err(LightError::NoArea));
        let bent = [v(0., 0., 0.), v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.5)];
        assert!(matches!(LightSamples::new(&bent, 4), Err(LightError::NotPlanar { .. })));
        let dart = [
            v(0., 0., 0.),
            v(2., 0., 0.),
            v(1., 0.5, 0.),
            v(2., 2., 0.),
            v(0., 2., 0.),
        ];
        assert_eq!(LightSamples::new(&dart, 4), Err(LightError::NotConvex { vertex: 2 }));
        let nan = [v(0., 0., 0.), v(1., f64::NAN, 0.), v(0., 1., 0.)];
        assert_eq!(LightSamples::new(&nan, 4), Err(LightError::NonFinite { vertex: 1 }));
        let tri = [v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)];
        assert_eq!(LightSamples::new(&tri, 0), Err(LightError::NoSamples));
    }

    #[test]
    fn closest_point_distances() {
        let t = [v(0., 0., 0.), v(2., 0., 0.), v(0., 2., 0.)];
        assert_eq!(point_triangle_dist2(v(0.5, 0.5, 3.), t), 9.0);
        assert_eq!(point_triangle_dist2(v(-1., -1., 0.), t), 2.0);
        assert_eq!(point_triangle_dist2(v(2., 2., 0.), t), 2.0);
        assert_eq!(point_triangle_dist2(v(1., -2., 0.), t), 4.0);
        let d = segment_segment_dist2([v(-1., 0., 1.), v(1., 0., 1.)], [v(0., -1., 0.), v(0., 1., 0.)]);
        assert_eq!(d, 1.0);
        let d = segment_segment_dist2([v(0., 0., 0.), v(1., 0., 0.)], [v(3., 0., 0.), v(4., 0., 0.)]);
        assert_eq!(d, 4.0);
    }

    #[test]
    fn error_bound_formula() {
        let tri = [v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)];
        let s = LightSamples::new(&tri, 8).expect("a valid light");
        assert_eq!(s.error_bound(0), 0.0);
        assert_eq!(s.error_bound(1), 22.0 / 64.0);
        assert_eq!(s.error_bound(3), 1.0);
    }

    /// [`light_fully_visible`] with every element of the scene tested, neither the grid
    /// nor the vertex rays.
    fn brute_fully_visible(k: &FilteredKernel, scene: &Scene, light: &[DVec3], f: FaceId, p: DVec3, eps: f64) -> bool {
        let pyramid = Pyramid::new(k, p, light);
        let elements = (0..scene.vertex_count() as u32)
            .map(|v| Element::Vertex(VertexId(v)))
            .chain(scene.edge_ids().map(Element::Edge))
            .chain(scene.face_ids().map(Element::Face));
        let mut elements = elements;
        !elements.any(|e| !part_of(scene, e, f) && element_near_pyramid(k, scene, &pyramid, e, eps))
    }

    #[test]
    fn grid_region_query_misses_no_element() {
        let scene = spheres_over_floor(2000);
        let k = FilteredKernel::new();
        let eps = scene.default_eps();
        let hits = GridHits::new(&scene, &k, eps);
        let (lo, hi) = scene.bbox();
        let c = 0.5 * (lo + hi);
        let (y, r) = (hi.y + 0.5 * (hi - lo).max_element(), 0.2 * (hi - lo).max_element());
        let light = [
            v(c.x - r, y, c.z - r),
            v(c.x + r, y, c.z - r),
            v(c.x + r, y, c.z + r),
            v(c.x - r, y, c.z + r),
        ];
        let (mut full, mut judged) = (0, 0);
        // Sphere faces' centroids, and a grid of points on the floor (the last face).
        let floor = FaceId(scene.face_count() as u32 - 1);
        let corners: Vec<DVec3> = scene.face_points(floor).collect();
        let (flo, fhi) = points_bbox(&corners);
        let on_floor = (1..12).flat_map(|i| {
            (1..12).map(move |j| {
                let (a, b) = (f64::from(i) / 12.0, f64::from(j) / 12.0);
                (
                    floor,
                    v(flo.x + a * (fhi.x - flo.x), flo.y, flo.z + b * (fhi.z - flo.z)),
                )
            })
        });
        let on_spheres = scene
            .face_ids()
            .step_by(13)
            .map(|f| (f, scene.face_points(f).sum::<DVec3>() / scene.face(f).len() as f64));
        for (f, p) in on_spheres.chain(on_floor) {
            let got = light_fully_visible(&k, &scene, &hits, &light, f, p, eps).expect("a valid light");
            let (p0, n) = face_plane(&scene, f);
            let front = light.iter().all(|&l| n.dot(l - p0) / n.length() > eps) && p.y < y - eps;
            if !front {
                assert!(!got, "face {f:?} does not face the whole light");
                continue;
            }
            judged += 1;
            let want = brute_fully_visible(&k, &scene, &light, f, p, eps);
            assert_eq!(got, want, "face {f:?} at {p}");
            full += usize::from(got);
        }
        assert!(
            full > 0 && full < judged,
            "both outcomes among {judged} points ({full} fully visible)"
        );
    }

    #[test]
    fn shade_rule() {
        assert_eq!(shade_of_fraction(true, 0.7), Shade::Lit);
        assert_eq!(shade_of_fraction(false, 1.0), Shade::Penumbra);
        assert_eq!(shade_of_fraction(false, 0.0), Shade::Umbra);
        assert_eq!(shade_of_fraction(false, f64::NAN), Shade::Umbra);
    }
}
