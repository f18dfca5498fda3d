//! Convex polygonal area lights (§6.4): the source polygon, its extraction from a scene
//! object and the faces that support it (which the casts from it ignore,
//! [`LightHits`](crate::LightHits)).

use glam::{DVec2, DVec3};

use crate::lines::Line;
use crate::scene::{FaceId, Scene, SceneError, SceneObject};
use crate::shadows::face_plane;

/// Largest distance of a light vertex from the light's best-fit plane, relative to the
/// light's diagonal: a polygon read from f64 input (an OBJ quad) is planar to a few
/// ulps of its coordinates, and 10⁻⁹ leaves six orders of magnitude above that while
/// still rejecting any visibly warped polygon.
pub const AREA_LIGHT_PLANAR_REL: f64 = 1e-9;

/// Smallest sine of the turn at a light vertex (the cross product of the two sides at
/// it, divided by their lengths) for the corner to count as a corner: below it the
/// vertex is collinear with its neighbours. The same margin as
/// [`AREA_LIGHT_PLANAR_REL`], above the rounding of the cross products.
pub const AREA_LIGHT_TURN_REL: f64 = 1e-9;

/// Smallest side of a light, relative to its diagonal: shorter sides are repeated
/// vertices.
pub const AREA_LIGHT_SIDE_REL: f64 = 1e-9;

/// Slack on the sum of the exterior angles of a convex polygon (one full turn; a star
/// polygon turns several times), in radians: far above the rounding of `atan2`.
const TURN_SUM_SLACK: f64 = 1e-6;

/// Why a polygon is not an area light, or a scene object cannot give one.
#[derive(Debug, thiserror::Error)]
pub enum AreaLightError {
    /// Fewer than three vertices.
    #[error("an area light needs at least 3 vertices, got {count}")]
    TooFewVertices {
        /// How many were given.
        count: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("light vertex {vertex} is not finite")]
    NonFinite {
        /// The vertex index.
        vertex: usize,
    },
    /// A vertex repeats the one before it (within [`AREA_LIGHT_SIDE_REL`]).
    #[error("light vertex {vertex} repeats the vertex before it")]
    Repeated {
        /// The vertex index.
        vertex: usize,
    },
    /// A vertex is collinear with its two neighbours (within [`AREA_LIGHT_TURN_REL`]),
    /// or the polygon has no area.
    #[error("light vertex {vertex} is collinear with its neighbours")]
    Collinear {
        /// The vertex index.
        vertex: usize,
    },
    /// A vertex is off the best-fit plane by more than [`AREA_LIGHT_PLANAR_REL`] of the
    /// diagonal.
    #[error("light vertex {vertex} is {distance} off the light's plane")]
    NotPlanar {
        /// The vertex index.
        vertex: usize,
        /// Its distance from the plane.
        distance: f64,
    },
    /// The polygon turns the other way at a vertex, or winds more than once.
    #[error("the light is not strictly convex at vertex {vertex}")]
    NotConvex {
        /// The vertex index.
        vertex: usize,
    },
    /// The scene has no object of that name.
    #[error("the scene has no object named {name:?}")]
    NoObject {
        /// The name looked for.
        name: String,
    },
    /// A face of the light object is not in the plane of its first face.
    #[error("face {face:?} of the light object is not coplanar with its first face")]
    FaceOffPlane {
        /// The face.
        face: FaceId,
    },
    /// The scene without the light object cannot be built (it would be empty).
    #[error("the scene without the light: {0}")]
    Scene(#[source] SceneError),
}

/// A convex planar polygonal light (§6.4), emitting on the side of the right-hand
/// normal of its vertex order (`n ∝ Σ vᵢ × vᵢ₊₁`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct AreaLight {
    vertices: Vec<DVec3>,
    normal: DVec3,
    area: f64,
    centroid: DVec3,
    diagonal: f64,
}

