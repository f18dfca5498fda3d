//! How much of a convex polygonal area light a receiver point sees (§6.4 soft shadows,
//! §6.5 the shade of a region): a stratified estimate of the visible fraction from fat
//! rays cast from sample points of the light; whether the whole light is visible is
//! [`light_fully_visible`](super::light_fully_visible) (`soft_pyramid`).
//!
//! The light is a convex planar polygon given by its vertices; it emits on the side
//! of the right-hand normal of the vertex order.

use glam::DVec3;

use crate::casting::HitSource;
use crate::grid::box_overlap::points_bbox;
use crate::kernel::Kernel;
use crate::meshing::Shade;
use crate::scene::{FaceId, Scene};
use crate::shadows::{face_plane, point_shade};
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
pub(super) struct LightPolygon {
    /// The vertices, in order.
    pub(super) vertices: Vec<DVec3>,
    normal: DVec3,
}

impl LightPolygon {
    /// Checks that `polygon` is finite, planar, convex, with area (§6.4: a convex
    /// polygonal light).
    pub(super) fn new(polygon: &[DVec3]) -> Result<LightPolygon, LightError> {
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
    pub(super) fn in_front(&self, p: DVec3, eps: f64) -> bool {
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
/// `q` to `p`, cast in [`CastMode::Epsilon`](crate::CastMode::Epsilon), not blocked farther than
/// [`SHADE_END_MARGIN_EPS`](crate::SHADE_END_MARGIN_EPS)·ε before `p` by an element that is not part of `f`).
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
/// light is visible (`full`, from [`light_fully_visible`](crate::light_fully_visible)); [`Shade::Umbra`] iff the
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

#[cfg(test)]
mod tests {
    use super::*;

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
    fn error_bound_formula() {
        let tri = [v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)];
        let s = LightSamples::new(&tri, 8).expect("a valid light");
        assert_eq!(s.error_bound(0), 0.0);
        assert_eq!(s.error_bound(1), 22.0 / 64.0);
        assert_eq!(s.error_bound(3), 1.0);
    }

    #[test]
    fn shade_rule() {
        assert_eq!(shade_of_fraction(true, 0.7), Shade::Lit);
        assert_eq!(shade_of_fraction(false, 1.0), Shade::Penumbra);
        assert_eq!(shade_of_fraction(false, 0.0), Shade::Umbra);
        assert_eq!(shade_of_fraction(false, f64::NAN), Shade::Umbra);
    }
}
