//! The elements of the i-mesh (report §6.2, "i-vertices", "i-edges") and the mesh that
//! holds them, with its queries.

use crate::scene::{Element, FaceId};
use glam::DVec3;
use serde::Serialize;

/// The origin of an i-element (report §6.2): a contact (two elements within ε of each
/// other, "an object at a distance below ε of another is said to hit it") or an
/// intersection (elements crossing each other).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub enum IVertexKind {
    /// A contact i-vertex (§6.2, figure 6.1 left): a vertex within ε of another face,
    /// edge or vertex. `elements` is `[Vertex(v), Face(f) | Edge(e)]`, located at `v`,
    /// or `[Vertex(v), Vertex(w)]` (`v < w`), located at the midpoint of the two.
    Contact,
    /// An intersection i-vertex (§6.2, figure 6.1 right): an edge crossing a face,
    /// `[Edge(e), Face(f)]`, located at the crossing point of `e` with the plane of `f`;
    /// or an edge passing within ε of another edge, `[Edge(e), Edge(h)]` (`e < h`),
    /// located at the midpoint of the two nearest points.
    Intersection,
}

/// An i-vertex (report §6.2): a point discontinuity from a contact or an intersection,
/// with the two scene elements in interaction.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IVertex {
    /// Contact or intersection.
    pub kind: IVertexKind,
    /// The elements in interaction, in the order given by [`IVertexKind`]; the key by
    /// which the i-vertices of an [`IMesh`] are sorted.
    pub elements: [Element; 2],
    /// Where the i-vertex lies (§6.2: at the vertex, at the midpoint of two vertices, at
    /// the crossing point, or at the midpoint of the nearest points of two edges).
    pub point: DVec3,
}

/// The origin of an i-edge (report §6.2, figure 6.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub enum IEdgeKind {
    /// A contact i-edge (§6.2, figure 6.2 left): an edge lying on a face within ε,
    /// `[Edge(e), Face(f)]`: the part of `e` over the polygon of `f`; or an edge along
    /// another edge, `[Edge(e), Edge(h)]` (`e < h`): the part of `e` alongside `h`.
    Contact,
    /// An intersection i-edge (§6.2, figure 6.2 right): two faces crossing,
    /// `[Face(f), Face(g)]` (`f < g`): the segment of their intersection.
    Intersection,
}

/// An i-edge (report §6.2): a segment discontinuity between two i-vertices, with the two
/// scene elements in interaction.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IEdge {
    /// Contact or intersection.
    pub kind: IEdgeKind,
    /// The elements in interaction, in the order given by [`IEdgeKind`]; the key by which
    /// the i-edges of an [`IMesh`] are sorted.
    pub elements: [Element; 2],
    /// The i-vertices bounding it (§6.2: "bounded by contact i-vertices", "by
    /// intersection i-vertices or contact i-vertices"): indices into
    /// [`IMesh::vertices`].
    pub ends: [u32; 2],
    /// The segment itself, as computed on the elements: on the edge for a contact, on the
    /// intersection line of the two planes for an intersection. Both ends lie within ε of
    /// both elements; each stands for the i-vertex of `ends` at the same end (it is that
    /// i-vertex's point for an edge crossing a face, and lies within ε of the elements
    /// that i-vertex joins otherwise).
    pub points: [DVec3; 2],
}

/// Counts of an i-mesh build (report §6.2), for summaries.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct IMeshStats {
    /// Faces of the scene.
    pub faces: usize,
    /// Face pairs sharing a cell of the grid, with overlapping ε-inflated boxes.
    pub candidate_pairs: usize,
    /// Candidate pairs left once the pairs sharing a vertex (connectivity) are removed.
    pub tested_pairs: usize,
    /// Contact i-vertices.
    pub contact_vertices: usize,
    /// Intersection i-vertices.
    pub intersection_vertices: usize,
    /// Contact i-edges of an edge lying on a face.
    pub contact_edges_on_faces: usize,
    /// Contact i-edges of an edge along another edge.
    pub contact_edges_along_edges: usize,
    /// Intersection i-edges (two faces crossing).
    pub intersection_edges: usize,
    /// Candidate i-edges dropped because an end could not be given an i-vertex within ε
    /// of both elements (f64 rounding at the very border of an ε-test).
    pub unresolved_ends: usize,
    /// Orientation signs that the f64 filter could not decide and went exact.
    pub exact_signs: usize,
}

