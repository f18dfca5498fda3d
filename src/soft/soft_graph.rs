//! The soft-shadow visibility skeleton of an area light (§6.4): the ESLs with a
//! generator on the light as nodes, the validated sub-swaths as arcs, with keys built
//! from generator ids only (never from floats), each arc tagged with its order of
//! discontinuity (§6.1) and, once a visible fraction is supplied, with the boundary it
//! is.

use glam::DVec3;

use super::soft_light::AreaLight;
use crate::lines::Line;
use crate::scene::{Element, FaceId};
use crate::stabbing::{EslKind, Generator};

/// A node: a validated ESL (or pseudo-ESL) with a generator on the light.
#[derive(Clone, Debug, PartialEq)]
pub struct SoftNode {
    /// VsV, VsEE, EsVE, EsEEE or Pseudo.
    pub kind: EslKind,
    /// Its native generators, sorted (the light's first).
    pub generators: Vec<Generator>,
    /// For a pseudo-ESL, the face whose plane it lies in (its generators alone do not
    /// define it, fig. 5.9).
    pub plane_face: Option<FaceId>,
    /// Which root, when one generator set gives two lines (0 otherwise).
    pub root: u8,
    /// Whether its last native is the receiver element the shadow crosses.
    pub crossing: bool,
    /// The line, from its point on the light.
    pub line: Line,
    /// The generators its cast met, in order along the line.
    pub met: Vec<Generator>,
    /// The element that blocked it (its receiver), if any.
    pub blocker: Option<Element>,
    /// The receiver point, if it is blocked.
    pub receiver_point: Option<DVec3>,
}

/// The identity of a node: kind, sorted generators, plane face, root, crossing flag
/// and blocker.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub struct SoftNodeKey {
    /// The kind.
    pub kind: EslKind,
    /// The sorted native generators.
    pub generators: Vec<Generator>,
    /// The pseudo-ESL's face.
    pub plane_face: Option<FaceId>,
    /// The root.
    pub root: u8,
    /// The crossing flag.
    pub crossing: bool,
    /// The blocker.
    pub blocker: Option<Element>,
}

impl SoftNode {
    /// The node's key.
    #[must_use]
    pub fn key(&self) -> SoftNodeKey {
        SoftNodeKey {
            kind: self.kind,
            generators: self.generators.clone(),
            plane_face: self.plane_face,
            root: self.root,
            crossing: self.crossing,
            blocker: self.blocker,
        }
    }
}

/// The kind of swath an arc is a sub-swath of (§6.4 "Swath enumeration").
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum SwathKind {
    /// Planar, apex at a light vertex, through a scene edge (the reference element).
    VsE,
    /// Planar, apex at a scene vertex, through a light edge (the reference element).
    EsV,
    /// Quadric, through a light edge and two scene edges.
    EsEE,
    /// The planar part of a two-plane swath (§5.2, fig. 5.9): the lines from the point
    /// where the plane of a face crosses a light edge through an edge of that face,
    /// between the pseudo-ESLs at the edge's two ends.
    TwoPlane,
}

/// The order of the radiance discontinuity along an arc (§6.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum Discontinuity {
    /// A discontinuity of the radiance itself: a contact i-edge (§6.2).
    D0,
    /// Of its derivative: a scene edge coplanar with a light edge (overlapping swaths,
    /// fig. 5.8).
    D1,
    /// Of its second derivative: a generic EV or EEE swath.
    D2,
}

/// Which shadow boundary an arc is, from the visible fraction on its two sides (§6.4
/// "Visibility events and shadow boundaries").
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum Boundary {
    /// Between the umbra (nothing of the light seen) and the penumbra.
    Umbra,
    /// Between the penumbra and the lit region (all the light seen).
    Penumbra,
    /// Inside the penumbra: part of the light seen on both sides.
    Inner,
    /// Inside the umbra: none of the light seen on either side (an event hidden by other
    /// occluders, or a contact in the shadow).
    InUmbra,
    /// Inside the lit region: the whole light seen on both sides.
    InLit,
}

