//! The exact visible fraction of a convex polygonal area light (§6.4 soft shadows),
//! and the exclusion test of the soft-shadow ground truth.
//!
//! A point `x` of a face hides the light point `q` from `p` when it lies on the open
//! segment `(p, q)`; the points that can do so are those of the pyramid spanned by `p`
//! and the light, strictly between `p` and the light's plane. Each occluder triangle is
//! clipped to the pyramid and projected centrally from `p` onto the light's plane; the
//! hidden part of the light is the union of these convex polygons, whose area an exact
//! sweep computes. Everything is rational: the 2D coordinates are the light plane's
//! points with the coordinate of the normal's largest axis dropped, an affine map that
//! keeps ratios of areas.

use rug::Rational;

use crate::error::OracleError;
use crate::exact_number::{P3, V3, cross, dot, eps_squared, point, point_segment_dist2, points, sub};
use crate::mesh::{ExactMesh, Mesh, cycle_edges};

/// Why the exact fraction was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FractionError {
    /// The mesh or a point was refused ([`OracleError`]; a light of fewer than three
    /// vertices is [`OracleError::PolygonTooSmall`]).
    Oracle(OracleError),
    /// The light has no area.
    LightNoArea,
    /// A light vertex off the plane of the light's normal through vertex 0, exactly.
    LightNotPlanar {
        /// The vertex index.
        vertex: usize,
    },
    /// A light vertex where the polygon turns against its normal, exactly.
    LightNotConvex {
        /// The vertex index.
        vertex: usize,
    },
    /// An ignored face id the mesh does not have.
    IgnoredFaceOutOfRange {
        /// The face id.
        face: u32,
    },
}

impl From<OracleError> for FractionError {
    fn from(e: OracleError) -> Self {
        Self::Oracle(e)
    }
}

impl std::fmt::Display for FractionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Self::Oracle(e) => write!(f, "{e}"),
            Self::LightNoArea => write!(f, "the light has no area"),
            Self::LightNotPlanar { vertex } => write!(f, "light vertex {vertex} is off the light's plane"),
            Self::LightNotConvex { vertex } => write!(f, "the light is not convex at vertex {vertex}"),
            Self::IgnoredFaceOutOfRange { face } => write!(f, "ignored face {face} out of range"),
        }
    }
}

impl std::error::Error for FractionError {}

/// A 2D rational point.
type Q2 = [Rational; 2];

/// The exact light: vertices, normal (right-hand rule, not normalised), the axes kept
/// in the 2D basis.
struct ExactLight {
    vertices: Vec<V3>,
    normal: V3,
    axes: [usize; 2],
}

impl ExactLight {
    fn new(light: &[P3]) -> Result<Self, FractionError> {
        if light.len() < 3 {
            return Err(OracleError::PolygonTooSmall { len: light.len() }.into());
        }
        let vertices = points(light)?;
        let o = &vertices[0];
        let mut normal = [Rational::new(), Rational::new(), Rational::new()];
        for w in vertices[1..].windows(2) {
            let c = cross(&sub(&w[0], o), &sub(&w[1], o));
            for (n, x) in normal.iter_mut().zip(c) {
                *n += x;
            }
        }
        if normal.iter().all(Rational::is_zero) {
            return Err(FractionError::LightNoArea);
        }
        if let Some(vertex) = vertices.iter().position(|v| !dot(&sub(v, o), &normal).is_zero()) {
            return Err(FractionError::LightNotPlanar { vertex });
        }
        let k = vertices.len();
        for i in 0..k {
            let (a, b, c) = (&vertices[(i + k - 1) % k], &vertices[i], &vertices[(i + 1) % k]);
            if dot(&cross(&sub(b, a), &sub(c, b)), &normal).is_negative() {
                return Err(FractionError::LightNotConvex { vertex: i });
            }
        }
        let big = (0..3)
            .max_by(|&a, &b| normal[a].clone().abs().cmp(&normal[b].clone().abs()))
            .unwrap_or(2);
        let axes = match big {
            0 => [1, 2],
            1 => [2, 0],
            _ => [0, 1],
        };
        Ok(Self { vertices, normal, axes })
    }