/// The i-mesh of a scene (report §6.2): the i-vertices and i-edges of its contacts and
/// intersections at a given ε, stored beside the scene without re-meshing it.
///
/// Built by [`IMesh::build`]; i-vertices and i-edges are sorted by their element pairs,
/// so that the same scene and ε always give the same mesh.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IMesh {
    pub(super) eps: f64,
    pub(super) vertices: Vec<IVertex>,
    pub(super) edges: Vec<IEdge>,
    /// `(face, i-edge)` for every i-edge lying on a face, sorted.
    pub(super) by_face: Vec<(FaceId, u32)>,
    pub(super) stats: IMeshStats,
}

impl IMesh {
    /// The ε the mesh was built for.
    #[must_use]
    pub fn eps(&self) -> f64 {
        self.eps
    }

    /// The i-vertices, sorted by [`IVertex::elements`].
    #[must_use]
    pub fn vertices(&self) -> &[IVertex] {
        &self.vertices
    }

    /// The i-edges, sorted by [`IEdge::elements`].
    #[must_use]
    pub fn edges(&self) -> &[IEdge] {
        &self.edges
    }

    /// The counts of the build.
    #[must_use]
    pub fn stats(&self) -> &IMeshStats {
        &self.stats
    }

    /// The index of the i-vertex of an element pair (in the order of [`IVertexKind`]).
    #[must_use]
    pub fn vertex_index(&self, elements: [Element; 2]) -> Option<u32> {
        self.vertices
            .binary_search_by(|v| v.elements.cmp(&elements))
            .ok()
            .map(|i| i as u32)
    }

    /// The i-edges lying on face `f` (§6.2): the contact i-edges of edges lying on `f`
    /// and the intersection i-edges of `f` with other faces, in i-edge order.
    pub fn edges_on_face(&self, f: FaceId) -> impl Iterator<Item = &IEdge> + '_ {
        let start = self.by_face.partition_point(|&(g, _)| g < f);
        self.by_face[start..]
            .iter()
            .take_while(move |&&(g, _)| g == f)
            .map(|&(_, i)| &self.edges[i as usize])
    }

    /// The segments of [`IMesh::edges_on_face`]: the D0 discontinuities that the meshing
    /// stage (§6.5) inserts as constraints into the triangulation of `f`. Contact
    /// i-edges along another edge run along the faces' own boundaries and are not listed.
    #[must_use]
    pub fn segments_on_face(&self, f: FaceId) -> Vec<[DVec3; 2]> {
        self.edges_on_face(f).map(|e| e.points).collect()
    }

    /// The faces holding at least one i-edge, increasing.
    #[must_use]
    pub fn faces_with_edges(&self) -> Vec<FaceId> {
        let mut faces: Vec<FaceId> = self.by_face.iter().map(|&(f, _)| f).collect();
        faces.dedup();
        faces
    }

    /// [`IMesh::segments_on_face`] for every face that has any, by face: the contact
    /// segments the shadow pipeline inserts into the receivers.
    #[must_use]
    pub fn segments_by_face(&self) -> std::collections::BTreeMap<FaceId, Vec<[DVec3; 2]>> {
        self.faces_with_edges()
            .into_iter()
            .map(|f| (f, self.segments_on_face(f)))
            .collect()
    }
}

/// The faces an i-edge lies on, for the per-face index: the face of a contact on a face,
/// both faces of an intersection, none for a contact along an edge.
pub(super) fn faces_of(edge: &IEdge) -> impl Iterator<Item = FaceId> {
    let face = |e: Element| match e {
        Element::Face(f) => Some(f),
        _ => None,
    };
    edge.elements.into_iter().filter_map(face)
}
