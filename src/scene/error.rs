//! Typed errors of the scene layer: building a [`Scene`](super::Scene) from faces, and
//! loading Wavefront OBJ files.

use super::ids::{FaceId, VertexId};
use std::path::PathBuf;

/// Why a scene could not be built or loaded.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        #[source]
        source: std::io::Error,
    },
    /// A line of an OBJ text is malformed.
    #[error("{file}:{line}: {kind}")]
    Parse {
        /// The file (or the name given for messages).
        file: String,
        /// The 1-based line number.
        line: usize,
        /// What is wrong with the line.
        kind: ObjErrorKind,
    },
    /// The OBJ reader rejected text that the line validator accepted.
    #[error("{file}: the OBJ reader failed: {message}")]
    Reader {
        /// The file.
        file: String,
        /// The reader's message.
        message: String,
    },
    /// There is no face at all (after repair, for a loaded file).
    #[error("{origin}: the scene has no faces")]
    Empty {
        /// The file, or the constructor that was called.
        origin: String,
    },
    /// A coordinate is NaN or infinite.
    #[error("vertex {vertex} has a non-finite coordinate {point:?}")]
    NonFiniteVertex {
        /// The vertex.
        vertex: VertexId,
        /// Its coordinates.
        point: [f64; 3],
    },
    /// A coordinate exceeds [`MAX_ABS_COORDINATE`](super::MAX_ABS_COORDINATE).
    #[error(
        "vertex {vertex} has a coordinate beyond ±{:e}: {point:?}",
        super::MAX_ABS_COORDINATE
    )]
    CoordinateOutOfRange {
        /// The vertex.
        vertex: VertexId,
        /// Its coordinates.
        point: [f64; 3],
    },
    /// A face refers to a vertex that does not exist.
    #[error("face {face} refers to vertex index {index}, but there are {vertex_count} vertices")]
    IndexOutOfRange {
        /// The face.
        face: FaceId,
        /// The offending index.
        index: u32,
        /// The number of vertices.
        vertex_count: usize,
    },
    /// A face has fewer than 3 vertices.
    #[error("face {face} has {count} vertices (at least 3 are needed)")]
    TooFewVertices {
        /// The face.
        face: FaceId,
        /// Its number of vertices.
        count: usize,
    },
    /// A face visits a vertex twice.
    #[error("face {face} visits vertex {vertex} more than once")]
    RepeatedVertex {
        /// The face.
        face: FaceId,
        /// The repeated vertex.
        vertex: VertexId,
    },
    /// A table would not fit the 32-bit ids.
    #[error("too many {what}: {count} (at most {limit})")]
    TooLarge {
        /// Which table.
        what: &'static str,
        /// Its size.
        count: usize,
        /// The largest size supported.
        limit: usize,
    },
    /// The object table does not partition the faces into consecutive ranges.
    #[error("object {object} ({name}): {detail}")]
    BadObjects {
        /// The object's index.
        object: usize,
        /// Its name.
        name: String,
        /// What is wrong.
        detail: String,
    },
    /// A tolerance is not a positive finite number.
    #[error("{name} must be a positive finite number, not {value}")]
    InvalidTolerance {
        /// The tolerance's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A connectivity layer disagrees with layer 1 (found by
    /// [`Scene::validate`](super::Scene::validate)).
    #[error("inconsistent {layer}: {detail}")]
    Corrupt {
        /// The layer.
        layer: &'static str,
        /// What is wrong.
        detail: String,
    },
}

/// What is wrong with one OBJ line (carried by [`SceneError::Parse`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObjErrorKind {
    /// The bytes are not UTF-8.
    #[error("the text is not valid UTF-8")]
    InvalidUtf8,
    /// A statement has too few numbers.
    #[error("`{statement}` needs {expected} numbers, found {found}")]
    MissingNumbers {
        /// The statement keyword.
        statement: &'static str,
        /// How many are needed.
        expected: usize,
        /// How many were found.
        found: usize,
    },
    /// A `v` statement has a number of values other than 3, 4 (`x y z w`) or 6 (`x y z r g b`).
    #[error("`v` takes 3, 4 (x y z w) or 6 (x y z r g b) values, found {found}")]
    VertexArity {
        /// How many values were found.
        found: usize,
    },
    /// A token is not a number.
    #[error("`{token}` is not a number")]
    BadNumber {
        /// The token.
        token: String,
    },
    /// A coordinate is NaN or infinite (possibly after the division by `w`).
    #[error("coordinate {value} is not finite")]
    NonFiniteCoordinate {
        /// The value.
        value: f64,
    },
    /// A coordinate exceeds [`MAX_ABS_COORDINATE`](super::MAX_ABS_COORDINATE).
    #[error("coordinate {value:e} exceeds ±{:e}", super::MAX_ABS_COORDINATE)]
    CoordinateOutOfRange {
        /// The value.
        value: f64,
    },
    /// The homogeneous weight `w` of a `v` statement is zero.
    #[error("the weight w of the vertex is zero")]
    ZeroWeight,
    /// A face corner is not of the form `v`, `v/vt`, `v//vn` or `v/vt/vn` with integers.
    #[error("`{token}` is not a vertex reference (v, v/vt, v//vn or v/vt/vn)")]
    BadReference {
        /// The token.
        token: String,
    },
    /// A vertex index (absolute, or relative once resolved) does not name a `v` statement.
    #[error("vertex index {index} is out of range: {count} vertices are defined")]
    IndexOutOfRange {
        /// The index as written.
        index: i64,
        /// The number of `v` statements (before the face for a relative index, in the
        /// whole file for an absolute one).
        count: usize,
    },
    /// A face has fewer than 3 corners.
    #[error("a face needs at least 3 vertices, found {count}")]
    TooFewFaceVertices {
        /// The number of corners.
        count: usize,
    },
}
