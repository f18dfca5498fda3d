//! Typed indices into a [`Scene`](super::Scene) (report §7: vertices, edges and faces are
//! referred to by their position in the layer tables).

use serde::{Deserialize, Serialize};
use std::fmt;

macro_rules! typed_id {
    ($(#[$doc:meta])* $name:ident, $prefix:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        #[serde(transparent)]
        pub struct $name(pub u32);

        impl $name {
            /// The id as an index into the corresponding table.
            #[must_use]
            pub fn index(self) -> usize {
                self.0 as usize
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, concat!($prefix, "{}"), self.0)
            }
        }
    };
}

typed_id!(
    /// A vertex: an index into the coordinate table of layer 1 (report §7).
    VertexId,
    "v"
);
typed_id!(
    /// A face: an index into the indexed face set of layer 1 (report §7).
    FaceId,
    "f"
);
typed_id!(
    /// An undirected edge of layer 2 (report §7). Ids are dense, `0..edge_count`, and
    /// ordered by (smaller endpoint, larger endpoint).
    EdgeId,
    "e"
);

/// Any element of the scene a fat ray can meet: a vertex, an edge or a face (§5.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Element {
    /// A vertex.
    Vertex(VertexId),
    /// An edge.
    Edge(EdgeId),
    /// A face.
    Face(FaceId),
}

impl fmt::Display for Element {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Element::Vertex(v) => v.fmt(f),
            Element::Edge(e) => e.fmt(f),
            Element::Face(x) => x.fmt(f),
        }
    }
}