    /// The scaled height `n·(x − l₀)`: positive on the emitting side.
    fn height(&self, x: &V3) -> Rational {
        dot(&self.normal, &sub(x, &self.vertices[0]))
    }

    /// The 2D coordinates of a point of the light's plane.
    fn flat(&self, x: &V3) -> Q2 {
        [x[self.axes[0]].clone(), x[self.axes[1]].clone()]
    }
}

/// The exact visible fraction of the convex planar `light` (emitting on the side of the
/// right-hand normal of its vertex order) from `p` (§6.4): the area of the light points
/// `q` whose open segment `(p, q)` meets no face of `mesh` outside `ignore`, over the
/// light's area. 0 when `p` is not strictly in front of the light. Faces are split into
/// fan triangles; a triangle in the light's plane, or in a plane through `p`, hides no
/// area (its projection is flat) and is skipped.
///
/// # Errors
/// [`FractionError`] for a non-finite input, an invalid mesh or ignored face, or a light
/// that is not an exactly planar convex polygon with area.
pub fn exact_visible_fraction(mesh: &Mesh, light: &[P3], p: &P3, ignore: &[u32]) -> Result<Rational, FractionError> {
    let em = ExactMesh::new(mesh)?;
    if let Some(&face) = ignore.iter().find(|&&f| f as usize >= mesh.faces.len()) {
        return Err(FractionError::IgnoredFaceOutOfRange { face });
    }
    let light = ExactLight::new(light)?;
    let p = point(*p)?;
    let hp = light.height(&p);
    if !hp.is_positive() {
        return Ok(Rational::new());
    }
    let cuts = pyramid_half_spaces(&light, &p);
    let mut shadows = Vec::new();
    for (f, cycle) in em.faces() {
        if ignore.contains(&f) {
            continue;
        }
        let pts = em.face_points(cycle);
        for i in 1..pts.len() - 1 {
            let tri = [pts[0].clone(), pts[i].clone(), pts[i + 1].clone()];
            if let Some(shadow) = project_triangle(&light, &p, &hp, &cuts, &tri) {
                shadows.push(shadow);
            }
        }
    }
    let flat: Vec<Q2> = light.vertices.iter().map(|v| light.flat(v)).collect();
    let total = polygon_area2(&flat).abs();
    let hidden = union_area2(&shadows);
    Ok(Rational::from(1) - hidden / total)
}

/// A half-space `w·x + c ≥ 0`.
struct HalfSpace {
    w: V3,
    c: Rational,
}

impl HalfSpace {
    fn value(&self, x: &V3) -> Rational {
        dot(&self.w, x) + &self.c
    }
}

/// The half-spaces of the pyramid spanned by `p` and the light: the light's front side,
/// and for each light edge the side of the plane through `p` and the edge that holds
/// the light's vertex centroid.
fn pyramid_half_spaces(light: &ExactLight, p: &V3) -> Vec<HalfSpace> {
    let n = light.vertices.len();
    let base = HalfSpace {
        w: light.normal.clone(),
        c: -dot(&light.normal, &light.vertices[0]),
    };
    let mut centroid = [Rational::new(), Rational::new(), Rational::new()];
    for v in &light.vertices {
        for (c, x) in centroid.iter_mut().zip(v) {
            *c += x;
        }
    }
    for c in &mut centroid {
        *c /= n as u32;
    }
    let mut out = vec![base];
    for i in 0..n {
        let w = cross(&sub(&light.vertices[i], p), &sub(&light.vertices[(i + 1) % n], p));
        let mut h = HalfSpace { c: -dot(&w, p), w };
        if h.value(&centroid).is_negative() {
            h.w = h.w.map(|x| -x);
            h.c = -h.c;
        }
        out.push(h);
    }
    out
}

