//! Plain data produced by the strategies: points, lines, scenes and the case records
//! handed to the predicate kernels (see `src/predicates/definitions.md`).

/// A point or a vector: three finite f64 coordinates, read as exact dyadic rationals.
pub type P3 = [f64; 3];

/// A query line through two distinct points; its direction is `through − origin`.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// First point; casting restricts the line to the half-line from here.
    pub origin: P3,
    /// Second point, distinct from `origin`.
    pub through: P3,
}

/// A polygonal scene: convex planar faces indexing into `vertices`, counter-clockwise
/// seen from the front side. Faces of different objects never share a vertex index,
/// even when their coordinates coincide (unconnected geometry in contact, §5.1).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SceneDesc {
    /// Vertex coordinates.
    pub vertices: Vec<P3>,
    /// Faces as cycles of vertex indices.
    pub faces: Vec<Vec<u32>>,
}

/// A direction given to `orient_dir` and `proj_dot`: a pair of points (`t − o`) or a
/// vector given directly (a directional light).
#[derive(Clone, Debug, PartialEq)]
pub enum DirDesc {
    /// The direction `t − o` of the two points, taken exactly.
    Points(P3, P3),
    /// The direction given as a vector.
    Vector(P3),
}

/// Four points for `orient3d(a, b, c, d)`.
#[derive(Clone, Debug, PartialEq)]
pub struct OrientCase {
    /// First point.
    pub a: P3,
    /// Second point.
    pub b: P3,
    /// Third point.
    pub c: P3,
    /// Point whose side of the plane `abc` is asked.
    pub d: P3,
    /// Name of the degenerate family the case belongs to.
    pub family: &'static str,
}

/// A triangle and a direction for `orient_dir(a, b, c, r)` or `proj_dot(a, b, c, r)`.
#[derive(Clone, Debug, PartialEq)]
pub struct DirCase {
    /// First triangle point (the apex of `proj_dot`).
    pub a: P3,
    /// Second triangle point.
    pub b: P3,
    /// Third triangle point.
    pub c: P3,
    /// The viewing direction.
    pub r: DirDesc,
    /// Name of the degenerate family the case belongs to.
    pub family: &'static str,
}

/// A vertex and a query line for the vertex ε-hit test (§4.2, fig. 4.3).
#[derive(Clone, Debug, PartialEq)]
pub struct PointLineCase {
    /// The vertex.
    pub p: P3,
    /// The query line.
    pub line: Line,
    /// The ε of the test.
    pub eps: f64,
    /// Bounding-box diagonal of every point of the case, line points included.
    pub scale: f64,
    /// Name of the degenerate family the case belongs to.
    pub family: &'static str,
}

/// An edge `[a, b]` and a query line for the edge ε-hit test (§4.2, fig. 4.3).
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentLineCase {
    /// First endpoint.
    pub a: P3,
    /// Second endpoint.
    pub b: P3,
    /// The query line.
    pub line: Line,
    /// The ε of the test.
    pub eps: f64,
    /// Bounding-box diagonal of every point of the case, line points included.
    pub scale: f64,
    /// Name of the degenerate family the case belongs to.
    pub family: &'static str,
}

/// A convex planar face and a query line for the face hit (§4.2, fig. 4.4–4.6).
#[derive(Clone, Debug, PartialEq)]
pub struct FaceLineCase {
    /// The face cycle, counter-clockwise seen from its front.
    pub face: Vec<P3>,
    /// The query line.
    pub line: Line,
    /// The ε of the test.
    pub eps: f64,
    /// Bounding-box diagonal of every point of the case, line points included.
    pub scale: f64,
    /// Name of the degenerate family the case belongs to.
    pub family: &'static str,
}

/// A scene and a query line for the composite predicates (§4.2–4.3, §5.1).
#[derive(Clone, Debug, PartialEq)]
pub struct SceneLineCase {
    /// The scene.
    pub scene: SceneDesc,
    /// The query line.
    pub line: Line,
    /// The ε of the tests.
    pub eps: f64,
    /// Bounding-box diagonal of every point of the case, line points included.
    pub scale: f64,
    /// Name of the degenerate family the case belongs to.
    pub family: &'static str,
}

/// A degenerate scene whose degeneracy is measured against an ε (slivers, tiny faces,
/// T-junctions, contacts: §4.3 fig. 4.10, §5.1 fig. 5.2).
#[derive(Clone, Debug, PartialEq)]
pub struct SceneCase {
    /// The scene.
    pub scene: SceneDesc,
    /// The ε the degeneracy is measured against.
    pub eps: f64,
    /// Bounding-box diagonal of the scene vertices.
    pub scale: f64,
    /// Name of the degenerate family the case belongs to.
    pub family: &'static str,
}

/// A point on, or next to, the segment `[a, b]` at parameter `t`.
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentPointCase {
    /// First endpoint.
    pub a: P3,
    /// Second endpoint.
    pub b: P3,
    /// The point `a + t (b − a)`, exact or rounded according to `family`.
    pub p: P3,
    /// The parameter used to compute `p`.
    pub t: f64,
    /// `"segment_point_exact"` or `"segment_point_rounded"`.
    pub family: &'static str,
}

/// The diagonal of the axis-aligned bounding box of `points` (0 for no points).
pub fn bbox_diagonal(points: &[P3]) -> f64 {
    let Some(first) = points.first() else {
        return 0.0;
    };
    let (mut lo, mut hi) = (*first, *first);
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let d: Vec<f64> = (0..3).map(|k| hi[k] - lo[k]).collect();
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

impl SceneDesc {
    /// The vertices of face `f` in cycle order (indices out of range are skipped).
    pub fn face_points(&self, f: usize) -> Vec<P3> {
        let Some(face) = self.faces.get(f) else {
            return Vec::new();
        };
        face.iter()
            .filter_map(|&i| self.vertices.get(i as usize).copied())
            .collect()
    }

    /// Appends `other`, re-indexing its faces; the two share no vertex index.
    pub fn append(&mut self, other: &SceneDesc) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        for face in &other.faces {
            self.faces.push(face.iter().map(|i| i + base).collect());
        }
    }
}
