//! Layer 1 of the multi-layer structure (report §7, "Our Structure: Multi layer
//! connectivity information"): a coordinate table and an indexed face set stored as a
//! double-entry table (flat corner array plus per-face offsets), with an object table.
//! Layers 2 and 3 live in [`connectivity`](super::connectivity) and are built lazily.

use super::connectivity::{EdgeFaces, EdgeLayer, VertexFaces};
use super::error::SceneError;
use super::ids::{FaceId, VertexId};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::ops::Range;
use std::sync::OnceLock;

/// Largest absolute value of a coordinate accepted by a [`Scene`]: squared lengths,
/// areas and other products of two coordinates (Newell normals, Plücker moments) then
/// stay finite in f64. Larger inputs are rejected with
/// [`SceneError::CoordinateOutOfRange`].
pub const MAX_ABS_COORDINATE: f64 = 1e150;

/// The default ε, as a fraction of the scene's bounding-box diagonal
/// ([`Scene::default_eps`]). The report (§7) asks for a precision much finer than ε;
/// 10⁻⁵ of the scene size leaves eleven decimal digits of f64 below ε.
pub const DEFAULT_EPS_FRACTION: f64 = 1e-5;

/// The largest table the 32-bit ids can address.
const MAX_TABLE: usize = u32::MAX as usize;

/// A named group of consecutive faces (an OBJ object or group).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SceneObject {
    /// The object's name.
    pub name: String,
    /// Its faces: `FaceId(faces.start) .. FaceId(faces.end)`.
    pub faces: Range<u32>,
}

/// Which lazily built connectivity layers (report §7) currently exist.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct LayersBuilt {
    /// Layer 2: vertex adjacency (half-edges) and the edge table.
    pub edges: bool,
    /// Layer 3, first half: the faces around each vertex.
    pub vertex_faces: bool,
    /// Layer 3, second half: the faces on each edge.
    pub edge_faces: bool,
}

/// A polygonal scene with the multi-layer connectivity of report §7.
///
/// Layer 1 (always present) is the indexed face set; layer 2 (edges) and layer 3
/// (face incidence) are built on first use and cached, so a `Scene` is immutable,
/// `Send` and `Sync`. Faces are cyclic vertex lists, counter-clockwise seen from
/// the front; every face has at least 3 pairwise distinct vertices.
#[derive(Clone)]
pub struct Scene {
    pub(super) vertices: Vec<DVec3>,
    /// `face_starts[f] .. face_starts[f + 1]` are the corners of face `f`.
    pub(super) face_starts: Vec<u32>,
    pub(super) corners: Vec<VertexId>,
    pub(super) objects: Vec<SceneObject>,
    pub(super) bbox: (DVec3, DVec3),
    pub(super) edge_layer: OnceLock<EdgeLayer>,
    pub(super) vertex_face_layer: OnceLock<VertexFaces>,
    pub(super) edge_face_layer: OnceLock<EdgeFaces>,
}

impl fmt::Debug for Scene {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Scene")
            .field("vertices", &self.vertex_count())
            .field("faces", &self.face_count())
            .field("objects", &self.objects.len())
            .field("layers", &self.layers_built())
            .finish()
    }
}

impl Scene {
    /// A scene of one object named `"scene"`, without any repair: the input is
    /// validated (finite coordinates within [`MAX_ABS_COORDINATE`], indices in range,
    /// at least 3 pairwise distinct vertices per face, at least one face) and rejected
    /// with a [`SceneError`] naming the offending face or vertex.
    ///
    /// # Errors
    /// [`SceneError::Empty`], [`SceneError::NonFiniteVertex`],
    /// [`SceneError::CoordinateOutOfRange`], [`SceneError::IndexOutOfRange`],
    /// [`SceneError::TooFewVertices`], [`SceneError::RepeatedVertex`] or
    /// [`SceneError::TooLarge`].
    pub fn from_faces(vertices: Vec<DVec3>, faces: Vec<Vec<u32>>) -> Result<Scene, SceneError> {
        let n = u32::try_from(faces.len()).unwrap_or(u32::MAX);
        let objects = vec![SceneObject {
            name: "scene".to_owned(),
            faces: 0..n,
        }];
        Scene::from_objects(vertices, faces, objects)
    }