/// The central projection from `p` onto the light's plane of the part of `tri` inside
/// the pyramid, as a 2D convex polygon; `None` when that part is flat or empty.
fn project_triangle(light: &ExactLight, p: &V3, hp: &Rational, cuts: &[HalfSpace], tri: &[V3; 3]) -> Option<Vec<Q2>> {
    let heights = tri.each_ref().map(|x| light.height(x));
    if heights.iter().all(Rational::is_zero) {
        return None;
    }
    let normal = cross(&sub(&tri[1], &tri[0]), &sub(&tri[2], &tri[0]));
    if dot(&normal, &sub(p, &tri[0])).is_zero() {
        return None;
    }
    let mut poly: Vec<V3> = tri.to_vec();
    for h in cuts {
        poly = clip(&poly, h);
        if poly.len() < 3 {
            return None;
        }
    }
    let flat = poly
        .iter()
        .map(|x| {
            // q = p + (x − p)·h_p/(h_p − h(x)); h(x) < h_p inside the pyramid, x ≠ p.
            let s = Rational::from(hp / &(Rational::from(hp - &light.height(x))));
            let q: V3 = [0, 1, 2].map(|a| Rational::from(&x[a] - &p[a]) * &s + &p[a]);
            light.flat(&q)
        })
        .collect();
    Some(flat)
}

/// Sutherland–Hodgman: the part of the convex polygon where `h ≥ 0`.
fn clip(poly: &[V3], h: &HalfSpace) -> Vec<V3> {
    let values: Vec<Rational> = poly.iter().map(|x| h.value(x)).collect();
    let mut out = Vec::new();
    for i in 0..poly.len() {
        let j = (i + 1) % poly.len();
        let (ga, gb) = (&values[i], &values[j]);
        if !ga.is_negative() {
            out.push(poly[i].clone());
        }
        if (ga.is_positive() && gb.is_negative()) || (ga.is_negative() && gb.is_positive()) {
            let t = Rational::from(ga / &Rational::from(ga - gb));
            let x: V3 =
                [0, 1, 2].map(|a| Rational::from(&poly[i][a] + &(Rational::from(&poly[j][a] - &poly[i][a]) * &t)));
            out.push(x);
        }
    }
    out
}

/// Twice the signed area of a 2D polygon (shoelace).
fn polygon_area2(poly: &[Q2]) -> Rational {
    let mut s = Rational::new();
    for i in 0..poly.len() {
        let (a, b) = (&poly[i], &poly[(i + 1) % poly.len()]);
        s += Rational::from(&a[0] * &b[1]) - Rational::from(&a[1] * &b[0]);
    }
    s
}

/// A 2D segment.
type Seg2 = [Q2; 2];

/// Twice the area of the union of convex polygons, by vertical slabs between all
/// vertex abscissae and pairwise edge crossings: inside a slab no edge ends or crosses
/// another, so the union's cross-section length is linear and its value at the slab's
/// middle times the width is the slab's area, exactly.
fn union_area2(polys: &[Vec<Q2>]) -> Rational {
    let edges: Vec<Vec<Seg2>> = polys
        .iter()
        .map(|p| {
            (0..p.len())
                .map(|i| [p[i].clone(), p[(i + 1) % p.len()].clone()])
                .collect()
        })
        .collect();
    let all: Vec<&Seg2> = edges.iter().flatten().collect();
    let mut xs: Vec<Rational> = polys.iter().flatten().map(|v| v[0].clone()).collect();
    for (i, a) in all.iter().enumerate() {
        for b in &all[i + 1..] {
            if let Some(x) = crossing_x(a, b) {
                xs.push(x);
            }
        }
    }
    xs.sort();
    xs.dedup();
    let mut area = Rational::new();
    for w in xs.windows(2) {
        let mid = Rational::from(&w[0] + &w[1]) / 2u32;
        let width = Rational::from(&w[1] - &w[0]);
        area += cross_section(&edges, &mid) * width;
    }
    area * 2u32
}

/// The abscissa where two segments cross, if they do (touching included).
fn crossing_x(a: &Seg2, b: &Seg2) -> Option<Rational> {
    let d = |s: &Seg2, k: usize| Rational::from(&s[1][k] - &s[0][k]);
    let (ax, ay, bx, by) = (d(a, 0), d(a, 1), d(b, 0), d(b, 1));
    let den = Rational::from(&ax * &by) - Rational::from(&ay * &bx);
    if den.is_zero() {
        return None;
    }
    let (wx, wy) = (Rational::from(&b[0][0] - &a[0][0]), Rational::from(&b[0][1] - &a[0][1]));
    let s = (Rational::from(&wx * &by) - Rational::from(&wy * &bx)) / &den;
    let t = (Rational::from(&wx * &ay) - Rational::from(&wy * &ax)) / &den;
    let unit = |u: &Rational| !u.is_negative() && *u <= 1;
    (unit(&s) && unit(&t)).then(|| Rational::from(&a[0][0] + &(ax * s)))
}

