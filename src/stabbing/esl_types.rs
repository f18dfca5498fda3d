//! The vocabulary of extremal stabbing lines.

use crate::lines::Line;
use crate::scene::{EdgeId, VertexId};

/// A scene element (or the light) that an extremal stabbing line is tangent to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum Generator {
    /// The point (or directional) light.
    Light,
    /// Vertex `i` of an area light (§6.4).
    LightVertex(u32),
    /// Edge `i` of an area light, from its vertex `i` to vertex `i + 1` (§6.4).
    LightEdge(u32),
    /// A vertex of the scene.
    Vertex(VertexId),
    /// An edge of the scene.
    Edge(EdgeId),
}

/// The catalogue type of an extremal stabbing line (§3.2, fig. 3.2), with the light's
/// forms: `S` for a point light, `D` for a directional light.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum EslKind {
    /// Through two vertices.
    VV,
    /// Through a vertex and two edges.
    VEE,
    /// Through four edges.
    E4,
    /// From a point light through a vertex.
    SV,
    /// From a point light through two edges.
    SEE,
    /// Along a directional light's direction through a vertex.
    DV,
    /// Along a directional light's direction through two edges.
    DEE,
    /// From a vertex of an area light through a scene vertex (§6.4).
    VsV,
    /// From a vertex of an area light through two scene edges (§6.4).
    VsEE,
    /// Through an edge of an area light, a scene vertex and a scene edge (§6.4).
    EsVE,
    /// Through an edge of an area light and three scene edges (§6.4).
    EsEEE,
    /// A pseudo-ESL (§5.2, fig. 5.9; §6.4): from the point where the plane of a face
    /// around a scene vertex crosses an edge of an area light, through that vertex. Its
    /// generators do not define it by themselves.
    Pseudo,
    /// From a point light through a point of a silhouette edge, where the receiver of
    /// the edge's swath changes without an ESL of the catalogue: an ε-event, the fat
    /// ray's distance to an element reaching ε (definition 18). Its one generator is
    /// the edge; it is found by bisection along the swath.
    SE,
    /// The directional form of [`SE`](Self::SE).
    DE,
}

/// Why a generator set defines no isolated line: a one-parameter family (or more) of
/// lines meets all its generators, so it bounds a swath, not an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum Degeneracy {
    /// The vertex lies on an edge's supporting line, or two vertices coincide.
    PointOnLine,
    /// The vertex and both edges are coplanar (VEE), or the direction lies in both
    /// planes (DEE).
    Coplanar,
    /// The 4×6 Plücker system has rank below 4: the kernel has dimension above 2
    /// (edges through a common point, coplanar, concurrent pairs, …).
    KernelAbove2,
    /// The reality quadric vanishes on the whole kernel pencil: the four lines lie on
    /// a common regulus.
    Regulus,
}

/// The outcome of an ESL construction.
#[derive(Clone, Debug, PartialEq)]
pub enum Stabbing {
    /// Zero, one or two isolated lines, each meeting every generator within ε.
    Lines(Vec<Line>),
    /// The generators define a family of lines, not an event.
    Degenerate(Degeneracy),
}