    /// Like [`Scene::from_faces`], with an object table: the objects' face ranges
    /// must be consecutive, start at 0 and cover all faces.
    ///
    /// # Errors
    /// Those of [`Scene::from_faces`], and [`SceneError::BadObjects`].
    pub fn from_objects(
        vertices: Vec<DVec3>,
        faces: Vec<Vec<u32>>,
        objects: Vec<SceneObject>,
    ) -> Result<Scene, SceneError> {
        check_vertices(&vertices)?;
        let (face_starts, corners) = pack_faces(&faces, vertices.len())?;
        check_objects(&objects, faces.len())?;
        let bbox = bounding_box(&vertices);
        Ok(Scene {
            vertices,
            face_starts,
            corners,
            objects,
            bbox,
            edge_layer: OnceLock::new(),
            vertex_face_layer: OnceLock::new(),
            edge_face_layer: OnceLock::new(),
        })
    }

    /// The number of vertices.
    #[must_use]
    pub fn vertex_count(&self) -> usize {
        self.vertices.len()
    }

    /// The number of faces.
    #[must_use]
    pub fn face_count(&self) -> usize {
        self.face_starts.len() - 1
    }

    /// The total number of face corners (the length of the layer-1 face table).
    #[must_use]
    pub fn corner_count(&self) -> usize {
        self.corners.len()
    }

    /// The coordinates of a vertex.
    #[must_use]
    pub fn vertex(&self, v: VertexId) -> DVec3 {
        self.vertices[v.index()]
    }

    /// The coordinate table (layer 1).
    #[must_use]
    pub fn vertices(&self) -> &[DVec3] {
        &self.vertices
    }

    /// The vertices of a face in cyclic order, counter-clockwise seen from the front.
    #[must_use]
    pub fn face(&self, f: FaceId) -> &[VertexId] {
        let i = f.index();
        &self.corners[self.face_starts[i] as usize..self.face_starts[i + 1] as usize]
    }

    /// The corner points of a face, in the order of [`Scene::face`].
    pub fn face_points(&self, f: FaceId) -> impl Iterator<Item = DVec3> + '_ {
        self.face(f).iter().map(|&v| self.vertex(v))
    }

    /// All face ids, in order.
    pub fn face_ids(&self) -> impl Iterator<Item = FaceId> + use<> {
        (0..self.face_count() as u32).map(FaceId)
    }

    /// The object table; the objects' face ranges partition the faces in order.
    #[must_use]
    pub fn objects(&self) -> &[SceneObject] {
        &self.objects
    }

    /// The index in [`Scene::objects`] of the object holding a face.
    #[must_use]
    pub fn face_object(&self, f: FaceId) -> usize {
        self.objects.partition_point(|o| o.faces.end <= f.0)
    }

    /// The axis-aligned bounding box of the vertices, `(min, max)`.
    #[must_use]
    pub fn bbox(&self) -> (DVec3, DVec3) {
        self.bbox
    }

    /// The length of the bounding box's diagonal: the scene's size.
    #[must_use]
    pub fn diagonal(&self) -> f64 {
        (self.bbox.1 - self.bbox.0).length()
    }

    /// The default ε: [`DEFAULT_EPS_FRACTION`] times [`Scene::diagonal`].
    #[must_use]
    pub fn default_eps(&self) -> f64 {
        DEFAULT_EPS_FRACTION * self.diagonal()
    }

    /// Which lazy layers exist now.
    #[must_use]
    pub fn layers_built(&self) -> LayersBuilt {
        LayersBuilt {
            edges: self.edge_layer.get().is_some(),
            vertex_faces: self.vertex_face_layer.get().is_some(),
            edge_faces: self.edge_face_layer.get().is_some(),
        }
    }
}