/// The length of the union of the polygons' cross-sections at abscissa `x` (never a
/// vertex abscissa).
fn cross_section(edges: &[Vec<Seg2>], x: &Rational) -> Rational {
    let mut spans: Vec<(Rational, Rational)> = edges
        .iter()
        .filter_map(|poly| {
            let ys: Vec<Rational> = poly.iter().filter_map(|s| y_at(s, x)).collect();
            let lo = ys.iter().min()?.clone();
            let hi = ys.iter().max()?.clone();
            Some((lo, hi))
        })
        .collect();
    spans.sort();
    let mut total = Rational::new();
    let mut current: Option<(Rational, Rational)> = None;
    for (lo, hi) in spans {
        current = match current {
            Some((a, b)) if lo <= b => Some((a, b.max(hi))),
            Some((a, b)) => {
                total += b - a;
                Some((lo, hi))
            }
            None => Some((lo, hi)),
        };
    }
    if let Some((a, b)) = current {
        total += b - a;
    }
    total
}

/// The ordinate of the segment at abscissa `x`, if `x` is strictly inside its range.
fn y_at(s: &Seg2, x: &Rational) -> Option<Rational> {
    let (x0, x1) = (&s[0][0], &s[1][0]);
    let inside = (x0 < x && x < x1) || (x1 < x && x < x0);
    if !inside {
        return None;
    }
    let t = Rational::from(x - x0) / Rational::from(x1 - x0);
    Some(Rational::from(&s[0][1] + &(Rational::from(&s[1][1] - &s[0][1]) * t)))
}

/// The ground truth's exclusion test (§6.4): whether some vertex or edge of `mesh`,
/// other than those of the `ignore` faces, lies within ε (exactly: squared distance
/// ≤ ε²) of the boundary of the pyramid spanned by `p` and the light, that is of the
/// segments from `p` to the light's boundary (the triangles `(p, lᵢ, lᵢ₊₁)`) or of the
/// light polygon itself (its fan triangles). For a point whose exact visible fraction
/// is 1, this is where an ε-thick test and the exact segments may disagree on whether
/// the light is fully visible (an element within ε of the pyramid that does not enter
/// it lies within ε of its boundary). A partly hidden light always has an occluder edge
/// crossing that boundary, so the test says nothing there.
///
/// # Errors
/// [`FractionError`] for a non-finite input, ε < 0, an invalid mesh or ignored face, or
/// a light of fewer than three vertices.
pub fn near_light_boundary(mesh: &Mesh, light: &[P3], p: &P3, ignore: &[u32], eps: f64) -> Result<bool, FractionError> {
    let em = ExactMesh::new(mesh)?;
    if let Some(&face) = ignore.iter().find(|&&f| f as usize >= mesh.faces.len()) {
        return Err(FractionError::IgnoredFaceOutOfRange { face });
    }
    if light.len() < 3 {
        return Err(OracleError::PolygonTooSmall { len: light.len() }.into());
    }
    let eps2 = eps_squared(eps)?;
    let l = points(light)?;
    let p = point(*p)?;
    let n = l.len();
    let mut tris: Vec<[&V3; 3]> = (0..n).map(|i| [&p, &l[i], &l[(i + 1) % n]]).collect();
    tris.extend((1..n - 1).map(|i| [&l[0], &l[i], &l[i + 1]]));
    let ignored = |v: u32| ignore.iter().any(|&f| mesh.faces[f as usize].contains(&v));
    let mut edges: Vec<(u32, u32)> = em
        .faces()
        .filter(|(f, _)| !ignore.contains(f))
        .flat_map(|(_, c)| cycle_edges(c).collect::<Vec<_>>())
        .filter(|&(a, b)| !(ignored(a) && ignored(b)))
        .collect();
    edges.sort_unstable();
    edges.dedup();
    let near_vertex = (0..mesh.vertices.len() as u32)
        .filter(|&v| !ignored(v))
        .any(|v| tris.iter().any(|t| point_triangle_dist2(em.point(v), t) <= eps2));
    Ok(near_vertex
        || edges.iter().any(|&(a, b)| {
            tris.iter()
                .any(|t| segment_triangle_dist2(em.point(a), em.point(b), t) <= eps2)
        }))
}