impl AreaLight {
    /// The light with these vertices, in order.
    ///
    /// # Errors
    /// [`AreaLightError::TooFewVertices`], [`AreaLightError::NonFinite`],
    /// [`AreaLightError::Repeated`], [`AreaLightError::Collinear`],
    /// [`AreaLightError::NotPlanar`] or [`AreaLightError::NotConvex`], with the first
    /// offending vertex.
    pub fn new(vertices: Vec<DVec3>) -> Result<AreaLight, AreaLightError> {
        let n = vertices.len();
        if n < 3 {
            return Err(AreaLightError::TooFewVertices { count: n });
        }
        if let Some(vertex) = vertices.iter().position(|p| !p.is_finite()) {
            return Err(AreaLightError::NonFinite { vertex });
        }
        let (lo, hi) = bounds(&vertices);
        let diagonal = (hi - lo).length();
        let at = |i: usize| vertices[i % n];
        for i in 0..n {
            if at(i).distance(at(i + 1)) <= AREA_LIGHT_SIDE_REL * diagonal {
                return Err(AreaLightError::Repeated { vertex: (i + 1) % n });
            }
        }
        let centroid = vertices.iter().copied().sum::<DVec3>() / n as f64;
        let twice = (0..n).fold(DVec3::ZERO, |s, i| s + (at(i) - centroid).cross(at(i + 1) - centroid));
        let Some(normal) = twice.try_normalize() else {
            return Err(AreaLightError::Collinear { vertex: 0 });
        };
        for (vertex, p) in vertices.iter().enumerate() {
            let distance = (*p - centroid).dot(normal).abs();
            if distance > AREA_LIGHT_PLANAR_REL * diagonal {
                return Err(AreaLightError::NotPlanar { vertex, distance });
            }
        }
        convexity(&vertices, normal)?;
        Ok(AreaLight {
            area: 0.5 * twice.length(),
            vertices,
            normal,
            centroid,
            diagonal,
        })
    }

    /// The vertices, in order.
    #[must_use]
    pub fn vertices(&self) -> &[DVec3] {
        &self.vertices
    }

    /// The number of vertices (and of edges).
    #[must_use]
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Always false: a light has at least three vertices.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// Vertex `i` (modulo the vertex count).
    #[must_use]
    pub fn vertex(&self, i: usize) -> DVec3 {
        self.vertices[i % self.vertices.len()]
    }

    /// Edge `i`, from vertex `i` to vertex `i + 1` (modulo the count).
    #[must_use]
    pub fn edge(&self, i: usize) -> [DVec3; 2] {
        [self.vertex(i), self.vertex(i + 1)]
    }

    /// The point at parameter `t` along edge `i` (0 at vertex `i`).
    #[must_use]
    pub fn edge_point(&self, i: usize, t: f64) -> DVec3 {
        let [p, q] = self.edge(i);
        p + (q - p) * t
    }

    /// The unit normal, on the emitting side.
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.normal
    }

    /// The area.
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The centroid of the vertices.
    #[must_use]
    pub fn centroid(&self) -> DVec3 {
        self.centroid
    }

    /// The diagonal of the vertices' bounding box: the light's size.
    #[must_use]
    pub fn diagonal(&self) -> f64 {
        self.diagonal
    }

    /// Whether `line` leaves the light towards the emitting side (its direction has a
    /// positive component along the normal).
    #[must_use]
    pub fn emits_along(&self, line: Line) -> bool {
        line.is_valid() && line.dir().dot(self.normal) > 0.0
    }

    /// The light made of the scene object named `name` (one face, or the convex hull
    /// of several coplanar faces, oriented as their normals), and the scene without that
    /// object (its faces and the vertices only they use removed, the other objects
    /// kept in order): the light is not an occluder.
    ///
    /// # Errors
    /// [`AreaLightError::NoObject`], [`AreaLightError::FaceOffPlane`],
    /// [`AreaLightError::Scene`] (nothing left), or those of [`AreaLight::new`].
    pub fn from_object(scene: &Scene, name: &str) -> Result<LightObject, AreaLightError> {
        let Some(index) = scene.objects().iter().position(|o| o.name == name) else {
            return Err(AreaLightError::NoObject { name: name.to_owned() });
        };
        let range = scene.objects()[index].faces.clone();
        let faces: Vec<FaceId> = range.clone().map(FaceId).collect();
        let light = light_of_faces(scene, &faces)?;
        let rest = without_faces(scene, index).map_err(AreaLightError::Scene)?;
        Ok(LightObject {
            light,
            scene: rest,
            removed: faces,
        })
    }
}

/// An area light taken out of a scene ([`AreaLight::from_object`]).
#[derive(Clone, Debug)]
pub struct LightObject {
    /// The light.
    pub light: AreaLight,
    /// The scene without the light's object (vertex and face ids renumbered).
    pub scene: Scene,
    /// The faces of the light's object, in the original scene's ids.
    pub removed: Vec<FaceId>,
}

fn bounds(points: &[DVec3]) -> (DVec3, DVec3) {
    points
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(*p), hi.max(*p))
        })
}

