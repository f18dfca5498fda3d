//! Whether a receiver point sees the whole of a convex polygonal area light (§6.4:
//! outside every penumbra; §6.5 the shade of a region), decided without sampling: no
//! scene element comes within ε of the pyramid spanned by the point and the light,
//! found by a grid region query over the pyramid.

use glam::DVec3;

use super::soft_fraction::{LightError, LightPolygon};
use crate::casting::{CastMode, GridHits, HitSource, cast_esl};
use crate::grid::box_overlap::{points_bbox, polygon_overlaps_box};
use crate::kernel::{Kernel, Sign};
use crate::lines::Line;
use crate::scene::{Element, FaceId, Scene};
use crate::shadows::{SHADE_END_MARGIN_EPS, face_plane, part_of};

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
    use crate::grid::box_overlap::points_bbox;
    use crate::kernel::FilteredKernel;
    use crate::scene::{VertexId, spheres_over_floor};

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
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
}