/// An arc: a validated sub-swath between two nodes.
#[derive(Clone, Debug, PartialEq)]
pub struct SoftArc {
    /// Its swath's kind.
    pub kind: SwathKind,
    /// The swath's apex or reference generators: for VsE, the light vertex and the
    /// scene edge; for EsV, the light edge and the scene vertex; for EsEE, the light
    /// edge and the two scene edges; for TwoPlane, the light edge and the face's edge.
    pub swath: Vec<Generator>,
    /// The sub-swath's generators, sorted: the swath's, enriched with the generators
    /// its midline and both end nodes meet (degenerate swaths, §5.2).
    pub generators: Vec<Generator>,
    /// Its end nodes (indices into [`SoftGraph::nodes`]), in order along the reference
    /// element.
    pub ends: [usize; 2],
    /// The end nodes' parameters along the reference element (the scene edge for VsE,
    /// from its lower-id endpoint; the light edge for EsV and EsEE, from its first
    /// vertex; the face's edge for TwoPlane).
    pub span: [f64; 2],
    /// The receiver: the element blocking the midline.
    pub receiver: Element,
    /// The midline that validated it.
    pub midline: Line,
    /// The receiver point of the midline.
    pub receiver_point: DVec3,
    /// Its order of discontinuity.
    pub discontinuity: Discontinuity,
    /// The boundary it is, once tagged ([`tag_boundaries`](super::tag_boundaries)).
    pub boundary: Option<Boundary>,
    /// For a quadric swath, points of the sub-swath's curve on the receiver's plane, in
    /// order (sampled along the light edge, §6.5); empty for planar swaths.
    pub samples: Vec<DVec3>,
}

/// The identity of an arc: swath kind, generators, end-node keys and receiver.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub struct SoftArcKey {
    /// The swath kind.
    pub kind: SwathKind,
    /// The sorted generators.
    pub generators: Vec<Generator>,
    /// The keys of its end nodes.
    pub ends: [SoftNodeKey; 2],
    /// The receiver.
    pub receiver: Element,
}

/// A contact arc (§6.1 D0, §6.2): a contact or intersection i-edge's segment on a
/// receiver face, where an occluder stands on or passes through the receiver and the
/// radiance itself jumps. Its ends are i-vertices, not ESLs: the skeleton's arcs that
/// reach a contact end on its segment.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactArc {
    /// The face the segment lies on.
    pub receiver: FaceId,
    /// The segment's two ends.
    pub segment: [DVec3; 2],
    /// Its order of discontinuity: always [`Discontinuity::D0`].
    pub discontinuity: Discontinuity,
    /// The boundary it is, once tagged ([`tag_boundaries`](super::tag_boundaries)).
    pub boundary: Option<Boundary>,
}

/// The soft-shadow skeleton of one area light.
#[derive(Clone, Debug, PartialEq)]
pub struct SoftGraph {
    /// The light.
    pub light: AreaLight,
    /// The ε it was computed at.
    pub eps: f64,
    /// The faces supporting the light, ignored by the casts.
    pub support: Vec<FaceId>,
    /// The nodes, ordered by key.
    pub nodes: Vec<SoftNode>,
    /// The arcs, ordered by key.
    pub arcs: Vec<SoftArc>,
    /// The contact arcs (D0), by receiver face then in the i-mesh's order; empty until
    /// the pipeline adds the i-mesh's segments ([`soft_shadows`](super::soft_shadows)).
    pub contacts: Vec<ContactArc>,
}

impl SoftGraph {
    /// The key of arc `a`.
    #[must_use]
    pub fn arc_key(&self, a: &SoftArc) -> SoftArcKey {
        SoftArcKey {
            kind: a.kind,
            generators: a.generators.clone(),
            ends: a.ends.map(|i| self.nodes[i].key()),
            receiver: a.receiver,
        }
    }
}