/// The sine of the turn at each vertex must exceed [`AREA_LIGHT_TURN_REL`] (a left turn
/// about the normal), and the exterior angles add up to one turn.
fn convexity(vertices: &[DVec3], normal: DVec3) -> Result<(), AreaLightError> {
    let n = vertices.len();
    let mut total = 0.0;
    for i in 0..n {
        let a = vertices[i] - vertices[(i + n - 1) % n];
        let b = vertices[(i + 1) % n] - vertices[i];
        let (la, lb) = (a.length(), b.length());
        let sin = a.cross(b).dot(normal) / (la * lb);
        let cos = a.dot(b) / (la * lb);
        if sin.abs() <= AREA_LIGHT_TURN_REL {
            return Err(AreaLightError::Collinear { vertex: i });
        }
        if sin < 0.0 {
            return Err(AreaLightError::NotConvex { vertex: i });
        }
        total += sin.atan2(cos);
    }
    if (total - std::f64::consts::TAU).abs() > TURN_SUM_SLACK {
        return Err(AreaLightError::NotConvex { vertex: 0 });
    }
    Ok(())
}

/// The light of one face, or the convex hull of several coplanar ones.
fn light_of_faces(scene: &Scene, faces: &[FaceId]) -> Result<AreaLight, AreaLightError> {
    let Some(&first) = faces.first() else {
        return Err(AreaLightError::TooFewVertices { count: 0 });
    };
    if faces.len() == 1 {
        return AreaLight::new(scene.face_points(first).collect());
    }
    let (p0, n) = face_plane(scene, first);
    let unit = n.try_normalize().ok_or(AreaLightError::Collinear { vertex: 0 })?;
    let points: Vec<DVec3> = faces.iter().flat_map(|&f| scene.face_points(f)).collect();
    let (lo, hi) = bounds(&points);
    let tol = AREA_LIGHT_PLANAR_REL * (hi - lo).length();
    for &f in faces {
        if scene.face_points(f).any(|p| (p - p0).dot(unit).abs() > tol) {
            return Err(AreaLightError::FaceOffPlane { face: f });
        }
    }
    let normal = faces
        .iter()
        .fold(DVec3::ZERO, |s, &f| s + face_plane(scene, f).1)
        .try_normalize()
        .ok_or(AreaLightError::Collinear { vertex: 0 })?;
    AreaLight::new(convex_hull(&points, normal, tol))
}

/// The convex hull of coplanar points, counter-clockwise about `normal` (Andrew's
/// monotone chain in the plane; points closer than `tol` to a hull side are dropped).
fn convex_hull(points: &[DVec3], normal: DVec3, tol: f64) -> Vec<DVec3> {
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    let mut pts: Vec<(DVec2, DVec3)> = points.iter().map(|&p| (DVec2::new(p.dot(u), p.dot(v)), p)).collect();
    pts.sort_by(|a, b| a.0.x.total_cmp(&b.0.x).then(a.0.y.total_cmp(&b.0.y)));
    pts.dedup_by(|a, b| a.0.distance(b.0) <= tol);
    let turn = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut hull: Vec<(DVec2, DVec3)> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(DVec2, DVec3)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2 {
                let (a, b) = (hull[hull.len() - 2].0, hull[hull.len() - 1].0);
                if turn(a, b, p.0) > tol * (b - a).length() {
                    break;
                }
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull.into_iter().map(|(_, p)| p).collect()
}

/// The scene without object `index`: its faces removed, the vertices only they use
/// removed, the other vertices renumbered in order.
fn without_faces(scene: &Scene, index: usize) -> Result<Scene, SceneError> {
    let drop = scene.objects()[index].faces.clone();
    let mut used = vec![false; scene.vertex_count()];
    let kept: Vec<FaceId> = scene.face_ids().filter(|f| !drop.contains(&f.0)).collect();
    for &f in &kept {
        for v in scene.face(f) {
            used[v.index()] = true;
        }
    }
    let mut new_id = vec![u32::MAX; used.len()];
    let mut vertices = Vec::new();
    for (i, u) in used.iter().enumerate() {
        if *u {
            new_id[i] = vertices.len() as u32;
            vertices.push(scene.vertices()[i]);
        }
    }
    let faces: Vec<Vec<u32>> = kept
        .iter()
        .map(|&f| scene.face(f).iter().map(|v| new_id[v.index()]).collect())
        .collect();
    let removed = drop.end - drop.start;
    let objects: Vec<SceneObject> = scene
        .objects()
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != index)
        .map(|(i, o)| {
            let shift = if i > index { removed } else { 0 };
            SceneObject {
                name: o.name.clone(),
                faces: o.faces.start - shift..o.faces.end - shift,
            }
        })
        .collect();
    Scene::from_objects(vertices, faces, objects)
}

