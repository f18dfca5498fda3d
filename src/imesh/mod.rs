//! The i-mesh (report §6.2, "Intersections and Contacts"): the D0 discontinuities that
//! contacts and intersections between objects cause whatever the light, computed as a
//! preprocess at the same ε as the visibility predicates ("an object at a distance below
//! ε of another is said to hit it") and stored beside the scene, without re-meshing it.
//!
//! * [`IVertex`]: contacts of a vertex with a face, an edge or a vertex; intersections of
//!   an edge with a face or with another edge;
//! * [`IEdge`]: contacts of an edge lying on a face or along an edge; intersections of two
//!   faces;
//! * [`IMesh::build`] finds them through the grid of §7.1 and
//!   [`IMesh::segments_on_face`] hands each face its i-edges for the meshing stage (§6.5).
//!
//! Elements that share a vertex in the mesh (adjacent faces, a face and its own edges and
//! vertices, the faces around a vertex) are connected, not in contact: only pairs of faces
//! sharing no vertex are tested, and an element pair interacts when some face of the one
//! and some face of the other share no vertex.

mod imesh_build;
mod imesh_candidates;
mod imesh_edges;
mod imesh_faces;
mod imesh_geometry;
mod imesh_keys;
mod imesh_pair;
mod imesh_types;

pub use imesh_candidates::IMESH_GRID_EXTRA_BITS;
pub use imesh_geometry::IMESH_DEGENERATE_FACE_REL;
pub use imesh_types::{IEdge, IEdgeKind, IMesh, IMeshStats, IVertex, IVertexKind};
