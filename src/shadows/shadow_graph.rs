//! The visibility-skeleton graph of a light (§3.4, §6.3): ESLs as nodes, validated
//! sub-swaths as arcs, with keys built from generator ids only (never from floats).

use glam::DVec3;

use crate::lines::Line;
use crate::scene::{EdgeId, Element, FaceId};
use crate::stabbing::{EslKind, Generator, Light};

/// A node: a validated ESL of the light.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Its catalogue type (SV, SEE, DV or DEE).
    pub kind: EslKind,
    /// Its native generators, sorted.
    pub generators: Vec<Generator>,
    /// Which root, when one generator set gives two lines (0 otherwise).
    pub root: u8,
    /// Whether its last edge is the receiver edge the shadow crosses (the edge blocks
    /// the line instead of generating it).
    pub crossing: bool,
    /// The line, from the light's side.
    pub line: Line,
    /// The generators its cast met, in order along the line.
    pub met: Vec<Generator>,
    /// The element that blocked it (its receiver), if any.
    pub blocker: Option<Element>,
    /// The elements whose slices closed its BlockerFan.
    pub closing: Vec<Element>,
    /// The receiver point, if it is blocked.
    pub receiver_point: Option<DVec3>,
}

/// The identity of a node: kind, sorted generators, root, crossing flag and blocker.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub struct NodeKey {
    /// The kind.
    pub kind: EslKind,
    /// The sorted native generators.
    pub generators: Vec<Generator>,
    /// The root.
    pub root: u8,
    /// The crossing flag.
    pub crossing: bool,
    /// The blocker.
    pub blocker: Option<Element>,
}

impl Node {
    /// The node's key.
    #[must_use]
    pub fn key(&self) -> NodeKey {
        NodeKey {
            kind: self.kind,
            generators: self.generators.clone(),
            root: self.root,
            crossing: self.crossing,
            blocker: self.blocker,
        }
    }
}

/// An arc: a validated sub-swath of a silhouette edge, between two nodes.
#[derive(Clone, Debug, PartialEq)]
pub struct Arc {
    /// The reference edge of the swath (the silhouette edge).
    pub edge: EdgeId,
    /// The sub-swath's generators, sorted: the edge, enriched with the generators its
    /// midline and both end nodes meet (degenerate swaths, §5.2).
    pub generators: Vec<Generator>,
    /// Its end nodes (indices into [`Graph::nodes`]), in order along the edge.
    pub ends: [usize; 2],
    /// Where the end nodes' swath lines cross the edge (parameters along it, 0 at its
    /// lower-id endpoint).
    pub span: [f64; 2],
    /// The receiver: the element blocking the midline.
    pub receiver: Element,
    /// The midline that validated it.
    pub midline: Line,
    /// The receiver point of the midline.
    pub receiver_point: DVec3,
    /// The light-facing faces the receiver lies on within ε, when it is an edge or a
    /// vertex none of whose own faces faces the light (§6.2 contacts): the arc is drawn
    /// there ([`arc_pieces`](super::arc_pieces)). Empty otherwise.
    pub contact_faces: Vec<FaceId>,
}

/// The identity of an arc: generators, end-node keys and receiver.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub struct ArcKey {
    /// The sorted generators.
    pub generators: Vec<Generator>,
    /// The keys of its end nodes.
    pub ends: [NodeKey; 2],
    /// The receiver.
    pub receiver: Element,
}

/// The graph of one light.
#[derive(Clone, Debug, PartialEq)]
pub struct Graph {
    /// The light.
    pub light: Light,
    /// The ε it was computed at.
    pub eps: f64,
    /// The silhouette edges, increasing.
    pub silhouettes: Vec<EdgeId>,
    /// The nodes, ordered by key.
    pub nodes: Vec<Node>,
    /// The arcs, ordered by key.
    pub arcs: Vec<Arc>,
}

impl Graph {
    /// The key of arc `a`.
    #[must_use]
    pub fn arc_key(&self, a: &Arc) -> ArcKey {
        ArcKey {
            generators: a.generators.clone(),
            ends: a.ends.map(|i| self.nodes[i].key()),
            receiver: a.receiver,
        }
    }
}