/// The faces that support the light: their plane holds every light vertex within
/// `eps`, and their polygon overlaps the light's (the ceiling around a lamp). Faces
/// that contain the light within ε do not occlude it (§6.4): every ray from the light
/// would otherwise start on an occluder. Increasing.
#[must_use]
pub fn support_faces(scene: &Scene, light: &AreaLight, eps: f64) -> Vec<FaceId> {
    scene
        .face_ids()
        .filter(|&f| {
            let (p0, n) = face_plane(scene, f);
            let Some(unit) = n.try_normalize() else { return false };
            light.vertices().iter().all(|p| (*p - p0).dot(unit).abs() <= eps)
                && overlaps(&scene.face_points(f).collect::<Vec<_>>(), light, unit)
        })
        .collect()
}

/// Whether the polygon `face` (in the light's plane) and the light overlap, in 2D:
/// a vertex of one inside the other, or two sides crossing.
fn overlaps(face: &[DVec3], light: &AreaLight, normal: DVec3) -> bool {
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    let flat = |ps: &[DVec3]| ps.iter().map(|p| DVec2::new(p.dot(u), p.dot(v))).collect::<Vec<_>>();
    let (a, b) = (flat(face), flat(light.vertices()));
    a.iter().any(|p| inside(*p, &b))
        || b.iter().any(|p| inside(*p, &a))
        || sides(&a).any(|(p, q)| sides(&b).any(|(r, s)| segments_cross(p, q, r, s)))
}

fn sides(p: &[DVec2]) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
    (0..p.len()).map(move |i| (p[i], p[(i + 1) % p.len()]))
}

/// Point in polygon by the crossing number (either orientation).
fn inside(p: DVec2, poly: &[DVec2]) -> bool {
    let mut c = false;
    for (a, b) in sides(poly) {
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            c = !c;
        }
    }
    c
}

fn segments_cross(p: DVec2, q: DVec2, r: DVec2, s: DVec2) -> bool {
    let d = |a: DVec2, b: DVec2, c: DVec2| (b - a).perp_dot(c - a);
    let (d1, d2, d3, d4) = (d(p, q, r), d(p, q, s), d(r, s, p), d(r, s, q));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    fn square() -> Vec<DVec3> {
        vec![v(0., 0., 0.), v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.)]
    }

    #[test]
    fn a_square_light_has_its_area_normal_and_edges() {
        let l = AreaLight::new(square()).expect("a light");
        assert_eq!(l.normal(), v(0., 0., 1.));
        assert!((l.area() - 1.0).abs() < 1e-15);
        assert_eq!(l.centroid(), v(0.5, 0.5, 0.));
        assert_eq!(l.edge(3), [v(0., 1., 0.), v(0., 0., 0.)]);
        let mut rev = square();
        rev.reverse();
        assert_eq!(AreaLight::new(rev).expect("a light").normal(), v(0., 0., -1.));
    }

    #[test]
    fn bad_polygons_are_rejected_with_the_vertex() {
        use AreaLightError::*;
        let e = |p: Vec<DVec3>| AreaLight::new(p).unwrap_err();
        assert!(matches!(e(square()[..2].to_vec()), TooFewVertices { count: 2 }));
        let mut p = square();
        p[2].y = f64::NAN;
        assert!(matches!(e(p), NonFinite { vertex: 2 }));
        let mut p = square();
        p.insert(2, p[1]);
        assert!(matches!(e(p), Repeated { vertex: 2 }));
        let mut p = square();
        p.insert(1, v(0.5, 0., 0.));
        assert!(matches!(e(p), Collinear { vertex: 1 }));
        let mut p = square();
        p[2].z = 0.01;
        assert!(matches!(e(p), NotPlanar { distance, .. } if distance > 1e-3));
        let mut p = square();
        p[2] = v(0.4, 0.4, 0.);
        assert!(matches!(e(p), NotConvex { vertex: 2 }));
        let star: Vec<DVec3> = (0..5)
            .map(|i| {
                let a = std::f64::consts::TAU * (2 * i) as f64 / 5.0;
                v(a.cos(), a.sin(), 0.)
            })
            .collect();
        assert!(matches!(e(star), NotConvex { vertex: 0 }));
    }
}