/// Every coordinate finite and within [`MAX_ABS_COORDINATE`]; the table fits 32-bit ids.
pub(super) fn check_vertices(vertices: &[DVec3]) -> Result<(), SceneError> {
    if vertices.len() > MAX_TABLE {
        return Err(SceneError::TooLarge {
            what: "vertices",
            count: vertices.len(),
            limit: MAX_TABLE,
        });
    }
    for (i, p) in vertices.iter().enumerate() {
        let vertex = VertexId(i as u32);
        if !p.is_finite() {
            return Err(SceneError::NonFiniteVertex {
                vertex,
                point: p.to_array(),
            });
        }
        if p.abs().max_element() > MAX_ABS_COORDINATE {
            return Err(SceneError::CoordinateOutOfRange {
                vertex,
                point: p.to_array(),
            });
        }
    }
    Ok(())
}

/// The double-entry face table, after checking every face.
fn pack_faces(faces: &[Vec<u32>], vertex_count: usize) -> Result<(Vec<u32>, Vec<VertexId>), SceneError> {
    if faces.is_empty() {
        return Err(SceneError::Empty {
            origin: "Scene::from_faces".to_owned(),
        });
    }
    let total: usize = faces.iter().map(Vec::len).sum();
    if faces.len() >= MAX_TABLE || total > MAX_TABLE {
        let (what, count) = if total > MAX_TABLE {
            ("face corners", total)
        } else {
            ("faces", faces.len())
        };
        return Err(SceneError::TooLarge {
            what,
            count,
            limit: MAX_TABLE,
        });
    }
    let mut starts = Vec::with_capacity(faces.len() + 1);
    let mut corners = Vec::with_capacity(total);
    starts.push(0);
    for (i, face) in faces.iter().enumerate() {
        check_face(FaceId(i as u32), face, vertex_count)?;
        corners.extend(face.iter().map(|&v| VertexId(v)));
        starts.push(corners.len() as u32);
    }
    Ok((starts, corners))
}

/// At least 3 vertices, all in range and pairwise distinct.
pub(super) fn check_face(face: FaceId, vertices: &[u32], vertex_count: usize) -> Result<(), SceneError> {
    if vertices.len() < 3 {
        return Err(SceneError::TooFewVertices {
            face,
            count: vertices.len(),
        });
    }
    if let Some(&index) = vertices.iter().find(|&&v| v as usize >= vertex_count) {
        return Err(SceneError::IndexOutOfRange {
            face,
            index,
            vertex_count,
        });
    }
    if let Some(vertex) = first_repeat(vertices) {
        return Err(SceneError::RepeatedVertex {
            face,
            vertex: VertexId(vertex),
        });
    }
    Ok(())
}

/// The first vertex that occurs twice in a face, if any.
fn first_repeat(vertices: &[u32]) -> Option<u32> {
    if vertices.len() <= 16 {
        return (1..vertices.len())
            .find(|&i| vertices[..i].contains(&vertices[i]))
            .map(|i| vertices[i]);
    }
    let mut sorted = vertices.to_vec();
    sorted.sort_unstable();
    sorted.windows(2).find(|w| w[0] == w[1]).map(|w| w[0])
}

/// The object ranges partition `0..face_count` in order.
pub(super) fn check_objects(objects: &[SceneObject], face_count: usize) -> Result<(), SceneError> {
    let mut expected = 0u32;
    for (object, o) in objects.iter().enumerate() {
        let bad = |detail: String| SceneError::BadObjects {
            object,
            name: o.name.clone(),
            detail,
        };
        if o.faces.start != expected || o.faces.end < o.faces.start {
            return Err(bad(format!("face range {:?} should start at {expected}", o.faces)));
        }
        expected = o.faces.end;
    }
    if expected as usize != face_count {
        let object = objects.len().saturating_sub(1);
        let name = objects.last().map(|o| o.name.clone()).unwrap_or_default();
        let detail = format!("the objects cover {expected} faces, the scene has {face_count}");
        return Err(SceneError::BadObjects { object, name, detail });
    }
    Ok(())
}

/// The bounding box of a non-empty point set (the origin for an empty one).
pub(super) fn bounding_box(points: &[DVec3]) -> (DVec3, DVec3) {
    let Some(&first) = points.first() else {
        return (DVec3::ZERO, DVec3::ZERO);
    };
    points
        .iter()
        .fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p)))
}