/// The exact squared distance from `x` to the closed triangle: to its plane when `x`
/// projects inside it, else to its nearest side.
fn point_triangle_dist2(x: &V3, [a, b, c]: &[&V3; 3]) -> Rational {
    let n = cross(&sub(b, a), &sub(c, a));
    let nn = dot(&n, &n);
    let sides = [(*a, *b), (*b, *c), (*c, *a)];
    let inside = !nn.is_zero()
        && sides
            .iter()
            .all(|(u, v)| !dot(&cross(&sub(v, u), &sub(x, u)), &n).is_negative());
    if inside {
        let h = dot(&n, &sub(x, a));
        return Rational::from(&h * &h) / nn;
    }
    sides
        .iter()
        .map(|(u, v)| point_segment_dist2(x, u, v))
        .min()
        .unwrap_or_default()
}

/// The exact squared distance between the closed segments `[a, b]` and `[c, d]`: the
/// lines' distance at their closest pair when both parameters are in `[0, 1]`, else the
/// least endpoint–segment distance.
fn segment_segment_dist2(a: &V3, b: &V3, c: &V3, d: &V3) -> Rational {
    let ends = [
        point_segment_dist2(a, c, d),
        point_segment_dist2(b, c, d),
        point_segment_dist2(c, a, b),
        point_segment_dist2(d, a, b),
    ];
    let ends = ends.into_iter().min().unwrap_or_default();
    let (u, v, w) = (sub(b, a), sub(d, c), sub(a, c));
    let (uu, uv, vv, uw, vw) = (dot(&u, &u), dot(&u, &v), dot(&v, &v), dot(&u, &w), dot(&v, &w));
    let den = Rational::from(&uu * &vv) - Rational::from(&uv * &uv);
    if den.is_zero() {
        return ends;
    }
    let s = (Rational::from(&uv * &vw) - Rational::from(&vv * &uw)) / &den;
    let t = (Rational::from(&uu * &vw) - Rational::from(&uv * &uw)) / &den;
    let unit = |x: &Rational| !x.is_negative() && *x <= 1;
    if !(unit(&s) && unit(&t)) {
        return ends;
    }
    let r: V3 = [0, 1, 2].map(|k| Rational::from(&w[k] + &Rational::from(&u[k] * &s)) - Rational::from(&v[k] * &t));
    ends.min(dot(&r, &r))
}

/// The exact squared distance between the closed segment `[a, b]` and the closed
/// triangle: 0 if the segment crosses it, else the least of its endpoints' distances to
/// the triangle and its distances to the triangle's sides.
fn segment_triangle_dist2(a: &V3, b: &V3, t: &[&V3; 3]) -> Rational {
    if segment_crosses_triangle(a, b, t) {
        return Rational::new();
    }
    let ends = point_triangle_dist2(a, t).min(point_triangle_dist2(b, t));
    (0..3)
        .map(|i| segment_segment_dist2(a, b, t[i], t[(i + 1) % 3]))
        .fold(ends, Rational::min)
}

