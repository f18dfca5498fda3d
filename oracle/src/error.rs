//! The typed errors of the oracle.

use std::fmt;

/// Why the oracle refused an input.
///
/// Every predicate is total on finite inputs that satisfy its documented
/// shape; everything else is reported here instead of panicking.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OracleError {
    /// A coordinate, a direction component or ε is NaN or infinite.
    NonFinite,
    /// ε is negative (the definitions require ε ≥ 0).
    NegativeEpsilon,
    /// A query line whose `origin` equals its `through` point.
    DegenerateLine,
    /// A direction whose vector `r` is exactly zero (either form of `Dir`).
    ZeroDirection,
    /// A face given as a point slice with fewer than three points.
    PolygonTooSmall {
        /// The number of points given.
        len: usize,
    },
    /// `edge_silhouette` was given no adjacent face (definition 10 needs k ≥ 1).
    NoAdjacentFaces,
    /// An adjacent face of `edge_silhouette` whose indices do not name the edge:
    /// out of range, not consecutive in the cycle, points different from
    /// `a`/`b`, or a cycle shorter than three.
    InvalidAdjacentFace {
        /// Position of the offending face in the `faces` slice.
        face: usize,
    },
    /// A mesh query named a vertex id that the mesh does not have.
    VertexOutOfRange {
        /// The offending vertex id.
        vertex: u32,
    },
    /// A mesh query named a face id that the mesh does not have.
    FaceOutOfRange {
        /// The offending face id.
        face: u32,
    },
    /// A mesh face refers to a vertex id that the mesh does not have.
    FaceVertexOutOfRange {
        /// The face holding the bad reference.
        face: u32,
        /// The vertex id it refers to.
        vertex: u32,
    },
    /// A mesh face with fewer than three vertices.
    FaceTooSmall {
        /// The offending face id.
        face: u32,
    },
}

impl fmt::Display for OracleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::NonFinite => write!(f, "non-finite input value"),
            Self::NegativeEpsilon => write!(f, "epsilon is negative"),
            Self::DegenerateLine => write!(f, "line origin equals its through point"),
            Self::ZeroDirection => write!(f, "direction vector is zero"),
            Self::PolygonTooSmall { len } => write!(f, "polygon has {len} points, needs 3"),
            Self::NoAdjacentFaces => write!(f, "edge has no adjacent face"),
            Self::InvalidAdjacentFace { face } => {
                write!(f, "adjacent face {face} does not contain the edge as given")
            }
            Self::VertexOutOfRange { vertex } => write!(f, "vertex {vertex} out of range"),
            Self::FaceOutOfRange { face } => write!(f, "face {face} out of range"),
            Self::FaceVertexOutOfRange { face, vertex } => {
                write!(f, "face {face} refers to vertex {vertex}, out of range")
            }
            Self::FaceTooSmall { face } => write!(f, "face {face} has fewer than 3 vertices"),
        }
    }
}

impl std::error::Error for OracleError {}
