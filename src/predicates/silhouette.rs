//! The edge silhouette predicate of fig. 4.9 (definition 10).
//!
//! The report compares the signs of `f · r` and `g · r` for consistently oriented
//! normals. Written instead as the side σ of each adjacent face's third point with
//! respect to the plane through the edge and the ray, the predicate needs no normal
//! orientation at all (fig. 4.9a), and extends to boundary edges (one face) and
//! non-manifold edges (three or more): the ray is blocked at the edge exactly when
//! faces lie on both sides of that plane. For two consistently oriented faces
//! `σf · σg = −(f · r)(g · r)`, so the cases coincide with the report's.

use glam::DVec3;

use crate::kernel::{Direction, Kernel, Sign};
use crate::scene::{EdgeId, Scene};

/// Where the ray looks from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Viewer {
    /// Along a direction: a query line's, or a directional light's.
    Dir(Direction),
    /// From a point: a point light. Decided from the input points and the light only
    /// (orient3d), never from a rounded direction.
    Point(DVec3),
}

/// The classes of fig. 4.9.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum EdgeClass {
    /// Every adjacent face contains the ray direction (4.9b): not silhouette.
    Flat,
    /// Faces on both sides of the plane through the edge and the ray (4.9f): blocks.
    Block,
    /// All faces on one side (4.9e), or a boundary edge seen off its plane.
    Silhouette,
    /// All non-flat faces on one side, and at least one flat face (4.9c, 4.9d).
    SilhouetteFlat,
}

impl EdgeClass {
    /// Whether the edge is a silhouette (the multiface does not cross it, §4.3).
    #[inline]
    #[must_use]
    pub fn is_silhouette(self) -> bool {
        matches!(self, EdgeClass::Silhouette | EdgeClass::SilhouetteFlat)
    }

    /// The class from the sides σ of the adjacent faces.
    #[must_use]
    pub fn from_sides(sides: impl IntoIterator<Item = Sign>) -> EdgeClass {
        let (mut pos, mut neg, mut flat) = (false, false, false);
        for s in sides {
            match s {
                Sign::Positive => pos = true,
                Sign::Negative => neg = true,
                Sign::Zero => flat = true,
            }
        }
        match (pos, neg, flat) {
            (true, true, _) => EdgeClass::Block,
            (false, false, _) => EdgeClass::Flat,
            (_, _, true) => EdgeClass::SilhouetteFlat,
            (_, _, false) => EdgeClass::Silhouette,
        }
    }
}

/// The third point of a face for the edge `(a, b)` (definition 10): going round the
/// cycle from position `start` (the vertex after the edge), the first point not
/// exactly collinear with `a` and `b`.
#[must_use]
pub fn third_point<K: Kernel + ?Sized>(k: &K, a: DVec3, b: DVec3, cycle: &[DVec3], start: usize) -> Option<DVec3> {
    let n = cycle.len();
    (0..n).map(|i| cycle[(start + i) % n]).find(|&c| !k.collinear(a, b, c))
}

/// The side σ of a third point `c` for the edge `(a, b)` seen by `viewer`.
#[inline]
#[must_use]
pub fn side_of<K: Kernel + ?Sized>(k: &K, a: DVec3, b: DVec3, c: DVec3, viewer: Viewer) -> Sign {
    match viewer {
        Viewer::Dir(r) => k.orient_dir(a, b, c, r),
        Viewer::Point(l) => k.orient3d(a, b, c, l),
    }
}

/// Fig. 4.9 for the edge `(a, b)` given the third points of its faces (`None`: a
/// face with all points collinear, which counts as flat).
#[must_use]
pub fn edge_class<K: Kernel + ?Sized>(
    k: &K,
    a: DVec3,
    b: DVec3,
    thirds: &[Option<DVec3>],
    viewer: Viewer,
) -> EdgeClass {
    EdgeClass::from_sides(
        thirds
            .iter()
            .map(|c| c.map_or(Sign::Zero, |c| side_of(k, a, b, c, viewer))),
    )
}

/// The third points (definition 10) of the faces around an edge of the scene, in the
/// order of [`Scene::edge_faces`], for the edge's endpoints in increasing vertex id.
#[must_use]
pub fn edge_third_points<K: Kernel + ?Sized>(k: &K, scene: &Scene, e: EdgeId) -> Vec<Option<DVec3>> {
    let [va, vb] = scene.edge_vertices(e);
    let (a, b) = (scene.vertex(va), scene.vertex(vb));
    scene
        .edge_faces(e)
        .iter()
        .map(|&f| {
            let ids = scene.face(f);
            let pts: Vec<DVec3> = scene.face_points(f).collect();
            let n = ids.len();
            let ia = ids.iter().position(|&v| v == va).unwrap_or(0);
            // The vertex after the edge: after b when b follows a, else after a.
            let start = if ids[(ia + 1) % n] == vb { ia + 2 } else { ia + 1 };
            third_point(k, a, b, &pts, start % n)
        })
        .collect()
}

/// Fig. 4.9 for an edge of the scene (endpoints in increasing vertex id).
#[must_use]
pub fn edge_silhouette<K: Kernel + ?Sized>(k: &K, scene: &Scene, e: EdgeId, viewer: Viewer) -> EdgeClass {
    let [a, b] = scene.edge_points(e);
    edge_class(k, a, b, &edge_third_points(k, scene, e), viewer)
}