/// Whether the segment meets the triangle at a point off the triangle's sides, with the
/// endpoints on either side of (or on) its plane; coplanar segments are left to the
/// side distances.
fn segment_crosses_triangle(a: &V3, b: &V3, [u, v, w]: &[&V3; 3]) -> bool {
    let orient = |p: &V3, q: &V3, r: &V3, s: &V3| dot(&cross(&sub(q, p), &sub(r, p)), &sub(s, p)).cmp0();
    let (sa, sb) = (orient(u, v, w, a), orient(u, v, w, b));
    if sa == sb {
        return false;
    }
    let s = [orient(a, b, u, v), orient(a, b, v, w), orient(a, b, w, u)];
    let has = |o: std::cmp::Ordering| s.contains(&o);
    !(has(std::cmp::Ordering::Less) && has(std::cmp::Ordering::Greater))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A horizontal unit-square light at height 2, emitting downwards.
    const SQUARE: [P3; 4] = [[0.0, 2.0, 0.0], [1.0, 2.0, 0.0], [1.0, 2.0, 1.0], [0.0, 2.0, 1.0]];

    /// The mesh of horizontal quads `[x0, x1] × [z0, z1]` at heights `y`.
    fn quads(rects: &[[f64; 5]]) -> Mesh {
        let mut m = Mesh::default();
        for &[x0, x1, z0, z1, y] in rects {
            let base = m.vertices.len() as u32;
            m.vertices.extend([[x0, y, z0], [x1, y, z0], [x1, y, z1], [x0, y, z1]]);
            m.faces.push(vec![base, base + 1, base + 2, base + 3]);
        }
        m
    }

    fn frac(n: i32, d: i32) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn half_covered_disjoint_and_covered() {
        // p directly below the light at height 0; an occluder at height 1 projects ×2.
        let p = [0.5, 0.0, 0.5];
        let half = quads(&[[0.25, 0.5, 0.0, 1.0, 1.0]]);
        assert_eq!(exact_visible_fraction(&half, &SQUARE, &p, &[]), Ok(frac(1, 2)));
        let aside = quads(&[[3.0, 4.0, 3.0, 4.0, 1.0]]);
        assert_eq!(exact_visible_fraction(&aside, &SQUARE, &p, &[]), Ok(frac(1, 1)));
        let cover = quads(&[[-1.0, 2.0, -1.0, 2.0, 1.0]]);
        assert_eq!(exact_visible_fraction(&cover, &SQUARE, &p, &[]), Ok(frac(0, 1)));
        // Ignored, the covering quad hides nothing; behind the light it hides nothing.
        assert_eq!(exact_visible_fraction(&cover, &SQUARE, &p, &[0]), Ok(frac(1, 1)));
        let behind = quads(&[[-1.0, 2.0, -1.0, 2.0, 3.0]]);
        assert_eq!(exact_visible_fraction(&behind, &SQUARE, &p, &[]), Ok(frac(1, 1)));
        // Seen from above the light, nothing is visible.
        assert_eq!(
            exact_visible_fraction(&aside, &SQUARE, &[0.5, 3.0, 0.5], &[]),
            Ok(frac(0, 1))
        );
    }

    #[test]
    fn overlapping_occluders_count_once() {
        // Projections [0, 0.75]² and [0.25, 1]² on the light: union area
        // 0.5625 + 0.5625 − 0.25 = 0.875, so 1/8 visible.
        let p = [0.5, 0.0, 0.5];
        let two = quads(&[[0.25, 0.625, 0.25, 0.625, 1.0], [0.375, 0.75, 0.375, 0.75, 1.0]]);
        assert_eq!(exact_visible_fraction(&two, &SQUARE, &p, &[]), Ok(frac(1, 8)));
        // The same occluder twice, and a triangle: the lower-left half of the light.
        let mut dup = quads(&[[0.25, 0.5, 0.0, 1.0, 1.0], [0.25, 0.5, 0.0, 1.0, 1.0]]);
        assert_eq!(exact_visible_fraction(&dup, &SQUARE, &p, &[]), Ok(frac(1, 2)));
        dup.vertices
            .extend([[0.25, 1.0, 0.25], [0.75, 1.0, 0.25], [0.25, 1.0, 0.75]]);
        dup.faces = vec![vec![8, 9, 10]];
        assert_eq!(exact_visible_fraction(&dup, &SQUARE, &p, &[]), Ok(frac(1, 2)));
    }

    #[test]
    fn a_triangle_crossing_the_plane_of_p() {
        // A vertical quad in the plane x = 0.625 from below p (y = −1) to y = 1: only
        // its part above p hides. The segment from p to the light point at x = qx
        // meets the plane at height 2·0.125/(qx − 0.5), at most 1 for qx ≥ 0.75.
        let m = Mesh {
            vertices: vec![
                [0.625, -1.0, -5.0],
                [0.625, -1.0, 5.0],
                [0.625, 1.0, 5.0],
                [0.625, 1.0, -5.0],
            ],
            faces: vec![vec![0, 1, 2, 3]],
        };
        let got = exact_visible_fraction(&m, &SQUARE, &[0.5, 0.0, 0.5], &[]);
        assert_eq!(got, Ok(frac(3, 4)));
        // A face in a plane through p hides nothing.
        let through = Mesh {
            vertices: vec![[0.5, 0.0, -5.0], [0.5, 0.0, 5.0], [0.5, 1.5, 5.0], [0.5, 1.5, -5.0]],
            faces: vec![vec![0, 1, 2, 3]],
        };
        assert_eq!(
            exact_visible_fraction(&through, &SQUARE, &[0.5, 0.0, 0.5], &[]),
            Ok(frac(1, 1))
        );
    }

    #[test]
    fn bad_inputs_are_refused() {
        let m = quads(&[[0.0, 1.0, 0.0, 1.0, 1.0]]);
        let p = [0.5, 0.0, 0.5];
        let e = exact_visible_fraction(&m, &SQUARE[..2], &p, &[]);
        assert_eq!(e, Err(FractionError::Oracle(OracleError::PolygonTooSmall { len: 2 })));
        let bent = [[0.0, 2.0, 0.0], [0.0, 2.0, 1.0], [1.0, 2.5, 1.0], [1.0, 2.0, 0.0]];
        assert!(matches!(
            exact_visible_fraction(&m, &bent, &p, &[]),
            Err(FractionError::LightNotPlanar { .. })
        ));
        let dart = [
            [0.0, 2.0, 0.0],
            [1.0, 2.0, 0.0],
            [0.5, 2.0, 0.2],
            [1.0, 2.0, 1.0],
            [0.0, 2.0, 1.0],
        ];
        assert_eq!(
            exact_visible_fraction(&m, &dart, &p, &[]),
            Err(FractionError::LightNotConvex { vertex: 2 })
        );
        let flat = [[0.0, 2.0, 0.0], [1.0, 2.0, 0.0], [2.0, 2.0, 0.0]];
        assert_eq!(
            exact_visible_fraction(&m, &flat, &p, &[]),
            Err(FractionError::LightNoArea)
        );
        let e = exact_visible_fraction(&m, &SQUARE, &p, &[7]);
        assert_eq!(e, Err(FractionError::IgnoredFaceOutOfRange { face: 7 }));
        let e = exact_visible_fraction(&m, &SQUARE, &[f64::NAN, 0.0, 0.0], &[]);
        assert_eq!(e, Err(FractionError::Oracle(OracleError::NonFinite)));
        let e = near_light_boundary(&m, &SQUARE, &p, &[], -1.0);
        assert_eq!(e, Err(FractionError::Oracle(OracleError::NegativeEpsilon)));
    }

    #[test]
    fn near_the_pyramid_boundary() {
        let p = [0.5, 0.0, 0.5];
        // The pyramid's side through the light edge x = 0 passes x = 0.25 at y = 1.
        let edge_on = quads(&[[0.25 - 0.01, 0.2, 0.4, 0.6, 1.0]]);
        assert_eq!(near_light_boundary(&edge_on, &SQUARE, &p, &[], 0.005), Ok(false));
        assert_eq!(near_light_boundary(&edge_on, &SQUARE, &p, &[], 0.02), Ok(true));
        // An occluder wholly inside the pyramid is far from its boundary.
        let inside = quads(&[[0.4, 0.6, 0.4, 0.6, 1.0]]);
        assert_eq!(near_light_boundary(&inside, &SQUARE, &p, &[], 0.05), Ok(false));
        // An edge crossing a side triangle is at distance 0.
        let across = Mesh {
            vertices: vec![[0.0, 1.0, 0.5], [0.5, 1.0, 0.5], [0.5, 1.2, 0.6]],
            faces: vec![vec![0, 1, 2]],
        };
        assert_eq!(near_light_boundary(&across, &SQUARE, &p, &[], 0.0), Ok(true));
        // Ignored faces do not count.
        assert_eq!(near_light_boundary(&across, &SQUARE, &p, &[0], 1.0), Ok(false));
    }
}
